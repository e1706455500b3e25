//! `rotordrop`: the command-line face of the model.
//!
//! - `rotordrop modes [--rotor FILE] [--json]`: mesh, mass properties, free–free frequencies;
//! - `rotordrop campbell [--rotor FILE] [--stiffness N/m] [--speeds rpm,rpm,…] [--count N] [--json]`;
//! - `rotordrop simulate --scenario FILE --out FILE.csv`: a scenario (parameter names → values) to CSV;
//! - `rotordrop bench [--json] [--quick]`: real-time factors of the paper's drop;
//! - `rotordrop critical-speed-map [--rotor FILE] [--kmin N/m] [--kmax N/m] [--points N] [--count N] [--json]`.
//!
//! CSV goes to stdout unless `--json` is given; errors go to stderr with exit code 2.

use std::process::ExitCode;

use rotordrop::rotor::{self, campbell, PlaneModes, RotorDescription, RotorModel};
use rotordrop::sim::runner::{self, Scenario};

const USAGE: &str = "usage:
  rotordrop modes [--rotor FILE] [--json]
  rotordrop campbell [--rotor FILE] [--stiffness N_PER_M] [--speeds RPM,RPM,...] [--count N] [--json]
  rotordrop critical-speed-map [--rotor FILE] [--kmin N_PER_M] [--kmax N_PER_M] [--points N] [--count N] [--json]
  rotordrop simulate [--scenario FILE] [--set NAME=VALUE]... [--out FILE.csv] [--resources DIR]
  rotordrop bench [--json] [--quick]
Without --rotor the default rotor (resources/rotors/rotor_default.json, built in) is used.";

/// Largest `--count` / `--points`: each sizes a result table (and an eigen-solution per point).
const MAX_COUNT: usize = 10_000;

/// Parsed `--key value` options and flags.
struct Args {
    opts: Vec<(String, Option<String>)>,
}

impl Args {
    fn parse(args: &[String], flags: &[&str], valued: &[&str]) -> Result<Self, String> {
        let mut opts = Vec::new();
        let mut i = 0;
        while i < args.len() {
            let a = &args[i];
            if flags.contains(&a.as_str()) {
                opts.push((a.clone(), None));
                i += 1;
            } else if valued.contains(&a.as_str()) {
                let v = args
                    .get(i + 1)
                    .ok_or_else(|| format!("option {a} needs a value"))?;
                opts.push((a.clone(), Some(v.clone())));
                i += 2;
            } else {
                return Err(format!("unknown argument '{a}'"));
            }
        }
        Ok(Self { opts })
    }

    fn flag(&self, name: &str) -> bool {
        self.opts.iter().any(|(k, _)| k == name)
    }

    fn value(&self, name: &str) -> Option<&str> {
        self.opts
            .iter()
            .rev()
            .find(|(k, _)| k == name)
            .and_then(|(_, v)| v.as_deref())
    }

    fn number(&self, name: &str, default: f64) -> Result<f64, String> {
        match self.value(name) {
            None => Ok(default),
            Some(s) => s
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| format!("option {name}: '{s}' is not a finite number")),
        }
    }

    fn count(&self, name: &str, default: usize) -> Result<usize, String> {
        match self.value(name) {
            None => Ok(default),
            Some(s) => match s.parse::<usize>() {
                Ok(n) if n <= MAX_COUNT => Ok(n),
                Ok(n) => Err(format!(
                    "option {name}: {n} is above the limit of {MAX_COUNT}"
                )),
                Err(_) => Err(format!("option {name}: '{s}' is not a whole number")),
            },
        }
    }

    /// The rotor of `--rotor` (or the default); `needs_stations` names the command if it needs
    /// the file's stations (the supports sit at rb1 and rb2).
    fn rotor(&self, needs_stations: Option<&str>) -> Result<RotorModel, String> {
        let desc = match self.value("--rotor") {
            Some(path) => RotorDescription::from_file(std::path::Path::new(path)),
            None => RotorDescription::from_json_str(rotor::DEFAULT_ROTOR_JSON),
        }
        .map_err(|e| e.to_string())?;
        if let Some(what) = needs_stations {
            desc.require_stations(what).map_err(|e| e.to_string())?;
        }
        RotorModel::new(&desc, 1).map_err(|e| e.to_string())
    }
}

fn json_list(v: &[f64]) -> serde_json::Value {
    serde_json::Value::Array(v.iter().map(|&x| serde_json::json!(x)).collect())
}

