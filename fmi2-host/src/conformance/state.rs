//! FMU state: fmi2GetFMUstate/SetFMUstate, serialization into a fresh instance, Reset. Each
//! restore must continue exactly as the original run, bit for bit, at every step. Step counts
//! are fractions of the reference run's (for 1000 steps: a state at step 300, runs to 700).

use std::ptr::null_mut;

use fmi2_export::types::fmi2Status::*;
use fmi2_export::types::*;
use fmi2_export::{Causality, Model, Type, Variability};

use super::*;

/// `frac` tenths of the reference run's steps.
fn tenths<M: Model>(frac: usize) -> usize {
    run_steps::<M>() * frac / 10
}

/// GetFMUstate at 30 %, run to 70 %, SetFMUstate, run to 70 % again: every step identical.
pub fn get_set_state_rerun_is_bit_identical<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let (a, b) = (tenths::<M>(3), tenths::<M>(7));
    let f = s.fmu("rerun");
    f.init();
    f.steps(0, a);
    let at_a = f.output_bits();
    let mut st: fmi2FMUstate = null_mut();
    assert_eq!(f.get_state(&mut st), fmi2OK);
    assert!(!st.is_null());
    let first = f.steps(a, b);
    assert_eq!(f.set_state(st), fmi2OK);
    assert_eq!(f.fsm_state(), fsm::STEP_COMPLETE);
    assert_eq!(f.output_bits(), at_a, "outputs right after SetFMUstate are those of the snapshot");
    let (status, t) = f.real_status(fmi2LastSuccessfulTime);
    assert_eq!(status, fmi2OK);
    assert!((t - f.tc(a)).abs() < 1e-9 * t.abs().max(1.0), "time restored: {t}");
    // The time is restored: the step must start at a again, not b.
    let second = f.steps(a, b);
    f.same(&first, &second);
    // And a third time, the state is still there.
    assert_eq!(f.set_state(st), fmi2OK);
    let third = f.steps(a, b);
    f.same(&first, &third);
    assert_eq!(f.free_state(&mut st), fmi2OK);
    assert!(st.is_null());
}

/// After SetFMUstate the communication point is the snapshot's: the later one is refused.
pub fn set_state_restores_the_communication_point<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let (a, b) = (tenths::<M>(1), tenths::<M>(2));
    let f = s.fmu("time");
    f.init();
    f.steps(0, a);
    let mut st: fmi2FMUstate = null_mut();
    assert_eq!(f.get_state(&mut st), fmi2OK);
    f.steps(a, b);
    assert_eq!(f.set_state(st), fmi2OK);
    assert_eq!(f.step(f.tc(b), f.h()), fmi2Error, "tc(b) is no longer the communication point");
    let g = s.fmu("time2");
    g.init();
    g.steps(0, a);
    let mut st: fmi2FMUstate = null_mut();
    assert_eq!(g.get_state(&mut st), fmi2OK);
    g.steps(a, b);
    assert_eq!(g.set_state(st), fmi2OK);
    assert!(g.step(g.tc(a), g.h()) <= fmi2Warning);
}

/// Serialize at 30 %, restore the bytes in a fresh instance still in Instantiated (with
/// other parameters set, which the state overrides), continue: identical to the original.
pub fn serialized_state_continues_in_a_fresh_instance<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let (at, n) = (tenths::<M>(3), run_steps::<M>());
    let a = s.fmu("a");
    a.init();
    a.steps(0, at);
    let out_at = a.output_bits();
    let bytes = a.serialize();
    let rest_a = a.steps(at, n);

    let b = s.fmu("b");
    let dirty = dirty_parameters::<M>();
    if dirty.is_empty() {
        skip::<M>("serialized_state_continues_in_a_fresh_instance", "no parameter to set in the fresh instance");
    }
    for (v, x) in &dirty {
        assert_eq!(b.set_value(v.vr, x), fmi2OK, "{} = {x:?}", v.name);
    }
    assert_eq!(b.fsm_state(), fsm::INSTANTIATED);
    assert_eq!(b.restore_bytes(&bytes), fmi2OK);
    assert_eq!(b.fsm_state(), fsm::STEP_COMPLETE);
    assert_eq!(b.output_bits(), out_at);
    for (v, _) in &dirty {
        assert_eq!(b.value(v), a.value(v), "{} restored from the state, not the one set", v.name);
        assert_eq!(b.value(v), start::<M>(v), "{} is the start value again", v.name);
    }
    let rest_b = b.steps(at, n);
    b.same(&rest_a, &rest_b);
    // The fresh instance's state bytes at the end equal the original's.
    assert_eq!(a.serialize(), b.serialize());
}

