//! PlatformVibration.fmu's shared library: the 34 FMI 2.0 Co-Simulation exports of
//! [`platform_vibration::PlatformVibration`], emitted by the generic layer's macro. Nothing
//! else lives here; the model, its table and its `fmi2_export::Model` are in
//! `platform_vibration`.

#![deny(unsafe_code)]

pub use platform_vibration::{GUID, MODEL_IDENTIFIER, PlatformVibration};

/// The exports of PlatformVibration's shared library.
#[allow(unsafe_code, missing_docs)]
pub mod ffi {
    fmi2_export::export_fmi2!(platform_vibration::PlatformVibration);
}
