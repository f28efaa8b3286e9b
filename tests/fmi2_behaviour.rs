//! What the FMU computes through the FMI boundary: feedthrough, extrapolation of the
//! tool-path inputs, variable steps against the library, tunable parameters, infeasibility,
//! parameter checks at initialization, threads, Booleans and strings.

#[path = "support/fmu.rs"]
mod fmu;

use std::ffi::CStr;
use std::ptr::null;

use cablecut::fmi2::ffi::*;
use cablecut::fmi2::types::fmi2Status::*;
use cablecut::fmi2::types::*;
use cablecut::model::Simulation;
use cablecut::model::math::Wrench;
use fmu::{Fmu, assert_same_run, fsm};

const H: f64 = 0.01;

fn fmu(name: &str) -> Fmu {
    Fmu::instantiate(name).expect("instantiate")
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * a.abs().max(b.abs()).max(1.0)
}

fn tensions(f: &Fmu) -> [f64; 4] {
    std::array::from_fn(|i| f.get(&format!("wire[{}].tension", i + 1)))
}

const TIP: [&str; 9] = [
    "toolPath.x",
    "toolPath.y",
    "toolPath.phi",
    "toolPath.vx",
    "toolPath.vy",
    "toolPath.omega",
    "toolPath.ax",
    "toolPath.ay",
    "toolPath.alpha",
];

/// Sets the nine tool-path inputs: x, y, phi, vx, vy, omega, ax, ay, alpha.
fn set_tip(f: &Fmu, v: [f64; 9]) {
    for (name, x) in TIP.iter().zip(v) {
        assert_eq!(f.set(name, x), fmi2OK, "{name}");
    }
}

fn planned(sim: &Simulation<4>, t: f64) -> [f64; 9] {
    let p = sim.planned_tip(t);
    [p.pos.x, p.pos.y, p.phi, p.vel.x, p.vel.y, p.omega, p.acc.x, p.acc.y, p.alpha]
}

// ---------------------------------------------------------------------------------------
// Feedthrough and extrapolation (path.source = 1)

/// Outputs read after fmi2SetReal on inputs reflect the new inputs at the same time,
/// without a step: moving toolPath.x moves tool.x (and the platform) at once.
#[test]
fn outputs_reflect_inputs_set_without_a_step() {
    let sim = Simulation::paper();
    let f = fmu("feedthrough");
    assert_eq!(f.set_int("path.source", 1), fmi2OK);
    set_tip(&f, planned(&sim, 0.0));
    f.drive_to(fsm::INITIALIZATION_MODE);
    let x0 = f.get("tool.x");
    assert_eq!(x0, sim.planned_tip(0.0).pos.x, "in InitializationMode, too");
    assert_eq!(f.set("toolPath.x", x0 + 0.002), fmi2OK);
    assert_eq!(f.get("tool.x"), x0 + 0.002);
    assert!(f.exit_init() <= fmi2Warning);
    for k in 0..100 {
        set_tip(&f, planned(&sim, k as f64 * H));
        assert!(f.step(k as f64 * H, H) <= fmi2Warning);
    }
    let t = 1.0;
    // After the step the tip is the extrapolated one; the inputs for t replace it at once.
    let extrapolated = f.get("tool.x");
    set_tip(&f, planned(&sim, t));
    assert_eq!(f.get("tool.x"), sim.planned_tip(t).pos.x);
    assert!(close(extrapolated, sim.planned_tip(t).pos.x, 1e-6));
    let (x, px, tau) = (f.get("tool.x"), f.get("platform.x"), tensions(&f));
    for dx in [0.001, -0.003, 0.0005] {
        assert_eq!(f.set("toolPath.x", x + dx), fmi2OK);
        assert_eq!(f.get("tool.x"), x + dx, "tool.x follows toolPath.x at t = {t} without a step");
        assert!(close(f.get("platform.x") - px, dx, 1e-9), "the platform moves with the tip");
    }
    assert_eq!(f.set("toolPath.y", f.get("tool.y") + 0.001), fmi2OK);
    assert!(close(f.get("tool.y"), f.get("toolPath.y"), 0.0));
    // An external force changes the tensions at once.
    assert_eq!(f.set("externalWrench.Fy", -500.0), fmi2OK);
    assert_ne!(tensions(&f), tau);
    // The time did not move.
    let (st, now) = f.real_status(fmi2LastSuccessfulTime);
    assert_eq!(st, fmi2OK);
    assert!(close(now, t, 1e-12));
    assert!(f.step(now, H) <= fmi2Warning, "the next step still starts at t = {t}");
}

/// With path.source = 0 the tool-path inputs are ignored.
#[test]
fn planned_path_ignores_tool_path_inputs() {
    let f = fmu("planned");
    f.init();
    let before = f.output_bits();
    assert_eq!(f.set("toolPath.x", 0.123), fmi2OK);
    assert_eq!(f.set("toolPath.vx", 3.0), fmi2OK);
    assert_eq!(f.output_bits(), before);
}

