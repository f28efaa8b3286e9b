//! The FMI 3.0 Co-Simulation conformance suite: the misuse checks of the FMI 3.0 state
//! machine (illegal call orders, NULL pointers, unknown value references, wrong nValues, bad
//! step sizes, corrupted state bytes: every call returns an error status, logs why, and the
//! process lives), FMU state round trips, and a run through the FMI 3.0 exports against the
//! FMI 2.0 exports of the same model, bit for bit, array element by scalar. Generic over the
//! [`Model`]; a model's FMI 3.0 crate gets one `#[test]` per check with
//!
//! ```ignore
//! static API: fmi3_host::Api = fmi3_host::in_process!(my_model_fmi3::ffi);
//! static FMI2: fmi2_host::Api = fmi2_host::in_process!(my_model_fmi2::ffi);
//! fmi3_host::conformance_tests!(API, FMI2, my_model::MyModel, my_model_fmi3::TOKEN, my_model_fmi3::ffi);
//! ```
//!
//! (with `, inputs = path::to::fn` for the inputs of the FMI 2.0-against-FMI 3.0 run). The
//! checks pick the variables they need by role from the table (an output, a settable Float64,
//! a fixed parameter, an array, …); where a model has none, that part is skipped with a line
//! on stderr.

use std::ffi::CString;
use std::ptr::{null, null_mut};
use std::sync::{RwLock, RwLockReadGuard, RwLockWriteGuard};

use fmi2_export::{Causality, Model, Type, Variability, Variable as Row};
use fmi3_export::types::fmi3Status::{self, *};
use fmi3_export::types::*;
use fmi3_export::{Kind, Variable, View};

use crate::{Api, Instance, Log, StepOut};

/// The FMI 2.0-against-FMI 3.0 run has at most this many steps of the default experiment's.
pub const MAX_RUN_STEPS: usize = 1000;

/// The value an input (by its FMI 2.0 name) gets before step `k` (0-based) of the run; `None`
/// leaves it as it is.
pub type Inputs = fn(usize, &str) -> Option<f64>;

/// Checks that use a freed instance's address take this exclusively; the others shared.
static ADDRESSES: RwLock<()> = RwLock::new(());

pub fn shared() -> RwLockReadGuard<'static, ()> {
    ADDRESSES.read().unwrap_or_else(|p| p.into_inner())
}

pub fn exclusive() -> RwLockWriteGuard<'static, ()> {
    ADDRESSES.write().unwrap_or_else(|p| p.into_inner())
}

/// A call on an instance.
pub type Call = Box<dyn Fn(&Instance) -> fmi3Status>;

/// A raw export taking only the instance (the functions of capabilities the FMU lacks, called
/// with arguments it never reads), and the reason its message must give.
pub type Unsupported = (unsafe fn(fmi3Instance) -> fmi3Status, &'static str);

/// What the checks run with.
pub struct Suite<M: Model> {
    pub api: &'static Api,
    pub fmi2: &'static fmi2_host::Api,
    pub token: &'static str,
    pub inputs: Option<Inputs>,
    _model: std::marker::PhantomData<M>,
}

impl<M: Model> Suite<M> {
    pub fn new(api: &'static Api, fmi2: &'static fmi2_host::Api, token: &'static str) -> Self {
        Suite { api, fmi2, token, inputs: None, _model: std::marker::PhantomData }
    }
    pub fn inputs(mut self, inputs: Inputs) -> Self {
        self.inputs = Some(inputs);
        self
    }
    pub fn view(&self) -> View {
        View::new(M::variables())
    }
    /// The variable called `name`.
    pub fn var(&self, name: &str) -> Variable {
        self.view().find(name).unwrap_or_else(|| panic!("no FMI 3.0 variable {name}")).clone()
    }
    /// The first variable whose (first) row satisfies `pick`.
    pub fn pick(&self, pick: impl Fn(&Row<M::Key>) -> bool) -> Option<Variable> {
        let rows = M::variables();
        self.view().iter().find(|v| v.kind != Kind::Time && pick(&rows[v.rows[0] as usize])).cloned()
    }
    /// The table row of element 1 of `v`.
    pub fn row(&self, v: &Variable) -> &'static Row<M::Key> {
        &M::variables()[v.rows[0] as usize]
    }
    pub fn fmu(&self) -> Instance<'static> {
        Instance::instantiate(self.api, "conformance", self.token, true).expect("instantiates")
    }
    /// An instance in StepMode at the default experiment's start, stop time 10 s later.
    pub fn stepping(&self) -> Instance<'static> {
        let f = self.fmu();
        let t0 = M::info().experiment.start;
        assert_eq!(f.enter_init(t0, Some(t0 + 10.0)), fmi3OK);
        assert_eq!(f.exit_init(), fmi3OK);
        f
    }
    fn fmi2(&self) -> fmi2_host::Instance<'static> {
        fmi2_host::Instance::new(self.fmi2, "fmi2", M::info().guid)
    }
    /// Sets the run's inputs for step `k` through both versions.
    fn set_inputs(&self, k: usize, f: &Instance, fmi2: Option<&fmi2_host::Instance>) {
        let Some(inputs) = self.inputs else { return };
        for v in self.view().iter().filter(|v| v.kind != Kind::Time && v.ty == Type::Real) {
            let rows = M::variables();
            let values: Option<Vec<f64>> = v.rows.iter().map(|&r| inputs(k, &rows[r as usize].name)).collect();
            if let Some(values) = values {
                assert_eq!(f.set_f64(&[v.vr], &values), fmi3OK, "{} = {values:?}", v.name);
                if let Some(g) = fmi2 {
                    assert_eq!(g.set_reals(&v.rows, &values) as i32, 0, "{} = {values:?}", v.name);
                }
            }
        }
    }
}