/// The same, with the bytes restored in a fresh instance that has been initialized and run
/// elsewhere, and in one in Error, StepFailed, Terminated.
pub fn serialized_state_restores_over_any_state<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let at = tenths::<M>(3);
    let a = s.fmu("a");
    a.init();
    a.steps(0, at);
    let bytes = a.serialize();
    let rest_a = a.steps(at, at + tenths::<M>(1));
    for state in [fsm::INITIALIZATION_MODE, fsm::STEP_COMPLETE, fsm::TERMINATED, fsm::ERROR, fsm::STEP_FAILED] {
        let b = s.fmu("b");
        b.drive_to(state);
        assert_eq!(b.restore_bytes(&bytes), fmi2OK, "restore over state {}", fsm::name(state));
        assert!(!b.terminated());
        let rest_b = b.steps(at, at + tenths::<M>(1));
        b.same(&rest_a, &rest_b);
    }
}

/// The bytes are a pure function of the state: serializing twice gives the same bytes, and a
/// deserialized state serializes to the bytes it came from.
pub fn serialization_is_deterministic_and_idempotent<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let a = s.fmu("a");
    a.init();
    a.steps(0, tenths::<M>(4) + tenths::<M>(1) / 2);
    let one = a.serialize();
    let two = a.serialize();
    assert_eq!(one, two);
    let (st, mut h) = a.deserialize(&one);
    assert_eq!(st, fmi2OK);
    let (st, n) = a.serialized_size(h);
    assert_eq!(st, fmi2OK);
    assert_eq!(n, one.len());
    let mut again = vec![0u8; n];
    assert_eq!(a.serialize_state(h, &mut again), fmi2OK);
    assert_eq!(again, one);
    assert_eq!(a.free_state(&mut h), fmi2OK);
    // Pointer-free: the same state in another instance gives the same bytes.
    let b = s.fmu("b");
    assert_eq!(b.restore_bytes(&one), fmi2OK);
    assert_eq!(b.serialize(), one);
    // The size does not depend on time.
    let c = s.fmu("c");
    c.init();
    assert_eq!(c.serialize().len(), one.len());
}

/// Reset, then a second whole run equals the first: all outputs at all samples.
pub fn reset_then_second_run_equals_first<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let f = s.fmu("twice");
    let first = f.reference_run();
    assert_eq!(first.len(), run_steps::<M>() + 1);
    assert_eq!(f.reset(), fmi2OK);
    assert_eq!(f.fsm_state(), fsm::INSTANTIATED);
    let second = f.reference_run();
    f.same(&first, &second);
    // Reset after Terminate, too, and a third run.
    assert_eq!(f.terminate(), fmi2OK);
    assert_eq!(f.reset(), fmi2OK);
    let third = f.reference_run();
    f.same(&first, &third);
    // And equal to another instance's run.
    let g = s.fmu("other");
    let other = g.reference_run();
    g.same(&first, &other);
}