/// After DoStep with the inputs (x, v, a) held, tool.x at t + h is x + v h + a h²/2 (and
/// likewise y and phi); with no new inputs the extrapolation continues from there.
#[test]
fn extrapolation_over_a_step() {
    let sim = Simulation::paper();
    let f = fmu("extrapolate");
    assert_eq!(f.set_int("path.source", 1), fmi2OK);
    set_tip(&f, planned(&sim, 0.0));
    f.init();
    for k in 0..200 {
        set_tip(&f, planned(&sim, k as f64 * H));
        assert!(f.step(k as f64 * H, H) <= fmi2Warning);
    }
    let t = 2.0;
    let (x, y, phi) = (f.get("tool.x") + 0.0004, f.get("tool.y") - 0.0002, f.get("platform.phi") + 0.001);
    let (vx, vy, w, ax, ay, al) = (0.05, -0.02, 0.01, 0.3, -0.1, 0.02);
    set_tip(&f, [x, y, phi, vx, vy, w, ax, ay, al]);
    assert_eq!(f.get("tool.x"), x);
    for h in [H, 0.003, 0.04] {
        let g = fmu("copy");
        assert_eq!(g.restore_bytes(&f.serialize()), fmi2OK);
        assert!(g.step(t, h) <= fmi2Warning);
        let ex = x + vx * h + ax * h * h / 2.0;
        let ey = y + vy * h + ay * h * h / 2.0;
        let ephi = phi + w * h + al * h * h / 2.0;
        assert!(close(g.get("tool.x"), ex, 1e-14), "h = {h}: tool.x {} vs {ex}", g.get("tool.x"));
        assert!(close(g.get("tool.y"), ey, 1e-14), "h = {h}: tool.y {} vs {ey}", g.get("tool.y"));
        assert!(close(g.get("platform.phi"), ephi, 1e-14), "h = {h}: platform.phi");
        assert!(close(g.get("platform.omega"), w + al * h, 1e-14));
        // The inputs themselves stay as set.
        assert_eq!(g.get("toolPath.x"), x);
        // A second step without new inputs extrapolates from the extrapolated tip.
        assert!(g.step(t + h, h) <= fmi2Warning);
        let (x1, v1) = (ex, vx + ax * h);
        let ex2 = x1 + v1 * h + ax * h * h / 2.0;
        assert!(close(g.get("tool.x"), ex2, 1e-14), "second step: {} vs {ex2}", g.get("tool.x"));
        assert!(close(g.get("tool.x"), x + vx * 2.0 * h + ax * (2.0 * h).powi(2) / 2.0, 1e-13));
        // New inputs end the extrapolation at once.
        assert_eq!(g.set("toolPath.x", x), fmi2OK);
        assert_eq!(g.get("tool.x"), x);
    }
}

/// path.source = 1 fed with the planned path, sample by sample, gives the planned run's
/// tensions to the extrapolation error.
#[test]
fn inputs_fed_with_the_planned_path_track_the_planned_run() {
    let sim = Simulation::paper();
    let planned_run = fmu("planned");
    planned_run.init();
    let f = fmu("inputs");
    assert_eq!(f.set_int("path.source", 1), fmi2OK);
    set_tip(&f, planned(&sim, 0.0));
    f.init();
    for k in 0..1000 {
        let t = k as f64 * H;
        set_tip(&f, planned(&sim, t));
        // Right after setting the inputs, at the same time, the outputs are the planned run's.
        let a = tensions(&f);
        let b = tensions(&planned_run);
        for i in 0..4 {
            assert!(close(a[i], b[i], 1e-6), "t = {t} wire {}: {} vs {}", i + 1, a[i], b[i]);
        }
        assert!(f.step(t, H) <= fmi2Warning);
        assert!(planned_run.step(t, H) <= fmi2Warning);
    }
}

/// path.source = 2 takes positions only; the tip output follows them at once and a run
/// through the planned positions stays finite and close to the planned run.
#[test]
fn estimated_derivatives_from_positions() {
    let sim = Simulation::paper();
    let f = fmu("estimated");
    assert_eq!(f.set_int("path.source", 2), fmi2OK);
    let p0 = planned(&sim, 0.0);
    for (name, v) in [("toolPath.x", p0[0]), ("toolPath.y", p0[1]), ("toolPath.phi", p0[2])] {
        assert_eq!(f.set(name, v), fmi2OK);
    }
    f.init();
    let reference = fmu("planned");
    reference.init();
    let mut worst = 0.0f64;
    for k in 0..1000 {
        let t = k as f64 * H;
        let p = planned(&sim, t);
        for (name, v) in [("toolPath.x", p[0]), ("toolPath.y", p[1]), ("toolPath.phi", p[2])] {
            assert_eq!(f.set(name, v), fmi2OK);
        }
        assert_eq!(f.get("tool.x"), p[0]);
        assert!(f.step(t, H) <= fmi2Warning);
        assert!(reference.step(t, H) <= fmi2Warning);
        if k > 5 {
            let (a, b) = (tensions(&f), tensions(&reference));
            for i in 0..4 {
                assert!(a[i].is_finite());
                worst = worst.max((a[i] - b[i]).abs() / b[i].abs().max(100.0));
            }
        }
    }
    assert!(worst < 0.05, "estimated-derivative tensions within 5 % of the planned run: {worst}");
}

// ---------------------------------------------------------------------------------------
// Variable steps against the library

/// A small deterministic generator (no dependencies).
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Random step sizes in [1e-4, 0.05] through the planned path: the tensions and torques at
/// each communication point equal the library's evaluated and committed at the same times.
#[test]
fn variable_step_sizes_match_the_library() {
    for seed in [1u64, 2, 3] {
        let mut rng = Lcg(seed);
        let f = fmu("variable");
        f.init();
        let mut sim = Simulation::paper();
        let names: Vec<String> =
            (1..=4).flat_map(|i| [format!("wire[{i}].tension"), format!("wire[{i}].motorTorque")]).collect();
        let vrs: Vec<u32> = names.iter().map(|n| f.vr(n)).collect();
        let mut t = 0.0f64;
        let mut n = 0;
        let mut worst = 0.0f64;
        loop {
            let step = sim.evaluate(t, &sim.planned_tip(t), 4e8, &Wrench::zeros()).unwrap();
            sim.commit(&step);
            let (s, got) = f.get_reals(&vrs);
            assert_eq!(s, fmi2OK);
            for i in 0..4 {
                let (tau, torque) = (got[2 * i], got[2 * i + 1]);
                let (etau, etorque) = (step.solution.tensions[i], step.torques[i]);
                worst = worst
                    .max((tau - etau).abs() / etau.abs().max(1.0))
                    .max((torque - etorque).abs() / etorque.abs().max(1.0));
                assert!(close(tau, etau, 1e-9), "seed {seed} t = {t}: wire {} tension {tau} vs {etau}", i + 1);
                assert!(
                    close(torque, etorque, 1e-9),
                    "seed {seed} t = {t}: wire {} torque {torque} vs {etorque}",
                    i + 1
                );
            }
            if t >= 10.0 {
                break;
            }
            let h = (1e-4 + rng.next() * (0.05 - 1e-4)).min(10.0 - t).max(1e-4);
            let s = f.step(t, h);
            assert_eq!(s, fmi2OK, "seed {seed}: step {n} at {t} by {h}");
            t += h;
            n += 1;
        }
        assert!(n > 300, "{n} steps");
        assert!(worst <= 1e-9, "worst relative difference {worst:e}");
    }
}