fn modes(args: &[String]) -> Result<(), String> {
    let a = Args::parse(args, &["--json"], &["--rotor"])?;
    let start = std::time::Instant::now();
    let model = a.rotor(None)?;
    let modes = PlaneModes::solve(&model).map_err(|e| e.to_string())?;
    let elapsed = start.elapsed().as_secs_f64();
    let f = modes.bending_frequencies_hz();
    let mp = model.mass_properties;
    if a.flag("--json") {
        let out = serde_json::json!({
            "name": model.description.name,
            "nodes": model.node_count(),
            "dofs": model.dof_count(),
            "flexible_modes_available": 2 * f.len(),
            "mass_kg": mp.mass,
            "center_of_mass_m": mp.center_of_mass,
            "polar_inertia_kg_m2": mp.polar_inertia,
            "diametral_inertia_kg_m2": mp.diametral_inertia,
            "length_m": model.description.length(),
            "free_free_hz": json_list(&f),
            "solve_seconds": elapsed,
        });
        println!("{out}");
    } else {
        println!("rotor: {}", model.description.name);
        println!(
            "nodes: {}  DOFs: {}  flexible modes available: {}",
            model.node_count(),
            model.dof_count(),
            2 * f.len()
        );
        println!("mass: {:.3} kg  Ip: {:.5} kg m^2  Id: {:.4} kg m^2 (about the centre of mass at z = {:.4} m)",
            mp.mass, mp.polar_inertia, mp.diametral_inertia, mp.center_of_mass);
        println!("free-free bending frequencies [Hz] (one per pair of planes):");
        for (i, x) in f.iter().enumerate() {
            println!("  {:2}  {:10.2}", i + 1, x);
        }
        println!("built and solved in {:.1} ms", elapsed * 1e3);
    }
    Ok(())
}

fn campbell_cmd(args: &[String]) -> Result<(), String> {
    let a = Args::parse(
        args,
        &["--json"],
        &["--rotor", "--stiffness", "--speeds", "--count"],
    )?;
    let model = a.rotor(Some("campbell"))?;
    let modes = PlaneModes::solve(&model).map_err(|e| e.to_string())?;
    let k = a.number("--stiffness", 3e8)?;
    if k < 0.0 {
        // A negative support stiffness makes rigid-body modes unstable (imaginary frequencies):
        // not a Campbell diagram.
        return Err(format!("option --stiffness: {k} N/m must not be negative"));
    }
    let count = a.count("--count", 4)?;
    let speeds_rpm: Vec<f64> = match a.value("--speeds") {
        None => (0..=20).map(|i| i as f64 * 1000.0).collect(),
        Some(s) => s
            .split(',')
            .map(|x| {
                x.trim()
                    .parse::<f64>()
                    .ok()
                    .filter(|v| v.is_finite() && *v >= 0.0)
                    .ok_or_else(|| format!("--speeds: '{x}' is not a finite speed >= 0 rpm"))
            })
            .collect::<Result<_, _>>()?,
    };
    let rad: Vec<f64> = speeds_rpm
        .iter()
        .map(|n| n * std::f64::consts::PI / 30.0)
        .collect();
    let res = campbell::campbell(&model, &modes, k, k, &rad, count);
    if a.flag("--json") {
        let rows: Vec<_> = res
            .iter()
            .zip(&speeds_rpm)
            .map(|(w, rpm)| {
                serde_json::json!({"speed_rpm": rpm, "forward_hz": json_list(&w.forward_hz),
                    "backward_hz": json_list(&w.backward_hz)})
            })
            .collect();
        println!(
            "{}",
            serde_json::json!({"support_stiffness_n_per_m": k, "rows": rows})
        );
    } else {
        let mut head = vec!["speed_rpm".to_string()];
        for i in 1..=count {
            head.push(format!("forward{i}_hz"));
            head.push(format!("backward{i}_hz"));
        }
        println!("{}", head.join(","));
        for (w, rpm) in res.iter().zip(&speeds_rpm) {
            let mut row = vec![format!("{rpm}")];
            for i in 0..count {
                row.push(
                    w.forward_hz
                        .get(i)
                        .map(|x| format!("{x:.6}"))
                        .unwrap_or_default(),
                );
                row.push(
                    w.backward_hz
                        .get(i)
                        .map(|x| format!("{x:.6}"))
                        .unwrap_or_default(),
                );
            }
            println!("{}", row.join(","));
        }
    }
    Ok(())
}

fn critical_speed_map(args: &[String]) -> Result<(), String> {
    let a = Args::parse(
        args,
        &["--json"],
        &["--rotor", "--kmin", "--kmax", "--points", "--count"],
    )?;
    let model = a.rotor(Some("critical-speed-map"))?;
    let modes = PlaneModes::solve(&model).map_err(|e| e.to_string())?;
    let kmin = a.number("--kmin", 1e5)?;
    let kmax = a.number("--kmax", 1e10)?;
    let points = a.count("--points", 51)?;
    let count = a.count("--count", 4)?;
    if !(kmin > 0.0 && kmax > kmin) || points < 2 {
        return Err("need 0 < --kmin < --kmax and --points >= 2".into());
    }
    let ks: Vec<f64> = (0..points)
        .map(|i| kmin * (kmax / kmin).powf(i as f64 / (points - 1) as f64))
        .collect();
    let rows: Vec<Vec<f64>> = ks
        .iter()
        .map(|&k| {
            campbell::supported_frequencies_hz(&model, &modes, k, k)
                .into_iter()
                .take(count)
                .collect()
        })
        .collect();
    if a.flag("--json") {
        let r: Vec<_> = ks
            .iter()
            .zip(&rows)
            .map(|(k, f)| serde_json::json!({"stiffness_n_per_m": k, "frequencies_hz": json_list(f)}))
            .collect();
        println!("{}", serde_json::json!({"rows": r}));
    } else {
        let head: Vec<String> = std::iter::once("stiffness_n_per_m".to_string())
            .chain((1..=count).map(|i| format!("f{i}_hz")))
            .collect();
        println!("{}", head.join(","));
        for (k, f) in ks.iter().zip(&rows) {
            let row: Vec<String> = std::iter::once(format!("{k:e}"))
                .chain(f.iter().map(|x| format!("{x:.6}")))
                .collect();
            println!("{}", row.join(","));
        }
    }
    Ok(())
}

