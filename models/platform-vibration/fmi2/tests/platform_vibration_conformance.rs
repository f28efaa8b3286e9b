//! The workspace's FMI 2.0 conformance suite (`fmi2_host::conformance`: state table, misuse,
//! FMU state and serialization), the same checks CableCut passes, run against
//! PlatformVibration's exports. StepFailed is reached through the layer (the model never
//! discards a step with its default inputs).

static API: fmi2_host::Api = fmi2_host::in_process!(platform_vibration_fmi2::ffi);
fmi2_host::conformance_tests!(API, platform_vibration::PlatformVibration);
