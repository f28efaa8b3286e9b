//! The partner FMUs of the test bench, WinchDrive.fmu and PlatformVibration.fmu, imported by
//! the rust-fmi crate like CableCut.fmu: a WinchDrive run equals the winch-drive crate's
//! physics bit for bit, and PlatformVibration settles to K⁻¹w (nalgebra's LU) under the K
//! of its start values.

mod common;

use std::path::PathBuf;

use common::{capture_log, ok, var};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::schema::fmi2::ScalarVariableElement;
use fmi::traits::FmiImport;
use nalgebra::{Matrix3, Vector3};
use winch_drive::drive::{CHANNELS, Demand, Drives, Params};

/// target/fmu/<identifier>.fmu, next to the CableCut.fmu under test.
fn import(identifier: &str) -> Fmi2Import {
    let dir = common::fmu_path().parent().map(PathBuf::from).expect("the FMU's folder");
    let path = dir.join(format!("{identifier}.fmu"));
    assert!(path.is_file(), "{} does not exist: run `cargo run --release -p fmu` first", path.display());
    fmi::import::from_path::<Fmi2Import>(&path).unwrap_or_else(|e| panic!("import {}: {e}", path.display()))
}

fn vr(import: &Fmi2Import, name: &str) -> u32 {
    var(import.model_description(), name).value_reference
}

fn start(import: &Fmi2Import, name: &str) -> f64 {
    match &var(import.model_description(), name).elem {
        ScalarVariableElement::Real(r) => r.start.expect("a start value"),
        _ => panic!("{name} is not a Real"),
    }
}

#[test]
fn winch_drive_equals_its_physics() {
    capture_log();
    let import = import("WinchDrive");
    assert_eq!(import.model_description().model_name, "WinchDrive");
    let mut inst = import.instantiate_cs("drive", false, true).expect("instantiate");
    let demand: [Demand; CHANNELS] = std::array::from_fn(|w| Demand {
        torque: [264.1, 1078.6, -300.0, 2500.0][w],
        speed: [-4.0, 3.3, 0.5, -1.0][w],
    });
    let h = 1e-3;
    ok(Common::setup_experiment(&mut inst, None, 0.0, Some(0.2)), "setup");
    ok(Common::enter_initialization_mode(&mut inst), "enter");
    // Held from the start: drives settled on the first demand, then a step to the second.
    let first: [Demand; CHANNELS] = std::array::from_fn(|w| Demand { torque: 0.5 * demand[w].torque, ..demand[w] });
    let set = |inst: &mut fmi::fmi2::instance::InstanceCS, d: &[Demand; CHANNELS]| {
        for (w, d) in d.iter().enumerate() {
            let vrs = [
                vr(&import, &format!("drive[{}].torqueDemand", w + 1)),
                vr(&import, &format!("drive[{}].speed", w + 1)),
            ];
            ok(inst.set_real(&vrs, &[d.torque, d.speed]), "set the demand");
        }
    };
    set(&mut inst, &first);
    ok(Common::exit_initialization_mode(&mut inst), "exit");
    set(&mut inst, &demand);

    let p = Params::default();
    let c = p.controller().expect("the default drive");
    let mut model = Drives::new(0.0);
    model.settle(&c, &first);
    let outputs: Vec<u32> = (1..=CHANNELS)
        .flat_map(|w| ["torque", "current", "voltage", "energy"].map(|q| vr(&import, &format!("drive[{w}].{q}"))))
        .collect();
    // The FMU steps from its own clock (the last tc + h), as the layer keeps it.
    let mut now = 0.0;
    for k in 0..200 {
        let t = k as f64 * h;
        inst.do_step(t, h, true).expect("fmi2DoStep");
        model.advance(&c, now, t + h, &demand).expect("the physics' step");
        now = t + h;
        let mut got = vec![f64::NAN; outputs.len()];
        ok(inst.get_real(&outputs, &mut got), "get");
        for w in 0..CHANNELS {
            let ch = &model.channels[w];
            let want = [ch.torque(&p), ch.current, ch.voltage, ch.energy.electrical];
            for q in 0..4 {
                assert_eq!(got[4 * w + q].to_bits(), want[q].to_bits(), "drive[{}] output {q} at step {k}", w + 1);
            }
        }
    }
    // The fourth drive asked for more than its current limit gives: 2.5 kN·m clamped.
    let limit = p.gear_ratio * p.motor.torque_constant * p.current_limit;
    let mut t4 = [0.0];
    ok(inst.get_real(&[vr(&import, "drive[4].torque")], &mut t4), "get");
    assert!((t4[0] - limit).abs() < 1e-6 * limit, "{} vs {limit}", t4[0]);
    ok(Common::terminate(&mut inst), "terminate");
}

#[test]
fn platform_vibration_settles_to_the_static_deflection() {
    capture_log();
    let import = import("PlatformVibration");
    let s = |k: &str| start(&import, &format!("stiffness.{k}"));
    let k = Matrix3::new(s("xx"), s("xy"), s("xphi"), s("xy"), s("yy"), s("yphi"), s("xphi"), s("yphi"), s("phiphi"));
    let w = Vector3::new(250.0, -120.0, 8.0);
    let mut inst = import.instantiate_cs("vibration", false, true).expect("instantiate");
    ok(Common::setup_experiment(&mut inst, None, 0.0, None), "setup");
    ok(Common::enter_initialization_mode(&mut inst), "enter");
    ok(Common::exit_initialization_mode(&mut inst), "exit");
    let inputs = ["excitation.Fx", "excitation.Fy", "excitation.Mz"].map(|n| vr(&import, n));
    ok(inst.set_real(&inputs, w.as_slice()), "set the excitation");
    let h = 1e-3;
    for n in 0..20_000 {
        inst.do_step(n as f64 * h, h, true).expect("fmi2DoStep");
    }
    let mut q = [f64::NAN; 3];
    ok(inst.get_real(&["deviation.x", "deviation.y", "deviation.phi"].map(|n| vr(&import, n)), &mut q), "get");
    let exact = k.lu().solve(&w).expect("K is regular");
    let err = (Vector3::from(q) - exact).norm() / exact.norm();
    assert!(err < 1e-9, "deviation {q:?} vs K^-1 w {exact:?}: {err:e}");
    ok(Common::terminate(&mut inst), "terminate");
}
