//! The FMI 2.0 Co-Simulation conformance suite: the model-independent misuse and FMU-state
//! checks, as generic functions over a [`Model`] and its exports ([`Api`]), run against every
//! FMU of the workspace.
//!
//! A model's test binary (one that links only that model's `export_fmi2!`) gets one `#[test]`
//! per check with
//!
//! ```ignore
//! static API: fmi2_host::Api = fmi2_host::in_process!(my_model::ffi);
//! fmi2_host::conformance_tests!(API, my_model::MyModel);
//! ```
//!
//! Everything the suite knows about a model comes from `M::info()` (GUID, identifier, default
//! experiment, state magic) and `M::variables()` (causality, variability, type, range) and
//! the start values of `M::new()`. It picks the variables it needs by role (a Real input, a
//! tunable parameter, an Integer parameter with a range, …); where a model has none, the
//! check, or that part of it, is skipped with a line on stderr saying why.
//!
//! The reference run ("after Reset the run equals a fresh run") is generic: start values,
//! fmi2SetupExperiment at the default experiment's start without a stop time, steps of its
//! step size (at most [`MAX_RUN_STEPS`] of them), every output read at every sample, compared
//! bit for bit.
//!
//! StepFailed is reached through the model when its test names a way there
//! (`conformance_tests!(API, M, step_failed = path::to::fn)`, a `fn(&Fmu<M>)` that makes a
//! fresh instance fail a step); otherwise through the layer: the state of an initialized
//! instance, serialized with its state-machine state set to StepFailed (and fmi2Terminated
//! true, as the layer records a discarded step), resealed and restored.

pub mod misuse;
pub mod state;

use std::ffi::{CStr, CString};
use std::marker::PhantomData;
use std::ops::Deref;
use std::sync::{RwLock, RwLockReadGuard, RwLockWriteGuard};

use fmi2_export::types::fmi2Status::{self, *};
use fmi2_export::types::*;
use fmi2_export::{Causality, Info, Model, Type, Variability, Variable};

use crate::api::Api;
use crate::instance::Instance;
use crate::log::Log;

/// The reference run has at most this many steps (the default experiment's, else fewer).
pub const MAX_RUN_STEPS: usize = 1000;

// -----------------------------------------------------------------------------------------
// Freed addresses

/// Checks that use a freed instance's address take this exclusively: no other instance of the
/// test binary may be allocated meanwhile, or it could reuse that address. Every other check
/// that makes instances holds it shared. One per test binary (a process has one copy of this
/// crate); a model's own tests in the same binary should take [`shared`] too.
static ADDRESSES: RwLock<()> = RwLock::new(());

/// The lock for a test that makes instances.
pub fn shared() -> RwLockReadGuard<'static, ()> {
    ADDRESSES.read().unwrap_or_else(|p| p.into_inner())
}

/// The lock for a test that uses a freed instance's address.
pub fn exclusive() -> RwLockWriteGuard<'static, ()> {
    ADDRESSES.write().unwrap_or_else(|p| p.into_inner())
}

/// Says on stderr that `check` (or a part of it) does not apply to the model.
pub fn skip<M: Model>(check: &str, why: &str) {
    eprintln!("conformance {check} ({}): skipped: {why}", M::info().identifier);
}

// -----------------------------------------------------------------------------------------
// State-machine states as the serialized state holds them (fmi2_export::States bits)

pub mod fsm {
    pub const INSTANTIATED: u16 = 1 << 0;
    pub const INITIALIZATION_MODE: u16 = 1 << 1;
    pub const STEP_COMPLETE: u16 = 1 << 2;
    pub const STEP_IN_PROGRESS: u16 = 1 << 3;
    pub const STEP_FAILED: u16 = 1 << 4;
    pub const STEP_CANCELED: u16 = 1 << 5;
    pub const TERMINATED: u16 = 1 << 6;
    pub const ERROR: u16 = 1 << 7;
    pub const FATAL: u16 = 1 << 8;

    /// The reachable states a host can drive an instance to.
    pub const REACHABLE: [u16; 6] = [INSTANTIATED, INITIALIZATION_MODE, STEP_COMPLETE, STEP_FAILED, TERMINATED, ERROR];

