//! Tension objectives (`limits.objective`, `tensions.objective`) against an LP oracle:
//! Clarabel's max-margin and min-max LPs on thousands of random feasible problems for
//! n = 4, 6, 8; least-norm unchanged bit for bit; the FMU parameter end to end. With per-wire
//! upper bounds (the motors' torque limit, `limits.motor_torque_max`) every objective, the
//! least-norm one too (Clarabel's QP), against the same oracle for n = 4 and 6.

mod common;

#[path = "support/fmu.rs"]
mod fmu;

use cablecut::fmi2::types::fmi2Status::fmi2OK;
use cablecut::model::Simulation;
use cablecut::model::kinematics::Wires;
use cablecut::model::math::{Jacobian, PerWire, Wrench};
use cablecut::model::tensions::{
    Bounds, Infeasible, Objective, TensionLimits, TensionSolution, WireLimits, mean_radius, solve_objective, solve_with,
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

/// The largest finite upper bound: the scale of the problem (N).
fn top<const N: usize>(lim: &impl Bounds<N>) -> f64 {
    lim.upper_size()
}

/// Clarabel LP in (τ, t), in units of the largest τ_max,i: max-margin max t s.t.
/// τ_min + t ≤ τ_i ≤ τ_max,i − t; min-max min t s.t. τ ≤ t, τ_min ≤ τ_i ≤ τ_max,i; least-norm
/// the QP min ‖τ‖² + t² (t = 0) s.t. τ_min ≤ τ_i ≤ τ_max,i; all with Jᵀτ = w. The optimal
/// value (t, or ‖τ‖ for least-norm; N) and Clarabel's τ.
fn clarabel_lp<const N: usize>(
    j: &Jacobian<N>,
    w: &Wrench,
    lim: &impl Bounds<N>,
    obj: Objective,
) -> Option<(f64, PerWire<N>)> {
    let s = top(lim);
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
                rows.push(unit(i, 1.0, 1.0)); // τ_i + t ≤ τ_max,i
                b.push(lim.upper(i) / s);
                rows.push(unit(i, -1.0, 1.0)); // −τ_i + t ≤ −τ_min
                b.push(-lim.lower() / s);
            }
            _ => {
                if obj == Objective::MinMax {
                    rows.push(unit(i, 1.0, -1.0)); // τ_i − t ≤ 0
                    b.push(0.0);
                }
                rows.push(unit(i, 1.0, 0.0)); // τ_i ≤ τ_max,i
                b.push(lim.upper(i) / s);
                rows.push(unit(i, -1.0, 0.0)); // −τ_i ≤ −τ_min
                b.push(-lim.lower() / s);
            }
        }
    }
    let m = rows.len() - 3;
    let a = CscMatrix::from(&rows);
    let mut q = vec![0.0; n1];
    let p = match obj {
        Objective::LeastNorm => CscMatrix::identity(n1),
        _ => {
            q[N] = if obj == Objective::MaxMargin { -1.0 } else { 1.0 };
            CscMatrix::zeros((n1, n1))
        }
    };
    let cones = [ZeroConeT(3), NonnegativeConeT(m)];
    let mut solver = DefaultSolver::new(&p, &q, &a, &b, &cones, settings()).unwrap();
    solver.solve();
    let x = &solver.solution.x;
    let tau = PerWire::<N>::from_fn(|i, _| x[i] * s);
    let v = if obj == Objective::LeastNorm { tau.norm() } else { x[N] * s };
    matches!(solver.solution.status, SolverStatus::Solved).then_some((v, tau))
}

/// The objective's value at `tau`: the margin, the largest tension, or ‖τ‖.
fn value<const N: usize>(tau: &PerWire<N>, lim: &impl Bounds<N>, obj: Objective) -> f64 {
    match obj {
        Objective::MinMax => tau.max(),
        Objective::LeastNorm => tau.norm(),
        _ => cablecut::model::tensions::margin(tau, lim).0,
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
    check_with::<N, _>(seed, n_cases, obj, |_, lim| lim)
}

/// [`check`] with the bounds `bounds(rng, limits)` makes of each case's random limits.
fn check_with<const N: usize, L: Bounds<N>>(
    seed: u64,
    n_cases: usize,
    obj: Objective,
    bounds: impl Fn(&mut Rng, TensionLimits) -> L,
) -> Tally {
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
        let lim = bounds(&mut rng, lim);
        let scale = top(&lim);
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
        let sign = if obj == Objective::MaxMargin { 1.0 } else { -1.0 };
        assert!(sign * (v - v_ln) >= -1e-12 * scale, "N = {N}, case {case}: worse than least-norm: {v} vs {v_ln}");
        if sign * (v - v_ln) > 1e-9 * scale {
            t.better_than_least_norm += 1;
        }
        let Some((oracle, tau)) = clarabel_lp(&j, &w, &lim, obj) else { continue };
        t.compared += 1;
        if obj == Objective::LeastNorm {
            // Strictly convex: one minimizer, which Clarabel's QP finds to ≈1e-6 (as in
            // tests/tensions.rs); ours, within the bounds, is never longer than Clarabel's.
            let d = (ours.tensions - tau).amax() / scale;
            assert!(d <= 1e-5, "N = {N}, case {case}: least-norm τ differs from Clarabel's by {d:.2e}·τ_max");
            assert!(v <= oracle + 1e-7 * scale, "N = {N}, case {case}: ‖τ‖ = {v} > Clarabel's {oracle}");
            t.max_diff = t.max_diff.max(d);
            continue;
        }
        let diff = (v - oracle).abs() / scale;
        t.max_diff = t.max_diff.max(diff);
        assert!(
            diff <= 1e-9,
            "N = {N}, case {case}, {obj:?}: ours {v} vs Clarabel {oracle} (rel. {diff:.2e})\n{:?}",
            ours.tensions
        );
    }
    eprintln!(
        "{obj:?} N = {N}{}: {} feasible of {n_cases}, {} compared with Clarabel, max |t - t_lp| = {:.2e} tau_max, {} strictly better than least-norm",
        if seed >= 100 { " (per-wire upper bounds)" } else { "" },
        t.feasible,
        t.compared,
        t.max_diff,
        t.better_than_least_norm
    );
    assert!(t.compared * 10 >= t.feasible * 9, "Clarabel failed too often: {t:?}");
    assert!(t.feasible * 4 >= n_cases, "too few feasible cases: {t:?}");
    t
}

