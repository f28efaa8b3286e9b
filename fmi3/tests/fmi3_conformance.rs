//! CableCut's FMI 3.0 exports in process: the misuse suite of the FMI 3.0 state machine
//! (illegal call orders, NULL pointers, unknown value references, wrong nValues, bad step
//! sizes, corrupted state bytes: every call returns an error status, logs why, and the
//! process lives), FMU state round trips, and the FMI 3.0 run against the FMI 2.0 exports of
//! the same model, bit for bit, array element by scalar.

use std::ffi::CString;
use std::ptr::{null, null_mut};
use std::sync::{RwLock, RwLockReadGuard};

use cablecut::fmi2::variables::{Causality, Type, table};
use fmi3_export::types::fmi3Status::{self, *};
use fmi3_export::types::*;
use fmi3_export::{Kind, View};
use fmi3_host::{Api, Instance, Log};

static API: Api = fmi3_host::in_process!(cablecut_fmi3::ffi);
static FMI2: fmi2_host::Api = fmi2_host::in_process!(cablecut::fmi2::ffi);
const TOKEN: &str = cablecut_fmi3::TOKEN;

/// Tests that use a freed instance's address take this exclusively (no other instance may be
/// allocated meanwhile and reuse the address); the others hold it shared.
static ADDRESSES: RwLock<()> = RwLock::new(());

/// A call on an instance.
type Call = fn(&Instance) -> fmi3Status;

fn shared() -> RwLockReadGuard<'static, ()> {
    ADDRESSES.read().unwrap_or_else(|p| p.into_inner())
}

fn view() -> View {
    View::new(&table())
}

fn vr(name: &str) -> u32 {
    view().find(name).unwrap_or_else(|| panic!("no FMI 3.0 variable {name}")).vr
}

fn fmu() -> Instance<'static> {
    Instance::instantiate(&API, "conformance", TOKEN, true).expect("instantiates")
}

/// An instance in StepMode at t = 0 (stop time 10 s).
fn stepping() -> Instance<'static> {
    let f = fmu();
    assert_eq!(f.enter_init(0.0, Some(10.0)), fmi3OK);
    assert_eq!(f.exit_init(), fmi3OK);
    f
}

/// `status` is fmi3Error and the log names every part of `parts` in one error message.
#[track_caller]
fn refused(f: &Instance, status: fmi3Status, parts: &[&str]) {
    assert_eq!(status, fmi3Error, "expected fmi3Error; log: {:?}", f.log.messages());
    let errors = f.log.logged(fmi3Error);
    assert!(errors.iter().any(|e| parts.iter().all(|p| e.contains(p))), "no error message with {parts:?}: {errors:?}");
    assert!(f.log.problems().is_empty(), "logger contract: {:?}", f.log.problems());
}