/// FMPy doubles stepSize until there are at most 1000 steps; any step size gives the
/// library's values at its communication points.
#[test]
fn coarse_and_fine_uniform_steps_match_the_library() {
    for h in [0.001f64, 0.02, 0.1, 0.5, 2.5] {
        let f = fmu("uniform");
        f.init();
        let mut sim = Simulation::paper();
        let steps = (10.0 / h).round() as usize;
        for k in 0..=steps {
            let t = k as f64 * h;
            // The FMU evaluates at tc + h with tc = (k−1) h; do the library the same way.
            let tt = if k == 0 { 0.0 } else { (k - 1) as f64 * h + h };
            let step = sim.evaluate(tt, &sim.planned_tip(tt), 4e8, &Wrench::zeros()).unwrap();
            sim.commit(&step);
            let got = tensions(&f);
            for i in 0..4 {
                assert!(close(got[i], step.solution.tensions[i], 1e-9), "h = {h} t = {t}: wire {}", i + 1);
            }
            if k < steps {
                assert!(f.step(t, h) <= fmi2Warning, "h = {h}, step {k}");
            }
        }
    }
}

// ---------------------------------------------------------------------------------------
// Tunable parameters

/// tension.min 2 → 100 at t = 5: the tensions are at least 100 N from that point on, read
/// at t = 5 already, and they were below before.
#[test]
fn tunable_tension_min_applies_from_that_point() {
    let f = fmu("tunable");
    f.init();
    let mut lowest_before = f64::INFINITY;
    for k in 0..500 {
        assert!(f.step(k as f64 * H, H) <= fmi2Warning);
        lowest_before = lowest_before.min(tensions(&f).into_iter().fold(f64::INFINITY, f64::min));
    }
    assert!(lowest_before < 100.0, "tension.min = 2 was active: {lowest_before}");
    let at5_before = tensions(&f);
    assert_eq!(f.set("tension.min", 100.0), fmi2OK);
    assert_eq!(f.get("tension.min"), 100.0);
    let at5 = tensions(&f);
    assert_ne!(at5, at5_before, "applies at the current communication point");
    assert!(at5.iter().all(|&t| t >= 100.0 - 1e-9), "{at5:?}");
    for k in 500..1000 {
        assert!(f.step(k as f64 * H, H) <= fmi2Warning);
        let tau = tensions(&f);
        assert!(tau.iter().all(|&t| t >= 100.0 - 1e-9), "t = {}: {tau:?}", (k + 1) as f64 * H);
        assert!(f.get("tensions.margin") >= -1e-9);
    }
    // Setting it back restores the original solution at the next point.
    assert_eq!(f.set("tension.min", 2.0), fmi2OK);
    assert!(tensions(&f).iter().any(|&t| t < 100.0));
}

/// A tunable change does not reset the history: the peak so far survives it.
#[test]
fn tunable_change_keeps_history() {
    let f = fmu("history");
    f.init();
    for k in 0..600 {
        assert!(f.step(k as f64 * H, H) <= fmi2Warning);
    }
    let (peak, wire, time) = (f.get("tensions.peak"), f.get_int("tensions.peakWire"), f.get("tensions.peakTime"));
    assert!(peak > 1e4);
    assert_eq!(f.set("wire.safetyFactor", 4.0), fmi2OK);
    assert_eq!(f.get("tensions.peak"), peak);
    assert_eq!(f.get_int("tensions.peakWire"), wire);
    assert_eq!(f.get("tensions.peakTime"), time);
    assert!(close(f.get("wire.requiredBreakingStrength"), 4.0 * peak, 1e-12));
    assert!(f.get("wire[1].spoolAngle") != 0.0, "spool angles still count from the first sample");
}

// ---------------------------------------------------------------------------------------
// Infeasible tensions

fn infeasible_warnings(f: &Fmu) -> usize {
    f.messages()
        .iter()
        .filter(|m| m.0 == fmi2Warning as i32 && m.1 == "logStatusWarning" && m.2.contains("no wire tensions"))
        .count()
}

/// tension.max = 1e4, stopOnInfeasible = false: DoStep returns fmi2Warning during the cut,
/// tensions.feasible is false, and one warning per episode. With tensions.infeasible = 1
/// (the wrench balanced) tensions.violation > 0; with 0 (the default) every tension stays
/// within the bounds and wrench.unbalanced says what is left over.
#[test]
fn infeasible_with_warnings() {
    for mode in [1, 0] {
        infeasible_with_warnings_in(mode);
    }
}

