//! FMU state by CableCut's variables and physics: angle parameters stored in degrees, mid-cut
//! states with tool-path inputs, the once-per-episode warning, StepFailed through infeasible
//! tensions. Each restore must continue exactly as the original run, bit for bit. The
//! model-independent state checks (round trips, Reset, handles, serialization) are the
//! conformance suite's, run for CableCut by tests/fmi2_conformance.rs.

#[path = "support/fmu.rs"]
mod fmu;

use std::ptr::null_mut;

use cablecut::fmi2::types::fmi2Status::*;
use cablecut::fmi2::types::*;
use cablecut::model::Simulation;
use fmu::{Fmu, assert_same_run, fsm};

const H: f64 = 0.01;

fn fmu(name: &str) -> Fmu {
    Fmu::instantiate(name).expect("instantiate")
}

/// tc of step k of the paper run (as FMPy computes it: start + k h).
fn tc(k: usize) -> f64 {
    k as f64 * H
}

/// Steps k in `from..to` (tc = k h); the outputs after each.
fn steps(f: &Fmu, from: usize, to: usize) -> Vec<Vec<u64>> {
    (from..to)
        .map(|k| {
            let s = f.step(tc(k), H);
            assert!(s <= fmi2Warning, "step {k}: {s:?} {:#?}", f.messages());
            f.output_bits()
        })
        .collect()
}

fn same(a: &[Vec<u64>], b: &[Vec<u64>], f: &Fmu) {
    assert_same_run(a, b, &|i| f.output_name(i));
}

/// A state serialized with angle parameters the host set in radians restores those very
/// values: the bytes hold them as rad(deg(x)), which for about one value in twenty is not x,
/// so the restored instance's parameter and its continuation differ from the original's.
#[test]
fn serialized_angles_restore_bit_for_bit() {
    for (name, x) in [
        ("attachment[1].angle", 3.9269919980844863),
        ("cut.rakeAngle", 0.1745340877568617),
        ("path.phiEnd", 0.034906719759641706),
    ] {
        let a = fmu("a");
        assert_eq!(a.set(name, x), fmi2OK);
        a.init();
        steps(&a, 0, 300);
        let bytes = a.serialize();
        let b = fmu("b");
        assert_eq!(b.restore_bytes(&bytes), fmi2OK);
        assert_eq!(b.get(name).to_bits(), a.get(name).to_bits(), "{name} restored");
        let rest_a = steps(&a, 300, 700);
        let rest_b = steps(&b, 300, 700);
        same(&rest_a, &rest_b, &b);
        assert_eq!(a.serialize(), b.serialize(), "{name}: state bytes after the same run");
    }
}

/// The planned tip at tc, as path.source = 1 inputs.
fn tip_inputs(f: &Fmu, sim: &Simulation<4>, t: f64) {
    let p = sim.planned_tip(t);
    for (name, v) in [
        ("toolPath.x", p.pos.x),
        ("toolPath.y", p.pos.y),
        ("toolPath.phi", p.phi),
        ("toolPath.vx", p.vel.x),
        ("toolPath.vy", p.vel.y),
        ("toolPath.omega", p.omega),
        ("toolPath.ax", p.acc.x),
        ("toolPath.ay", p.acc.y),
        ("toolPath.alpha", p.alpha),
    ] {
        assert_eq!(f.set(name, v), fmi2OK, "{name}");
    }
}

/// path.source = 1, steps k in `from..to`, inputs set before each step when `feed(k)`.
fn input_steps(f: &Fmu, sim: &Simulation<4>, from: usize, to: usize, feed: impl Fn(usize) -> bool) -> Vec<Vec<u64>> {
    (from..to)
        .map(|k| {
            if feed(k) {
                tip_inputs(f, sim, tc(k));
            }
            let s = f.step(tc(k), H);
            assert!(s <= fmi2Warning, "step {k}: {s:?} {:#?}", f.messages());
            f.output_bits()
        })
        .collect()
}