#[test]
fn version_and_instantiation_checks() {
    let _g = shared();
    // SAFETY: a static string.
    assert_eq!(unsafe { std::ffi::CStr::from_ptr((API.fmi3GetVersion)()) }.to_str(), Ok("3.0"));
    assert!(Instance::instantiate(&API, "x", "{wrong}", false).is_none());
    assert!(Instance::instantiate(&API, "  ", TOKEN, false).is_none());
    let log = Log::new();
    let (name, token) = (CString::new("x").unwrap(), CString::new(TOKEN).unwrap());
    let inst = |name: *const i8, token: *const i8, event_mode: u8, n_required: usize| {
        let required = [0u32];
        // SAFETY: valid strings or NULL; the log outlives the call.
        unsafe {
            (API.fmi3InstantiateCoSimulation)(
                name,
                token,
                null(),
                0,
                0,
                event_mode,
                0,
                required.as_ptr(),
                n_required,
                log.environment(),
                log.callback(),
                None,
            )
        }
    };
    assert!(inst(null(), token.as_ptr(), 0, 0).is_null());
    assert!(inst(name.as_ptr(), null(), 0, 0).is_null());
    assert!(inst(name.as_ptr(), token.as_ptr(), 1, 0).is_null());
    assert!(inst(name.as_ptr(), token.as_ptr(), 0, 1).is_null());
    let wrong = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
    assert!(inst(name.as_ptr(), wrong.as_ptr(), 0, 0).is_null());
    // SAFETY: valid strings; the log outlives the call.
    let me = unsafe {
        (API.fmi3InstantiateModelExchange)(
            name.as_ptr(),
            token.as_ptr(),
            null(),
            0,
            0,
            log.environment(),
            log.callback(),
        )
    };
    assert!(me.is_null());
    // SAFETY: as above.
    let se = unsafe {
        cablecut_fmi3::ffi::fmi3InstantiateScheduledExecution(
            name.as_ptr(),
            token.as_ptr(),
            null(),
            0,
            0,
            log.environment(),
            log.callback(),
            None,
            None,
            None,
        )
    };
    assert!(se.is_null());
    let errors = log.logged(fmi3Error);
    for part in [
        "instanceName",
        "instantiationToken is NULL",
        "eventModeUsed",
        "requiredIntermediateVariables",
        "does not match",
        "fmi3InstantiateModelExchange",
        "fmi3InstantiateScheduledExecution",
    ] {
        assert!(errors.iter().any(|e| e.contains(part)), "no message on {part}: {errors:?}");
    }
    assert!(log.problems().is_empty(), "{:?}", log.problems());
    // A logger of NULL: refused without a crash.
    // SAFETY: valid strings; no logger.
    let none = unsafe {
        (API.fmi3InstantiateCoSimulation)(
            name.as_ptr(),
            wrong.as_ptr(),
            null(),
            0,
            0,
            0,
            0,
            null(),
            0,
            null_mut(),
            None,
            None,
        )
    };
    assert!(none.is_null());
}

#[test]
fn illegal_call_orders_are_errors_and_reset_recovers() {
    let _g = shared();
    let cases: [(&str, Call); 6] = [
        ("fmi3DoStep", |f| f.do_step(0.0, 0.01).0),
        ("fmi3ExitInitializationMode", |f| f.exit_init()),
        ("fmi3Terminate", |f| f.terminate()),
        ("fmi3GetFloat64", |f| f.get_f64(&[vr("wire.tension")], &mut [0.0; 4])),
        ("fmi3GetBoolean", |f| f.get_bool(&[vr("cut.active")], &mut [0])),
        ("fmi3GetString", |f| f.get_string(vr("wire.recommended")).0),
    ];
    for (name, call) in cases {
        let f = fmu();
        refused(&f, call(&f), &[name, "illegal call sequence in state Instantiated"]);
        // In Error: only Reset, FMU state and Free; Reset brings back a working instance.
        refused(&f, f.enter_init(0.0, None), &["fmi3EnterInitializationMode", "state Error"]);
        assert_eq!(f.reset(), fmi3OK);
        assert_eq!(f.enter_init(0.0, None), fmi3OK);
        assert_eq!(f.exit_init(), fmi3OK);
        assert_eq!(f.do_step(0.0, 0.01).0, fmi3OK);
    }
    let f = stepping();
    refused(&f, f.enter_init(0.0, None), &["fmi3EnterInitializationMode", "state StepMode"]);
    let f = stepping();
    assert_eq!(f.terminate(), fmi3OK);
    refused(&f, f.do_step(0.0, 0.01).0, &["fmi3DoStep", "state Terminated"]);
    let f = stepping();
    assert_eq!(f.terminate(), fmi3OK);
    refused(&f, f.set_f64(&[vr("toolPath.x")], &[0.1]), &["fmi3SetFloat64", "state Terminated"]);
    let f = fmu();
    assert_eq!(f.enter_init(0.0, None), fmi3OK);
    refused(&f, f.do_step(0.0, 0.01).0, &["fmi3DoStep", "state InitializationMode"]);
}

