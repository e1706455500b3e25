//! Packages `target/fmu/RotorDrop.fmu`.
//!
//! `cargo run -p fmu-build --release` builds the release cdylib (`cargo build --release --lib -p
//! rotordrop`), checks that it resolves all 34 fmi2 functions, and writes the archive with
//! `modelDescription.xml` (generated from the variable table), `binaries/linux64/RotorDrop.so`,
//! `resources/` (every file of the repository's `resources/rotors/`) and
//! `documentation/index.html`.
//!
//! Options: `--write-model-description` regenerates the committed
//! `modelDescription/modelDescription.xml` and exits; `--no-build` packages the library already
//! built; `--out PATH` writes the FMU elsewhere.

mod doc;
mod zip;

use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

use rotordrop::fmi::model_description::model_description;
use rotordrop::fmi::{FMI2_CS_FUNCTIONS, MODEL_IDENTIFIER};

fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("fmu-build is in the workspace")
        .to_path_buf()
}

fn target_dir(root: &Path) -> PathBuf {
    match std::env::var_os("CARGO_TARGET_DIR") {
        Some(d) => {
            let d = PathBuf::from(d);
            if d.is_absolute() {
                d
            } else {
                root.join(d)
            }
        }
        None => root.join("target"),
    }
}

fn build_library(root: &Path) -> Result<(), String> {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let status = Command::new(cargo)
        .current_dir(root)
        .args(["build", "--release", "--lib", "-p", "rotordrop"])
        .status()
        .map_err(|e| format!("cannot run cargo: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("cargo build --release --lib failed ({status})"))
    }
}

fn check_exports(lib: &Path) -> Result<(), String> {
    // SAFETY: loading our own freshly built library; it has no load-time side effects.
    let l = unsafe { libloading::Library::new(lib) }
        .map_err(|e| format!("cannot load {}: {e}", lib.display()))?;
    let missing: Vec<&str> = FMI2_CS_FUNCTIONS
        .iter()
        .copied()
        .filter(|f| unsafe { l.get::<*const ()>(f.as_bytes()) }.is_err())
        .collect();
    if missing.is_empty() {
        Ok(())
    } else {
        Err(format!("{} does not export {missing:?}", lib.display()))
    }
}

fn run() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let root = workspace_root();
    let xml = model_description();
    if args.iter().any(|a| a == "--write-model-description") {
        let p = root.join("modelDescription/modelDescription.xml");
        std::fs::create_dir_all(p.parent().unwrap()).map_err(|e| e.to_string())?;
        std::fs::write(&p, &xml).map_err(|e| format!("{}: {e}", p.display()))?;
        println!("wrote {}", p.display());
        return Ok(());
    }
    if !args.iter().any(|a| a == "--no-build") {
        build_library(&root)?;
    }
    let target = target_dir(&root);
    let lib = target.join("release").join("librotordrop.so");
    check_exports(&lib)?;
    let so = std::fs::read(&lib).map_err(|e| format!("{}: {e}", lib.display()))?;

    let mut z = zip::ZipWriter::default();
    z.file("modelDescription.xml", xml.as_bytes(), false);
    z.dir("binaries/");
    z.dir("binaries/linux64/");
    z.file(
        &format!("binaries/linux64/{MODEL_IDENTIFIER}.so"),
        &so,
        true,
    );
    z.dir("resources/");
    let rotors = root.join("resources/rotors");
    let mut files: Vec<PathBuf> = match std::fs::read_dir(&rotors) {
        Ok(rd) => rd
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.is_file())
            .collect(),
        Err(_) => Vec::new(),
    };
    files.sort();
    for f in &files {
        let name = f
            .file_name()
            .and_then(|n| n.to_str())
            .ok_or_else(|| format!("{}: name is not UTF-8", f.display()))?;
        let data = std::fs::read(f).map_err(|e| format!("{}: {e}", f.display()))?;
        z.file(&format!("resources/{name}"), &data, false);
    }
    z.dir("documentation/");
    z.file(
        "documentation/index.html",
        doc::index_html().as_bytes(),
        false,
    );

    let out = match args.iter().position(|a| a == "--out") {
        Some(i) => PathBuf::from(args.get(i + 1).ok_or("--out needs a path")?),
        None => target.join("fmu").join(format!("{MODEL_IDENTIFIER}.fmu")),
    };
    if let Some(d) = out.parent() {
        std::fs::create_dir_all(d).map_err(|e| format!("{}: {e}", d.display()))?;
    }
    std::fs::write(&out, z.finish()).map_err(|e| format!("{}: {e}", out.display()))?;
    println!("wrote {} ({} resource files)", out.display(), files.len());
    Ok(())
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("fmu-build: {e}");
            ExitCode::FAILURE
        }
    }
}