    pub fn name(s: u16) -> &'static str {
        fmi2_export::States::from_bits(s).map_or("?", |s| s.name())
    }
}

// -----------------------------------------------------------------------------------------
// Serialized state bytes

/// Byte offset of the payload in serialized state bytes (after magic, version, GUID, length).
pub fn payload_offset(bytes: &[u8]) -> usize {
    let n = u32::from_le_bytes(bytes[12..16].try_into().unwrap()) as usize;
    16 + n + 8
}

/// Recomputes the trailing checksum and the payload length field after an edit, so that a
/// crafted state passes the integrity check and reaches the semantic checks.
pub fn reseal(bytes: &mut [u8]) {
    let n = u32::from_le_bytes(bytes[12..16].try_into().unwrap()) as usize;
    let body_len = bytes.len() - 8;
    let payload_len = (body_len - (16 + n + 8)) as u64;
    bytes[16 + n..16 + n + 8].copy_from_slice(&payload_len.to_le_bytes());
    let sum = fmi2_export::state::fnv1a(&bytes[..body_len]);
    bytes[body_len..].copy_from_slice(&sum.to_le_bytes());
}

/// The layer's payload layout (fmi2_export::Instance::serialize): state bits (u32), time,
/// start time, has-stop (u8), stop time, the count of stored rows (u32), one f64 per
/// parameter and input in table order, the last successful time, fmi2Terminated (u8), then
/// the model's bytes. Offsets from the payload's start.
pub mod layout {
    pub const STATE: usize = 0;
    pub const TIME: usize = 4;
    pub const HAS_STOP: usize = 4 + 8 + 8;
    pub const COUNT: usize = HAS_STOP + 1 + 8;
    pub const ROWS: usize = COUNT + 4;
    /// The offset of fmi2Terminated for a table of `rows` stored rows.
    pub fn terminate(rows: usize) -> usize {
        ROWS + 8 * rows + 8
    }
}

/// The rows a serialized state stores (every parameter and input), in order.
pub fn stored<M: Model>() -> Vec<&'static Variable<M::Key>> {
    M::variables().iter().filter(|v| v.causality != Causality::Output).collect()
}

// -----------------------------------------------------------------------------------------
// Roles: the variables a check needs, picked from the table

/// The variables of `M` for which `pick` holds.
pub fn rows<M: Model>(pick: impl Fn(&Variable<M::Key>) -> bool) -> Vec<&'static Variable<M::Key>> {
    M::variables().iter().filter(|v| pick(v)).collect()
}

/// The first variable of `M` for which `pick` holds.
pub fn first<M: Model>(pick: impl Fn(&Variable<M::Key>) -> bool) -> Option<&'static Variable<M::Key>> {
    M::variables().iter().find(|v| pick(v))
}

/// A variable of type `ty` that may be set in Instantiated, InitializationMode and
/// StepComplete: an input, else a tunable parameter.
pub fn settable<M: Model>(ty: Type) -> Option<&'static Variable<M::Key>> {
    first::<M>(|v| v.ty == ty && v.causality == Causality::Input)
        .or_else(|| first::<M>(|v| v.ty == ty && v.variability == Variability::Tunable))
}

/// An output of type `ty`.
pub fn output<M: Model>(ty: Type) -> Option<&'static Variable<M::Key>> {
    first::<M>(|v| v.ty == ty && v.causality == Causality::Output)
}

/// An output of type `ty`, else any variable of that type.
pub fn readable<M: Model>(ty: Type) -> Option<&'static Variable<M::Key>> {
    output::<M>(ty).or_else(|| first::<M>(|v| v.ty == ty))
}

/// A parameter of type `ty` with variability `var`.
pub fn parameter<M: Model>(ty: Type, var: Variability) -> Option<&'static Variable<M::Key>> {
    first::<M>(|v| v.ty == ty && v.causality == Causality::Parameter && v.variability == var)
}

