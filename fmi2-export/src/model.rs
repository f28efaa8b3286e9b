//! What a model implements to become an FMU.

use std::ffi::CStr;

use crate::logger::Logger;
use crate::masks::States;
use crate::state::{StateReader, StateWriter};
use crate::status::{Failure, Outcome};
use crate::variables::{Unit, Variable, Variables};

/// What the layer tells a model at every call: the state the instance is in, the current
/// communication point, and the host's logger.
pub struct Context<'a> {
    pub state: States,
    pub time: f64,
    pub log: &'a Logger,
}

/// `<DefaultExperiment>`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Experiment {
    pub start: f64,
    pub stop: f64,
    pub step: f64,
}

/// What the model description says about a model besides its variables.
pub struct Info {
    /// The modelIdentifier: a C identifier, also the name of the shared library in the .fmu.
    pub identifier: &'static str,
    pub name: &'static str,
    pub description: &'static str,
    pub author: &'static str,
    pub version: &'static str,
    /// The GUID compiled into the library (see [`crate::build_guid`]).
    pub guid: &'static str,
    /// What each of [`crate::logger::CATEGORIES`] carries, in that order.
    pub log_categories: [&'static str; 5],
    /// `<UnitDefinitions>`, in this order: every unit a variable uses (checked when the XML is
    /// written).
    pub units: &'static [Unit],
    pub experiment: Experiment,
    /// The first 8 bytes of the model's serialized FMU state.
    pub state_magic: [u8; 8],
    /// Bumped when the model's state bytes change; older bytes are then refused.
    pub state_version: u16,
    /// An HTML fragment for documentation/index.html, between the title and the variables.
    pub documentation: &'static str,
    /// Appended to the error of fmi2SetRealInputDerivatives: what to do instead (may be "").
    pub no_input_derivatives: &'static str,
}

/// A model as the layer sees it. Every call is made only in a state FMI allows it in, and a
/// `set_*` only for a row that may be set in that state, with a value the table admits (finite
/// for Real; within `[min, max]` for inputs and Integer rows; a Boolean as `bool`). What a
/// snapshot (fmi2GetFMUstate) restores is a clone of the model, so the model keeps all its
/// state in itself and none elsewhere.
pub trait Model: Clone + Sized + 'static {
    /// The typed key of a table row.
    type Key: Copy + std::fmt::Debug + PartialEq + 'static;

    fn info() -> &'static Info;

    /// The variable table and its index; a row's value reference is its index. Built once
    /// per process ([`Variables::new`]).
    fn variables() -> &'static Variables<Self::Key>;

    /// The model with its start values (fmi2Instantiate, fmi2Reset).
    fn new() -> Self;

    /// Brings the outputs up to date for reading at `cx.time`: called once per Get call,
    /// before the first output it reads.
    fn update_outputs(&mut self, cx: &Context) -> Result<(), Failure>;

    /// The value of a row of type Real: a parameter, an input, or an output as of the last
    /// [`Model::update_outputs`]. `None` only if the row has no such value (a bug).
    fn get_real(&self, var: &Variable<Self::Key>) -> Option<f64>;
    fn set_real(&mut self, var: &Variable<Self::Key>, v: f64, cx: &Context) -> Result<(), Failure>;

    fn get_integer(&self, _var: &Variable<Self::Key>) -> Option<i32> {
        None
    }
    fn set_integer(&mut self, var: &Variable<Self::Key>, _v: i32, _cx: &Context) -> Result<(), Failure> {
        Err(no_value(var))
    }
    fn get_boolean(&self, _var: &Variable<Self::Key>) -> Option<bool> {
        None
    }
    fn set_boolean(&mut self, var: &Variable<Self::Key>, _v: bool, _cx: &Context) -> Result<(), Failure> {
        Err(no_value(var))
    }
    /// The string stays valid until the next call on this model.
    fn get_string(&self, _var: &Variable<Self::Key>) -> Option<&CStr> {
        None
    }
    /// `v` is the host's and valid only during the call: copy it.
    fn set_string(&mut self, var: &Variable<Self::Key>, _v: &CStr, _cx: &Context) -> Result<(), Failure> {
        Err(no_value(var))
    }

    /// fmi2ExitInitializationMode: validate the parameters (an error names the variable)
    /// and compute the outputs at the start time.
    fn initialize(&mut self, cx: &Context) -> Outcome;

    /// fmi2DoStep from the communication point `tc` (= `cx.time` within the layer's
    /// tolerance) over `h` > 0, `tc + h` finite and within the stop time: inputs held,
    /// outputs at `tc + h`. A [`Failure::discard`] leaves the last outputs in force, and the
    /// layer moves the instance to StepFailed.
    fn do_step(&mut self, tc: f64, h: f64, cx: &Context) -> Outcome;

    /// The model's own state bytes beyond its parameters and inputs, which the layer stores
    /// from the table (history, flags, caches that decide future outputs). The layer stores
    /// numbers only: String parameters and inputs are the model's to save here.
    fn save(&self, w: &mut StateWriter);

    /// Reads what [`Model::save`] wrote, into `self`, whose parameters and inputs have
    /// already been restored. Any inconsistency is an error, never a panic.
    fn load(&mut self, r: &mut StateReader) -> Result<(), String>;
}

/// A row whose value the model does not provide (the table and the model disagree: a bug).
#[cold]
pub fn no_value<K>(var: &Variable<K>) -> Failure {
    Failure::error(format!("{} is not a {} variable with a value", var.name, var.ty.xml()))
}