/// `status` is fmi3Error and the log names every part of `parts` in one error message.
#[track_caller]
pub fn refused(f: &Instance, status: fmi3Status, parts: &[&str]) {
    assert_eq!(status, fmi3Error, "expected fmi3Error; log: {:?}", f.log.messages());
    let errors = f.log.logged(fmi3Error);
    assert!(errors.iter().any(|e| parts.iter().all(|p| e.contains(p))), "no error message with {parts:?}: {errors:?}");
    assert!(f.log.problems().is_empty(), "logger contract: {:?}", f.log.problems());
}

fn skip<M: Model>(check: &str, why: &str) {
    eprintln!("fmi3 conformance {check} ({}): skipped: {why}", M::info().identifier);
}

/// A value other than `x` that `row` admits.
fn other_real<K>(row: &Row<K>, x: f64) -> f64 {
    let d = 1e-3 * x.abs().max(1.0);
    [x + d, x - d].into_iter().find(|&y| row.admits(y)).unwrap_or(x)
}

pub fn version_and_instantiation_checks<M: Model>(s: &Suite<M>, scheduled: Unsupported3) {
    let _g = shared();
    let api = s.api;
    // SAFETY: a static string.
    assert_eq!(unsafe { std::ffi::CStr::from_ptr((api.fmi3GetVersion)()) }.to_str(), Ok("3.0"));
    assert!(Instance::instantiate(api, "x", "{wrong}", false).is_none());
    assert!(Instance::instantiate(api, "  ", s.token, false).is_none());
    let log = Log::new();
    let (name, token) = (CString::new("x").unwrap(), CString::new(s.token).unwrap());
    let inst = |name: *const i8, token: *const i8, event_mode: u8, n_required: usize| {
        let required = [0u32];
        // SAFETY: valid strings or NULL; the log outlives the call.
        unsafe {
            (api.fmi3InstantiateCoSimulation)(
                name,
                token,
                null(),
                0,
                0,
                event_mode,
                0,
                required.as_ptr(),
                n_required,
                log.environment(),
                log.callback(),
                None,
            )
        }
    };
    assert!(inst(null(), token.as_ptr(), 0, 0).is_null());
    assert!(inst(name.as_ptr(), null(), 0, 0).is_null());
    assert!(inst(name.as_ptr(), token.as_ptr(), 1, 0).is_null());
    assert!(inst(name.as_ptr(), token.as_ptr(), 0, 1).is_null());
    let wrong = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
    assert!(inst(name.as_ptr(), wrong.as_ptr(), 0, 0).is_null());
    // SAFETY: valid strings; the log outlives the call.
    let me = unsafe {
        (api.fmi3InstantiateModelExchange)(
            name.as_ptr(),
            token.as_ptr(),
            null(),
            0,
            0,
            log.environment(),
            log.callback(),
        )
    };
    assert!(me.is_null());
    // SAFETY: as above.
    let se = unsafe { scheduled(name.as_ptr(), token.as_ptr(), log.environment(), log.callback()) };
    assert!(se.is_null());
    let errors = log.logged(fmi3Error);
    for part in [
        "instanceName",
        "instantiationToken is NULL",
        "eventModeUsed",
        "requiredIntermediateVariables",
        "does not match",
        "fmi3InstantiateModelExchange",
        "fmi3InstantiateScheduledExecution",
    ] {
        assert!(errors.iter().any(|e| e.contains(part)), "no message on {part}: {errors:?}");
    }
    assert!(log.problems().is_empty(), "{:?}", log.problems());
    // A logger of NULL: refused without a crash.
    // SAFETY: valid strings; no logger.
    let none = unsafe {
        (api.fmi3InstantiateCoSimulation)(
            name.as_ptr(),
            wrong.as_ptr(),
            null(),
            0,
            0,
            0,
            0,
            null(),
            0,
            null_mut(),
            None,
            None,
        )
    };
    assert!(none.is_null());
}

