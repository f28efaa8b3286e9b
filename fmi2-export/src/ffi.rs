//! The 34 fmi2 functions, generic over the [`Model`]: each a guard plus a call into the safe
//! [`Instance`], and [`crate::export_fmi2!`], which emits them once as the C symbols of a model's
//! shared library. All of the layer's pointer handling is here. No panic crosses this
//! boundary: every function runs inside `catch_unwind` (`export`, and instantiate and
//! free themselves), and a panic poisons the instance (fmi2Fatal).
//!
//! The only process-wide data that changes is `LIVE`, the set of live instance handles.
//! Every function looks its handle up there before dereferencing it, so a NULL, stale (freed)
//! or foreign pointer gets fmi2Error instead of a crash. It holds addresses only, never model
//! state, and its lookups take no lock ([`Registry`]).
//!
//! # Safety
//!
//! Every function is `unsafe` with the preconditions of the FMI 2.0 standard for that
//! function: pointer arguments are NULL or valid for the counts given, strings are
//! NUL-terminated, and one instance is not called from two threads at once. Within those,
//! the handle and every pointer is checked before use (see above).

// The safety contract is the one above, the same for all 34 functions.
#![allow(clippy::missing_safety_doc)]

use std::ffi::{CStr, c_char, c_int};
use std::panic::{AssertUnwindSafe, catch_unwind};

use crate::instance::{Instance, Snapshot};
use crate::logger::Logger;
use crate::masks::{self, Guard, States};
use crate::model::Model;
use crate::registry::{MAX_LIVE, Registry};
use crate::state::Owner;
use crate::status::{Failure, Outcome, ok};
use crate::types::*;

static LIVE: Registry = Registry::new();
/// Looks `c` up, checks the state against `guard`, runs `f` and turns its result into a status.
#[inline]
fn export<M: Model>(c: fmi2Component, guard: &Guard, f: impl FnOnce(&mut Instance<M>) -> Outcome) -> fmi2Status {
    if !LIVE.contains(c as usize) {
        return fmi2Status::fmi2Error;
    }
    // SAFETY: c is in LIVE, so it came from Box::into_raw in `instantiate` (of this library's
    // one model type) and is not yet freed; FMI forbids concurrent calls on one instance, so
    // this is the only reference.
    let inst = unsafe { &mut *(c as *mut Instance<M>) };
    let state = inst.fsm.state;
    if !guard.allowed.contains(state) {
        return illegal(inst, guard.name, state.name());
    }
    let result = catch_unwind(AssertUnwindSafe(|| f(inst)));
    settle(inst, guard.name, result)
}

/// A call of `function` in a state that does not allow it: fmi2Error, logged, and the instance
/// in Error (in Fatal, nothing is logged or changed). Shared with fmi3-export, whose states
/// have other names.
#[cold]
pub fn illegal<M: Model>(inst: &mut Instance<M>, function: &str, state: &str) -> fmi2Status {
    if inst.fsm.state != States::FATAL {
        inst.log.log(fmi2Status::fmi2Error, &format!("{function}: illegal call sequence in state {state}"));
        inst.fsm.state = States::ERROR;
    }
    fmi2Status::fmi2Error
}

/// The status of a call of `function` that ran inside `catch_unwind`: a failure is logged and
/// moves the instance to Error or Fatal, a panic poisons it (Fatal). Shared with fmi3-export.
/// The success is inlined into every export; the rest is out of line (it ran out of line as a
/// whole, +24 Ir per export call on the step path).
#[inline(always)]
pub fn settle<M: Model>(inst: &mut Instance<M>, function: &str, result: std::thread::Result<Outcome>) -> fmi2Status {
    match result {
        Ok(Ok(status)) => status,
        failed => settle_failure(inst, function, failed),
    }
}

