//! Tension objectives (`limits.objective`, `tensions.objective`) against an LP oracle:
//! Clarabel's max-margin and min-max LPs on thousands of random feasible problems for
//! n = 4, 6, 8; least-norm unchanged bit for bit; the FMU parameter end to end.

mod common;

#[path = "support/fmu.rs"]
mod fmu;

use cablecut::fmi2::types::fmi2Status::fmi2OK;
use cablecut::model::Simulation;
use cablecut::model::kinematics::Wires;
use cablecut::model::math::{Jacobian, PerWire, Wrench};
use cablecut::model::tensions::{
    Infeasible, Objective, TensionLimits, TensionSolution, mean_radius, solve_objective, solve_with,
};
use clarabel::algebra::CscMatrix;
use clarabel::solver::*;
use common::{Rng, cases, random_machine, random_pose, random_wrench};

fn settings() -> DefaultSettings<f64> {
    DefaultSettings {
        verbose: false,
        tol_gap_abs: 1e-11,
        tol_gap_rel: 1e-11,
        tol_feas: 1e-11,
        max_iter: 400,
        ..DefaultSettings::default()
    }
}

/// Clarabel LP in (τ, t), in units of τ_max: max-margin max t s.t. τ_min + t ≤ τ ≤ τ_max − t;
/// min-max min t s.t. τ ≤ t, τ_min ≤ τ ≤ τ_max; both with Jᵀτ = w. The optimal t (N).
fn clarabel_lp<const N: usize>(j: &Jacobian<N>, w: &Wrench, lim: &TensionLimits, obj: Objective) -> Option<f64> {
    let s = lim.max;
    let n1 = N + 1;
    let unit = |i: usize, a: f64, t: f64| {
        (0..n1)
            .map(|c| {
                if c == i {
                    a
                } else if c == N {
                    t
                } else {
                    0.0
                }
            })
            .collect()
    };
    let mut rows: Vec<Vec<f64>> =
        (0..3).map(|r| (0..n1).map(|c| if c < N { j[(c, r)] } else { 0.0 }).collect()).collect();
    let mut b: Vec<f64> = (0..3).map(|r| w[r] / s).collect();
    for i in 0..N {
        match obj {
            Objective::MaxMargin => {
                rows.push(unit(i, 1.0, 1.0)); // τ_i + t ≤ τ_max
                b.push(1.0);
                rows.push(unit(i, -1.0, 1.0)); // −τ_i + t ≤ −τ_min
                b.push(-lim.min / s);
            }
            _ => {
                rows.push(unit(i, 1.0, -1.0)); // τ_i − t ≤ 0
                b.push(0.0);
                rows.push(unit(i, 1.0, 0.0)); // τ_i ≤ τ_max
                b.push(1.0);
                rows.push(unit(i, -1.0, 0.0)); // −τ_i ≤ −τ_min
                b.push(-lim.min / s);
            }
        }
    }
    let m = rows.len() - 3;
    let a = CscMatrix::from(&rows);
    let p = CscMatrix::zeros((n1, n1));
    let mut q = vec![0.0; n1];
    q[N] = if obj == Objective::MaxMargin { -1.0 } else { 1.0 };
    let cones = [ZeroConeT(3), NonnegativeConeT(m)];
    let mut solver = DefaultSolver::new(&p, &q, &a, &b, &cones, settings()).unwrap();
    solver.solve();
    matches!(solver.solution.status, SolverStatus::Solved).then(|| solver.solution.x[N] * s)
}

/// The objective's value at `tau`: the margin, or the largest tension.
fn value<const N: usize>(tau: &PerWire<N>, lim: &TensionLimits, obj: Objective) -> f64 {
    match obj {
        Objective::MinMax => tau.max(),
        _ => tau.iter().map(|&t| (t - lim.min).min(lim.max - t)).fold(f64::INFINITY, f64::min),
    }
}

#[derive(Default, Debug)]
struct Tally {
    feasible: usize,
    compared: usize,
    max_diff: f64,
    better_than_least_norm: usize,
}