/// Reset restores start values: parameters and inputs set before are forgotten, and the
/// start time and stop time of the last experiment too; the outputs after initialization are
/// a fresh instance's.
pub fn reset_restores_start_values_time_and_counters<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let fresh = s.fmu("fresh");
    fresh.drive_to(fsm::INITIALIZATION_MODE);
    let settable: Vec<_> = rows::<M>(|v| v.settable() && v.ty != Type::String);
    let start_values: Vec<Value> = settable.iter().map(|v| fresh.value(v)).collect();
    assert!(fresh.exit_init() <= fmi2Warning);
    let fresh_outputs = fresh.output_bits();

    let f = s.fmu("reset");
    let (t0, h) = (f.t0(), f.h());
    let (t1, t2) = (t0 + 500.0 * h, t0 + 600.0 * h);
    assert_eq!(f.setup(t1, Some(t2)), fmi2OK);
    let dirty = dirty_parameters::<M>();
    for (v, x) in &dirty {
        assert_eq!(f.set_value(v.vr, x), fmi2OK, "{} = {x:?}", v.name);
    }
    let inputs = rows::<M>(|v| v.causality == Causality::Input && v.ty != Type::String);
    for v in &inputs {
        if let Some(x) = other::<M>(v) {
            assert_eq!(f.set_value(v.vr, &x), fmi2OK, "{} = {x:?}", v.name);
        }
    }
    assert_eq!(f.enter_init(), fmi2OK);
    assert!(f.exit_init() <= fmi2Warning);
    for k in 0..50 {
        assert!(f.step(t1 + k as f64 * h, h) <= fmi2Warning);
    }
    assert_eq!(f.reset(), fmi2OK);
    f.drive_to(fsm::INITIALIZATION_MODE);
    for (v, x) in settable.iter().zip(&start_values) {
        let y = f.value(v);
        let same = match (x, &y) {
            (Value::Real(a), Value::Real(b)) => a.to_bits() == b.to_bits(),
            _ => *x == y,
        };
        assert!(same, "{} after Reset: {y:?}, start {x:?}", v.name);
    }
    assert!(f.exit_init() <= fmi2Warning);
    assert_eq!(f.output_bits(), fresh_outputs, "the outputs after initialization are a fresh instance's");
    assert_eq!(f.real_status(fmi2LastSuccessfulTime), (fmi2OK, t0));
    // No stop time any more: a step beyond t2 is fine.
    assert!(f.step(t0, t2 - t0 + 100.0 * h) <= fmi2Warning);
}

/// GetFMUstate with *state != NULL reuses that state: the pointer stays, the content is the
/// new state, and one FreeFMUstate frees it.
pub fn get_state_reuses_a_non_null_slot<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let (a, b, c) = (tenths::<M>(1), tenths::<M>(2), tenths::<M>(3));
    let f = s.fmu("reuse");
    f.init();
    f.steps(0, a);
    let mut st: fmi2FMUstate = null_mut();
    assert_eq!(f.get_state(&mut st), fmi2OK);
    let first_ptr = st;
    f.steps(a, b);
    let at_b = f.output_bits();
    assert_eq!(f.get_state(&mut st), fmi2OK);
    assert_eq!(st, first_ptr, "the state is reused, not reallocated");
    let rest = f.steps(b, c);
    assert_eq!(f.set_state(st), fmi2OK);
    assert_eq!(f.output_bits(), at_b, "the reused state holds the later time");
    let again = f.steps(b, c);
    f.same(&rest, &again);
    assert_eq!(f.free_state(&mut st), fmi2OK);
    assert!(st.is_null());
    let mut stale = first_ptr;
    assert_eq!(f.free_state(&mut stale), fmi2Error, "freed once, gone");
}

/// DeSerialize into a slot that already holds a state reuses it as well.
pub fn deserialize_reuses_a_non_null_slot<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let (a, b) = (tenths::<M>(1), tenths::<M>(2));
    let f = s.fmu("reuse");
    f.init();
    f.steps(0, a);
    let at_a = f.serialize();
    let out_a = f.output_bits();
    f.steps(a, b);
    let mut st: fmi2FMUstate = null_mut();
    assert_eq!(f.get_state(&mut st), fmi2OK);
    let p = st;
    let status = unsafe { (s.api.fmi2DeSerializeFMUstate)(f.c, at_a.as_ptr() as *const fmi2Byte, at_a.len(), &mut st) };
    assert_eq!(status, fmi2OK);
    assert_eq!(st, p);
    assert_eq!(f.set_state(st), fmi2OK);
    assert_eq!(f.output_bits(), out_a);
    assert_eq!(f.free_state(&mut st), fmi2OK);
}