fn infeasible_with_warnings_in(mode: i32) {
    let f = fmu("warn");
    assert_eq!(f.set("tension.max", 1e4), fmi2OK);
    assert_eq!(f.set_int("tensions.infeasible", mode), fmi2OK);
    f.init();
    let mut warned = Vec::new();
    for k in 0..1000 {
        let s = f.step(k as f64 * H, H);
        let feasible = f.get_bool("tensions.feasible");
        let violation = f.get("tensions.violation");
        let unbalanced = ["Fx", "Fy", "Mz"].map(|c| f.get(&format!("wrench.unbalanced.{c}")));
        match s {
            fmi2OK => {
                assert!(feasible, "OK only when feasible");
                assert_eq!(violation, 0.0);
                assert_eq!(unbalanced, [0.0; 3]);
            }
            fmi2Warning if mode == 1 => {
                assert!(!feasible);
                assert!(violation > 0.0, "violation {violation}");
                assert!(f.get("tensions.margin") < 0.0);
                assert_eq!(unbalanced, [0.0; 3], "the wrench is balanced");
                warned.push(k + 1);
            }
            fmi2Warning => {
                assert!(!feasible);
                assert_eq!(violation, 0.0, "within the bounds");
                assert!(tensions(&f).iter().all(|&t| (2.0..=1e4).contains(&t)), "{:?}", tensions(&f));
                assert!(f.get("tensions.margin") >= 0.0);
                assert!(unbalanced.iter().any(|&u| u != 0.0), "a residual is reported");
                warned.push(k + 1);
            }
            s => panic!("{s:?}"),
        }
        assert!(tensions(&f).iter().all(|t| t.is_finite()));
    }
    assert!(!warned.is_empty());
    let (first, last) = (warned[0] as f64 * H, *warned.last().unwrap() as f64 * H);
    assert!(first > 2.0 && last < 8.0, "during the cut: {first} to {last}");
    assert_eq!(warned.len(), warned.last().unwrap() - warned[0] + 1, "one contiguous episode");
    assert_eq!(infeasible_warnings(&f), 1, "{:#?}", f.messages());
    let msg = f.logged(fmi2Warning).into_iter().find(|m| m.contains("no wire tensions")).unwrap();
    let what = if mode == 1 { "wire" } else { "unbalanced" };
    assert!(msg.contains("t = ") && msg.contains(what), "names the time and {what}: {msg}");
    f.assert_log_clean();
    assert!(!f.terminated(), "a warning does not ask to terminate");

    // A second episode: an impossible tension.max after the cut warns once more.
    assert_eq!(f.set("tension.max", 3.0), fmi2OK);
    for k in 1000..1050 {
        assert_eq!(f.step(k as f64 * H, H), fmi2Warning);
    }
    assert_eq!(infeasible_warnings(&f), 2);
    assert_eq!(f.set("tension.max", 7e4), fmi2OK);
    assert_eq!(f.step(10.5, H), fmi2OK);
    assert_eq!(f.set("tension.max", 3.0), fmi2OK);
    assert_eq!(f.step(10.51, H), fmi2Warning);
    assert_eq!(infeasible_warnings(&f), 3);
}

/// stopOnInfeasible = true: DoStep returns fmi2Discard, fmi2Terminated is true, the last
/// successful time is the last good one, GetReal returns the last good outputs; Terminate
/// and Reset are accepted, and a run after Reset equals a fresh one.
#[test]
fn infeasible_with_stop_on_infeasible() {
    let f = fmu("stop");
    assert_eq!(f.set_bool("tensions.stopOnInfeasible", true), fmi2OK);
    assert_eq!(f.set("tension.max", 1e4), fmi2OK);
    f.init();
    let mut last_good = (0.0, f.output_bits(), f.real_outputs());
    let mut failed_at = None;
    for k in 0..1000 {
        let t = k as f64 * H;
        let s = f.step(t, H);
        if s == fmi2Discard {
            failed_at = Some(t);
            break;
        }
        assert_eq!(s, fmi2OK, "t = {t}");
        assert!(!f.terminated());
        last_good = (f.real_status(fmi2LastSuccessfulTime).1, f.output_bits(), f.real_outputs());
    }
    let tc = failed_at.expect("a step is discarded");
    assert!(tc > 2.0 && tc < 8.0);
    assert_eq!(f.fsm_state(), fsm::STEP_FAILED);
    assert!(f.terminated(), "fmi2Terminated after the discard");
    let (st, t) = f.real_status(fmi2LastSuccessfulTime);
    assert_eq!(st, fmi2OK);
    assert_eq!(t, last_good.0, "the last successful time");
    assert!(close(t, tc, 1e-12), "the time reached is the failed step's start {tc}: {t}");
    assert_eq!(f.output_bits(), last_good.1, "GetReal returns the last good outputs");
    assert!(f.real_outputs().iter().all(|v| v.is_finite()));
    assert!(f.get_bool("tensions.feasible"), "the last good outputs were feasible");
    f.assert_logged(fmi2Discard, &["fmi2DoStep", "no wire tensions"]);
    assert!(f.messages().iter().any(|m| m.0 == fmi2Discard as i32 && m.1 == "logStatusDiscard"));
    // Stepping on is refused; Terminate and Reset are accepted.
    let g = fmu("stop2");
    assert_eq!(g.restore_bytes(&f.serialize()), fmi2OK);
    assert_eq!(g.step(tc, H), fmi2Error);
    assert_eq!(f.terminate(), fmi2OK);
    assert_eq!(f.fsm_state(), fsm::TERMINATED);
    assert!(f.terminated());
    assert_eq!(f.reset(), fmi2OK);
    let again = f.paper_run();
    let fresh = fmu("fresh").paper_run();
    assert_same_run(&fresh, &again, &|i| f.output_name(i));
    // Reset directly from StepFailed too.
    let h = fmu("stop3");
    h.drive_to_failure();
    assert_eq!(h.reset(), fmi2OK);
    assert_same_run(&fresh, &h.paper_run(), &|i| h.output_name(i));
}

// ---------------------------------------------------------------------------------------
// Parameter checks at initialization

