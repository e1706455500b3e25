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

use super::model::ModelKind;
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
        FmiType::Integer => format!("{}", x as i64),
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
        Some(Start::Boolean(b)) => {
            let _ = write!(out, " start=\"{b}\"");
        }
        Some(Start::String(s)) => {
            let _ = write!(out, " start=\"{}\"", escape(s));
        }
        None => {}
    }
    out.push_str("/>\n    </ScalarVariable>\n");
}

/// The full modelDescription.xml text of `kind` with the given GUID.
fn generate_with_guid(kind: &ModelKind, guid: &str) -> String {
    let vars = kind.variables();
    let id = kind.identifier();
    let mut out = String::new();
    out.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        out,
        "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"{id}\" guid=\"{guid}\" description=\"{}\" version=\"{}\" generationTool=\"rotordrop {} (src/fmi/model_description.rs)\" variableNamingConvention=\"structured\" numberOfEventIndicators=\"0\">",
        escape(kind.description),
        env!("CARGO_PKG_VERSION"),
        env!("CARGO_PKG_VERSION"),
    );
    let _ = writeln!(
        out,
        "  <CoSimulation modelIdentifier=\"{id}\" needsExecutionTool=\"false\" canHandleVariableCommunicationStepSize=\"true\" canInterpolateInputs=\"false\" maxOutputDerivativeOrder=\"0\" canRunAsynchronuously=\"false\" canBeInstantiatedOnlyOncePerProcess=\"false\" canNotUseMemoryManagementFunctions=\"true\" canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"true\" providesDirectionalDerivative=\"false\"/>"
    );

    // Units: those used, in the order of UNITS; display units used under each.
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

    let enum_types = kind.vocabulary.enum_types;
    if !enum_types.is_empty() {
        out.push_str("  <TypeDefinitions>\n");
    }
    for ty in enum_types {
        let _ = writeln!(out, "    <SimpleType name=\"{}\">", escape(ty.name));
        out.push_str("      <Enumeration>\n");
        for (i, (name, desc)) in ty.items.iter().enumerate() {
            let _ = writeln!(
                out,
                "        <Item name=\"{}\" value=\"{}\" description=\"{}\"/>",
                escape(name),
                i + 1,
                escape(desc)
            );
        }
        out.push_str("      </Enumeration>\n    </SimpleType>\n");
    }
    if !enum_types.is_empty() {
        out.push_str("  </TypeDefinitions>\n");
    }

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
    let index_of = |name: &str| {
        vars.iter()
            .find(|v| v.causality == Causality::Input && v.name == name)
            .map(|v| v.index().to_string())
            .unwrap_or_else(|| panic!("{id}: feedthrough input '{name}' is not an input"))
    };
    out.push_str("  <ModelStructure>\n    <Outputs>\n");
    for v in outputs(kind) {
        match kind.feedthrough.iter().find(|(o, _)| *o == v.name) {
            Some((_, inputs)) => {
                let deps: Vec<String> = inputs.iter().map(|i| index_of(i)).collect();
                let kinds = vec!["dependent"; deps.len()];
                let _ = writeln!(
                    out,
                    "      <Unknown index=\"{}\" dependencies=\"{}\" dependenciesKind=\"{}\"/>",
                    v.index(),
                    deps.join(" "),
                    kinds.join(" ")
                );
            }
            None => {
                let _ = writeln!(
                    out,
                    "      <Unknown index=\"{}\" dependencies=\"\"/>",
                    v.index()
                );
            }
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

/// The GUID of `kind`: `{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}` from the hash of its
/// description generated with an empty GUID (each model keeps it in static storage, see
/// [`super::model::model_statics`]).
pub fn compute_guid(kind: &ModelKind) -> [u8; GUID_LEN] {
    let h = fnv1a_128(generate_with_guid(kind, "").as_bytes());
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

/// The modelDescription.xml text of `kind` (what `fmu-build` writes and the committed file
/// must equal).
pub fn model_description_of(kind: &ModelKind) -> String {
    generate_with_guid(kind, kind.guid())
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
