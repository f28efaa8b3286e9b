//! One FMU instance: the generic FMI state (lifecycle, communication points, logger) around
//! a model. Everything here is safe Rust; [`crate::ffi`] turns pointers into calls.

use std::ffi::CStr;

use crate::logger::Logger;
use crate::masks::States;
use crate::model::{Context, Model, no_value};
use crate::state::{self, Owner, StateReader, StateWriter};
use crate::status::{Failure, Outcome, ok};
use crate::types::{fmi2Boolean, fmi2False, fmi2Status, fmi2True};
use crate::variables::{Causality, Type, Variability, Variable};

/// The state machine and the communication points: what the layer itself must restore with
/// an FMU state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fsm {
    pub state: States,
    pub time: f64,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub last_successful_time: f64,
    /// The FMU asks the master to stop (fmi2Terminated).
    pub terminate: bool,
}

impl Default for Fsm {
    fn default() -> Self {
        Self {
            state: States::INSTANTIATED,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            last_successful_time: 0.0,
            terminate: false,
        }
    }
}

/// An FMU state (fmi2GetFMUstate): the layer's part and a clone of the model.
#[derive(Clone)]
pub struct Snapshot<M> {
    pub fsm: Fsm,
    pub model: M,
}

/// One instance.
pub struct Instance<M: Model> {
    pub fsm: Fsm,
    pub log: Logger,
    pub model: M,
    /// Addresses of the FMU states this instance owns; [`crate::ffi`] manages them.
    pub snapshots: Vec<usize>,
}

/// `Context` from an instance's fields, borrowing the logger while the model is borrowed
/// mutably.
macro_rules! cx {
    ($s:expr) => {
        Context { state: $s.fsm.state, time: $s.fsm.time, log: &$s.log }
    };
}

impl<M: Model> Instance<M> {
    pub fn new(log: Logger) -> Self {
        Self { fsm: Fsm::default(), log, model: M::new(), snapshots: Vec::new() }
    }

