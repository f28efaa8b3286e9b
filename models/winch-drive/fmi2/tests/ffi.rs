//! WinchDrive through its 34 exports, in process: a run equals the physics called directly,
//! outputs have no direct feedthrough, FMU state get/set/serialize reproduces a run bit for
//! bit, and what the model refuses it refuses with a status, never a panic. (The generic
//! misuse suite of the layer is wired to this crate separately.)

use fmi2_export::state::{self, Owner};
use fmi2_export::types::fmi2Status::{self, fmi2Discard, fmi2Error, fmi2OK};
use fmi2_export::{Model, StateReader};
use fmi2_host::{Api, Instance};
use winch_drive::WinchDrive;
use winch_drive::drive::{CHANNELS, Demand, Drives, Params};
use winch_drive::variables::{Causality, Type, table};

static API: Api = fmi2_host::in_process!(winch_drive_fmi2::ffi);

fn vr(name: &str) -> u32 {
    fmi2_host::vr(&table(), name)
}

/// The Real outputs' value references, in table order.
fn real_outputs() -> Vec<u32> {
    table().iter().filter(|v| v.causality == Causality::Output && v.ty == Type::Real).map(|v| v.vr).collect()
}

fn boolean_outputs() -> Vec<u32> {
    table().iter().filter(|v| v.causality == Causality::Output && v.ty == Type::Boolean).map(|v| v.vr).collect()
}

/// The demand of step k: torques and speeds that vary, some beyond the current limit.
fn demand(k: usize) -> [Demand; CHANNELS] {
    let t = k as f64 * 1e-3;
    std::array::from_fn(|w| Demand {
        torque: [400.0, 1078.6, -250.0, 3000.0][w] * (1.0 + 0.5 * (7.0 * t + w as f64).sin()),
        speed: 4.1 * (3.0 * t + w as f64).cos(),
    })
}

fn set_demand(fmu: &Instance, d: &[Demand; CHANNELS]) {
    for (w, d) in d.iter().enumerate() {
        let vrs = [vr(&format!("drive[{}].torqueDemand", w + 1)), vr(&format!("drive[{}].speed", w + 1))];
        assert_eq!(fmu.set_reals(&vrs, &[d.torque, d.speed]), fmi2OK);
    }
}

/// All outputs, Reals as bits and Booleans.
fn outputs(fmu: &Instance) -> (Vec<u64>, Vec<i32>) {
    let (s, r) = fmu.reals(&real_outputs());
    assert_eq!(s, fmi2OK);
    let (s, b) = fmu.booleans(&boolean_outputs());
    assert_eq!(s, fmi2OK);
    (r.iter().map(|x| x.to_bits()).collect(), b)
}

/// An instance that keeps every message.
fn instance(name: &str) -> Instance<'static> {
    Instance::instantiate(&API, name, winch_drive::GUID, false, fmi2_host::Log::new()).expect("fmi2Instantiate")
}

fn started(name: &str) -> Instance<'static> {
    let fmu = instance(name);
    fmu.init(0.0, None);
    fmu
}

/// Steps k0 … k1 − 1 of 1 ms, with the demand of each step set before it; the outputs after each.
fn run(fmu: &Instance, k0: usize, k1: usize) -> Vec<(Vec<u64>, Vec<i32>)> {
    (k0..k1)
        .map(|k| {
            set_demand(fmu, &demand(k));
            assert_eq!(fmu.do_step(k as f64 * 1e-3, 1e-3), fmi2OK);
            outputs(fmu)
        })
        .collect()
}

#[test]
fn a_run_through_the_exports_is_the_physics() {
    let fmu = started("run");
    let c = Params::default().controller().unwrap();
    let mut d = Drives::new(0.0);
    let mut now = 0.0;
    let mut saturated = [0; CHANNELS];
    for k in 0..200 {
        set_demand(&fmu, &demand(k));
        let tc = k as f64 * 1e-3;
        assert_eq!(fmu.do_step(tc, 1e-3), fmi2OK);
        // The layer's clock: the step starts at the last tc + h and ends at tc + h.
        d.advance(&c, now, tc + 1e-3, &demand(k)).unwrap();
        now = tc + 1e-3;
        let (s, r) = fmu.reals(&real_outputs());
        assert_eq!(s, fmi2OK);
        let p = &c.params;
        for w in 0..CHANNELS {
            let ch = &d.channels[w];
            let want = [
                ch.torque(p),
                ch.current,
                ch.voltage,
                ch.power(),
                ch.energy.electrical,
                ch.reference,
                ch.energy.copper,
                ch.energy.mechanical,
            ];
            assert_eq!(r[8 * w..8 * w + 8].iter().map(|x| x.to_bits()).collect::<Vec<_>>(), want.map(f64::to_bits));
            let (_, b) = fmu.booleans(&[vr(&format!("drive[{}].saturated", w + 1))]);
            assert_eq!(b[0], ch.saturated as i32);
            saturated[w] += b[0];
        }
    }
    // Drive 4 asks for up to 4.5 kN·m, beyond the 1.8 kN·m the limit allows, in the first
    // ~80 steps; the others stay within it but for the voltage at the first sample.
    assert!(saturated[3] > 40, "{saturated:?}");
    assert!(saturated[..3].iter().all(|&n| n <= 1), "{saturated:?}");
    fmu.assert_log_clean();
}

