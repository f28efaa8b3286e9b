//! Misuse of the FMI 2.0 boundary: illegal call sequences, bad pointers, bad arguments and
//! bad state bytes. Each must return an error status (or do nothing, for fmi2FreeInstance),
//! log through the host's logger with a category and the "%s" format where there is an
//! instance to log for, and leave the process running.

#![allow(clippy::type_complexity)]

use std::ffi::{CStr, CString, c_char};
use std::ptr::{null, null_mut};

use fmi2_export::types::fmi2Status::{self, *};
use fmi2_export::types::*;
use fmi2_export::{Causality, Model, Type, Variability, Variable};

use super::fsm::{
    ERROR as E, INITIALIZATION_MODE as N, INSTANTIATED as I, REACHABLE, STEP_COMPLETE as D, STEP_FAILED as F,
    TERMINATED as T,
};
use super::*;
use crate::api::Api;
use crate::log::Log;

/// Asserts the last call was refused as an illegal call sequence by `function` and that the
/// instance went to Error.
fn assert_illegal<M: Model>(f: &Fmu<M>, status: fmi2Status, function: &str) {
    assert_eq!(status, fmi2Error, "{function} must be refused: {:#?}", f.messages());
    f.assert_logged(fmi2Error, &[function, "illegal call sequence"]);
    assert!(f.messages().iter().any(|m| m.1 == "logStatusError"), "errors go to logStatusError");
    assert_eq!(f.fsm_state(), E, "an illegal call leaves the instance in Error");
}

/// fmi2Instantiate with raw arguments; `functions` None passes NULL.
fn instantiate_raw(
    api: &Api,
    name: fmi2String,
    fmu_type: i32,
    guid: fmi2String,
    functions: Option<&fmi2CallbackFunctions>,
) -> fmi2Component {
    let f = functions.map_or(null(), |f| f as *const fmi2CallbackFunctions);
    // SAFETY: NULL or valid strings and callbacks for the duration of the call.
    unsafe { (api.fmi2Instantiate)(name, fmu_type, guid, null(), f, 0, 0) }
}

fn guid<M: Model>() -> CString {
    CString::new(M::info().guid).unwrap()
}

fn vr_or_0<K>(v: Option<&Variable<K>>) -> u32 {
    v.map_or(0, |v| v.vr)
}

// ---------------------------------------------------------------------------------------
// The state table, cell by cell

const ANY: &[u16] = &[I, N, D, F, T, E];
const READABLE: &[u16] = &[N, D, F, T, E];
const SETTABLE: &[u16] = &[I, N, D];

/// One function of the table: its name, the reachable states the FMI 2.0 CS state table
/// (§4.2.4) allows it in, and a call with valid arguments.
struct Cell<M: Model> {
    name: &'static str,
    allowed: &'static [u16],
    call: Box<dyn Fn(&Fmu<M>) -> fmi2Status>,
}

fn state_round_trip<M: Model>(f: &Fmu<M>, then: impl FnOnce(&Fmu<M>, fmi2FMUstate) -> fmi2Status) -> fmi2Status {
    let mut s: fmi2FMUstate = null_mut();
    assert_eq!(f.get_state(&mut s), fmi2OK);
    let st = then(f, s);
    if !s.is_null() {
        f.free_state(&mut s);
    }
    st
}

/// A Get of one variable of `ty` (an output if there is one), or of none when the model has
/// no variable of that type: the state table applies to the empty call too.
fn get_cell<M: Model>(ty: Type) -> Box<dyn Fn(&Fmu<M>) -> fmi2Status> {
    let vrs: Vec<u32> = readable::<M>(ty).map(|v| v.vr).into_iter().collect();
    if vrs.is_empty() {
        skip::<M>(
            "state_table_every_cell",
            &format!("no {} variable: the Get{} cell makes an empty call", ty.xml(), ty.xml()),
        );
    }
    Box::new(move |f| match ty {
        Type::Real => f.reals(&vrs).0,
        Type::Integer => f.integers(&vrs).0,
        Type::Boolean => f.booleans(&vrs).0,
        Type::String => f.strings(&vrs).0,
    })
}

/// A Set of one variable of `ty` settable in Instantiated, InitializationMode and
/// StepComplete, to its start value, or of none.
fn set_cell<M: Model>(ty: Type) -> Box<dyn Fn(&Fmu<M>) -> fmi2Status> {
    match settable::<M>(ty) {
        Some(v) => {
            let (vr, value) = (v.vr, start::<M>(v));
            Box::new(move |f| f.set_value(vr, &value))
        }
        None => {
            skip::<M>(
                "state_table_every_cell",
                &format!("no {} input or tunable parameter: the Set{} cell makes an empty call", ty.xml(), ty.xml()),
            );
            Box::new(move |f| match ty {
                Type::Real => f.set_reals(&[], &[]),
                Type::Integer => f.set_integers(&[], &[]),
                Type::Boolean => f.set_booleans(&[], &[]),
                Type::String => f.set_strings(&[], &[]),
            })
        }
    }
}

fn cells<M: Model>() -> Vec<Cell<M>> {
    let out_real = vr_or_0(output::<M>(Type::Real));
    let in_real = vr_or_0(first::<M>(|v| v.ty == Type::Real && v.causality == Causality::Input));
    let (h, t0) = (M::info().experiment.step, M::info().experiment.start);
    vec![
        Cell {
            name: "fmi2SetDebugLogging",
            allowed: ANY,
            call: Box::new(|f| unsafe { (f.api().fmi2SetDebugLogging)(f.c, 1, 0, null()) }),
        },
        Cell { name: "fmi2SetupExperiment", allowed: &[I], call: Box::new(move |f| f.setup(t0, None)) },
        Cell { name: "fmi2EnterInitializationMode", allowed: &[I], call: Box::new(|f| f.enter_init()) },
        Cell { name: "fmi2ExitInitializationMode", allowed: &[N], call: Box::new(|f| f.exit_init()) },
        Cell { name: "fmi2Terminate", allowed: &[D, F], call: Box::new(|f| f.terminate()) },
        Cell { name: "fmi2Reset", allowed: ANY, call: Box::new(|f| f.reset()) },
        Cell { name: "fmi2GetReal", allowed: READABLE, call: get_cell(Type::Real) },
        Cell { name: "fmi2GetInteger", allowed: READABLE, call: get_cell(Type::Integer) },
        Cell { name: "fmi2GetBoolean", allowed: READABLE, call: get_cell(Type::Boolean) },
        Cell { name: "fmi2GetString", allowed: READABLE, call: get_cell(Type::String) },
        Cell { name: "fmi2SetReal", allowed: SETTABLE, call: set_cell(Type::Real) },
        Cell { name: "fmi2SetInteger", allowed: SETTABLE, call: set_cell(Type::Integer) },
        Cell { name: "fmi2SetBoolean", allowed: SETTABLE, call: set_cell(Type::Boolean) },
        Cell { name: "fmi2SetString", allowed: SETTABLE, call: set_cell(Type::String) },
        Cell {
            name: "fmi2GetFMUstate",
            allowed: ANY,
            call: Box::new(|f| {
                let mut s: fmi2FMUstate = null_mut();
                let st = f.get_state(&mut s);
                f.free_state(&mut s);
                st
            }),
        },
        Cell { name: "fmi2SetFMUstate", allowed: ANY, call: Box::new(|f| state_round_trip(f, |f, s| f.set_state(s))) },
        Cell {
            name: "fmi2FreeFMUstate",
            allowed: ANY,
            call: Box::new(|f| {
                let mut s: fmi2FMUstate = null_mut();
                assert_eq!(f.get_state(&mut s), fmi2OK);
                f.free_state(&mut s)
            }),
        },
        Cell {
            name: "fmi2SerializedFMUstateSize",
            allowed: ANY,
            call: Box::new(|f| state_round_trip(f, |f, s| f.serialized_size(s).0)),
        },
        Cell {
            name: "fmi2SerializeFMUstate",
            allowed: ANY,
            call: Box::new(|f| {
                state_round_trip(f, |f, s| {
                    let mut buf = vec![0u8; 1 << 16];
                    f.serialize_state(s, &mut buf)
                })
            }),
        },
        Cell {
            name: "fmi2DeSerializeFMUstate",
            allowed: ANY,
            call: Box::new(|f| {
                let bytes = f.serialize();
                let (st, mut s) = f.deserialize(&bytes);
                f.free_state(&mut s);
                st
            }),
        },
        Cell {
            name: "fmi2GetDirectionalDerivative",
            allowed: READABLE,
            call: Box::new(move |f| {
                let (dk, mut du) = (1.0, 0.0);
                unsafe { (f.api().fmi2GetDirectionalDerivative)(f.c, &out_real, 1, &in_real, 1, &dk, &mut du) }
            }),
        },
        Cell {
            name: "fmi2SetRealInputDerivatives",
            allowed: SETTABLE,
            call: Box::new(move |f| {
                let (order, v) = (1, 0.0);
                unsafe { (f.api().fmi2SetRealInputDerivatives)(f.c, &in_real, 1, &order, &v) }
            }),
        },
        Cell {
            name: "fmi2GetRealOutputDerivatives",
            allowed: &[D, F, T, E],
            call: Box::new(move |f| {
                let (order, mut v) = (1, 0.0);
                unsafe { (f.api().fmi2GetRealOutputDerivatives)(f.c, &out_real, 1, &order, &mut v) }
            }),
        },
        Cell { name: "fmi2DoStep", allowed: &[D], call: Box::new(move |f| f.step(t0, h)) },
        Cell { name: "fmi2CancelStep", allowed: &[], call: Box::new(|f| unsafe { (f.api().fmi2CancelStep)(f.c) }) },
        Cell { name: "fmi2GetStatus", allowed: &[D, F, T], call: Box::new(|f| f.status(fmi2DoStepStatus).0) },
        Cell {
            name: "fmi2GetRealStatus",
            allowed: &[D, F, T],
            call: Box::new(|f| f.real_status(fmi2LastSuccessfulTime).0),
        },
        Cell {
            name: "fmi2GetIntegerStatus",
            allowed: &[D, F, T],
            call: Box::new(|f| f.integer_status(fmi2DoStepStatus).0),
        },
        Cell { name: "fmi2GetBooleanStatus", allowed: &[D, F, T], call: Box::new(|f| f.bool_status(fmi2Terminated).0) },
        Cell {
            name: "fmi2GetStringStatus",
            allowed: &[D, F, T],
            call: Box::new(|f| f.string_status(fmi2DoStepStatus).0),
        },
    ]
}

/// Every function in every reachable state: refused with "illegal call sequence" (and the
/// instance in Error) exactly where the state table forbids it.
pub fn state_table_every_cell<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let mut checked = 0;
    let cells = cells::<M>();
    for state in REACHABLE {
        for cell in &cells {
            let f = s.fmu("misuse");
            f.drive_to(state);
            f.clear_log();
            let status = (cell.call)(&f);
            let illegal = f.messages().iter().any(|m| m.2.contains("illegal call sequence"));
            if cell.allowed.contains(&state) {
                assert!(
                    !illegal,
                    "{} must be allowed in {}: {status:?} {:#?}",
                    cell.name,
                    fsm::name(state),
                    f.messages()
                );
            } else {
                assert_eq!(status, fmi2Error, "{} in {}", cell.name, fsm::name(state));
                f.assert_logged(fmi2Error, &[cell.name, "illegal call sequence", fsm::name(state)]);
                assert_eq!(f.fsm_state(), E, "{} in {} leaves the instance in Error", cell.name, fsm::name(state));
            }
            f.assert_log_clean();
            checked += 1;
        }
    }
    assert_eq!(checked, 6 * 30);
}

