//! An FMI 3.0 Co-Simulation host in process, for the tests and the packager of an FMU built
//! on `fmi3_export`; the counterpart of `fmi2-host`, whose [`Library`] (dlopen) it uses. It
//! knows nothing about any one model.
//!
//! - [`Api`]: the fmi3 functions a Co-Simulation host calls, as typed pointers, from a shared
//!   library ([`Api::load`]) or from Rust functions of the same names ([`in_process!`]);
//!   [`FUNCTIONS`] names every function of the standard, for a check that all are exported;
//! - [`Log`]: the sink of the logger callback, passed as instanceEnvironment: every message,
//!   and the breaches of the logger contract (NULL category or message);
//! - [`Instance`]: an instance with its `Api` and `Log`, array Get/Set, FMU state helpers,
//!   fmi3DoStep with its out-arguments; freed on drop;
//! - [`conformance`]: the FMI 3.0 conformance suite, generic over the model
//!   ([`conformance_tests!`]);
//! - [`calls`]: a host that makes arbitrary fmi3 call sequences and checks the FMI invariants
//!   after every call (the fuzz target `call_sequence_fmi3`).

pub mod calls;
pub mod conformance;

use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::sync::Mutex;

pub use fmi2_host::Library;
use fmi3_export::types::*;

/// Every function of the FMI 3.0 API (fmi3Functions.h), which an FMU must export.
pub const FUNCTIONS: [&str; 75] = [
    "fmi3GetVersion",
    "fmi3SetDebugLogging",
    "fmi3InstantiateModelExchange",
    "fmi3InstantiateCoSimulation",
    "fmi3InstantiateScheduledExecution",
    "fmi3FreeInstance",
    "fmi3EnterInitializationMode",
    "fmi3ExitInitializationMode",
    "fmi3EnterEventMode",
    "fmi3Terminate",
    "fmi3Reset",
    "fmi3GetFloat32",
    "fmi3GetFloat64",
    "fmi3GetInt8",
    "fmi3GetUInt8",
    "fmi3GetInt16",
    "fmi3GetUInt16",
    "fmi3GetInt32",
    "fmi3GetUInt32",
    "fmi3GetInt64",
    "fmi3GetUInt64",
    "fmi3GetBoolean",
    "fmi3GetString",
    "fmi3GetBinary",
    "fmi3GetClock",
    "fmi3SetFloat32",
    "fmi3SetFloat64",
    "fmi3SetInt8",
    "fmi3SetUInt8",
    "fmi3SetInt16",
    "fmi3SetUInt16",
    "fmi3SetInt32",
    "fmi3SetUInt32",
    "fmi3SetInt64",
    "fmi3SetUInt64",
    "fmi3SetBoolean",
    "fmi3SetString",
    "fmi3SetBinary",
    "fmi3SetClock",
    "fmi3GetNumberOfVariableDependencies",
    "fmi3GetVariableDependencies",
    "fmi3GetFMUState",
    "fmi3SetFMUState",
    "fmi3FreeFMUState",
    "fmi3SerializedFMUStateSize",
    "fmi3SerializeFMUState",
    "fmi3DeserializeFMUState",
    "fmi3GetDirectionalDerivative",
    "fmi3GetAdjointDerivative",
    "fmi3EnterConfigurationMode",
    "fmi3ExitConfigurationMode",
    "fmi3GetIntervalDecimal",
    "fmi3GetIntervalFraction",
    "fmi3GetShiftDecimal",
    "fmi3GetShiftFraction",
    "fmi3SetIntervalDecimal",
    "fmi3SetIntervalFraction",
    "fmi3SetShiftDecimal",
    "fmi3SetShiftFraction",
    "fmi3EvaluateDiscreteStates",
    "fmi3UpdateDiscreteStates",
    "fmi3EnterContinuousTimeMode",
    "fmi3CompletedIntegratorStep",
    "fmi3SetTime",
    "fmi3SetContinuousStates",
    "fmi3GetContinuousStateDerivatives",
    "fmi3GetEventIndicators",
    "fmi3GetContinuousStates",
    "fmi3GetNominalsOfContinuousStates",
    "fmi3GetNumberOfEventIndicators",
    "fmi3GetNumberOfContinuousStates",
    "fmi3EnterStepMode",
    "fmi3GetOutputDerivatives",
    "fmi3DoStep",
    "fmi3ActivateModelPartition",
];