/// Outputs are the drives' state: setting inputs (in initialization mode, de-energized
/// start, and between steps) changes no output until the next fmi2DoStep.
#[test]
fn outputs_do_not_change_between_set_and_get() {
    let fmu = instance("feedthrough");
    assert_eq!(fmu.setup(0.0, None), fmi2OK);
    assert_eq!(fmu.set_boolean(vr("drive.startSettled"), false), fmi2OK);
    assert_eq!(fmu.enter_init(), fmi2OK);
    let before = outputs(&fmu);
    set_demand(&fmu, &demand(3));
    assert_eq!(outputs(&fmu), before, "in initialization mode");
    assert_eq!(fmu.exit_init(), fmi2OK);
    assert_eq!(outputs(&fmu), before, "after initialization");
    run(&fmu, 0, 20);
    let before = outputs(&fmu);
    set_demand(&fmu, &[Demand { torque: -1e5, speed: 50.0 }; CHANNELS]);
    assert_eq!(outputs(&fmu), before, "between steps");
    set_demand(&fmu, &demand(20));
    assert_eq!(fmu.do_step(0.02, 1e-3), fmi2OK);
    assert_ne!(outputs(&fmu), before);
}

/// fmi2GetFMUstate/SetFMUstate and the serialized bytes, in this instance and in a fresh
/// one, reproduce the rest of a run bit for bit.
#[test]
fn fmu_state_round_trips_reproduce_the_run() {
    let fmu = started("state");
    run(&fmu, 0, 50);
    let bytes = fmu.serialize();
    let mut handle = std::ptr::null_mut();
    assert_eq!(fmu.get_state(&mut handle), fmi2OK);
    let reference = run(&fmu, 50, 120);

    assert_eq!(fmu.set_state(handle), fmi2OK);
    assert_eq!(run(&fmu, 50, 120), reference, "after fmi2SetFMUstate");
    assert_eq!(fmu.free_state(&mut handle), fmi2OK);

    assert_eq!(fmu.restore_bytes(&bytes), fmi2OK);
    assert_eq!(run(&fmu, 50, 120), reference, "after deserializing in the same instance");

    let fresh = instance("fresh");
    assert_eq!(fresh.restore_bytes(&bytes), fmi2OK);
    assert_eq!(run(&fresh, 50, 120), reference, "after deserializing in a fresh instance");
    assert_eq!(fresh.serialize().len(), bytes.len());

    // Reset, then the same run from the start, equals the first.
    assert_eq!(fmu.reset(), fmi2OK);
    fmu.init(0.0, None);
    let again = run(&fmu, 0, 120);
    assert_eq!(again[50..], reference[..]);
    fmu.assert_log_clean();
    fresh.assert_log_clean();
}

/// The model's part of the state bytes is validated: a current that is NaN, a voltage beyond
/// the bus, a flag byte that is not 0 or 1 — each re-framed with a valid checksum — are
/// refused with fmi2Error and a message; every truncation too.
#[test]
fn invalid_state_bytes_are_refused() {
    let fmu = started("bad state");
    run(&fmu, 0, 10);
    let bytes = fmu.serialize();
    let info = WinchDrive::info();
    let owner = Owner { magic: &info.state_magic, version: info.state_version, guid: info.guid };
    let payload = state::unframe(&bytes, owner).unwrap().to_vec();
    assert_eq!(&bytes[..8], b"WINCHDRV");
    // The model's bytes end the payload: per channel 4 f64, 2 flags, 3 f64.
    let per_channel = 4 * 8 + 2 + 3 * 8;
    let first = payload.len() - CHANNELS * per_channel;
    let mut cases: Vec<(&str, Vec<u8>)> = Vec::new();
    let mut nan = payload.clone();
    nan[first..first + 8].copy_from_slice(&f64::NAN.to_le_bytes());
    cases.push(("NaN", nan));
    let mut volts = payload.clone();
    volts[first + 16..first + 24].copy_from_slice(&1e4f64.to_le_bytes());
    cases.push(("beyond its limit", volts));
    let mut flag = payload.clone();
    flag[first + 32] = 7;
    cases.push(("invalid boolean", flag));
    let mut loss = payload.clone();
    loss[first + 34 + 8..first + 34 + 16].copy_from_slice(&(-1.0f64).to_le_bytes());
    cases.push(("negative copper loss", loss));
    for (what, p) in cases {
        fmu.clear_log();
        assert_eq!(fmu.restore_bytes(&state::frame(owner, &p)), fmi2Error, "{what}");
        fmu.assert_logged(fmi2Error, &[what]);
    }
    for cut in [0, 8, bytes.len() / 2, bytes.len() - 1] {
        assert_eq!(fmu.restore_bytes(&bytes[..cut]), fmi2Error);
    }
    // The instance is in Error now; a valid state still restores (FMI 2.0 allows it there).
    assert_eq!(fmu.restore_bytes(&bytes), fmi2OK);
    let mut r = StateReader::new(&payload[first - 17..first]);
    assert!(r.bool().unwrap(), "saved initialized");
}

