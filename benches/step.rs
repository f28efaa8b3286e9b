//! One step of the paper's machine, bare and through the FMU's C functions (issue 4, benchmark 3).
//!
//! Every iteration is one sample at Δt = 1 ms, advancing through a window of the paper's
//! scenario: `cut` is the window where the tool cuts (samples 3074–6926, t ≈ 3.07–6.93 s), `nocut` the approach
//! before it (moving, not cutting). At the end of a window the state is restored to the
//! window's start (a clone of the Simulation; fmi2SetFMUstate for the FMU) outside the timed
//! region (`iter_custom`), so every timed iteration is a real step of the scenario.
//!
//! - `model/*`: `sim.evaluate(t, &sim.planned_tip(t), 4e8, &Wrench::zeros())` + `sim.commit`.
//! - `fmi_src0_dostep/*`: fmi2DoStep alone, path.source = 0 (built-in path).
//! - `fmi_src0_dostep_get/*`: fmi2DoStep + fmi2GetReal (4 tensions, 4 torques) +
//!   fmi2GetBoolean (tensions.feasible), path.source = 0.
//! - `fmi_src1_set_dostep_get/*`: fmi2SetReal (toolPath.* 9 values + specificEnergy, from the
//!   planned path, precomputed) + fmi2DoStep + the same gets, path.source = 1. Setting inputs
//!   makes the FMU evaluate the model at tc (the outputs at tc must reflect the new inputs)
//!   before it commits and evaluates at tc + h: two model evaluations per step.
//!
//! `cargo bench --bench step -- --measurement-time 3 --warm-up-time 1`

#[path = "common/fmi_host.rs"]
mod fmi_host;

use std::hint::black_box;
use std::time::{Duration, Instant};

use cablecut::fmi2::types::{fmi2FMUstate, fmi2Status};
use cablecut::model::math::Wrench;
use cablecut::model::{Simulation, Step};
use criterion::{Criterion, criterion_group, criterion_main};
use fmi_host::{Host, Io, input_values, vr};

const DT: f64 = 1e-3;
const ENERGY: f64 = 4e8;

/// Sample windows [lo, hi) at Δt = 1 ms: (cutting, approach before the cut). Found by
/// bisection on k with a fresh Simulation per probe (the contact depends only on the tip at
/// t), so that finding them costs a few dozen evaluations, not a run.
fn windows() -> ((u64, u64), (u64, u64)) {
    let cutting = |k: u64| {
        let sim = Simulation::<4>::paper();
        let t = k as f64 * DT;
        sim.evaluate(t, &sim.planned_tip(t), ENERGY, &Wrench::zeros()).expect("paper sample").contact.active
    };
    let mid = 5_000; // t = 5 s, the middle of the cut
    assert!(cutting(mid) && !cutting(0) && !cutting(10_000), "the paper's path cuts around t = 5 s only");
    // first k with cutting(k) in (0, mid], last k with cutting(k) in [mid, 10 000)
    let (mut a, mut b) = (0, mid);
    while b - a > 1 {
        let m = (a + b) / 2;
        if cutting(m) { b = m } else { a = m }
    }
    let first = b;
    let (mut a, mut b) = (mid, 10_000);
    while b - a > 1 {
        let m = (a + b) / 2;
        if cutting(m) { a = m } else { b = m }
    }
    ((first, a + 1), (1, first))
}

/// One model sample. Not inlined, so that a profile can count the steps (calls from
/// `ModelRun::run`); `evaluate` itself is a call either way.
#[inline(never)]
fn model_step(sim: &mut Simulation<4>, k: u64) -> Step<4> {
    let t = k as f64 * DT;
    let step = sim.evaluate(t, &sim.planned_tip(t), ENERGY, &Wrench::zeros()).expect("paper sample");
    sim.commit(&step);
    step
}

struct ModelRun {
    sim: Simulation<4>,
    saved: Simulation<4>,
    k: u64,
    lo: u64,
    hi: u64,
}

impl ModelRun {
    fn new((lo, hi): (u64, u64)) -> Self {
        let mut sim = Simulation::<4>::paper();
        for k in 0..lo {
            model_step(&mut sim, k);
        }
        Self { saved: sim.clone(), sim, k: lo, lo, hi }
    }

    fn run(&mut self, iters: u64) -> Duration {
        let mut left = iters;
        let mut total = Duration::ZERO;
        while left > 0 {
            let n = left.min(self.hi - self.k);
            let start = Instant::now();
            for _ in 0..n {
                black_box(model_step(&mut self.sim, self.k));
                self.k += 1;
            }
            total += start.elapsed();
            left -= n;
            if self.k == self.hi {
                self.sim.clone_from(&self.saved);
                self.k = self.lo;
            }
        }
        total
    }
}

