//! CableCut's exports called in process, as a host would: [`Fmu`], an [`fmi2_host::Instance`]
//! of them with a log that records everything, plus what the tests need by variable name.
//! Tests also call the raw exports on `f.c`.

#![allow(dead_code, unused_imports, unsafe_code)]

use std::ffi::{CStr, CString};
use std::ops::Deref;

use cablecut::fmi2::ffi::*;
use cablecut::fmi2::types::*;
use cablecut::fmi2::variables::{Causality, Type, Variable, table};
pub use fmi2_host::Log;
use fmi2_host::{Api, Instance};

/// CableCut's exports as an [`Api`].
pub static API: Api = fmi2_host::in_process!(cablecut::fmi2::ffi);

/// fmi2Instantiate with raw arguments; `functions` None passes NULL.
pub fn instantiate_raw(
    name: fmi2String,
    fmu_type: i32,
    guid: fmi2String,
    functions: Option<&fmi2CallbackFunctions>,
) -> fmi2Component {
    let f = functions.map_or(std::ptr::null(), |f| f as *const fmi2CallbackFunctions);
    unsafe { fmi2Instantiate(name, fmu_type, guid, std::ptr::null(), f, 0, 0) }
}

pub fn guid() -> CString {
    CString::new(cablecut::fmi2::GUID).unwrap()
}

/// An instance with a recording [`Log`] and the variable table. Derefs to the
/// [`Instance`] (its `c`, `log`, Get/Set, state and status helpers); what is here goes by
/// name or knows CableCut.
pub struct Fmu {
    inst: Instance<'static>,
    pub table: Vec<Variable>,
}

impl Deref for Fmu {
    type Target = Instance<'static>;
    fn deref(&self) -> &Instance<'static> {
        &self.inst
    }
}

impl Fmu {
    pub fn instantiate(name: &str) -> Option<Fmu> {
        Self::instantiate_logging(name, false)
    }

    /// Instantiates with loggingOn as given.
    pub fn instantiate_logging(name: &str, logging_on: bool) -> Option<Fmu> {
        let inst = Instance::instantiate(&API, name, cablecut::fmi2::GUID, logging_on, Log::new())?;
        Some(Fmu { inst, table: table() })
    }

    pub fn vr(&self, name: &str) -> u32 {
        fmi2_host::vr(&self.table, name)
    }

    /// Setup at 0 (no stop time), enter and exit initialization.
    pub fn init(&self) {
        self.inst.init(0.0, None);
    }
    pub fn step(&self, t: f64, h: f64) -> fmi2Status {
        self.do_step(t, h)
    }
    /// fmi2GetReal of `vrs` (into NaNs).
    pub fn get_reals(&self, vrs: &[u32]) -> (fmi2Status, Vec<f64>) {
        self.reals(vrs)
    }
    pub fn get(&self, name: &str) -> f64 {
        let (s, v) = self.get_reals(&[self.vr(name)]);
        assert_eq!(s, fmi2Status::fmi2OK, "get {name}: {:#?}", self.messages());
        v[0]
    }
    /// One Real by name with its status.
    pub fn try_get(&self, name: &str) -> (fmi2Status, f64) {
        let (s, v) = self.get_reals(&[self.vr(name)]);
        (s, v[0])
    }
    pub fn set(&self, name: &str, v: f64) -> fmi2Status {
        self.set_real(self.vr(name), v)
    }
    pub fn set_int(&self, name: &str, v: i32) -> fmi2Status {
        self.set_integer(self.vr(name), v)
    }
    pub fn set_bool(&self, name: &str, v: bool) -> fmi2Status {
        self.set_boolean(self.vr(name), v)
    }
    pub fn get_int(&self, name: &str) -> i32 {
        let (s, v) = self.integers(&[self.vr(name)]);
        assert_eq!(s, fmi2Status::fmi2OK);
        v[0]
    }
    pub fn get_bool(&self, name: &str) -> bool {
        let (s, v) = self.booleans(&[self.vr(name)]);
        assert_eq!(s, fmi2Status::fmi2OK);
        assert!(v[0] == 0 || v[0] == 1);
        v[0] == 1
    }
    pub fn get_string(&self, name: &str) -> String {
        let (s, v) = self.strings(&[self.vr(name)]);
        assert_eq!(s, fmi2Status::fmi2OK);
        v[0].clone().expect("a String")
    }

    // -----------------------------------------------------------------------------------
    // Whole-model views