/// Parameters that the model refuses are accepted by fmi2SetReal and refused by
/// fmi2ExitInitializationMode with fmi2Error, naming the FMI variable.
#[test]
fn parameters_refused_at_initialization() {
    let cases: &[(&[(&str, f64)], &str)] = &[
        (&[("platform.mass", -1.0)], "platform.mass"),
        (&[("platform.mass", 0.0)], "platform.mass"),
        (&[("platform.inertia", 0.0)], "platform.inertia"),
        (&[("tension.max", 1.0)], "tension.max"),
        (&[("tension.min", 500.0), ("tension.max", 400.0)], "tension.max"),
        (&[("tension.min", -1.0)], "tension.min"),
        (&[("spool[2].radius", 0.0)], "spool[2].radius"),
        (&[("spool[4].inertia", -1.0)], "spool[4].inertia"),
        (&[("spool[1].damping", -0.1)], "spool[1].damping"),
        (&[("attachment[3].radius", -0.5)], "attachment[3].radius"),
        (&[("tool.length", -0.1)], "tool.length"),
        (&[("tool.mountRadius", -0.1)], "tool.mountRadius"),
        (&[("cut.rakeAngle", 2.0)], "cut.rakeAngle"),
        (&[("cut.depth", -0.001)], "cut.depth"),
        (&[("cut.friction", -1.0)], "cut.friction"),
        (&[("path.duration", 0.0)], "path.duration"),
        (&[("wire.safetyFactor", 0.5)], "wire.safetyFactor"),
    ];
    for (sets, named) in cases {
        let f = fmu("refused");
        for (name, v) in sets.iter() {
            assert_eq!(f.set(name, *v), fmi2OK, "{name} = {v} is accepted by SetReal");
        }
        assert_eq!(f.setup(0.0, None), fmi2OK);
        assert_eq!(f.enter_init(), fmi2OK);
        assert_eq!(f.exit_init(), fmi2Error, "{sets:?}");
        f.assert_logged(fmi2Error, &["fmi2ExitInitializationMode", &format!("invalid parameter {named}")]);
        assert_eq!(f.fsm_state(), fsm::ERROR);
        assert_eq!(f.reset(), fmi2OK);
        f.init();
    }
    // W2 = W1.
    let f = fmu("workpiece");
    f.drive_to(fsm::INITIALIZATION_MODE);
    let (x, y) = (f.get("workpiece.W1.x"), f.get("workpiece.W1.y"));
    assert_eq!(f.set("workpiece.W2.x", x), fmi2OK);
    assert_eq!(f.set("workpiece.W2.y", y), fmi2OK);
    assert_eq!(f.exit_init(), fmi2Error);
    f.assert_logged(fmi2Error, &["workpiece.W2"]);
}

/// A tunable parameter set to an invalid value between steps is reported at the next call
/// that needs the model, naming it, and the instance goes to Error.
#[test]
fn invalid_tunable_between_steps() {
    let f = fmu("tunable");
    f.init();
    assert!(f.step(0.0, H) <= fmi2Warning);
    let s = f.set("tension.min", 1e6);
    if s == fmi2OK {
        assert_eq!(f.step(H, H), fmi2Error);
    } else {
        assert_eq!(s, fmi2Error);
    }
    f.assert_logged(fmi2Error, &["tension"]);
    assert_eq!(f.fsm_state(), fsm::ERROR);
}

/// A specific energy outside aluminium's Table 1 range (0.4 to 1.1 J/mm³) is used with a
/// warning naming it; inside the range there is none.
#[test]
fn specific_energy_outside_material_range_warns() {
    let f = fmu("energy");
    f.init();
    assert!(f.logged(fmi2Warning).is_empty());
    assert_eq!(f.set("specificEnergy", 8e8), fmi2OK);
    assert_eq!(f.step(0.0, H), fmi2OK);
    assert!(f.logged(fmi2Warning).is_empty(), "0.8 J/mm3 is inside");
    assert_eq!(f.set("specificEnergy", 2e9), fmi2OK);
    assert_eq!(f.step(H, H), fmi2Warning);
    f.assert_logged(fmi2Warning, &["specificEnergy", "2 J/mm3", "Aluminium"]);
    assert!(f.messages().iter().any(|m| m.0 == fmi2Warning as i32 && m.1 == "logStatusWarning"));
    let n = f.logged(fmi2Warning).len();
    for k in 2..50 {
        assert_eq!(f.step(k as f64 * H, H), fmi2OK, "warned once, not every step");
    }
    assert_eq!(f.logged(fmi2Warning).len(), n);
    // Below the range, too, and in InitializationMode.
    let g = fmu("low");
    assert_eq!(g.set("specificEnergy", 1e8), fmi2OK);
    g.drive_to(fsm::INITIALIZATION_MODE);
    assert_eq!(g.exit_init(), fmi2Warning);
    g.assert_logged(fmi2Warning, &["specificEnergy", "Aluminium"]);
    // Another material: copper's range holds 2 J/mm3.
    let c = fmu("copper");
    assert_eq!(c.set_int("material", 3), fmi2OK);
    assert_eq!(c.set("specificEnergy", 2e9), fmi2OK);
    c.init();
    assert!(c.logged(fmi2Warning).is_empty(), "{:?}", c.logged(fmi2Warning));
}

/// A host that sets every input before every step (FMPy) with an out-of-range specific
/// energy should see the warning once, not every step.
#[test]
fn specific_energy_warning_once_when_reset_to_the_same_value() {
    let f = fmu("energy");
    f.init();
    for k in 0..20 {
        assert_eq!(f.set("specificEnergy", 2e9), fmi2OK);
        f.step(k as f64 * H, H);
    }
    assert_eq!(f.logged(fmi2Warning).len(), 1, "{:#?}", f.logged(fmi2Warning));
}

/// material = 0 is documented as "custom (no check)", but the start value of the specific
/// energy is a Table 1 level ("min") that needs a Table 1 material, so the model refuses it.
#[test]
fn material_custom_disables_the_check() {
    let f = fmu("custom");
    assert_eq!(f.set_int("material", 0), fmi2OK);
    assert_eq!(f.set("specificEnergy", 2e9), fmi2OK);
    f.drive_to(fsm::INITIALIZATION_MODE);
    assert_eq!(f.exit_init(), fmi2OK, "{:#?}", f.messages());
    assert!(f.logged(fmi2Warning).is_empty());
    assert_eq!(f.step(0.0, H), fmi2OK);
    // And switching to custom between steps.
    let g = fmu("custom2");
    g.init();
    assert_eq!(g.set_int("material", 0), fmi2OK);
    assert_eq!(g.step(0.0, H), fmi2OK, "{:#?}", g.messages());
}

// ---------------------------------------------------------------------------------------
// Start values, initialization defaults