pub fn do_step_before_init<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let f = s.fmu("misuse");
    let st = f.step(f.t0(), f.h());
    assert_illegal(&f, st, "fmi2DoStep");
    let f = s.fmu("misuse");
    f.drive_to(N);
    let st = f.step(f.t0(), f.h());
    assert_illegal(&f, st, "fmi2DoStep");
}

pub fn exit_init_without_enter<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let f = s.fmu("misuse");
    assert_eq!(f.setup(f.t0(), None), fmi2OK);
    let st = f.exit_init();
    assert_illegal(&f, st, "fmi2ExitInitializationMode");
    // and twice
    let f = s.fmu("misuse");
    f.init();
    let st = f.exit_init();
    assert_illegal(&f, st, "fmi2ExitInitializationMode");
}

pub fn setup_experiment_after_enter_or_init<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let f = s.fmu("misuse");
    f.drive_to(N);
    let st = f.setup(f.t0(), None);
    assert_illegal(&f, st, "fmi2SetupExperiment");
    let f = s.fmu("misuse");
    f.init();
    let st = f.setup(f.t0(), None);
    assert_illegal(&f, st, "fmi2SetupExperiment");
}

/// FMI 2.0 allows fmi2SetupExperiment anywhere in Instantiated and it does not leave that
/// state, so a second call is legal (as in the Reference FMUs); the later call wins. (For a
/// default step of 0.01 s at t0 = 0: setup(0, 1), setup(2, 3), a step of 0.5 s from 2, and
/// one of 0.6 s from 2.5, past the second stopTime.)
pub fn setup_experiment_twice_in_instantiated_last_wins<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let f = s.fmu("misuse");
    let (t0, h) = (f.t0(), f.h());
    let at = |k: f64| t0 + k * h;
    assert_eq!(f.setup(t0, Some(at(100.0))), fmi2OK);
    assert_eq!(f.setup(at(200.0), Some(at(300.0))), fmi2OK);
    assert_eq!(f.enter_init(), fmi2OK);
    assert!(f.exit_init() <= fmi2Warning);
    assert_eq!(f.real_status(fmi2LastSuccessfulTime), (fmi2OK, at(200.0)));
    assert!(f.step(at(200.0), 50.0 * h) <= fmi2Warning);
    assert_eq!(f.step(at(200.0) + 50.0 * h, 60.0 * h), fmi2Error, "past the second stopTime");
    f.assert_logged(fmi2Error, &["stopTime"]);
}

pub fn setup_experiment_rejects_bad_times<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let t0 = M::info().experiment.start;
    for (start, stop) in [(f64::NAN, None), (f64::INFINITY, None), (t0 + 1.0, Some(t0 + 0.5)), (t0, Some(f64::NAN))] {
        let f = s.fmu("misuse");
        assert_eq!(f.setup(start, stop), fmi2Error, "start {start} stop {stop:?}");
        f.assert_logged(fmi2Error, &["fmi2SetupExperiment"]);
        assert_eq!(f.fsm_state(), E);
    }
}

/// EnterInitializationMode without SetupExperiment starts at t0 = 0, and runs as one set up
/// at 0.
pub fn enter_init_without_setup_experiment_starts_at_zero<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let f = s.fmu("nosetup");
    assert_eq!(f.enter_init(), fmi2OK);
    assert!(f.exit_init() <= fmi2Warning);
    assert_eq!(f.real_status(fmi2LastSuccessfulTime), (fmi2OK, 0.0));
    let n = run_steps::<M>().min(100);
    let a = f.run(0.0, n);
    let g = s.fmu("setup");
    g.inst.init(0.0, None);
    let b = g.run(0.0, n);
    g.same(&a, &b);
}

pub fn enter_init_in_step_complete<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let f = s.fmu("misuse");
    f.init();
    assert!(f.step(f.t0(), f.h()) <= fmi2Warning);
    let st = f.enter_init();
    assert_illegal(&f, st, "fmi2EnterInitializationMode");
}

pub fn terminate_in_instantiated_and_init_mode<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let f = s.fmu("misuse");
    let st = f.terminate();
    assert_illegal(&f, st, "fmi2Terminate");
    let f = s.fmu("misuse");
    f.drive_to(N);
    let st = f.terminate();
    assert_illegal(&f, st, "fmi2Terminate");
}

pub fn get_real_in_instantiated<M: Model>(s: &Suite<M>) {
    let _g = shared();
    match output::<M>(Type::Real) {
        Some(v) => {
            let f = s.fmu("misuse");
            let (st, _) = f.reals(&[v.vr]);
            assert_illegal(&f, st, "fmi2GetReal");
        }
        None => skip::<M>("get_real_in_instantiated", "no Real output"),
    }
    // Parameters too: FMI 2.0 allows no Get in Instantiated.
    match first::<M>(|v| v.ty == Type::Real && v.causality == Causality::Parameter) {
        Some(v) => {
            let f = s.fmu("misuse");
            let (st, _) = f.reals(&[v.vr]);
            assert_illegal(&f, st, "fmi2GetReal");
        }
        None => skip::<M>("get_real_in_instantiated", "no Real parameter"),
    }
}

pub fn do_step_after_terminate<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let f = s.fmu("misuse");
    f.init();
    assert!(f.step(f.t0(), f.h()) <= fmi2Warning);
    assert_eq!(f.terminate(), fmi2OK);
    let st = f.step(f.tc(1), f.h());
    assert_illegal(&f, st, "fmi2DoStep");
    // and Terminate twice
    let f = s.fmu("misuse");
    f.drive_to(T);
    let st = f.terminate();
    assert_illegal(&f, st, "fmi2Terminate");
}

/// fmi2DoStep is synchronous, so there is never a step to cancel.
pub fn cancel_step_anytime<M: Model>(s: &Suite<M>) {
    let _g = shared();
    for state in REACHABLE {
        let f = s.fmu("misuse");
        f.drive_to(state);
        let st = unsafe { (f.api().fmi2CancelStep)(f.c) };
        assert_eq!(st, fmi2Error, "CancelStep in {}", fsm::name(state));
        f.assert_logged(fmi2Error, &["fmi2CancelStep"]);
        assert_eq!(f.fsm_state(), E);
    }
}

// ---------------------------------------------------------------------------------------
// Error state and recovery

/// The variables a host may set between steps, one per kind: the first Real input, the first
/// tunable Real parameter, and an input or tunable parameter of each other type; with their
/// start values.
fn settables<M: Model>() -> Vec<(&'static Variable<M::Key>, Value)> {
    let picks = [
        first::<M>(|v| v.ty == Type::Real && v.causality == Causality::Input),
        parameter::<M>(Type::Real, Variability::Tunable),
        settable::<M>(Type::Integer),
        settable::<M>(Type::Boolean),
        settable::<M>(Type::String),
    ];
    picks.into_iter().flatten().map(|v| (v, start::<M>(v))).collect()
}

/// In Error only Reset, FreeInstance, SetDebugLogging, the Gets (for debugging) and the FMU
/// state functions are accepted; the last outputs can still be read.
pub fn error_state_accepts_only_recovery_calls<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let f = s.fmu("misuse");
    f.init();
    let n = run_steps::<M>() * 3 / 10;
    f.steps(0, n);
    let before = f.real_outputs();
    assert_eq!(f.enter_init(), fmi2Error);
    assert_eq!(f.fsm_state(), E);
    // Gets give the last outputs, bit for bit.
    let after = f.real_outputs();
    assert_eq!(
        before.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
        after.iter().map(|v| v.to_bits()).collect::<Vec<_>>()
    );
    if let Some(p) = first::<M>(|v| v.ty == Type::Real && v.causality == Causality::Parameter) {
        assert_eq!(f.get(p.vr).to_bits(), f.get(p.vr).to_bits());
    }
    // Refused: stepping, setting, initializing, terminating, status queries.
    let (tc, h, t0) = (f.tc(n), f.h(), f.t0());
    let mut calls: Vec<(&str, Box<dyn Fn(&Fmu<M>) -> fmi2Status>)> =
        vec![("fmi2DoStep", Box::new(move |f: &Fmu<M>| f.step(tc, h)))];
    for (v, value) in settables::<M>() {
        let name = match v.ty {
            Type::Real => "fmi2SetReal",
            Type::Integer => "fmi2SetInteger",
            Type::Boolean => "fmi2SetBoolean",
            Type::String => "fmi2SetString",
        };
        calls.push((name, Box::new(move |f: &Fmu<M>| f.set_value(v.vr, &value))));
    }
    calls.extend([
        ("fmi2Terminate", Box::new(|f: &Fmu<M>| f.terminate()) as Box<dyn Fn(&Fmu<M>) -> fmi2Status>),
        ("fmi2SetupExperiment", Box::new(move |f: &Fmu<M>| f.setup(t0, None))),
        ("fmi2EnterInitializationMode", Box::new(|f: &Fmu<M>| f.enter_init())),
        ("fmi2ExitInitializationMode", Box::new(|f: &Fmu<M>| f.exit_init())),
        ("fmi2GetBooleanStatus", Box::new(|f: &Fmu<M>| f.bool_status(fmi2Terminated).0)),
        ("fmi2GetRealStatus", Box::new(|f: &Fmu<M>| f.real_status(fmi2LastSuccessfulTime).0)),
    ]);
    for (name, call) in calls {
        f.clear_log();
        assert_eq!(call(&f), fmi2Error, "{name} in Error");
        f.assert_logged(fmi2Error, &[name, "illegal call sequence", "Error"]);
        assert_eq!(f.fsm_state(), E);
    }
    // Accepted: FMU state functions and SetDebugLogging.
    let mut st: fmi2FMUstate = null_mut();
    assert_eq!(f.get_state(&mut st), fmi2OK);
    assert_eq!(f.set_state(st), fmi2OK);
    assert_eq!(f.free_state(&mut st), fmi2OK);
    assert_eq!(unsafe { (f.api().fmi2SetDebugLogging)(f.c, 0, 0, null()) }, fmi2OK);
    // Reset brings it back to Instantiated.
    assert_eq!(f.reset(), fmi2OK);
    assert_eq!(f.fsm_state(), I);
}