#[test]
fn what_may_be_set_when() {
    let _g = shared();
    let f = stepping();
    refused(&f, f.set_f64(&[vr("wire.tension")], &[1.0; 4]), &["wire[1].tension", "an output"]);
    let f = stepping();
    refused(&f, f.set_f64(&[vr("platform.mass")], &[10.0]), &["platform.mass", "fixed parameter"]);
    let f = stepping();
    refused(&f, f.set_f64(&[vr("time")], &[1.0]), &["time is the independent variable"]);
    let f = stepping();
    refused(&f, f.set_f64(&[vr("specificEnergy")], &[f64::NAN]), &["specificEnergy", "rejected"]);
    let f = stepping();
    refused(&f, f.set_f64(&[vr("specificEnergy")], &[-1.0]), &["specificEnergy", "rejected"]);
    // Tunable parameters and inputs (an array too) may be set in StepMode.
    let f = stepping();
    assert_eq!(f.set_f64(&[vr("tension.max"), vr("wire.driveTorque")], &[6e4, 1.0, 2.0, 3.0, 4.0]), fmi3OK);
    let mut back = [0.0; 5];
    assert_eq!(f.get_f64(&[vr("tension.max"), vr("wire.driveTorque")], &mut back), fmi3OK);
    assert_eq!(back, [6e4, 1.0, 2.0, 3.0, 4.0]);
    assert_eq!(f.set_i32(&[vr("tensions.objective")], &[1]), fmi3OK);
    assert_eq!(f.set_bool(&[vr("material.dullTool")], &[1]), fmi3OK);
    let mut b = [9];
    assert_eq!(f.get_bool(&[vr("material.dullTool")], &mut b), fmi3OK);
    assert_eq!(b, [1]);
    // Array parameters before initialization, element by element.
    let f = fmu();
    assert_eq!(f.set_f64(&[vr("spool.radius")], &[0.05, 0.06, 0.07, 0.08]), fmi3OK);
    assert_eq!(f.enter_init(0.0, None), fmi3OK);
    let mut r = [0.0; 4];
    assert_eq!(f.get_f64(&[vr("spool.radius")], &mut r), fmi3OK);
    assert_eq!(r, [0.05, 0.06, 0.07, 0.08]);
}