/// Random problems as in tests/tensions.rs: a new machine every 8 cases, wrench forces
/// log-uniform in [1 N, 0.5 τ_max]; the feasible ones are checked.
fn check<const N: usize>(seed: u64, n_cases: usize, obj: Objective) -> Tally {
    let mut rng = Rng::new(seed);
    let mut machine = random_machine::<N>(&mut rng);
    let mut t = Tally::default();
    for case in 0..n_cases {
        if case % 8 == 0 {
            machine = random_machine::<N>(&mut rng);
        }
        let x = random_pose(&mut rng, &machine);
        let j = Wires::at(&machine, &x).unwrap().jacobian;
        let min = if rng.unit() < 0.3 { 0.0 } else { rng.range(0.5, 50.0) };
        let lim = TensionLimits { min, max: rng.range(300.0, 3000.0) };
        let w = random_wrench(&mut rng, 1.0, 0.5 * lim.max);
        let rho = mean_radius(&machine.attach_radius);
        let ln = solve_with(&j, &w, &lim, Infeasible::Bounded, rho).unwrap();
        let ours = solve_objective(&j, &w, &lim, obj, Infeasible::Bounded, rho).unwrap();
        assert_eq!(ours.feasible, ln.feasible);
        if !ln.feasible {
            assert_eq!(ours, ln, "infeasible: the least-norm solve's answer");
            continue;
        }
        t.feasible += 1;
        check_solution(&j, &w, &lim, &ours, case);
        let v = value(&ours.tensions, &lim, obj);
        let v_ln = value(&ln.tensions, &lim, obj);
        let sign = if obj == Objective::MinMax { -1.0 } else { 1.0 };
        assert!(sign * (v - v_ln) >= -1e-12 * lim.max, "N = {N}, case {case}: worse than least-norm: {v} vs {v_ln}");
        if sign * (v - v_ln) > 1e-9 * lim.max {
            t.better_than_least_norm += 1;
        }
        let Some(oracle) = clarabel_lp(&j, &w, &lim, obj) else { continue };
        t.compared += 1;
        let diff = (v - oracle).abs() / lim.max;
        t.max_diff = t.max_diff.max(diff);
        assert!(
            diff <= 1e-9,
            "N = {N}, case {case}, {obj:?}: ours {v} vs Clarabel {oracle} (rel. {diff:.2e})\n{:?}",
            ours.tensions
        );
    }
    eprintln!(
        "{obj:?} N = {N}: {} feasible of {n_cases}, {} compared with Clarabel, max |t - t_lp| = {:.2e} tau_max, {} strictly better than least-norm",
        t.feasible, t.compared, t.max_diff, t.better_than_least_norm
    );
    assert!(t.compared * 10 >= t.feasible * 9, "Clarabel failed too often: {t:?}");
    assert!(t.feasible * 4 >= n_cases, "too few feasible cases: {t:?}");
    t
}

/// Bounds and Jᵀτ = w to round-off; the reported margin and binding wire are the tensions'.
fn check_solution<const N: usize>(
    j: &Jacobian<N>,
    w: &Wrench,
    lim: &TensionLimits,
    s: &TensionSolution<N>,
    case: usize,
) {
    let scale = s.tensions.amax().max(w.amax()).max(1.0);
    let balance = (j.transpose() * s.tensions - w).amax() / scale;
    assert!(balance <= 1e-12, "N = {N}, case {case}: Jᵀτ − w = {balance:e}");
    for &t in s.tensions.iter() {
        assert!(t >= lim.min - 1e-10 * lim.max && t <= lim.max * (1.0 + 1e-10), "case {case}: τ = {t} outside {lim:?}");
    }
    let (m, wire) = cablecut::model::tensions::margin(&s.tensions, lim);
    assert_eq!((s.margin, s.binding_wire), (m, wire));
    assert_eq!(s.violation, 0.0);
}

#[test]
fn max_margin_against_lp_4_wires() {
    check::<4>(41, cases(3000, 20000), Objective::MaxMargin);
}

#[test]
fn max_margin_against_lp_6_wires() {
    check::<6>(61, cases(2000, 10000), Objective::MaxMargin);
}

#[test]
fn max_margin_against_lp_8_wires() {
    check::<8>(81, cases(2000, 10000), Objective::MaxMargin);
}

#[test]
fn min_max_against_lp_4_wires() {
    check::<4>(42, cases(3000, 20000), Objective::MinMax);
}