/// Several states are independent of each other.
pub fn several_states_are_independent<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let part = tenths::<M>(2);
    let f = s.fmu("many");
    f.init();
    let mut handles = Vec::new();
    let mut outs = Vec::new();
    for k in 0..5 {
        f.steps(k * part, (k + 1) * part);
        let mut st: fmi2FMUstate = null_mut();
        assert_eq!(f.get_state(&mut st), fmi2OK);
        handles.push(st);
        outs.push(f.output_bits());
    }
    for &i in &[3usize, 0, 4, 1, 2, 0] {
        assert_eq!(f.set_state(handles[i]), fmi2OK);
        assert_eq!(f.output_bits(), outs[i], "state {i}");
        // Stepping from a restored state does not change the stored one.
        f.steps((i + 1) * part, (i + 1) * part + 10);
    }
    // Free in another order than taken; the rest stay valid.
    let mut h2 = handles[2];
    assert_eq!(f.free_state(&mut h2), fmi2OK);
    assert_eq!(f.set_state(handles[4]), fmi2OK);
    assert_eq!(f.output_bits(), outs[4]);
    assert_eq!(f.set_state(handles[2]), fmi2Error, "freed");
}

/// FMU states survive fmi2Reset and bring the instance back to where they were taken.
pub fn state_survives_reset<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let (a, b) = (tenths::<M>(3), tenths::<M>(4));
    let f = s.fmu("reset");
    f.init();
    f.steps(0, a);
    let at_a = f.output_bits();
    let mut st: fmi2FMUstate = null_mut();
    assert_eq!(f.get_state(&mut st), fmi2OK);
    let rest = f.steps(a, b);
    assert_eq!(f.reset(), fmi2OK);
    assert_eq!(f.set_state(st), fmi2OK);
    assert_eq!(f.output_bits(), at_a);
    let again = f.steps(a, b);
    f.same(&rest, &again);
}

/// After fmi2Error, SetFMUstate to a state taken before restarts the simulation there (the
/// recovery FMI 2.0 describes for fmi2Error).
pub fn set_state_recovers_from_error<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let (a, b) = (tenths::<M>(3), tenths::<M>(4));
    let f = s.fmu("recover");
    f.init();
    f.steps(0, a);
    let mut st: fmi2FMUstate = null_mut();
    assert_eq!(f.get_state(&mut st), fmi2OK);
    let rest = f.steps(a, b);
    assert_eq!(f.step(f.t0() + 12300.0 * f.h(), f.h()), fmi2Error);
    assert_eq!(f.fsm_state(), fsm::ERROR);
    assert_eq!(f.set_state(st), fmi2OK);
    assert_eq!(f.fsm_state(), fsm::STEP_COMPLETE);
    let again = f.steps(a, b);
    f.same(&rest, &again);
}

/// A state taken in Instantiated with parameters set (and a stop time), restored in another
/// instance, then both initialized: the same run, and the stop time came along.
pub fn state_from_instantiated_with_parameters<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let n = run_steps::<M>();
    let a = s.fmu("a");
    let dirty = dirty_parameters::<M>();
    if dirty.is_empty() {
        skip::<M>("state_from_instantiated_with_parameters", "no parameter to set");
    }
    for (v, x) in &dirty {
        assert_eq!(a.set_value(v.vr, x), fmi2OK, "{} = {x:?}", v.name);
    }
    assert_eq!(a.setup(a.t0(), Some(a.tc(n))), fmi2OK);
    let bytes = a.serialize();
    let b = s.fmu("b");
    assert_eq!(b.restore_bytes(&bytes), fmi2OK);
    assert_eq!(b.fsm_state(), fsm::INSTANTIATED);
    for f in [&a, &b] {
        assert_eq!(f.enter_init(), fmi2OK);
        assert!(f.exit_init() <= fmi2Warning);
    }
    for (v, x) in &dirty {
        assert_eq!(&b.value(v), x, "{} came along", v.name);
    }
    let ra = a.steps(0, n);
    let rb = b.steps(0, n);
    b.same(&ra, &rb);
    // The stop time came along.
    assert_eq!(b.step(b.tc(n), b.h()), fmi2Error);
    b.assert_logged(fmi2Error, &["stopTime"]);
}