/// fmi3InstantiateScheduledExecution with the arguments the check varies (the callbacks NULL).
pub type Unsupported3 =
    unsafe fn(fmi3String, fmi3String, fmi3InstanceEnvironment, fmi3LogMessageCallback) -> fmi3Instance;

pub fn illegal_call_orders_are_errors_and_reset_recovers<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let mut cases: Vec<(&str, Call)> = vec![
        ("fmi3DoStep", Box::new(|f| f.do_step(0.0, 0.01).0)),
        ("fmi3ExitInitializationMode", Box::new(|f| f.exit_init())),
        ("fmi3Terminate", Box::new(|f| f.terminate())),
    ];
    for ty in [Type::Real, Type::Boolean, Type::String, Type::Integer] {
        let Some(v) = s.pick(|r| r.ty == ty && r.causality == Causality::Output) else {
            skip::<M>("illegal_call_orders", &format!("no {ty:?} output"));
            continue;
        };
        let (vr, n) = (v.vr, v.len());
        let call: Call = match ty {
            Type::Real => Box::new(move |f| f.get_f64(&[vr], &mut vec![0.0; n])),
            Type::Integer => Box::new(move |f| f.get_i32(&[vr], &mut vec![0; n])),
            Type::Boolean => Box::new(move |f| f.get_bool(&[vr], &mut vec![0; n])),
            Type::String => Box::new(move |f| f.get_string(vr).0),
        };
        let name = match ty {
            Type::Real => "fmi3GetFloat64",
            Type::Integer => "fmi3GetInt32",
            Type::Boolean => "fmi3GetBoolean",
            Type::String => "fmi3GetString",
        };
        cases.push((name, call));
    }
    let t0 = M::info().experiment.start;
    for (name, call) in cases {
        let f = s.fmu();
        refused(&f, call(&f), &[name, "illegal call sequence in state Instantiated"]);
        // In Error: only Reset, FMU state and Free; Reset brings back a working instance.
        refused(&f, f.enter_init(t0, None), &["fmi3EnterInitializationMode", "state Error"]);
        assert_eq!(f.reset(), fmi3OK);
        assert_eq!(f.enter_init(t0, None), fmi3OK);
        assert_eq!(f.exit_init(), fmi3OK);
        assert_eq!(f.do_step(t0, 0.01).0, fmi3OK);
    }
    let f = s.stepping();
    refused(&f, f.enter_init(t0, None), &["fmi3EnterInitializationMode", "state StepMode"]);
    let f = s.stepping();
    assert_eq!(f.terminate(), fmi3OK);
    refused(&f, f.do_step(t0, 0.01).0, &["fmi3DoStep", "state Terminated"]);
    match s.pick(|r| r.ty == Type::Real && r.settable()) {
        Some(v) => {
            let f = s.stepping();
            assert_eq!(f.terminate(), fmi3OK);
            refused(&f, f.set_f64(&[v.vr], &vec![0.1; v.len()]), &["fmi3SetFloat64", "state Terminated"]);
        }
        None => skip::<M>("illegal_call_orders", "no settable Float64"),
    }
    let f = s.fmu();
    assert_eq!(f.enter_init(t0, None), fmi3OK);
    refused(&f, f.do_step(t0, 0.01).0, &["fmi3DoStep", "state InitializationMode"]);
}

