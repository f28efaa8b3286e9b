//! Loads the built shared library with dlopen, as an FMI host does, and runs the paper's
//! scenario through its fmi2 functions: the packager's proof that the FMU reproduces Section 3;
//! and WinchDrive through a current step.

use std::path::Path;

use cablecut::fmi2::types::fmi2Status;
use cablecut::fmi2::variables::table;
use fmi2_host::{Api, Instance, Library, Log};

/// The packager's self-check of CableCut: the paper run, and what it found against the paper.
pub fn cablecut_check(so: &Path, guid: &str) -> Result<String, String> {
    let s = paper_run(so, guid, 10.0, 0.01)?;
    let mut out =
        format!("paper scenario through the FMU's fmi2 functions (0 … 10 s, step 0.01 s, {} samples):\n", s.samples);
    match s.cut {
        Some((a, b)) => {
            out += &format!("  machining from t = {a:.2} s to {b:.2} s            (paper: 3.06 s to 6.94 s)\n")
        }
        None => out += "  no cut\n",
    }
    out += &format!(
        "  peak tension {:.1} N in wire[{}] at t = {:.2} s   (paper: about 2e4 N)\n",
        s.peak_tension, s.peak_wire, s.peak_time
    );
    out += &format!("  tensions feasible at every step: {}\n", s.all_feasible);
    out += &format!("  required breaking strength {:.1} N (x 3); recommended: {}", s.required_strength, s.recommended);
    Ok(out)
}

/// What the run found.
pub struct Summary {
    pub samples: usize,
    pub peak_tension: f64,
    pub peak_wire: i32,
    pub peak_time: f64,
    pub cut: Option<(f64, f64)>,
    pub all_feasible: bool,
    pub required_strength: f64,
    pub recommended: String,
}

/// Runs 0 … `stop` s with step `h` through the library at `path`.
pub fn paper_run(path: &Path, guid: &str, stop: f64, h: f64) -> Result<Summary, String> {
    let lib = Library::open(path)?;
    // SAFETY: an FMU's library; its fmi2 symbols have the signatures of FMI 2.0.
    let api = unsafe { Api::load(&lib)? };
    let vars = table();
    let vr = |name: &str| fmi2_host::vr(&vars, name);
    let fmu =
        Instance::instantiate(&api, "paper", guid, false, Log::counting()).ok_or("fmi2Instantiate returned NULL")?;
    let check = |what: &str, s: fmi2Status| {
        if s <= fmi2Status::fmi2Warning { Ok(()) } else { Err(format!("{what} returned status {}", s as i32)) }
    };
    check("fmi2SetupExperiment", fmu.setup(0.0, Some(stop)))?;
    check("fmi2EnterInitializationMode", fmu.enter_init())?;
    check("fmi2ExitInitializationMode", fmu.exit_init())?;
    let active = vr("cut.active");
    let feasible = vr("tensions.feasible");
    let mut summary = Summary {
        samples: 0,
        peak_tension: 0.0,
        peak_wire: 0,
        peak_time: 0.0,
        cut: None,
        all_feasible: true,
        required_strength: 0.0,
        recommended: String::new(),
    };
    let steps = (stop / h).round() as usize;
    for k in 0..=steps {
        let t = k as f64 * h;
        if k > 0 {
            check("fmi2DoStep", fmu.do_step((k - 1) as f64 * h, h))?;
        }
        let mut b = [0; 2];
        check("fmi2GetBoolean", fmu.get_booleans(&[active, feasible], &mut b))?;
        if b[0] == 1 {
            summary.cut = Some((summary.cut.map_or(t, |c| c.0), t));
        }
        summary.all_feasible &= b[1] == 1;
        summary.samples += 1;
    }
    let reals = [vr("tensions.peak"), vr("tensions.peakTime"), vr("wire.requiredBreakingStrength")];
    let mut out = [0.0; 3];
    check("fmi2GetReal", fmu.get_reals(&reals, &mut out))?;
    summary.peak_tension = out[0];
    summary.peak_time = out[1];
    summary.required_strength = out[2];
    let mut wire = [0];
    check("fmi2GetInteger", fmu.get_integers(&[vr("tensions.peakWire")], &mut wire))?;
    summary.peak_wire = wire[0];
    let (s, recommended) = fmu.strings(&[vr("wire.recommended")]);
    check("fmi2GetString", s)?;
    summary.recommended = recommended[0].clone().ok_or("fmi2GetString gave NULL")?;
    check("fmi2Terminate", fmu.terminate())?;
    Ok(summary)
}