type Vr = *const fmi3ValueReference;

macro_rules! api {
    ($($name:ident: $ty:ty,)*) => {
        /// The fmi3 functions a Co-Simulation host calls (fmi3FunctionTypes.h), each field named
        /// as its C symbol.
        #[allow(non_snake_case)]
        #[derive(Clone, Copy)]
        pub struct Api {
            $(pub $name: $ty,)*
        }

        impl Api {
            /// Every symbol of `lib`, by its name.
            ///
            /// # Safety
            /// Each `fmi3*` symbol of the library must have the signature FMI 3.0 gives it.
            /// The pointers are valid only while `lib` is open.
            pub unsafe fn load(lib: &Library) -> Result<Api, String> {
                // SAFETY: the caller's promise: the symbols have these types.
                unsafe { Ok(Api { $($name: lib.symbol(stringify!($name))?,)* }) }
            }
        }

    };
}

api! {
    fmi3GetVersion: unsafe extern "C" fn() -> *const c_char,
    fmi3SetDebugLogging: unsafe extern "C" fn(fmi3Instance, fmi3Boolean, usize, *const fmi3String) -> fmi3Status,
    fmi3InstantiateCoSimulation: unsafe extern "C" fn(
        fmi3String, fmi3String, fmi3String, fmi3Boolean, fmi3Boolean, fmi3Boolean, fmi3Boolean,
        *const fmi3ValueReference, usize, fmi3InstanceEnvironment, fmi3LogMessageCallback,
        fmi3IntermediateUpdateCallback,
    ) -> fmi3Instance,
    fmi3InstantiateModelExchange: unsafe extern "C" fn(
        fmi3String, fmi3String, fmi3String, fmi3Boolean, fmi3Boolean, fmi3InstanceEnvironment,
        fmi3LogMessageCallback,
    ) -> fmi3Instance,
    fmi3FreeInstance: unsafe extern "C" fn(fmi3Instance),
    fmi3EnterInitializationMode:
        unsafe extern "C" fn(fmi3Instance, fmi3Boolean, fmi3Float64, fmi3Float64, fmi3Boolean, fmi3Float64) -> fmi3Status,
    fmi3ExitInitializationMode: unsafe extern "C" fn(fmi3Instance) -> fmi3Status,
    fmi3EnterEventMode: unsafe extern "C" fn(fmi3Instance) -> fmi3Status,
    fmi3EnterConfigurationMode: unsafe extern "C" fn(fmi3Instance) -> fmi3Status,
    fmi3EnterStepMode: unsafe extern "C" fn(fmi3Instance) -> fmi3Status,
    fmi3Terminate: unsafe extern "C" fn(fmi3Instance) -> fmi3Status,
    fmi3Reset: unsafe extern "C" fn(fmi3Instance) -> fmi3Status,
    fmi3GetFloat64: unsafe extern "C" fn(fmi3Instance, Vr, usize, *mut fmi3Float64, usize) -> fmi3Status,
    fmi3GetFloat32: unsafe extern "C" fn(fmi3Instance, Vr, usize, *mut fmi3Float32, usize) -> fmi3Status,
    fmi3GetInt32: unsafe extern "C" fn(fmi3Instance, Vr, usize, *mut fmi3Int32, usize) -> fmi3Status,
    fmi3GetBoolean: unsafe extern "C" fn(fmi3Instance, Vr, usize, *mut fmi3Boolean, usize) -> fmi3Status,
    fmi3GetString: unsafe extern "C" fn(fmi3Instance, Vr, usize, *mut fmi3String, usize) -> fmi3Status,
    fmi3SetFloat64: unsafe extern "C" fn(fmi3Instance, Vr, usize, *const fmi3Float64, usize) -> fmi3Status,
    fmi3SetInt32: unsafe extern "C" fn(fmi3Instance, Vr, usize, *const fmi3Int32, usize) -> fmi3Status,
    fmi3SetBoolean: unsafe extern "C" fn(fmi3Instance, Vr, usize, *const fmi3Boolean, usize) -> fmi3Status,
    fmi3SetString: unsafe extern "C" fn(fmi3Instance, Vr, usize, *const fmi3String, usize) -> fmi3Status,
    fmi3GetFMUState: unsafe extern "C" fn(fmi3Instance, *mut fmi3FMUState) -> fmi3Status,
    fmi3SetFMUState: unsafe extern "C" fn(fmi3Instance, fmi3FMUState) -> fmi3Status,
    fmi3FreeFMUState: unsafe extern "C" fn(fmi3Instance, *mut fmi3FMUState) -> fmi3Status,
    fmi3SerializedFMUStateSize: unsafe extern "C" fn(fmi3Instance, fmi3FMUState, *mut usize) -> fmi3Status,
    fmi3SerializeFMUState: unsafe extern "C" fn(fmi3Instance, fmi3FMUState, *mut fmi3Byte, usize) -> fmi3Status,
    fmi3DeserializeFMUState: unsafe extern "C" fn(fmi3Instance, *const fmi3Byte, usize, *mut fmi3FMUState) -> fmi3Status,
    fmi3DoStep: unsafe extern "C" fn(
        fmi3Instance, fmi3Float64, fmi3Float64, fmi3Boolean, *mut fmi3Boolean, *mut fmi3Boolean,
        *mut fmi3Boolean, *mut fmi3Float64,
    ) -> fmi3Status,
    fmi3GetDirectionalDerivative: unsafe extern "C" fn(
        fmi3Instance, Vr, usize, Vr, usize, *const fmi3Float64, usize, *mut fmi3Float64, usize,
    ) -> fmi3Status,
    fmi3GetOutputDerivatives:
        unsafe extern "C" fn(fmi3Instance, Vr, usize, *const fmi3Int32, *mut fmi3Float64, usize) -> fmi3Status,
}

