//! CableCut's FMI 3.0 exports in process: the FMI 3.0 conformance suite
//! (`fmi3_host::conformance`: the misuse suite of the state machine, FMU state round trips,
//! the run against the FMI 2.0 exports bit for bit), and what is CableCut's own: which
//! outputs are arrays, its tunable parameters and array parameters.

use cablecut::fmi2::CableCut;
use fmi3_export::types::fmi3Status::*;
use fmi3_export::{Kind, View};
use fmi3_host::conformance::{Suite, fmi3_run_equals_the_fmi2_run_bit_for_bit, refused, shared};
use fmi3_host::{Api, Instance};

static API: Api = fmi3_host::in_process!(cablecut_fmi3::ffi);
static FMI2: fmi2_host::Api = fmi2_host::in_process!(cablecut::fmi2::ffi);

fmi3_host::conformance_tests!(API, FMI2, CableCut, cablecut_fmi3::TOKEN, cablecut_fmi3::ffi);

fn vr(name: &str) -> u32 {
    View::new(&cablecut::fmi2::variables::table()).find(name).unwrap_or_else(|| panic!("no FMI 3.0 variable {name}")).vr
}

fn stepping() -> Instance<'static> {
    Suite::<CableCut>::new(&API, &FMI2, cablecut_fmi3::TOKEN).stepping()
}

#[test]
fn cablecut_arrays_and_parameters() {
    let _g = shared();
    let f = stepping();
    refused(&f, f.set_f64(&[vr("wire.tension")], &[1.0; 4]), &["wire[1].tension", "an output"]);
    let f = stepping();
    refused(&f, f.set_f64(&[vr("platform.mass")], &[10.0]), &["platform.mass", "fixed parameter"]);
    let f = stepping();
    refused(&f, f.set_f64(&[vr("specificEnergy")], &[-1.0]), &["specificEnergy", "rejected"]);
    // A tunable parameter and an input array in one call, in StepMode.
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
    let f = Suite::<CableCut>::new(&API, &FMI2, cablecut_fmi3::TOKEN).fmu();
    assert_eq!(f.set_f64(&[vr("spool.radius")], &[0.05, 0.06, 0.07, 0.08]), fmi3OK);
    assert_eq!(f.enter_init(0.0, None), fmi3OK);
    let mut r = [0.0; 4];
    assert_eq!(f.get_f64(&[vr("spool.radius")], &mut r), fmi3OK);
    assert_eq!(r, [0.05, 0.06, 0.07, 0.08]);
    let f = stepping();
    refused(&f, f.get_f64(&[vr("wire.tension")], &mut [0.0; 3]), &["4 values", "nValues = 3"]);
}

/// The paper run (the default experiment, 1000 steps of 0.01 s) compares the nine wire output
/// arrays of 4 and the modes' array of 3, as well as the scalars, with the FMI 2.0 run.
#[test]
fn paper_run_compares_ten_arrays() {
    let s = Suite::<CableCut>::new(&API, &FMI2, cablecut_fmi3::TOKEN);
    let arrays = View::new(&cablecut::fmi2::variables::table()).iter().filter(|v| v.kind == Kind::Array).count();
    let (outputs, scalars) = fmi3_run_equals_the_fmi2_run_bit_for_bit(&s);
    assert_eq!((outputs, arrays), (10, 18), "9 wire output arrays of 4 and mode.frequency of 3 ({scalars} scalars)");
}