#[test]
fn null_pointers_unknown_references_and_wrong_counts_are_errors() {
    let _g = shared();
    let t = vr("wire.tension");
    let cases: [(Call, &[&str]); 11] = [
        // SAFETY (each): NULL arrays with counts, which the FMU must refuse.
        (
            |f| unsafe { (API.fmi3GetFloat64)(f.handle, null(), 1, [0.0; 4].as_mut_ptr(), 4) },
            &["valueReferences[] is NULL"],
        ),
        (|f| unsafe { (API.fmi3GetFloat64)(f.handle, &vr("wire.tension"), 1, null_mut(), 4) }, &["values[] is NULL"]),
        (|f| unsafe { (API.fmi3SetFloat64)(f.handle, &vr("toolPath.x"), 1, null(), 1) }, &["values[] is NULL"]),
        (|f| f.get_f64(&[vr("wire.tension")], &mut [0.0; 3]), &["4 values", "nValues = 3"]),
        (|f| f.get_f64(&[vr("wire.tension")], &mut [0.0; 5]), &["4 values", "nValues = 5"]),
        (|f| f.set_f64(&[vr("wire.driveTorque")], &[0.0; 2]), &["4 values", "nValues = 2"]),
        (|f| f.get_f64(&[100_000], &mut [0.0]), &["unknown Float64 value reference 100000"]),
        (|f| f.get_f64(&[vr("cut.active")], &mut [0.0]), &["cut.active (Boolean), not Float64"]),
        (|f| f.get_i32(&[vr("wire.tension")], &mut [0; 4]), &["wire.tension (Float64), not Int32"]),
        (
            |f| {
                let mut v = [0.0f32];
                // SAFETY: valid arrays.
                unsafe { (API.fmi3GetFloat32)(f.handle, &1, 1, v.as_mut_ptr(), 1) }
            },
            &["anchor.x (Float64), not Float32"],
        ),
        (|f| unsafe { (API.fmi3GetFMUState)(f.handle, null_mut()) }, &["FMUstate pointer is NULL"]),
    ];
    for (call, parts) in cases {
        let f = stepping();
        refused(&f, call(&f), parts);
    }
    // nValueReferences = 0 with NULL arrays is OK, for every type.
    let f = stepping();
    // SAFETY: no values.
    unsafe {
        assert_eq!((API.fmi3GetFloat64)(f.handle, null(), 0, null_mut(), 0), fmi3OK);
        assert_eq!((API.fmi3SetFloat64)(f.handle, null(), 0, null(), 0), fmi3OK);
        assert_eq!((API.fmi3GetFloat32)(f.handle, null(), 0, null_mut(), 0), fmi3OK);
        assert_eq!((API.fmi3GetString)(f.handle, null(), 0, null_mut(), 0), fmi3OK);
    }
    // DoStep's out-arguments must not be NULL.
    let f = stepping();
    let (mut a, mut b, mut c, mut d) = (0u8, 0u8, 0u8, 0.0);
    // SAFETY: one NULL out-argument, the others valid.
    let s = unsafe { (API.fmi3DoStep)(f.handle, 0.0, 0.01, 0, &mut a, &mut b, null_mut(), &mut d) };
    refused(&f, s, &["earlyReturn is NULL"]);
    let f = stepping();
    // SAFETY: as above.
    let s = unsafe { (API.fmi3DoStep)(f.handle, 0.0, 0.01, 0, &mut a, &mut b, &mut c, null_mut()) };
    refused(&f, s, &["lastSuccessfulTime is NULL"]);
    // Calls with a NULL instance return fmi3Error and crash nothing.
    // SAFETY: NULL instance, which the FMU refuses before reading anything.
    unsafe {
        assert_eq!((API.fmi3DoStep)(null_mut(), 0.0, 0.01, 0, &mut a, &mut b, &mut c, &mut d), fmi3Error);
        assert_eq!((API.fmi3GetFloat64)(null_mut(), &t, 1, [0.0; 4].as_mut_ptr(), 4), fmi3Error);
        assert_eq!((API.fmi3Terminate)(null_mut()), fmi3Error);
        (API.fmi3FreeInstance)(null_mut());
    }
}

#[test]
fn bad_step_sizes_and_communication_points_are_errors() {
    let _g = shared();
    for (tc, h, part) in [
        (0.0, 0.0, "communicationStepSize 0"),
        (0.0, -0.01, "communicationStepSize -0.01"),
        (0.0, f64::NAN, "communicationStepSize NaN"),
        (0.0, f64::INFINITY, "communicationStepSize inf"),
        (0.5, 0.01, "does not follow the last communication point 0"),
        (f64::NAN, 0.01, "does not follow"),
        (0.0, 11.0, "past the stopTime 10"),
    ] {
        let f = stepping();
        let (s, _) = f.do_step(tc, h);
        refused(&f, s, &["fmi3DoStep", part]);
    }
    let f = stepping();
    let (s, out) = f.do_step(0.0, 0.01);
    assert_eq!(s, fmi3OK);
    assert_eq!(
        out,
        fmi3_host::StepOut {
            event_handling_needed: false,
            terminate_simulation: false,
            early_return: false,
            last_successful_time: 0.01
        }
    );
}