#[cold]
#[inline(never)]
fn settle_failure<M: Model>(
    inst: &mut Instance<M>,
    function: &str,
    result: std::thread::Result<Outcome>,
) -> fmi2Status {
    match result {
        Ok(Ok(status)) => status,
        Ok(Err(Failure { status, message })) => {
            inst.log.log(status, &format!("{function}: {message}"));
            match status {
                fmi2Status::fmi2Error => inst.fsm.state = States::ERROR,
                fmi2Status::fmi2Fatal => inst.fsm.state = States::FATAL,
                _ => {}
            }
            status
        }
        Err(panic) => {
            let what = panic
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| panic.downcast_ref::<String>().cloned())
                .unwrap_or_default();
            inst.fsm.state = States::FATAL;
            inst.log
                .log(fmi2Status::fmi2Fatal, &format!("{function}: internal error ({what}); the instance is unusable"));
            fmi2Status::fmi2Fatal
        }
    }
}

/// A slice from a C array; `n == 0` may come with NULL.
///
/// # Safety
/// Non-NULL `p` must point to `n` valid `T`.
#[inline(always)]
pub unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], Failure> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(null_array(what, n));
    }
    // SAFETY: non-NULL, and the caller promises n elements (the FMI contract).
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// # Safety
/// Non-NULL `p` must point to `n` writable `T`.
#[inline(always)]
pub unsafe fn slice_mut<'a, T>(p: *mut T, n: usize, what: &str) -> Result<&'a mut [T], Failure> {
    if n == 0 {
        return Ok(&mut []);
    }
    if p.is_null() {
        return Err(null_array(what, n));
    }
    // SAFETY: non-NULL, and the caller promises n writable elements (the FMI contract).
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// A NULL array with `n` > 0 elements (out of line: the happy path sets nothing up for it).
#[cold]
#[inline(never)]
fn null_array(what: &str, n: usize) -> Failure {
    Failure::error(format!("{what} is NULL with {n} elements"))
}

/// A C string argument, `None` for NULL.
///
/// # Safety
/// Non-NULL `p` must be NUL-terminated.
pub unsafe fn c_str<'a>(p: *const c_char) -> Option<&'a CStr> {
    // SAFETY: non-NULL and NUL-terminated (the FMI contract).
    (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) })
}

fn bool_arg(b: fmi2Boolean) -> bool {
    b != fmi2False
}

// ---------------------------------------------------------------------------------------
// Common functions

pub fn get_types_platform() -> *const c_char {
    c"default".as_ptr()
}

pub fn get_version() -> *const c_char {
    c"2.0".as_ptr()
}

pub unsafe fn set_debug_logging<M: Model>(
    c: fmi2Component,
    on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    export::<M>(c, &masks::SET_DEBUG_LOGGING, |inst| {
        // SAFETY: FMI contract: n category strings.
        let cats = unsafe { slice(categories, n, "categories") }?;
        let mut names = Vec::with_capacity(cats.len());
        for &p in cats {
            // SAFETY: each category is a NUL-terminated string or NULL.
            let name = unsafe { c_str(p) }.ok_or_else(|| Failure::error("a log category is NULL"))?;
            names.push(name.to_str().map_err(|_| Failure::error("a log category is not UTF-8"))?);
        }
        inst.log.set_debug(bool_arg(on), &names).map_err(Failure::error)?;
        ok()
    })
}

pub unsafe fn instantiate<M: Model>(
    instance_name: fmi2String,
    fmu_type: c_int,
    guid: fmi2String,
    _resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    catch_unwind(|| {
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        // SAFETY: non-NULL; read once, only during this call (FMI 2.0.5 #1923).
        let (logger, env) = unsafe { ((*functions).logger, (*functions).componentEnvironment) };
        // SAFETY: NUL-terminated or NULL (FMI contract).
        let name = unsafe { c_str(instance_name) }.filter(|n| !n.to_bytes().iter().all(u8::is_ascii_whitespace));
        let log = Logger::new(logger, env, name.unwrap_or(c"(unnamed)"), bool_arg(logging_on));
        let fail = |msg: String| {
            log.log(fmi2Status::fmi2Error, &format!("fmi2Instantiate: {msg}"));
            std::ptr::null_mut()
        };
        let info = M::info();
        if name.is_none() {
            return fail("instanceName is NULL or blank".into());
        }
        if fmu_type != fmi2CoSimulation {
            return fail(format!(
                "fmuType {fmu_type} is not supported: {} is a Co-Simulation FMU (fmi2CoSimulation = 1)",
                info.identifier
            ));
        }
        // SAFETY: NUL-terminated or NULL.
        match unsafe { c_str(guid) } {
            None => return fail("fmuGUID is NULL".into()),
            Some(g) if g.to_bytes() != info.guid.as_bytes() => {
                return fail(format!("fmuGUID {} does not match this binary's {}", g.to_string_lossy(), info.guid));
            }
            Some(_) => {}
        }
        let inst = Box::new(Instance::<M>::new(log));
        inst.log.event("instantiated");
        let p = Box::into_raw(inst);
        if !LIVE.insert(p as usize) {
            // SAFETY: p came from Box::into_raw just above and was never shared.
            let inst = unsafe { Box::from_raw(p) };
            inst.log.log(
                fmi2Status::fmi2Error,
                &format!("fmi2Instantiate: {MAX_LIVE} instances are live, the most one process may have"),
            );
            return std::ptr::null_mut();
        }
        p as fmi2Component
    })
    .unwrap_or(std::ptr::null_mut())
}

