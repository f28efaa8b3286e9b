//! WinchDrive.fmu's shared library: the 34 fmi2 exports of [`winch_drive::WinchDrive`],
//! emitted by the layer's macro. Everything else is in the `winch-drive` crate; this one
//! exists so that the packager, which links every model's table, never links two export
//! sets (docs/architecture.md, "Adding a model").

#![deny(unsafe_code)]

/// The exports of WinchDrive's shared library.
#[allow(unsafe_code, missing_docs)]
pub mod ffi {
    fmi2_export::export_fmi2!(winch_drive::WinchDrive);
}