#[test]
fn invalid_parameters_fail_initialization_by_name() {
    let fmu = instance("params");
    assert_eq!(fmu.setup(0.0, None), fmi2OK);
    assert_eq!(fmu.set_real(vr("drive.bandwidth"), 1e5), fmi2OK);
    assert_eq!(fmu.enter_init(), fmi2OK);
    assert_eq!(fmu.exit_init(), fmi2Error);
    fmu.assert_logged(fmi2Error, &["drive.bandwidth", "half the sampling rate"]);
    let fmu = instance("negative");
    assert_eq!(fmu.set_real(vr("motor.resistance"), -1.0), fmi2OK);
    assert_eq!(fmu.setup(0.0, None), fmi2OK);
    assert_eq!(fmu.enter_init(), fmi2OK);
    assert_eq!(fmu.exit_init(), fmi2Error);
    fmu.assert_logged(fmi2Error, &["motor.resistance", "must be positive"]);
    // Parameters are fixed after initialization.
    let fmu = started("fixed");
    assert_eq!(fmu.set_real(vr("gear.ratio"), 40.0), fmi2Error);
    assert_eq!(fmu.set_boolean(vr("drive.antiWindup"), false), fmi2Error);
}

/// A step of more than 1e8 control periods is discarded (the loop is bounded), leaving the
/// outputs as they were and the FMU asking to terminate; so is an overflow.
#[test]
fn steps_that_cannot_be_computed_are_discarded() {
    let fmu = started("long");
    run(&fmu, 0, 5);
    let before = outputs(&fmu);
    assert_eq!(fmu.do_step(5e-3, 1e5), fmi2Discard);
    fmu.assert_logged(fmi2Discard, &["control periods"]);
    assert_eq!(outputs(&fmu), before);
    assert!(fmu.terminated());

    let fmu = started("overflow");
    set_demand(&fmu, &[Demand { torque: 0.0, speed: 1e306 }; CHANNELS]);
    let status: fmi2Status = fmu.do_step(0.0, 1e-3);
    assert_eq!(status, fmi2Discard);
    fmu.assert_logged(fmi2Discard, &["no longer finite"]);
}

/// drive.startSettled (the default): at fmi2ExitInitializationMode each drive carries the
/// steady state of the demand and speed set during initialization, i = T*/(N k_t) and
/// v = R i + N k_t ω (v within the limit), and holding that demand keeps it to round-off.
#[test]
fn settled_start_holds_the_initial_demand() {
    let fmu = instance("settled");
    assert_eq!(fmu.setup(0.0, None), fmi2OK);
    assert_eq!(fmu.enter_init(), fmi2OK);
    let d = [
        Demand { torque: 264.1, speed: -4.0 },
        Demand { torque: 0.3, speed: 0.0 },
        Demand { torque: 0.1, speed: 1.5 },
        Demand { torque: -80.0, speed: 3.3 },
    ];
    set_demand(&fmu, &d);
    assert_eq!(fmu.exit_init(), fmi2OK);
    let p = Params::default();
    let (kt, n, r) = (p.motor.torque_constant, p.gear_ratio, p.motor.resistance);
    let read = |w: usize, q: &str| fmu.reals(&[vr(&format!("drive[{w}].{q}"))]).1[0];
    for step in 0..=100 {
        if step > 0 {
            assert_eq!(fmu.do_step((step - 1) as f64 * 1e-3, 1e-3), fmi2OK);
        }
        for (k, d) in d.iter().enumerate() {
            let w = k + 1;
            let i = d.torque / (n * kt);
            let tol = if step == 0 { 1e-15 } else { 1e-9 };
            assert!((read(w, "torque") - d.torque).abs() <= tol * d.torque.abs().max(1.0), "drive[{w}] step {step}");
            assert!((read(w, "current") - i).abs() <= tol * i.abs().max(1e-3), "drive[{w}] step {step}");
            let v = r * i + kt * n * d.speed;
            assert!((read(w, "voltage") - v).abs() <= 1e-9 * v.abs().max(1.0), "drive[{w}] step {step}");
        }
    }
    fmu.assert_log_clean();
}

/// In Initialization Mode the outputs already show the settled start of the inputs as set
/// (what a master propagating initial values hands on), and exiting keeps exactly them.
#[test]
fn initialization_mode_outputs_are_the_settled_start() {
    let fmu = instance("init-outputs");
    assert_eq!(fmu.setup(0.0, None), fmi2OK);
    assert_eq!(fmu.enter_init(), fmi2OK);
    let torque = vr("drive[2].torque");
    assert_eq!(fmu.reals(&[torque]).1[0], 0.0);
    set_demand(&fmu, &demand(0));
    let during = outputs(&fmu);
    let t = fmu.reals(&[torque]).1[0];
    assert!((t - demand(0)[1].torque).abs() <= 1e-12 * t.abs(), "{t}");
    assert_eq!(fmu.exit_init(), fmi2OK);
    assert_eq!(outputs(&fmu), during);
}