pub unsafe fn free_instance<M: Model>(c: fmi2Component) {
    let _ = catch_unwind(|| {
        if !LIVE.remove(c as usize) {
            return;
        }
        // SAFETY: c was in LIVE (now removed), so it came from Box::into_raw and is freed once.
        let inst = unsafe { Box::from_raw(c as *mut Instance<M>) };
        if !masks::FREE_INSTANCE.allowed.contains(inst.fsm.state) {
            inst.log.log(fmi2Status::fmi2Error, "fmi2FreeInstance: called during a step; freeing anyway");
        }
        drop_snapshots(*inst);
    });
}

/// Frees every FMU state an instance being freed still owns (fmi2FreeInstance,
/// fmi3FreeInstance).
pub fn drop_snapshots<M: Model>(inst: Instance<M>) {
    for &p in &inst.snapshots {
        // SAFETY: each address came from Box::into_raw in `store` and is removed from the
        // list when freed, so each is dropped once.
        drop(unsafe { Box::from_raw(p as *mut Snapshot<M>) });
    }
}

pub unsafe fn setup_experiment<M: Model>(
    c: fmi2Component,
    _tolerance_defined: fmi2Boolean,
    _tolerance: fmi2Real,
    start: fmi2Real,
    stop_defined: fmi2Boolean,
    stop: fmi2Real,
) -> fmi2Status {
    export::<M>(c, &masks::SETUP_EXPERIMENT, |i| i.setup_experiment(start, bool_arg(stop_defined).then_some(stop)))
}

pub unsafe fn enter_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    export::<M>(c, &masks::ENTER_INITIALIZATION_MODE, |i| i.enter_initialization_mode())
}

pub unsafe fn exit_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    export::<M>(c, &masks::EXIT_INITIALIZATION_MODE, |i| i.exit_initialization_mode())
}

pub unsafe fn terminate<M: Model>(c: fmi2Component) -> fmi2Status {
    export::<M>(c, &masks::TERMINATE, |i| i.terminate())
}

pub unsafe fn reset<M: Model>(c: fmi2Component) -> fmi2Status {
    export::<M>(c, &masks::RESET, |i| i.reset())
}

// ---------------------------------------------------------------------------------------
// Get and set

/// fmi2Get*: `get(instance, vr[], value[])`; with nvr = 0 the arrays may be NULL.
#[inline]
fn get_values<M: Model, T>(
    c: fmi2Component,
    guard: &Guard,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut T,
    get: impl FnOnce(&mut Instance<M>, &[u32], &mut [T]) -> Result<(), Failure>,
) -> fmi2Status {
    export::<M>(c, guard, |inst| {
        // SAFETY: FMI contract: nvr value references and nvr writable values.
        let (vrs, out) = unsafe { (slice(vr, nvr, "vr[]")?, slice_mut(value, nvr, "value[]")?) };
        get(inst, vrs, out)?;
        ok()
    })
}