/// Reset from Error, then a whole run equals a fresh instance's run bit for bit. The
/// instance is dirtied first: parameters of each kind set to other values, half a run, an
/// input changed, then an error.
pub fn reset_from_error_then_run_equals_fresh_run<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let reference = s.fresh_run();
    let f = s.fmu("misuse");
    for (v, x) in dirty_parameters::<M>() {
        assert_eq!(f.set_value(v.vr, &x), fmi2OK, "{} = {x:?}: {:#?}", v.name, f.messages());
    }
    f.init();
    let n = run_steps::<M>() / 2;
    f.steps(0, n);
    match first::<M>(|v| v.ty == Type::Real && v.causality == Causality::Input) {
        Some(v) => {
            let x = other::<M>(v).expect("another value");
            assert_eq!(f.set_value(v.vr, &x), fmi2OK, "{} = {x:?}", v.name);
        }
        None => skip::<M>("reset_from_error_then_run_equals_fresh_run", "no Real input to change"),
    }
    assert_eq!(f.step(f.tc(n) + 100.0 * f.h(), f.h()), fmi2Error, "wrong communication point");
    assert_eq!(f.fsm_state(), E);
    assert_eq!(f.reset(), fmi2OK);
    assert_eq!(f.fsm_state(), I);
    let again = f.reference_run();
    f.same(&reference, &again);
    assert!(!f.terminated());
}

/// Reset is allowed in every reachable state and always gives the fresh run.
pub fn reset_from_every_state<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let reference = s.fresh_run();
    for state in REACHABLE {
        let f = s.fmu("misuse");
        f.drive_to(state);
        assert_eq!(f.reset(), fmi2OK, "Reset in {}", fsm::name(state));
        let again = f.reference_run();
        f.same(&reference, &again);
    }
}

// ---------------------------------------------------------------------------------------
// Bad component pointers

/// Calls every function that takes a component with `c` and otherwise valid arguments;
/// returns (name, status) for all but FreeInstance (which returns nothing).
fn call_everything(api: &Api, c: fmi2Component) -> Vec<(&'static str, fmi2Status)> {
    let vr: fmi2ValueReference = 0;
    let (mut r, mut i, mut b, mut s) = (0.0f64, 0i32, 0i32, null::<c_char>());
    let dv = 1.0f64;
    let cat = c"logEvents".as_ptr();
    let mut st: fmi2FMUstate = null_mut();
    let mut n = 0usize;
    let mut buf = [0u8; 64];
    let order = 1;
    let a = api;
    // SAFETY: valid arguments but for the component, which the FMU must check.
    unsafe {
        vec![
            ("fmi2SetDebugLogging", (a.fmi2SetDebugLogging)(c, 1, 1, &cat)),
            ("fmi2SetupExperiment", (a.fmi2SetupExperiment)(c, 0, 0.0, 0.0, 0, 0.0)),
            ("fmi2EnterInitializationMode", (a.fmi2EnterInitializationMode)(c)),
            ("fmi2ExitInitializationMode", (a.fmi2ExitInitializationMode)(c)),
            ("fmi2Terminate", (a.fmi2Terminate)(c)),
            ("fmi2Reset", (a.fmi2Reset)(c)),
            ("fmi2GetReal", (a.fmi2GetReal)(c, &vr, 1, &mut r)),
            ("fmi2GetInteger", (a.fmi2GetInteger)(c, &vr, 1, &mut i)),
            ("fmi2GetBoolean", (a.fmi2GetBoolean)(c, &vr, 1, &mut b)),
            ("fmi2GetString", (a.fmi2GetString)(c, &vr, 1, &mut s)),
            ("fmi2SetReal", (a.fmi2SetReal)(c, &vr, 1, &r)),
            ("fmi2SetInteger", (a.fmi2SetInteger)(c, &vr, 1, &i)),
            ("fmi2SetBoolean", (a.fmi2SetBoolean)(c, &vr, 1, &b)),
            ("fmi2SetString", (a.fmi2SetString)(c, &vr, 1, &s)),
            ("fmi2GetFMUstate", (a.fmi2GetFMUstate)(c, &mut st)),
            ("fmi2SetFMUstate", (a.fmi2SetFMUstate)(c, st)),
            ("fmi2FreeFMUstate", (a.fmi2FreeFMUstate)(c, &mut st)),
            ("fmi2SerializedFMUstateSize", (a.fmi2SerializedFMUstateSize)(c, st, &mut n)),
            ("fmi2SerializeFMUstate", (a.fmi2SerializeFMUstate)(c, st, buf.as_mut_ptr() as *mut c_char, buf.len())),
            (
                "fmi2DeSerializeFMUstate",
                (a.fmi2DeSerializeFMUstate)(c, buf.as_ptr() as *const c_char, buf.len(), &mut st),
            ),
            ("fmi2GetDirectionalDerivative", (a.fmi2GetDirectionalDerivative)(c, &vr, 1, &vr, 1, &dv, &mut r)),
            ("fmi2SetRealInputDerivatives", (a.fmi2SetRealInputDerivatives)(c, &vr, 1, &order, &dv)),
            ("fmi2GetRealOutputDerivatives", (a.fmi2GetRealOutputDerivatives)(c, &vr, 1, &order, &mut r)),
            ("fmi2DoStep", (a.fmi2DoStep)(c, 0.0, 0.01, 1)),
            ("fmi2CancelStep", (a.fmi2CancelStep)(c)),
            ("fmi2GetStatus", (a.fmi2GetStatus)(c, fmi2DoStepStatus, &mut i)),
            ("fmi2GetRealStatus", (a.fmi2GetRealStatus)(c, fmi2LastSuccessfulTime, &mut r)),
            ("fmi2GetIntegerStatus", (a.fmi2GetIntegerStatus)(c, fmi2DoStepStatus, &mut i)),
            ("fmi2GetBooleanStatus", (a.fmi2GetBooleanStatus)(c, fmi2Terminated, &mut b)),
            ("fmi2GetStringStatus", (a.fmi2GetStringStatus)(c, fmi2DoStepStatus, &mut s)),
        ]
    }
}

pub fn null_component_to_every_function<M: Model>(s: &Suite<M>) {
    let results = call_everything(s.api, null_mut());
    assert_eq!(results.len(), 30);
    for (name, st) in results {
        assert_eq!(st, fmi2Error, "{name}(NULL)");
    }
    unsafe { (s.api.fmi2FreeInstance)(null_mut()) };
}

pub fn garbage_component_to_every_function<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let api = s.api;
    let mut local: u64 = 0x1234_5678_9abc_def0;
    let garbage = &mut local as *mut u64 as fmi2Component;
    for (name, st) in call_everything(api, garbage) {
        assert_eq!(st, fmi2Error, "{name}(pointer to a u64)");
    }
    let mut r = 0.0;
    let vr = 0;
    assert_eq!(unsafe { (api.fmi2DoStep)(garbage, 0.0, 0.01, 1) }, fmi2Error);
    assert_eq!(unsafe { (api.fmi2GetReal)(garbage, &vr, 1, &mut r) }, fmi2Error);
    unsafe { (api.fmi2FreeInstance)(garbage) };
    assert_eq!(local, 0x1234_5678_9abc_def0, "nothing was written through the garbage pointer");
    // A misaligned pointer into a live instance is not an instance either.
    let f = s.fmu("misuse");
    let inside = (f.c as *mut u8).wrapping_add(1) as fmi2Component;
    assert_eq!(unsafe { (api.fmi2DoStep)(inside, 0.0, 0.01, 1) }, fmi2Error);
    unsafe { (api.fmi2FreeInstance)(inside) };
    f.init();
    assert_eq!(f.step(f.t0(), f.h()), fmi2OK, "the real instance is untouched");
}

/// A freed instance's pointer is refused by everything (no use after free), and freeing it
/// again does nothing.
pub fn freed_instance_pointer<M: Model>(s: &Suite<M>) {
    let _g = exclusive();
    let api = s.api;
    let log = Log::new();
    let functions = log.callbacks();
    let name = CString::new("freed").unwrap();
    let guid = guid::<M>();
    let c = instantiate_raw(api, name.as_ptr(), fmi2CoSimulation, guid.as_ptr(), Some(&functions));
    assert!(!c.is_null());
    assert_eq!(unsafe { (api.fmi2SetupExperiment)(c, 0, 0.0, 0.0, 0, 0.0) }, fmi2OK);
    unsafe { (api.fmi2FreeInstance)(c) };
    for (name, st) in call_everything(api, c) {
        assert_eq!(st, fmi2Error, "{name}(freed instance)");
    }
    unsafe { (api.fmi2FreeInstance)(c) };
    unsafe { (api.fmi2FreeInstance)(c) };
    assert!(log.messages().is_empty(), "a freed instance logs nothing: {:?}", log.messages());
}

pub fn free_instance_twice_and_null_are_harmless<M: Model>(s: &Suite<M>) {
    let _g = exclusive();
    let api = s.api;
    unsafe { (api.fmi2FreeInstance)(null_mut()) };
    let f = s.fmu("misuse");
    f.init();
    let c = f.c;
    unsafe { (api.fmi2FreeInstance)(c) };
    unsafe { (api.fmi2FreeInstance)(c) };
    unsafe { (api.fmi2FreeInstance)(null_mut()) };
    // The Fmu's Drop frees it a third time.
    drop(f);
    let g = s.fmu("misuse");
    g.init();
    assert_eq!(g.step(g.t0(), g.h()), fmi2OK);
}

/// FreeInstance is allowed in every state, including after state handles were taken (it
/// frees them too).
pub fn free_instance_in_every_state_with_states_outstanding<M: Model>(s: &Suite<M>) {
    let _g = shared();
    for state in REACHABLE {
        let f = s.fmu("misuse");
        f.drive_to(state);
        let mut st: fmi2FMUstate = null_mut();
        assert_eq!(f.get_state(&mut st), fmi2OK);
        let bytes = f.serialize();
        let (st, _s2) = f.deserialize(&bytes);
        assert_eq!(st, fmi2OK);
        drop(f);
    }
}

pub fn many_instantiate_free_cycles<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let log = Log::new();
    let functions = log.callbacks();
    let name = CString::new("cycle").unwrap();
    let guid = guid::<M>();
    for _ in 0..10_000 {
        let c = instantiate_raw(s.api, name.as_ptr(), fmi2CoSimulation, guid.as_ptr(), Some(&functions));
        assert!(!c.is_null());
        unsafe { (s.api.fmi2FreeInstance)(c) };
    }
    assert!(log.problems().is_empty());
}

// ---------------------------------------------------------------------------------------
// fmi2Instantiate

fn bad_instantiate<M: Model>(s: &Suite<M>, name: Option<&str>, fmu_type: i32, guid_s: Option<&str>, expect: &[&str]) {
    let log = Log::new();
    let functions = log.callbacks();
    let name_c = name.map(|n| CString::new(n).unwrap());
    let guid_c = guid_s.map(|g| CString::new(g).unwrap());
    let name_p = name_c.as_ref().map_or(null(), |n| n.as_ptr());
    let guid_p = guid_c.as_ref().map_or(null(), |g| g.as_ptr());
    let c = instantiate_raw(s.api, name_p, fmu_type, guid_p, Some(&functions));
    assert!(c.is_null(), "instantiate({name:?}, {fmu_type}, {guid_s:?}) must fail");
    let msgs = log.messages();
    assert!(log.problems().is_empty(), "{:?}", log.problems());
    assert!(
        msgs.iter()
            .any(|(s, cat, text)| *s == fmi2Error as i32 && !cat.is_empty() && expect.iter().all(|e| text.contains(e))),
        "expected an error containing {expect:?}, got {msgs:?}"
    );
    assert!(log.names().iter().all(|n| !n.is_empty()), "a non-empty instanceName in every logger call");
    // Without a logger it fails the same way, silently.
    let mut no_logger = log.callbacks();
    no_logger.logger = None;
    let c = instantiate_raw(s.api, name_p, fmu_type, guid_p, Some(&no_logger));
    assert!(c.is_null());
}

