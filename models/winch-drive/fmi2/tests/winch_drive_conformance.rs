//! The workspace's FMI 2.0 conformance suite (`fmi2_host::conformance`: state table, misuse,
//! FMU state and serialization), the same checks CableCut passes, run against WinchDrive's
//! exports. StepFailed is reached through the layer (the drive never discards a step with
//! its default parameters).

static API: fmi2_host::Api = fmi2_host::in_process!(winch_drive_fmi2::ffi);
fmi2_host::conformance_tests!(API, winch_drive::WinchDrive);
