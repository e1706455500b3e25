//! The committed modelDescription.xml is the one the code generates, and the library exports
//! the 34 FMI 2.0 co-simulation functions.

mod common;

use rotordrop::fmi::model_description::model_description_of;
use rotordrop::fmi::models::KINDS;

#[test]
fn committed_model_descriptions_are_current() {
    for kind in KINDS {
        let path = common::root().join(kind.description_file);
        let committed = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(
            committed == model_description_of(kind),
            "{} is stale: regenerate it with\n    cargo run -p fmu-build -- --write-model-description\nand commit it",
            path.display()
        );
        assert!(committed.contains(&format!("guid=\"{}\"", kind.guid())));
    }
}

#[test]
fn library_exports_all_34_fmi2_functions_and_no_other_fmi2_symbol() {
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
}