/// fmi2Set*: `set(instance, vr[], value[])`, which sets in order and stops at the first refusal.
#[inline]
fn set_values<M: Model, T: Copy>(
    c: fmi2Component,
    guard: &Guard,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const T,
    set: impl FnOnce(&mut Instance<M>, &[u32], &[T]) -> Result<(), Failure>,
) -> fmi2Status {
    export::<M>(c, guard, |inst| {
        // SAFETY: FMI contract: nvr value references and nvr values.
        let (vrs, values) = unsafe { (slice(vr, nvr, "vr[]")?, slice(value, nvr, "value[]")?) };
        set(inst, vrs, values)?;
        ok()
    })
}

/// A per-value setter as a whole-array one (fmi3-export's array Set uses it per variable).
pub fn each_set<M: Model, T: Copy>(
    set: impl Fn(&mut Instance<M>, u32, T) -> Result<(), Failure>,
) -> impl Fn(&mut Instance<M>, &[u32], &[T]) -> Result<(), Failure> {
    move |inst, vrs, values| {
        for (&r, &v) in vrs.iter().zip(values) {
            set(inst, r, v)?;
        }
        Ok(())
    }
}

pub unsafe fn get_real<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    get_values(c, &masks::GET_REAL, vr, nvr, value, Instance::<M>::get_reals)
}

pub unsafe fn get_integer<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    get_values(c, &masks::GET_INTEGER, vr, nvr, value, Instance::<M>::get_integers)
}

pub unsafe fn get_boolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    get_values(c, &masks::GET_BOOLEAN, vr, nvr, value, Instance::<M>::get_booleans)
}

pub unsafe fn get_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    // The CStr is owned by the instance and stays valid until its next call.
    get_values(c, &masks::GET_STRING, vr, nvr, value, Instance::<M>::get_strings)
}

pub unsafe fn set_real<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    set_values(c, &masks::SET_REAL, vr, nvr, value, Instance::<M>::set_reals)
}

pub unsafe fn set_integer<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    set_values(c, &masks::SET_INTEGER, vr, nvr, value, each_set(Instance::<M>::set_integer))
}

pub unsafe fn set_boolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    set_values(
        c,
        &masks::SET_BOOLEAN,
        vr,
        nvr,
        value,
        each_set(|i: &mut Instance<M>, r, v| i.set_boolean(r, bool_arg(v))),
    )
}

pub unsafe fn set_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    let set = |i: &mut Instance<M>, r, v: fmi2String| {
        // SAFETY: NUL-terminated or NULL (FMI contract); the model copies it.
        let s = unsafe { c_str(v) }.ok_or_else(|| Failure::error("a String value is NULL"))?;
        i.set_string(r, s)
    };
    set_values(c, &masks::SET_STRING, vr, nvr, value, each_set(set))
}

// ---------------------------------------------------------------------------------------
// FMU state

/// Snapshots are `Box<Snapshot<M>>`s owned by their instance; their addresses are kept on it.
pub fn snapshot_of<M: Model>(inst: &Instance<M>, s: fmi2FMUstate) -> Result<&Snapshot<M>, Failure> {
    if s.is_null() || !inst.snapshots.contains(&(s as usize)) {
        return Err(Failure::error("FMUstate is NULL or was not made by this instance"));
    }
    // SAFETY: the address is in this instance's snapshot list, so it is a live Box<Snapshot<M>>.
    Ok(unsafe { &*(s as *const Snapshot<M>) })
}

/// Puts `snap` into the host's FMU state variable `slot`: a new snapshot of `inst` when it is
/// NULL, else over the one it names.
pub fn store<M: Model>(inst: &mut Instance<M>, slot: &mut fmi2FMUstate, snap: Snapshot<M>) -> Result<(), Failure> {
    if slot.is_null() {
        let p = Box::into_raw(Box::new(snap));
        inst.snapshots.push(p as usize);
        *slot = p as fmi2FMUstate;
    } else {
        snapshot_of(inst, *slot)?;
        // SAFETY: checked just above: a live Box<Snapshot<M>> of this instance.
        unsafe { *(*slot as *mut Snapshot<M>) = snap };
    }
    Ok(())
}