    /// The variable table (the same for every instance).
    pub fn table(&self) -> &'static [Variable<M::Key>] {
        M::variables()
    }

    /// fmi2Reset: start values, time and state; the logger's settings stay.
    pub fn reset(&mut self) -> Outcome {
        self.fsm = Fsm::default();
        self.model = M::new();
        ok()
    }

    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Outcome {
        if !start.is_finite() {
            return Err(Failure::error(format!("startTime {start} is not finite")));
        }
        if let Some(stop) = stop {
            if !(stop >= start) {
                return Err(Failure::error(format!("stopTime {stop} is before startTime {start}")));
            }
        }
        let f = &mut self.fsm;
        (f.start_time, f.time, f.last_successful_time, f.stop_time) = (start, start, start, stop);
        ok()
    }

    pub fn enter_initialization_mode(&mut self) -> Outcome {
        self.fsm.state = States::INITIALIZATION_MODE;
        ok()
    }

    pub fn exit_initialization_mode(&mut self) -> Outcome {
        let status = self.model.initialize(&cx!(self)).map_err(Failure::not_discard)?;
        self.fsm.state = States::STEP_COMPLETE;
        self.log.event(&format!("initialized at t = {} s", self.fsm.time));
        Ok(status)
    }

    pub fn terminate(&mut self) -> Outcome {
        self.fsm.state = States::TERMINATED;
        ok()
    }

    /// fmi2DoStep from `tc` over `h`: inputs held, outputs at tc + h.
    #[inline]
    pub fn do_step(&mut self, tc: f64, h: f64) -> Outcome {
        if !(h.is_finite() && h > 0.0) {
            return Err(Failure::error(format!("communicationStepSize {h} must be a positive finite number")));
        }
        let t = self.fsm.time;
        if !tc.is_finite() || (tc - t).abs() > 1e-9 * t.abs().max(1.0) {
            return Err(Failure::error(format!(
                "currentCommunicationPoint {tc} does not follow the last communication point {t}"
            )));
        }
        let t1 = tc + h;
        if !(t1 > tc) {
            return Err(Failure::error(format!("step {h} s is too small to advance from t = {tc} s")));
        }
        if !t1.is_finite() {
            return Err(Failure::error(format!("t + h overflows: {tc} s + {h} s is not a finite time")));
        }
        if let Some(stop) = self.fsm.stop_time {
            if t1 > stop + 1e-9 * stop.abs().max(1.0) {
                return Err(Failure::error(format!("t + h = {t1} s is past the stopTime {stop} s")));
            }
        }
        match self.model.do_step(tc, h, &cx!(self)) {
            Ok(status) => {
                self.fsm.time = t1;
                self.fsm.last_successful_time = t1;
                Ok(status)
            }
            Err(f) => Err(self.fail_step(f)),
        }
    }

    /// A step that cannot complete: the last good outputs stay, the FMU asks to stop.
    fn fail_step(&mut self, mut f: Failure) -> Failure {
        if f.status == fmi2Status::fmi2Discard {
            self.fsm.state = States::STEP_FAILED;
            self.fsm.terminate = true;
            f.message = format!(
                "{}; outputs stay at t = {} s and the FMU asks to terminate",
                f.message, self.fsm.last_successful_time
            );
        }
        f
    }

    /// A Get of one type: `out[k]` = `read(model, row of vrs[k])`; the outputs are brought up
    /// to date once per call, before the first output asked for.
    #[inline]
    pub fn get<T>(
        &mut self,
        ty: Type,
        vrs: &[u32],
        out: &mut [T],
        read: impl Fn(&M, &Variable<M::Key>) -> Option<T>,
    ) -> Result<(), Failure> {
        let table = M::variables();
        let index = table.index();
        let Self { fsm, log, model, .. } = self;
        let cx = Context { state: fsm.state, time: fsm.time, log };
        let mut fresh = false;
        for (slot, &vr) in out.iter_mut().zip(vrs) {
            let (check, var) = index.of_type(vr, ty).ok_or_else(|| type_error(table, vr, ty))?;
            if check.causality == Causality::Output && !fresh {
                model.update_outputs(&cx).map_err(Failure::not_discard)?;
                fresh = true;
            }
            *slot = read(model, var).ok_or_else(|| no_value(var))?;
        }
        Ok(())
    }

    /// fmi2GetReal.
    #[inline]
    pub fn get_reals(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), Failure> {
        self.get(Type::Real, vrs, out, M::get_real)
    }

    pub fn get_integers(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<(), Failure> {
        self.get(Type::Integer, vrs, out, M::get_integer)
    }

    /// fmi2GetBoolean: exactly fmi2True or fmi2False.
    #[inline]
    pub fn get_booleans(&mut self, vrs: &[u32], out: &mut [fmi2Boolean]) -> Result<(), Failure> {
        self.get(Type::Boolean, vrs, out, |m, v| m.get_boolean(v).map(|b| if b { fmi2True } else { fmi2False }))
    }

    /// fmi2GetString: the pointers stay valid until the next call on this instance.
    pub fn get_strings(&mut self, vrs: &[u32], out: &mut [*const std::ffi::c_char]) -> Result<(), Failure> {
        self.get(Type::String, vrs, out, |m, v| m.get_string(v).map(CStr::as_ptr))
    }

    /// fmi2SetReal: `vrs[k]` = `values[k]` in order, stopping at the first refusal.
    #[inline]
    pub fn set_reals(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), Failure> {
        let table = M::variables();
        let index = table.index();
        let Self { fsm, log, model, .. } = self;
        let cx = Context { state: fsm.state, time: fsm.time, log };
        for (&vr, &v) in vrs.iter().zip(values) {
            let (check, var) = index.of_type(vr, Type::Real).ok_or_else(|| type_error(table, vr, Type::Real))?;
            if check.causality == Causality::Input {
                // Inputs may be set wherever Set is allowed at all: the path of every step.
                if !check.admits(v) {
                    return Err(refused(var, v));
                }
            } else {
                check_settable(cx.state, var)?;
                if !v.is_finite() {
                    return Err(refused(var, v));
                }
            }
            model.set_real(var, v, &cx)?;
        }
        Ok(())
    }

    pub fn set_integer(&mut self, vr: u32, v: i32) -> Result<(), Failure> {
        let var = row(M::variables(), vr, Type::Integer)?;
        check_settable(self.fsm.state, var)?;
        if !var.admits(f64::from(v)) {
            return Err(out_of_range(var, v));
        }
        self.model.set_integer(var, v, &cx!(self))
    }

    pub fn set_boolean(&mut self, vr: u32, v: bool) -> Result<(), Failure> {
        let var = row(M::variables(), vr, Type::Boolean)?;
        check_settable(self.fsm.state, var)?;
        self.model.set_boolean(var, v, &cx!(self))
    }

    pub fn set_string(&mut self, vr: u32, v: &CStr) -> Result<(), Failure> {
        let var = row(M::variables(), vr, Type::String)?;
        check_settable(self.fsm.state, var)?;
        self.model.set_string(var, v, &cx!(self))
    }

    /// fmi2GetFMUstate.
    pub fn snapshot(&self) -> Snapshot<M> {
        Snapshot { fsm: self.fsm, model: self.model.clone() }
    }

    /// fmi2SetFMUstate.
    pub fn restore(&mut self, s: &Snapshot<M>) {
        self.fsm = s.fsm;
        self.model = s.model.clone();
    }

    /// The owner of this model's serialized states.
    pub fn owner() -> Owner<'static> {
        let info = M::info();
        Owner { magic: &info.state_magic, version: info.state_version, guid: info.guid }
    }

    /// fmi2SerializeFMUstate: the bytes of `s`.
    pub fn serialize(s: &Snapshot<M>) -> Vec<u8> {
        Self::serialize_for(s, Self::owner())
    }

    /// The bytes of `s`, framed for `owner` (fmi3-export frames with its instantiation token).
    pub fn serialize_for(s: &Snapshot<M>, owner: Owner) -> Vec<u8> {
        let mut w = StateWriter(Vec::with_capacity(2048));
        let f = &s.fsm;
        w.u32(u32::from(f.state.bits()));
        w.f64(f.time);
        w.f64(f.start_time);
        w.bool(f.stop_time.is_some());
        w.f64(f.stop_time.unwrap_or(0.0));
        let rows: Vec<&Variable<M::Key>> = stored::<M>().collect();
        w.u32(rows.len() as u32);
        for v in rows {
            let m = &s.model;
            let value = match v.ty {
                Type::Real => m.get_real(v),
                Type::Integer => m.get_integer(v).map(f64::from),
                Type::Boolean => m.get_boolean(v).map(|b| if b { 1.0 } else { 0.0 }),
                // A placeholder, which `deserialize` reads and ignores: the frame holds
                // numbers only, so a model keeps its String parameters and inputs in its own
                // bytes (`Model::save`).
                Type::String => Some(0.0),
            };
            w.f64(value.expect("every stored row has a value (tested)"));
        }
        w.f64(f.last_successful_time);
        w.bool(f.terminate);
        s.model.save(&mut w);
        state::frame(owner, &w.0)
    }

    /// fmi2DeSerializeFMUstate: a snapshot from bytes made by [`Instance::serialize`]; any
    /// mismatch, truncation or corruption is an error.
    pub fn deserialize(bytes: &[u8]) -> Result<Snapshot<M>, String> {
        Self::deserialize_for(bytes, Self::owner())
    }

    /// A snapshot from bytes made by [`Instance::serialize_for`] for `owner`.
    pub fn deserialize_for(bytes: &[u8], owner: Owner) -> Result<Snapshot<M>, String> {
        let mut r = StateReader::new(state::unframe(bytes, owner)?);
        let bits = r.u32()?;
        let state = u16::try_from(bits)
            .ok()
            .and_then(States::from_bits)
            .filter(|&s| s != States::STEP_IN_PROGRESS && s != States::FATAL)
            .ok_or_else(|| format!("invalid or unrecordable state bits {bits}"))?;
        let time = r.finite("time")?;
        let start_time = r.finite("start time")?;
        let has_stop = r.bool()?;
        let stop = r.finite("stop time")?;
        let rows: Vec<&Variable<M::Key>> = stored::<M>().collect();
        let count = r.u32()? as usize;
        if count != rows.len() {
            return Err(format!("state holds {count} parameters and inputs, this FMU has {}", rows.len()));
        }
        let mut model = M::new();
        let log = Logger::silent("deserialize");
        let cx = Context { state: States::INSTANTIATED, time, log: &log };
        for v in rows {
            let x = r.finite(&v.name)?;
            let refused = |f: Failure| f.message;
            if v.causality == Causality::Input && !v.admits(x) {
                return Err(out_of_range(v, x).message);
            }
            match v.ty {
                Type::Real => model.set_real(v, x, &cx).map_err(refused)?,
                Type::Integer => {
                    if x.fract() != 0.0 || !v.admits(x) || x.abs() > f64::from(i32::MAX) {
                        return Err(format!("{} = {x} is not an allowed integer", v.name));
                    }
                    model.set_integer(v, x as i32, &cx).map_err(refused)?
                }
                Type::Boolean => model.set_boolean(v, x != 0.0, &cx).map_err(refused)?,
                Type::String => {}
            }
        }
        let last_successful_time = r.finite("last successful time")?;
        let terminate = r.bool()?;
        let fsm = Fsm { state, time, start_time, stop_time: has_stop.then_some(stop), last_successful_time, terminate };
        model.load(&mut r)?;
        if !r.done() {
            return Err("trailing bytes after the state".into());
        }
        Ok(Snapshot { fsm, model })
    }
}

