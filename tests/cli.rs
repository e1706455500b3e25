//! The command-line tool refuses inputs that have no physical meaning (issue 11), with one line
//! naming the option and a non-zero exit, and accepts the valid ones.

use std::process::Command;

fn run(args: &[&str]) -> (i32, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_rotordrop"))
        .args(args)
        .output()
        .expect("run rotordrop");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn campbell_and_the_critical_speed_map_refuse_negative_or_non_finite_stiffness_and_speed() {
    for (args, what) in [
        (&["campbell", "--stiffness", "-1e6"][..], "--stiffness"),
        (&["campbell", "--stiffness", "inf"][..], "--stiffness"),
        (&["campbell", "--speeds", "0,-100"][..], "--speeds"),
        (&["campbell", "--speeds", "0,nan"][..], "--speeds"),
        (&["critical-speed-map", "--kmin", "-5"][..], "--kmin"),
        (&["critical-speed-map", "--kmax", "inf"][..], "--kmax"),
    ] {
        let (code, err) = run(args);
        assert_ne!(code, 0, "{args:?} was accepted");
        assert!(
            err.contains(what) && err.lines().count() == 1,
            "{args:?}: {err}"
        );
    }
    let (code, err) = run(&[
        "campbell",
        "--stiffness",
        "3e8",
        "--speeds",
        "0,15000",
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
}

#[test]
fn modes_reads_a_rotor_without_stations_and_campbell_says_it_needs_them() {
    let mut v: serde_json::Value =
        serde_json::from_str(rotordrop::rotor::DEFAULT_ROTOR_JSON).unwrap();
    v.as_object_mut().unwrap().remove("stations");
    let path =
        std::env::temp_dir().join(format!("rotordrop-no-stations-{}.json", std::process::id()));
    std::fs::write(&path, v.to_string()).unwrap();
    let p = path.to_str().unwrap();
    let (code, err) = run(&["modes", "--rotor", p, "--json"]);
    assert_eq!(code, 0, "{err}");
    let (code, err) = run(&["campbell", "--rotor", p]);
    assert_ne!(code, 0);
    assert!(
        err.contains("stations") && err.contains("campbell"),
        "{err}"
    );
    let _ = std::fs::remove_file(&path);
}
