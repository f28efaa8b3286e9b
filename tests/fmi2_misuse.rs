//! Misuse of the FMI 2.0 boundary that needs CableCut's variables or physics. The
//! model-independent misuse checks (the state table cell by cell, NULL, garbage and freed
//! pointers, bad value references, step sizes and communication points, corrupted state
//! bytes, Reset and recovery) are the conformance suite's, run for CableCut by
//! tests/fmi2_conformance.rs.

#[path = "support/fmu.rs"]
mod fmu;

use cablecut::fmi2::types::fmi2Status::*;
use cablecut::fmi2::variables::{Causality, Type};
use fmi2_host::conformance::shared;
use fmu::{Fmu, fsm};

fn fmu() -> Fmu {
    Fmu::instantiate("misuse").expect("instantiate")
}

/// Tunable parameters take other values between steps, read back as set; fixed ones are
/// refused there (every fixed parameter: the conformance suite).
#[test]
fn tunable_parameters_between_steps() {
    let _g = shared();
    let f = fmu();
    f.init();
    assert!(f.step(0.0, 0.01) <= fmi2Warning);
    assert_eq!(f.set("tension.min", 5.0), fmi2OK);
    assert_eq!(f.set("tension.max", 60_000.0), fmi2OK);
    assert_eq!(f.set("cut.width", 0.004), fmi2OK);
    assert_eq!(f.set_int("material", 1), fmi2OK);
    assert_eq!(f.set_int("wire.family", 2), fmi2OK);
    assert_eq!(f.set_bool("tensions.stopOnInfeasible", false), fmi2OK);
    assert_eq!(f.get("tension.min"), 5.0);
    assert!(f.step(0.01, 0.01) <= fmi2Warning);
    assert_eq!(f.fsm_state(), fsm::STEP_COMPLETE);
    // Among the fixed: the Integer parameters that choose the path and the acceleration.
    for name in ["path.source", "spool.accelerationMethod"] {
        let f = fmu();
        f.init();
        assert_eq!(f.set_int(name, 1), fmi2Error);
        f.assert_logged(fmi2Error, &[name, "fixed parameter"]);
    }
}

/// The table's Real inputs are the model's inputs, one each (the conformance suite refuses
/// non-finite values for every one of them).
#[test]
fn real_inputs_are_the_models_inputs() {
    let f = fmu();
    assert_eq!(f.vrs(Type::Real, Causality::Input).len(), cablecut::fmi2::variables::Input::COUNT);
}

/// CableCut's events (cut start and end) appear only with logging on for logEvents.
#[test]
fn cut_events_only_when_logging_is_on() {
    let _g = shared();
    let quiet = Fmu::instantiate_logging("quiet", false).unwrap();
    quiet.paper_run();
    assert!(quiet.logged(fmi2OK).is_empty(), "{:?}", quiet.logged(fmi2OK));

    let loud = Fmu::instantiate_logging("loud", true).unwrap();
    loud.paper_run();
    let events = loud.logged(fmi2OK);
    assert!(events.iter().any(|m| m.contains("cut starts")), "{events:?}");
    assert!(events.iter().any(|m| m.contains("cut ends")), "{events:?}");
    assert!(loud.messages().iter().filter(|m| m.0 == fmi2OK as i32).all(|m| m.1 == "logEvents"));

    let off = Fmu::instantiate_logging("off", true).unwrap();
    let cat = [c"logEvents".as_ptr()];
    assert_eq!(unsafe { cablecut::fmi2::ffi::fmi2SetDebugLogging(off.c, 0, 1, cat.as_ptr()) }, fmi2OK);
    off.clear_log();
    off.paper_run();
    assert!(off.logged(fmi2OK).is_empty());

    let on = Fmu::instantiate_logging("on", false).unwrap();
    assert_eq!(unsafe { cablecut::fmi2::ffi::fmi2SetDebugLogging(on.c, 1, 1, cat.as_ptr()) }, fmi2OK);
    on.paper_run();
    assert!(on.logged(fmi2OK).iter().any(|m| m.contains("cut starts")));
}