/// The packager's self-check of WinchDrive: a torque step on drive[1] at rest and the paper's
/// peak (1078.6 N·m at 4.1 rad/s) on drive[2], read every T_s/16: the 63 % rise time against
/// 1/ω_c, the torques after 50 ms, and the energy balance from the outputs. Drive 2's step
/// starts at the voltage limit (K_p·19.6 A on top of 225 V back-EMF): after it the integrator
/// catches up with the electrical time constant L/R = 10 ms, so the check waits 5 L/R.
pub fn winch_drive_check(so: &Path, guid: &str) -> Result<String, String> {
    let lib = Library::open(so)?;
    // SAFETY: an FMU's library; its fmi2 symbols have the signatures of FMI 2.0.
    let api = unsafe { Api::load(&lib)? };
    let vars = winch_drive::variables::table();
    let vr = |name: &str| fmi2_host::vr(&vars, name);
    let fmu =
        Instance::instantiate(&api, "step", guid, false, Log::counting()).ok_or("fmi2Instantiate returned NULL")?;
    let check = |what: &str, s: fmi2Status| {
        if s == fmi2Status::fmi2OK { Ok(()) } else { Err(format!("{what} returned status {}", s as i32)) }
    };
    let stop = 0.05;
    check("fmi2SetupExperiment", fmu.setup(0.0, Some(stop)))?;
    check("fmi2EnterInitializationMode", fmu.enter_init())?;
    let demands = [(800.0, 0.0), (1078.6, 4.1)];
    for (k, (torque, speed)) in demands.iter().enumerate() {
        check("fmi2SetReal", fmu.set_reals(&[vr(&format!("drive[{}].torqueDemand", k + 1))], &[*torque]))?;
        check("fmi2SetReal", fmu.set_reals(&[vr(&format!("drive[{}].speed", k + 1))], &[*speed]))?;
    }
    check("fmi2ExitInitializationMode", fmu.exit_init())?;
    let mut p = [0.0; 5];
    let names = ["drive.bandwidth", "drive.controlPeriod", "motor.inductance", "motor.torqueConstant", "gear.ratio"];
    check("fmi2GetReal", fmu.get_reals(&names.map(vr), &mut p))?;
    let [bandwidth, period, inductance, kt, ratio] = p;
    let h = period / 16.0;
    let target = demands[0].0 / (ratio * kt);
    let current = vr("drive[1].current");
    let (mut t63, mut last) = (None, 0.0);
    let steps = (stop / h).round() as usize;
    for k in 0..steps {
        check("fmi2DoStep", fmu.do_step(k as f64 * h, h))?;
        let mut i = [0.0];
        check("fmi2GetReal", fmu.get_reals(&[current], &mut i))?;
        let level = (1.0 - (-1.0f64).exp()) * target;
        if t63.is_none() && i[0] >= level {
            t63 = Some((k as f64 + (level - last) / (i[0] - last)) * h);
        }
        last = i[0];
    }
    let t63 = t63.ok_or("drive[1] never reached 63 % of its reference")?;
    let design = 1.0 / (std::f64::consts::TAU * bandwidth);
    let mut out = format!(
        "current loop step through the FMU's fmi2 functions (0 … {stop} s, step T_s/16 = {:.3} us):\n",
        h * 1e6
    );
    out += &format!(
        "  drive[1] 63 % rise time {:.1} us, design 1/omega_c {:.1} us ({:+.1} %: the current rises almost linearly within each held sample)\n",
        t63 * 1e6,
        design * 1e6,
        (t63 / design - 1.0) * 1e2
    );
    if (t63 / design - 1.0).abs() > 0.05 {
        return Err(format!("63 % rise time {t63} s, design {design} s"));
    }
    for (k, (torque, speed)) in demands.iter().enumerate() {
        let w = k + 1;
        let outs = ["torque", "current", "voltage", "energy", "mechanicalEnergy", "copperLoss"]
            .map(|n| vr(&format!("drive[{w}].{n}")));
        let mut v = [0.0; 6];
        check("fmi2GetReal", fmu.get_reals(&outs, &mut v))?;
        let [t, i, u, electrical, mechanical, copper] = v;
        let residual = electrical - mechanical - copper - 0.5 * inductance * i * i;
        out += &format!(
            "  drive[{w}]: demand {torque} N.m at {speed} rad/s -> torque {t:.3} N.m, {i:.3} A, {u:.1} V; energy balance residual {:.1e} of {electrical:.3} J\n",
            residual / electrical.abs()
        );
        if (t - torque).abs() > 1e-3 * torque || residual.abs() > 1e-9 * electrical.abs() {
            return Err(format!("drive[{w}]: torque {t} N.m for {torque}, energy residual {residual} J"));
        }
    }
    check("fmi2Terminate", fmu.terminate())?;
    Ok(out.trim_end().to_owned())
}
