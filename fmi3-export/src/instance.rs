//! One FMI 3.0 instance: the shared layer's instance (the model, its lifecycle, communication
//! points, logger, snapshots) with the FMI 3.0 view of its variables and its instantiation
//! token. Everything here is safe Rust; [`crate::ffi`] turns pointers into calls.

use std::ffi::{CStr, c_char};

use fmi2_export::ffi::each_set as each;
use fmi2_export::instance::Instance as Core;
use fmi2_export::state::Owner;
use fmi2_export::status::{Failure, Outcome};
use fmi2_export::variables::Type;
use fmi2_export::{Model, Variable as Row};

use crate::masks::States;
use crate::types::{fmi3Boolean, fmi3False, fmi3True};
use crate::variables::{Kind, Variable, View};

/// What every instance of one library shares: the model's FMI 3.0 variables and the token of
/// its model description. Built once per process by [`crate::export_fmi3!`].
pub struct Setup {
    pub token: &'static str,
    pub view: View,
}

impl Setup {
    pub fn new<M: Model>(token: &'static str) -> Setup {
        Setup { token, view: View::new(M::variables()) }
    }
}

/// One instance.
pub struct Instance<M: Model> {
    pub core: Core<M>,
    pub setup: &'static Setup,
}

impl<M: Model> Instance<M> {
    pub fn new(core: Core<M>, setup: &'static Setup) -> Self {
        Self { core, setup }
    }

    /// The FMI 3.0 state.
    #[inline]
    pub fn state(&self) -> States {
        States::of(self.core.fsm.state)
    }

