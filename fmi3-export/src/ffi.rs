//! The fmi3 functions, generic over the [`Model`]: each a guard plus a call into the safe
//! [`Instance`], and [`crate::export_fmi3!`], which emits every function of the FMI 3.0 API
//! once as the C symbols of a model's shared library (those of capabilities the FMU does not
//! have return fmi3Error with a message). All of this layer's pointer handling is here; the
//! array helpers, the status of a finished call (`settle`) and the FMU-state bodies are the
//! shared layer's ([`fmi2_export::ffi`]). No panic crosses this boundary: every function runs
//! inside `catch_unwind`.
//!
//! The process-wide data is `LIVE`, the set of live FMI 3.0 instance handles (its own
//! registry: an FMI 2.0 handle passed to an fmi3 function is refused, and the other way round),
//! and each library's [`Setup`], built once.
//!
//! # Safety
//!
//! Every function is `unsafe` with the preconditions of the FMI 3.0 standard for that
//! function: pointer arguments are NULL or valid for the counts given, strings are
//! NUL-terminated, and one instance is not called from two threads at once. Within those,
//! the handle and every pointer is checked before use.

#![allow(clippy::missing_safety_doc, clippy::too_many_arguments)]

use std::ffi::{CStr, c_char};
use std::panic::{AssertUnwindSafe, catch_unwind};

use fmi2_export::ffi::{self as shared, c_str, slice, slice_mut};
use fmi2_export::instance::Instance as Core;
use fmi2_export::registry::{MAX_LIVE, Registry};
use fmi2_export::status::{Failure, Outcome, ok};
use fmi2_export::types::fmi2Status;
use fmi2_export::{Logger, Model};

use crate::instance::{Instance, Setup};
use crate::masks::{self, Guard};
use crate::types::*;

static LIVE: Registry = Registry::new();

/// Looks `c` up, checks its FMI 3.0 state against `guard`, runs `f` and turns its result into
/// a status.
#[inline]
fn export<M: Model>(c: fmi3Instance, guard: &Guard, f: impl FnOnce(&mut Instance<M>) -> Outcome) -> fmi3Status {
    if !LIVE.contains(c as usize) {
        return fmi3Status::fmi3Error;
    }
    // SAFETY: c is in LIVE, so it came from Box::into_raw in `instantiate_co_simulation` (of
    // this library's one model type) and is not yet freed; FMI forbids concurrent calls on
    // one instance, so this is the only reference.
    let inst = unsafe { &mut *(c as *mut Instance<M>) };
    let state = inst.state();
    if !guard.allowed.contains(state) {
        return shared::illegal(&mut inst.core, guard.name, state.name()).into();
    }
    let result = catch_unwind(AssertUnwindSafe(|| f(inst)));
    shared::settle(&mut inst.core, guard.name, result).into()
}

fn bool_arg(b: fmi3Boolean) -> bool {
    b != fmi3False
}

/// A non-NULL out-argument, or an error naming it.
///
/// # Safety
/// Non-NULL `p` must be valid for writes.
#[inline]
unsafe fn out<'a, T>(p: *mut T, what: &str) -> Result<&'a mut T, Failure> {
    // SAFETY: non-NULL and valid for writes (the FMI contract).
    unsafe { p.as_mut() }.ok_or_else(|| Failure::error(format!("{what} is NULL")))
}

// ---------------------------------------------------------------------------------------
// Common functions

pub fn get_version() -> *const c_char {
    c"3.0".as_ptr()
}

pub unsafe fn set_debug_logging<M: Model>(
    c: fmi3Instance,
    on: fmi3Boolean,
    n: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    export::<M>(c, &masks::SET_DEBUG_LOGGING, |inst| {
        // SAFETY: FMI contract: n category strings.
        let cats = unsafe { slice(categories, n, "categories") }?;
        let mut names = Vec::with_capacity(cats.len());
        for &p in cats {
            // SAFETY: each category is a NUL-terminated string or NULL.
            let name = unsafe { c_str(p) }.ok_or_else(|| Failure::error("a log category is NULL"))?;
            names.push(name.to_str().map_err(|_| Failure::error("a log category is not UTF-8"))?);
        }
        inst.core.log.set_debug(bool_arg(on), &names).map_err(Failure::error)?;
        ok()
    })
}