/// The Integer parameters and inputs with a declared range.
pub fn ranged_integers<M: Model>() -> Vec<&'static Variable<M::Key>> {
    rows::<M>(|v| v.ty == Type::Integer && v.settable() && (v.min.is_some() || v.max.is_some()))
}

/// A value of a variable, as a host sets it.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(CString),
}

/// The start value of `var` (of a fresh model).
pub fn start<M: Model>(var: &Variable<M::Key>) -> Value {
    let m = M::new();
    let value = match var.ty {
        Type::Real => m.get_real(var).map(Value::Real),
        Type::Integer => m.get_integer(var).map(Value::Integer),
        Type::Boolean => m.get_boolean(var).map(Value::Boolean),
        Type::String => m.get_string(var).map(|s| Value::String(s.to_owned())),
    };
    value.unwrap_or_else(|| panic!("{} has no start value", var.name))
}

/// A value of `var` other than its start value that its table row admits: a Real moved by
/// 1e-3 (relative, or absolute from 0), an Integer one up or down, a Boolean negated;
/// `None` if there is none (a String, a range of one value).
pub fn other<M: Model>(var: &Variable<M::Key>) -> Option<Value> {
    match start::<M>(var) {
        Value::Real(v) => {
            let c = if v != 0.0 { [v * (1.0 + 1e-3), v * (1.0 - 1e-3)] } else { [1e-3, -1e-3] };
            c.into_iter().find(|&x| var.admits(x) && x != v).map(Value::Real)
        }
        Value::Integer(v) => [v.checked_add(1), v.checked_sub(1)]
            .into_iter()
            .flatten()
            .find(|&x| var.admits(f64::from(x)))
            .map(Value::Integer),
        Value::Boolean(b) => Some(Value::Boolean(!b)),
        Value::String(_) => None,
    }
}

/// The parameters a "dirty" instance gets before initialization, with their values: the
/// first fixed and the first tunable Real parameter, the first tunable Boolean parameter and
/// the first Integer parameter with a range, each at [`other`] than its start value.
pub fn dirty_parameters<M: Model>() -> Vec<(&'static Variable<M::Key>, Value)> {
    let picks = [
        parameter::<M>(Type::Real, Variability::Fixed),
        parameter::<M>(Type::Real, Variability::Tunable),
        parameter::<M>(Type::Boolean, Variability::Tunable),
        ranged_integers::<M>().into_iter().find(|v| v.causality == Causality::Parameter),
    ];
    picks.into_iter().flatten().filter_map(|v| other::<M>(v).map(|x| (v, x))).collect()
}

// -----------------------------------------------------------------------------------------
// The suite and its instances

/// What the checks are run with: the model's exports and, optionally, how to make one of its
/// instances fail a step.
pub struct Suite<M: Model> {
    pub api: &'static Api,
    step_failed: Option<fn(&Fmu<M>)>,
}

impl<M: Model> Suite<M> {
    pub fn new(api: &'static Api) -> Self {
        Self { api, step_failed: None }
    }

    /// Reach StepFailed with `f`, which takes a fresh instance and makes a step of it fail
    /// (fmi2Discard), instead of through a crafted state.
    pub fn step_failed(mut self, f: fn(&Fmu<M>)) -> Self {
        self.step_failed = Some(f);
        self
    }

    /// An instance (loggingOn = false) with a log that records everything.
    pub fn fmu(&self, name: &str) -> Fmu<M> {
        self.fmu_logging(name, false)
    }

    pub fn fmu_logging(&self, name: &str, logging_on: bool) -> Fmu<M> {
        let inst = Instance::instantiate(self.api, name, M::info().guid, logging_on, Log::new())
            .unwrap_or_else(|| panic!("fmi2Instantiate of {} failed", M::info().identifier));
        Fmu { inst, step_failed: self.step_failed, _model: PhantomData }
    }

    /// The outputs of a fresh instance's reference run.
    pub fn fresh_run(&self) -> Vec<Vec<u64>> {
        self.fmu("fresh").reference_run()
    }
}