pub fn what_may_be_set_when<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let real = |r: &Row<M::Key>| r.ty == Type::Real;
    if let Some(v) = s.pick(|r| real(r) && r.causality == Causality::Output) {
        let f = s.stepping();
        refused(&f, f.set_f64(&[v.vr], &vec![1.0; v.len()]), &[&s.row(&v).name, "an output"]);
    }
    match s.pick(|r| real(r) && r.causality == Causality::Parameter && r.variability == Variability::Fixed) {
        Some(v) => {
            let f = s.stepping();
            refused(&f, f.set_f64(&[v.vr], &vec![1.0; v.len()]), &[&s.row(&v).name, "fixed parameter"]);
        }
        None => skip::<M>("what_may_be_set_when", "no fixed Float64 parameter"),
    }
    let f = s.stepping();
    refused(&f, f.set_f64(&[0], &[1.0]), &["time is the independent variable"]);
    let tunable = |r: &Row<M::Key>| r.causality == Causality::Input || r.variability == Variability::Tunable;
    let settable: Vec<Variable> =
        s.view().iter().filter(|v| v.kind != Kind::Time && v.ty == Type::Real && tunable(s.row(v))).cloned().collect();
    let Some(first) = settable.first() else {
        return skip::<M>("what_may_be_set_when", "no input or tunable Float64");
    };
    let f = s.stepping();
    let mut nan = vec![0.0; first.len()];
    nan[0] = f64::NAN;
    refused(&f, f.set_f64(&[first.vr], &nan), &["fmi3SetFloat64", &s.row(first).name]);
    if let Some(v) = settable.iter().find(|v| s.row(v).min.is_some_and(|m| m > f64::MIN)) {
        let below = s.row(v).min.unwrap() - 1.0;
        let f = s.stepping();
        refused(&f, f.set_f64(&[v.vr], &vec![below; v.len()]), &["fmi3SetFloat64", &s.row(v).name]);
    }
    // Every input and tunable Float64 (arrays too) may be set in StepMode, in one call, and
    // reads back.
    let f = s.stepping();
    let vrs: Vec<u32> = settable.iter().map(|v| v.vr).collect();
    let mut start = vec![0.0; settable.iter().map(Variable::len).sum()];
    assert_eq!(f.get_f64(&vrs, &mut start), fmi3OK);
    let rows: Vec<&Row<M::Key>> =
        settable.iter().flat_map(|v| v.rows.iter().map(|&r| &M::variables()[r as usize])).collect();
    let values: Vec<f64> = start.iter().zip(&rows).map(|(&x, r)| other_real(r, x)).collect();
    assert_eq!(f.set_f64(&vrs, &values), fmi3OK);
    let mut back = vec![0.0; values.len()];
    assert_eq!(f.get_f64(&vrs, &mut back), fmi3OK);
    assert_eq!(back, values);
    // An array parameter or input before initialization, element by element.
    match settable.iter().find(|v| v.kind == Kind::Array) {
        Some(v) => {
            let f = s.fmu();
            let values: Vec<f64> = v
                .rows
                .iter()
                .enumerate()
                .map(|(k, &r)| {
                    let row = &M::variables()[r as usize];
                    let x = fmi2_export::Model::get_real(&M::new(), row).unwrap_or(0.0);
                    let mut y = x;
                    for _ in 0..=k {
                        y = other_real(row, y);
                    }
                    y
                })
                .collect();
            assert_eq!(f.set_f64(&[v.vr], &values), fmi3OK);
            assert_eq!(f.enter_init(M::info().experiment.start, None), fmi3OK);
            let mut r = vec![0.0; v.len()];
            assert_eq!(f.get_f64(&[v.vr], &mut r), fmi3OK);
            assert_eq!(r, values, "{}", v.name);
        }
        None => skip::<M>("what_may_be_set_when", "no settable Float64 array"),
    }
}

