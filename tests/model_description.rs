//! The committed modelDescription.xml is the one the code generates, and the library exports
//! the 34 FMI 2.0 co-simulation functions.

mod common;

use rotordrop::fmi::model_description::description_of;
use rotordrop::fmi::models::KINDS;

#[test]
fn committed_model_descriptions_are_current() {
    let flavours = KINDS
        .iter()
        .flat_map(|k| std::iter::once(k.fmi2()).chain(k.fmi3()));
    let mut n = 0;
    for f in flavours {
        let path = common::root().join(f.description_file());
        let committed = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(
            committed == description_of(f),
            "{} is stale: regenerate it with\n    cargo run -p fmu-build -- --write-model-description\nand commit it",
            path.display()
        );
        assert!(committed.contains(&format!("=\"{}\"", f.token())));
        n += 1;
    }
    assert_eq!(n, 3, "RotorDrop (FMI 2 and 3) and AmbController");
}

#[test]
fn library_exports_the_34_fmi2_and_the_75_fmi3_functions_and_no_other_fmi_symbol() {
    let lib = common::library_path();
    let out = std::process::Command::new("nm")
        .args(["-D", "--defined-only"])
        .arg(&lib)
        .output()
        .expect("nm (binutils) is needed for this test");
    assert!(out.status.success(), "nm failed on {}", lib.display());
    let text = String::from_utf8_lossy(&out.stdout);
    let exported: Vec<&str> = text
        .lines()
        .filter_map(|l| l.split_whitespace().nth(2))
        .filter(|s| s.starts_with("fmi2"))
        .collect();
    for f in rotordrop::fmi::FMI2_CS_FUNCTIONS {
        assert!(
            exported.contains(&f),
            "{f} not exported by {}",
            lib.display()
        );
    }
    assert_eq!(exported.len(), 34, "unexpected fmi2 symbols: {exported:?}");
    let exported3: Vec<&str> = text
        .lines()
        .filter_map(|l| l.split_whitespace().nth(2))
        .filter(|s| s.starts_with("fmi3"))
        .collect();
    let expected3 = rotordrop::fmi::fmi3_functions();
    // fmi3Functions.h declares 75 functions; all are exported, unsupported ones answer fmi3Error.
    assert_eq!(expected3.len(), 75);
    for f in &expected3 {
        assert!(
            exported3.contains(f),
            "{f} not exported by {}",
            lib.display()
        );
    }
    assert_eq!(
        exported3.len(),
        75,
        "unexpected fmi3 symbols: {exported3:?}"
    );
}