/// A state taken in InitializationMode returns there: ExitInitializationMode is legal again.
pub fn state_from_initialization_mode<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let n = tenths::<M>(2);
    let f = s.fmu("init");
    f.drive_to(fsm::INITIALIZATION_MODE);
    let mut st: fmi2FMUstate = null_mut();
    assert_eq!(f.get_state(&mut st), fmi2OK);
    assert!(f.exit_init() <= fmi2Warning);
    let first = f.steps(0, n);
    assert_eq!(f.set_state(st), fmi2OK);
    assert_eq!(f.fsm_state(), fsm::INITIALIZATION_MODE);
    assert!(f.exit_init() <= fmi2Warning);
    let second = f.steps(0, n);
    f.same(&first, &second);
}

/// Inputs and parameters set between steps are in the state.
pub fn state_holds_inputs_and_tunables_set_between_steps<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let (a0, b0) = (tenths::<M>(4), tenths::<M>(6));
    let a = s.fmu("a");
    a.init();
    a.steps(0, a0);
    let mut changed = Vec::new();
    let picks = [
        first::<M>(|v| v.causality == Causality::Input && v.ty == Type::Real),
        parameter::<M>(Type::Real, Variability::Tunable),
        rows::<M>(|v| v.causality == Causality::Input && v.ty == Type::Real).get(1).copied(),
        settable::<M>(Type::Integer),
        settable::<M>(Type::Boolean),
    ];
    for v in picks.into_iter().flatten() {
        if changed.iter().any(|(c, _): &(u32, Value)| *c == v.vr) {
            continue;
        }
        if let Some(x) = other::<M>(v) {
            assert_eq!(a.set_value(v.vr, &x), fmi2OK, "{} = {x:?}", v.name);
            changed.push((v.vr, x));
        }
    }
    if changed.is_empty() {
        skip::<M>("state_holds_inputs_and_tunables_set_between_steps", "no input or tunable parameter");
    }
    let outs = a.output_bits();
    let bytes = a.serialize();
    let rest_a = a.steps(a0, b0);
    let b = s.fmu("b");
    assert_eq!(b.restore_bytes(&bytes), fmi2OK);
    assert_eq!(b.output_bits(), outs);
    for (vr, x) in &changed {
        assert_eq!(&b.value(&M::variables()[*vr as usize]), x, "{} restored", b.name(*vr));
    }
    let rest_b = b.steps(a0, b0);
    b.same(&rest_a, &rest_b);
}

/// A state taken in StepFailed restores the failure in a fresh instance: the state, the
/// Terminated status, the last successful time and the last good outputs, bit for bit; no
/// DoStep there, Terminate and Reset are accepted.
pub fn step_failed_state_restores_in_a_fresh_instance<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let a = s.fmu("failed");
    a.drive_to(fsm::STEP_FAILED);
    let outs = a.output_bits();
    let (st, t_fail) = a.real_status(fmi2LastSuccessfulTime);
    assert_eq!(st, fmi2OK);
    assert!(a.terminated(), "StepFailed asks to terminate");
    let bytes = a.serialize();
    let b = s.fmu("fresh");
    assert_eq!(b.restore_bytes(&bytes), fmi2OK);
    assert_eq!(b.fsm_state(), fsm::STEP_FAILED);
    assert!(b.terminated());
    assert_eq!(b.real_status(fmi2LastSuccessfulTime), (fmi2OK, t_fail));
    assert_eq!(b.output_bits(), outs);
    assert_eq!(b.step(t_fail, b.h()), fmi2Error, "no DoStep in StepFailed");
    let c = s.fmu("fresh2");
    assert_eq!(c.restore_bytes(&bytes), fmi2OK);
    assert_eq!(c.terminate(), fmi2OK);
    assert_eq!(c.reset(), fmi2OK);
    c.init();
    assert!(!c.terminated(), "Reset forgets the request to terminate");
}