pub fn null_pointers_unknown_references_and_wrong_counts_are_errors<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let api = s.api;
    let out = s.pick(|r| r.ty == Type::Real && r.causality == Causality::Output).expect("a Float64 output");
    let (t, n) = (out.vr, out.len());
    let f = s.stepping();
    // SAFETY: NULL arrays with counts, which the FMU must refuse.
    refused(
        &f,
        unsafe { (api.fmi3GetFloat64)(f.handle, null(), 1, vec![0.0; n].as_mut_ptr(), n) },
        &["valueReferences[] is NULL"],
    );
    let f = s.stepping();
    // SAFETY: as above.
    refused(&f, unsafe { (api.fmi3GetFloat64)(f.handle, &t, 1, null_mut(), n) }, &["values[] is NULL"]);
    let counts = format!("{n} values");
    for wrong in [n - 1, n + 1] {
        let f = s.stepping();
        refused(&f, f.get_f64(&[t], &mut vec![0.0; wrong]), &[&counts, &format!("nValues = {wrong}")]);
    }
    if let Some(v) = s.pick(|r| r.ty == Type::Real && r.settable()) {
        let f = s.stepping();
        // SAFETY: as above.
        refused(&f, unsafe { (api.fmi3SetFloat64)(f.handle, &v.vr, 1, null(), v.len()) }, &["values[] is NULL"]);
        let f = s.stepping();
        let wrong = v.len() + 1;
        refused(
            &f,
            f.set_f64(&[v.vr], &vec![0.0; wrong]),
            &[&format!("{} values", v.len()), &format!("nValues = {wrong}")],
        );
    }
    let f = s.stepping();
    refused(&f, f.get_f64(&[100_000], &mut [0.0]), &["unknown Float64 value reference 100000"]);
    let f = s.stepping();
    refused(&f, f.get_i32(&[t], &mut vec![0; n]), &[&format!("{} (Float64), not Int32", out.name)]);
    match s.pick(|r| r.ty == Type::Boolean) {
        Some(b) => {
            let f = s.stepping();
            refused(&f, f.get_f64(&[b.vr], &mut vec![0.0; b.len()]), &[&format!("{} (Boolean), not Float64", b.name)]);
        }
        None => skip::<M>("null_pointers", "no Boolean"),
    }
    let f = s.stepping();
    let mut v = vec![0.0f32; n];
    // SAFETY: valid arrays.
    let st = unsafe { (api.fmi3GetFloat32)(f.handle, &t, 1, v.as_mut_ptr(), n) };
    refused(&f, st, &[&format!("{} (Float64), not Float32", out.name)]);
    let f = s.stepping();
    // SAFETY: a NULL state slot, which the FMU refuses.
    refused(&f, unsafe { (api.fmi3GetFMUState)(f.handle, null_mut()) }, &["FMUstate pointer is NULL"]);
    // nValueReferences = 0 with NULL arrays is OK, for every type.
    let f = s.stepping();
    // SAFETY: no values.
    unsafe {
        assert_eq!((api.fmi3GetFloat64)(f.handle, null(), 0, null_mut(), 0), fmi3OK);
        assert_eq!((api.fmi3SetFloat64)(f.handle, null(), 0, null(), 0), fmi3OK);
        assert_eq!((api.fmi3GetFloat32)(f.handle, null(), 0, null_mut(), 0), fmi3OK);
        assert_eq!((api.fmi3GetString)(f.handle, null(), 0, null_mut(), 0), fmi3OK);
    }
    // DoStep's out-arguments must not be NULL.
    let t0 = M::info().experiment.start;
    let (mut a, mut b, mut c, mut d) = (0u8, 0u8, 0u8, 0.0);
    let f = s.stepping();
    // SAFETY: one NULL out-argument, the others valid.
    let st = unsafe { (api.fmi3DoStep)(f.handle, t0, 0.01, 0, &mut a, &mut b, null_mut(), &mut d) };
    refused(&f, st, &["earlyReturn is NULL"]);
    let f = s.stepping();
    // SAFETY: as above.
    let st = unsafe { (api.fmi3DoStep)(f.handle, t0, 0.01, 0, &mut a, &mut b, &mut c, null_mut()) };
    refused(&f, st, &["lastSuccessfulTime is NULL"]);
    // Calls with a NULL instance return fmi3Error and crash nothing.
    // SAFETY: NULL instance, which the FMU refuses before reading anything.
    unsafe {
        assert_eq!((api.fmi3DoStep)(null_mut(), t0, 0.01, 0, &mut a, &mut b, &mut c, &mut d), fmi3Error);
        assert_eq!((api.fmi3GetFloat64)(null_mut(), &t, 1, vec![0.0; n].as_mut_ptr(), n), fmi3Error);
        assert_eq!((api.fmi3Terminate)(null_mut()), fmi3Error);
        (api.fmi3FreeInstance)(null_mut());
    }
}

