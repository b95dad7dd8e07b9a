//! `cosim info FMU`, `cosim simulate SCENARIO --output-dir DIR` and `cosim report DIR`.

use cosim::error::Error;
use cosim::fmu::Fmu;
use cosim::master::System;
use cosim::scenario::Scenario;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::atomic::{AtomicBool, Ordering};

static STOP: AtomicBool = AtomicBool::new(false);

extern "C" fn on_sigint(_: libc::c_int) {
    STOP.store(true, Ordering::Relaxed);
}

fn info(path: &Path) -> Result<(), Error> {
    let fmu = Fmu::load(path)?;
    let md = fmu.md();
    println!("model       {}", md.model_name);
    println!("description {}", md.description);
    println!("guid        {}", md.guid);
    println!(
        "identifier  {}",
        md.cs_model_identifier.clone().unwrap_or_default()
    );
    for causality in ["input", "output", "parameter"] {
        let vars: Vec<_> = md
            .variables
            .iter()
            .filter(|v| v.causality == causality)
            .collect();
        println!("\n{} {causality}s:", vars.len());
        for v in vars {
            println!(
                "  {:<16} {:?} [{}] {}",
                v.name,
                v.kind,
                v.unit.clone().unwrap_or_default(),
                v.description
            );
        }
    }
    Ok(())
}

fn simulate(scenario: &Path, out: &Path) -> Result<(), Error> {
    let s = Scenario::load(scenario)?;
    let mut sys = System::build(s, scenario)?;
    // SAFETY: installing a signal handler that only stores to an atomic.
    unsafe { libc::signal(libc::SIGINT, on_sigint as *const () as libc::sighandler_t) };
    let sum = sys.run(&scenario.display().to_string(), out, &STOP)?;
    for (name, t) in &sum.phases {
        println!("phase {name:<20} from t = {t:.3} s");
    }
    println!(
        "simulated {:.3} s in {:.2} s wall: {:.1} x real time; {:.1} % of the wall time outside the FMUs' doStep",
        sum.simulated,
        sum.wall,
        sum.simulated / sum.wall,
        100.0 * (1.0 - sum.in_fmus / sum.wall)
    );
    let io = |e: std::io::Error| Error::Io(format!("cannot write to {}: {e}", out.display()));
    let phases: String = sum
        .phases
        .iter()
        .map(|(n, t)| format!("\"{n}\",{t}\n"))
        .collect();
    std::fs::write(
        out.join("phases.csv"),
        format!("\"phase\",\"start\"\n{phases}"),
    )
    .map_err(io)?;
    std::fs::write(
        out.join("run.csv"),
        format!(
            "\"simulated\",\"wall\",\"in_fmus\"\n{},{},{}\n",
            sum.simulated, sum.wall, sum.in_fmus
        ),
    )
    .map_err(io)?;
    for p in &sum.outputs {
        println!("wrote {}", p.display());
    }
    Ok(())
}

fn report(dir: &Path) -> Result<(), Error> {
    for p in cosim::plots::paper_cycle(dir)? {
        println!("wrote {}", p.display());
    }
    let md = cosim::report::paper_cycle(dir)?;
    let path = dir.join("report.md");
    std::fs::write(&path, &md)
        .map_err(|e| Error::Io(format!("cannot write {}: {e}", path.display())))?;
    print!("{md}");
    println!("wrote {}", path.display());
    Ok(())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("info") if args.len() == 2 => info(Path::new(&args[1])),
        Some("simulate") if args.len() == 4 && args[2] == "--output-dir" => {
            simulate(Path::new(&args[1]), &PathBuf::from(&args[3]))
        }
        Some("report") if args.len() == 2 => report(Path::new(&args[1])),
        _ => {
            eprintln!(
                "usage: cosim info FMU\n       cosim simulate SCENARIO --output-dir DIR\n       cosim report DIR   (the paper cycle's figures and report.md from its recording)"
            );
            return ExitCode::from(2);
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("cosim: {e}");
            ExitCode::FAILURE
        }
    }
}