/// Bounds and Jᵀτ = w to round-off; the reported margin and binding wire are the tensions'.
fn check_solution<const N: usize>(
    j: &Jacobian<N>,
    w: &Wrench,
    lim: &impl Bounds<N>,
    s: &TensionSolution<N>,
    case: usize,
) {
    let scale = s.tensions.amax().max(w.amax()).max(1.0);
    let balance = (j.transpose() * s.tensions - w).amax() / scale;
    assert!(balance <= 1e-12, "N = {N}, case {case}: Jᵀτ − w = {balance:e}");
    for (i, &t) in s.tensions.iter().enumerate() {
        let tol = 1e-10 * top(lim);
        assert!(t >= lim.lower() - tol && t <= lim.upper(i) + tol, "case {case}: τ = {t} outside {lim:?}");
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

/// Per-wire upper bounds: the case's τ_max lowered, for each wire with probability ½, to a
/// random fraction of it in [0.2, 1], as a motor's torque limit does (never below τ_min here:
/// those cases are infeasible, which the least-norm cross-check covers).
fn per_wire<const N: usize>(rng: &mut Rng, lim: TensionLimits) -> WireLimits<N> {
    let upper = PerWire::<N>::from_fn(|_, _| {
        if rng.unit() < 0.5 { lim.max } else { lim.min + (lim.max - lim.min) * rng.range(0.2, 1.0) }
    });
    WireLimits::with_upper(&lim, &upper)
}

#[test]
fn per_wire_least_norm_against_qp_4_wires() {
    check_with::<4, _>(141, cases(1500, 10000), Objective::LeastNorm, per_wire);
}

#[test]
fn per_wire_least_norm_against_qp_6_wires() {
    check_with::<6, _>(161, cases(1000, 5000), Objective::LeastNorm, per_wire);
}

#[test]
fn per_wire_max_margin_against_lp_4_wires() {
    check_with::<4, _>(142, cases(1500, 10000), Objective::MaxMargin, per_wire);
}

#[test]
fn per_wire_max_margin_against_lp_6_wires() {
    check_with::<6, _>(162, cases(1000, 5000), Objective::MaxMargin, per_wire);
}

#[test]
fn per_wire_min_max_against_lp_4_wires() {
    check_with::<4, _>(143, cases(1500, 10000), Objective::MinMax, per_wire);
}

#[test]
fn per_wire_min_max_against_lp_6_wires() {
    check_with::<6, _>(163, cases(1000, 5000), Objective::MinMax, per_wire);
}

/// Per-wire bounds all equal to τ_max give today's results bit for bit: every objective, both
/// infeasible modes, n = 4, 6, 8.
#[test]
fn equal_per_wire_bounds_are_the_common_bound_bit_for_bit() {
    fn run<const N: usize>(seed: u64) {
        let mut rng = Rng::new(seed);
        let machine = random_machine::<N>(&mut rng);
        for _ in 0..300 {
            let j = Wires::at(&machine, &random_pose(&mut rng, &machine)).unwrap().jacobian;
            let lim = TensionLimits { min: 2.0, max: rng.range(300.0, 3000.0) };
            let wide = WireLimits::<N>::with_upper(&lim, &PerWire::repeat(f64::MAX));
            let w = random_wrench(&mut rng, 1.0, lim.max);
            for mode in [Infeasible::Bounded, Infeasible::Balanced] {
                for obj in [Objective::LeastNorm, Objective::MaxMargin, Objective::MinMax] {
                    let a = solve_objective(&j, &w, &lim, obj, mode, 0.1).unwrap();
                    let b = solve_objective(&j, &w, &wide, obj, mode, 0.1).unwrap();
                    assert_eq!(format!("{a:?}"), format!("{b:?}"), "{obj:?} {mode:?}");
                }
            }
        }
    }
    run::<4>(11);
    run::<6>(12);
    run::<8>(13);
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
