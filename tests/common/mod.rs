//! Shared helpers for the integration tests: a seeded RNG, random machines, the paper run.
#![allow(dead_code)]

use cablecut::model::Simulation;
use cablecut::model::Step;
use cablecut::model::geometry::Machine;
use cablecut::model::kinematics::Wires;
use cablecut::model::math::{Jacobian, PerWire, Pose, Vec2, Wrench};
use cablecut::model::tensions::TensionLimits;
use std::f64::consts::{PI, TAU};

/// xorshift64*, seeded: the shared generator of the test inputs and the bench problem sets.
pub use fmi2_host::Rng;

/// Number of random cases: fewer in debug builds.
pub fn cases(debug: usize, release: usize) -> usize {
    if cfg!(debug_assertions) { debug } else { release }
}

/// A random N-wire machine: one anchor per angular sector on a rectangular frame
/// (half-sizes `hw` × `hh`), each attachment on the platform roughly facing its anchor.
pub fn random_machine<const N: usize>(rng: &mut Rng) -> Machine<N> {
    let hw = rng.range(0.8, 2.0);
    let hh = rng.range(0.6, 1.5);
    let offset = rng.range(0.0, TAU);
    let angles: [f64; N] = std::array::from_fn(|i| offset + (i as f64 + rng.range(0.15, 0.85)) * TAU / N as f64);
    let anchors: [Vec2; N] = std::array::from_fn(|i| {
        let (s, c) = angles[i].sin_cos();
        // Ray from the centre to the frame.
        let t = (hw / c.abs().max(1e-12)).min(hh / s.abs().max(1e-12));
        Vec2::new(c * t, s * t)
    });
    Machine {
        anchors,
        attach_radius: PerWire::from_fn(|_, _| rng.range(0.03, 0.2)),
        attach_angle: PerWire::from_fn(|i, _| anchors[i].y.atan2(anchors[i].x) + rng.range(-0.4, 0.4)),
        mass: rng.range(0.5, 5.0),
        inertia: rng.range(0.001, 0.05),
        spool_radius: PerWire::from_fn(|_, _| rng.range(0.02, 0.08)),
        spool_inertia: PerWire::from_fn(|_, _| rng.range(1e-4, 1e-3)),
        spool_damping: PerWire::from_fn(|_, _| rng.range(0.0, 0.02)),
        gravity: 9.81,
    }
}

/// A random pose well inside the frame of `m`.
pub fn random_pose<const N: usize>(rng: &mut Rng, m: &Machine<N>) -> Pose {
    let hw = m.anchors.iter().map(|a| a.x.abs()).fold(0.0, f64::max);
    let hh = m.anchors.iter().map(|a| a.y.abs()).fold(0.0, f64::max);
    Pose::new(rng.range(-0.5, 0.5) * hw, rng.range(-0.5, 0.5) * hh, rng.range(-0.25, 0.25))
}

/// A random pose of the paper's machine inside its 2 m × 1.5 m frame.
pub fn random_paper_pose(rng: &mut Rng) -> Pose {
    Pose::new(rng.range(-0.7, 0.7), rng.range(-0.5, 0.5), rng.range(-PI / 4.0, PI / 4.0))
}

/// A random wrench: force of log-uniform magnitude in [lo, hi] N, moment up to 0.15 m × force.
pub fn random_wrench(rng: &mut Rng, lo: f64, hi: f64) -> Wrench {
    let f = rng.log_range(lo, hi);
    let a = rng.range(0.0, TAU);
    Wrench::new(f * a.cos(), f * a.sin(), f * rng.range(-0.15, 0.15))
}

/// The paper's u_t = 0.4 J/mm³ in J/m³ (SPEC-NOTES 3).
pub const PAPER_ENERGY: f64 = 4e8;

/// Runs `sim` over t = 0, 0.01, …, 10 s on its planned path, committing every sample.
pub fn run(mut sim: Simulation<4>) -> Vec<Step<4>> {
    let mut steps = Vec::with_capacity(1001);
    for k in 0..=1000 {
        let t = k as f64 * 0.01;
        let tip = sim.planned_tip(t);
        let step = sim.evaluate(t, &tip, PAPER_ENERGY, &Wrench::zeros()).expect("paper sample evaluates");
        sim.commit(&step);
        steps.push(step);
    }
    steps
}

/// Largest absolute entry.
pub fn amax<const N: usize>(v: &PerWire<N>) -> f64 {
    v.iter().fold(0.0, |m, x| m.max(x.abs()))
}

/// Property-test settings: `n` cases (PROPTEST_CASES overrides) from a fixed seed, so that a
/// landing never depends on luck; PROPTEST_RNG_SEED explores other seeds. Failures found that
/// way go to the committed `.proptest-regressions` files and are replayed first.
pub fn proptest_config(n: u32) -> proptest::test_runner::Config {
    use proptest::test_runner::{Config, RngSeed};
    let n = std::env::var("PROPTEST_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(n);
    let config = Config { cases: n, ..Config::default() };
    if std::env::var_os("PROPTEST_RNG_SEED").is_none() {
        Config { rng_seed: RngSeed::Fixed(20261213), ..config }
    } else {
        config
    }
}

/// A random capacity problem: a random machine and pose, a weight-like w0, a cut-like w1, and
/// bounds wide enough that a good share of the poses are feasible at rest.
pub fn capacity_problem<const N: usize>(rng: &mut Rng) -> (Jacobian<N>, Wrench, Wrench, TensionLimits) {
    loop {
        let m = random_machine::<N>(rng);
        let pose = random_pose(rng, &m);
        let Some(w) = Wires::at(&m, &pose) else { continue };
        let w0 = Wrench::new(rng.range(-20.0, 20.0), m.mass * 9.81 + rng.range(0.0, 50.0), rng.range(-2.0, 2.0));
        let w1 = random_wrench(rng, 50.0, 5000.0);
        let min = rng.range(0.0, 50.0);
        let lim = TensionLimits { min, max: min + rng.log_range(200.0, 7e4) };
        return (w.jacobian, w0, w1, lim);
    }
}