/// fmi3InstantiateModelExchange and fmi3InstantiateScheduledExecution: NULL, with a message.
pub unsafe fn instantiate_other<M: Model>(
    interface: &str,
    instance_name: fmi3String,
    environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    let _ = catch_unwind(|| {
        // SAFETY: NUL-terminated or NULL (FMI contract).
        let name = unsafe { c_str(instance_name) }.unwrap_or(c"(unnamed)");
        Logger::fmi3(log_message, environment, name, false).log(
            fmi2Status::fmi2Error,
            &format!(
                "fmi3Instantiate{interface}: {} is a Co-Simulation FMU only; use fmi3InstantiateCoSimulation",
                M::info().identifier
            ),
        );
    });
    std::ptr::null_mut()
}

pub unsafe fn instantiate_co_simulation<M: Model>(
    setup: &'static Setup,
    instance_name: fmi3String,
    token: fmi3String,
    event_mode_used: fmi3Boolean,
    n_required_intermediate: usize,
    logging_on: fmi3Boolean,
    environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    catch_unwind(|| {
        // SAFETY: NUL-terminated or NULL (FMI contract).
        let name = unsafe { c_str(instance_name) }.filter(|n| !n.to_bytes().iter().all(u8::is_ascii_whitespace));
        let log = Logger::fmi3(log_message, environment, name.unwrap_or(c"(unnamed)"), bool_arg(logging_on));
        let fail = |msg: String| {
            log.log(fmi2Status::fmi2Error, &format!("fmi3InstantiateCoSimulation: {msg}"));
            std::ptr::null_mut()
        };
        if name.is_none() {
            return fail("instanceName is NULL or blank".into());
        }
        // SAFETY: NUL-terminated or NULL.
        match unsafe { c_str(token) } {
            None => return fail("instantiationToken is NULL".into()),
            Some(t) if t.to_bytes() != setup.token.as_bytes() => {
                return fail(format!(
                    "instantiationToken {} does not match this binary's {}",
                    t.to_string_lossy(),
                    setup.token
                ));
            }
            Some(_) => {}
        }
        if bool_arg(event_mode_used) {
            return fail("eventModeUsed = true, but this FMU has no event mode (hasEventMode=\"false\")".into());
        }
        if n_required_intermediate > 0 {
            return fail(format!(
                "{n_required_intermediate} requiredIntermediateVariables, but this FMU provides no intermediate update"
            ));
        }
        let inst = Box::new(Instance::new(Core::<M>::new(log), setup));
        inst.core.log.event("instantiated");
        let p = Box::into_raw(inst);
        if !LIVE.insert(p as usize) {
            // SAFETY: p came from Box::into_raw just above and was never shared.
            let inst = unsafe { Box::from_raw(p) };
            inst.core.log.log(
                fmi2Status::fmi2Error,
                &format!("fmi3InstantiateCoSimulation: {MAX_LIVE} instances are live, the most one process may have"),
            );
            return std::ptr::null_mut();
        }
        p as fmi3Instance
    })
    .unwrap_or(std::ptr::null_mut())
}

pub unsafe fn free_instance<M: Model>(c: fmi3Instance) {
    let _ = catch_unwind(|| {
        if !LIVE.remove(c as usize) {
            return;
        }
        // SAFETY: c was in LIVE (now removed), so it came from Box::into_raw and is freed once.
        let inst = unsafe { Box::from_raw(c as *mut Instance<M>) };
        shared::drop_snapshots(inst.core);
    });
}

pub unsafe fn enter_initialization_mode<M: Model>(
    c: fmi3Instance,
    _tolerance_defined: fmi3Boolean,
    _tolerance: fmi3Float64,
    start: fmi3Float64,
    stop_defined: fmi3Boolean,
    stop: fmi3Float64,
) -> fmi3Status {
    export::<M>(c, &masks::ENTER_INITIALIZATION_MODE, |i| {
        i.enter_initialization_mode(start, bool_arg(stop_defined).then_some(stop))
    })
}

pub unsafe fn exit_initialization_mode<M: Model>(c: fmi3Instance) -> fmi3Status {
    export::<M>(c, &masks::EXIT_INITIALIZATION_MODE, |i| i.core.exit_initialization_mode())
}

pub unsafe fn terminate<M: Model>(c: fmi3Instance) -> fmi3Status {
    export::<M>(c, &masks::TERMINATE, |i| i.core.terminate())
}