// The bodies of the FMU-state functions, on the safe instance, for both versions' exports
// (`owner` is whom serialized bytes belong to: the GUID of FMI 2.0, the token of FMI 3.0).

/// fmi2GetFMUstate / fmi3GetFMUState.
///
/// # Safety
/// `state` is NULL or points to the host's FMU state variable.
pub unsafe fn get_state<M: Model>(inst: &mut Instance<M>, state: *mut fmi2FMUstate) -> Outcome {
    if state.is_null() {
        return Err(Failure::error("FMUstate pointer is NULL"));
    }
    let snap = inst.snapshot();
    // SAFETY: non-NULL pointer to the host's FMU state variable.
    store(inst, unsafe { &mut *state }, snap)?;
    ok()
}

/// fmi2SetFMUstate / fmi3SetFMUState.
pub fn set_state<M: Model>(inst: &mut Instance<M>, state: fmi2FMUstate) -> Outcome {
    let snap = snapshot_of(inst, state)?.clone();
    inst.restore(&snap);
    ok()
}

/// fmi2FreeFMUstate / fmi3FreeFMUState.
///
/// # Safety
/// `state` is NULL or points to the host's FMU state variable.
pub unsafe fn free_state<M: Model>(inst: &mut Instance<M>, state: *mut fmi2FMUstate) -> Outcome {
    if state.is_null() {
        return ok(); // "If a null pointer is provided, the call is ignored." (FMI 2.0 §2.1.8)
    }
    // SAFETY: non-NULL pointer to the host's FMU state variable.
    let slot = unsafe { &mut *state };
    if slot.is_null() {
        return ok();
    }
    snapshot_of(inst, *slot)?;
    inst.snapshots.retain(|&p| p != *slot as usize);
    // SAFETY: a live Box<Snapshot<M>> of this instance (checked), now unlisted: dropped once.
    drop(unsafe { Box::from_raw(*slot as *mut Snapshot<M>) });
    *slot = std::ptr::null_mut();
    ok()
}

/// fmi2SerializedFMUstateSize / fmi3SerializedFMUStateSize.
///
/// # Safety
/// `size` is NULL or points to the host's size_t.
pub unsafe fn state_size<M: Model>(inst: &Instance<M>, state: fmi2FMUstate, size: *mut usize, owner: Owner) -> Outcome {
    if size.is_null() {
        return Err(Failure::error("size is NULL"));
    }
    let n = Instance::serialize_for(snapshot_of(inst, state)?, owner).len();
    // SAFETY: non-NULL pointer to the host's size_t.
    unsafe { *size = n };
    ok()
}

/// fmi2SerializeFMUstate / fmi3SerializeFMUState.
///
/// # Safety
/// `bytes` is NULL or points to `size` writable bytes.
pub unsafe fn serialize_state<M: Model>(
    inst: &Instance<M>,
    state: fmi2FMUstate,
    bytes: *mut u8,
    size: usize,
    owner: Owner,
) -> Outcome {
    let data = Instance::serialize_for(snapshot_of(inst, state)?, owner);
    if size < data.len() {
        return Err(Failure::error(format!(
            "buffer of {size} bytes is too small for the state's {} bytes",
            data.len()
        )));
    }
    // SAFETY: FMI contract: size writable bytes (size ≥ data.len() > 0, so non-empty).
    let out = unsafe { slice_mut(bytes, data.len(), "serializedState") }?;
    out.copy_from_slice(&data);
    ok()
}

/// fmi2DeSerializeFMUstate / fmi3DeserializeFMUState.
///
/// # Safety
/// `bytes` is NULL or points to `size` readable bytes; `state` is NULL or points to the host's
/// FMU state variable.
pub unsafe fn deserialize_state<M: Model>(
    inst: &mut Instance<M>,
    bytes: *const u8,
    size: usize,
    state: *mut fmi2FMUstate,
    owner: Owner,
) -> Outcome {
    if state.is_null() {
        return Err(Failure::error("FMUstate pointer is NULL"));
    }
    // SAFETY: FMI contract: size readable bytes.
    let data = unsafe { slice(bytes, size, "serializedState") }?;
    let snap =
        Instance::<M>::deserialize_for(data, owner).map_err(|e| Failure::error(format!("state rejected: {e}")))?;
    // SAFETY: non-NULL pointer to the host's FMU state variable.
    store(inst, unsafe { &mut *state }, snap)?;
    ok()
}