/// An instance of `M` with a recording [`Log`]; derefs to the [`Instance`] (its `c`, `log`,
/// Get/Set, state and status helpers). Dropping it frees it and asserts the logger saw no
/// contract violation.
pub struct Fmu<M: Model> {
    inst: Instance<'static>,
    step_failed: Option<fn(&Fmu<M>)>,
    _model: PhantomData<M>,
}

impl<M: Model> Deref for Fmu<M> {
    type Target = Instance<'static>;
    fn deref(&self) -> &Instance<'static> {
        &self.inst
    }
}

impl<M: Model> Drop for Fmu<M> {
    fn drop(&mut self) {
        self.inst.free();
        if !std::thread::panicking() {
            self.assert_log_clean();
        }
    }
}

impl<M: Model> Fmu<M> {
    pub fn info(&self) -> &'static Info {
        M::info()
    }
    pub fn table(&self) -> &'static [Variable<M::Key>] {
        M::variables()
    }
    /// The default experiment's step size.
    pub fn h(&self) -> f64 {
        M::info().experiment.step
    }
    /// The default experiment's start time.
    pub fn t0(&self) -> f64 {
        M::info().experiment.start
    }
    /// The communication point of step `k` from the start time: t0 + k h.
    pub fn tc(&self, k: usize) -> f64 {
        self.t0() + k as f64 * self.h()
    }

    pub fn vr(&self, name: &str) -> u32 {
        crate::vr(self.table(), name)
    }
    pub fn name(&self, vr: u32) -> &'static str {
        &self.table()[vr as usize].name
    }

    /// Setup at the start time (no stop time), enter and exit initialization.
    pub fn init(&self) {
        self.inst.init(self.t0(), None);
    }
    pub fn step(&self, tc: f64, h: f64) -> fmi2Status {
        self.do_step(tc, h)
    }

    /// One Real, asserting fmi2OK.
    pub fn get(&self, vr: u32) -> f64 {
        let (s, v) = self.reals(&[vr]);
        assert_eq!(s, fmi2OK, "get {}: {:#?}", self.name(vr), self.messages());
        v[0]
    }
    pub fn get_int(&self, vr: u32) -> i32 {
        let (s, v) = self.integers(&[vr]);
        assert_eq!(s, fmi2OK, "get {}: {:#?}", self.name(vr), self.messages());
        v[0]
    }
    pub fn get_bool(&self, vr: u32) -> bool {
        let (s, v) = self.booleans(&[vr]);
        assert_eq!(s, fmi2OK, "get {}: {:#?}", self.name(vr), self.messages());
        assert!(v[0] == 0 || v[0] == 1);
        v[0] == 1
    }
    /// The current value of a parameter or input, as a [`Value`].
    pub fn value(&self, var: &Variable<M::Key>) -> Value {
        match var.ty {
            Type::Real => Value::Real(self.get(var.vr)),
            Type::Integer => Value::Integer(self.get_int(var.vr)),
            Type::Boolean => Value::Boolean(self.get_bool(var.vr)),
            Type::String => {
                let (s, v) = self.strings(&[var.vr]);
                assert_eq!(s, fmi2OK);
                Value::String(CString::new(v[0].clone().expect("a String")).unwrap())
            }
        }
    }
    /// fmi2Set* of one value of its type.
    pub fn set_value(&self, vr: u32, v: &Value) -> fmi2Status {
        match v {
            Value::Real(x) => self.set_reals(&[vr], &[*x]),
            Value::Integer(x) => self.set_integers(&[vr], &[*x]),
            Value::Boolean(x) => self.set_booleans(&[vr], &[*x as fmi2Boolean]),
            Value::String(x) => self.set_strings(&[vr], &[x.as_ptr()]),
        }
    }

    /// Value references of the variables of type `ty` and causality `c`, in table order.
    pub fn vrs(&self, ty: Type, c: Causality) -> Vec<u32> {
        self.table().iter().filter(|v| v.ty == ty && v.causality == c).map(|v| v.vr).collect()
    }

    /// Every output, as bit patterns (Reals as their bits, Integers and Booleans widened,
    /// Strings hashed by content), so that two runs compare bit for bit.
    pub fn output_bits(&self) -> Vec<u64> {
        let (s, r) = self.reals(&self.vrs(Type::Real, Causality::Output));
        assert_eq!(s, fmi2OK, "{:#?}", self.messages());
        let mut out: Vec<u64> = r.iter().map(|v| v.to_bits()).collect();
        let (s, iv) = self.integers(&self.vrs(Type::Integer, Causality::Output));
        assert_eq!(s, fmi2OK, "{:#?}", self.messages());
        out.extend(iv.iter().map(|&v| v as u32 as u64));
        let (s, bv) = self.booleans(&self.vrs(Type::Boolean, Causality::Output));
        assert_eq!(s, fmi2OK, "{:#?}", self.messages());
        assert!(bv.iter().all(|&b| b == 0 || b == 1), "Booleans must be 0 or 1: {bv:?}");
        out.extend(bv.iter().map(|&v| v as u64));
        for vr in self.vrs(Type::String, Causality::Output) {
            let mut p = [std::ptr::null()];
            assert_eq!(self.get_strings(&[vr], &mut p), fmi2OK);
            assert!(!p[0].is_null(), "fmi2GetString gave NULL for {}", self.name(vr));
            // SAFETY: the FMU's NUL-terminated string, valid until its next call.
            let bytes = unsafe { CStr::from_ptr(p[0]) }.to_bytes();
            out.push(bytes.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, &b| (h ^ b as u64).wrapping_mul(0x100_0000_01b3)));
        }
        out
    }
    /// Every Real output as a value.
    pub fn real_outputs(&self) -> Vec<f64> {
        let (s, r) = self.reals(&self.vrs(Type::Real, Causality::Output));
        assert_eq!(s, fmi2OK, "{:#?}", self.messages());
        r
    }
    /// The name of position `i` of [`Fmu::output_bits`].
    pub fn output_name(&self, i: usize) -> String {
        let mut names: Vec<&str> = Vec::new();
        for ty in [Type::Real, Type::Integer, Type::Boolean, Type::String] {
            names.extend(self.vrs(ty, Causality::Output).iter().map(|&vr| self.name(vr)));
        }
        names.get(i).map_or("?".into(), |s| s.to_string())
    }

    /// Steps k in `from..to` (tc = t0 + k h), asserting each returns at most fmi2Warning;
    /// the outputs after each.
    pub fn steps(&self, from: usize, to: usize) -> Vec<Vec<u64>> {
        (from..to)
            .map(|k| {
                let s = self.step(self.tc(k), self.h());
                assert!(s <= fmi2Warning, "step {k} at {}: {s:?} {:#?}", self.tc(k), self.messages());
                self.output_bits()
            })
            .collect()
    }

    /// From the communication point `t0`, `n` steps of h (tc = t0 + k h); the outputs after
    /// each.
    pub fn run(&self, t0: f64, n: usize) -> Vec<Vec<u64>> {
        let h = self.h();
        (0..n)
            .map(|k| {
                let tc = t0 + k as f64 * h;
                let s = self.step(tc, h);
                assert!(s <= fmi2Warning, "step at {tc}: {s:?} {:#?}", self.messages());
                self.output_bits()
            })
            .collect()
    }

    /// The reference run: init, then [`run_steps`] steps; the outputs at every sample.
    pub fn reference_run(&self) -> Vec<Vec<u64>> {
        self.init();
        let mut rows = vec![self.output_bits()];
        rows.extend(self.run(self.t0(), run_steps::<M>()));
        rows
    }

    /// The instance's state-machine state, read from its serialized FMU state (the first u32
    /// of the payload). GetFMUstate is allowed in every state a host can drive an instance
    /// to, and does not change it.
    pub fn fsm_state(&self) -> u16 {
        let b = self.serialize();
        let at = payload_offset(&b);
        u32::from_le_bytes(b[at..at + 4].try_into().unwrap()) as u16
    }

    /// Drives a fresh instance to `state`.
    pub fn drive_to(&self, state: u16) {
        use fsm::*;
        match state {
            INSTANTIATED => {}
            INITIALIZATION_MODE => {
                assert_eq!(self.setup(self.t0(), None), fmi2OK);
                assert_eq!(self.enter_init(), fmi2OK);
            }
            STEP_COMPLETE => self.init(),
            TERMINATED => {
                self.init();
                assert_eq!(self.terminate(), fmi2OK);
            }
            ERROR => {
                self.init();
                assert_eq!(self.enter_init(), fmi2Error);
            }
            STEP_FAILED => match self.step_failed {
                Some(fail) => fail(self),
                None => self.forge_step_failed(),
            },
            _ => panic!("cannot drive to state {state}"),
        }
        assert_eq!(self.fsm_state(), state, "drive_to {}: {:#?}", fsm::name(state), self.messages());
    }

    /// StepFailed through the layer: initialized, one step, then the state with the
    /// state-machine state StepFailed and fmi2Terminated true, resealed and restored.
    fn forge_step_failed(&self) {
        self.init();
        assert!(self.step(self.t0(), self.h()) <= fmi2Warning);
        let mut b = self.serialize();
        let p = payload_offset(&b);
        b[p + layout::STATE..p + layout::STATE + 4].copy_from_slice(&u32::from(fsm::STEP_FAILED).to_le_bytes());
        b[p + layout::terminate(stored::<M>().len())] = 1;
        reseal(&mut b);
        assert_eq!(self.restore_bytes(&b), fmi2OK, "a StepFailed state: {:#?}", self.messages());
    }
}

