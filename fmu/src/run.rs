//! Loads the built shared library with dlopen, as an FMI host does, and runs the paper's
//! scenario through its fmi2 functions: the packager's proof that the FMU reproduces Section 3;
//! and WinchDrive through a current step.

use std::path::Path;

use cablecut::fmi2::types::fmi2Status;
use cablecut::fmi2::variables::table;
use fmi2_export::Model;
use fmi2_host::{Api, Instance, Library, Log};
use platform_vibration::PlatformVibration;
use winch_drive::WinchDrive;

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

/// The packager's self-check of PlatformVibration, on the paper's K at t = 0 from
/// `cablecut::model`: (1) under a constant excitation the deviation settles to K⁻¹w (LU,
/// independent of the FMU's modal path); (2) undamped, a force along M φ₁ excites the
/// lowest mode alone, and its zero crossings give its frequency, against CableCut's
/// `stiffness::modes`.
pub fn platform_vibration_check(so: &Path, guid: &str) -> Result<String, String> {
    use cablecut::model::Simulation;
    use cablecut::model::math::Wrench;
    use cablecut::model::stiffness::analyze;
    use nalgebra::Vector3;
    use platform_vibration::variables::table;

    let sim = Simulation::<4>::paper();
    let start = sim.planned_tip(0.0);
    let step0 = sim.evaluate(0.0, &start, 4e8, &Wrench::zeros()).map_err(|e| e.to_string())?;
    let a = analyze(&sim.params, &step0).ok_or("no analysis at t = 0")?;
    let k = a.stiffness.total;
    let (mass, inertia) = (sim.params.machine.mass, sim.params.machine.inertia);
    let lib = Library::open(so)?;
    // SAFETY: an FMU's library; its fmi2 symbols have the signatures of FMI 2.0.
    let api = unsafe { Api::load(&lib)? };
    let vars = table();
    let vr = |name: &str| fmi2_host::vr(&vars, name);
    let check = |what: &str, s: fmi2Status| {
        if s == fmi2Status::fmi2OK { Ok(()) } else { Err(format!("{what} returned status {}", s as i32)) }
    };
    let k_names =
        ["stiffness.xx", "stiffness.xy", "stiffness.xphi", "stiffness.yy", "stiffness.yphi", "stiffness.phiphi"];
    let k_values = [k[(0, 0)], k[(0, 1)], k[(0, 2)], k[(1, 1)], k[(1, 2)], k[(2, 2)]];
    let dev = [vr("deviation.x"), vr("deviation.y"), vr("deviation.phi")];
    // Runs 0 … stop with step h under excitation w and damping ratio zeta; calls `each` with
    // (t, δq) at every communication point; returns δq and deviation.normal at the end.
    let run = |zeta: f64, w: Vector3<f64>, stop: f64, h: f64, each: &mut dyn FnMut(f64, Vector3<f64>)| {
        let fmu = Instance::instantiate(&api, "check", guid, false, Log::counting())
            .ok_or("fmi2Instantiate returned NULL")?;
        check("fmi2SetupExperiment", fmu.setup(0.0, Some(stop)))?;
        check("fmi2SetReal(platform.dampingRatio)", fmu.set_real(vr("platform.dampingRatio"), zeta))?;
        check("fmi2EnterInitializationMode", fmu.enter_init())?;
        check("fmi2ExitInitializationMode", fmu.exit_init())?;
        let inputs: Vec<u32> =
            k_names.iter().chain(&["excitation.Fx", "excitation.Fy", "excitation.Mz"]).map(|n| vr(n)).collect();
        let values: Vec<f64> = k_values.iter().copied().chain(w.iter().copied()).collect();
        check("fmi2SetReal(inputs)", fmu.set_reals(&inputs, &values))?;
        let steps = (stop / h).round() as usize;
        let mut q = [0.0; 3];
        for n in 0..steps {
            check("fmi2DoStep", fmu.do_step(n as f64 * h, h))?;
            check("fmi2GetReal", fmu.get_reals(&dev, &mut q))?;
            each((n + 1) as f64 * h, Vector3::from(q));
        }
        let mut normal = [0.0];
        check("fmi2GetReal", fmu.get_reals(&[vr("deviation.normal")], &mut normal))?;
        check("fmi2Terminate", fmu.terminate())?;
        Ok::<_, String>((Vector3::from(q), normal[0]))
    };

    // (1) The static deviation under a constant excitation.
    let w = Vector3::new(100.0, -200.0, 5.0);
    let exact = k.lu().solve(&w).ok_or("K is singular")?;
    let (settled, normal) = run(platform_vibration::model::DEFAULT_DAMPING_RATIO, w, 4.0, 1e-3, &mut |_, _| {})?;
    let static_error = (settled - exact).norm() / exact.norm();

    // (2) The lowest mode's free vibration, undamped, from rest under a force along M φ₁:
    // η₁(t) = (s/λ₁)(1 − cos ω₁t) about its static value s/λ₁.
    let mode = a.modes.modes[0];
    let m_phi = Vector3::new(mass, mass, inertia).component_mul(&mode.shape);
    let s = 1e3 / m_phi.norm();
    let (f_cablecut, static_eta) = (mode.frequency, s / mode.eigenvalue);
    let h = 1.0 / (f_cablecut * 40.0);
    let (mut crossings, mut last) = (Vec::new(), (0.0, -static_eta));
    run(0.0, m_phi * s, 40.0 / f_cablecut, h, &mut |t, q| {
        let y = m_phi.dot(&q) - static_eta;
        if (y > 0.0) != (last.1 > 0.0) {
            crossings.push(last.0 + (t - last.0) * last.1 / (last.1 - y));
        }
        last = (t, y);
    })?;
    let (first, end) = (crossings.first().copied().unwrap_or(0.0), crossings.last().copied().unwrap_or(0.0));
    let f_fmu = (crossings.len() as f64 - 1.0) / (2.0 * (end - first));
    let freq_error = (f_fmu - f_cablecut).abs() / f_cablecut;
    if !(static_error < 1e-9 && freq_error < 1e-3) {
        return Err(format!("static deviation error {static_error:.2e}, lowest frequency error {freq_error:.2e}"));
    }
    Ok(format!(
        "paper K at t = 0 through the FMU's fmi2 functions:\n  \
         excitation (100 N, -200 N, 5 N.m), zeta = {}: deviation after 4 s ({:.4e} m, {:.4e} m, {:.4e} rad), \
         K^-1 w by LU within {static_error:.1e} relative; deviation.normal {:.3} um\n  \
         lowest mode undamped, h = T/40: {f_fmu:.4} Hz from {} zero crossings, CableCut's stiffness::modes {f_cablecut:.4} Hz \
         (error {freq_error:.1e})",
        platform_vibration::model::DEFAULT_DAMPING_RATIO,
        settled.x,
        settled.y,
        settled.z,
        normal * 1e6,
        crossings.len()
    ))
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
    // A step from rest: de-energized drives, not the default settled start.
    check("fmi2SetBoolean(drive.startSettled)", fmu.set_boolean(vr("drive.startSettled"), false))?;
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

/// The packager's self-check of CableCut's FMI 3.0 library: the paper run through its fmi3
/// functions, the four tensions read as one array per step, against the paper's figures.
pub fn cablecut_fmi3_check(so: &Path, token: &str) -> Result<String, String> {
    let (_lib, api) = fmi3_library(so)?;
    let view = fmi3_export::View::new(cablecut::fmi2::variables::table().as_slice());
    let vr = |name: &str| view.find(name).map(|v| v.vr).ok_or(format!("no FMI 3.0 variable {name}"));
    let fmu = fmi3_host::Instance::instantiate(&api, "paper", token, false)
        .ok_or("fmi3InstantiateCoSimulation returned NULL")?;
    let (h, steps) = (0.01, 1000);
    check3("fmi3EnterInitializationMode", fmu.enter_init(0.0, Some(10.0)))?;
    check3("fmi3ExitInitializationMode", fmu.exit_init())?;
    let (tension, flags) = (vr("wire.tension")?, [vr("cut.active")?, vr("tensions.feasible")?]);
    let (mut peak, mut peak_at, mut cut, mut feasible) = ((0.0, 0), 0.0, None::<(f64, f64)>, true);
    for k in 0..=steps {
        let t = k as f64 * h;
        if k > 0 {
            let tc = (k - 1) as f64 * h;
            let (s, out) = fmu.do_step(tc, h);
            check3("fmi3DoStep", s)?;
            let stopped = out.terminate_simulation || out.early_return || out.event_handling_needed;
            if stopped || out.last_successful_time != tc + h {
                return Err(format!("fmi3DoStep to t = {t} s gave {out:?}"));
            }
        }
        let mut tau = [0.0; 4];
        check3("fmi3GetFloat64(wire.tension)", fmu.get_f64(&[tension], &mut tau))?;
        for (w, &x) in tau.iter().enumerate() {
            if x > peak.0 {
                (peak, peak_at) = ((x, w + 1), t);
            }
        }
        let mut b = [0u8; 2];
        check3("fmi3GetBoolean", fmu.get_bool(&flags, &mut b))?;
        if b[0] == 1 {
            cut = Some((cut.map_or(t, |c| c.0), t));
        }
        feasible &= b[1] == 1;
    }
    let mut running = [0.0];
    check3("fmi3GetFloat64(tensions.peak)", fmu.get_f64(&[vr("tensions.peak")?], &mut running))?;
    let (s, recommended) = fmu.get_string(vr("wire.recommended")?);
    check3("fmi3GetString", s)?;
    check3("fmi3Terminate", fmu.terminate())?;
    if running[0] != peak.0 || !feasible || !(1.8e4..=2.3e4).contains(&peak.0) {
        return Err(format!(
            "peak tension {} N (running maximum {} N), feasible throughout: {feasible}",
            peak.0, running[0]
        ));
    }
    let mut out = format!(
        "paper scenario through the FMU's fmi3 functions (0 … 10 s, step 0.01 s; all {} fmi3 functions exported):\n",
        fmi3_host::FUNCTIONS.len()
    );
    if let Some((a, b)) = cut {
        out += &format!("  machining from t = {a:.2} s to {b:.2} s\n");
    }
    out += &format!(
        "  peak tension {:.1} N in wire.tension[{}] at t = {peak_at:.2} s; feasible at every step; recommended: {}",
        peak.0,
        peak.1,
        recommended.unwrap_or_default()
    );
    Ok(out)
}

/// An FMI 3.0 library opened with dlopen, its [`fmi3_host::Api`], and all 75 functions of the
/// standard checked to be exported.
fn fmi3_library(so: &Path) -> Result<(fmi3_host::Library, fmi3_host::Api), String> {
    let lib = fmi3_host::Library::open(so)?;
    // SAFETY: an FMU's library; its fmi3 symbols have the signatures of FMI 3.0.
    let api = unsafe { fmi3_host::Api::load(&lib)? };
    for name in fmi3_host::FUNCTIONS {
        // SAFETY: only looked up, never called.
        unsafe { lib.symbol::<unsafe extern "C" fn()>(name) }?;
    }
    Ok((lib, api))
}

fn check3(what: &str, s: fmi3_export::types::fmi3Status) -> Result<(), String> {
    if s == fmi3_export::types::fmi3Status::fmi3OK {
        Ok(())
    } else {
        Err(format!("{what} returned status {}", s as i32))
    }
}

/// Runs model `M`'s FMI 3.0 library at `so` from 0 s in `steps` steps of `h`, with the
/// Float64 arrays or scalars `inputs` (by name) set before initialization; the values of the
/// Float64 variables `read` (by name) at the end.
fn fmi3_run<M: fmi2_export::Model>(
    so: &Path,
    token: &str,
    (steps, h): (usize, f64),
    inputs: &[(&str, &[f64])],
    read: &[&str],
) -> Result<Vec<Vec<f64>>, String> {
    let (_lib, api) = fmi3_library(so)?;
    let view = fmi3_export::View::new(M::variables());
    let var = |name: &str| view.find(name).ok_or(format!("no FMI 3.0 variable {name}"));
    let fmu = fmi3_host::Instance::instantiate(&api, "check", token, false)
        .ok_or("fmi3InstantiateCoSimulation returned NULL")?;
    check3("fmi3EnterInitializationMode", fmu.enter_init(0.0, Some(steps as f64 * h)))?;
    for (name, values) in inputs {
        check3(&format!("fmi3SetFloat64({name})"), fmu.set_f64(&[var(name)?.vr], values))?;
    }
    check3("fmi3ExitInitializationMode", fmu.exit_init())?;
    for k in 0..steps {
        let (s, out) = fmu.do_step(k as f64 * h, h);
        check3("fmi3DoStep", s)?;
        if out.terminate_simulation || out.early_return || out.last_successful_time != k as f64 * h + h {
            return Err(format!("fmi3DoStep at t = {} s gave {out:?}", k as f64 * h));
        }
    }
    let values = read
        .iter()
        .map(|name| {
            let v = var(name)?;
            let mut x = vec![0.0; v.len()];
            check3(&format!("fmi3GetFloat64({name})"), fmu.get_f64(&[v.vr], &mut x))?;
            Ok(x)
        })
        .collect::<Result<Vec<_>, String>>()?;
    check3("fmi3Terminate", fmu.terminate())?;
    Ok(values)
}

/// The packager's self-check of WinchDrive's FMI 3.0 library: the four drives' torque demands
/// as one array, from settled drives at rest, 50 ms at the default 1 ms step; each delivered
/// torque (one array) must settle on its demand.
pub fn winch_drive_fmi3_check(so: &Path, token: &str) -> Result<String, String> {
    let demand = [800.0, 1078.6, -500.0, 250.0];
    let speed = [0.0, 4.1, -2.0, 1.0];
    let out = fmi3_run::<WinchDrive>(
        so,
        token,
        (50, 1e-3),
        &[("drive.torqueDemand", &demand), ("drive.speed", &speed)],
        &["drive.torque", "drive.current"],
    )?;
    let (torque, current) = (&out[0], &out[1]);
    if torque.iter().zip(&demand).any(|(t, d)| (t - d).abs() > 1e-3 * d.abs()) {
        return Err(format!("drive.torque {torque:?} for the demands {demand:?}"));
    }
    Ok(format!(
        "torque demands through the FMU's fmi3 functions (all {} exported), one array of 4, 50 ms in 1 ms steps:\n  \
         drive.torque {torque:.3?} N.m for {demand:?}; drive.current {current:.3?} A",
        fmi3_host::FUNCTIONS.len()
    ))
}

/// The packager's self-check of PlatformVibration's FMI 3.0 library: under a constant
/// excitation with the start stiffness (the paper's K at t = 0) the deviation settles to the
/// same K⁻¹w its FMI 2.0 check finds, here against that K solved by LU.
pub fn platform_vibration_fmi3_check(so: &Path, token: &str) -> Result<String, String> {
    let table = platform_vibration::variables::table();
    let start = PlatformVibration::new();
    let names =
        ["stiffness.xx", "stiffness.xy", "stiffness.xphi", "stiffness.yy", "stiffness.yphi", "stiffness.phiphi"];
    let mut k = [0.0; 6];
    for (x, n) in k.iter_mut().zip(names) {
        let row = table.iter().find(|v| v.name == n).ok_or(format!("no variable {n}"))?;
        *x = start.get_real(row).ok_or(format!("no start value of {n}"))?;
    }
    let kk = nalgebra::Matrix3::new(k[0], k[1], k[2], k[1], k[3], k[4], k[2], k[4], k[5]);
    let w = nalgebra::Vector3::new(100.0, -200.0, 5.0);
    let exact = kk.lu().solve(&w).ok_or("the start K is singular")?;
    let out = fmi3_run::<PlatformVibration>(
        so,
        token,
        (4000, 1e-3),
        &[("excitation.Fx", &[w.x]), ("excitation.Fy", &[w.y]), ("excitation.Mz", &[w.z])],
        &["deviation.x", "deviation.y", "deviation.phi"],
    )?;
    let q = nalgebra::Vector3::new(out[0][0], out[1][0], out[2][0]);
    let error = (q - exact).norm() / exact.norm();
    if error.is_nan() || error >= 1e-9 {
        return Err(format!("deviation {q:?} after 4 s, K^-1 w = {exact:?} (relative error {error:.2e})"));
    }
    Ok(format!(
        "constant excitation through the FMU's fmi3 functions (all {} exported), 4 s in 1 ms steps:\n  \
         deviation ({:.4e} m, {:.4e} m, {:.4e} rad), K^-1 w by LU within {error:.1e} relative",
        fmi3_host::FUNCTIONS.len(),
        q.x,
        q.y,
        q.z
    ))
}
