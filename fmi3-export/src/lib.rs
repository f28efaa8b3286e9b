//! A generic FMI 3.0 Co-Simulation export layer, over the same [`Model`] trait as the FMI 2.0
//! layer (`fmi2-export`), whose version-neutral parts it builds on: the model trait and its
//! table, the safe instance (lifecycle, communication-point and step checks, what may be set
//! when, snapshots and the serialized-state frame), the logger, the handle registry, the
//! status of a finished call and the FMU-state bodies. What is FMI 3.0's is here:
//!
//! - the C types and fmi3Status ([`types`]);
//! - the FMI 3.0 state machine, with the allowed states of every function as data
//!   ([`masks`]), read off the shared instance's state;
//! - the FMI 3.0 variables ([`variables`]): the table's `name[i].field` families as arrays
//!   `name.field` with a dimension, the rest as they are, `time` as the independent variable,
//!   value references generated;
//! - Get and Set over arrays (`nValues` values, flattened in value-reference order) and
//!   fmi3DoStep with its out-arguments ([`instance`]);
//! - every function of the FMI 3.0 API, emitted once per shared library by [`export_fmi3!`],
//!   those of capabilities the FMU lacks returning fmi3Error with a message ([`ffi`]);
//! - with the `description` feature, the FMI 3.0 modelDescription.xml and
//!   documentation/index.html from the table, and the content-derived instantiation token.
//!
//! All unsafe code is in [`ffi`].
//!
//! # Example
//!
//! ```ignore
//! #[allow(unsafe_code)]
//! pub mod ffi {
//!     fmi3_export::export_fmi3!(my_model::Counter, env!("COUNTER_FMI3_TOKEN"));
//! }
//! ```

#![deny(unsafe_code)]

#[cfg(feature = "description")]
pub mod description;
#[allow(unsafe_code)]
pub mod ffi;
pub mod instance;
pub mod masks;
pub mod types;
pub mod variables;

pub use fmi2_export::Model;
pub use instance::{Instance, Setup};
pub use masks::States;
pub use variables::{Kind, Variable, View};

/// For a model crate's `build.rs`: compiles the instantiationToken of the committed FMI 3.0
/// modelDescription.xml at `path` into the environment variable `env`.
pub fn build_token(path: &str, env: &str) {
    fmi2_export::build_attribute(path, "instantiationToken", env);
}