/// An FMU state handle of one instance restores into another instance of the same FMU only
/// through its bytes: the handle itself is refused there, the bytes continue the run.
pub fn fmu_state_into_another_instance<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let (at, to) = (tenths::<M>(3), tenths::<M>(5));
    let a = s.fmu("a");
    a.init();
    a.steps(0, at);
    let mut h: fmi2FMUstate = null_mut();
    assert_eq!(a.get_state(&mut h), fmi2OK);
    let (st, n) = a.serialized_size(h);
    assert_eq!(st, fmi2OK);
    let mut bytes = vec![0u8; n];
    assert_eq!(a.serialize_state(h, &mut bytes), fmi2OK);
    let rest_a = a.steps(at, to);
    let b = s.fmu("b");
    b.init();
    b.steps(0, tenths::<M>(1));
    assert_eq!(b.set_state(h), fmi2Error, "another instance's handle");
    b.assert_logged(fmi2Error, &["fmi2SetFMUstate"]);
    assert_eq!(b.reset(), fmi2OK);
    assert_eq!(b.restore_bytes(&bytes), fmi2OK);
    let rest_b = b.steps(at, to);
    b.same(&rest_a, &rest_b);
    assert_eq!(a.free_state(&mut h), fmi2OK);
}

/// Freeing states: each handle once, in any order, NULL ignored, a freed one refused
/// everywhere; FreeInstance frees those left.
pub fn freeing_states<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let f = s.fmu("free");
    f.init();
    let mut hs: Vec<fmi2FMUstate> = (0..4)
        .map(|k| {
            f.steps(k, k + 1);
            let mut h = null_mut();
            assert_eq!(f.get_state(&mut h), fmi2OK);
            h
        })
        .collect();
    let bytes = f.serialize();
    let (st, from_bytes) = f.deserialize(&bytes);
    assert_eq!(st, fmi2OK);
    hs.push(from_bytes);
    for i in [1usize, 4, 0] {
        let saved = hs[i];
        assert_eq!(f.free_state(&mut hs[i]), fmi2OK);
        assert!(hs[i].is_null());
        let mut again = saved;
        assert_eq!(f.free_state(&mut again), fmi2Error, "state {i} freed twice");
        assert_eq!(f.reset(), fmi2OK);
        assert_eq!(f.set_state(saved), fmi2Error, "state {i} freed");
        assert_eq!(f.reset(), fmi2OK);
        assert_eq!(f.serialized_size(saved).0, fmi2Error);
        assert_eq!(f.reset(), fmi2OK);
    }
    let mut null: fmi2FMUstate = null_mut();
    assert_eq!(f.free_state(&mut null), fmi2OK);
    // The others are still good.
    assert_eq!(f.set_state(hs[2]), fmi2OK);
    assert_eq!(f.set_state(hs[3]), fmi2OK);
    // hs[2] and hs[3] are left for fmi2FreeInstance.
}

/// An instance per thread on 4 threads, each running the reference run: the same results,
/// bit for bit, as one run on this thread.
pub fn threads_bit_identical_to_one<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let reference = s.fresh_run();
    let api = s.api;
    let step_failed = s.step_failed;
    let runs: Vec<Vec<Vec<u64>>> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..4)
            .map(|_| {
                scope.spawn(move || {
                    let suite = Suite::<M> { api, step_failed };
                    suite.fresh_run()
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().expect("a thread's run")).collect()
    });
    let f = s.fmu("names");
    for run in runs {
        f.same(&reference, &run);
    }
}