pub fn instantiate_refuses_bad_arguments<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let good = M::info().guid;
    bad_instantiate(s, None, fmi2CoSimulation, Some(good), &["instanceName"]);
    bad_instantiate(s, Some(""), fmi2CoSimulation, Some(good), &["instanceName"]);
    bad_instantiate(s, Some("   "), fmi2CoSimulation, Some(good), &["instanceName"]);
    bad_instantiate(s, Some("\t\n"), fmi2CoSimulation, Some(good), &["instanceName"]);
    let zero = "{00000000-0000-0000-0000-000000000000}";
    if good != zero {
        bad_instantiate(s, Some("x"), fmi2CoSimulation, Some(zero), &["fmuGUID", zero]);
    }
    bad_instantiate(s, Some("x"), fmi2CoSimulation, Some(""), &["fmuGUID"]);
    let mut near: Vec<char> = good.chars().collect();
    match near.iter().rposition(|c| c.is_ascii_hexdigit()) {
        Some(k) => {
            near[k] = if near[k] == '0' { '1' } else { '0' };
            let near: String = near.into_iter().collect();
            bad_instantiate(s, Some("x"), fmi2CoSimulation, Some(&near), &["fmuGUID"]);
        }
        None => skip::<M>("instantiate_refuses_bad_arguments", "no hex digit in the GUID to change"),
    }
    bad_instantiate(s, Some("x"), fmi2CoSimulation, None, &["fmuGUID", "NULL"]);
    bad_instantiate(s, Some("x"), fmi2ModelExchange, Some(good), &["fmuType", "0"]);
    bad_instantiate(s, Some("x"), 7, Some(good), &["fmuType", "7"]);
    bad_instantiate(s, Some("x"), -1, Some(good), &["fmuType"]);
    // NULL functions: NULL, no crash, nothing to log with.
    let name = CString::new("x").unwrap();
    let g = guid::<M>();
    assert!(instantiate_raw(s.api, name.as_ptr(), fmi2CoSimulation, g.as_ptr(), None).is_null());
    assert!(instantiate_raw(s.api, null(), 0, null(), None).is_null());
    // A GUID with the right prefix but trailing text.
    let long = format!("{good}x");
    bad_instantiate(s, Some("x"), fmi2CoSimulation, Some(&long), &["fmuGUID"]);
}

/// An instance made without a logger works, and its errors go nowhere without a crash.
pub fn instance_without_logger<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let api = s.api;
    let log = Log::new();
    let mut functions = log.callbacks();
    functions.logger = None;
    let name = CString::new("silent").unwrap();
    let g = guid::<M>();
    let (t0, h) = (M::info().experiment.start, M::info().experiment.step);
    let c = instantiate_raw(api, name.as_ptr(), fmi2CoSimulation, g.as_ptr(), Some(&functions));
    assert!(!c.is_null());
    unsafe {
        assert_eq!((api.fmi2DoStep)(c, t0, h, 1), fmi2Error);
        assert_eq!((api.fmi2Reset)(c), fmi2OK);
        assert_eq!((api.fmi2SetupExperiment)(c, 0, 0.0, t0, 0, 0.0), fmi2OK);
        assert_eq!((api.fmi2EnterInitializationMode)(c), fmi2OK);
        assert!((api.fmi2ExitInitializationMode)(c) <= fmi2Warning);
        for k in 0..run_steps::<M>() {
            assert!((api.fmi2DoStep)(c, t0 + k as f64 * h, h, 1) <= fmi2Warning);
        }
        (api.fmi2FreeInstance)(c);
    }
}

/// The FMU copies logger and componentEnvironment out of fmi2CallbackFunctions: the struct
/// may be gone after fmi2Instantiate returns (FMI 2.0.5).
pub fn callbacks_struct_is_not_kept<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let api = s.api;
    let log = Log::new();
    let mut functions = Box::new(log.callbacks());
    let name = CString::new("copied").unwrap();
    let g = guid::<M>();
    let c = instantiate_raw(api, name.as_ptr(), fmi2CoSimulation, g.as_ptr(), Some(&functions));
    assert!(!c.is_null());
    functions.logger = None;
    functions.componentEnvironment = null_mut();
    drop(functions);
    assert_eq!(unsafe { (api.fmi2DoStep)(c, 0.0, 0.01, 1) }, fmi2Error);
    let msgs = log.messages();
    assert!(msgs.iter().any(|m| m.2.contains("fmi2DoStep")), "the copied logger and environment are used: {msgs:?}");
    assert!(log.names().iter().all(|n| n == "copied"), "the instance name is passed");
    unsafe { (api.fmi2FreeInstance)(c) };
}

/// Two instances log to their own environments.
pub fn component_environment_is_per_instance<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let a = s.fmu("a");
    let b = s.fmu("b");
    assert_eq!(a.step(a.t0(), a.h()), fmi2Error);
    assert!(b.messages().is_empty());
    assert!(a.log.names().iter().all(|n| n == "a"));
    assert_eq!(b.enter_init(), fmi2OK);
    assert_eq!(b.enter_init(), fmi2Error);
    assert_eq!(a.messages().len(), 1);
    assert!(b.log.names().iter().all(|n| n == "b"));
}

/// The instance name "(unnamed)" is a valid name; fmi2Instantiate compares the shown name
/// against its own placeholder instead of checking the argument.
pub fn instance_named_like_the_placeholder<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let f = crate::Instance::instantiate(s.api, "(unnamed)", M::info().guid, false, Log::new());
    assert!(f.is_some(), "\"(unnamed)\" is a non-blank name");
}

pub fn version_and_types_platform_are_static<M: Model>(s: &Suite<M>) {
    let api = s.api;
    let (v1, v2) = unsafe { ((api.fmi2GetVersion)(), (api.fmi2GetVersion)()) };
    assert_eq!(v1, v2);
    assert_eq!(unsafe { CStr::from_ptr(v1) }.to_str().unwrap(), "2.0");
    let (p1, p2) = unsafe { ((api.fmi2GetTypesPlatform)(), (api.fmi2GetTypesPlatform)()) };
    assert_eq!(p1, p2);
    assert_eq!(unsafe { CStr::from_ptr(p1) }.to_str().unwrap(), "default");
}

// ---------------------------------------------------------------------------------------
// Array arguments

pub fn null_arrays_with_nvr_positive_error<M: Model>(s: &Suite<M>) {
    let _g = shared();
    type Call = fn(&Api, fmi2Component, *const u32, usize, bool) -> fmi2Status;
    let calls: [(&str, Type, bool, Call); 8] = [
        ("fmi2GetReal", Type::Real, false, |a, c, vr, n, nullv| unsafe {
            let mut v = [0.0; 4];
            (a.fmi2GetReal)(c, vr, n, if nullv { null_mut() } else { v.as_mut_ptr() })
        }),
        ("fmi2GetInteger", Type::Integer, false, |a, c, vr, n, nullv| unsafe {
            let mut v = [0; 4];
            (a.fmi2GetInteger)(c, vr, n, if nullv { null_mut() } else { v.as_mut_ptr() })
        }),
        ("fmi2GetBoolean", Type::Boolean, false, |a, c, vr, n, nullv| unsafe {
            let mut v = [0; 4];
            (a.fmi2GetBoolean)(c, vr, n, if nullv { null_mut() } else { v.as_mut_ptr() })
        }),
        ("fmi2GetString", Type::String, false, |a, c, vr, n, nullv| unsafe {
            let mut v = [null(); 4];
            (a.fmi2GetString)(c, vr, n, if nullv { null_mut() } else { v.as_mut_ptr() })
        }),
        ("fmi2SetReal", Type::Real, true, |a, c, vr, n, nullv| unsafe {
            let v = [0.0; 4];
            (a.fmi2SetReal)(c, vr, n, if nullv { null() } else { v.as_ptr() })
        }),
        ("fmi2SetInteger", Type::Integer, true, |a, c, vr, n, nullv| unsafe {
            let v = [0; 4];
            (a.fmi2SetInteger)(c, vr, n, if nullv { null() } else { v.as_ptr() })
        }),
        ("fmi2SetBoolean", Type::Boolean, true, |a, c, vr, n, nullv| unsafe {
            let v = [0; 4];
            (a.fmi2SetBoolean)(c, vr, n, if nullv { null() } else { v.as_ptr() })
        }),
        ("fmi2SetString", Type::String, true, |a, c, vr, n, nullv| unsafe {
            let v = [c"x".as_ptr(); 4];
            (a.fmi2SetString)(c, vr, n, if nullv { null() } else { v.as_ptr() })
        }),
    ];
    for (name, ty, set, call) in calls {
        // nvr = 0 with NULL arrays is fine.
        let f = s.fmu("misuse");
        f.init();
        assert_eq!(call(s.api, f.c, null(), 0, true), fmi2OK, "{name} with nvr = 0 and NULL arrays");
        assert_eq!(call(s.api, f.c, null(), 0, false), fmi2OK);
        assert_eq!(f.fsm_state(), D);
        // NULL vr[] with nvr > 0.
        assert_eq!(call(s.api, f.c, null(), 1, false), fmi2Error, "{name} with NULL vr[]");
        f.assert_logged(fmi2Error, &[name, "vr[]", "NULL"]);
        assert_eq!(f.fsm_state(), E);
        // NULL value[] with nvr > 0, for a variable of the type (the arrays are checked
        // before any value reference).
        let f = s.fmu("misuse");
        f.init();
        let var = if set { settable::<M>(ty).or_else(|| readable::<M>(ty)) } else { readable::<M>(ty) };
        let vr = vr_or_0(var);
        assert_eq!(call(s.api, f.c, &vr, 1, true), fmi2Error, "{name} with NULL value[]");
        f.assert_logged(fmi2Error, &[name, "value[]", "NULL"]);
        assert_eq!(f.fsm_state(), E);
    }
}

/// Several value references in one call, including repeats, are all served.
pub fn vectors_of_value_references<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let f = s.fmu("misuse");
    f.init();
    let outs = f.vrs(Type::Real, Causality::Output);
    let Some(&o1) = outs.first() else {
        return skip::<M>("vectors_of_value_references", "no Real output");
    };
    let o2 = *outs.get(1).unwrap_or(&o1);
    let mut vrs = vec![o1, o2, o1];
    let param = first::<M>(|v| v.ty == Type::Real && v.causality == Causality::Parameter);
    if let Some(p) = param {
        vrs.push(p.vr);
    }
    let (st, v) = f.reals(&vrs);
    assert_eq!(st, fmi2OK);
    assert_eq!(v[0].to_bits(), v[2].to_bits());
    if let Some(p) = param {
        assert_eq!(v[3].to_bits(), f.get(p.vr).to_bits());
    }
    assert!(v.iter().all(|x| x.is_finite()));
}

// ---------------------------------------------------------------------------------------
// Value references

