//! A model's `modelDescription.xml` generated from its variable table ([`super::variables`]) and
//! its [`ModelKind`], and the GUID as a hash of that text. One generator for every model.
//!
//! The text is deterministic (table order; no `generationDateAndTime`: the attribute is optional
//! in FMI 2.0, and a fixed fake date would claim what is not true), so the committed copy
//! at `modelDescription/modelDescription.xml` can be compared with a fresh generation by a test.
//! The GUID is a 128-bit FNV-1a hash of the description generated with an empty `guid`: any
//! change of a name, unit, start value, type or order yields a new GUID, which the binary checks
//! in `fmi2Instantiate`.
//!
//! Reals are written in Rust's shortest round-trip form (at most 17 significant digits, parsed
//! back to the same `f64`); non-finite values are never written (none exist in the tables: a
//! unit test checks the starts, and `min`/`max` are `Option`s of finite bounds).

use std::fmt::Write;

use super::model::{Flavour, ModelKind, Version};
use super::models::ROTORDROP;
use super::variables::{
    display_unit, Causality, FmiType, Initial, Start, Variable, DISPLAY_UNITS, UNITS,
};
use super::LOG_CATEGORIES;

/// RotorDrop's `<DefaultExperiment>`: the paper's drop, 0.1 s; a 100 µs communication step (the paper's
/// figures resolve the bounces at that rate; the solver sub-steps at `solver.step` inside it).
pub const DEFAULT_START_TIME: f64 = 0.0;
pub const DEFAULT_STOP_TIME: f64 = 0.1;
pub const DEFAULT_STEP_SIZE: f64 = 1e-4;

/// Escapes text for an XML attribute value.
pub fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            '\n' => out.push_str("&#10;"),
            c => out.push(c),
        }
    }
    out
}

