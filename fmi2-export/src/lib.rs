//! A generic FMI 2.0 Co-Simulation export layer.
//!
//! A model implements one trait, [`Model`]: its variables as one table ([`Variable`] rows),
//! its start values, get and set by row, validation at initialization, `do_step`, and the
//! bytes of its state. The layer owns everything else:
//!
//! - the state machine of FMI 2.0 §4.2.4, with the allowed states of every function as data
//!   ([`masks`]), and the checks of §2.2 on what may be set when ([`instance`]);
//! - the handle registry ([`registry`]): a NULL, freed or foreign instance pointer gets
//!   `fmi2Error`, never a crash;
//! - the host logger and its categories ([`logger`]), `catch_unwind` at every export and the
//!   status mapping ([`status`]);
//! - FMU state: snapshots, and the framing of serialized state (magic, version, GUID, length,
//!   checksum) around the model's bytes ([`state`]);
//! - the 34 exports, emitted once per shared library by [`export_fmi2!`];
//! - with the `description` feature, modelDescription.xml, documentation/index.html and a
//!   Markdown variable list generated from the table, and the content-derived GUID.
//!
//! All unsafe code is in [`ffi`] (the exports and the pointer handling) and [`callbacks`] (the
//! call of the host's variadic logger). The modules form a chain without cycles:
//! `types → callbacks → logger → masks → status → variables → state → model → instance → ffi`.
//!
//! # Example
//!
//! A model crate (built as a `cdylib`) implements [`Model`] for its type and emits the
//! exports once:
//!
//! ```ignore
//! #[allow(unsafe_code)]
//! pub mod ffi {
//!     fmi2_export::export_fmi2!(crate::Counter);
//! }
//! ```
//!
//! See `docs/architecture.md` of the cablecut repository for the layers and how to add a model.

#![deny(unsafe_code)]

#[allow(unsafe_code)]
pub mod callbacks;
#[cfg(feature = "description")]
pub mod description;
#[allow(unsafe_code)]
pub mod ffi;
pub mod instance;
pub mod logger;
pub mod masks;
pub mod model;
pub mod registry;
pub mod state;
pub mod status;
pub mod types;
pub mod units;
pub mod variables;

pub use instance::Instance;
pub use logger::Logger;
pub use masks::States;
pub use model::{Context, Experiment, Info, Model};
pub use state::{StateReader, StateWriter};
pub use status::{Failure, Outcome};
pub use variables::{Base, Causality, DisplayUnit, Type, Unit, Variability, Variable};

/// The GUID of a committed modelDescription.xml, for a model crate's `build.rs`: reads the
/// `guid` attribute of the file at `path` (relative to the crate) and sets the compile-time
/// environment variable `env` to it, so that `env!(env)` gives the GUID fmi2Instantiate
/// checks. A missing file gives the all-zero GUID (the packager then asks for `--bless`).
pub fn build_guid(path: &str, env: &str) {
    build_attribute(path, "guid", env);
}

/// [`build_guid`] for any attribute holding a GUID (FMI 3.0's `instantiationToken`): the
/// value of the first `attribute="…"` of the file.
pub fn build_attribute(path: &str, attribute: &str, env: &str) {
    println!("cargo:rerun-if-changed={path}");
    let needle = format!(" {attribute}=\"");
    let guid = std::fs::read_to_string(path)
        .ok()
        .and_then(|xml| {
            let start = xml.find(&needle)? + needle.len();
            let len = xml[start..].find('"')?;
            Some(xml[start..start + len].to_owned())
        })
        .unwrap_or_else(|| "{00000000-0000-0000-0000-000000000000}".to_owned());
    println!("cargo:rustc-env={env}={guid}");
}