pub unsafe fn reset<M: Model>(c: fmi3Instance) -> fmi3Status {
    export::<M>(c, &masks::RESET, |i| i.core.reset())
}

/// A function of a capability this FMU does not have: fmi3Error, and `why` in the log.
pub unsafe fn unsupported<M: Model>(c: fmi3Instance, name: &'static str, why: &str) -> fmi3Status {
    export::<M>(c, &masks::unsupported(name), |_| Err(Failure::error(format!("not supported: {why}"))))
}

// ---------------------------------------------------------------------------------------
// Get and set: `nValues` values for `nValueReferences` value references, an array taking as
// many values as it has elements; with nValueReferences = 0 the arrays may be NULL.

#[inline]
fn get_values<M: Model, T>(
    c: fmi3Instance,
    guard: &Guard,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *mut T,
    n_values: usize,
    get: impl FnOnce(&mut Instance<M>, &[u32], &mut [T]) -> Result<(), Failure>,
) -> fmi3Status {
    export::<M>(c, guard, |inst| {
        // SAFETY: FMI contract: nvr value references and n_values writable values.
        let (vrs, out) = unsafe { (slice(vr, nvr, "valueReferences[]")?, slice_mut(value, n_values, "values[]")?) };
        get(inst, vrs, out)?;
        ok()
    })
}

#[inline]
fn set_values<M: Model, T: Copy>(
    c: fmi3Instance,
    guard: &Guard,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *const T,
    n_values: usize,
    set: impl FnOnce(&mut Instance<M>, &[u32], &[T]) -> Result<(), Failure>,
) -> fmi3Status {
    export::<M>(c, guard, |inst| {
        // SAFETY: FMI contract: nvr value references and n_values values.
        let (vrs, values) = unsafe { (slice(vr, nvr, "valueReferences[]")?, slice(value, n_values, "values[]")?) };
        set(inst, vrs, values)?;
        ok()
    })
}

pub unsafe fn get_float64<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *mut fmi3Float64,
    n: usize,
) -> fmi3Status {
    get_values(c, &masks::GET_FLOAT64, vr, nvr, value, n, Instance::<M>::get_float64)
}

pub unsafe fn get_int32<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *mut fmi3Int32,
    n: usize,
) -> fmi3Status {
    get_values(c, &masks::GET_INT32, vr, nvr, value, n, Instance::<M>::get_int32)
}

pub unsafe fn get_boolean<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *mut fmi3Boolean,
    n: usize,
) -> fmi3Status {
    get_values(c, &masks::GET_BOOLEAN, vr, nvr, value, n, Instance::<M>::get_boolean)
}

pub unsafe fn get_string<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *mut fmi3String,
    n: usize,
) -> fmi3Status {
    // The CStr is owned by the instance and stays valid until its next call.
    get_values(c, &masks::GET_STRING, vr, nvr, value, n, Instance::<M>::get_string)
}

pub unsafe fn set_float64<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *const fmi3Float64,
    n: usize,
) -> fmi3Status {
    set_values(c, &masks::SET_FLOAT64, vr, nvr, value, n, Instance::<M>::set_float64)
}

pub unsafe fn set_int32<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *const fmi3Int32,
    n: usize,
) -> fmi3Status {
    set_values(c, &masks::SET_INT32, vr, nvr, value, n, Instance::<M>::set_int32)
}

pub unsafe fn set_boolean<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *const fmi3Boolean,
    n: usize,
) -> fmi3Status {
    set_values(c, &masks::SET_BOOLEAN, vr, nvr, value, n, Instance::<M>::set_boolean)
}

pub unsafe fn set_string<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *const fmi3String,
    n: usize,
) -> fmi3Status {
    set_values(c, &masks::SET_STRING, vr, nvr, value, n, |inst: &mut Instance<M>, vrs, values| {
        // One string at a time: a String Set is rare and short, never on the step path.
        let mut strings: Vec<&CStr> = Vec::with_capacity(values.len());
        for &p in values {
            // SAFETY: NUL-terminated or NULL (FMI contract); the model copies it.
            strings.push(unsafe { c_str(p) }.ok_or_else(|| Failure::error("a String value is NULL"))?);
        }
        inst.set_string(vrs, &strings)
    })
}

