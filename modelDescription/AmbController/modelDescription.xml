<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="AmbController" guid="{4783ae16-018d-20b8-a87c-66d6d23ddb88}" description="Decentralised sampled PID controller for RotorDrop&apos;s two active magnetic bearings: filtered derivative, bias-current linearised actuator F = k_i i + k_s x, current saturation with anti-windup, gravity feed-forward, and a latching power failure" version="0.1.0" generationTool="rotordrop 0.1.0 (src/fmi/model_description.rs)" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="AmbController" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="um" factor="1000000"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000"/>
      <DisplayUnit name="us" factor="1000000"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="A">
      <BaseUnit A="1"/>
    </Unit>
    <Unit name="A/m">
      <BaseUnit m="-1" A="1"/>
    </Unit>
    <Unit name="A/(m.s)">
      <BaseUnit m="-1" s="-1" A="1"/>
    </Unit>
    <Unit name="A.s/m">
      <BaseUnit m="-1" s="1" A="1"/>
    </Unit>
    <Unit name="N/A">
      <BaseUnit kg="1" m="1" s="-2" A="-1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="model events: drop, model built, reset, FMU state restored"/>
    <Category name="logStatusWarning" description="calls that returned fmi2Warning"/>
    <Category name="logStatusDiscard" description="calls that returned fmi2Discard (partial step, status not available)"/>
    <Category name="logStatusError" description="calls that returned fmi2Error, with the cause (on by default)"/>
    <Category name="logStatusFatal" description="calls that returned fmi2Fatal (on by default)"/>
    <Category name="logCalls" description="every FMI function call"/>
    <Category name="logAll" description="selects all categories in fmi2SetDebugLogging"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="0.1" stepSize="0.0001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="kp" valueReference="0" description="proportional gain: control current per sensor displacement" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A/m" min="0" max="1e8" start="6000"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="ki" valueReference="1" description="integral gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A/(m.s)" min="0" max="1e10" start="30000"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="kd" valueReference="2" description="derivative gain (on the filtered derivative)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A.s/m" min="0" max="100000" start="12"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="derivativeFilter" valueReference="3" description="time constant of the first-order filter on the derivative (backward Euler)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" displayUnit="us" min="0" max="1" start="0.00016"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="derivative.order" valueReference="4" description="difference for the derivative: 1 first-order backward, 2 second-order backward (the default: a quarter of the phase lag at 1.3 kHz)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="2"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="lowpass.frequency" valueReference="5" description="corner of a second-order low-pass on the control current (Tustin, pre-warped), below the Nyquist frequency 1/(2 samplePeriod); 0: off (the default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="0" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="lowpass.damping" valueReference="6" description="damping ratio of that low-pass" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.001" max="10" start="0.7"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="samplePeriod" valueReference="7" description="sampling period Ts: the controller samples at t_k = start + k Ts and holds its outputs in between" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" displayUnit="us" min="1e-7" max="1" start="0.0001"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="actuator.ki" valueReference="8" description="force-current factor k_i of the linearised actuator F = k_i i + k_s x (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/A" min="0" max="1e7" start="200"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="actuator.ks" valueReference="9" description="force-displacement factor k_s in F = k_i i + k_s x (&gt; 0: the negative stiffness of the bias flux)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e10" max="1e10" start="200000"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="actuator.biasCurrent" valueReference="10" description="bias current of each opposed coil pair; the control current limit may not exceed it (no coil current below zero)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0" max="10000" start="5"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="currentLimit" valueReference="11" description="saturation of the control current |i| (&gt; 0, at most actuator.biasCurrent); the integral is frozen while it saturates (anti-windup)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0" max="10000" start="5"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="amb1.feedForwardFy" valueReference="12" description="static feed-forward force at AMB1 in +y (gravity compensation; the integral removes what it misses)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-1e7" max="1e7" start="0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="amb2.feedForwardFy" valueReference="13" description="static feed-forward force at AMB2 in +y (gravity compensation)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-1e7" max="1e7" start="0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="powerFail.time" valueReference="14" description="time of the power failure: from the first communication point at or after it the command is off (latched); negative: never by time (the input powerFail can still raise it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" displayUnit="ms" start="-1"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="powerFail.decayTime" valueReference="15" description="after the power failure the currents and forces decay from their values at the failure as exp(-(t - t_fail)/decayTime), the law of RotorDrop&apos;s drop.decayTime; 0: off at once" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" displayUnit="ms" min="0" max="1000" start="0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="loop.stiffness" valueReference="16" description="static loop stiffness per bearing and axis, k_i kp - k_s (the rotor&apos;s support stiffness seen by slow motions; must be &gt; 0 to levitate)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="loop.damping" valueReference="17" description="loop damping per bearing and axis at low frequency, k_i kd" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="amb1.sensor.x" valueReference="18" description="rotor displacement along X at the AMB1 sensor plane" causality="input" variability="continuous">
      <Real unit="m" displayUnit="um" start="0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="amb1.sensor.y" valueReference="19" description="rotor displacement along Y (up) at the AMB1 sensor plane" causality="input" variability="continuous">
      <Real unit="m" displayUnit="um" start="0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="amb2.sensor.x" valueReference="20" description="rotor displacement along X at the AMB2 sensor plane" causality="input" variability="continuous">
      <Real unit="m" displayUnit="um" start="0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="amb2.sensor.y" valueReference="21" description="rotor displacement along Y (up) at the AMB2 sensor plane" causality="input" variability="continuous">
      <Real unit="m" displayUnit="um" start="0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="powerFail" valueReference="22" description="power failure: when true, from the next communication point the command is off (latched; see powerFail.decayTime)" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="amb1.Fx" valueReference="23" description="AMB1 force on the rotor along X, held over the sample period" causality="output" variability="discrete" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="amb1.Fy" valueReference="24" description="AMB1 force on the rotor along Y (up)" causality="output" variability="discrete" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="amb2.Fx" valueReference="25" description="AMB2 force on the rotor along X" causality="output" variability="discrete" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="amb2.Fy" valueReference="26" description="AMB2 force on the rotor along Y (up)" causality="output" variability="discrete" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="amb1.ix" valueReference="27" description="AMB1 control current along X (on top of the bias current)" causality="output" variability="discrete" initial="calculated">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="amb1.iy" valueReference="28" description="AMB1 control current along Y" causality="output" variability="discrete" initial="calculated">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="amb2.ix" valueReference="29" description="AMB2 control current along X" causality="output" variability="discrete" initial="calculated">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="amb2.iy" valueReference="30" description="AMB2 control current along Y" causality="output" variability="discrete" initial="calculated">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="saturated" valueReference="31" description="a control current was at its limit in the last sample" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="failed" valueReference="32" description="true once the power has failed (latching); wire it to RotorDrop&apos;s drop input" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