pub fn unknown_value_reference_errors_and_names_it<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let unknown: u32 = 9999.max(M::variables().len() as u32 + 9999);
    let f = s.fmu("misuse");
    f.init();
    let (st, _) = f.reals(&[unknown]);
    assert_eq!(st, fmi2Error);
    f.assert_logged(fmi2Error, &["fmi2GetReal", &unknown.to_string()]);
    assert_eq!(f.fsm_state(), E);

    let u = unknown;
    let calls: [(&str, u32, Box<dyn Fn(&Api, fmi2Component) -> fmi2Status>); 8] = [
        ("fmi2GetInteger", u, Box::new(move |a, c| unsafe { (a.fmi2GetInteger)(c, &u, 1, &mut 0) })),
        ("fmi2GetBoolean", u, Box::new(move |a, c| unsafe { (a.fmi2GetBoolean)(c, &u, 1, &mut 0) })),
        ("fmi2GetString", u, Box::new(move |a, c| unsafe { (a.fmi2GetString)(c, &u, 1, &mut null()) })),
        ("fmi2SetReal", u, Box::new(move |a, c| unsafe { (a.fmi2SetReal)(c, &u, 1, &1.0) })),
        ("fmi2SetInteger", u, Box::new(move |a, c| unsafe { (a.fmi2SetInteger)(c, &u, 1, &1) })),
        ("fmi2SetBoolean", u, Box::new(move |a, c| unsafe { (a.fmi2SetBoolean)(c, &u, 1, &1) })),
        ("fmi2SetString", u, Box::new(move |a, c| unsafe { (a.fmi2SetString)(c, &u, 1, &c"x".as_ptr()) })),
        ("fmi2GetReal", u32::MAX, Box::new(|a, c| unsafe { (a.fmi2GetReal)(c, &u32::MAX, 1, &mut 0.0) })),
    ];
    for (name, vr, call) in calls {
        let f = s.fmu("misuse");
        f.init();
        assert_eq!(call(s.api, f.c), fmi2Error, "{name}");
        f.assert_logged(fmi2Error, &[name, &vr.to_string()]);
    }
}

/// A value reference of another type: the log names the VR and the variable.
pub fn value_reference_of_the_wrong_type<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let mut checked = 0;
    // (the variable's type, the function of another type, a call of it)
    type Call = fn(&Api, fmi2Component, u32) -> fmi2Status;
    let cases: [(Type, &str, Call); 4] = [
        (Type::Real, "fmi2GetInteger", |a, c, vr| unsafe { (a.fmi2GetInteger)(c, &vr, 1, &mut 0) }),
        (Type::Integer, "fmi2GetReal", |a, c, vr| unsafe { (a.fmi2GetReal)(c, &vr, 1, &mut 0.0) }),
        (Type::Boolean, "fmi2SetReal", |a, c, vr| unsafe { (a.fmi2SetReal)(c, &vr, 1, &1.0) }),
        (Type::String, "fmi2GetBoolean", |a, c, vr| unsafe { (a.fmi2GetBoolean)(c, &vr, 1, &mut 0) }),
    ];
    for (ty, name, call) in cases {
        let var =
            if name.contains("Set") { settable::<M>(ty).or_else(|| readable::<M>(ty)) } else { readable::<M>(ty) };
        let Some(var) = var else {
            skip::<M>("value_reference_of_the_wrong_type", &format!("no {} variable to pass to {name}", ty.xml()));
            continue;
        };
        let f = s.fmu("misuse");
        f.init();
        assert_eq!(call(s.api, f.c, var.vr), fmi2Error, "{name} of {}", var.name);
        f.assert_logged(fmi2Error, &[name, &var.vr.to_string(), &var.name]);
        checked += 1;
    }
    assert!(checked > 0, "a model has a Real variable at least");
}

pub fn setting_outputs_errors<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let outputs: Vec<_> = [Type::Real, Type::Integer, Type::Boolean, Type::String]
        .into_iter()
        .filter_map(|ty| {
            let o = output::<M>(ty);
            if o.is_none() {
                skip::<M>("setting_outputs_errors", &format!("no {} output", ty.xml()));
            }
            o
        })
        .collect();
    for state in [I, N, D] {
        for &o in &outputs {
            let value = match o.ty {
                Type::Real => Value::Real(1.0),
                Type::Integer => Value::Integer(1),
                Type::Boolean => Value::Boolean(true),
                Type::String => Value::String(CString::new("x").unwrap()),
            };
            let f = s.fmu("misuse");
            f.drive_to(state);
            assert_eq!(f.set_value(o.vr, &value), fmi2Error, "{} in {}", o.name, fsm::name(state));
            f.assert_logged(fmi2Error, &[&o.name, "output"]);
        }
    }
}

/// Fixed parameters are refused after initialization; tunable ones are accepted.
pub fn fixed_parameter_after_init_errors_tunable_ok<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let fixed = rows::<M>(|v| v.causality == Causality::Parameter && v.variability == Variability::Fixed);
    if fixed.is_empty() {
        skip::<M>("fixed_parameter_after_init_errors_tunable_ok", "no fixed parameter");
    }
    for v in &fixed {
        let f = s.fmu("misuse");
        f.init();
        let x = f.value(v);
        assert_eq!(f.set_value(v.vr, &x), fmi2Error, "{} is fixed", v.name);
        f.assert_logged(fmi2Error, &[&v.name, "fixed parameter", "StepComplete"]);
    }

    // Fixed parameters may be set in Instantiated and InitializationMode.
    match parameter::<M>(Type::Real, Variability::Fixed).and_then(|v| other::<M>(v).map(|x| (v, x))) {
        Some((v, Value::Real(x))) => {
            let f = s.fmu("misuse");
            assert_eq!(f.set_real(v.vr, x), fmi2OK);
            f.drive_to(N);
            let y = [x * (1.0 + 1e-3), x * (1.0 - 1e-3)].into_iter().find(|&y| v.admits(y) && y != x).unwrap_or(x);
            assert_eq!(f.set_real(v.vr, y), fmi2OK);
            assert!(f.exit_init() <= fmi2Warning, "{} = {y}: {:#?}", v.name, f.messages());
            assert_eq!(f.get(v.vr), y, "{} reads back as set", v.name);
        }
        _ => skip::<M>("fixed_parameter_after_init_errors_tunable_ok", "no fixed Real parameter to set before init"),
    }

    // Tunable ones in StepComplete too: each to its start value, the first Real to another.
    let tunable = rows::<M>(|v| v.causality == Causality::Parameter && v.variability == Variability::Tunable);
    if tunable.is_empty() {
        return skip::<M>("fixed_parameter_after_init_errors_tunable_ok", "no tunable parameter");
    }
    let f = s.fmu("misuse");
    f.init();
    assert!(f.step(f.t0(), f.h()) <= fmi2Warning);
    for v in &tunable {
        assert_eq!(f.set_value(v.vr, &start::<M>(v)), fmi2OK, "{} is tunable", v.name);
    }
    if let Some((v, Value::Real(x))) =
        parameter::<M>(Type::Real, Variability::Tunable).and_then(|v| other::<M>(v).map(|x| (v, x)))
    {
        assert_eq!(f.set_real(v.vr, x), fmi2OK);
        assert_eq!(f.get(v.vr), x, "{} reads back as set", v.name);
    }
    assert!(f.step(f.tc(1), f.h()) <= fmi2Warning);
    assert_eq!(f.fsm_state(), D);
}

/// Integer parameters and inputs outside their declared range are refused, naming the
/// variable and the value.
pub fn integer_parameters_out_of_range<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let ranged = ranged_integers::<M>();
    if ranged.is_empty() {
        return skip::<M>("integer_parameters_out_of_range", "no Integer parameter or input with a range");
    }
    for v in ranged {
        let mut bad = Vec::new();
        if let Some(hi) = v.max {
            bad.push(hi as i64 + 1);
            bad.push(i32::MAX as i64);
        }
        if let Some(lo) = v.min {
            bad.push(lo as i64 - 1);
            bad.push(i32::MIN as i64);
        }
        for x in bad.into_iter().filter_map(|x| i32::try_from(x).ok()).filter(|&x| !v.admits(f64::from(x))) {
            let f = s.fmu("misuse");
            assert_eq!(f.set_integer(v.vr, x), fmi2Error, "{} = {x}", v.name);
            f.assert_logged(fmi2Error, &[&v.name, &x.to_string()]);
        }
    }
}

pub fn non_finite_inputs_rejected_naming_the_variable<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let inputs = rows::<M>(|v| v.ty == Type::Real && v.causality == Causality::Input);
    if inputs.is_empty() {
        skip::<M>("non_finite_inputs_rejected_naming_the_variable", "no Real input");
    }
    for v in &inputs {
        for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            for state in [I, N, D] {
                let f = s.fmu("misuse");
                f.drive_to(state);
                let before = if state != I { Some(f.get(v.vr)) } else { None };
                assert_eq!(f.set_real(v.vr, x), fmi2Error, "{} = {x} in {}", v.name, fsm::name(state));
                f.assert_logged(fmi2Error, &["fmi2SetReal", &v.name]);
                if let Some(b) = before {
                    assert_eq!(f.get(v.vr).to_bits(), b.to_bits(), "{} unchanged", v.name);
                }
            }
        }
    }
    // Parameters too.
    match first::<M>(|v| v.ty == Type::Real && v.causality == Causality::Parameter) {
        Some(p) => {
            let f = s.fmu("misuse");
            assert_eq!(f.set_real(p.vr, f64::NAN), fmi2Error);
            f.assert_logged(fmi2Error, &[&p.name]);
        }
        None => skip::<M>("non_finite_inputs_rejected_naming_the_variable", "no Real parameter"),
    }
}

/// A Real input below its min (above its max) is refused, naming it.
pub fn inputs_below_min_rejected<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let ranged =
        rows::<M>(|v| v.ty == Type::Real && v.causality == Causality::Input && (v.min.is_some() || v.max.is_some()));
    if ranged.is_empty() {
        return skip::<M>("inputs_below_min_rejected", "no Real input with a min or max");
    }
    for v in ranged {
        let bad = [v.min.map(|lo| lo - lo.abs().max(1.0)), v.max.map(|hi| hi + hi.abs().max(1.0))];
        for x in bad.into_iter().flatten() {
            let f = s.fmu("misuse");
            f.init();
            assert_eq!(f.set_real(v.vr, x), fmi2Error, "{} = {x}", v.name);
            f.assert_logged(fmi2Error, &[&v.name]);
        }
    }
}

