//! The workspace map (issue 13): per-pose feasibility + margin + capacity, for n = 4 (the
//! paper's machine) and n = 8 (its frame with four more anchors at the mid-edges), single
//! thread and on all cores, against Clarabel solving the same capacity LP.
//!
//! - `workspace/n{4,8}/point`: one `StaticCut::evaluate` (the least-norm solve at s = 1 and
//!   the capacity LP) per iteration, cycling over the 101 × 101 grid of `cablecut workspace`.
//! - `workspace/n{4,8}/capacity`: the capacity LP alone.
//! - `workspace/n{4,8}/map_1_thread`, `map_all_cores`: the whole 101 × 101 map (10 201 poses)
//!   through rayon, in a pool of 1 thread and of all cores.
//! - `workspace/n{4,8}/clarabel_capacity`: Clarabel (interior point, new solver per pose) on
//!   the capacity LP max s s.t. Jᵀτ = w₀ + s w₁, τ_min ≤ τ ≤ τ_max, s ≥ 0. Before timing, the
//!   bench checks on 400 grid poses that it agrees with ours (to 1e-6 relative).
//!
//! `cargo bench --bench workspace -- --measurement-time 3 --warm-up-time 1`

use std::hint::black_box;

use cablecut::model::Scenario;
use cablecut::model::capacity::capacity;
use cablecut::model::math::{Jacobian, Vec2, Wrench};
use cablecut::model::tensions::TensionLimits;
use cablecut::model::workspace::{StaticCut, grid};
use criterion::{Criterion, criterion_group, criterion_main};
use rayon::prelude::*;

#[path = "common/capacity_lp.rs"]
mod capacity_lp;
use capacity_lp::{Lp, clarabel_capacity};

const EIGHT: &str = r#"
[machine]
anchors = [[-1, -0.75], [1, -0.75], [1, 0.75], [-1, 0.75], [0, -0.75], [0, 0.75], [-1, 0], [1, 0]]
attachment_angles_deg = [225, 315, 45, 135, 270, 90, 180, 0]
"#;

/// Clarabel's capacity, where it solves (the bench's tolerance: 1e-10).
fn clarabel<const N: usize>(j: &Jacobian<N>, w0: &Wrench, w1: &Wrench, lim: &TensionLimits) -> Option<f64> {
    match clarabel_capacity(j, w0, w1, lim, 1.0, 1e-10) {
        Lp::Optimal(s) => Some(s),
        _ => None,
    }
}

fn group<const N: usize>(c: &mut Criterion, scenario: &Scenario) {
    let params = scenario.params::<N>().unwrap();
    let u = scenario.specific_energy().unwrap();
    let cut = StaticCut::new(&params, 0.0, u);
    let tips: Vec<Vec2> = grid(&params.machine, 101);
    let jacobians: Vec<Jacobian<N>> = tips.iter().filter_map(|t| cut.jacobian(t)).collect();
    let lim = params.limits;
    // Agreement before timing.
    let (mut compared, mut worst) = (0, 0.0f64);
    for j in jacobians.iter().step_by(jacobians.len() / 400) {
        let ours = capacity(j, &cut.w0, &cut.w1, &lim).unwrap();
        if let (Some(s), true) = (clarabel(j, &cut.w0, &cut.w1, &lim), ours.rest_feasible()) {
            let d = (ours.capacity() - s).abs() / s.max(1.0);
            assert!(d < 1e-6, "n = {N}: capacity {} vs Clarabel {s}", ours.capacity());
            worst = worst.max(d);
            compared += 1;
        }
    }
    eprintln!("workspace n = {N}: {compared} rest-feasible poses agree with Clarabel, max rel. diff {worst:.1e}");
    let mut g = c.benchmark_group(format!("workspace/n{N}"));
    g.bench_function("point", |b| {
        let mut k = 0;
        b.iter(|| {
            let r = cut.evaluate(black_box(tips[k]));
            k = (k + 1) % tips.len();
            r
        })
    });
    g.bench_function("capacity", |b| {
        let mut k = 0;
        b.iter(|| {
            let r = capacity(black_box(&jacobians[k]), &cut.w0, &cut.w1, &lim);
            k = (k + 1) % jacobians.len();
            r
        })
    });
    let one = rayon::ThreadPoolBuilder::new().num_threads(1).build().unwrap();
    let all = rayon::ThreadPoolBuilder::new().build().unwrap();
    for (name, pool) in [("map_1_thread", &one), ("map_all_cores", &all)] {
        g.bench_function(name, |b| {
            b.iter(|| pool.install(|| tips.par_iter().map(|&t| cut.evaluate(t)).collect::<Vec<_>>()))
        });
    }
    g.bench_function("clarabel_capacity", |b| {
        let mut k = 0;
        b.iter(|| {
            let r = clarabel(black_box(&jacobians[k]), &cut.w0, &cut.w1, &lim);
            k = (k + 1) % jacobians.len();
            r
        })
    });
    g.finish();
}

fn benches(c: &mut Criterion) {
    group::<4>(c, &Scenario::default());
    group::<8>(c, &toml::from_str::<Scenario>(EIGHT).unwrap());
}

criterion_group!(workspace, benches);
criterion_main!(workspace);
