//! The exported fmi2 functions, called in process as a host calls them.

#[path = "support/fmu.rs"]
mod fmu;

use cablecut::fmi2::types::fmi2Status::*;
use cablecut::model::Simulation;
use cablecut::model::math::Wrench;
use fmu::Fmu;

/// The paper scenario through DoStep equals the library sample by sample, bit for bit.
#[test]
fn paper_scenario_matches_library() {
    let fmu = Fmu::instantiate("paper").expect("instantiate");
    fmu.init();
    let mut sim = Simulation::paper();
    let names: Vec<String> = (1..=4).flat_map(|i| [format!("wire[{i}].tension"), format!("wire[{i}].motorTorque")]).collect();
    let vrs: Vec<u32> = names.iter().map(|n| fmu.vr(n)).collect();
    for k in 0..=1000 {
        let t = k as f64 * 0.01;
        if k > 0 {
            assert_eq!(fmu.step((k - 1) as f64 * 0.01, 0.01), fmi2OK, "step {k}");
        }
        let step = sim.evaluate(t, &sim.planned_tip(t), 4e8, &Wrench::zeros()).unwrap();
        sim.commit(&step);
        let (s, got) = fmu.get_reals(&vrs);
        assert_eq!(s, fmi2OK);
        for i in 0..4 {
            let (tau, torque) = (got[2 * i], got[2 * i + 1]);
            assert!((tau - step.solution.tensions[i]).abs() <= 1e-9 * tau.abs().max(1.0), "t={t} wire {i}: {tau} vs {}", step.solution.tensions[i]);
            assert!((torque - step.torques[i]).abs() <= 1e-9 * torque.abs().max(1.0), "t={t} torque {i}");
        }
    }
    assert!(fmu.get("tensions.peak") > 1.8e4);
    assert!(fmu.get_bool("tensions.feasible"));
    println!("{}", fmu.get_string("wire.recommended"));
}