/// A finite double in shortest round-trip form; panics on a non-finite value (a table bug that
/// the unit tests catch before any file is written).
pub fn real(x: f64) -> String {
    assert!(x.is_finite(), "non-finite value {x} in the variable table");
    if x == 0.0 {
        "0".to_string()
    } else if (1e-4..1e7).contains(&x.abs()) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// The attributes of a variable's type, FMI 2 and FMI 3 alike: declaredType, unit, displayUnit,
/// min, max and start (a String's start only when `string_start` is true: FMI 3 writes it as a
/// `<Start>` element).
fn type_attributes(out: &mut String, v: &Variable, string_start: bool) {
    if let FmiType::Enumeration(ty) = v.ty {
        let _ = write!(out, " declaredType=\"{}\"", escape(ty.name));
    }
    if !v.unit.is_empty() {
        let _ = write!(out, " unit=\"{}\"", escape(v.unit));
    }
    if !v.display_unit.is_empty() {
        let _ = write!(out, " displayUnit=\"{}\"", escape(v.display_unit));
    }
    let bound = |x: f64| match v.ty {
        FmiType::Integer | FmiType::UInt64 => format!("{}", x as i64),
        _ => real(x),
    };
    if let Some(min) = v.min {
        let _ = write!(out, " min=\"{}\"", bound(min));
    }
    if let Some(max) = v.max {
        let _ = write!(out, " max=\"{}\"", bound(max));
    }
    match &v.start {
        Some(Start::Real(x)) => {
            let _ = write!(out, " start=\"{}\"", real(*x));
        }
        Some(Start::Integer(i)) => {
            let _ = write!(out, " start=\"{i}\"");
        }
        Some(Start::UInt64(i)) => {
            let _ = write!(out, " start=\"{i}\"");
        }
        Some(Start::Boolean(b)) => {
            let _ = write!(out, " start=\"{b}\"");
        }
        Some(Start::String(s)) if string_start => {
            let _ = write!(out, " start=\"{}\"", escape(s));
        }
        Some(Start::String(_)) | None => {}
    }
}

fn variable_xml(out: &mut String, v: &Variable) {
    let _ = write!(
        out,
        "    <ScalarVariable name=\"{}\" valueReference=\"{}\" description=\"{}\" causality=\"{}\" variability=\"{}\"",
        escape(v.name),
        v.value_reference,
        escape(v.description),
        v.causality.as_str(),
        v.variability.as_str()
    );
    if let Some(initial) = v.initial {
        let _ = write!(out, " initial=\"{}\"", initial.as_str());
    }
    out.push_str(">\n      <");
    out.push_str(v.ty.element());
    type_attributes(out, v, true);
    out.push_str("/>\n    </ScalarVariable>\n");
}

/// The full modelDescription.xml text of an FMU with the given GUID (FMI 3: token).
fn generate_with_guid(flavour: Flavour, guid: &str) -> String {
    match flavour.version {
        Version::Fmi2 => generate2(flavour.kind, guid),
        Version::Fmi3 => generate3(flavour, guid),
    }
}

/// The `<UnitDefinitions>` of the units `vars` use, in the order of [`UNITS`], with the display
/// units used under each (FMI 2 and FMI 3 write them alike).
fn unit_definitions(out: &mut String, vars: &[Variable]) {
    out.push_str("  <UnitDefinitions>\n");
    for u in UNITS {
        if !vars.iter().any(|v| v.unit == u.name) {
            continue;
        }
        let _ = writeln!(out, "    <Unit name=\"{}\">", escape(u.name));
        if let Some(b) = u.base {
            out.push_str("      <BaseUnit");
            for (name, e) in [
                ("kg", b.kg),
                ("m", b.m),
                ("s", b.s),
                ("A", b.a),
                ("rad", b.rad),
            ] {
                if e != 0 {
                    let _ = write!(out, " {name}=\"{e}\"");
                }
            }
            out.push_str("/>\n");
        }
        for d in DISPLAY_UNITS.iter().filter(|d| d.unit == u.name) {
            if !vars
                .iter()
                .any(|v| v.unit == u.name && v.display_unit == d.name)
            {
                continue;
            }
            let _ = write!(
                out,
                "      <DisplayUnit name=\"{}\" factor=\"{}\"",
                escape(d.name),
                real(d.factor)
            );
            if d.offset != 0.0 {
                let _ = write!(out, " offset=\"{}\"", real(d.offset));
            }
            out.push_str("/>\n");
        }
        out.push_str("    </Unit>\n");
    }
    out.push_str("  </UnitDefinitions>\n");
}

/// `<LogCategories>` and `<DefaultExperiment>` (the same in FMI 2 and FMI 3).
fn categories_and_experiment(out: &mut String, kind: &ModelKind) {
    out.push_str("  <LogCategories>\n");
    for (name, desc) in LOG_CATEGORIES {
        let _ = writeln!(
            out,
            "    <Category name=\"{name}\" description=\"{}\"/>",
            escape(desc)
        );
    }
    out.push_str("  </LogCategories>\n");
    let [start, stop, step] = kind.default_experiment;
    let _ = writeln!(
        out,
        "  <DefaultExperiment startTime=\"{}\" stopTime=\"{}\" stepSize=\"{}\"/>",
        real(start),
        real(stop),
        real(step)
    );
}

/// The inputs an output depends on within a communication point (direct feedthrough), as the
/// variables themselves; every output not in `kind.feedthrough` depends on none.
pub fn feedthrough_inputs(
    kind: &ModelKind,
    vars: &'static [Variable],
    output: &str,
) -> Vec<&'static Variable> {
    match kind.feedthrough.iter().find(|(o, _)| *o == output) {
        None => Vec::new(),
        Some((_, inputs)) => inputs
            .iter()
            .map(|name| {
                vars.iter()
                    .find(|v| v.causality == Causality::Input && v.name == *name)
                    .unwrap_or_else(|| panic!("feedthrough input '{name}' is not an input"))
            })
            .collect(),
    }
}

/// The XML declaration and the `<fmiModelDescription ...>` start tag: `identity` holds the
/// version, name and GUID or token attributes, `extra` any attributes after the common ones.
fn header(kind: &ModelKind, identity: &str, extra: &str) -> String {
    let mut out = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        out,
        "<fmiModelDescription {identity} description=\"{}\" version=\"{}\" generationTool=\"rotordrop {} (src/fmi/model_description.rs)\" variableNamingConvention=\"structured\"{extra}>",
        escape(kind.description),
        env!("CARGO_PKG_VERSION"),
        env!("CARGO_PKG_VERSION"),
    );
    out
}