/// An [`Api`] of the Rust functions `fmi3GetVersion`, … of a module (such as the one
/// `fmi3_export::export_fmi3!` fills), for a host in the same process:
///
/// ```ignore
/// static API: fmi3_host::Api = fmi3_host::in_process!(cablecut_fmi3::ffi);
/// ```
#[macro_export]
macro_rules! in_process {
    ($($module:ident)::+) => {
        $crate::in_process!(@names $($module)::+;
            fmi3GetVersion fmi3SetDebugLogging fmi3InstantiateCoSimulation fmi3InstantiateModelExchange
            fmi3FreeInstance fmi3EnterInitializationMode fmi3ExitInitializationMode fmi3EnterEventMode
            fmi3EnterConfigurationMode fmi3EnterStepMode fmi3Terminate fmi3Reset fmi3GetFloat64 fmi3GetFloat32 fmi3GetInt32
            fmi3GetBoolean fmi3GetString fmi3SetFloat64 fmi3SetInt32 fmi3SetBoolean fmi3SetString
            fmi3GetFMUState fmi3SetFMUState fmi3FreeFMUState fmi3SerializedFMUStateSize
            fmi3SerializeFMUState fmi3DeserializeFMUState fmi3DoStep fmi3GetDirectionalDerivative
            fmi3GetOutputDerivatives
        )
    };
    (@names $($module:ident)::+; $($name:ident)*) => {{
        use $($module)::+ as exports;
        $crate::Api { $($name: exports::$name,)* }
    }};
}

/// One logged message: (status, category, text).
pub type Message = (c_int, String, String);

/// What the logger saw for the instances it was given to as instanceEnvironment.
#[derive(Default)]
pub struct Log {
    messages: Mutex<Vec<Message>>,
    problems: Mutex<Vec<String>>,
}

/// The host's fmi3LogMessageCallback: records the message, and any breach of the contract
/// (a NULL environment, category or message) instead of panicking in the callback.
unsafe extern "C" fn log_message(env: *mut c_void, status: c_int, category: *const c_char, message: *const c_char) {
    let text = |p: *const c_char| {
        // SAFETY: non-NULL, NUL-terminated (the FMI contract, checked for NULL).
        (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
    };
    if env.is_null() {
        return;
    }
    // SAFETY: the host passes a `&Log` that outlives its instances.
    let log = unsafe { &*(env as *const Log) };
    let (category, message) = (text(category), text(message));
    if category.as_deref().is_none_or(str::is_empty) || message.is_none() || !(0..=4).contains(&status) {
        lock(&log.problems).push(format!("status {status}, category {category:?}, message {message:?}"));
    }
    if std::env::var_os("FMI_HOST_VERBOSE").is_some() {
        eprintln!("[{status}] {category:?}: {message:?}");
    }
    lock(&log.messages).push((status, category.unwrap_or_default(), message.unwrap_or_default()));
}

fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|p| p.into_inner())
}