/// Parses `NAME=VALUE` as JSON when it is JSON (numbers, true/false, quoted strings), else as a
/// string (enumeration items, file names).
fn set_value(
    scenario: &mut serde_json::Map<String, serde_json::Value>,
    kv: &str,
) -> Result<(), String> {
    let (k, v) = kv
        .split_once('=')
        .ok_or_else(|| format!("--set expects NAME=VALUE, got '{kv}'"))?;
    let value =
        serde_json::from_str(v).unwrap_or_else(|_| serde_json::Value::String(v.to_string()));
    scenario.insert(k.to_string(), value);
    Ok(())
}

fn simulate(args: &[String]) -> Result<(), String> {
    let mut sets = Vec::new();
    let mut rest = Vec::new();
    let mut i = 0;
    while i < args.len() {
        if args[i] == "--set" {
            sets.push(
                args.get(i + 1)
                    .ok_or("option --set needs NAME=VALUE")?
                    .clone(),
            );
            i += 2;
        } else {
            rest.push(args[i].clone());
            i += 1;
        }
    }
    let a = Args::parse(&rest, &["--quiet"], &["--scenario", "--out", "--resources"])?;
    let mut obj = match a.value("--scenario") {
        Some(path) => {
            let text = std::fs::read_to_string(path)
                .map_err(|e| format!("cannot read scenario '{path}': {e}"))?;
            match serde_json::from_str::<serde_json::Value>(&text) {
                Ok(serde_json::Value::Object(m)) => m,
                Ok(_) => return Err(format!("scenario '{path}' must be a JSON object")),
                Err(e) => {
                    return Err(format!(
                        "scenario '{path}': line {}, column {}: {e}",
                        e.line(),
                        e.column()
                    ))
                }
            }
        }
        None => serde_json::Map::new(),
    };
    for kv in &sets {
        set_value(&mut obj, kv)?;
    }
    let scenario =
        Scenario::from_json(&serde_json::Value::Object(obj)).map_err(|e| e.to_string())?;
    let resources = a.value("--resources").map(std::path::PathBuf::from);
    let start = std::time::Instant::now();
    let quiet = a.flag("--quiet");
    let mut last = 0.0;
    let (sim, hist) = runner::run(&scenario, resources.as_deref(), |f| {
        let el = start.elapsed().as_secs_f64();
        if !quiet && el > 2.0 && el - last > 1.0 {
            last = el;
            eprint!("\rsimulating: {:5.1} %  ({el:.0} s)", 100.0 * f);
        }
    })
    .map_err(|e| e.to_string())?;
    let wall = start.elapsed().as_secs_f64();
    if !quiet && last > 0.0 {
        eprintln!();
    }
    for w in sim.warnings() {
        eprintln!("warning: {w}");
    }
    match a.value("--out") {
        Some(path) => {
            let f =
                std::fs::File::create(path).map_err(|e| format!("cannot write '{path}': {e}"))?;
            let mut w = std::io::BufWriter::new(f);
            hist.write_csv(&mut w)
                .map_err(|e| format!("writing '{path}': {e}"))?;
        }
        None => hist
            .write_csv(&mut std::io::stdout().lock())
            .map_err(|e| e.to_string())?,
    }
    let span = scenario.run.stop_time - scenario.run.start_time;
    if !quiet {
        let st = sim.stats();
        eprintln!(
            "simulated {span} s in {wall:.3} s wall ({:.1}x real time), {} steps, {} rejected",
            span / wall.max(1e-12),
            st.steps,
            st.rejected
        );
    }
    Ok(())
}

fn bench(args: &[String]) -> Result<(), String> {
    let a = Args::parse(args, &["--json", "--quick"], &[])?;
    let report =
        rotordrop::sim::bench::run_benchmark(a.flag("--quick"), |line| eprintln!("{line}"))
            .map_err(|e| e.to_string())?;
    if a.flag("--json") {
        println!("{}", report.to_json());
    } else {
        print!("{}", report.to_text());
    }
    Ok(())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("modes") => modes(&args[1..]),
        Some("campbell") => campbell_cmd(&args[1..]),
        Some("critical-speed-map") => critical_speed_map(&args[1..]),
        Some("simulate") => simulate(&args[1..]),
        Some("bench") => bench(&args[1..]),
        Some("-h") | Some("--help") | Some("help") => {
            println!("{USAGE}");
            Ok(())
        }
        Some(other) => Err(format!("unknown command '{other}'\n{USAGE}")),
        None => Err(USAGE.to_string()),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("rotordrop: {e}");
            ExitCode::from(2)
        }
    }
}
