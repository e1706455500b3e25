//! Build script: the cdylib exports the `fmi2*` functions and nothing else (Linux, GNU ld or
//! lld; other targets keep rustc's default export list).
//!
//! rustc's own version script exports every `#[no_mangle]` function of every crate, fmi-sys's
//! `callback_log` among them. `--exclude-libs=ALL` makes the symbols of the linked archives
//! (the dependencies' rlibs) local, and `exports.map` keeps only `fmi2*` global for the rest.

fn main() {
    let map = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src/link/exports.map");
    println!("cargo:rerun-if-changed={}", map.display());
    if std::env::var("CARGO_CFG_TARGET_OS").as_deref() == Ok("linux") {
        println!(
            "cargo:rustc-cdylib-link-arg=-Wl,--exclude-libs=ALL,--version-script={}",
            map.display()
        );
    }
}