pub unsafe fn get_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    // SAFETY: the host's pointer, under the FMI contract.
    export::<M>(c, &masks::GET_FMU_STATE, |inst| unsafe { get_state(inst, state) })
}

pub unsafe fn set_fmu_state<M: Model>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    export::<M>(c, &masks::SET_FMU_STATE, |inst| set_state(inst, state))
}

pub unsafe fn free_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    // SAFETY: the host's pointer, under the FMI contract.
    export::<M>(c, &masks::FREE_FMU_STATE, |inst| unsafe { free_state(inst, state) })
}

pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    // SAFETY: the host's pointer, under the FMI contract.
    export::<M>(c, &masks::SERIALIZED_FMU_STATE_SIZE, |inst| unsafe {
        state_size(inst, state, size, Instance::<M>::owner())
    })
}

pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    // SAFETY: the host's pointer, under the FMI contract.
    export::<M>(c, &masks::SERIALIZE_FMU_STATE, |inst| unsafe {
        serialize_state(inst, state, bytes as *mut u8, size, Instance::<M>::owner())
    })
}

pub unsafe fn deserialize_fmu_state<M: Model>(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: the host's pointers, under the FMI contract.
    export::<M>(c, &masks::DESERIALIZE_FMU_STATE, |inst| unsafe {
        deserialize_state(inst, bytes as *const u8, size, state, Instance::<M>::owner())
    })
}

pub unsafe fn get_directional_derivative<M: Model>(c: fmi2Component) -> fmi2Status {
    export::<M>(c, &masks::GET_DIRECTIONAL_DERIVATIVE, |_| {
        Err(Failure::error("directional derivatives are not provided (providesDirectionalDerivative=\"false\")"))
    })
}

// ---------------------------------------------------------------------------------------
// Co-Simulation

pub unsafe fn set_real_input_derivatives<M: Model>(c: fmi2Component) -> fmi2Status {
    export::<M>(c, &masks::SET_REAL_INPUT_DERIVATIVES, |_| {
        Err(Failure::error(format!(
            "input derivatives are not supported (canInterpolateInputs=\"false\"){}",
            M::info().no_input_derivatives
        )))
    })
}

pub unsafe fn get_real_output_derivatives<M: Model>(c: fmi2Component) -> fmi2Status {
    export::<M>(c, &masks::GET_REAL_OUTPUT_DERIVATIVES, |_| {
        Err(Failure::error("output derivatives are not provided (maxOutputDerivativeOrder=\"0\")"))
    })
}

pub unsafe fn do_step<M: Model>(c: fmi2Component, tc: fmi2Real, h: fmi2Real, _no_set_prior: fmi2Boolean) -> fmi2Status {
    export::<M>(c, &masks::DO_STEP, |i| i.do_step(tc, h))
}

pub unsafe fn cancel_step<M: Model>(c: fmi2Component) -> fmi2Status {
    // fmi2DoStep is synchronous, so the instance is never in StepInProgress: the guard refuses.
    export::<M>(c, &masks::CANCEL_STEP, |_| ok())
}

fn not_provided(kind: c_int) -> Outcome {
    Err(Failure::discard(format!("status kind {kind} is not provided by this synchronous FMU")))
}

pub unsafe fn get_status<M: Model>(c: fmi2Component, kind: c_int) -> fmi2Status {
    export::<M>(c, &masks::GET_STATUS, |_| not_provided(kind))
}

pub unsafe fn get_real_status<M: Model>(c: fmi2Component, kind: c_int, value: *mut fmi2Real) -> fmi2Status {
    export::<M>(c, &masks::GET_REAL_STATUS, |inst| {
        if kind != fmi2LastSuccessfulTime {
            return not_provided(kind);
        }
        if value.is_null() {
            return Err(Failure::error("value is NULL"));
        }
        // SAFETY: non-NULL pointer to the host's fmi2Real.
        unsafe { *value = inst.fsm.last_successful_time };
        ok()
    })
}