/// The `<Item>`s of an enumeration type (values from 1), each line starting with `indent`.
fn enumeration_items(out: &mut String, ty: &crate::sim::vars::EnumType, indent: &str) {
    for (i, (name, desc)) in ty.items.iter().enumerate() {
        let _ = writeln!(
            out,
            "{indent}<Item name=\"{}\" value=\"{}\" description=\"{}\"/>",
            escape(name),
            i + 1,
            escape(desc)
        );
    }
}

/// FMI 2.0's modelDescription.xml.
fn generate2(kind: &ModelKind, guid: &str) -> String {
    let vars = kind.variables();
    let id = kind.identifier();
    let mut out = header(
        kind,
        &format!("fmiVersion=\"2.0\" modelName=\"{id}\" guid=\"{guid}\""),
        " numberOfEventIndicators=\"0\"",
    );
    let _ = writeln!(
        out,
        "  <CoSimulation modelIdentifier=\"{id}\" needsExecutionTool=\"false\" canHandleVariableCommunicationStepSize=\"true\" canInterpolateInputs=\"false\" maxOutputDerivativeOrder=\"0\" canRunAsynchronuously=\"false\" canBeInstantiatedOnlyOncePerProcess=\"false\" canNotUseMemoryManagementFunctions=\"true\" canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"true\" providesDirectionalDerivative=\"false\"/>"
    );

    unit_definitions(&mut out, vars);

    let enum_types = kind.vocabulary.enum_types;
    if !enum_types.is_empty() {
        out.push_str("  <TypeDefinitions>\n");
    }
    for ty in enum_types {
        let _ = writeln!(out, "    <SimpleType name=\"{}\">", escape(ty.name));
        out.push_str("      <Enumeration>\n");
        enumeration_items(&mut out, ty, "        ");
        out.push_str("      </Enumeration>\n    </SimpleType>\n");
    }
    if !enum_types.is_empty() {
        out.push_str("  </TypeDefinitions>\n");
    }

    categories_and_experiment(&mut out, kind);

    out.push_str("  <ModelVariables>\n");
    for (i, v) in vars.iter().enumerate() {
        let _ = writeln!(out, "    <!-- index {} -->", i + 1);
        variable_xml(&mut out, v);
    }
    out.push_str("  </ModelVariables>\n");

    // Direct feedthrough: only the outputs listed in `kind.feedthrough` follow an input within a
    // communication point (RotorDrop: `dropped` follows `drop`); every other output changes
    // only through fmi2DoStep, so it depends on no input (dependencies="": without the
    // attribute a master would see an algebraic loop through the coupled FMU).
    out.push_str("  <ModelStructure>\n    <Outputs>\n");
    for v in outputs(kind) {
        let deps = feedthrough_inputs(kind, vars, v.name);
        if deps.is_empty() {
            let _ = writeln!(
                out,
                "      <Unknown index=\"{}\" dependencies=\"\"/>",
                v.index()
            );
        } else {
            let idx: Vec<String> = deps.iter().map(|d| d.index().to_string()).collect();
            let kinds = vec!["dependent"; idx.len()];
            let _ = writeln!(
                out,
                "      <Unknown index=\"{}\" dependencies=\"{}\" dependenciesKind=\"{}\"/>",
                v.index(),
                idx.join(" "),
                kinds.join(" ")
            );
        }
    }
    out.push_str("    </Outputs>\n    <InitialUnknowns>\n");
    for v in initial_unknowns(kind) {
        let _ = writeln!(out, "      <Unknown index=\"{}\"/>", v.index());
    }
    out.push_str("    </InitialUnknowns>\n  </ModelStructure>\n");
    out.push_str("</fmiModelDescription>\n");
    out
}

/// One variable of an FMI 3 model description: the element of its FMI 3 type, the common
/// attributes, and a `<Dimension>` for an array or a `<Start>` for a String.
fn variable_xml3(out: &mut String, v: &Variable) {
    let _ = write!(
        out,
        "    <{} name=\"{}\" valueReference=\"{}\" description=\"{}\" causality=\"{}\" variability=\"{}\"",
        v.ty.element3(),
        escape(v.name),
        v.value_reference,
        escape(v.description),
        v.causality.as_str(),
        v.variability.as_str()
    );
    if let Some(initial) = v.initial {
        let _ = write!(out, " initial=\"{}\"", initial.as_str());
    }
    type_attributes(out, v, false);
    match (&v.start, v.dimension) {
        (Some(Start::String(s)), _) => {
            let _ = writeln!(
                out,
                ">\n      <Start value=\"{}\"/>\n    </String>",
                escape(s)
            );
        }
        (_, Some(d)) => {
            let _ = writeln!(
                out,
                ">\n      <Dimension valueReference=\"{d}\"/>\n    </{}>",
                v.ty.element3()
            );
        }
        _ => out.push_str("/>\n"),
    }
}