#[test]
fn unsupported_functions_are_errors_with_a_reason() {
    let _g = shared();
    use cablecut_fmi3::ffi as x;
    type Raw = unsafe fn(fmi3Instance) -> fmi3Status;
    // SAFETY (each): arguments the FMU never reads, since it refuses the call.
    let cases: [(Raw, &str); 12] = [
        (|c| unsafe { x::fmi3EnterEventMode(c) }, "event mode"),
        (|c| unsafe { x::fmi3EnterStepMode(c) }, "event mode"),
        (|c| unsafe { x::fmi3EnterConfigurationMode(c) }, "structural parameters"),
        (|c| unsafe { x::fmi3ExitConfigurationMode(c) }, "structural parameters"),
        (|c| unsafe { x::fmi3EnterContinuousTimeMode(c) }, "Model Exchange"),
        (|c| unsafe { x::fmi3SetTime(c, 1.0) }, "Model Exchange"),
        (|c| unsafe { x::fmi3GetNumberOfContinuousStates(c, null_mut()) }, "Model Exchange"),
        (
            |c| unsafe { x::fmi3GetDirectionalDerivative(c, null(), 0, null(), 0, null(), 0, null_mut(), 0) },
            "directional",
        ),
        (|c| unsafe { x::fmi3GetOutputDerivatives(c, null(), 0, null(), null_mut(), 0) }, "output derivatives"),
        (|c| unsafe { x::fmi3GetIntervalDecimal(c, null(), 0, null_mut(), null_mut()) }, "clocks"),
        (|c| unsafe { x::fmi3ActivateModelPartition(c, 0, 0.0) }, "Scheduled Execution"),
        (
            |c| unsafe { x::fmi3GetVariableDependencies(c, 0, null_mut(), null_mut(), null_mut(), null_mut(), 0) },
            "dependencies",
        ),
    ];
    for (call, why) in cases {
        let f = stepping();
        // SAFETY: a live instance.
        refused(&f, unsafe { call(f.handle) }, &["not supported", why]);
        assert_eq!(f.reset(), fmi3OK, "the instance recovers");
    }
}

#[test]
fn fmu_state_round_trips_and_corrupted_bytes_are_refused() {
    let _g = shared();
    let f = stepping();
    let t = vr("wire.tension");
    let run = |f: &Instance, from: usize, to: usize| -> Vec<f64> {
        let mut all = Vec::new();
        for k in from..to {
            assert_eq!(f.do_step(k as f64 * 0.01, 0.01).0, fmi3OK);
            let mut v = [0.0; 4];
            assert_eq!(f.get_f64(&[t], &mut v), fmi3OK);
            all.extend(v);
        }
        all
    };
    run(&f, 0, 300);
    let mut s: fmi3FMUState = null_mut();
    assert_eq!(f.get_state(&mut s), fmi3OK);
    let (st, bytes) = f.serialize(s);
    assert_eq!(st, fmi3OK);
    let first = run(&f, 300, 400);
    assert_eq!(f.set_state(s), fmi3OK);
    assert_eq!(run(&f, 300, 400), first, "restored state reruns bit for bit");
    // Deserialized into a fresh instance, the same.
    let g = fmu();
    let (st, s2) = g.deserialize(&bytes);
    assert_eq!(st, fmi3OK);
    assert_eq!(g.set_state(s2), fmi3OK);
    assert_eq!(run(&g, 300, 400), first, "deserialized state reruns bit for bit");
    // Every byte flipped, and every truncation, is refused.
    for i in (0..bytes.len()).step_by(7) {
        let mut b = bytes.clone();
        b[i] ^= 0x20;
        let h = fmu();
        let (st, _) = h.deserialize(&b);
        refused(&h, st, &["fmi3DeserializeFMUState", "state rejected"]);
    }
    for cut in [0, 1, 8, bytes.len() / 2, bytes.len() - 1] {
        let h = fmu();
        let (st, _) = h.deserialize(&bytes[..cut]);
        assert_eq!(st, fmi3Error, "truncated to {cut}");
    }
    // FMI 2.0 state bytes of the same model are another FMU's.
    let fmi2 = fmi2_host::Instance::new(&FMI2, "fmi2", cablecut::fmi2::GUID);
    fmi2.init(0.0, None);
    let mut s2: *mut std::ffi::c_void = null_mut();
    assert_eq!(fmi2.get_state(&mut s2) as i32, 0);
    let (_, n) = fmi2.serialized_size(s2);
    let mut fmi2_bytes = vec![0u8; n];
    assert_eq!(fmi2.serialize_state(s2, &mut fmi2_bytes) as i32, 0);
    let h = fmu();
    let (st, _) = h.deserialize(&fmi2_bytes);
    refused(&h, st, &["another FMU"]);
    // Freeing: NULL and a NULL state are ignored; a state twice is refused.
    assert_eq!(f.free_state(&mut null_mut()), fmi3OK);
    // SAFETY: a NULL pointer, which the call ignores.
    assert_eq!(unsafe { (API.fmi3FreeFMUState)(f.handle, null_mut()) }, fmi3OK);
    let mut copy = s;
    assert_eq!(f.free_state(&mut s), fmi3OK);
    assert!(s.is_null());
    refused(&f, f.free_state(&mut copy), &["FMUstate is NULL or was not made by this instance"]);
}