pub unsafe fn get_integer_status<M: Model>(c: fmi2Component, kind: c_int) -> fmi2Status {
    export::<M>(c, &masks::GET_INTEGER_STATUS, |_| not_provided(kind))
}

pub unsafe fn get_boolean_status<M: Model>(c: fmi2Component, kind: c_int, value: *mut fmi2Boolean) -> fmi2Status {
    export::<M>(c, &masks::GET_BOOLEAN_STATUS, |inst| {
        if kind != fmi2Terminated {
            return not_provided(kind);
        }
        if value.is_null() {
            return Err(Failure::error("value is NULL"));
        }
        // SAFETY: non-NULL pointer to the host's fmi2Boolean.
        unsafe { *value = if inst.fsm.terminate { fmi2True } else { fmi2False } };
        ok()
    })
}

pub unsafe fn get_string_status<M: Model>(c: fmi2Component, kind: c_int) -> fmi2Status {
    export::<M>(c, &masks::GET_STRING_STATUS, |_| not_provided(kind))
}

/// Emits the 34 fmi2 functions as unmangled C symbols for the model type `$model`: invoke it
/// once, in the crate that builds the FMU's shared library, inside a module that allows
/// `unsafe_code`. Each symbol forwards its arguments unchanged to the function of this module
/// of the same name; the exports of one library all serve the same model type.
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        use $crate::types::*;
        type Model = $model;

        #[unsafe(no_mangle)]
        pub extern "C" fn fmi2GetTypesPlatform() -> *const ::std::ffi::c_char {
            $crate::ffi::get_types_platform()
        }
        #[unsafe(no_mangle)]
        pub extern "C" fn fmi2GetVersion() -> *const ::std::ffi::c_char {
            $crate::ffi::get_version()
        }
        // SAFETY (every function below): the host's arguments are passed on unchanged, under
        // the same FMI contract as the function they forward to.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2SetDebugLogging(
            c: fmi2Component,
            on: fmi2Boolean,
            n: usize,
            categories: *const fmi2String,
        ) -> fmi2Status {
            unsafe { $crate::ffi::set_debug_logging::<Model>(c, on, n, categories) }
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2Instantiate(
            instance_name: fmi2String,
            fmu_type: ::std::ffi::c_int,
            guid: fmi2String,
            resource_location: fmi2String,
            functions: *const fmi2CallbackFunctions,
            visible: fmi2Boolean,
            logging_on: fmi2Boolean,
        ) -> fmi2Component {
            unsafe {
                $crate::ffi::instantiate::<Model>(
                    instance_name,
                    fmu_type,
                    guid,
                    resource_location,
                    functions,
                    visible,
                    logging_on,
                )
            }
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
            unsafe { $crate::ffi::free_instance::<Model>(c) }
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2SetupExperiment(
            c: fmi2Component,
            tolerance_defined: fmi2Boolean,
            tolerance: fmi2Real,
            start: fmi2Real,
            stop_defined: fmi2Boolean,
            stop: fmi2Real,
        ) -> fmi2Status {
            unsafe {
                $crate::ffi::setup_experiment::<Model>(c, tolerance_defined, tolerance, start, stop_defined, stop)
            }
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
            unsafe { $crate::ffi::enter_initialization_mode::<Model>(c) }
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
            unsafe { $crate::ffi::exit_initialization_mode::<Model>(c) }
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
            unsafe { $crate::ffi::terminate::<Model>(c) }
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
            unsafe { $crate::ffi::reset::<Model>(c) }
        }
        $crate::export_fmi2!(@values fmi2GetReal get_real *mut fmi2Real);
        $crate::export_fmi2!(@values fmi2GetInteger get_integer *mut fmi2Integer);
        $crate::export_fmi2!(@values fmi2GetBoolean get_boolean *mut fmi2Boolean);
        $crate::export_fmi2!(@values fmi2GetString get_string *mut fmi2String);
        $crate::export_fmi2!(@values fmi2SetReal set_real *const fmi2Real);
        $crate::export_fmi2!(@values fmi2SetInteger set_integer *const fmi2Integer);
        $crate::export_fmi2!(@values fmi2SetBoolean set_boolean *const fmi2Boolean);
        $crate::export_fmi2!(@values fmi2SetString set_string *const fmi2String);
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
            unsafe { $crate::ffi::get_fmu_state::<Model>(c, state) }
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
            unsafe { $crate::ffi::set_fmu_state::<Model>(c, state) }
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2FreeFMUstate(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
            unsafe { $crate::ffi::free_fmu_state::<Model>(c, state) }
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
            c: fmi2Component,
            state: fmi2FMUstate,
            size: *mut usize,
        ) -> fmi2Status {
            unsafe { $crate::ffi::serialized_fmu_state_size::<Model>(c, state, size) }
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2SerializeFMUstate(
            c: fmi2Component,
            state: fmi2FMUstate,
            bytes: *mut fmi2Byte,
            size: usize,
        ) -> fmi2Status {
            unsafe { $crate::ffi::serialize_fmu_state::<Model>(c, state, bytes, size) }
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
            c: fmi2Component,
            bytes: *const fmi2Byte,
            size: usize,
            state: *mut fmi2FMUstate,
        ) -> fmi2Status {
            unsafe { $crate::ffi::deserialize_fmu_state::<Model>(c, bytes, size, state) }
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
            c: fmi2Component,
            _unknown: *const fmi2ValueReference,
            _n_unknown: usize,
            _known: *const fmi2ValueReference,
            _n_known: usize,
            _dv_known: *const fmi2Real,
            _dv_unknown: *mut fmi2Real,
        ) -> fmi2Status {
            unsafe { $crate::ffi::get_directional_derivative::<Model>(c) }
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
            c: fmi2Component,
            _vr: *const fmi2ValueReference,
            _nvr: usize,
            _order: *const fmi2Integer,
            _value: *const fmi2Real,
        ) -> fmi2Status {
            unsafe { $crate::ffi::set_real_input_derivatives::<Model>(c) }
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
            c: fmi2Component,
            _vr: *const fmi2ValueReference,
            _nvr: usize,
            _order: *const fmi2Integer,
            _value: *mut fmi2Real,
        ) -> fmi2Status {
            unsafe { $crate::ffi::get_real_output_derivatives::<Model>(c) }
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2DoStep(
            c: fmi2Component,
            tc: fmi2Real,
            h: fmi2Real,
            no_set_prior: fmi2Boolean,
        ) -> fmi2Status {
            unsafe { $crate::ffi::do_step::<Model>(c, tc, h, no_set_prior) }
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
            unsafe { $crate::ffi::cancel_step::<Model>(c) }
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2GetStatus(
            c: fmi2Component,
            kind: ::std::ffi::c_int,
            _value: *mut ::std::ffi::c_int,
        ) -> fmi2Status {
            unsafe { $crate::ffi::get_status::<Model>(c, kind) }
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2GetRealStatus(
            c: fmi2Component,
            kind: ::std::ffi::c_int,
            value: *mut fmi2Real,
        ) -> fmi2Status {
            unsafe { $crate::ffi::get_real_status::<Model>(c, kind, value) }
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2GetIntegerStatus(
            c: fmi2Component,
            kind: ::std::ffi::c_int,
            _value: *mut fmi2Integer,
        ) -> fmi2Status {
            unsafe { $crate::ffi::get_integer_status::<Model>(c, kind) }
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2GetBooleanStatus(
            c: fmi2Component,
            kind: ::std::ffi::c_int,
            value: *mut fmi2Boolean,
        ) -> fmi2Status {
            unsafe { $crate::ffi::get_boolean_status::<Model>(c, kind, value) }
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2GetStringStatus(
            c: fmi2Component,
            kind: ::std::ffi::c_int,
            _value: *mut fmi2String,
        ) -> fmi2Status {
            unsafe { $crate::ffi::get_string_status::<Model>(c, kind) }
        }
    };
    (@values $name:ident $f:ident $ptr:ty) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: $ptr,
        ) -> fmi2Status {
            unsafe { $crate::ffi::$f::<Model>(c, vr, nvr, value) }
        }
    };
}
