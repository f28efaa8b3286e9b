//! A stand-alone host for comparing CableCut's libraries across platforms.
//!
//! `fmu_trace run LIBRARY OUT` loads a CableCut library (`.so`, `.dll`) as a host does, runs
//! the paper's scenario (0 … 10 s, step 0.01 s, the start values) through its fmi2 functions
//! and writes every Real output at every communication point to OUT, one line per sample,
//! the values in Rust's shortest round-trip form.
//!
//! `fmu_trace compare A B TOLERANCE` reads two such files and fails unless they have the same
//! columns and samples and every value agrees within TOLERANCE relative (|a − b| ≤ tol ·
//! max(|a|, |b|, 1e-300); equal values, including both zero, always agree).
//!
//! .ci/run builds it for Linux and, cross-compiled, for Windows: the Windows build under Wine
//! runs the packaged `CableCut.dll`, the Linux build the packaged `CableCut.so`, and `compare`
//! holds the two to 1e-12.

use std::process::ExitCode;

use cablecut::fmi2::types::fmi2Status;
use cablecut::fmi2::variables::{Causality, Type, table};
use fmi2_host::{Api, Instance, Library, Log};

const STOP: f64 = 10.0;
const STEP: f64 = 0.01;

fn run(library: &str, out: &str) -> Result<String, String> {
    let lib = Library::open(library)?;
    // SAFETY: a CableCut library; its fmi2 symbols have the signatures of FMI 2.0.
    let api: Api = unsafe { Api::load(&lib)? };
    let vars = table();
    let outputs: Vec<_> = vars.iter().filter(|v| v.causality == Causality::Output && v.ty == Type::Real).collect();
    let vrs: Vec<u32> = outputs.iter().map(|v| v.vr).collect();
    let fmu = Instance::instantiate(&api, "trace", cablecut::fmi2::GUID, false, Log::counting())
        .ok_or("fmi2Instantiate returned NULL")?;
    let check = |what: &str, s: fmi2Status| {
        if s <= fmi2Status::fmi2Warning { Ok(()) } else { Err(format!("{what} returned status {}", s as i32)) }
    };
    check("fmi2SetupExperiment", fmu.setup(0.0, Some(STOP)))?;
    check("fmi2EnterInitializationMode", fmu.enter_init())?;
    check("fmi2ExitInitializationMode", fmu.exit_init())?;
    let mut text = String::from("time");
    for v in &outputs {
        text += "\t";
        text += &v.name;
    }
    text += "\n";
    let steps = (STOP / STEP).round() as usize;
    for k in 0..=steps {
        if k > 0 {
            check("fmi2DoStep", fmu.do_step((k - 1) as f64 * STEP, STEP))?;
        }
        let (s, values) = fmu.reals(&vrs);
        check("fmi2GetReal", s)?;
        text += &format!("{:?}", k as f64 * STEP);
        for x in values {
            text += &format!("\t{x:?}");
        }
        text += "\n";
    }
    check("fmi2Terminate", fmu.terminate())?;
    std::fs::write(out, text).map_err(|e| format!("{out}: {e}"))?;
    Ok(format!("{library}: {} samples of {} Real outputs written to {out}", steps + 1, outputs.len()))
}

fn compare(a: &str, b: &str, tolerance: f64) -> Result<String, String> {
    let read = |p: &str| std::fs::read_to_string(p).map_err(|e| format!("{p}: {e}"));
    let (ta, tb) = (read(a)?, read(b)?);
    let (la, lb): (Vec<&str>, Vec<&str>) = (ta.lines().collect(), tb.lines().collect());
    if la.len() != lb.len() || la.first() != lb.first() {
        return Err(format!("{a} and {b} differ in their columns or number of samples"));
    }
    let columns: Vec<&str> = la[0].split('\t').collect();
    let (mut worst, mut at, mut values, mut identical) = (0.0f64, String::new(), 0usize, 0usize);
    for (row, (ra, rb)) in la.iter().zip(&lb).enumerate().skip(1) {
        for (col, (xa, xb)) in ra.split('\t').zip(rb.split('\t')).enumerate() {
            let parse = |s: &str| s.parse::<f64>().map_err(|e| format!("line {} column {col}: {e}", row + 1));
            let (x, y) = (parse(xa)?, parse(xb)?);
            values += 1;
            if x == y || (x.is_nan() && y.is_nan()) {
                identical += 1;
                continue;
            }
            let rel = (x - y).abs() / x.abs().max(y.abs()).max(1e-300);
            if rel.is_nan() || rel > worst {
                worst = if rel.is_nan() { f64::INFINITY } else { rel };
                at = format!("{} at line {} ({x:?} vs {y:?})", columns.get(col).unwrap_or(&"?"), row + 1);
            }
        }
    }
    let summary = format!(
        "{values} values, {identical} bit-identical; largest relative difference {worst:.1e}{}",
        if at.is_empty() { String::new() } else { format!(" in {at}") }
    );
    if worst > tolerance { Err(format!("{summary}: above {tolerance:e}")) } else { Ok(summary) }
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.iter().map(String::as_str).collect::<Vec<_>>()[..] {
        ["run", library, out] => run(library, out),
        ["compare", a, b, tol] => {
            tol.parse().map_err(|e| format!("tolerance {tol}: {e}")).and_then(|t| compare(a, b, t))
        }
        _ => Err("usage: fmu_trace run LIBRARY OUT | fmu_trace compare A B TOLERANCE".into()),
    };
    match result {
        Ok(msg) => {
            println!("{msg}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
