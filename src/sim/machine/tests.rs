//! Machine files: the paper's is exactly today's built-in model; precedence of the parameters over
//! the file; every consistency error naming both sides; the example machine's bearings against
//! hand calculations (K_tot, Eqs. 5-10; Stribeck's load share).

use std::f64::consts::PI;

use super::*;
use crate::physics::bearing::tests::{dry, hand_k_tot_of, solve_for_load};
use crate::rotor::BUILT_IN as ROTORS;
use crate::sim::vars::Value as P;

fn built_in(name: &str) -> Machine {
    let text = BUILT_IN.iter().find(|(n, _)| *n == name).unwrap().1;
    Machine::from_json_str(text).unwrap()
}

fn rotor(name: &str) -> RotorDescription {
    RotorDescription::from_json_str(ROTORS.iter().find(|(n, _)| *n == name).unwrap().1).unwrap()
}

fn paper() -> [BearingSetup; 2] {
    built_in("machine_paper.json")
        .resolve(&ParamValues::default(), &rotor("rotor_default.json"))
        .unwrap()
        .0
}

/// The paper's machine file with `edit` applied to its JSON.
fn edited(edit: impl FnOnce(&mut serde_json::Value)) -> Result<Machine, RotorError> {
    let text = BUILT_IN[0].1;
    let mut v: serde_json::Value = serde_json::from_str(text).unwrap();
    edit(&mut v);
    Machine::from_json_str(&v.to_string())
}

