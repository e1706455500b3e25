"""Writes the SSP (System Structure and Parameterization, SSP 1.0) of the RotorDrop + AMB controller
coupling: SystemStructure.ssd with both FMUs as components (resources/RotorDrop.fmu,
resources/AmbController.fmu), their connectors and connections, a system input `powerFail`
wired to RotorDrop's `drop`, and the scenario parameters as inline ParameterBindings.

Connections: RotorDrop amb{1,2}.sensor.{x,y} -> AmbController amb{1,2}.sensor.{x,y};
AmbController amb{1,2}.F{x,y} -> RotorDrop amb{1,2}.F{x,y}; powerFail -> RotorDrop drop.
RotorDrop's RB2 and RB1 outputs are declared as (unconnected) output connectors so that
fmpy.ssp.simulate_ssp records them.

Usage: python scripts/amb_ssp.py OUT.ssp [ROTORDROP_FMU [CONTROLLER_FMU]]  (scripts/amb_cosim.py
calls write_ssp itself.) The .ssp is generated into build/amb/, not committed.
"""
import os
import sys
import zipfile
from xml.sax.saxutils import quoteattr

SENSORS = ["amb1.sensor.x", "amb1.sensor.y", "amb2.sensor.x", "amb2.sensor.y"]
FORCES = ["amb1.Fx", "amb1.Fy", "amb2.Fx", "amb2.Fy"]
PLANT_OUT = ["rb2.rotor.x", "rb2.rotor.y", "rb2.contact.force", "rb1.contact.force"]


def _param(name, value):
    if isinstance(value, bool):
        return f'<ssv:Parameter name={quoteattr(name)}><ssv:Boolean value="{str(value).lower()}"/></ssv:Parameter>'
    if isinstance(value, int):
        # Enumerations (amb.mode) as their integer value: fmpy 0.3.32 sets them with int(value)
        return f'<ssv:Parameter name={quoteattr(name)}><ssv:Integer value="{value}"/></ssv:Parameter>'
    return f'<ssv:Parameter name={quoteattr(name)}><ssv:Real value="{float(value)!r}"/></ssv:Parameter>'


def _bindings(name, params):
    if not params:
        return ""
    ps = "\n".join("            " + _param(k, v) for k, v in params.items())
    return f"""      <ssd:ParameterBindings>
        <ssd:ParameterBinding>
          <ssd:ParameterValues>
            <ssv:ParameterSet version="1.0" name="{name}">
              <ssv:Parameters>
{ps}
              </ssv:Parameters>
            </ssv:ParameterSet>
          </ssd:ParameterValues>
        </ssd:ParameterBinding>
      </ssd:ParameterBindings>
"""


def _conn(name, kind, typ="Real"):
    return f'        <ssd:Connector name={quoteattr(name)} kind="{kind}"><ssc:{typ}/></ssd:Connector>'


def ssd_text(plant_params, ctrl_params, stop_time=0.075):
    ctrl_conns = [_conn(s, "input") for s in SENSORS] + [_conn(f, "output") for f in FORCES]
    plant_conns = ([_conn(f, "input") for f in FORCES] + [_conn("drop", "input", "Boolean")] +
                   [_conn(s, "output") for s in SENSORS] + [_conn(o, "output") for o in PLANT_OUT] +
                   [_conn("dropped", "output", "Boolean")])
    conns = ([("RotorDrop", s, "AmbController", s) for s in SENSORS] +
             [("AmbController", f, "RotorDrop", f) for f in FORCES])
    cx = "\n".join(f'    <ssd:Connection startElement="{a}" startConnector="{b}" endElement="{c}" endConnector="{d}"/>'
                   for a, b, c, d in conns)
    cx += '\n    <ssd:Connection startConnector="powerFail" endElement="RotorDrop" endConnector="drop"/>'
    nl = "\n"
    return f"""<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
    version="1.0" name="RotorDropAmb" generationTool="scripts/amb_ssp.py">
  <ssd:System name="RotorDropAmb" description="flexible rotor on AMBs (RotorDrop) with a decentralised PID AMB controller; power failure via powerFail">
    <ssd:Connectors>
      <ssd:Connector name="powerFail" kind="input"><ssc:Boolean/></ssd:Connector>
    </ssd:Connectors>
    <ssd:Elements>
      <ssd:Component name="AmbController" type="application/x-fmu-sharedlibrary" source="resources/AmbController.fmu">
      <ssd:Connectors>
{nl.join(ctrl_conns)}
      </ssd:Connectors>
{_bindings("controller", ctrl_params)}      </ssd:Component>
      <ssd:Component name="RotorDrop" type="application/x-fmu-sharedlibrary" source="resources/RotorDrop.fmu">
      <ssd:Connectors>
{nl.join(plant_conns)}
      </ssd:Connectors>
{_bindings("scenario", plant_params)}      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
{cx}
    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="{stop_time!r}"/>
</ssd:SystemStructureDescription>
"""


def write_ssp(out, plant_fmu, ctrl_fmu, plant_params=None, ctrl_params=None, stop_time=0.075):
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    tmp = out + ".tmp"
    with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", ssd_text(plant_params or {}, ctrl_params or {}, stop_time))
        z.write(plant_fmu, "resources/RotorDrop.fmu")
        z.write(ctrl_fmu, "resources/AmbController.fmu")
    os.replace(tmp, out)
    return out


if __name__ == "__main__":
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.dirname(os.path.dirname(here))  # scripts/amb/ → the repository
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "build", "amb", "RotorDropAmb.ssp")
    plant = sys.argv[2] if len(sys.argv) > 2 else os.environ.get("ROTORDROP_FMU", os.path.join(root, "target", "fmu", "RotorDrop.fmu"))
    sys.path.insert(0, here)
    import amb_cosim
    ctrl = sys.argv[3] if len(sys.argv) > 3 else amb_cosim.build_controller()
    print(write_ssp(out, plant, ctrl, amb_cosim.PLANT_PARAMS, {}))
