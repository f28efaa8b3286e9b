//! The 34 fmi2 functions of one FMU as typed function pointers: from a shared library
//! ([`Library`], [`Api::load`]) or from Rust functions of the same names ([`crate::in_process!`]).

use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::path::Path;

use fmi2_export::types::*;

macro_rules! api {
    ($($name:ident: $ty:ty,)*) => {
        /// The 34 functions of FMI 2.0 Co-Simulation (fmi2FunctionTypes.h), each field named
        /// as its C symbol. The kinds of fmi2GetStatus & co. and fmi2Type are plain ints, as
        /// `fmi2_export` takes them.
        #[allow(non_snake_case)]
        #[derive(Clone, Copy)]
        pub struct Api {
            $(pub $name: $ty,)*
        }

        impl Api {
            /// Every symbol of `lib`, by its name.
            ///
            /// # Safety
            /// Each `fmi2*` symbol of the library must have the signature FMI 2.0 gives it.
            /// The pointers are valid only while `lib` is open.
            pub unsafe fn load(lib: &Library) -> Result<Api, String> {
                // SAFETY: the caller's promise: the symbols have these types.
                unsafe { Ok(Api { $($name: lib.symbol(stringify!($name))?,)* }) }
            }
        }
    };
}

api! {
    fmi2GetTypesPlatform: unsafe extern "C" fn() -> *const c_char,
    fmi2GetVersion: unsafe extern "C" fn() -> *const c_char,
    fmi2SetDebugLogging: unsafe extern "C" fn(fmi2Component, fmi2Boolean, usize, *const fmi2String) -> fmi2Status,
    fmi2Instantiate: unsafe extern "C" fn(
        fmi2String,
        c_int,
        fmi2String,
        fmi2String,
        *const fmi2CallbackFunctions,
        fmi2Boolean,
        fmi2Boolean,
    ) -> fmi2Component,
    fmi2FreeInstance: unsafe extern "C" fn(fmi2Component),
    fmi2SetupExperiment:
        unsafe extern "C" fn(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real) -> fmi2Status,
    fmi2EnterInitializationMode: unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    fmi2ExitInitializationMode: unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    fmi2Terminate: unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    fmi2Reset: unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    fmi2GetReal: unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *mut fmi2Real) -> fmi2Status,
    fmi2GetInteger:
        unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *mut fmi2Integer) -> fmi2Status,
    fmi2GetBoolean:
        unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *mut fmi2Boolean) -> fmi2Status,
    fmi2GetString:
        unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *mut fmi2String) -> fmi2Status,
    fmi2SetReal:
        unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2Real) -> fmi2Status,
    fmi2SetInteger:
        unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2Integer) -> fmi2Status,
    fmi2SetBoolean:
        unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2Boolean) -> fmi2Status,
    fmi2SetString:
        unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2String) -> fmi2Status,
    fmi2GetFMUstate: unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status,
    fmi2SetFMUstate: unsafe extern "C" fn(fmi2Component, fmi2FMUstate) -> fmi2Status,
    fmi2FreeFMUstate: unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status,
    fmi2SerializedFMUstateSize: unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut usize) -> fmi2Status,
    fmi2SerializeFMUstate: unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut fmi2Byte, usize) -> fmi2Status,
    fmi2DeSerializeFMUstate:
        unsafe extern "C" fn(fmi2Component, *const fmi2Byte, usize, *mut fmi2FMUstate) -> fmi2Status,
    fmi2GetDirectionalDerivative: unsafe extern "C" fn(
        fmi2Component,
        *const fmi2ValueReference,
        usize,
        *const fmi2ValueReference,
        usize,
        *const fmi2Real,
        *mut fmi2Real,
    ) -> fmi2Status,
    fmi2SetRealInputDerivatives: unsafe extern "C" fn(
        fmi2Component,
        *const fmi2ValueReference,
        usize,
        *const fmi2Integer,
        *const fmi2Real,
    ) -> fmi2Status,
    fmi2GetRealOutputDerivatives: unsafe extern "C" fn(
        fmi2Component,
        *const fmi2ValueReference,
        usize,
        *const fmi2Integer,
        *mut fmi2Real,
    ) -> fmi2Status,
    fmi2DoStep: unsafe extern "C" fn(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean) -> fmi2Status,
    fmi2CancelStep: unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    fmi2GetStatus: unsafe extern "C" fn(fmi2Component, c_int, *mut c_int) -> fmi2Status,
    fmi2GetRealStatus: unsafe extern "C" fn(fmi2Component, c_int, *mut fmi2Real) -> fmi2Status,
    fmi2GetIntegerStatus: unsafe extern "C" fn(fmi2Component, c_int, *mut fmi2Integer) -> fmi2Status,
    fmi2GetBooleanStatus: unsafe extern "C" fn(fmi2Component, c_int, *mut fmi2Boolean) -> fmi2Status,
    fmi2GetStringStatus: unsafe extern "C" fn(fmi2Component, c_int, *mut fmi2String) -> fmi2Status,
}