/// The number of steps of the reference run: the default experiment's, at most
/// [`MAX_RUN_STEPS`], at least 10.
pub fn run_steps<M: Model>() -> usize {
    let e = M::info().experiment;
    let n = ((e.stop - e.start) / e.step).round();
    if n.is_finite() { (n as usize).clamp(10, MAX_RUN_STEPS) } else { MAX_RUN_STEPS }
}

/// Asserts two runs are equal bit for bit, naming the first differing sample and output.
pub fn assert_same_run(a: &[Vec<u64>], b: &[Vec<u64>], names: &dyn Fn(usize) -> String) {
    assert_eq!(a.len(), b.len(), "runs of different lengths");
    for (k, (x, y)) in a.iter().zip(b).enumerate() {
        if x != y {
            let i = x.iter().zip(y).position(|(p, q)| p != q).unwrap_or(0);
            panic!(
                "sample {k} differs first at output {} ({}): {:e} vs {:e} (bits {:#x} vs {:#x})",
                i,
                names(i),
                f64::from_bits(x[i]),
                f64::from_bits(y[i]),
                x[i],
                y[i]
            );
        }
    }
}

impl<M: Model> Fmu<M> {
    /// [`assert_same_run`] naming this model's outputs.
    pub fn same(&self, a: &[Vec<u64>], b: &[Vec<u64>]) {
        assert_same_run(a, b, &|i| self.output_name(i));
    }
}