#[test]
fn min_max_against_lp_6_wires() {
    check::<6>(62, cases(2000, 10000), Objective::MinMax);
}

#[test]
fn min_max_against_lp_8_wires() {
    check::<8>(82, cases(2000, 10000), Objective::MinMax);
}

/// `solve_objective` with least-norm is `solve_with`, bit for bit, in both infeasible modes.
#[test]
fn least_norm_is_solve_with_bit_for_bit() {
    fn run<const N: usize>(seed: u64) {
        let mut rng = Rng::new(seed);
        let machine = random_machine::<N>(&mut rng);
        for _ in 0..500 {
            let j = Wires::at(&machine, &random_pose(&mut rng, &machine)).unwrap().jacobian;
            let lim = TensionLimits { min: 2.0, max: rng.range(300.0, 3000.0) };
            let w = random_wrench(&mut rng, 1.0, lim.max);
            for mode in [Infeasible::Bounded, Infeasible::Balanced] {
                let a = solve_with(&j, &w, &lim, mode, 0.1).unwrap();
                let b = solve_objective(&j, &w, &lim, Objective::LeastNorm, mode, 0.1).unwrap();
                assert_eq!(format!("{a:?}"), format!("{b:?}"));
            }
        }
    }
    run::<4>(1);
    run::<6>(2);
    run::<8>(3);
}

#[test]
fn objective_codes() {
    for o in [Objective::LeastNorm, Objective::MaxMargin, Objective::MinMax] {
        assert_eq!(Objective::from_code(o.code()), Some(o));
    }
    assert_eq!(Objective::from_code(3), None);
    assert_eq!(Objective::default(), Objective::LeastNorm);
}

/// The paper run with each objective: every sample feasible, and the objective no worse
/// than least-norm's at each sample.
#[test]
fn paper_run_each_objective() {
    let base = common::run(Simulation::<4>::paper());
    for obj in [Objective::MaxMargin, Objective::MinMax] {
        let mut sim = Simulation::<4>::paper();
        sim.params.objective = obj;
        let run = common::run(sim);
        let lim = Simulation::<4>::paper().params.limits;
        let mut better = 0;
        for (a, b) in base.iter().zip(&run) {
            assert!(b.solution.feasible);
            let (va, vb) = (value(&a.solution.tensions, &lim, obj), value(&b.solution.tensions, &lim, obj));
            let sign = if obj == Objective::MinMax { -1.0 } else { 1.0 };
            assert!(sign * (vb - va) >= -1e-9 * lim.max, "t = {}: {vb} vs least-norm {va}", a.time);
            better += (sign * (vb - va) > 1e-6) as usize;
        }
        // In the paper's geometry the least-norm tensions (one wire at τ_min) are also the
        // min-max ones at every sample; max-margin moves them away from τ_min everywhere.
        if obj == Objective::MaxMargin {
            assert!(better > 500, "{obj:?}: better than least-norm at only {better} samples");
        }
    }
}

/// Through the FMU in process: `tensions.objective` selects the objective; the outputs equal
/// the model's, sample by sample.
#[test]
fn fmu_parameter_end_to_end() {
    for obj in [Objective::LeastNorm, Objective::MaxMargin, Objective::MinMax] {
        let f = fmu::Fmu::instantiate("objective").unwrap();
        assert_eq!(f.set_int("tensions.objective", obj.code() as i32), fmi2OK);
        f.init();
        assert_eq!(f.get_int("tensions.objective"), obj.code() as i32);
        let mut sim = Simulation::<4>::paper();
        sim.params.objective = obj;
        let model = common::run(sim);
        let mut k = 0;
        for s in 0..1000 {
            assert_eq!(f.step(s as f64 * 0.01, 0.01), fmi2OK);
            k += 1;
            if k % 50 == 0 {
                let step = &model[k];
                for i in 0..4 {
                    let t = f.get(&format!("wire[{}].tension", i + 1));
                    assert_eq!(t.to_bits(), step.solution.tensions[i].to_bits(), "{obj:?} sample {k} wire {}", i + 1);
                }
                assert_eq!(f.get("tensions.margin").to_bits(), step.solution.margin.to_bits());
            }
        }
    }
}