pub fn bad_step_sizes_and_communication_points_are_errors<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let t0 = M::info().experiment.start;
    let last = format!("does not follow the last communication point {t0}");
    let past = format!("past the stopTime {}", t0 + 10.0);
    for (tc, h, part) in [
        (t0, 0.0, "communicationStepSize 0"),
        (t0, -0.01, "communicationStepSize -0.01"),
        (t0, f64::NAN, "communicationStepSize NaN"),
        (t0, f64::INFINITY, "communicationStepSize inf"),
        (t0 + 0.5, 0.01, last.as_str()),
        (f64::NAN, 0.01, "does not follow"),
        (t0, 11.0, past.as_str()),
    ] {
        let f = s.stepping();
        let (st, _) = f.do_step(tc, h);
        refused(&f, st, &["fmi3DoStep", part]);
    }
    let f = s.stepping();
    let (st, out) = f.do_step(t0, 0.01);
    assert_eq!(st, fmi3OK);
    let expected = StepOut {
        event_handling_needed: false,
        terminate_simulation: false,
        early_return: false,
        last_successful_time: t0 + 0.01,
    };
    assert_eq!(out, expected);
}

pub fn unsupported_functions_are_errors_with_a_reason<M: Model>(s: &Suite<M>, cases: &[Unsupported]) {
    let _g = shared();
    for &(call, why) in cases {
        let f = s.stepping();
        // SAFETY: a live instance; the other arguments are never read.
        refused(&f, unsafe { call(f.handle) }, &["not supported", why]);
        assert_eq!(f.reset(), fmi3OK, "the instance recovers");
    }
}

pub fn fmu_state_round_trips_and_corrupted_bytes_are_refused<M: Model>(s: &Suite<M>) {
    let _g = shared();
    let (t0, h) = (M::info().experiment.start, M::info().experiment.step);
    let outputs: Vec<Variable> = s
        .view()
        .iter()
        .filter(|v| v.kind != Kind::Time && v.ty == Type::Real && s.row(v).causality == Causality::Output)
        .cloned()
        .collect();
    let vrs: Vec<u32> = outputs.iter().map(|v| v.vr).collect();
    let n: usize = outputs.iter().map(Variable::len).sum();
    let run = |f: &Instance, from: usize, to: usize| -> Vec<u64> {
        let mut all = Vec::new();
        for k in from..to {
            s.set_inputs(k, f, None);
            assert_eq!(f.do_step(t0 + k as f64 * h, h).0, fmi3OK);
            let mut v = vec![0.0; n];
            assert_eq!(f.get_f64(&vrs, &mut v), fmi3OK);
            all.extend(v.iter().map(|x| x.to_bits()));
        }
        all
    };
    let f = s.fmu();
    assert_eq!(f.enter_init(t0, None), fmi3OK);
    assert_eq!(f.exit_init(), fmi3OK);
    run(&f, 0, 300);
    let mut st: fmi3FMUState = null_mut();
    assert_eq!(f.get_state(&mut st), fmi3OK);
    let (status, bytes) = f.serialize(st);
    assert_eq!(status, fmi3OK);
    let first = run(&f, 300, 400);
    assert_eq!(f.set_state(st), fmi3OK);
    assert_eq!(run(&f, 300, 400), first, "restored state reruns bit for bit");
    // Deserialized into a fresh instance, the same.
    let g = s.fmu();
    let (status, s2) = g.deserialize(&bytes);
    assert_eq!(status, fmi3OK);
    assert_eq!(g.set_state(s2), fmi3OK);
    assert_eq!(run(&g, 300, 400), first, "deserialized state reruns bit for bit");
    // Every 7th byte flipped, and truncations, are refused.
    for i in (0..bytes.len()).step_by(7) {
        let mut b = bytes.clone();
        b[i] ^= 0x20;
        let h = s.fmu();
        let (status, _) = h.deserialize(&b);
        refused(&h, status, &["fmi3DeserializeFMUState", "state rejected"]);
    }
    for cut in [0, 1, 8, bytes.len() / 2, bytes.len() - 1] {
        let h = s.fmu();
        let (status, _) = h.deserialize(&bytes[..cut]);
        assert_eq!(status, fmi3Error, "truncated to {cut}");
    }
    // FMI 2.0 state bytes of the same model are another FMU's.
    let fmi2 = s.fmi2();
    fmi2.init(t0, None);
    let mut s2: *mut std::ffi::c_void = null_mut();
    assert_eq!(fmi2.get_state(&mut s2) as i32, 0);
    let (_, len) = fmi2.serialized_size(s2);
    let mut fmi2_bytes = vec![0u8; len];
    assert_eq!(fmi2.serialize_state(s2, &mut fmi2_bytes) as i32, 0);
    let h = s.fmu();
    let (status, _) = h.deserialize(&fmi2_bytes);
    refused(&h, status, &["another FMU"]);
    // Freeing: NULL and a NULL state are ignored; a state twice is refused.
    assert_eq!(f.free_state(&mut null_mut()), fmi3OK);
    // SAFETY: a NULL pointer, which the call ignores.
    assert_eq!(unsafe { (s.api.fmi3FreeFMUState)(f.handle, null_mut()) }, fmi3OK);
    let mut copy = st;
    assert_eq!(f.free_state(&mut st), fmi3OK);
    assert!(st.is_null());
    refused(&f, f.free_state(&mut copy), &["FMUstate is NULL or was not made by this instance"]);
}

