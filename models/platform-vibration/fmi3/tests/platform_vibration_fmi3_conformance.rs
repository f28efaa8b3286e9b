//! PlatformVibration's FMI 3.0 exports in process: the FMI 3.0 conformance suite and its run
//! against the FMI 2.0 exports bit for bit under a varying excitation. The model has no
//! per-channel rows, so its FMI 3.0 variables are the FMI 2.0 scalars (and `time`).

use fmi3_export::Kind;
use fmi3_host::conformance::Suite;
use platform_vibration::PlatformVibration;

static API: fmi3_host::Api = fmi3_host::in_process!(platform_vibration_fmi3::ffi);
static FMI2: fmi2_host::Api = fmi2_host::in_process!(platform_vibration_fmi2::ffi);

/// The excitation at step `k`: sines of 100 N, 200 N and 5 N·m at different frequencies.
fn inputs(k: usize, name: &str) -> Option<f64> {
    let t = k as f64 * 1e-3;
    match name {
        "excitation.Fx" => Some(100.0 * (30.0 * t).sin()),
        "excitation.Fy" => Some(-200.0 * (70.0 * t).cos()),
        "excitation.Mz" => Some(5.0 * (110.0 * t).sin()),
        _ => None,
    }
}

fmi3_host::conformance_tests!(
    API,
    FMI2,
    PlatformVibration,
    platform_vibration_fmi3::TOKEN,
    platform_vibration_fmi3::ffi,
    inputs = inputs
);

#[test]
fn every_variable_keeps_its_fmi2_name() {
    let s = Suite::<PlatformVibration>::new(&API, &FMI2, platform_vibration_fmi3::TOKEN);
    let view = s.view();
    assert!(view.iter().all(|v| v.kind != Kind::Array));
    let names: Vec<&str> = view.iter().skip(1).map(|v| v.name.as_str()).collect();
    let rows: Vec<String> = platform_vibration::variables::table().into_iter().map(|v| v.name).collect();
    assert_eq!(names, rows);
}