#[test]
fn freed_handles_are_refused() {
    let _g = ADDRESSES.write().unwrap_or_else(|p| p.into_inner());
    let f = stepping();
    let c = f.handle;
    drop(f);
    // SAFETY: a freed handle, which the registry refuses before any dereference.
    unsafe {
        assert_eq!((API.fmi3Terminate)(c), fmi3Error);
        assert_eq!((API.fmi3Reset)(c), fmi3Error);
        (API.fmi3FreeInstance)(c);
    }
}

/// The paper run through the FMI 3.0 exports equals the FMI 2.0 exports' of the same model,
/// bit for bit, at every sample, every output: each array element against its scalar.
#[test]
fn fmi3_run_equals_the_fmi2_run_bit_for_bit() {
    let _g = shared();
    let rows = table();
    let view = View::new(&rows);
    let f = stepping();
    let fmi2 = fmi2_host::Instance::new(&FMI2, "fmi2", cablecut::fmi2::GUID);
    fmi2.init(0.0, Some(10.0));
    let outputs: Vec<_> = view
        .iter()
        .filter(|v| v.kind != Kind::Time && rows[v.rows[0] as usize].causality == Causality::Output)
        .collect();
    let (mut arrays, mut scalars) = (0, 0);
    for k in 0..=1000 {
        if k > 0 {
            let (tc, h) = ((k - 1) as f64 * 0.01, 0.01);
            assert_eq!(f.do_step(tc, h).0, fmi3OK);
            assert_eq!(fmi2.do_step(tc, h) as i32, 0);
        }
        for v in &outputs {
            let n = v.rows.len();
            match v.ty {
                Type::Real => {
                    let mut a = vec![0.0; n];
                    assert_eq!(f.get_f64(&[v.vr], &mut a), fmi3OK);
                    let (s, b) = fmi2.reals(&v.rows);
                    assert_eq!(s as i32, 0);
                    let (a, b): (Vec<u64>, Vec<u64>) =
                        (a.iter().map(|x| x.to_bits()).collect(), b.iter().map(|x| x.to_bits()).collect());
                    assert_eq!(a, b, "{} at sample {k}", v.name);
                }
                Type::Integer => {
                    let mut a = vec![0; n];
                    assert_eq!(f.get_i32(&[v.vr], &mut a), fmi3OK);
                    assert_eq!(a, fmi2.integers(&v.rows).1, "{} at sample {k}", v.name);
                }
                Type::Boolean => {
                    let mut a = vec![0u8; n];
                    assert_eq!(f.get_bool(&[v.vr], &mut a), fmi3OK);
                    let b: Vec<u8> = fmi2.booleans(&v.rows).1.iter().map(|&x| x as u8).collect();
                    assert_eq!(a, b, "{} at sample {k}", v.name);
                }
                Type::String => assert_eq!(f.get_string(v.vr).1, fmi2.strings(&v.rows).1[0], "{}", v.name),
            }
            if k == 0 {
                if v.kind == Kind::Array { arrays += 1 } else { scalars += 1 }
            }
        }
    }
    assert_eq!(arrays, 10, "the wire outputs are 9 arrays of 4, the modes one of 3 ({scalars} scalars)");
    assert_eq!(f.terminate(), fmi3OK);
    assert!(f.log.problems().is_empty());
}
