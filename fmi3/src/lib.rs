//! CableCut.fmu as an FMI 3.0 Co-Simulation FMU: every fmi3 export of
//! [`cablecut::fmi2::CableCut`], the model of the FMI 2.0 FMU, emitted by the FMI 3.0 layer's
//! macro. The per-wire rows of the table (`wire[i].tension`, `spool[i].radius`, …) are the
//! arrays `wire.tension`, `spool.radius`, … of dimension 4 (see docs/fmi3.md).

#![deny(unsafe_code)]

/// The instantiation token of modelDescription/fmi3/modelDescription.xml, compiled in by
/// build.rs.
pub const TOKEN: &str = env!("CABLECUT_FMI3_TOKEN");

/// The exports of CableCut's FMI 3.0 shared library.
#[allow(unsafe_code, missing_docs)]
pub mod ffi {
    fmi3_export::export_fmi3!(cablecut::fmi2::CableCut, super::TOKEN);
}
