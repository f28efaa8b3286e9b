//! The FMI 3.0 counterpart of cablecut's examples/fmu_trace.rs, for comparing CableCut's FMI
//! 3.0 libraries across platforms.
//!
//! `fmu_trace_fmi3 run LIBRARY OUT` loads an FMI 3.0 CableCut library (`.so`, `.dll`) as a
//! host does, runs the paper's scenario (0 … 10 s, step 0.01 s, the start values) through its
//! fmi3 functions and writes every Float64 output at every communication point to OUT, in
//! fmu_trace's format (one line per sample, the values in Rust's shortest round-trip form), an
//! array as one column per element (`wire.tension[1]` …). `fmu_trace compare A B TOLERANCE`
//! compares two such files.
//!
//! .ci/run (7c) builds it for Linux and, cross-compiled, for Windows: the Windows build under
//! Wine runs the packaged FMI 3.0 `CableCut.dll` (binaries/x86_64-windows), the Linux build
//! the packaged `.so` (binaries/x86_64-linux), and `fmu_trace compare` holds the two to 1e-12.

use std::process::ExitCode;

use cablecut::fmi2::variables::{Causality, Type, table};
use fmi3_export::types::fmi3Status;
use fmi3_export::{Kind, View};
use fmi3_host::{Api, Instance, Library};

const STOP: f64 = 10.0;
const STEP: f64 = 0.01;

fn run(library: &str, out: &str) -> Result<String, String> {
    let lib = Library::open(library)?;
    // SAFETY: a CableCut FMI 3.0 library; its fmi3 symbols have the signatures of FMI 3.0.
    let api: Api = unsafe { Api::load(&lib)? };
    let rows = table();
    let view = View::new(&rows);
    let outputs: Vec<_> = view
        .iter()
        .filter(|v| {
            v.kind != Kind::Time && v.ty == Type::Real && rows[v.rows[0] as usize].causality == Causality::Output
        })
        .collect();
    let fmu = Instance::instantiate(&api, "trace", cablecut_fmi3::TOKEN, false)
        .ok_or("fmi3InstantiateCoSimulation returned NULL")?;
    let check = |what: &str, s: fmi3Status| {
        if s <= fmi3Status::fmi3Warning { Ok(()) } else { Err(format!("{what} returned status {}", s as i32)) }
    };
    check("fmi3EnterInitializationMode", fmu.enter_init(0.0, Some(STOP)))?;
    check("fmi3ExitInitializationMode", fmu.exit_init())?;
    let mut text = String::from("time");
    for v in &outputs {
        if v.kind == Kind::Array {
            for i in 1..=v.len() {
                text += &format!("\t{}[{i}]", v.name);
            }
        } else {
            text += &format!("\t{}", v.name);
        }
    }
    text += "\n";
    let vrs: Vec<u32> = outputs.iter().map(|v| v.vr).collect();
    let mut values = vec![0.0; outputs.iter().map(|v| v.len()).sum()];
    let steps = (STOP / STEP).round() as usize;
    for k in 0..=steps {
        if k > 0 {
            check("fmi3DoStep", fmu.do_step((k - 1) as f64 * STEP, STEP).0)?;
        }
        check("fmi3GetFloat64", fmu.get_f64(&vrs, &mut values))?;
        text += &format!("{:?}", k as f64 * STEP);
        for x in &values {
            text += &format!("\t{x:?}");
        }
        text += "\n";
    }
    check("fmi3Terminate", fmu.terminate())?;
    std::fs::write(out, text).map_err(|e| format!("{out}: {e}"))?;
    Ok(format!("{library}: {} samples of {} Float64 output values written to {out}", steps + 1, values.len()))
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.iter().map(String::as_str).collect::<Vec<_>>()[..] {
        ["run", library, out] => run(library, out),
        _ => Err("usage: fmu_trace_fmi3 run LIBRARY OUT (compare with fmu_trace compare)".into()),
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