    /// Value references of the variables of type `ty` and causality `c`, in table order.
    pub fn vrs(&self, ty: Type, c: Causality) -> Vec<u32> {
        self.table.iter().filter(|v| v.ty == ty && v.causality == c).map(|v| v.vr).collect()
    }
    pub fn name(&self, vr: u32) -> &str {
        &self.table[vr as usize].name
    }
    /// Every output, as bit patterns (Reals as their bits, Integers and Booleans widened, the
    /// String hashed by content), so that two runs compare bit for bit.
    pub fn output_bits(&self) -> Vec<u64> {
        let reals = self.vrs(Type::Real, Causality::Output);
        let (s, r) = self.get_reals(&reals);
        assert_eq!(s, fmi2Status::fmi2OK, "{:#?}", self.messages());
        let mut out: Vec<u64> = r.iter().map(|v| v.to_bits()).collect();
        let (s, iv) = self.integers(&self.vrs(Type::Integer, Causality::Output));
        assert_eq!(s, fmi2Status::fmi2OK);
        out.extend(iv.iter().map(|&v| v as u32 as u64));
        let (s, bv) = self.booleans(&self.vrs(Type::Boolean, Causality::Output));
        assert_eq!(s, fmi2Status::fmi2OK);
        assert!(bv.iter().all(|&b| b == 0 || b == 1), "Booleans must be 0 or 1: {bv:?}");
        out.extend(bv.iter().map(|&v| v as u64));
        for vr in self.vrs(Type::String, Causality::Output) {
            let mut p = [std::ptr::null()];
            assert_eq!(self.get_strings(&[vr], &mut p), fmi2Status::fmi2OK);
            let p = p[0];
            assert!(!p.is_null());
            let bytes = unsafe { CStr::from_ptr(p) }.to_bytes();
            out.push(bytes.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, &b| (h ^ b as u64).wrapping_mul(0x100_0000_01b3)));
        }
        out
    }
    /// Every Real output as a value.
    pub fn real_outputs(&self) -> Vec<f64> {
        let reals = self.vrs(Type::Real, Causality::Output);
        let (s, r) = self.get_reals(&reals);
        assert_eq!(s, fmi2Status::fmi2OK, "{:#?}", self.messages());
        r
    }

    /// From the current communication point `t0`, `n` steps of `h` (tc = t0 + k h), asserting
    /// each returns `ok_max` or better; the outputs after each step.
    pub fn run(&self, t0: f64, h: f64, n: usize) -> Vec<Vec<u64>> {
        let mut rows = Vec::with_capacity(n);
        for k in 0..n {
            let tc = t0 + k as f64 * h;
            let s = self.step(tc, h);
            assert!(s <= fmi2Status::fmi2Warning, "step at {tc}: {s:?} {:#?}", self.messages());
            rows.push(self.output_bits());
        }
        rows
    }

    /// The paper scenario from t = 0: init, then 1000 steps of 0.01 s; the outputs at all
    /// 1001 samples.
    pub fn paper_run(&self) -> Vec<Vec<u64>> {
        self.init();
        let mut rows = vec![self.output_bits()];
        rows.extend(self.run(0.0, 0.01, 1000));
        rows
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        self.inst.free();
        if !std::thread::panicking() {
            self.assert_log_clean();
        }
    }
}

/// Asserts two runs are equal bit for bit (the conformance suite's check). Not every test
/// that includes this module uses it.
#[allow(unused_imports)]
pub use fmi2_host::conformance::assert_same_run;

/// The serialized-state helpers and state-machine bits of the conformance suite. Not every
/// test that includes this module uses each of them.
#[allow(unused_imports)]
pub use fmi2_host::conformance::{fsm, payload_offset, reseal};

impl Fmu {
    /// The instance's state-machine state, read from its serialized FMU state (the first
    /// u32 of the payload). GetFMUstate is allowed in every state an instance can reach
    /// here, and does not change it.
    pub fn fsm_state(&self) -> u16 {
        let b = self.serialize();
        let at = payload_offset(&b);
        u32::from_le_bytes(b[at..at + 4].try_into().unwrap()) as u16
    }

    /// Sets the path up to a state. `StepFailed` needs stopOnInfeasible and a low
    /// tension.max: it steps until fmi2Discard (about t = 3.08 s).
    pub fn drive_to(&self, state: u16) {
        use fsm::*;
        match state {
            INSTANTIATED => {}
            INITIALIZATION_MODE => {
                assert_eq!(self.setup(0.0, None), fmi2Status::fmi2OK);
                assert_eq!(self.enter_init(), fmi2Status::fmi2OK);
            }
            STEP_COMPLETE => self.init(),
            TERMINATED => {
                self.init();
                assert_eq!(self.terminate(), fmi2Status::fmi2OK);
            }
            ERROR => {
                self.init();
                assert_eq!(self.enter_init(), fmi2Status::fmi2Error);
            }
            STEP_FAILED => {
                self.drive_to_failure();
            }
            _ => panic!("cannot drive to state {state}"),
        }
        assert_eq!(self.fsm_state(), state, "drive_to: {:#?}", self.messages());
    }

    /// tension.max = 1e4 with stopOnInfeasible: steps of 0.01 s until DoStep discards;
    /// returns the communication point of the failed step.
    pub fn drive_to_failure(&self) -> f64 {
        assert_eq!(self.set_bool("tensions.stopOnInfeasible", true), fmi2Status::fmi2OK);
        assert_eq!(self.set("tension.max", 1e4), fmi2Status::fmi2OK);
        self.init();
        for k in 0..1000 {
            let t = k as f64 * 0.01;
            match self.step(t, 0.01) {
                fmi2Status::fmi2OK => {}
                fmi2Status::fmi2Discard => return t,
                s => panic!("step at {t}: {s:?}"),
            }
        }
        panic!("no step failed");
    }

    /// The name of position `i` of [`Fmu::output_bits`].
    pub fn output_name(&self, i: usize) -> String {
        let mut names: Vec<&str> = Vec::new();
        for ty in [Type::Real, Type::Integer, Type::Boolean, Type::String] {
            names.extend(self.vrs(ty, Causality::Output).iter().map(|&vr| self.name(vr)));
        }
        names.get(i).map_or("?".into(), |s| s.to_string())
    }
}