/// Inputs never set take their start values; parameters set in Instantiated are honoured.
#[test]
fn start_values_and_parameters_set_in_instantiated() {
    let sim = Simulation::paper();
    let f = fmu("start");
    f.drive_to(fsm::INITIALIZATION_MODE);
    let p = sim.planned_tip(0.0);
    assert_eq!(f.get("toolPath.x"), p.pos.x);
    assert_eq!(f.get("toolPath.y"), p.pos.y);
    assert_eq!(f.get("toolPath.vx"), 0.0);
    assert_eq!(f.get("specificEnergy"), 4e8);
    assert_eq!(f.get("externalWrench.Fx"), 0.0);
    assert_eq!(f.get("tension.min"), 2.0);
    assert_eq!(f.get("tension.max"), 7e4);
    assert_eq!(f.get_int("material"), 1);
    assert_eq!(f.get_int("path.source"), 0);
    assert!(!f.get_bool("tensions.stopOnInfeasible"));

    let g = fmu("params");
    assert_eq!(g.set("tension.min", 50.0), fmi2OK);
    g.init();
    for k in 0..1000 {
        assert!(g.step(k as f64 * H, H) <= fmi2Warning);
        assert!(tensions(&g).iter().all(|&t| t >= 50.0 - 1e-9));
    }
}

/// A start time other than 0: the first communication point is startTime, and the outputs
/// there are the library's first sample at that time.
#[test]
fn start_time_other_than_zero() {
    let f = fmu("t0");
    assert_eq!(f.setup(2.0, Some(4.0)), fmi2OK);
    assert_eq!(f.enter_init(), fmi2OK);
    assert!(f.exit_init() <= fmi2Warning);
    let sim = Simulation::paper();
    let step = sim.evaluate(2.0, &sim.planned_tip(2.0), 4e8, &Wrench::zeros()).unwrap();
    let got = tensions(&f);
    for i in 0..4 {
        assert!(close(got[i], step.solution.tensions[i], 1e-12));
    }
    assert_eq!(f.get("wire[1].spoolAngle"), 0.0, "spool angles count from the first sample");
    assert_eq!(f.step(0.0, H), fmi2Error);
    let g = fmu("t0b");
    assert_eq!(g.setup(2.0, Some(4.0)), fmi2OK);
    assert_eq!(g.enter_init(), fmi2OK);
    assert!(g.exit_init() <= fmi2Warning);
    g.run(2.0, H, 200);
}

// ---------------------------------------------------------------------------------------
// Threads

/// An instance per thread on 8 threads, each running the whole scenario: the same results,
/// bit for bit, as a single-thread run.
#[test]
fn eight_threads_bit_identical_to_one() {
    let single = fmu("single").paper_run();
    let handles: Vec<_> = (0..8)
        .map(|i| {
            std::thread::spawn(move || {
                let f = Fmu::instantiate(&format!("thread{i}")).expect("instantiate");
                // A different scenario first on some, to interleave states, then Reset.
                if i % 2 == 1 {
                    assert_eq!(f.set("tension.min", 40.0 + i as f64), fmi2OK);
                    f.init();
                    f.run(0.0, H, 300);
                    assert_eq!(f.reset(), fmi2OK);
                }
                let run = f.paper_run();
                assert!(f.log.names().iter().all(|n| *n == format!("thread{i}")));
                run
            })
        })
        .collect();
    for (i, h) in handles.into_iter().enumerate() {
        let run = h.join().unwrap_or_else(|_| panic!("thread {i} panicked"));
        assert_eq!(run.len(), 1001);
        let names = fmu("names");
        assert_same_run(&single, &run, &|k| names.output_name(k));
    }
}

/// Two instances in one thread, stepped alternately with different parameters, do not
/// affect each other.
#[test]
fn interleaved_instances_are_independent() {
    let reference = fmu("ref").paper_run();
    let a = fmu("a");
    let b = fmu("b");
    assert_eq!(b.set("tension.min", 300.0), fmi2OK);
    assert_eq!(b.set_int("material", 9), fmi2OK);
    a.init();
    b.init();
    let mut run = vec![a.output_bits()];
    for k in 0..1000 {
        assert!(b.step(k as f64 * H, H) <= fmi2Warning);
        assert!(a.step(k as f64 * H, H) <= fmi2Warning);
        run.push(a.output_bits());
    }
    assert_same_run(&reference, &run, &|i| a.output_name(i));
}

// ---------------------------------------------------------------------------------------
// Booleans, strings, version

/// Booleans are exactly 0 or 1 on output, whatever non-zero value the host set.
#[test]
fn booleans_are_exactly_0_or_1() {
    let f = fmu("bool");
    let (dull, stop) = (f.vr("material.dullTool"), f.vr("tensions.stopOnInfeasible"));
    for v in [2, -1, i32::MAX, i32::MIN, 1] {
        assert_eq!(unsafe { fmi2SetBoolean(f.c, &dull, 1, &v) }, fmi2OK);
        assert_eq!(unsafe { fmi2SetBoolean(f.c, &stop, 1, &v) }, fmi2OK);
    }
    f.drive_to(fsm::INITIALIZATION_MODE);
    let vrs = [dull, stop, f.vr("cut.active"), f.vr("tensions.feasible")];
    let mut out = [-7; 4];
    assert_eq!(unsafe { fmi2GetBoolean(f.c, vrs.as_ptr(), 4, out.as_mut_ptr()) }, fmi2OK);
    assert_eq!(out, [1, 1, 0, 1]);
    assert!(f.exit_init() <= fmi2Warning);
    let mut seen_cut = false;
    for k in 0..1000 {
        assert!(f.step(k as f64 * H, H) <= fmi2Warning);
        assert_eq!(unsafe { fmi2GetBoolean(f.c, vrs.as_ptr(), 4, out.as_mut_ptr()) }, fmi2OK);
        assert!(out.iter().all(|&b| b == fmi2True || b == fmi2False), "{out:?}");
        seen_cut |= out[2] == 1;
        let (s, v) = f.bool_status(fmi2Terminated);
        assert_eq!(s, fmi2OK);
        assert!(v == 0 || v == 1);
    }
    assert!(seen_cut);
    let zero = 0;
    assert_eq!(unsafe { fmi2SetBoolean(f.c, &stop, 1, &zero) }, fmi2OK);
    assert!(!f.get_bool("tensions.stopOnInfeasible"));
}