fn resolve_err(m: Machine) -> String {
    match m.resolve(&ParamValues::default(), &rotor("rotor_default.json")) {
        Ok(_) => panic!("accepted"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn the_paper_machine_is_table_2_and_the_paper_housings_to_the_bit() {
    // The default machine.file must give exactly the bearings the model had before machine
    // files (BallBearingSpec::rb1/rb2 with the parameters' defaults), so that the paper's drop
    // is unchanged bit for bit.
    let [a, b] = paper();
    for (setup, spec) in [(&a, BallBearingSpec::rb1()), (&b, BallBearingSpec::rb2())] {
        assert_eq!(setup.spec, spec);
        assert_eq!(setup.housing, Housing::isotropic(5.0, 3e8, 5000.0));
        assert_eq!(setup.air_gap.to_bits(), 300e-6f64.to_bits());
    }
}

#[test]
fn a_set_parameter_wins_over_the_file_and_an_rb_parameter_over_the_shared_one() {
    let m = built_in("machine_testrig.json");
    let r = rotor("rotor_testrig.json");
    let base = m.resolve(&ParamValues::default(), &r).unwrap().0;
    // The file's values when nothing is set: unequal housings, per-axis stiffness.
    assert_eq!(base[0].housing.stiffness, [1.5e8, 2.0e8]);
    assert_eq!(base[1].housing.damping, [6000.0, 8000.0]);
    assert_eq!(base[1].spec.damping, 300.0);
    // Set to its default value, a parameter changes nothing (an importer that writes every
    // start value must not replace the machine file); set to another value, it wins for both.
    let mut p = ParamValues::default();
    p.set("bearing.damping", P::Real(250.0)).unwrap();
    let s = m.resolve(&p, &r).unwrap().0;
    assert_eq!((s[0].spec.damping, s[1].spec.damping), (200.0, 300.0));
    p.set("bearing.damping", P::Real(260.0)).unwrap();
    let s = m.resolve(&p, &r).unwrap().0;
    assert_eq!((s[0].spec.damping, s[1].spec.damping), (260.0, 260.0));
    // rb2's own parameter wins over the shared one, for rb2 only.
    p.set("rb2.bearing.damping", P::Real(400.0)).unwrap();
    let s = m.resolve(&p, &r).unwrap().0;
    assert_eq!((s[0].spec.damping, s[1].spec.damping), (260.0, 400.0));
    // support.stiffness sets both directions of both housings.
    p.set("support.stiffness", P::Real(1e9)).unwrap();
    p.set("rb1.housing.mass", P::Real(2.0)).unwrap();
    let s = m.resolve(&p, &r).unwrap().0;
    assert_eq!(s[0].housing.stiffness, [1e9, 1e9]);
    assert_eq!(s[1].housing.stiffness, [1e9, 1e9]);
    assert_eq!((s[0].housing.mass, s[1].housing.mass), ([2.0; 2], [8.0; 2]));
    // The clearance: rb1's file class C3 (ISO 5753 group 3 at a 40 mm bore) until the shared
    // value is set.
    let c3 = ClearanceClass::C3.diametral_clearance(0.040).unwrap();
    assert_eq!(base[0].spec.diametral_clearance, c3);
    assert_eq!(base[1].spec.diametral_clearance, 20e-6);
    let mut p = ParamValues::default();
    p.set("bearing.clearance", P::Real(5e-6)).unwrap();
    let s = m.resolve(&p, &r).unwrap().0;
    assert_eq!(
        (s[0].spec.diametral_clearance, s[1].spec.diametral_clearance),
        (5e-6, 5e-6)
    );
}

#[test]
fn defaults_apply_to_parameters_not_set_and_unknown_ones_are_named() {
    let m = built_in("machine_testrig.json");
    let p = m.apply_defaults(&ParamValues::default()).unwrap();
    assert_eq!(p.string("rotor.file"), "rotor_testrig.json");
    assert!((p.real("speed.initial") - 20_000.0 * PI / 30.0).abs() < 1e-9);
    assert!(
        !p.is_set("speed.initial"),
        "a machine default is not a set parameter"
    );
    let mut mine = ParamValues::default();
    mine.set("speed.initial", P::Real(1000.0)).unwrap();
    assert_eq!(
        m.apply_defaults(&mine).unwrap().real("speed.initial"),
        1000.0
    );
    let bad = edited(|v| v["defaults"] = serde_json::json!({"speed.intial": 1.0})).unwrap();
    let e = bad
        .apply_defaults(&ParamValues::default())
        .unwrap_err()
        .to_string();
    assert!(e.contains("defaults.speed.intial"), "{e}");
}

#[test]
fn every_inconsistency_is_an_error_naming_both_sides() {
    // The journal: 300 um air gap on the 75 mm bore wants a 74.4 mm journal, the rotor has it;
    // 400 um wants 74.2 mm.
    let e = resolve_err(edited(|v| v["rb1"]["air_gap"] = serde_json::json!(400e-6)).unwrap());
    assert!(
        e.contains("74.400 mm") && e.contains("75.000 mm") && e.contains("74.200 mm"),
        "{e}"
    );
    // The ball and raceways between bore and outside diameter.
    let e = resolve_err(
        edited(|v| v["rb2"]["bearing"]["outside_diameter"] = serde_json::json!(0.085)).unwrap(),
    );
    assert!(
        e.contains("outer raceway") && e.contains("85.600 mm") && e.contains("85.000 mm"),
        "{e}"
    );
    let e = resolve_err(
        edited(|v| v["rb1"]["bearing"]["pitch_diameter"] = serde_json::json!(0.080)).unwrap(),
    );
    assert!(
        e.contains("inner raceway") && e.contains("74.400 mm") && e.contains("75.000 mm"),
        "{e}"
    );
    // The balls on the pitch circle: 60 balls of 5.6 mm need 336 mm, pi x 85 mm = 267 mm.
    let e = resolve_err(edited(|v| v["rb1"]["bearing"]["balls"] = serde_json::json!(60)).unwrap());
    assert!(
        e.contains("60 balls") && e.contains("336.000 mm") && e.contains("267.035 mm"),
        "{e}"
    );
    // Conformities and C0.
    let e = resolve_err(
        edited(|v| v["rb2"]["bearing"]["outer_conformity"] = serde_json::json!(0.5)).unwrap(),
    );
    assert!(
        e.contains("outer_conformity = 0.5") && e.contains("rb2"),
        "{e}"
    );
    let e = resolve_err(edited(|v| v["rb1"]["bearing"]["C0"] = serde_json::json!(0)).unwrap());
    assert!(
        e.contains("C0 = 0.0 N must be positive") && e.contains("rb1"),
        "{e}"
    );
    // An unknown key, with its path; a missing required key.
    let e = edited(|v| v["rb1"]["bearing"]["boer"] = serde_json::json!(0.075))
        .unwrap_err()
        .to_string();
    assert!(e.contains("rb1.bearing.boer"), "{e}");
    let e = edited(|v| {
        v["rb2"]["bearing"].as_object_mut().unwrap().remove("C0");
    })
    .unwrap_err()
    .to_string();
    assert!(e.contains("rb2.bearing.C0"), "{e}");
    let e = edited(|v| v["rb1"]["housing"]["stiffness"] = serde_json::json!([1e8]))
        .unwrap_err()
        .to_string();
    assert!(e.contains("rb1.housing.stiffness"), "{e}");
}

#[test]
fn the_example_bearings_have_the_hand_k_tot_and_stribeck_load_share() {
    let m = built_in("machine_testrig.json");
    let (s, _) = m
        .resolve(&ParamValues::default(), &rotor("rotor_testrig.json"))
        .unwrap();
    // K_tot by Eqs. (5)-(10) written out again with each bearing's own data (E = 208 GPa,
    // conformities 0.515/0.525 and 0.52/0.53, the clearance in use): the same formulas on
    // another code path, so agreement is to rounding; 0.5 % as for the paper's bearings.
    for b in &s {
        let sp = &b.spec;
        let hand = hand_k_tot_of(
            sp.pitch_diameter,
            sp.ball_radius,
            sp.diametral_clearance,
            sp.youngs_modulus,
            sp.poisson_ratio,
            [sp.conformity, sp.outer_conformity],
        );
        let model = dry(sp).stiffness();
        println!(
            "z = {}: K_tot {model:.4e} N/m^1.5, hand {hand:.4e}",
            sp.ball_count
        );
        assert!((model - hand).abs() < 0.005 * hand, "{model} vs {hand}");
    }
    // Stribeck, zero clearance, rigid rings: ball i at angle psi_i from the load carries
    // Q_0 cos^1.5(psi_i) where loaded (|psi_i| < 90 deg), and F = Q_0 sum cos^2.5(psi_i). With
    // 12 and 9 balls the discrete sum differs from the integral (4.37 F/z) by up to 10 %, so the
    // hand value is the sum itself, for a ball at the bottom and for two straddling it.
    for b in &s {
        let mut sp = b.spec;
        sp.diametral_clearance = 0.0;
        let bearing = dry(&sp);
        let z = sp.ball_count;
        let f = 2000.0;
        for offset in [0.0, PI / z as f64] {
            let cage = -0.5 * PI + offset;
            let angles = (0..z).map(|i| offset + 2.0 * PI * i as f64 / z as f64);
            let loaded: Vec<f64> = angles.map(|a| a.cos()).filter(|c| *c > 1e-12).collect();
            let sum: f64 = loaded.iter().map(|c| c.powf(2.5)).sum();
            let peak = loaded.iter().cloned().fold(0.0, f64::max).powf(1.5);
            let hand = f * peak / sum;
            let r = solve_for_load(&bearing, f, cage);
            println!("z = {z}, offset {offset:.3}: Q_max {:.2} N, Stribeck by hand {hand:.2} N ({:.3} F/z)", r.max_ball_load, hand / (f / z as f64));
            // Bisection to 1e-12 of the displacement and the same Hertz law: 0.1 %.
            assert!((r.max_ball_load - hand).abs() < 1e-3 * hand);
        }
    }
}

#[test]
fn a_machine_cannot_name_another_and_a_missing_file_names_the_parameter() {
    let bad = edited(|v| v["defaults"] = serde_json::json!({"machine.file": "x.json"})).unwrap();
    let e = bad
        .apply_defaults(&ParamValues::default())
        .unwrap_err()
        .to_string();
    assert!(e.contains("another machine"), "{e}");
    let mut p = ParamValues::default();
    p.set("machine.file", P::String("no_such_machine.json".into()))
        .unwrap();
    let e = Machine::load(&p, None).unwrap_err().to_string();
    assert!(
        e.contains("machine.file") && e.contains("no_such_machine.json"),
        "{e}"
    );
}

#[test]
fn file_values_stay_within_the_parameters_ranges_and_rb_defaults_are_refused() {
    for (edit, needle) in [
        (
            Box::new(|v: &mut serde_json::Value| {
                v["rb1"]["bearing"]["cage_mass"] = serde_json::json!(80.0)
            }) as Box<dyn FnOnce(&mut serde_json::Value)>,
            "bearing.cageMass",
        ),
        (
            Box::new(|v: &mut serde_json::Value| {
                v["rb2"]["bearing"]["density"] = serde_json::json!(0.01)
            }),
            "bearing.density",
        ),
        (
            Box::new(|v: &mut serde_json::Value| {
                v["rb1"]["housing"]["mass"] = serde_json::json!([5.0, 0.0])
            }),
            "housing.mass",
        ),
    ] {
        let e = resolve_err(edited(edit).unwrap());
        assert!(e.contains(needle) && e.contains("machine file"), "{e}");
    }
    let e = edited(|v| v["rb1"]["bearing"]["youngs_modulus"] = serde_json::json!(1e3))
        .unwrap_err()
        .to_string();
    assert!(e.contains("rb1.bearing.youngs_modulus"), "{e}");
    let bad = edited(|v| v["defaults"] = serde_json::json!({"rb1.housing.mass": 50.0})).unwrap();
    let e = bad
        .apply_defaults(&ParamValues::default())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("defaults.rb1.housing.mass") && e.contains("'rb1'"),
        "{e}"
    );
}

#[test]
fn a_set_air_gap_that_misses_the_journal_is_a_warning_not_an_error() {
    // A study of the air gap (contact.airGap set) keeps running on the paper's rotor: the
    // journal radius is bore/2 - gap (Eq. 22) as before machine files; the warning says so.
    let mut p = ParamValues::default();
    p.set("contact.airGap", P::Real(250e-6)).unwrap();
    let (s, w) = built_in("machine_paper.json")
        .resolve(&p, &rotor("rotor_default.json"))
        .unwrap();
    assert_eq!((s[0].air_gap, s[1].air_gap), (250e-6, 250e-6));
    assert_eq!(w.len(), 2, "{w:?}");
    assert!(
        w[0].contains("74.400 mm") && w[0].contains("74.500 mm") && w[0].contains("set parameter"),
        "{w:?}"
    );
    // From the file, the same mismatch is an error (every_inconsistency_... above).
}