/// A state taken mid-cut with path.source = 1 and the inputs just set (before the step that
/// uses them), restored in place and in a fresh instance: identical continuation.
#[test]
fn mid_cut_state_with_inputs_set() {
    let sim = Simulation::paper();
    let a = fmu("inputs");
    assert_eq!(a.set_int("path.source", 1), fmi2OK);
    tip_inputs(&a, &sim, 0.0);
    a.init();
    input_steps(&a, &sim, 0, 500, |_| true);
    assert!(a.get_bool("cut.active"), "t = 5 s is mid-cut");
    tip_inputs(&a, &sim, tc(500));
    let before = a.output_bits();
    let mut s: fmi2FMUstate = null_mut();
    assert_eq!(a.get_state(&mut s), fmi2OK);
    let bytes = a.serialize();
    // Continue: inputs every step, then a stretch without (extrapolation), then inputs.
    let feed = |k: usize| k != 500 && !(560..580).contains(&k);
    let first = input_steps(&a, &sim, 500, 700, feed);
    assert_eq!(a.set_state(s), fmi2OK);
    assert_eq!(a.output_bits(), before, "the inputs set before the snapshot are restored");
    assert_eq!(a.get("toolPath.x").to_bits(), sim.planned_tip(5.0).pos.x.to_bits());
    let second = input_steps(&a, &sim, 500, 700, feed);
    same(&first, &second, &a);

    let b = fmu("fresh");
    assert_eq!(b.restore_bytes(&bytes), fmi2OK);
    assert_eq!(b.get_int("path.source"), 1);
    assert_eq!(b.output_bits(), before);
    let third = input_steps(&b, &sim, 500, 700, feed);
    same(&first, &third, &b);
    assert_eq!(a.free_state(&mut s), fmi2OK);
}

/// A state taken right after a step with path.source = 1 and no inputs set since (the tip is
/// the extrapolated one) continues the extrapolation after a restore.
#[test]
fn mid_cut_state_during_extrapolation() {
    let sim = Simulation::paper();
    let a = fmu("extrapolating");
    assert_eq!(a.set_int("path.source", 1), fmi2OK);
    a.init();
    input_steps(&a, &sim, 0, 450, |_| true);
    // Two steps without new inputs, then the snapshot.
    input_steps(&a, &sim, 450, 452, |_| false);
    let before = a.output_bits();
    let bytes = a.serialize();
    let first = input_steps(&a, &sim, 452, 600, |k| k >= 470);
    let b = fmu("fresh");
    assert_eq!(b.restore_bytes(&bytes), fmi2OK);
    assert_eq!(b.output_bits(), before);
    let second = input_steps(&b, &sim, 452, 600, |k| k >= 470);
    same(&first, &second, &b);
}

/// The once-per-episode infeasibility warning is part of the state: restoring a state taken
/// inside an episode and rerunning it logs no second warning, and one taken before the
/// episode logs it again.
#[test]
fn state_restores_warning_bookkeeping() {
    let f = fmu("warn");
    assert_eq!(f.set("tension.max", 1e4), fmi2OK);
    f.init();
    steps(&f, 0, 200);
    let mut before: fmi2FMUstate = null_mut();
    assert_eq!(f.get_state(&mut before), fmi2OK);
    steps(&f, 200, 500);
    let mut inside: fmi2FMUstate = null_mut();
    assert_eq!(f.get_state(&mut inside), fmi2OK);
    assert!(!f.get_bool("tensions.feasible"));
    let warnings = |f: &Fmu| f.logged(fmi2Warning).iter().filter(|m| m.contains("no wire tensions")).count();
    assert_eq!(warnings(&f), 1);
    let first = steps(&f, 500, 800);
    assert_eq!(f.set_state(inside), fmi2OK);
    f.clear_log();
    let second = steps(&f, 500, 800);
    same(&first, &second, &f);
    assert_eq!(warnings(&f), 0, "no new episode after restoring a state inside one");
    assert_eq!(f.set_state(before), fmi2OK);
    f.clear_log();
    steps(&f, 200, 500);
    assert_eq!(warnings(&f), 1, "the episode starts again");
}