/// The pointer fmi2GetString returns is NUL-terminated and stays valid (and unchanged) until
/// the next call on the instance; several in one call are all valid.
#[test]
fn get_string_pointer_valid_until_next_call() {
    let f = fmu("string");
    f.init();
    for k in 0..1000 {
        assert!(f.step(k as f64 * H, H) <= fmi2Warning);
    }
    let vr = f.vr("wire.recommended");
    let mut p: fmi2String = null();
    assert_eq!(unsafe { fmi2GetString(f.c, &vr, 1, &mut p) }, fmi2OK);
    assert!(!p.is_null());
    let first = unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned();
    assert!(!first.is_empty() && first != "none suffices", "{first}");
    // Other work in the test (no FMU call) does not disturb it.
    let noise: Vec<String> = (0..1000).map(|i| format!("garbage {i}")).collect();
    drop(noise);
    assert_eq!(unsafe { CStr::from_ptr(p) }.to_string_lossy(), first);
    // Several in one call.
    let vrs = [vr, vr, vr];
    let mut ps = [null(); 3];
    assert_eq!(unsafe { fmi2GetString(f.c, vrs.as_ptr(), 3, ps.as_mut_ptr()) }, fmi2OK);
    for q in ps {
        assert!(!q.is_null());
        assert_eq!(unsafe { CStr::from_ptr(q) }.to_string_lossy(), first);
    }
    // The diameter and strength agree with the recommendation.
    assert!(f.get("wire.recommendedDiameter") > 0.0);
    assert!(f.get("wire.recommendedBreakingStrength") >= f.get("wire.requiredBreakingStrength"));
    // A required strength no rope meets.
    assert_eq!(f.set("wire.safetyFactor", 1e6), fmi2OK);
    assert_eq!(f.get_string("wire.recommended"), "none suffices");
    assert_eq!(f.get("wire.recommendedDiameter"), 0.0);
    assert_eq!(f.get("wire.recommendedBreakingStrength"), 0.0);
}

/// A Real parameter set by the host reads back as the same value. Angles are stored in
/// degrees and converted on every Get and Set, which changes about one value in seven.
#[test]
fn angle_parameters_read_back_as_set() {
    let f = fmu("angles");
    f.drive_to(fsm::INITIALIZATION_MODE);
    for name in
        ["cut.rakeAngle", "tool.angle", "tool.mountAngle", "attachment[2].angle", "path.phiStart", "path.phiEnd"]
    {
        for x in [0.1, 0.2, 0.9701950254256833] {
            assert_eq!(f.set(name, x), fmi2OK);
            assert_eq!(f.get(name).to_bits(), x.to_bits(), "{name} = {x} reads {}", f.get(name));
        }
    }
}

/// Other Real parameters read back exactly.
#[test]
fn parameters_read_back_as_set() {
    let f = fmu("params");
    f.drive_to(fsm::INITIALIZATION_MODE);
    for name in [
        "platform.mass",
        "spool[3].radius",
        "anchor[2].y",
        "tension.min",
        "cut.width",
        "path.duration",
        "workpiece.W1.x",
    ] {
        let x = f.get(name) * (1.0 + 1e-7) + 1e-9;
        assert_eq!(f.set(name, x), fmi2OK);
        assert_eq!(f.get(name).to_bits(), x.to_bits(), "{name}");
    }
}

// ---------------------------------------------------------------------------------------
// Non-physical inputs

/// An input that makes the model's results non-finite: fmi2DoStep discards the step and asks
/// to terminate, keeping the last outputs (a status DoStep may return).
#[test]
fn non_physical_input_discards_the_step() {
    let f = fmu("huge");
    assert_eq!(f.set_int("path.source", 1), fmi2OK);
    f.init();
    f.run(0.0, H, 10);
    let before = f.output_bits();
    assert_eq!(f.set("toolPath.ax", 1e308), fmi2OK);
    assert_eq!(f.step(0.1, H), fmi2Discard);
    f.assert_logged(fmi2Discard, &["fmi2DoStep", "not finite"]);
    assert_eq!(f.fsm_state(), fsm::STEP_FAILED);
    assert!(f.terminated());
    assert_eq!(f.output_bits(), before, "the last good outputs stay");
    assert_eq!(f.terminate(), fmi2OK);
}

/// FMI 2.0 §2.1.3 allows fmi2Discard in Co-Simulation only from the Set functions, DoStep
/// and the status queries. A GetReal that cannot compute its outputs must say fmi2Error (or
/// give the last good outputs), not fmi2Discard with the value left unwritten.
#[test]
fn get_real_never_discards() {
    let f = fmu("huge");
    assert_eq!(f.set_int("path.source", 1), fmi2OK);
    f.init();
    assert_eq!(f.set("toolPath.ax", 1e308), fmi2OK);
    let (s, v) = f.try_get("wire[1].tension");
    assert_ne!(s, fmi2Discard, "value {v}");
}

/// Likewise fmi2ExitInitializationMode may not return fmi2Discard; today it does, and the
/// instance stays in InitializationMode.
#[test]
fn exit_initialization_never_discards() {
    let f = fmu("huge");
    assert_eq!(f.set_int("path.source", 1), fmi2OK);
    assert_eq!(f.set("toolPath.ax", 1e308), fmi2OK);
    f.drive_to(fsm::INITIALIZATION_MODE);
    let s = f.exit_init();
    assert_eq!(s, fmi2Error, "{:#?}", f.messages());
    assert_eq!(f.fsm_state(), fsm::ERROR);
}

// ---------------------------------------------------------------------------------------
// The per-step Set/Get path

