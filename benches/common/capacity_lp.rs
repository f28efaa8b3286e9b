//! The wrench-capacity LP solved by Clarabel (interior point, a new solver per problem): the
//! independent oracle of `tests/workspace.rs` and the comparison of `benches/workspace.rs`.

#![allow(dead_code)]

use cablecut::model::math::{Jacobian, Wrench};
use cablecut::model::tensions::Bounds;
use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettings, DefaultSolver, IPSolver, NonnegativeConeT, SolverStatus, ZeroConeT};

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Lp {
    /// The optimal s.
    Optimal(f64),
    /// No s ≥ 0 is feasible.
    Infeasible,
    /// s is unbounded.
    Unbounded,
    Unknown(SolverStatus),
}

/// Clarabel LP: max `sign`·s s.t. Jᵀτ = w0 + s w1, τ_min ≤ τ_i ≤ τ_max,i, s ≥ 0 (τ in units
/// of the largest τ_max,i), to the gap and feasibility tolerance `tol`.
pub fn clarabel_capacity<const N: usize, L: Bounds<N>>(
    j: &Jacobian<N>,
    w0: &Wrench,
    w1: &Wrench,
    lim: &L,
    sign: f64,
    tol: f64,
) -> Lp {
    let t = lim.upper_size().max(1.0);
    let n1 = N + 1;
    let mut rows: Vec<Vec<f64>> =
        (0..3).map(|r| (0..n1).map(|c| if c < N { j[(c, r)] } else { -w1[r] / t }).collect()).collect();
    let mut b: Vec<f64> = (0..3).map(|r| w0[r] / t).collect();
    for i in 0..N {
        rows.push((0..n1).map(|c| if c == i { 1.0 } else { 0.0 }).collect());
        b.push(lim.upper(i) / t);
        rows.push((0..n1).map(|c| if c == i { -1.0 } else { 0.0 }).collect());
        b.push(-lim.lower() / t);
    }
    rows.push((0..n1).map(|c| if c == N { -1.0 } else { 0.0 }).collect());
    b.push(0.0);
    let a = CscMatrix::from(&rows);
    let p = CscMatrix::zeros((n1, n1));
    let mut q = vec![0.0; n1];
    q[N] = -sign;
    let cones = [ZeroConeT(3), NonnegativeConeT(2 * N + 1)];
    let settings = DefaultSettings {
        verbose: false,
        tol_gap_abs: tol,
        tol_gap_rel: tol,
        tol_feas: tol,
        max_iter: 400,
        ..DefaultSettings::default()
    };
    let mut solver = DefaultSolver::new(&p, &q, &a, &b, &cones, settings).unwrap();
    solver.solve();
    match solver.solution.status {
        SolverStatus::Solved | SolverStatus::AlmostSolved => Lp::Optimal(solver.solution.x[N]),
        SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible => Lp::Infeasible,
        SolverStatus::DualInfeasible | SolverStatus::AlmostDualInfeasible => Lp::Unbounded,
        st => Lp::Unknown(st),
    }
}