/// Booleans are exactly 0 or 1 on output, whatever non-zero value the host set.
pub fn booleans_are_exactly_0_or_1<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let f = s.fmu("bool");
    let settable: Vec<u32> = rows::<M>(|v| {
        v.ty == Type::Boolean && (v.causality == Causality::Input || v.variability == Variability::Tunable)
    })
    .iter()
    .map(|v| v.vr)
    .collect();
    let all = f.vrs(Type::Boolean, Causality::Output);
    if settable.is_empty() && all.is_empty() {
        return skip::<M>("booleans_are_exactly_0_or_1", "no Boolean variable");
    }
    let mut starts = Vec::new();
    for &vr in &settable {
        starts.push(f.get_bool_start(vr));
        for v in [2, -1, i32::MAX, i32::MIN, 1] {
            assert_eq!(unsafe { (f.api().fmi2SetBoolean)(f.c, &vr, 1, &v) }, fmi2OK, "{}", f.name(vr));
        }
    }
    f.drive_to(N);
    let vrs: Vec<u32> = settable.iter().chain(&all).copied().collect();
    let mut out = vec![-7; vrs.len()];
    assert_eq!(unsafe { (f.api().fmi2GetBoolean)(f.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) }, fmi2OK);
    assert!(out[..settable.len()].iter().all(|&b| b == 1), "set non-zero, read 1: {out:?}");
    assert!(out.iter().all(|&b| b == fmi2True || b == fmi2False), "{out:?}");
    // Back to the start values for the run: a flag may change what the model does.
    for (&vr, &b) in settable.iter().zip(&starts) {
        assert_eq!(f.set_boolean(vr, b), fmi2OK);
    }
    assert!(f.exit_init() <= fmi2Warning);
    for k in 0..run_steps::<M>() {
        assert!(f.step(f.tc(k), f.h()) <= fmi2Warning);
        assert_eq!(unsafe { (f.api().fmi2GetBoolean)(f.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) }, fmi2OK);
        assert!(out.iter().all(|&b| b == fmi2True || b == fmi2False), "{out:?}");
        let (st, v) = f.bool_status(fmi2Terminated);
        assert_eq!(st, fmi2OK);
        assert!(v == 0 || v == 1);
    }
    if let Some(&vr) = settable.first() {
        let zero = 0;
        assert_eq!(unsafe { (f.api().fmi2SetBoolean)(f.c, &vr, 1, &zero) }, fmi2OK);
        assert!(!f.get_bool(vr));
    }
}

impl<M: Model> Fmu<M> {
    fn get_bool_start(&self, vr: u32) -> bool {
        match start::<M>(&self.table()[vr as usize]) {
            Value::Boolean(b) => b,
            v => panic!("{v:?} is no Boolean"),
        }
    }
}

/// The pointer fmi2GetString returns is NUL-terminated and stays valid (and unchanged) until
/// the next call on the instance; several in one call are all valid.
pub fn get_string_pointer_valid_until_next_call<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let Some(var) = readable::<M>(Type::String) else {
        return skip::<M>("get_string_pointer_valid_until_next_call", "no String variable");
    };
    let f = s.fmu("string");
    f.init();
    f.steps(0, run_steps::<M>());
    let vr = var.vr;
    let mut p: fmi2String = null();
    assert_eq!(unsafe { (f.api().fmi2GetString)(f.c, &vr, 1, &mut p) }, fmi2OK);
    assert!(!p.is_null());
    let first = unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned();
    // Other work in the test (no FMU call) does not disturb it.
    let noise: Vec<String> = (0..1000).map(|i| format!("garbage {i}")).collect();
    drop(noise);
    assert_eq!(unsafe { CStr::from_ptr(p) }.to_string_lossy(), first);
    // Several in one call.
    let vrs = [vr, vr, vr];
    let mut ps = [null(); 3];
    assert_eq!(unsafe { (f.api().fmi2GetString)(f.c, vrs.as_ptr(), 3, ps.as_mut_ptr()) }, fmi2OK);
    for q in ps {
        assert!(!q.is_null());
        assert_eq!(unsafe { CStr::from_ptr(q) }.to_string_lossy(), first);
    }
    // A String the host may set is copied: the host's buffer may go right after.
    if let Some(v) = settable::<M>(Type::String) {
        let mut buf = b"set by the host\0".to_vec();
        assert_eq!(f.set_strings(&[v.vr], &[buf.as_ptr() as *const c_char]), fmi2OK);
        buf.fill(b'#');
        drop(buf);
        let (st, got) = f.strings(&[v.vr]);
        assert_eq!(st, fmi2OK);
        assert_eq!(got[0].as_deref(), Some("set by the host"));
    }
}

// ---------------------------------------------------------------------------------------
// DoStep arguments

/// A step whose end time overflows to ∞ (two steps of f64::MAX) is refused: the FMU's time
/// stays finite, so its own state bytes can always be read back.
pub fn step_end_time_overflow_errors<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let f = s.fmu("misuse");
    f.init();
    let st = f.step(f.t0(), f64::MAX);
    assert!(st <= fmi2Warning || st == fmi2Discard, "{st:?}");
    if st <= fmi2Warning {
        assert_eq!(f.step(f.t0() + f64::MAX, f64::MAX), fmi2Error);
        f.assert_logged(fmi2Error, &["fmi2DoStep", "overflows"]);
        assert_eq!(f.fsm_state(), E);
    }
    let bytes = f.serialize();
    let g = s.fmu("misuse");
    assert_eq!(g.restore_bytes(&bytes), fmi2OK, "the state after the refused step reads back");
}

pub fn bad_step_sizes_error<M: Model>(s: &Suite<M>) {
    let _g = shared();
    for h in [0.0, -0.0, -0.01, f64::NAN, f64::INFINITY, f64::NEG_INFINITY, f64::MIN_POSITIVE * 0.5] {
        let f = s.fmu("misuse");
        f.init();
        assert!(f.step(f.t0(), f.h()) <= fmi2Warning);
        let st = f.step(f.tc(1), h);
        assert_eq!(st, fmi2Error, "h = {h}");
        f.assert_logged(fmi2Error, &["fmi2DoStep"]);
        assert_eq!(f.fsm_state(), E);
        assert_eq!(f.real_status(fmi2LastSuccessfulTime).0, fmi2Error, "no status queries in Error");
    }
}

pub fn communication_point_must_follow_the_last<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let (t0, h) = (M::info().experiment.start, M::info().experiment.step);
    for tc in [t0, t0 + 2.0 * h, t0 + 1.1 * h, t0 + 100.0 * h, t0 - h, f64::NAN, f64::INFINITY] {
        let f = s.fmu("misuse");
        f.init();
        assert!(f.step(t0, h) <= fmi2Warning);
        assert_eq!(f.step(tc, h), fmi2Error, "tc = {tc} after t = {}", t0 + h);
        f.assert_logged(fmi2Error, &["fmi2DoStep", "currentCommunicationPoint"]);
    }
    // The first step must start at startTime.
    let f = s.fmu("misuse");
    assert_eq!(f.setup(t0 + 100.0 * h, None), fmi2OK);
    assert_eq!(f.enter_init(), fmi2OK);
    assert!(f.exit_init() <= fmi2Warning);
    assert_eq!(f.step(t0, h), fmi2Error);
    f.assert_logged(fmi2Error, &["currentCommunicationPoint"]);
    // Rounding noise of tc = n h versus an accumulated sum is accepted.
    let f = s.fmu("misuse");
    f.init();
    for k in 0..100 {
        assert!(f.step(t0 + k as f64 * h * (1.0 + 1e-14), h) <= fmi2Warning, "step {k}");
    }
}

pub fn step_past_stop_time_errors<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let (t0, h) = (M::info().experiment.start, M::info().experiment.step);
    let stop = t0 + 100.0 * h;
    let f = s.fmu("misuse");
    assert_eq!(f.setup(t0, Some(stop)), fmi2OK);
    assert_eq!(f.enter_init(), fmi2OK);
    assert!(f.exit_init() <= fmi2Warning);
    let mut t = t0;
    for _ in 0..100 {
        assert!(f.step(t, h) <= fmi2Warning, "t = {t}");
        t += h;
    }
    assert_eq!(f.step(t, h), fmi2Error, "past stopTime {stop}");
    f.assert_logged(fmi2Error, &["fmi2DoStep", "stopTime"]);
    // A single step over the stop time, too.
    let f = s.fmu("misuse");
    assert_eq!(f.setup(t0, Some(stop)), fmi2OK);
    assert_eq!(f.enter_init(), fmi2OK);
    assert!(f.exit_init() <= fmi2Warning);
    assert_eq!(f.step(t0, 150.0 * h), fmi2Error);
    // Without a stop time, anything goes.
    let f = s.fmu("misuse");
    f.init();
    assert!(f.step(t0, 2000.0 * h) <= fmi2Warning);
}

// ---------------------------------------------------------------------------------------
// SetDebugLogging

pub fn set_debug_logging_categories<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let api = s.api;
    let f = s.fmu("misuse");
    let names: Vec<CString> = fmi2_export::logger::CATEGORIES.iter().map(|c| CString::new(*c).unwrap()).collect();
    let known: Vec<*const c_char> = names.iter().map(|c| c.as_ptr()).collect();
    assert_eq!(unsafe { (api.fmi2SetDebugLogging)(f.c, 1, known.len(), known.as_ptr()) }, fmi2OK);
    assert_eq!(unsafe { (api.fmi2SetDebugLogging)(f.c, 0, 1, known.as_ptr()) }, fmi2OK);
    assert_eq!(unsafe { (api.fmi2SetDebugLogging)(f.c, 1, 0, null()) }, fmi2OK);
    assert_eq!(f.fsm_state(), I);

    let f = s.fmu("misuse");
    let bad = [c"logEvents".as_ptr(), c"logNonsense".as_ptr()];
    assert_eq!(unsafe { (api.fmi2SetDebugLogging)(f.c, 1, 2, bad.as_ptr()) }, fmi2Error);
    f.assert_logged(fmi2Error, &["fmi2SetDebugLogging", "logNonsense"]);

    let f = s.fmu("misuse");
    assert_eq!(unsafe { (api.fmi2SetDebugLogging)(f.c, 1, 1, null()) }, fmi2Error, "NULL categories with n = 1");
    f.assert_logged(fmi2Error, &["fmi2SetDebugLogging"]);

    let f = s.fmu("misuse");
    let with_null = [null::<c_char>()];
    assert_eq!(unsafe { (api.fmi2SetDebugLogging)(f.c, 1, 1, with_null.as_ptr()) }, fmi2Error, "a NULL category");
    f.assert_logged(fmi2Error, &["fmi2SetDebugLogging", "NULL"]);
}

/// OK-level messages (the layer's "initialized at t = …" event at least) appear only with
/// logging on for logEvents, and only in that category.
pub fn events_only_when_logging_is_on<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let quiet = s.fmu_logging("quiet", false);
    quiet.reference_run();
    assert!(quiet.logged(fmi2OK).is_empty(), "{:?}", quiet.logged(fmi2OK));

    let loud = s.fmu_logging("loud", true);
    loud.reference_run();
    let events = loud.logged(fmi2OK);
    assert!(events.iter().any(|m| m.contains("initialized at t =")), "{events:?}");
    assert!(loud.messages().iter().filter(|m| m.0 == fmi2OK as i32).all(|m| m.1 == "logEvents"));

    let off = s.fmu_logging("off", true);
    let cat = [c"logEvents".as_ptr()];
    assert_eq!(unsafe { (s.api.fmi2SetDebugLogging)(off.c, 0, 1, cat.as_ptr()) }, fmi2OK);
    off.clear_log();
    off.reference_run();
    assert!(off.logged(fmi2OK).is_empty());

    let on = s.fmu_logging("on", false);
    assert_eq!(unsafe { (s.api.fmi2SetDebugLogging)(on.c, 1, 1, cat.as_ptr()) }, fmi2OK);
    on.reference_run();
    assert!(on.logged(fmi2OK).iter().any(|m| m.contains("initialized at t =")));
}