/// The element of the input array behind each Real input: every input has its own, and
/// together they are the whole array, so fmi2SetReal's direct path can reach every input and
/// no two inputs share storage. Nothing else maps to an element.
#[test]
fn every_real_input_has_its_own_element() {
    use cablecut::fmi2::variables::{Causality, Input, Key, Type, table};
    let mut seen = [false; Input::COUNT];
    for v in table() {
        let slot = match v.key {
            Key::Input(i) => Some(i as usize),
            _ => None,
        };
        if v.causality == Causality::Input {
            assert_eq!(v.ty, Type::Real, "{}", v.name);
            let k = slot.unwrap_or_else(|| panic!("{} has no element", v.name));
            assert!(!seen[k], "{} shares element {k}", v.name);
            seen[k] = true;
        } else {
            assert_eq!(slot, None, "{} is not an input", v.name);
        }
    }
    assert!(seen.iter().all(|&s| s), "{seen:?}");
    let energy = table().into_iter().find(|v| v.name == "specificEnergy").unwrap();
    assert_eq!(energy.key, Key::Input(Input::SpecificEnergy));
}

/// All Real inputs set in one fmi2SetReal call read back bit for bit in one fmi2GetReal
/// call, and the model sees them: tool.x follows toolPath.x.
#[test]
fn inputs_set_in_one_call_read_back_in_one_call() {
    use cablecut::fmi2::variables::{Causality, Type, table};
    let f = fmu("all inputs");
    assert_eq!(f.set_int("path.source", 1), fmi2OK);
    f.init();
    let vrs: Vec<u32> =
        table().iter().filter(|v| v.causality == Causality::Input && v.ty == Type::Real).map(|v| v.vr).collect();
    assert_eq!(vrs.len(), cablecut::fmi2::variables::Input::COUNT);
    let (s, start) = f.get_reals(&vrs);
    assert_eq!(s, fmi2OK);
    // Distinct values near the start values (a valid pose), none equal to another.
    let values: Vec<f64> = start.iter().enumerate().map(|(k, &x)| x + 1e-4 * (k as f64 + 1.0)).collect();
    assert_eq!(unsafe { fmi2SetReal(f.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }, fmi2OK);
    let (s, got) = f.get_reals(&vrs);
    assert_eq!(s, fmi2OK);
    for (k, (a, b)) in values.iter().zip(&got).enumerate() {
        assert_eq!(a.to_bits(), b.to_bits(), "{}", table()[vrs[k] as usize].name);
    }
    // Reversed order in one call, too.
    let rev: Vec<u32> = vrs.iter().rev().copied().collect();
    let (_, got) = f.get_reals(&rev);
    assert!(got.iter().rev().zip(&values).all(|(a, b)| a.to_bits() == b.to_bits()));
    let tip_offset = f.get("tool.x") - values[0];
    assert_eq!(f.set("toolPath.x", values[0] + 0.003), fmi2OK);
    assert!(close(f.get("tool.x") - (values[0] + 0.003), tip_offset, 1e-12), "outputs follow the input");
}

/// One fmi2SetReal call mixing inputs and a parameter sets them in order and stops at the
/// first refusal: the values before it are set, the ones after it are not.
#[test]
fn set_real_array_stops_at_the_first_refusal() {
    let f = fmu("mixed");
    f.drive_to(fsm::INITIALIZATION_MODE);
    let names = ["toolPath.vx", "platform.mass", "specificEnergy", "toolPath.vy"];
    let vrs: Vec<u32> = names.iter().map(|n| f.vr(n)).collect();
    let before: Vec<f64> = names.iter().map(|n| f.get(n)).collect();
    let ok = [0.01, 2.5, 3.0e9, -0.02];
    assert_eq!(unsafe { fmi2SetReal(f.c, vrs.as_ptr(), 4, ok.as_ptr()) }, fmi2OK);
    for (n, x) in names.iter().zip(ok) {
        assert_eq!(f.get(n), x, "{n}");
    }
    let f = fmu("mixed refusal");
    f.drive_to(fsm::INITIALIZATION_MODE);
    let bad = [0.01, 2.5, -1.0, -0.02];
    assert_eq!(unsafe { fmi2SetReal(f.c, vrs.as_ptr(), 4, bad.as_ptr()) }, fmi2Error);
    f.assert_logged(fmi2Error, &["fmi2SetReal", "specificEnergy = -1", "negative"]);
    assert_eq!(f.fsm_state(), fsm::ERROR);
    // fmi2GetReal is allowed in Error (for diagnosis): inputs and parameters read as stored.
    let got: Vec<f64> = names.iter().map(|n| f.get(n)).collect();
    assert_eq!(got, [0.01, 2.5, before[2], before[3]], "set up to the refusal, not after it");
}

/// Scenario errors name FMI variables through the table's `field` column: each field is set
/// by one variable, every parameter the scenario validates has one, and a field with parts
/// names all of them.
#[test]
fn scenario_fields_map_to_fmi_names() {
    use cablecut::fmi2::variables::fmi_name;
    use cablecut::fmi2::variables::{Causality, table};
    let t = table();
    let mut fields: Vec<&str> = t.iter().filter_map(|v| v.field.as_deref()).collect();
    let n = fields.len();
    fields.sort();
    fields.dedup();
    assert_eq!(fields.len(), n, "a scenario field set by two variables");
    let without: Vec<&str> = t
        .iter()
        .filter(|v| v.causality == Causality::Parameter && v.field.is_none())
        .map(|v| v.name.as_str())
        .collect();
    assert_eq!(
        without,
        ["path.source", "tensions.stopOnInfeasible", "drive.feedback"],
        "only the FMU's own parameters have no scenario field"
    );
    for (path, name) in [
        ("spools.radius[2]", "spool[2].radius"),
        ("machine.anchors[4].y", "anchor[4].y"),
        ("machine.attachment_angles_deg[1]", "attachment[1].angle"),
        ("tool.mount_radius", "tool.mountRadius"),
        ("cut.rake_angle_deg", "cut.rakeAngle"),
        ("trajectory.duration", "path.duration"),
        ("limits.safety_factor", "wire.safetyFactor"),
        ("material.specific_energy", "specificEnergy"),
        ("workpiece.w2", "workpiece.W2.x, workpiece.W2.y"),
        ("simulation.dt", "simulation.dt"),
    ] {
        assert_eq!(fmi_name(&t, path), name, "{path}");
    }
}
