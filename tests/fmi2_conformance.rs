//! The FMI 2.0 conformance suite of the workspace (`fmi2_host::conformance`: the state table,
//! misuse, FMU state and serialization checks every FMU built on `fmi2_export` must pass),
//! run against CableCut's exports. CableCut's own checks of the same boundary, by variable
//! name and physics, are in fmi2_misuse.rs, fmi2_state.rs and fmi2_behaviour.rs.

use cablecut::fmi2::CableCut;
use cablecut::fmi2::types::fmi2Status;
use fmi2_host::conformance::Fmu;

static API: fmi2_host::Api = fmi2_host::in_process!(cablecut::fmi2::ffi);

/// StepFailed through the physics, as a host meets it: tension.max = 1e4 with
/// stopOnInfeasible, steps of 0.01 s (tc = k h) until fmi2DoStep discards (about t = 3.08 s).
fn fail_a_step(f: &Fmu<CableCut>) {
    assert_eq!(f.set_boolean(f.vr("tensions.stopOnInfeasible"), true), fmi2Status::fmi2OK);
    assert_eq!(f.set_real(f.vr("tension.max"), 1e4), fmi2Status::fmi2OK);
    f.init();
    for k in 0..1000 {
        match f.step(f.tc(k), f.h()) {
            fmi2Status::fmi2OK => {}
            fmi2Status::fmi2Discard => return,
            s => panic!("step {k}: {s:?}"),
        }
    }
    panic!("no step failed");
}

fmi2_host::conformance_tests!(API, CableCut, step_failed = fail_a_step);