pub fn freed_handles_are_refused<M: Model>(s: &Suite<M>) {
    let _g = exclusive();
    let f = s.stepping();
    let c = f.handle;
    drop(f);
    // SAFETY: a freed handle, which the registry refuses before any dereference.
    unsafe {
        assert_eq!((s.api.fmi3Terminate)(c), fmi3Error);
        assert_eq!((s.api.fmi3Reset)(c), fmi3Error);
        (s.api.fmi3FreeInstance)(c);
    }
}

/// The default experiment (at most [`MAX_RUN_STEPS`] steps) through the FMI 3.0 exports
/// equals the FMI 2.0 exports' of the same model, bit for bit, at every sample, every output:
/// each array element against its scalar. Returns the number of (arrays, scalars) compared.
pub fn fmi3_run_equals_the_fmi2_run_bit_for_bit<M: Model>(s: &Suite<M>) -> (usize, usize) {
    let _g = shared();
    let rows = M::variables();
    let view = s.view();
    let e = M::info().experiment;
    let steps = (((e.stop - e.start) / e.step).round() as usize).min(MAX_RUN_STEPS);
    let f = s.fmu();
    let fmi2 = s.fmi2();
    assert_eq!(f.enter_init(e.start, Some(e.stop)), fmi3OK);
    assert_eq!(fmi2.setup(e.start, Some(e.stop)) as i32, 0);
    assert_eq!(fmi2.enter_init() as i32, 0);
    s.set_inputs(0, &f, Some(&fmi2));
    assert_eq!(f.exit_init(), fmi3OK);
    assert_eq!(fmi2.exit_init() as i32, 0);
    let outputs: Vec<_> = view
        .iter()
        .filter(|v| v.kind != Kind::Time && rows[v.rows[0] as usize].causality == Causality::Output)
        .collect();
    let (mut arrays, mut scalars) = (0, 0);
    for k in 0..=steps {
        if k > 0 {
            let (tc, h) = (e.start + (k - 1) as f64 * e.step, e.step);
            s.set_inputs(k - 1, &f, Some(&fmi2));
            assert_eq!(f.do_step(tc, h).0, fmi3OK);
            assert_eq!(fmi2.do_step(tc, h) as i32, 0);
        }
        for v in &outputs {
            let n = v.rows.len();
            match v.ty {
                Type::Real => {
                    let mut a = vec![0.0; n];
                    assert_eq!(f.get_f64(&[v.vr], &mut a), fmi3OK);
                    let (st, b) = fmi2.reals(&v.rows);
                    assert_eq!(st as i32, 0);
                    let (a, b): (Vec<u64>, Vec<u64>) =
                        (a.iter().map(|x| x.to_bits()).collect(), b.iter().map(|x| x.to_bits()).collect());
                    assert_eq!(a, b, "{} at sample {k}", v.name);
                }
                Type::Integer => {
                    let mut a = vec![0; n];
                    assert_eq!(f.get_i32(&[v.vr], &mut a), fmi3OK);
                    assert_eq!(a, fmi2.integers(&v.rows).1, "{} at sample {k}", v.name);
                }
                Type::Boolean => {
                    let mut a = vec![0u8; n];
                    assert_eq!(f.get_bool(&[v.vr], &mut a), fmi3OK);
                    let b: Vec<u8> = fmi2.booleans(&v.rows).1.iter().map(|&x| x as u8).collect();
                    assert_eq!(a, b, "{} at sample {k}", v.name);
                }
                Type::String => assert_eq!(f.get_string(v.vr).1, fmi2.strings(&v.rows).1[0], "{}", v.name),
            }
            if k == 0 {
                if v.kind == Kind::Array { arrays += 1 } else { scalars += 1 }
            }
        }
    }
    assert_eq!(f.terminate(), fmi3OK);
    assert!(f.log.problems().is_empty());
    eprintln!(
        "fmi3 conformance ({}): {steps} steps, {arrays} output arrays and {scalars} scalars equal to FMI 2.0 bit for bit",
        M::info().identifier
    );
    (arrays, scalars)
}