#[derive(Clone, Copy, PartialEq)]
enum Mode {
    Src0DoStep,
    Src0DoStepGet,
    Src1SetDoStepGet,
}

struct FmuRun {
    host: Host,
    io: Io,
    mode: Mode,
    saved: fmi2FMUstate,
    /// Inputs at each sample of the window (path.source = 1), from the planned path.
    inputs: Vec<[f64; 10]>,
    out: [f64; 8],
    k: u64,
    lo: u64,
    hi: u64,
    worst: fmi2Status,
}

impl FmuRun {
    fn new(mode: Mode, (lo, hi): (u64, u64)) -> Self {
        let host = Host::new("bench");
        if mode == Mode::Src1SetDoStepGet {
            assert_eq!(host.set_int(vr("path.source"), 1), fmi2Status::fmi2OK);
        }
        host.init(0.0, None);
        let path = Simulation::<4>::paper();
        let inputs = (0..hi).map(|k| input_values(&path.planned_tip(k as f64 * DT), ENERGY)).collect();
        let mut run = FmuRun { host, io: Io::new(), mode, saved: std::ptr::null_mut(), inputs, out: [0.0; 8], k: 0, lo, hi, worst: fmi2Status::fmi2OK };
        for _ in 0..lo {
            run.step();
        }
        assert_eq!(run.worst, fmi2Status::fmi2OK, "steps before the window");
        run.saved = run.host.get_state();
        run
    }

    #[inline(always)]
    fn step(&mut self) {
        let h = &self.host;
        let mut s = fmi2Status::fmi2OK;
        if self.mode == Mode::Src1SetDoStepGet {
            s = s.max(h.set_reals(&self.io.inputs, &self.inputs[self.k as usize]));
        }
        s = s.max(h.do_step(self.k as f64 * DT, DT));
        if self.mode != Mode::Src0DoStep {
            s = s.max(h.get_reals(&self.io.outputs, &mut self.out));
            black_box(h.get_bool(self.io.feasible));
            black_box(&self.out);
        }
        self.worst = self.worst.max(s);
        self.k += 1;
    }

    fn run(&mut self, iters: u64) -> Duration {
        let mut left = iters;
        let mut total = Duration::ZERO;
        while left > 0 {
            let n = left.min(self.hi - self.k);
            let start = Instant::now();
            for _ in 0..n {
                self.step();
            }
            total += start.elapsed();
            left -= n;
            if self.k == self.hi {
                self.host.set_state(self.saved);
                // Rebuilds the instance's model from the restored state, outside the timing.
                self.host.get_reals(&self.io.outputs, &mut self.out);
                self.k = self.lo;
            }
        }
        assert_eq!(self.worst, fmi2Status::fmi2OK, "a step did not return fmi2OK");
        total
    }
}

fn step(c: &mut Criterion) {
    let (cut, nocut) = windows();
    eprintln!("windows at Δt = 1 ms: cutting samples {cut:?}, approach {nocut:?}");
    let mut g = c.benchmark_group("step");
    // Runners are made on first use, so a filtered run (e.g. under callgrind) sets up only its own.
    for (name, window) in [("cut", cut), ("nocut", nocut)] {
        let mut run: Option<ModelRun> = None;
        g.bench_function(format!("model/{name}"), |b| {
            let run = run.get_or_insert_with(|| ModelRun::new(window));
            b.iter_custom(|iters| run.run(iters))
        });
    }
    for (mode, label, windows) in [
        (Mode::Src0DoStep, "fmi_src0_dostep", &[("cut", cut), ("nocut", nocut)][..]),
        (Mode::Src0DoStepGet, "fmi_src0_dostep_get", &[("cut", cut)][..]),
        (Mode::Src1SetDoStepGet, "fmi_src1_set_dostep_get", &[("cut", cut), ("nocut", nocut)][..]),
    ] {
        for &(name, window) in windows {
            let mut run: Option<FmuRun> = None;
            g.bench_function(format!("{label}/{name}"), |b| {
                let run = run.get_or_insert_with(|| FmuRun::new(mode, window));
                b.iter_custom(|iters| run.run(iters))
            });
            if let Some(run) = &run {
                assert_eq!(run.host.counts.problems(), 0, "the FMU logged warnings or errors");
            }
        }
    }
    g.finish();
}

criterion_group!(benches, step);
criterion_main!(benches);