/// The rows a serialized state stores: every parameter and input.
fn stored<M: Model>() -> impl Iterator<Item = &'static Variable<M::Key>> {
    M::variables().iter().filter(|v| v.causality != Causality::Output)
}

/// The row of value reference `vr`, if it has type `ty`.
#[inline]
pub fn row<K>(table: &[Variable<K>], vr: u32, ty: Type) -> Result<&Variable<K>, Failure> {
    match table.get(vr as usize) {
        Some(v) if v.ty == ty => Ok(v),
        _ => Err(type_error(table, vr, ty)),
    }
}

/// Why `vr` is not a value reference of type `ty`.
#[cold]
fn type_error<K>(table: &[Variable<K>], vr: u32, ty: Type) -> Failure {
    match table.get(vr as usize) {
        Some(v) => Failure::error(format!("value reference {vr} is {} ({}), not {}", v.name, v.ty.xml(), ty.xml())),
        None => Failure::error(format!("unknown {} value reference {vr}", ty.xml())),
    }
}

/// Why a Real value was refused: not finite, or an input outside its `[min, max]`.
#[cold]
fn refused<K>(var: &Variable<K>, v: f64) -> Failure {
    if v.is_finite() {
        out_of_range(var, v)
    } else {
        Failure::error(format!("{} = {v} rejected: the value must be finite", var.name))
    }
}