/// tension.max = 1e4 with stopOnInfeasible; steps of H with tc accumulated (tc += h, as in
/// the FMI pseudocode) until DoStep discards; returns that tc.
fn fail_accumulating(f: &Fmu) -> f64 {
    assert_eq!(f.set_bool("tensions.stopOnInfeasible", true), fmi2OK);
    assert_eq!(f.set("tension.max", 1e4), fmi2OK);
    f.init();
    let mut t = 0.0;
    loop {
        match f.step(t, H) {
            fmi2OK => t += H,
            fmi2Discard => return t,
            s => panic!("{s:?} at {t}"),
        }
        assert!(t < 10.0);
    }
}

/// A state taken in StepFailed (stopOnInfeasible) restores the failure: Terminated status,
/// last successful time and the last good outputs, bit for bit.
#[test]
fn step_failed_state_restores_in_a_fresh_instance() {
    let a = fmu("failed");
    let t_fail = fail_accumulating(&a);
    let outs = a.output_bits();
    let bytes = a.serialize();
    let b = fmu("fresh");
    assert_eq!(b.restore_bytes(&bytes), fmi2OK);
    assert_eq!(b.fsm_state(), fsm::STEP_FAILED);
    assert!(b.terminated());
    assert_eq!(b.real_status(fmi2LastSuccessfulTime), (fmi2OK, t_fail));
    assert_eq!(b.output_bits(), outs);
    assert_eq!(b.step(t_fail, H), fmi2Error, "no DoStep in StepFailed");
    let c = fmu("fresh2");
    assert_eq!(c.restore_bytes(&bytes), fmi2OK);
    assert_eq!(c.terminate(), fmi2OK);
    assert_eq!(c.reset(), fmi2OK);
    assert!(!c.terminated_or_error());
}

/// The same with tc = k h (FMPy's way): tc differs from the previous tc + h in the last bit.
/// fmi2DoStep re-syncs `core.time` to tc before the step fails and leaves it there, while
/// the outputs it keeps were computed at the previous tc + h; a restored state recomputes
/// them at tc, so they differ in the last bits from what the original instance reports.
#[test]
fn step_failed_state_restores_bit_for_bit_with_tc_k_h() {
    let a = fmu("failed");
    let _ = a.drive_to_failure();
    let outs = a.output_bits();
    let bytes = a.serialize();
    let b = fmu("fresh");
    assert_eq!(b.restore_bytes(&bytes), fmi2OK);
    assert_eq!(b.output_bits(), outs);
    // In place, too.
    let mut s: fmi2FMUstate = null_mut();
    assert_eq!(a.get_state(&mut s), fmi2OK);
    assert_eq!(a.set_state(s), fmi2OK);
    assert_eq!(a.output_bits(), outs);
}

/// With tc = k h the restored StepFailed outputs agree to rounding (what holds today).
#[test]
fn step_failed_state_with_tc_k_h_restores_to_rounding() {
    let a = fmu("failed");
    let t_fail = a.drive_to_failure();
    let outs = a.real_outputs();
    let bytes = a.serialize();
    let b = fmu("fresh");
    assert_eq!(b.restore_bytes(&bytes), fmi2OK);
    assert!(b.terminated());
    let (st, t) = b.real_status(fmi2LastSuccessfulTime);
    assert_eq!(st, fmi2OK);
    assert!((t - t_fail).abs() < 1e-12, "{t} vs {t_fail}");
    for (i, (x, y)) in outs.iter().zip(b.real_outputs()).enumerate() {
        assert!((x - y).abs() <= 1e-9 * x.abs().max(1.0), "{}: {x} vs {y}", b.output_name(i));
    }
}

trait TerminatedOrError {
    fn terminated_or_error(&self) -> bool;
}
impl TerminatedOrError for Fmu {
    /// After Reset, GetBooleanStatus is refused in Instantiated; initialized, it is false.
    fn terminated_or_error(&self) -> bool {
        self.init();
        self.terminated()
    }
}