/// Get of a type the model has no variables of (`ty`, e.g. "Float32"): with
/// nValueReferences = 0 OK, else fmi3Error naming the value reference.
pub unsafe fn get_other<M: Model>(
    c: fmi3Instance,
    name: &'static str,
    ty: &'static str,
    vr: *const fmi3ValueReference,
    nvr: usize,
) -> fmi3Status {
    export::<M>(c, &masks::get_other(name), |inst| {
        // SAFETY: FMI contract: nvr value references.
        inst.no_such_type(unsafe { slice(vr, nvr, "valueReferences[]") }?, ty)?;
        ok()
    })
}

/// Set of a type the model has no variables of.
pub unsafe fn set_other<M: Model>(
    c: fmi3Instance,
    name: &'static str,
    ty: &'static str,
    vr: *const fmi3ValueReference,
    nvr: usize,
) -> fmi3Status {
    export::<M>(c, &masks::set_other(name), |inst| {
        // SAFETY: FMI contract: nvr value references.
        inst.no_such_type(unsafe { slice(vr, nvr, "valueReferences[]") }?, ty)?;
        ok()
    })
}

// ---------------------------------------------------------------------------------------
// FMU state: the shared layer's snapshots and frame, owned by the FMI 3.0 token.

pub unsafe fn get_fmu_state<M: Model>(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    // SAFETY: the host's pointer, under the FMI contract.
    export::<M>(c, &masks::GET_FMU_STATE, |i| unsafe { shared::get_state(&mut i.core, state) })
}

pub unsafe fn set_fmu_state<M: Model>(c: fmi3Instance, state: fmi3FMUState) -> fmi3Status {
    export::<M>(c, &masks::SET_FMU_STATE, |i| shared::set_state(&mut i.core, state))
}

pub unsafe fn free_fmu_state<M: Model>(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    // SAFETY: the host's pointer, under the FMI contract.
    export::<M>(c, &masks::FREE_FMU_STATE, |i| unsafe { shared::free_state(&mut i.core, state) })
}

pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: fmi3Instance,
    state: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    // SAFETY: the host's pointer, under the FMI contract.
    export::<M>(c, &masks::SERIALIZED_FMU_STATE_SIZE, |i| unsafe {
        shared::state_size(&i.core, state, size, i.owner())
    })
}

pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi3Instance,
    state: fmi3FMUState,
    bytes: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    // SAFETY: the host's pointer, under the FMI contract.
    export::<M>(c, &masks::SERIALIZE_FMU_STATE, |i| unsafe {
        shared::serialize_state(&i.core, state, bytes, size, i.owner())
    })
}

pub unsafe fn deserialize_fmu_state<M: Model>(
    c: fmi3Instance,
    bytes: *const fmi3Byte,
    size: usize,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    // SAFETY: the host's pointers, under the FMI contract.
    export::<M>(c, &masks::DESERIALIZE_FMU_STATE, |i| {
        let owner = i.owner();
        unsafe { shared::deserialize_state(&mut i.core, bytes, size, state, owner) }
    })
}

// ---------------------------------------------------------------------------------------
// Co-Simulation

pub unsafe fn do_step<M: Model>(
    c: fmi3Instance,
    tc: fmi3Float64,
    h: fmi3Float64,
    _no_set_prior: fmi3Boolean,
    event_handling_needed: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut fmi3Float64,
) -> fmi3Status {
    export::<M>(c, &masks::DO_STEP, |inst| {
        // SAFETY: FMI contract: each out-argument is NULL or valid for writes.
        let (event, terminate, early, last) = unsafe {
            (
                out(event_handling_needed, "eventHandlingNeeded")?,
                out(terminate_simulation, "terminateSimulation")?,
                out(early_return, "earlyReturn")?,
                out(last_successful_time, "lastSuccessfulTime")?,
            )
        };
        let (outcome, stop, reached) = inst.do_step(tc, h);
        (*event, *early) = (fmi3False, fmi3False);
        *terminate = if stop { fmi3True } else { fmi3False };
        *last = reached;
        outcome
    })
}