/// An [`Api`] of the Rust functions `fmi2GetTypesPlatform`, `fmi2Instantiate`, … of a module
/// (such as the one `fmi2_export::export_fmi2!` fills), for a host in the same process:
///
/// ```ignore
/// static API: fmi2_host::Api = fmi2_host::in_process!(cablecut::fmi2::ffi);
/// ```
///
/// A function missing from the module, or of another signature, is a compile error.
#[macro_export]
macro_rules! in_process {
    ($($module:ident)::+) => {
        $crate::in_process!(@names $($module)::+;
            fmi2GetTypesPlatform fmi2GetVersion fmi2SetDebugLogging fmi2Instantiate fmi2FreeInstance
            fmi2SetupExperiment fmi2EnterInitializationMode fmi2ExitInitializationMode fmi2Terminate
            fmi2Reset fmi2GetReal fmi2GetInteger fmi2GetBoolean fmi2GetString fmi2SetReal
            fmi2SetInteger fmi2SetBoolean fmi2SetString fmi2GetFMUstate fmi2SetFMUstate
            fmi2FreeFMUstate fmi2SerializedFMUstateSize fmi2SerializeFMUstate fmi2DeSerializeFMUstate
            fmi2GetDirectionalDerivative fmi2SetRealInputDerivatives fmi2GetRealOutputDerivatives
            fmi2DoStep fmi2CancelStep fmi2GetStatus fmi2GetRealStatus fmi2GetIntegerStatus
            fmi2GetBooleanStatus fmi2GetStringStatus
        )
    };
    (@names $($module:ident)::+; $($name:ident)*) => {{
        use $($module)::+ as exports;
        $crate::Api { $($name: exports::$name,)* }
    }};
}

/// A shared library opened with `dlopen(RTLD_NOW | RTLD_LOCAL)` (on Windows `LoadLibraryW`),
/// closed on drop.
pub struct Library {
    handle: *mut c_void,
    path: String,
}

impl Library {
    /// Opens the library at `path`; every symbol it needs is resolved now.
    pub fn open(path: impl AsRef<Path>) -> Result<Library, String> {
        let path = path.as_ref().to_string_lossy().into_owned();
        let handle = os::open(&path)?;
        Ok(Library { handle, path })
    }

    /// The symbol `name` as a function pointer of type `F`; an error names the symbol.
    ///
    /// # Safety
    /// `F` must be a function pointer type of the symbol's real signature.
    pub unsafe fn symbol<F: Copy>(&self, name: &str) -> Result<F, String> {
        assert_eq!(size_of::<F>(), size_of::<*mut c_void>(), "F must be a function pointer");
        let c = CString::new(name).map_err(|e| e.to_string())?;
        // SAFETY: a live handle and a NUL-terminated name.
        let p = unsafe { os::symbol(self.handle, &c) };
        if p.is_null() {
            return Err(format!("{name} is not exported by {}", self.path));
        }
        // SAFETY: F is a fn pointer type of the symbol's signature (the caller's promise).
        Ok(unsafe { std::mem::transmute_copy(&p) })
    }
}

