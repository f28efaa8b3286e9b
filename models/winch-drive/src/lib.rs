//! WinchDrive: the four winch drives of the cable-driven machine as an FMI 2.0
//! Co-Simulation model. Each channel `drive[i]` is a permanent-magnet servo motor behind a
//! gear, driven by a digital PI current loop with bus-voltage and current limits; CableCut's
//! wire torques are its demands, the spool speeds its inputs (docs/winch-drive.md).
//!
//! - [`drive`]: the physics, pure Rust;
//! - [`variables`]: the one table of FMI variables;
//! - [`model`]: [`WinchDrive`], implementing [`fmi2_export::Model`].
//!
//! The shared library's 34 exports are in the crate `winch-drive-fmi2`, so that the packager
//! can link this crate beside CableCut's without two export sets.

#![deny(unsafe_code)]

pub mod drive;
pub mod model;
pub mod variables;

pub use model::{GUID, WinchDrive};

/// The modelIdentifier, also the name of the shared library in the .fmu.
pub const MODEL_IDENTIFIER: &str = "WinchDrive";