/// Emits every function of the FMI 3.0 API as an unmangled C symbol for the model type
/// `$model`, whose model description has the instantiation token `$token` (a `&'static str`,
/// e.g. `env!(…)` of a `build.rs` calling `fmi2_export::build_attribute`): invoke it once, in
/// the crate that builds the FMU's shared library, inside a module that allows `unsafe_code`.
/// Each symbol forwards to the function of [`crate::ffi`] of the same name (functions of a
/// capability the FMU lacks to `unsupported`).
#[macro_export]
macro_rules! export_fmi3 {
    ($model:ty, $token:expr) => {
        use $crate::types::*;
        type Model = $model;
        use ::std::ffi::c_char;

        static SETUP: ::std::sync::LazyLock<$crate::instance::Setup> =
            ::std::sync::LazyLock::new(|| $crate::instance::Setup::new::<Model>($token));

        #[unsafe(no_mangle)]
        pub extern "C" fn fmi3GetVersion() -> *const c_char {
            $crate::ffi::get_version()
        }
        // SAFETY (every function below): the host's arguments are passed on unchanged, under
        // the same FMI contract as the function they forward to.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi3SetDebugLogging(
            c: fmi3Instance,
            on: fmi3Boolean,
            n: usize,
            categories: *const fmi3String,
        ) -> fmi3Status {
            unsafe { $crate::ffi::set_debug_logging::<Model>(c, on, n, categories) }
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi3InstantiateModelExchange(
            name: fmi3String,
            _token: fmi3String,
            _resource_path: fmi3String,
            _visible: fmi3Boolean,
            _logging_on: fmi3Boolean,
            env: fmi3InstanceEnvironment,
            log_message: fmi3LogMessageCallback,
        ) -> fmi3Instance {
            unsafe { $crate::ffi::instantiate_other::<Model>("ModelExchange", name, env, log_message) }
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
            name: fmi3String,
            token: fmi3String,
            _resource_path: fmi3String,
            _visible: fmi3Boolean,
            logging_on: fmi3Boolean,
            event_mode_used: fmi3Boolean,
            _early_return_allowed: fmi3Boolean,
            _required_intermediate: *const fmi3ValueReference,
            n_required_intermediate: usize,
            env: fmi3InstanceEnvironment,
            log_message: fmi3LogMessageCallback,
            _intermediate_update: fmi3IntermediateUpdateCallback,
        ) -> fmi3Instance {
            unsafe {
                $crate::ffi::instantiate_co_simulation::<Model>(
                    &SETUP,
                    name,
                    token,
                    event_mode_used,
                    n_required_intermediate,
                    logging_on,
                    env,
                    log_message,
                )
            }
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
            name: fmi3String,
            _token: fmi3String,
            _resource_path: fmi3String,
            _visible: fmi3Boolean,
            _logging_on: fmi3Boolean,
            env: fmi3InstanceEnvironment,
            log_message: fmi3LogMessageCallback,
            _clock_update: fmi3ClockUpdateCallback,
            _lock: fmi3LockPreemptionCallback,
            _unlock: fmi3UnlockPreemptionCallback,
        ) -> fmi3Instance {
            unsafe { $crate::ffi::instantiate_other::<Model>("ScheduledExecution", name, env, log_message) }
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi3FreeInstance(c: fmi3Instance) {
            unsafe { $crate::ffi::free_instance::<Model>(c) }
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi3EnterInitializationMode(
            c: fmi3Instance,
            tolerance_defined: fmi3Boolean,
            tolerance: fmi3Float64,
            start: fmi3Float64,
            stop_defined: fmi3Boolean,
            stop: fmi3Float64,
        ) -> fmi3Status {
            unsafe {
                $crate::ffi::enter_initialization_mode::<Model>(
                    c,
                    tolerance_defined,
                    tolerance,
                    start,
                    stop_defined,
                    stop,
                )
            }
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi3ExitInitializationMode(c: fmi3Instance) -> fmi3Status {
            unsafe { $crate::ffi::exit_initialization_mode::<Model>(c) }
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi3Terminate(c: fmi3Instance) -> fmi3Status {
            unsafe { $crate::ffi::terminate::<Model>(c) }
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi3Reset(c: fmi3Instance) -> fmi3Status {
            unsafe { $crate::ffi::reset::<Model>(c) }
        }
        $crate::export_fmi3!(@values fmi3GetFloat64 get_float64 *mut fmi3Float64);
        $crate::export_fmi3!(@values fmi3GetInt32 get_int32 *mut fmi3Int32);
        $crate::export_fmi3!(@values fmi3GetBoolean get_boolean *mut fmi3Boolean);
        $crate::export_fmi3!(@values fmi3GetString get_string *mut fmi3String);
        $crate::export_fmi3!(@values fmi3SetFloat64 set_float64 *const fmi3Float64);
        $crate::export_fmi3!(@values fmi3SetInt32 set_int32 *const fmi3Int32);
        $crate::export_fmi3!(@values fmi3SetBoolean set_boolean *const fmi3Boolean);
        $crate::export_fmi3!(@values fmi3SetString set_string *const fmi3String);
        $crate::export_fmi3!(@other get fmi3GetFloat32 "Float32" *mut fmi3Float32);
        $crate::export_fmi3!(@other get fmi3GetInt8 "Int8" *mut fmi3Int8);
        $crate::export_fmi3!(@other get fmi3GetUInt8 "UInt8" *mut fmi3UInt8);
        $crate::export_fmi3!(@other get fmi3GetInt16 "Int16" *mut fmi3Int16);
        $crate::export_fmi3!(@other get fmi3GetUInt16 "UInt16" *mut fmi3UInt16);
        $crate::export_fmi3!(@other get fmi3GetUInt32 "UInt32" *mut fmi3UInt32);
        $crate::export_fmi3!(@other get fmi3GetInt64 "Int64" *mut fmi3Int64);
        $crate::export_fmi3!(@other get fmi3GetUInt64 "UInt64" *mut fmi3UInt64);
        $crate::export_fmi3!(@other set fmi3SetFloat32 "Float32" *const fmi3Float32);
        $crate::export_fmi3!(@other set fmi3SetInt8 "Int8" *const fmi3Int8);
        $crate::export_fmi3!(@other set fmi3SetUInt8 "UInt8" *const fmi3UInt8);
        $crate::export_fmi3!(@other set fmi3SetInt16 "Int16" *const fmi3Int16);
        $crate::export_fmi3!(@other set fmi3SetUInt16 "UInt16" *const fmi3UInt16);
        $crate::export_fmi3!(@other set fmi3SetUInt32 "UInt32" *const fmi3UInt32);
        $crate::export_fmi3!(@other set fmi3SetInt64 "Int64" *const fmi3Int64);
        $crate::export_fmi3!(@other set fmi3SetUInt64 "UInt64" *const fmi3UInt64);
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi3GetBinary(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            _sizes: *mut usize,
            _values: *mut fmi3Binary,
            _n: usize,
        ) -> fmi3Status {
            unsafe { $crate::ffi::get_other::<Model>(c, "fmi3GetBinary", "Binary", vr, nvr) }
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi3SetBinary(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            _sizes: *const usize,
            _values: *const fmi3Binary,
            _n: usize,
        ) -> fmi3Status {
            unsafe { $crate::ffi::set_other::<Model>(c, "fmi3SetBinary", "Binary", vr, nvr) }
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi3GetClock(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            _values: *mut fmi3Clock,
        ) -> fmi3Status {
            unsafe { $crate::ffi::get_other::<Model>(c, "fmi3GetClock", "Clock", vr, nvr) }
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi3SetClock(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            _values: *const fmi3Clock,
        ) -> fmi3Status {
            unsafe { $crate::ffi::set_other::<Model>(c, "fmi3SetClock", "Clock", vr, nvr) }
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi3GetFMUState(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
            unsafe { $crate::ffi::get_fmu_state::<Model>(c, state) }
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi3SetFMUState(c: fmi3Instance, state: fmi3FMUState) -> fmi3Status {
            unsafe { $crate::ffi::set_fmu_state::<Model>(c, state) }
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi3FreeFMUState(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
            unsafe { $crate::ffi::free_fmu_state::<Model>(c, state) }
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
            c: fmi3Instance,
            state: fmi3FMUState,
            size: *mut usize,
        ) -> fmi3Status {
            unsafe { $crate::ffi::serialized_fmu_state_size::<Model>(c, state, size) }
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi3SerializeFMUState(
            c: fmi3Instance,
            state: fmi3FMUState,
            bytes: *mut fmi3Byte,
            size: usize,
        ) -> fmi3Status {
            unsafe { $crate::ffi::serialize_fmu_state::<Model>(c, state, bytes, size) }
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi3DeserializeFMUState(
            c: fmi3Instance,
            bytes: *const fmi3Byte,
            size: usize,
            state: *mut fmi3FMUState,
        ) -> fmi3Status {
            unsafe { $crate::ffi::deserialize_fmu_state::<Model>(c, bytes, size, state) }
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi3DoStep(
            c: fmi3Instance,
            tc: fmi3Float64,
            h: fmi3Float64,
            no_set_prior: fmi3Boolean,
            event_handling_needed: *mut fmi3Boolean,
            terminate_simulation: *mut fmi3Boolean,
            early_return: *mut fmi3Boolean,
            last_successful_time: *mut fmi3Float64,
        ) -> fmi3Status {
            unsafe {
                $crate::ffi::do_step::<Model>(
                    c,
                    tc,
                    h,
                    no_set_prior,
                    event_handling_needed,
                    terminate_simulation,
                    early_return,
                    last_successful_time,
                )
            }
        }
        // Capabilities this FMU does not have: each returns fmi3Error and logs why.
        $crate::export_fmi3!(@unsupported fmi3EnterEventMode "event mode (hasEventMode=\"false\")";);
        $crate::export_fmi3!(@unsupported fmi3EnterStepMode "event mode (hasEventMode=\"false\"): after fmi3ExitInitializationMode the FMU is in Step Mode";);
        $crate::export_fmi3!(@unsupported fmi3EnterConfigurationMode "the FMU has no structural parameters";);
        $crate::export_fmi3!(@unsupported fmi3ExitConfigurationMode "the FMU has no structural parameters";);
        $crate::export_fmi3!(@unsupported fmi3EvaluateDiscreteStates "event mode (providesEvaluateDiscreteStates=\"false\")";);
        $crate::export_fmi3!(@unsupported fmi3UpdateDiscreteStates "event mode (hasEventMode=\"false\")";
            _a: *mut fmi3Boolean, _b: *mut fmi3Boolean, _cc: *mut fmi3Boolean, _d: *mut fmi3Boolean,
            _e: *mut fmi3Boolean, _f: *mut fmi3Float64);
        $crate::export_fmi3!(@unsupported fmi3GetNumberOfVariableDependencies "per-element dependencies (providesPerElementDependencies=\"false\"); see ModelStructure";
            _vr: fmi3ValueReference, _n: *mut usize);
        $crate::export_fmi3!(@unsupported fmi3GetVariableDependencies "per-element dependencies (providesPerElementDependencies=\"false\"); see ModelStructure";
            _vr: fmi3ValueReference, _ed: *mut usize, _ind: *mut fmi3ValueReference, _ei: *mut usize,
            _kinds: *mut fmi3DependencyKind, _n: usize);
        $crate::export_fmi3!(@unsupported fmi3GetDirectionalDerivative "directional derivatives (providesDirectionalDerivatives=\"false\")";
            _u: *const fmi3ValueReference, _nu: usize, _k: *const fmi3ValueReference, _nk: usize,
            _seed: *const fmi3Float64, _ns: usize, _sens: *mut fmi3Float64, _nsens: usize);
        $crate::export_fmi3!(@unsupported fmi3GetAdjointDerivative "adjoint derivatives (providesAdjointDerivatives=\"false\")";
            _u: *const fmi3ValueReference, _nu: usize, _k: *const fmi3ValueReference, _nk: usize,
            _seed: *const fmi3Float64, _ns: usize, _sens: *mut fmi3Float64, _nsens: usize);
        $crate::export_fmi3!(@unsupported fmi3GetOutputDerivatives "output derivatives (maxOutputDerivativeOrder=\"0\")";
            _vr: *const fmi3ValueReference, _nvr: usize, _orders: *const fmi3Int32, _v: *mut fmi3Float64, _n: usize);
        $crate::export_fmi3!(@unsupported fmi3GetIntervalDecimal "clocks (the FMU has none)";
            _vr: *const fmi3ValueReference, _nvr: usize, _i: *mut fmi3Float64, _q: *mut fmi3IntervalQualifier);
        $crate::export_fmi3!(@unsupported fmi3GetIntervalFraction "clocks (the FMU has none)";
            _vr: *const fmi3ValueReference, _nvr: usize, _counters: *mut fmi3UInt64, _r: *mut fmi3UInt64, _q: *mut fmi3IntervalQualifier);
        $crate::export_fmi3!(@unsupported fmi3GetShiftDecimal "clocks (the FMU has none)";
            _vr: *const fmi3ValueReference, _nvr: usize, _s: *mut fmi3Float64);
        $crate::export_fmi3!(@unsupported fmi3GetShiftFraction "clocks (the FMU has none)";
            _vr: *const fmi3ValueReference, _nvr: usize, _counters: *mut fmi3UInt64, _r: *mut fmi3UInt64);
        $crate::export_fmi3!(@unsupported fmi3SetIntervalDecimal "clocks (the FMU has none)";
            _vr: *const fmi3ValueReference, _nvr: usize, _i: *const fmi3Float64);
        $crate::export_fmi3!(@unsupported fmi3SetIntervalFraction "clocks (the FMU has none)";
            _vr: *const fmi3ValueReference, _nvr: usize, _counters: *const fmi3UInt64, _r: *const fmi3UInt64);
        $crate::export_fmi3!(@unsupported fmi3SetShiftDecimal "clocks (the FMU has none)";
            _vr: *const fmi3ValueReference, _nvr: usize, _s: *const fmi3Float64);
        $crate::export_fmi3!(@unsupported fmi3SetShiftFraction "clocks (the FMU has none)";
            _vr: *const fmi3ValueReference, _nvr: usize, _counters: *const fmi3UInt64, _r: *const fmi3UInt64);
        $crate::export_fmi3!(@unsupported fmi3EnterContinuousTimeMode "Model Exchange (a Co-Simulation FMU)";);
        $crate::export_fmi3!(@unsupported fmi3CompletedIntegratorStep "Model Exchange (a Co-Simulation FMU)";
            _no_set_prior: fmi3Boolean, _enter_event_mode: *mut fmi3Boolean, _terminate: *mut fmi3Boolean);
        $crate::export_fmi3!(@unsupported fmi3SetTime "Model Exchange (a Co-Simulation FMU)"; _t: fmi3Float64);
        $crate::export_fmi3!(@unsupported fmi3SetContinuousStates "Model Exchange (a Co-Simulation FMU)";
            _x: *const fmi3Float64, _n: usize);
        $crate::export_fmi3!(@unsupported fmi3GetContinuousStateDerivatives "Model Exchange (a Co-Simulation FMU)";
            _x: *mut fmi3Float64, _n: usize);
        $crate::export_fmi3!(@unsupported fmi3GetEventIndicators "Model Exchange (a Co-Simulation FMU)";
            _x: *mut fmi3Float64, _n: usize);
        $crate::export_fmi3!(@unsupported fmi3GetContinuousStates "Model Exchange (a Co-Simulation FMU)";
            _x: *mut fmi3Float64, _n: usize);
        $crate::export_fmi3!(@unsupported fmi3GetNominalsOfContinuousStates "Model Exchange (a Co-Simulation FMU)";
            _x: *mut fmi3Float64, _n: usize);
        $crate::export_fmi3!(@unsupported fmi3GetNumberOfEventIndicators "Model Exchange (a Co-Simulation FMU)";
            _n: *mut usize);
        $crate::export_fmi3!(@unsupported fmi3GetNumberOfContinuousStates "Model Exchange (a Co-Simulation FMU)";
            _n: *mut usize);
        $crate::export_fmi3!(@unsupported fmi3ActivateModelPartition "Scheduled Execution (a Co-Simulation FMU)";
            _clock: fmi3ValueReference, _t: fmi3Float64);
    };
    (@values $name:ident $f:ident $ptr:ty) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: $ptr,
            n: usize,
        ) -> fmi3Status {
            unsafe { $crate::ffi::$f::<Model>(c, vr, nvr, values, n) }
        }
    };
    (@other get $name:ident $ty:literal $ptr:ty) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            _values: $ptr,
            _n: usize,
        ) -> fmi3Status {
            unsafe { $crate::ffi::get_other::<Model>(c, stringify!($name), $ty, vr, nvr) }
        }
    };
    (@other set $name:ident $ty:literal $ptr:ty) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            _values: $ptr,
            _n: usize,
        ) -> fmi3Status {
            unsafe { $crate::ffi::set_other::<Model>(c, stringify!($name), $ty, vr, nvr) }
        }
    };
    (@unsupported $name:ident $why:literal; $($arg:ident: $ty:ty),* $(,)?) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(c: fmi3Instance $(, $arg: $ty)*) -> fmi3Status {
            unsafe { $crate::ffi::unsupported::<Model>(c, stringify!($name), $why) }
        }
    };
}