/// May `var` be set in `state` (FMI 2.0 §4.2.4)? Inputs always (where setting is allowed at
/// all), parameters before initialization ends, tunable parameters also between steps.
fn check_settable<K>(state: States, var: &Variable<K>) -> Result<(), Failure> {
    let ok = match var.causality {
        Causality::Output => false,
        Causality::Input => true,
        Causality::Parameter => {
            state == States::INSTANTIATED
                || state == States::INITIALIZATION_MODE
                || var.variability == Variability::Tunable
        }
    };
    if ok {
        return Ok(());
    }
    let what = if var.causality == Causality::Output { "an output" } else { "a fixed parameter" };
    Err(Failure::error(format!("{} is {what} and cannot be set in state {}", var.name, state.name())))
}

/// A value outside the row's `[min, max]`.
#[cold]
fn out_of_range<K>(var: &Variable<K>, v: impl std::fmt::Display) -> Failure {
    let bound = |b: Option<f64>| b.map_or("unbounded".to_string(), |x| x.to_string());
    let text = match (var.min, var.max) {
        (Some(0.0), None) => "it cannot be negative".to_string(),
        (Some(lo), None) => format!("it must be at least {lo}"),
        (lo, hi) => format!("allowed are {} to {}", bound(lo), bound(hi)),
    };
    Failure::error(format!("{} = {v} rejected: {text} ({})", var.name, var.description))
}