// -----------------------------------------------------------------------------------------
// The macro

/// One `#[test]` per check of the suite, in a module `conformance`, for the model `$model`
/// whose exports are the [`Api`] `$api` (a `static`, e.g. of [`crate::in_process!`]):
///
/// ```ignore
/// static API: fmi2_host::Api = fmi2_host::in_process!(my_model::ffi);
/// fmi2_host::conformance_tests!(API, my_model::MyModel);
/// // or, to reach StepFailed through the model (a fn(&Fmu<M>) failing a fresh instance's step):
/// fmi2_host::conformance_tests!(API, MyModel, step_failed = fail_a_step);
/// ```
///
/// The test binary must link only this model's `export_fmi2!`.
#[macro_export]
macro_rules! conformance_tests {
    ($api:expr, $model:ty $(, step_failed = $fail:expr)? $(,)?) => {
        $crate::conformance_tests!(@tests ($api, $model, [$($fail)?]);
            // misuse: the state machine
            misuse state_table_every_cell,
            misuse do_step_before_init,
            misuse exit_init_without_enter,
            misuse setup_experiment_after_enter_or_init,
            misuse setup_experiment_twice_in_instantiated_last_wins,
            misuse setup_experiment_rejects_bad_times,
            misuse enter_init_without_setup_experiment_starts_at_zero,
            misuse enter_init_in_step_complete,
            misuse terminate_in_instantiated_and_init_mode,
            misuse get_real_in_instantiated,
            misuse do_step_after_terminate,
            misuse cancel_step_anytime,
            // misuse: Error and recovery
            misuse error_state_accepts_only_recovery_calls,
            misuse reset_from_error_then_run_equals_fresh_run,
            misuse reset_from_every_state,
            misuse misuse_flood_then_reset_runs,
            // misuse: component pointers and instances
            misuse null_component_to_every_function,
            misuse garbage_component_to_every_function,
            misuse freed_instance_pointer,
            misuse free_instance_twice_and_null_are_harmless,
            misuse free_instance_in_every_state_with_states_outstanding,
            misuse many_instantiate_free_cycles,
            misuse instantiate_refuses_bad_arguments,
            misuse instance_without_logger,
            misuse callbacks_struct_is_not_kept,
            misuse component_environment_is_per_instance,
            misuse instance_named_like_the_placeholder,
            misuse version_and_types_platform_are_static,
            // misuse: values
            misuse null_arrays_with_nvr_positive_error,
            misuse vectors_of_value_references,
            misuse unknown_value_reference_errors_and_names_it,
            misuse value_reference_of_the_wrong_type,
            misuse setting_outputs_errors,
            misuse fixed_parameter_after_init_errors_tunable_ok,
            misuse integer_parameters_out_of_range,
            misuse non_finite_inputs_rejected_naming_the_variable,
            misuse inputs_below_min_rejected,
            misuse booleans_are_exactly_0_or_1,
            misuse get_string_pointer_valid_until_next_call,
            // misuse: DoStep
            misuse step_end_time_overflow_errors,
            misuse bad_step_sizes_error,
            misuse communication_point_must_follow_the_last,
            misuse step_past_stop_time_errors,
            // misuse: logging, capabilities, status
            misuse set_debug_logging_categories,
            misuse events_only_when_logging_is_on,
            misuse percent_signs_in_messages_are_data,
            misuse derivative_functions_error,
            misuse status_queries,
            // misuse: FMU state handles and bytes
            misuse deserialize_rejects_empty_truncated_and_null,
            misuse deserialize_rejects_every_single_bit_flip,
            misuse deserialize_rejects_wrong_magic_version_guid,
            misuse deserialize_rejects_another_models_state,
            misuse deserialize_rejects_invalid_values_with_valid_checksum,
            misuse deserialize_rejects_unreachable_states,
            misuse fmu_state_handle_misuse,
            misuse free_fmu_state_null_pointer_is_ignored,
            // state
            state get_set_state_rerun_is_bit_identical,
            state set_state_restores_the_communication_point,
            state serialized_state_continues_in_a_fresh_instance,
            state serialized_state_restores_over_any_state,
            state serialization_is_deterministic_and_idempotent,
            state reset_then_second_run_equals_first,
            state reset_restores_start_values_time_and_counters,
            state get_state_reuses_a_non_null_slot,
            state deserialize_reuses_a_non_null_slot,
            state several_states_are_independent,
            state state_survives_reset,
            state set_state_recovers_from_error,
            state state_from_instantiated_with_parameters,
            state state_from_initialization_mode,
            state state_holds_inputs_and_tunables_set_between_steps,
            state step_failed_state_restores_in_a_fresh_instance,
            state fmu_state_into_another_instance,
            state freeing_states,
            state threads_bit_identical_to_one,
        );
    };
    (@tests ($api:expr, $model:ty, [$($fail:expr)?]); $($module:ident $name:ident,)*) => {
        /// The FMI 2.0 conformance suite (`fmi2_host::conformance`), one test per check.
        #[allow(non_snake_case)]
        mod conformance {
            #[allow(unused_imports)]
            use super::*;
            fn suite() -> $crate::conformance::Suite<$model> {
                $crate::conformance::Suite::<$model>::new(&$api) $(.step_failed($fail))?
            }
            $(
                #[test]
                fn $name() {
                    $crate::conformance::$module::$name(&suite());
                }
            )*
        }
    };
}