/// FMI 3.0's modelDescription.xml: the same variables as FMI 2's (names, value references,
/// units, starts, causality, variability), in FMI 3's type names, plus the structural
/// parameters, arrays and the independent variable `time` that FMI 3 has and FMI 2 has not.
fn generate3(flavour: Flavour, token: &str) -> String {
    let kind = flavour.kind;
    let vars = flavour.variables();
    let id = flavour.identifier();
    let mut out = header(
        kind,
        &format!(
            "fmiVersion=\"3.0\" modelName=\"{}\" instantiationToken=\"{token}\"",
            kind.identifier()
        ),
        "",
    );
    // No event mode, no intermediate update, no early return, no clocks (README: FMI 3).
    let _ = writeln!(
        out,
        "  <CoSimulation modelIdentifier=\"{id}\" needsExecutionTool=\"false\" canBeInstantiatedOnlyOncePerProcess=\"false\" canGetAndSetFMUState=\"true\" canSerializeFMUState=\"true\" providesDirectionalDerivatives=\"false\" providesAdjointDerivatives=\"false\" providesPerElementDependencies=\"false\" canHandleVariableCommunicationStepSize=\"true\" maxOutputDerivativeOrder=\"0\" providesIntermediateUpdate=\"false\" mightReturnEarlyFromDoStep=\"false\" canReturnEarlyAfterIntermediateUpdate=\"false\" hasEventMode=\"false\" providesEvaluateDiscreteStates=\"false\"/>"
    );
    unit_definitions(&mut out, vars);
    let enum_types = kind.vocabulary.enum_types;
    if !enum_types.is_empty() {
        out.push_str("  <TypeDefinitions>\n");
        for ty in enum_types {
            let _ = writeln!(out, "    <EnumerationType name=\"{}\">", escape(ty.name));
            enumeration_items(&mut out, ty, "      ");
            out.push_str("    </EnumerationType>\n");
        }
        out.push_str("  </TypeDefinitions>\n");
    }
    categories_and_experiment(&mut out, kind);
    out.push_str("  <ModelVariables>\n");
    for v in vars {
        variable_xml3(&mut out, v);
    }
    out.push_str("  </ModelVariables>\n");
    out.push_str("  <ModelStructure>\n");
    for v in vars.iter().filter(|v| v.causality == Causality::Output) {
        let deps = feedthrough_inputs(kind, vars, v.name);
        if deps.is_empty() {
            let _ = writeln!(
                out,
                "    <Output valueReference=\"{}\" dependencies=\"\"/>",
                v.value_reference
            );
        } else {
            let vrs: Vec<String> = deps.iter().map(|d| d.value_reference.to_string()).collect();
            let kinds = vec!["dependent"; vrs.len()];
            let _ = writeln!(
                out,
                "    <Output valueReference=\"{}\" dependencies=\"{}\" dependenciesKind=\"{}\"/>",
                v.value_reference,
                vrs.join(" "),
                kinds.join(" ")
            );
        }
    }
    for v in vars.iter().filter(|v| match v.causality {
        Causality::Output => v.initial == Some(Initial::Calculated),
        Causality::CalculatedParameter => true,
        _ => false,
    }) {
        let _ = writeln!(
            out,
            "    <InitialUnknown valueReference=\"{}\"/>",
            v.value_reference
        );
    }
    out.push_str("  </ModelStructure>\n");
    out.push_str("</fmiModelDescription>\n");
    out
}

/// `<ModelStructure><Outputs>`: exactly the outputs, by index.
pub fn outputs(kind: &ModelKind) -> Vec<&'static Variable> {
    kind.variables()
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .collect()
}