/// A message holding printf conversions reaches the host as text (it is the "%s" argument).
pub fn percent_signs_in_messages_are_data<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let f = s.fmu("misuse");
    let cat = [c"%s%n%s%n".as_ptr()];
    assert_eq!(unsafe { (s.api.fmi2SetDebugLogging)(f.c, 1, 1, cat.as_ptr()) }, fmi2Error);
    f.assert_logged(fmi2Error, &["%s%n%s%n"]);
}

// ---------------------------------------------------------------------------------------
// Capabilities the FMU does not have, and status queries

pub fn derivative_functions_error<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let api = s.api;
    let out_real = vr_or_0(output::<M>(Type::Real));
    let in_real = vr_or_0(first::<M>(|v| v.ty == Type::Real && v.causality == Causality::Input));
    let f = s.fmu("misuse");
    f.init();
    let (order, v) = (1, 0.0);
    assert_eq!(unsafe { (api.fmi2SetRealInputDerivatives)(f.c, &in_real, 1, &order, &v) }, fmi2Error);
    f.assert_logged(fmi2Error, &["fmi2SetRealInputDerivatives", "canInterpolateInputs"]);

    let f = s.fmu("misuse");
    f.init();
    assert!(f.step(f.t0(), f.h()) <= fmi2Warning);
    let mut v = 0.0;
    assert_eq!(unsafe { (api.fmi2GetRealOutputDerivatives)(f.c, &out_real, 1, &order, &mut v) }, fmi2Error);
    f.assert_logged(fmi2Error, &["fmi2GetRealOutputDerivatives"]);

    let f = s.fmu("misuse");
    f.init();
    let (dk, mut du) = (1.0, 0.0);
    assert_eq!(unsafe { (api.fmi2GetDirectionalDerivative)(f.c, &out_real, 1, &in_real, 1, &dk, &mut du) }, fmi2Error);
    f.assert_logged(fmi2Error, &["fmi2GetDirectionalDerivative", "providesDirectionalDerivative"]);
    // Even with NULL arrays: no crash.
    let f = s.fmu("misuse");
    f.init();
    assert_eq!(unsafe { (api.fmi2GetDirectionalDerivative)(f.c, null(), 3, null(), 3, null(), null_mut()) }, fmi2Error);
    let f = s.fmu("misuse");
    f.init();
    assert_eq!(unsafe { (api.fmi2SetRealInputDerivatives)(f.c, null(), 3, null(), null()) }, fmi2Error);
}

pub fn status_queries<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let f = s.fmu("misuse");
    f.init();
    let n = run_steps::<M>();
    for k in 0..n {
        assert!(f.step(f.tc(k), f.h()) <= fmi2Warning);
    }
    f.clear_log();
    assert_eq!(f.status(fmi2DoStepStatus).0, fmi2Discard);
    assert_eq!(f.status(fmi2PendingStatus).0, fmi2Discard);
    assert_eq!(f.string_status(fmi2PendingStatus).0, fmi2Discard);
    assert_eq!(f.integer_status(fmi2DoStepStatus).0, fmi2Discard);
    assert_eq!(f.real_status(fmi2DoStepStatus).0, fmi2Discard);
    assert_eq!(f.bool_status(fmi2DoStepStatus).0, fmi2Discard);
    assert_eq!(f.bool_status(fmi2Terminated), (fmi2OK, fmi2False), "a normal run does not ask to terminate");
    let (st, t) = f.real_status(fmi2LastSuccessfulTime);
    assert_eq!(st, fmi2OK);
    let end = f.tc(n);
    assert!((t - end).abs() < 1e-9 * end.abs().max(1.0), "{t} vs {end}");
    // Unknown kinds, too.
    assert_eq!(f.status(99).0, fmi2Discard);
    assert_eq!(f.real_status(-5).0, fmi2Discard);
    f.assert_log_clean();
    assert!(f.messages().iter().all(|m| m.0 == fmi2Discard as i32 && m.1 == "logStatusDiscard"), "{:?}", f.messages());
    // Discard is not an error: the instance goes on.
    assert_eq!(f.fsm_state(), D);
    assert!(f.step(t, f.h()) <= fmi2Warning);
    // NULL value pointers are errors.
    assert_eq!(unsafe { (s.api.fmi2GetBooleanStatus)(f.c, fmi2Terminated, null_mut()) }, fmi2Error);
    let f = s.fmu("misuse");
    f.init();
    assert_eq!(unsafe { (s.api.fmi2GetRealStatus)(f.c, fmi2LastSuccessfulTime, null_mut()) }, fmi2Error);
}

// ---------------------------------------------------------------------------------------
// FMU state handles and bytes

/// A valid state at 30 % of the reference run, and the outputs of the next 50 steps.
fn valid_state_and_reference<M: Model>(s: &Suite<M>) -> (Vec<u8>, usize, Vec<Vec<u64>>) {
    let f = s.fmu("misuse");
    f.init();
    let n = run_steps::<M>() * 3 / 10;
    f.steps(0, n);
    let bytes = f.serialize();
    let rest = f.steps(n, n + 50);
    (bytes, n, rest)
}

/// After a refused DeSerialize the instance is in Error (or unchanged) and recovers: the
/// valid state restores and continues exactly as the original run.
fn assert_recovers<M: Model>(f: &Fmu<M>, valid: &[u8], at: usize, reference: &[Vec<u64>]) {
    let st = f.fsm_state();
    assert!(st == E || st == D || st == I, "state {st}");
    assert_eq!(f.restore_bytes(valid), fmi2OK);
    assert_eq!(f.fsm_state(), D);
    let rest = f.steps(at, at + reference.len());
    f.same(reference, &rest);
}

fn assert_rejected<M: Model>(f: &Fmu<M>, bytes: &[u8], what: &str) {
    f.clear_log();
    let (st, mut s) = f.deserialize(bytes);
    assert_eq!(st, fmi2Error, "{what} must be rejected");
    assert!(s.is_null(), "{what}: no state handle on failure");
    assert!(
        f.messages()
            .iter()
            .any(|m| m.0 == fmi2Error as i32 && m.1 == "logStatusError" && m.2.contains("fmi2DeSerializeFMUstate")),
        "{what}: {:?}",
        f.messages()
    );
    f.assert_log_clean();
    let _ = f.free_state(&mut s);
}

pub fn deserialize_rejects_empty_truncated_and_null<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let api = s.api;
    let (valid, at, reference) = valid_state_and_reference(s);
    let f = s.fmu("misuse");
    assert_rejected(&f, &[], "empty bytes");
    let mut st: fmi2FMUstate = null_mut();
    assert_eq!(unsafe { (api.fmi2DeSerializeFMUstate)(f.c, null(), 0, &mut st) }, fmi2Error, "NULL, 0");
    assert_eq!(unsafe { (api.fmi2DeSerializeFMUstate)(f.c, null(), 100, &mut st) }, fmi2Error, "NULL, 100");
    assert_eq!(
        unsafe { (api.fmi2DeSerializeFMUstate)(f.c, valid.as_ptr() as *const c_char, valid.len(), null_mut()) },
        fmi2Error,
        "NULL slot"
    );
    for n in 0..valid.len() {
        assert_rejected(&f, &valid[..n], &format!("the first {n} of {} bytes", valid.len()));
    }
    // Longer: trailing garbage.
    let mut longer = valid.clone();
    longer.extend_from_slice(&[0; 8]);
    assert_rejected(&f, &longer, "8 extra bytes");
    assert_recovers(&f, &valid, at, &reference);
}

pub fn deserialize_rejects_every_single_bit_flip<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let (valid, at, reference) = valid_state_and_reference(s);
    let f = s.fmu("misuse");
    for i in 0..valid.len() {
        for bit in 0..8 {
            let mut b = valid.clone();
            b[i] ^= 1 << bit;
            assert_rejected(&f, &b, &format!("bit {bit} of byte {i} flipped"));
        }
        let mut b = valid.clone();
        b[i] ^= 0xff;
        assert_rejected(&f, &b, &format!("byte {i} inverted"));
        if i % 64 == 0 {
            f.clear_log();
        }
    }
    assert_recovers(&f, &valid, at, &reference);
}

pub fn deserialize_rejects_wrong_magic_version_guid<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let (valid, at, reference) = valid_state_and_reference(s);
    let f = s.fmu("misuse");
    f.init();

    let mut magic = M::info().state_magic;
    magic[7] = if magic[7] == b'X' { b'Y' } else { b'X' };
    let mut b = valid.clone();
    b[..8].copy_from_slice(&magic);
    reseal(&mut b);
    assert_rejected(&f, &b, "wrong magic");
    assert!(f.messages().iter().any(|m| m.2.contains("magic")));

    let mut b = valid.clone();
    b[..8].copy_from_slice(b"PK\x03\x04\0\0\0\0");
    assert_rejected(&f, &b, "a zip file's magic");

    // Version 2 (no such combined version), the next frame version, another model version.
    let v = (fmi2_export::state::FRAME_VERSION << 16) | u32::from(M::info().state_version);
    for bad in [2u32, v + (1 << 16), v ^ 1] {
        let mut b = valid.clone();
        b[8..12].copy_from_slice(&bad.to_le_bytes());
        reseal(&mut b);
        assert_rejected(&f, &b, &format!("format version {bad:#x}"));
        assert!(f.messages().iter().any(|m| m.2.contains("version")));
    }

    // Another FMU's GUID of the same length, with a valid checksum.
    let n = u32::from_le_bytes(valid[12..16].try_into().unwrap()) as usize;
    let mut b = valid.clone();
    for x in &mut b[16..16 + n] {
        *x = if *x == b'0' {
            b'1'
        } else if x.is_ascii_hexdigit() {
            b'0'
        } else {
            *x
        };
    }
    assert_ne!(b, valid);
    reseal(&mut b);
    assert_rejected(&f, &b, "another GUID");
    assert!(f.messages().iter().any(|m| m.2.contains("GUID")), "{:?}", f.messages());

    // Another GUID of another length.
    let other = b"{another-fmu}";
    let mut b = valid[..12].to_vec();
    b.extend_from_slice(&(other.len() as u32).to_le_bytes());
    b.extend_from_slice(other);
    b.extend_from_slice(&valid[16 + n..]);
    reseal(&mut b);
    assert_rejected(&f, &b, "a shorter GUID");

    // A GUID length running past the end.
    let mut b = valid.clone();
    b[12..16].copy_from_slice(&u32::MAX.to_le_bytes());
    let body = b.len() - 8;
    let sum = fmi2_export::state::fnv1a(&b[..body]);
    b[body..].copy_from_slice(&sum.to_le_bytes());
    assert_rejected(&f, &b, "GUID length u32::MAX");

    // A payload length that does not match.
    let mut b = valid.clone();
    let at_len = 16 + n;
    b[at_len..at_len + 8].copy_from_slice(&1u64.to_le_bytes());
    let body = b.len() - 8;
    let sum = fmi2_export::state::fnv1a(&b[..body]);
    b[body..].copy_from_slice(&sum.to_le_bytes());
    assert_rejected(&f, &b, "payload length 1");
    assert_recovers(&f, &valid, at, &reference);
}