impl Log {
    pub fn new() -> Box<Log> {
        Box::default()
    }
    /// The callback to pass with this log as instanceEnvironment.
    pub fn callback(&self) -> fmi3LogMessageCallback {
        Some(log_message)
    }
    pub fn environment(&self) -> fmi3InstanceEnvironment {
        self as *const Log as *mut c_void
    }
    pub fn messages(&self) -> Vec<Message> {
        lock(&self.messages).clone()
    }
    /// The texts of the messages of `status`.
    pub fn logged(&self, status: fmi3Status) -> Vec<String> {
        lock(&self.messages).iter().filter(|m| m.0 == status as c_int).map(|m| m.2.clone()).collect()
    }
    /// The number of messages recorded.
    pub fn count(&self) -> usize {
        lock(&self.messages).len()
    }
    /// The last message recorded.
    pub fn last(&self) -> Option<Message> {
        lock(&self.messages).last().cloned()
    }
    pub fn clear(&self) {
        lock(&self.messages).clear();
    }
    /// Breaches of the logger contract.
    pub fn problems(&self) -> Vec<String> {
        lock(&self.problems).clone()
    }
}

/// fmi3DoStep's out-arguments.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StepOut {
    pub event_handling_needed: bool,
    pub terminate_simulation: bool,
    pub early_return: bool,
    pub last_successful_time: f64,
}

/// One instance, freed on drop.
pub struct Instance<'a> {
    pub api: &'a Api,
    pub handle: fmi3Instance,
    pub log: Box<Log>,
}

impl<'a> Instance<'a> {
    /// fmi3InstantiateCoSimulation without event mode; `None` for NULL.
    pub fn instantiate(api: &'a Api, name: &str, token: &str, logging_on: bool) -> Option<Self> {
        let log = Log::new();
        let (name, token) = (CString::new(name).ok()?, CString::new(token).ok()?);
        // SAFETY: valid strings; the log outlives the instance (it is moved into it).
        let handle = unsafe {
            (api.fmi3InstantiateCoSimulation)(
                name.as_ptr(),
                token.as_ptr(),
                std::ptr::null(),
                fmi3False,
                logging_on as u8,
                fmi3False,
                fmi3False,
                std::ptr::null(),
                0,
                log.environment(),
                log.callback(),
                None,
            )
        };
        (!handle.is_null()).then_some(Instance { api, handle, log })
    }

    /// fmi3EnterInitializationMode at `start`, with `stop` if given.
    pub fn enter_init(&self, start: f64, stop: Option<f64>) -> fmi3Status {
        // SAFETY: a live instance.
        unsafe {
            (self.api.fmi3EnterInitializationMode)(
                self.handle,
                fmi3False,
                0.0,
                start,
                stop.is_some() as u8,
                stop.unwrap_or(0.0),
            )
        }
    }
    pub fn exit_init(&self) -> fmi3Status {
        // SAFETY: a live instance.
        unsafe { (self.api.fmi3ExitInitializationMode)(self.handle) }
    }
    pub fn terminate(&self) -> fmi3Status {
        // SAFETY: a live instance.
        unsafe { (self.api.fmi3Terminate)(self.handle) }
    }
    pub fn reset(&self) -> fmi3Status {
        // SAFETY: a live instance.
        unsafe { (self.api.fmi3Reset)(self.handle) }
    }
    pub fn do_step(&self, tc: f64, h: f64) -> (fmi3Status, StepOut) {
        let (mut e, mut t, mut r, mut last) = (9u8, 9u8, 9u8, f64::NAN);
        // SAFETY: a live instance and four valid out-arguments.
        let s = unsafe { (self.api.fmi3DoStep)(self.handle, tc, h, fmi3False, &mut e, &mut t, &mut r, &mut last) };
        let out = StepOut {
            event_handling_needed: e != 0,
            terminate_simulation: t != 0,
            early_return: r != 0,
            last_successful_time: last,
        };
        (s, out)
    }