/// `<ModelStructure><InitialUnknowns>` for co-simulation: the outputs with initial approx or
/// calculated, and all calculated parameters, sorted by index.
pub fn initial_unknowns(kind: &ModelKind) -> Vec<&'static Variable> {
    let mut v: Vec<&Variable> = kind
        .variables()
        .iter()
        .filter(|v| match v.causality {
            Causality::Output => v.initial == Some(Initial::Calculated),
            Causality::CalculatedParameter => true,
            _ => false,
        })
        .collect();
    v.sort_by_key(|v| v.index());
    v
}

/// 128-bit FNV-1a.
fn fnv1a_128(bytes: &[u8]) -> u128 {
    const OFFSET: u128 = 0x6c62272e07bb014262b821756295c58d;
    const PRIME: u128 = 0x0000000001000000000000000000013B;
    let mut h = OFFSET;
    for &byte in bytes {
        h ^= byte as u128;
        h = h.wrapping_mul(PRIME);
    }
    h
}

/// The GUID (FMI 3: instantiation token) of an FMU: `{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}`
/// from the hash of its description generated with an empty GUID (each model keeps it in static storage, see
/// [`super::model::model_statics`]).
pub fn compute_guid(flavour: Flavour) -> [u8; GUID_LEN] {
    let h = fnv1a_128(generate_with_guid(flavour, "").as_bytes());
    let x = format!("{h:032x}");
    let text = format!(
        "{{{}-{}-{}-{}-{}}}",
        &x[0..8],
        &x[8..12],
        &x[12..16],
        &x[16..20],
        &x[20..32]
    );
    let mut b = [0; GUID_LEN];
    b.copy_from_slice(text.as_bytes());
    b
}

/// `{` + 32 hex digits + 4 hyphens + `}`.
pub const GUID_LEN: usize = 38;

/// RotorDrop's GUID.
pub fn guid() -> &'static str {
    ROTORDROP.guid()
}

/// The modelDescription.xml text of `kind`'s FMI 2 FMU (what `fmu-build` writes and the
/// committed file must equal).
pub fn model_description_of(kind: &'static ModelKind) -> String {
    description_of(kind.fmi2())
}

/// The modelDescription.xml text of an FMU.
pub fn description_of(flavour: Flavour) -> String {
    generate_with_guid(flavour, flavour.token())
}

/// RotorDrop's modelDescription.xml text.
pub fn model_description() -> String {
    model_description_of(&ROTORDROP)
}

/// Unused-display-unit guard for the generator: each display unit referenced is defined.
pub fn undefined_display_units(kind: &ModelKind) -> Vec<String> {
    kind.variables()
        .iter()
        .filter(|v| !v.display_unit.is_empty() && display_unit(v.unit, v.display_unit).is_none())
        .map(|v| format!("{}: {} under {}", v.name, v.display_unit, v.unit))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reals_are_written_in_round_trip_form() {
        for x in [
            0.0,
            1.5e-5,
            crate::sim::vars::PAPER_SPEED,
            30.0 / std::f64::consts::PI,
            9.81,
            3e8,
            -2.5e-12,
            1e6,
        ] {
            assert_eq!(real(x).parse::<f64>().unwrap(), x, "{}", real(x));
        }
    }

    #[test]
    fn description_has_no_non_finite_number_and_a_stable_guid() {
        for kind in crate::fmi::models::KINDS {
            let xml = model_description_of(kind);
            for bad in ["NaN", "inf\"", "INF"] {
                assert!(!xml.contains(bad), "{bad} in modelDescription.xml");
            }
            assert_eq!(kind.guid().len(), 38);
            assert!(xml.contains(kind.guid()));
            assert!(undefined_display_units(kind).is_empty());
            // No fake generation date (issue 11): the optional attribute is left out.
            assert!(!xml.contains("generationDateAndTime"));
        }
        // Two models, two GUIDs (fmi2Instantiate tells them apart by it).
        assert_ne!(
            crate::fmi::models::KINDS[0].guid(),
            crate::fmi::models::KINDS[1].guid()
        );
    }

    #[test]
    fn initial_unknowns_are_outputs_plus_calculated_parameters_sorted() {
        for kind in crate::fmi::models::KINDS {
            let iu = initial_unknowns(kind);
            let n_out = outputs(kind).len();
            let n_calc = kind.vocabulary.calculated.len();
            assert_eq!(iu.len(), n_out + n_calc);
            assert!(iu.windows(2).all(|w| w[0].index() < w[1].index()));
        }
    }
}