/// Another model's state (its magic, GUID and payload, in a well-formed frame) is refused
/// with a clear error, and so is this model's payload framed for another model.
pub fn deserialize_rejects_another_models_state<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let (valid, at, reference) = valid_state_and_reference(s);
    let f = s.fmu("misuse");
    let payload = &valid[payload_offset(&valid)..valid.len() - 8];
    let me = M::info();
    let others = [
        (*b"ANOTHER!", me.state_version, "{11111111-2222-3333-4444-555555555555}"),
        (*b"ANOTHER!", me.state_version, me.guid),
        (me.state_magic, me.state_version, "{11111111-2222-3333-4444-555555555555}"),
    ];
    for (magic, version, guid) in others {
        let owner = fmi2_export::state::Owner { magic: &magic, version, guid };
        let b = fmi2_export::state::frame(owner, payload);
        assert_rejected(&f, &b, &format!("a state of {} {guid}", String::from_utf8_lossy(&magic)));
        assert!(
            f.messages().iter().any(|m| m.2.contains("magic") || m.2.contains("GUID")),
            "the error says whose state it is not: {:?}",
            f.messages()
        );
    }
    // Bytes of a toy model of the same layer (a tiny payload of its own).
    let owner = fmi2_export::state::Owner { magic: b"TOYMODEL", version: 1, guid: "{toy}" };
    assert_rejected(&f, &fmi2_export::state::frame(owner, &[0; 40]), "a toy model's state");
    assert_recovers(&f, &valid, at, &reference);
}

/// Bytes that pass the checksum but hold values no instance can have.
pub fn deserialize_rejects_invalid_values_with_valid_checksum<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let (valid, at, reference) = valid_state_and_reference(s);
    let f = s.fmu("misuse");
    let p = payload_offset(&valid);
    let f64_at = |b: &mut Vec<u8>, at: usize, v: f64| b[at..at + 8].copy_from_slice(&v.to_le_bytes());
    // state bits: none, two, beyond Fatal
    for bits in [0u32, 3, 1 << 9, u32::MAX] {
        let mut b = valid.clone();
        b[p..p + 4].copy_from_slice(&bits.to_le_bytes());
        reseal(&mut b);
        assert_rejected(&f, &b, &format!("state bits {bits:#x}"));
    }
    // time NaN / inf
    for v in [f64::NAN, f64::INFINITY] {
        let mut b = valid.clone();
        f64_at(&mut b, p + layout::TIME, v);
        reseal(&mut b);
        assert_rejected(&f, &b, &format!("time {v}"));
    }
    // has-stop flag 2
    let mut b = valid.clone();
    b[p + layout::HAS_STOP] = 2;
    reseal(&mut b);
    assert_rejected(&f, &b, "boolean byte 2");
    // The count of stored rows.
    let mut b = valid.clone();
    let c = p + layout::COUNT;
    let count = u32::from_le_bytes(b[c..c + 4].try_into().unwrap());
    b[c..c + 4].copy_from_slice(&(count + 1).to_le_bytes());
    reseal(&mut b);
    assert_rejected(&f, &b, "one row more");
    let rows = stored::<M>();
    assert_eq!(count as usize, rows.len());
    let row_at = |k: usize| p + layout::ROWS + 8 * k;
    // The first stored parameter NaN.
    if let Some(first) = rows.first() {
        let mut b = valid.clone();
        f64_at(&mut b, row_at(0), f64::NAN);
        reseal(&mut b);
        assert_rejected(&f, &b, "a NaN parameter");
        assert!(f.messages().iter().any(|m| m.2.contains(&first.name)), "names the parameter: {:?}", f.messages());
    }
    // An Integer out of range or not an integer.
    match rows.iter().position(|v| v.ty == Type::Integer && (v.min.is_some() || v.max.is_some())) {
        Some(k) => {
            let v = rows[k];
            let mut bad = vec![v.min.unwrap_or(0.0) + 0.5];
            bad.extend(v.max.map(|hi| hi + 1.0));
            bad.extend(v.min.map(|lo| lo - 1.0));
            for x in bad {
                let mut b = valid.clone();
                f64_at(&mut b, row_at(k), x);
                reseal(&mut b);
                assert_rejected(&f, &b, &format!("{} = {x}", v.name));
                assert!(f.messages().iter().any(|m| m.2.contains(&v.name)));
            }
        }
        None => skip::<M>(
            "deserialize_rejects_invalid_values_with_valid_checksum",
            "no Integer parameter or input with a range",
        ),
    }
    // An input outside its range.
    match rows.iter().position(|v| v.ty == Type::Real && v.causality == Causality::Input && v.min.is_some()) {
        Some(k) => {
            let v = rows[k];
            let lo = v.min.unwrap();
            let mut b = valid.clone();
            f64_at(&mut b, row_at(k), lo - lo.abs().max(1.0));
            reseal(&mut b);
            assert_rejected(&f, &b, &format!("{} below its min", v.name));
            assert!(f.messages().iter().any(|m| m.2.contains(&v.name)));
        }
        None => skip::<M>("deserialize_rejects_invalid_values_with_valid_checksum", "no Real input with a min"),
    }
    // fmi2Terminated byte 2.
    let mut b = valid.clone();
    b[p + layout::terminate(rows.len())] = 2;
    reseal(&mut b);
    assert_rejected(&f, &b, "fmi2Terminated byte 2");
    assert_recovers(&f, &valid, at, &reference);
}

/// A snapshot is never taken in StepInProgress or Fatal (GetFMUstate is refused there), so
/// bytes claiming those states are forged. Accepted, SetFMUstate would put the instance where
/// Reset is refused: in Fatal nothing but FreeInstance is honoured any more.
pub fn deserialize_rejects_unreachable_states<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let (valid, _, _) = valid_state_and_reference(s);
    let f = s.fmu("misuse");
    let p = payload_offset(&valid);
    for bits in [fsm::STEP_IN_PROGRESS, fsm::FATAL] {
        let mut b = valid.clone();
        b[p..p + 4].copy_from_slice(&(bits as u32).to_le_bytes());
        reseal(&mut b);
        assert_rejected(&f, &b, &format!("state bits {bits:#x}"));
    }
}

pub fn fmu_state_handle_misuse<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let api = s.api;
    // FreeFMUstate with *state == NULL is fine and leaves it NULL.
    let f = s.fmu("misuse");
    f.init();
    let mut st: fmi2FMUstate = null_mut();
    assert_eq!(f.free_state(&mut st), fmi2OK);
    assert!(st.is_null());
    assert_eq!(f.fsm_state(), D);

    // SetFMUstate with NULL, a foreign pointer, another instance's state, a freed state.
    let mut local = 0u64;
    let foreign = &mut local as *mut u64 as fmi2FMUstate;
    for (what, p) in [("NULL", null_mut()), ("a pointer to a u64", foreign)] {
        let f = s.fmu("misuse");
        f.init();
        assert_eq!(f.set_state(p), fmi2Error, "SetFMUstate({what})");
        f.assert_logged(fmi2Error, &["fmi2SetFMUstate", "FMUstate"]);
        assert_eq!(f.fsm_state(), E);
    }
    assert_eq!(local, 0);

    let a = s.fmu("a");
    a.init();
    let b = s.fmu("b");
    b.init();
    let mut sa: fmi2FMUstate = null_mut();
    assert_eq!(a.get_state(&mut sa), fmi2OK);
    assert_eq!(b.set_state(sa), fmi2Error, "another instance's state");
    let mut sb = sa;
    assert_eq!(b.free_state(&mut sb), fmi2Error, "freeing another instance's state");
    let mut n = 0;
    assert_eq!(unsafe { (api.fmi2SerializedFMUstateSize)(b.c, sa, &mut n) }, fmi2Error);
    let saved = sa;
    assert_eq!(a.free_state(&mut sa), fmi2OK);
    assert!(sa.is_null());
    let mut again = saved;
    assert_eq!(a.free_state(&mut again), fmi2Error, "double free of a state");
    assert_eq!(a.set_state(saved), fmi2Error, "a freed state");

    // GetFMUstate into a slot holding a foreign pointer is refused and writes nothing.
    let f = s.fmu("misuse");
    f.init();
    let mut slot = foreign;
    assert_eq!(f.get_state(&mut slot), fmi2Error);
    assert_eq!(slot, foreign);
    assert_eq!(local, 0);
    // NULL slot pointers.
    let f = s.fmu("misuse");
    f.init();
    assert_eq!(unsafe { (api.fmi2GetFMUstate)(f.c, null_mut()) }, fmi2Error);

    // Serialize: size NULL, buffer too small, buffer NULL.
    let f = s.fmu("misuse");
    f.init();
    let mut st: fmi2FMUstate = null_mut();
    assert_eq!(f.get_state(&mut st), fmi2OK);
    assert_eq!(unsafe { (api.fmi2SerializedFMUstateSize)(f.c, st, null_mut()) }, fmi2Error);
    let f2 = s.fmu("misuse");
    f2.init();
    let mut s2: fmi2FMUstate = null_mut();
    assert_eq!(f2.get_state(&mut s2), fmi2OK);
    let (st2, n) = f2.serialized_size(s2);
    assert_eq!(st2, fmi2OK);
    let mut small = vec![0u8; n - 1];
    assert_eq!(f2.serialize_state(s2, &mut small), fmi2Error);
    f2.assert_logged(fmi2Error, &["fmi2SerializeFMUstate", "too small"]);
    assert!(small.iter().all(|&b| b == 0), "nothing written to a small buffer");
    assert_eq!(unsafe { (api.fmi2SerializeFMUstate)(f2.c, s2, null_mut(), n) }, fmi2Error);
    // A bigger buffer is fine and only the first n bytes are written.
    let mut big = vec![0xAAu8; n + 16];
    assert_eq!(f2.serialize_state(s2, &mut big), fmi2OK);
    assert!(big[n..].iter().all(|&b| b == 0xAA));
}

/// "If a null pointer is provided, the call is ignored" (FMI 2.0 §2.1.8 on
/// fmi2FreeFMUstate): the argument is the fmi2FMUstate* itself.
pub fn free_fmu_state_null_pointer_is_ignored<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let f = s.fmu("misuse");
    f.init();
    assert_eq!(unsafe { (s.api.fmi2FreeFMUstate)(f.c, null_mut()) }, fmi2OK);
    assert_eq!(f.fsm_state(), D);
}

/// The process survives a panic-free flood of misuse on one instance, which still runs.
pub fn misuse_flood_then_reset_runs<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let reference = s.fresh_run();
    let f = s.fmu("misuse");
    let results = call_everything(s.api, f.c);
    assert!(results.iter().any(|(_, st)| *st == fmi2Error));
    f.assert_log_clean();
    let _ = f.reset();
    // call_everything may leave it Instantiated or in Error; Reset works from both.
    assert_eq!(f.reset(), fmi2OK);
    let again = f.reference_run();
    f.same(&reference, &again);
}
