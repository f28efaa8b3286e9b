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
use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettings, DefaultSolver, IPSolver, NonnegativeConeT, SolverStatus, ZeroConeT};
use criterion::{Criterion, criterion_group, criterion_main};
use rayon::prelude::*;

const EIGHT: &str = r#"
[machine]
anchors = [[-1, -0.75], [1, -0.75], [1, 0.75], [-1, 0.75], [0, -0.75], [0, 0.75], [-1, 0], [1, 0]]
attachment_angles_deg = [225, 315, 45, 135, 270, 90, 180, 0]
"#;

fn clarabel_capacity<const N: usize>(j: &Jacobian<N>, w0: &Wrench, w1: &Wrench, lim: &TensionLimits) -> Option<f64> {
    let t = lim.max;
    let n1 = N + 1;
    let mut rows: Vec<Vec<f64>> =
        (0..3).map(|r| (0..n1).map(|c| if c < N { j[(c, r)] } else { -w1[r] / t }).collect()).collect();
    let mut b: Vec<f64> = (0..3).map(|r| w0[r] / t).collect();
    for i in 0..N {
        rows.push((0..n1).map(|c| if c == i { 1.0 } else { 0.0 }).collect());
        b.push(1.0);
        rows.push((0..n1).map(|c| if c == i { -1.0 } else { 0.0 }).collect());
        b.push(-lim.min / t);
    }
    rows.push((0..n1).map(|c| if c == N { -1.0 } else { 0.0 }).collect());
    b.push(0.0);
    let a = CscMatrix::from(&rows);
    let p = CscMatrix::zeros((n1, n1));
    let mut q = vec![0.0; n1];
    q[N] = -1.0;
    let cones = [ZeroConeT(3), NonnegativeConeT(2 * N + 1)];
    let settings = DefaultSettings {
        verbose: false,
        tol_gap_abs: 1e-10,
        tol_gap_rel: 1e-10,
        tol_feas: 1e-10,
        ..DefaultSettings::default()
    };
    let mut solver = DefaultSolver::new(&p, &q, &a, &b, &cones, settings).unwrap();
    solver.solve();
    matches!(solver.solution.status, SolverStatus::Solved | SolverStatus::AlmostSolved).then(|| solver.solution.x[N])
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
        if let (Some(s), true) = (clarabel_capacity(j, &cut.w0, &cut.w1, &lim), ours.rest_feasible()) {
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
            let r = clarabel_capacity(black_box(&jacobians[k]), &cut.w0, &cut.w1, &lim);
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