    /// fmi3GetFloat64 of `vrs` into `out` (nValues = out.len()).
    pub fn get_f64(&self, vrs: &[u32], out: &mut [f64]) -> fmi3Status {
        // SAFETY: valid arrays of the lengths given.
        unsafe { (self.api.fmi3GetFloat64)(self.handle, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), out.len()) }
    }
    pub fn set_f64(&self, vrs: &[u32], values: &[f64]) -> fmi3Status {
        // SAFETY: valid arrays of the lengths given.
        unsafe { (self.api.fmi3SetFloat64)(self.handle, vrs.as_ptr(), vrs.len(), values.as_ptr(), values.len()) }
    }
    pub fn get_i32(&self, vrs: &[u32], out: &mut [i32]) -> fmi3Status {
        // SAFETY: valid arrays of the lengths given.
        unsafe { (self.api.fmi3GetInt32)(self.handle, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), out.len()) }
    }
    pub fn set_i32(&self, vrs: &[u32], values: &[i32]) -> fmi3Status {
        // SAFETY: valid arrays of the lengths given.
        unsafe { (self.api.fmi3SetInt32)(self.handle, vrs.as_ptr(), vrs.len(), values.as_ptr(), values.len()) }
    }
    pub fn get_bool(&self, vrs: &[u32], out: &mut [u8]) -> fmi3Status {
        // SAFETY: valid arrays of the lengths given.
        unsafe { (self.api.fmi3GetBoolean)(self.handle, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), out.len()) }
    }
    pub fn set_bool(&self, vrs: &[u32], values: &[u8]) -> fmi3Status {
        // SAFETY: valid arrays of the lengths given.
        unsafe { (self.api.fmi3SetBoolean)(self.handle, vrs.as_ptr(), vrs.len(), values.as_ptr(), values.len()) }
    }
    /// fmi3GetString of one scalar, copied.
    pub fn get_string(&self, vr: u32) -> (fmi3Status, Option<String>) {
        let mut p: fmi3String = std::ptr::null();
        // SAFETY: one value reference, one slot.
        let s = unsafe { (self.api.fmi3GetString)(self.handle, &vr, 1, &mut p, 1) };
        // SAFETY: non-NULL, NUL-terminated and valid until the next call on the instance.
        (s, (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()))
    }

    pub fn get_state(&self, slot: &mut fmi3FMUState) -> fmi3Status {
        // SAFETY: a live instance and the host's state variable.
        unsafe { (self.api.fmi3GetFMUState)(self.handle, slot) }
    }
    // The FMU checks the state pointer (it is an opaque handle, never dereferenced here).
    #[allow(clippy::not_unsafe_ptr_arg_deref)]
    pub fn set_state(&self, s: fmi3FMUState) -> fmi3Status {
        // SAFETY: a live instance.
        unsafe { (self.api.fmi3SetFMUState)(self.handle, s) }
    }
    pub fn free_state(&self, slot: &mut fmi3FMUState) -> fmi3Status {
        // SAFETY: a live instance and the host's state variable.
        unsafe { (self.api.fmi3FreeFMUState)(self.handle, slot) }
    }
    /// The serialized bytes of `s`.
    // The FMU checks the state pointer (it is an opaque handle, never dereferenced here).
    #[allow(clippy::not_unsafe_ptr_arg_deref)]
    pub fn serialize(&self, s: fmi3FMUState) -> (fmi3Status, Vec<u8>) {
        let mut n = 0;
        // SAFETY: a live instance and a size_t.
        let st = unsafe { (self.api.fmi3SerializedFMUStateSize)(self.handle, s, &mut n) };
        if st != fmi3Status::fmi3OK {
            return (st, Vec::new());
        }
        let mut bytes = vec![0u8; n];
        // SAFETY: n writable bytes.
        let st = unsafe { (self.api.fmi3SerializeFMUState)(self.handle, s, bytes.as_mut_ptr(), n) };
        (st, bytes)
    }
    pub fn deserialize(&self, bytes: &[u8]) -> (fmi3Status, fmi3FMUState) {
        let mut s: fmi3FMUState = std::ptr::null_mut();
        // SAFETY: the bytes and a state variable.
        let st = unsafe { (self.api.fmi3DeserializeFMUState)(self.handle, bytes.as_ptr(), bytes.len(), &mut s) };
        (st, s)
    }
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        // SAFETY: the live instance, freed once.
        unsafe { (self.api.fmi3FreeInstance)(self.handle) };
    }
}