/// One `#[test]` per check of the FMI 3.0 suite, for model `$model` with FMI 3.0 exports
/// `$api` (from `$ffi`, for the functions the host `Api` does not carry), FMI 2.0 exports
/// `$fmi2` and instantiation token `$token`. The test binary must link one model's exports.
#[macro_export]
macro_rules! conformance_tests {
    ($api:expr, $fmi2:expr, $model:ty, $token:expr, $($ffi:ident)::+ $(, inputs = $inputs:expr)? $(,)?) => {
        /// The FMI 3.0 conformance suite (`fmi3_host::conformance`), one test per check.
        mod fmi3_conformance {
            #[allow(unused_imports)]
            use super::*;
            use $crate::conformance as c;
            use $($ffi)::+ as x;
            use std::ptr::{null, null_mut};
            fn suite() -> c::Suite<$model> {
                c::Suite::<$model>::new(&$api, &$fmi2, $token) $(.inputs($inputs))?
            }
            #[test]
            fn version_and_instantiation_checks() {
                // SAFETY: valid strings or NULL, as the check passes them.
                c::version_and_instantiation_checks(&suite(), |n, t, env, log| unsafe {
                    x::fmi3InstantiateScheduledExecution(n, t, null(), 0, 0, env, log, None, None, None)
                });
            }
            #[test]
            fn illegal_call_orders_are_errors_and_reset_recovers() {
                c::illegal_call_orders_are_errors_and_reset_recovers(&suite());
            }
            #[test]
            fn what_may_be_set_when() {
                c::what_may_be_set_when(&suite());
            }
            #[test]
            fn null_pointers_unknown_references_and_wrong_counts_are_errors() {
                c::null_pointers_unknown_references_and_wrong_counts_are_errors(&suite());
            }
            #[test]
            fn bad_step_sizes_and_communication_points_are_errors() {
                c::bad_step_sizes_and_communication_points_are_errors(&suite());
            }
            #[test]
            fn fmu_state_round_trips_and_corrupted_bytes_are_refused() {
                c::fmu_state_round_trips_and_corrupted_bytes_are_refused(&suite());
            }
            #[test]
            fn freed_handles_are_refused() {
                c::freed_handles_are_refused(&suite());
            }
            #[test]
            fn fmi3_run_equals_the_fmi2_run_bit_for_bit() {
                c::fmi3_run_equals_the_fmi2_run_bit_for_bit(&suite());
            }
            #[test]
            fn unsupported_functions_are_errors_with_a_reason() {
                // SAFETY (each): arguments the FMU never reads, since it refuses the call.
                let cases: [c::Unsupported; 12] = [
                    (|i| unsafe { x::fmi3EnterEventMode(i) }, "event mode"),
                    (|i| unsafe { x::fmi3EnterStepMode(i) }, "event mode"),
                    (|i| unsafe { x::fmi3EnterConfigurationMode(i) }, "structural parameters"),
                    (|i| unsafe { x::fmi3ExitConfigurationMode(i) }, "structural parameters"),
                    (|i| unsafe { x::fmi3EnterContinuousTimeMode(i) }, "Model Exchange"),
                    (|i| unsafe { x::fmi3SetTime(i, 1.0) }, "Model Exchange"),
                    (|i| unsafe { x::fmi3GetNumberOfContinuousStates(i, null_mut()) }, "Model Exchange"),
                    (
                        |i| unsafe { x::fmi3GetDirectionalDerivative(i, null(), 0, null(), 0, null(), 0, null_mut(), 0) },
                        "directional",
                    ),
                    (|i| unsafe { x::fmi3GetOutputDerivatives(i, null(), 0, null(), null_mut(), 0) }, "output derivatives"),
                    (|i| unsafe { x::fmi3GetIntervalDecimal(i, null(), 0, null_mut(), null_mut()) }, "clocks"),
                    (|i| unsafe { x::fmi3ActivateModelPartition(i, 0, 0.0) }, "Scheduled Execution"),
                    (
                        |i| unsafe { x::fmi3GetVariableDependencies(i, 0, null_mut(), null_mut(), null_mut(), null_mut(), 0) },
                        "dependencies",
                    ),
                ];
                c::unsupported_functions_are_errors_with_a_reason(&suite(), &cases);
            }
        }
    };
}
