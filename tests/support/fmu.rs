//! Calls the exported fmi2 functions in process, as a host would, with a logger that records.

#![allow(dead_code, unsafe_code)]

use std::ffi::{CStr, CString, c_char, c_void};
use std::sync::Mutex;

use cablecut::fmi2::ffi::*;
use cablecut::fmi2::types::*;
use cablecut::fmi2::variables::{Variable, table};

/// Messages a test logger received, one Vec per instance (through componentEnvironment).
pub struct Log {
    pub messages: Mutex<Vec<(i32, String, String)>>,
}

/// Stable Rust cannot define a C-variadic function; on x86_64 and aarch64 Linux a function
/// with the one extra pointer argument receives it the same way, which is all the FMU passes.
unsafe extern "C" fn logger6(env: *mut c_void, _name: fmi2String, status: fmi2Status, category: fmi2String, message: fmi2String, text: *const c_char) {
    // The format must be "%s" and the text its argument.
    let fmt = unsafe { CStr::from_ptr(message) }.to_string_lossy().into_owned();
    assert_eq!(fmt, "%s", "the message must be passed as data");
    let text = unsafe { CStr::from_ptr(text) }.to_string_lossy().into_owned();
    assert!(!category.is_null(), "NULL category");
    let cat = unsafe { CStr::from_ptr(category) }.to_string_lossy().into_owned();
    let log = unsafe { &*(env as *const Log) };
    log.messages.lock().unwrap().push((status as i32, cat, text));
}

pub struct Fmu {
    pub c: fmi2Component,
    pub log: Box<Log>,
    pub table: Vec<Variable>,
}

impl Fmu {
    pub fn instantiate(name: &str) -> Option<Fmu> {
        let log = Box::new(Log { messages: Mutex::new(Vec::new()) });
        type Variadic = unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...);
        let logger: Variadic = unsafe { std::mem::transmute(logger6 as *const c_void) };
        let functions = fmi2CallbackFunctions {
            logger: Some(logger),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: &*log as *const Log as *mut c_void,
        };
        let name = CString::new(name).unwrap();
        let guid = CString::new(cablecut::fmi2::GUID).unwrap();
        let c = unsafe { fmi2Instantiate(name.as_ptr(), fmi2CoSimulation, guid.as_ptr(), std::ptr::null(), &functions, 0, 0) };
        if c.is_null() {
            return None;
        }
        Some(Fmu { c, log, table: table() })
    }

    pub fn vr(&self, name: &str) -> u32 {
        self.table.iter().find(|v| v.name == name).unwrap_or_else(|| panic!("no variable {name}")).vr
    }

    pub fn messages(&self) -> Vec<(i32, String, String)> {
        self.log.messages.lock().unwrap().clone()
    }

    pub fn setup(&self, start: f64, stop: Option<f64>) -> fmi2Status {
        unsafe { fmi2SetupExperiment(self.c, 0, 0.0, start, stop.is_some() as i32, stop.unwrap_or(0.0)) }
    }
    pub fn enter_init(&self) -> fmi2Status {
        unsafe { fmi2EnterInitializationMode(self.c) }
    }
    pub fn exit_init(&self) -> fmi2Status {
        unsafe { fmi2ExitInitializationMode(self.c) }
    }
    /// Setup at 0 (no stop time), enter and exit initialization.
    pub fn init(&self) {
        assert_eq!(self.setup(0.0, None), fmi2Status::fmi2OK);
        assert_eq!(self.enter_init(), fmi2Status::fmi2OK);
        assert!(self.exit_init() <= fmi2Status::fmi2Warning);
    }
    pub fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { fmi2DoStep(self.c, t, h, 1) }
    }
    pub fn get_reals(&self, vrs: &[u32]) -> (fmi2Status, Vec<f64>) {
        let mut out = vec![f64::NAN; vrs.len()];
        let s = unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        (s, out)
    }
    pub fn get(&self, name: &str) -> f64 {
        let (s, v) = self.get_reals(&[self.vr(name)]);
        assert_eq!(s, fmi2Status::fmi2OK, "get {name}");
        v[0]
    }
    pub fn set(&self, name: &str, v: f64) -> fmi2Status {
        let vr = self.vr(name);
        unsafe { fmi2SetReal(self.c, &vr, 1, &v) }
    }
    pub fn set_int(&self, name: &str, v: i32) -> fmi2Status {
        let vr = self.vr(name);
        unsafe { fmi2SetInteger(self.c, &vr, 1, &v) }
    }
    pub fn set_bool(&self, name: &str, v: bool) -> fmi2Status {
        let vr = self.vr(name);
        let b = v as i32;
        unsafe { fmi2SetBoolean(self.c, &vr, 1, &b) }
    }
    pub fn get_int(&self, name: &str) -> i32 {
        let vr = self.vr(name);
        let mut v = -99;
        assert_eq!(unsafe { fmi2GetInteger(self.c, &vr, 1, &mut v) }, fmi2Status::fmi2OK);
        v
    }
    pub fn get_bool(&self, name: &str) -> bool {
        let vr = self.vr(name);
        let mut v = -99;
        assert_eq!(unsafe { fmi2GetBoolean(self.c, &vr, 1, &mut v) }, fmi2Status::fmi2OK);
        assert!(v == 0 || v == 1);
        v == 1
    }
    pub fn get_string(&self, name: &str) -> String {
        let vr = self.vr(name);
        let mut p: fmi2String = std::ptr::null();
        assert_eq!(unsafe { fmi2GetString(self.c, &vr, 1, &mut p) }, fmi2Status::fmi2OK);
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
    pub fn reset(&self) -> fmi2Status {
        unsafe { fmi2Reset(self.c) }
    }
    pub fn terminate(&self) -> fmi2Status {
        unsafe { fmi2Terminate(self.c) }
    }
    pub fn serialize(&self) -> Vec<u8> {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(unsafe { fmi2GetFMUstate(self.c, &mut s) }, fmi2Status::fmi2OK);
        let mut n = 0usize;
        assert_eq!(unsafe { fmi2SerializedFMUstateSize(self.c, s, &mut n) }, fmi2Status::fmi2OK);
        let mut bytes = vec![0u8; n];
        assert_eq!(unsafe { fmi2SerializeFMUstate(self.c, s, bytes.as_mut_ptr() as *mut c_char, n) }, fmi2Status::fmi2OK);
        assert_eq!(unsafe { fmi2FreeFMUstate(self.c, &mut s) }, fmi2Status::fmi2OK);
        assert!(s.is_null());
        bytes
    }
    /// Deserializes and sets the state; returns the status of the deserialization.
    pub fn restore_bytes(&self, bytes: &[u8]) -> fmi2Status {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        let st = unsafe { fmi2DeSerializeFMUstate(self.c, bytes.as_ptr() as *const c_char, bytes.len(), &mut s) };
        if st != fmi2Status::fmi2OK {
            return st;
        }
        let st = unsafe { fmi2SetFMUstate(self.c, s) };
        unsafe { fmi2FreeFMUstate(self.c, &mut s) };
        st
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
    }
}