    /// The owner of this FMU's serialized states: the model's magic and version, the FMI 3.0
    /// instantiation token (so that an FMI 2.0 state is refused, and the other way round).
    pub fn owner(&self) -> Owner<'static> {
        let info = M::info();
        Owner { magic: &info.state_magic, version: info.state_version, guid: self.setup.token }
    }

    /// fmi3EnterInitializationMode: fmi2SetupExperiment's checks, then InitializationMode.
    pub fn enter_initialization_mode(&mut self, start: f64, stop: Option<f64>) -> Outcome {
        self.core.setup_experiment(start, stop)?;
        self.core.enter_initialization_mode()
    }

    /// fmi3DoStep: the shared layer's step (its checks of tc and h, the model's step), and the
    /// values of the out-arguments: (terminateSimulation, lastSuccessfulTime).
    #[inline]
    pub fn do_step(&mut self, tc: f64, h: f64) -> (Outcome, bool, f64) {
        let outcome = self.core.do_step(tc, h);
        (outcome, self.core.fsm.terminate, self.core.fsm.last_successful_time)
    }

    /// The variables of `vrs` if they all have type `ty`, and the number of values they take.
    #[inline]
    fn count(&self, vrs: &[u32], ty: Type, n_values: usize) -> Result<(), Failure> {
        let mut n = 0;
        for &vr in vrs {
            n += self.var(vr, ty)?.len();
        }
        if n != n_values {
            return Err(Failure::error(format!(
                "{} values for these {} value references, not nValues = {n_values}",
                n,
                vrs.len()
            )));
        }
        Ok(())
    }

    #[inline]
    fn var(&self, vr: u32, ty: Type) -> Result<&'static Variable, Failure> {
        let setup: &'static Setup = self.setup;
        match setup.view.get(vr) {
            Some(v) if v.ty == ty => Ok(v),
            other => Err(type_error(other, vr, ty)),
        }
    }

    /// A Get: `out` filled variable by variable, element by element, by `get(core, rows, out)`.
    #[inline]
    fn get<T: Copy>(
        &mut self,
        ty: Type,
        vrs: &[u32],
        out: &mut [T],
        time: impl Fn(f64) -> T,
        get: impl Fn(&mut Core<M>, &[u32], &mut [T]) -> Result<(), Failure>,
    ) -> Result<(), Failure> {
        self.count(vrs, ty, out.len())?;
        let mut at = 0;
        for &vr in vrs {
            let v = self.var(vr, ty)?;
            let n = v.len();
            let slots = &mut out[at..at + n];
            if v.kind == Kind::Time {
                slots[0] = time(self.core.fsm.time);
            } else {
                get(&mut self.core, &v.rows, slots)?;
            }
            at += n;
        }
        Ok(())
    }

    /// A Set: the values in order, variable by variable, stopping at the first refusal.
    #[inline]
    fn set<T: Copy>(
        &mut self,
        ty: Type,
        vrs: &[u32],
        values: &[T],
        set: impl Fn(&mut Core<M>, &[u32], &[T]) -> Result<(), Failure>,
    ) -> Result<(), Failure> {
        self.count(vrs, ty, values.len())?;
        let mut at = 0;
        for &vr in vrs {
            let v = self.var(vr, ty)?;
            if v.kind == Kind::Time {
                return Err(Failure::error("time is the independent variable: it cannot be set"));
            }
            let n = v.len();
            set(&mut self.core, &v.rows, &values[at..at + n])?;
            at += n;
        }
        Ok(())
    }

    /// fmi3GetFloat64.
    #[inline]
    pub fn get_float64(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), Failure> {
        self.get(Type::Real, vrs, out, |t| t, |c, rows, out| c.get_reals(rows, out))
    }

    pub fn get_int32(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<(), Failure> {
        self.get(Type::Integer, vrs, out, |_| 0, |c, rows, out| c.get_integers(rows, out))
    }

    /// fmi3GetBoolean: exactly fmi3True or fmi3False.
    #[inline]
    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [fmi3Boolean]) -> Result<(), Failure> {
        let read = |m: &M, v: &Row<M::Key>| m.get_boolean(v).map(|b| if b { fmi3True } else { fmi3False });
        self.get(Type::Boolean, vrs, out, |_| fmi3False, |c, rows, out| c.get(Type::Boolean, rows, out, read))
    }

    /// fmi3GetString: the pointers stay valid until the next call on this instance.
    pub fn get_string(&mut self, vrs: &[u32], out: &mut [*const c_char]) -> Result<(), Failure> {
        self.get(Type::String, vrs, out, |_| std::ptr::null(), |c, rows, out| c.get_strings(rows, out))
    }

    /// fmi3SetFloat64.
    #[inline]
    pub fn set_float64(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), Failure> {
        self.set(Type::Real, vrs, values, |c, rows, values| c.set_reals(rows, values))
    }

    pub fn set_int32(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), Failure> {
        self.set(Type::Integer, vrs, values, each(Core::<M>::set_integer))
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[fmi3Boolean]) -> Result<(), Failure> {
        self.set(
            Type::Boolean,
            vrs,
            values,
            each(|c: &mut Core<M>, r, b: fmi3Boolean| c.set_boolean(r, b != fmi3False)),
        )
    }

    /// fmi3SetString: `values` are C strings, checked by the caller (non-NULL).
    pub fn set_string(&mut self, vrs: &[u32], values: &[&CStr]) -> Result<(), Failure> {
        self.set(Type::String, vrs, values, each(|c: &mut Core<M>, r, s: &CStr| c.set_string(r, s)))
    }

    /// A Get or Set of a type the model has no variables of (Float32, Int8, …, Binary, Clock):
    /// an error naming the first value reference.
    pub fn no_such_type(&self, vrs: &[u32], ty: &str) -> Result<(), Failure> {
        match vrs.first() {
            None => Ok(()),
            Some(&vr) => Err(Failure::error(match self.setup.view.get(vr) {
                Some(v) => format!("value reference {vr} is {} ({}), not {ty}", v.name, xml_type(v.ty)),
                None => format!("unknown {ty} value reference {vr}"),
            })),
        }
    }
}

/// The FMI 3.0 element name of a type.
pub fn xml_type(ty: Type) -> &'static str {
    match ty {
        Type::Real => "Float64",
        Type::Integer => "Int32",
        Type::Boolean => "Boolean",
        Type::String => "String",
    }
}

/// Why `vr` is not a value reference of type `ty`.
#[cold]
fn type_error(v: Option<&Variable>, vr: u32, ty: Type) -> Failure {
    match v {
        Some(v) => {
            Failure::error(format!("value reference {vr} is {} ({}), not {}", v.name, xml_type(v.ty), xml_type(ty)))
        }
        None => Failure::error(format!("unknown {} value reference {vr}", xml_type(ty))),
    }
}
