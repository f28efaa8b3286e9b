//! PlatformVibration: the small motion of CableCut's platform about its planned path,
//! M δq̈ + C δq̇ + K δq = w, as a model ([`vibration`], pure physics), its FMI variable
//! table ([`variables`]) and its [`fmi2_export::Model`] ([`model`]). The 34 exports of the
//! FMU's shared library are in the `platform-vibration-fmi2` package, so that the packager can
//! link this table beside CableCut's without two export sets in one binary.
//! See docs/platform-vibration.md.

#![deny(unsafe_code)]

pub mod model;
pub mod variables;
pub mod vibration;

pub use model::{GUID, MODEL_IDENTIFIER, PlatformVibration};

/// An instance of PlatformVibration, as the exports hold it.
pub type Instance = fmi2_export::Instance<PlatformVibration>;
