//! WinchDrive's FMI 3.0 exports in process: the FMI 3.0 conformance suite, its run against
//! the FMI 2.0 exports bit for bit under varying torque demands and speeds, and the
//! per-drive variables as arrays of 4.

use fmi3_export::Kind;
use fmi3_host::conformance::Suite;
use winch_drive::WinchDrive;

static API: fmi3_host::Api = fmi3_host::in_process!(winch_drive_fmi3::ffi);
static FMI2: fmi2_host::Api = fmi2_host::in_process!(winch_drive_fmi2::ffi);

/// Each drive's torque demand and speed at step `k`: sines of 1000 N·m and 5 rad/s, out of
/// phase from drive to drive, so that the current loops move and the limits are reached.
fn inputs(k: usize, name: &str) -> Option<f64> {
    let i: f64 = name.strip_prefix("drive[")?.split(']').next()?.parse().ok()?;
    let t = k as f64 * 1e-3;
    match name.rsplit('.').next()? {
        "torqueDemand" => Some(1000.0 * (40.0 * t + i).sin()),
        "speed" => Some(5.0 * (10.0 * t + 2.0 * i).sin()),
        _ => None,
    }
}

fmi3_host::conformance_tests!(API, FMI2, WinchDrive, winch_drive_fmi3::TOKEN, winch_drive_fmi3::ffi, inputs = inputs);

#[test]
fn the_drives_are_arrays_of_four() {
    let s = Suite::<WinchDrive>::new(&API, &FMI2, winch_drive_fmi3::TOKEN).inputs(inputs);
    let view = s.view();
    let arrays: Vec<&str> = view.iter().filter(|v| v.kind == Kind::Array).map(|v| v.name.as_str()).collect();
    assert_eq!(arrays.len(), 11, "{arrays:?}");
    assert!(view.iter().filter(|v| v.kind == Kind::Array).all(|v| v.rows.len() == 4));
    assert!(arrays.contains(&"drive.torqueDemand") && arrays.contains(&"drive.torque"));
    let (outputs, scalars) = fmi3_host::conformance::fmi3_run_equals_the_fmi2_run_bit_for_bit(&s);
    assert_eq!((outputs, scalars), (9, 0), "every output is a drive's");
}
