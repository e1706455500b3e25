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