impl Drop for Library {
    fn drop(&mut self) {
        // SAFETY: the handle came from os::open and is closed once.
        unsafe { os::close(self.handle) };
    }
}

#[cfg(unix)]
mod os {
    use super::*;

    pub fn open(path: &str) -> Result<*mut c_void, String> {
        let c = CString::new(path.as_bytes()).map_err(|e| e.to_string())?;
        // SAFETY: a NUL-terminated path; RTLD_NOW resolves every symbol up front.
        let handle = unsafe { libc::dlopen(c.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL) };
        if handle.is_null() { Err(dlerror()) } else { Ok(handle) }
    }

    /// # Safety
    /// `handle` came from [`open`] and is not closed.
    pub unsafe fn symbol(handle: *mut c_void, name: &CStr) -> *mut c_void {
        // SAFETY: the caller's promise; a NUL-terminated name.
        unsafe { libc::dlsym(handle, name.as_ptr()) }
    }

    /// # Safety
    /// `handle` came from [`open`] and is closed once.
    pub unsafe fn close(handle: *mut c_void) {
        // SAFETY: the caller's promise.
        unsafe { libc::dlclose(handle) };
    }

    /// The message of the last failed dl* call.
    fn dlerror() -> String {
        // SAFETY: dlerror returns NULL or a NUL-terminated message.
        let p = unsafe { libc::dlerror() };
        if p.is_null() {
            "dlopen failed".into()
        } else {
            // SAFETY: non-NULL, NUL-terminated, valid until the next dl* call.
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    }
}

/// Windows: kernel32's loader, declared by hand (the host has no dependency beyond libc).
#[cfg(windows)]
mod os {
    use super::*;

    #[link(name = "kernel32")]
    unsafe extern "system" {
        fn LoadLibraryW(name: *const u16) -> *mut c_void;
        fn GetProcAddress(module: *mut c_void, name: *const c_char) -> *mut c_void;
        fn FreeLibrary(module: *mut c_void) -> c_int;
        fn GetLastError() -> u32;
    }

    pub fn open(path: &str) -> Result<*mut c_void, String> {
        let wide: Vec<u16> = path.encode_utf16().chain(std::iter::once(0)).collect();
        // SAFETY: a NUL-terminated UTF-16 path.
        let handle = unsafe { LoadLibraryW(wide.as_ptr()) };
        if handle.is_null() {
            // SAFETY: no other call in between.
            let code = unsafe { GetLastError() };
            Err(format!("LoadLibraryW({path}) failed: error {code}"))
        } else {
            Ok(handle)
        }
    }

    /// # Safety
    /// `handle` came from [`open`] and is not freed.
    pub unsafe fn symbol(handle: *mut c_void, name: &CStr) -> *mut c_void {
        // SAFETY: the caller's promise; a NUL-terminated name.
        unsafe { GetProcAddress(handle, name.as_ptr()) }
    }

    /// # Safety
    /// `handle` came from [`open`] and is freed once.
    pub unsafe fn close(handle: *mut c_void) {
        // SAFETY: the caller's promise.
        unsafe { FreeLibrary(handle) };
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_missing_library_or_symbol_is_named() {
        let e = Library::open("/nonexistent/libnothing.so").err().expect("no such library");
        assert!(e.contains("libnothing.so"), "{e}");
        // The C library (kernel32 on Windows) is open in every process and exports no fmi2
        // function.
        let system = if cfg!(windows) { "kernel32.dll" } else { "libc.so.6" };
        let lib = Library::open(system).expect(system);
        // SAFETY: no symbol is called.
        let e = unsafe { Api::load(&lib) }.err().expect("the C library is no FMU");
        assert_eq!(e, format!("fmi2GetTypesPlatform is not exported by {system}"));
    }
}
