//! PlatformVibration.fmu as an FMI 3.0 Co-Simulation FMU: every fmi3 export of [`platform_vibration::PlatformVibration`], the
//! model of the FMI 2.0 FMU, emitted by the FMI 3.0 layer's macro (docs/fmi3.md).

#![deny(unsafe_code)]

/// The instantiation token of modelDescription/fmi3/modelDescription.xml, compiled in by
/// build.rs.
pub const TOKEN: &str = env!("PLATFORM_VIBRATION_FMI3_TOKEN");

/// The exports of PlatformVibration's FMI 3.0 shared library.
#[allow(unsafe_code, missing_docs)]
pub mod ffi {
    fmi3_export::export_fmi3!(platform_vibration::PlatformVibration, super::TOKEN);
}
