//! Bounds from the motors (`limits.motor_torque_max`, issue 13): the upper tension bound of
//! wire i is min(τ_max, (T_max − c_m β̇_i − I_p β̈_i)/r_p) (eq. 3). Checked against eq. (3)
//! recomputed here at the solutions the motor bound limits, against runs without it (bit for
//! bit where it never binds), and against an independent interval of λ (SVD null space) at the
//! first sample the motor makes infeasible.

mod common;

use cablecut::model::kinematics::Wires;
use cablecut::model::math::PerWire;
use cablecut::model::tensions::Objective;
use cablecut::model::{Scenario, Simulation, Step};
use nalgebra::{DMatrix, SVD};

/// Six wires: the paper's frame with two more anchors at mid-span and, on wires 5 and 6,
/// smaller spools with more inertia and damping, so that each wire's own bound differs.
const SIX: &str = "[machine]\n\
    anchors = [[-1.0, -0.75], [1.0, -0.75], [1.0, 0.75], [-1.0, 0.75], [0.0, -0.75], [0.0, 0.75]]\n\
    attachment_angles_deg = [225, 315, 45, 135, 270, 90]\n\
    [spools]\n\
    radius = [0.05, 0.05, 0.05, 0.05, 0.04, 0.04]\n\
    inertia = [0.0008, 0.0008, 0.0008, 0.0008, 0.002, 0.002]\n\
    damping = [0.01, 0.01, 0.01, 0.01, 0.03, 0.03]\n";

/// Runs `scenario` with `limits.motor_torque_max` = `t_max` over its samples.
fn run<const N: usize>(scenario: &Scenario, t_max: Option<f64>, obj: Objective) -> (Simulation<N>, Vec<Step<N>>) {
    let mut s = scenario.clone();
    s.limits.motor_torque_max = t_max;
    let mut sim = Simulation::<N>::new(s.params().expect("valid scenario"));
    sim.params.objective = obj;
    let u_t = s.specific_energy().unwrap();
    let mut steps = Vec::new();
    for t in s.simulation.sample_times() {
        let tip = sim.planned_tip(t);
        let step = sim.evaluate(t, &tip, u_t, &Default::default()).expect("sample evaluates");
        sim.commit(&step);
        steps.push(step);
    }
    (sim, steps)
}

/// The paper's scenario with `limits.motor_torque_max` = `t_max` (N·m).
fn paper_with_motor(t_max: Option<f64>) -> Simulation<4> {
    let mut s = Scenario::default();
    s.limits.motor_torque_max = t_max;
    Simulation::new(s.params().expect("valid scenario"))
}

/// At every sample of `scenario` with T_max = `t_max` and each objective: the motor bound is
/// eq. (3) solved for τ, recomputed here from the step's β̇, β̈ and the scenario's spools
/// (r_p, I_p, c_m of each wire); no tension exceeds its bound where feasible, nor any motor
/// torque T_max; and every wire at a motor bound (feasible, or held there by the bounded
/// fallback where infeasible) has its motor torque r_p τ + c_m β̇ + I_p β̈ (eq. 3) equal to
/// T_max to round-off. Returns the count of such wires per objective.
fn check_eq3<const N: usize>(scenario: &Scenario, t_max: f64) -> [usize; 3] {
    let (r_p, i_p, c_m) = (&scenario.spools.radius, &scenario.spools.inertia, &scenario.spools.damping);
    let mut hits = [0; 3];
    for (o, obj) in [Objective::LeastNorm, Objective::MaxMargin, Objective::MinMax].into_iter().enumerate() {
        let (sim, steps) = run::<N>(scenario, Some(t_max), obj);
        let lim = sim.params.limits;
        for s in &steps {
            let b = s.motor_bound.expect("a motor bound with motor_torque_max");
            for i in 0..N {
                let (r, inertia, c) = (r_p.get(i), i_p.get(i), c_m.get(i));
                let want = (t_max - c * s.spool_speeds[i] - inertia * s.spool_accels[i]) / r;
                assert!((b[i] - want).abs() <= 1e-12 * want.abs().max(1.0), "t = {}: bound {} vs {want}", s.time, b[i]);
                let tau = s.solution.tensions[i];
                let torque = r * tau + c * s.spool_speeds[i] + inertia * s.spool_accels[i];
                assert!((s.torques[i] - torque).abs() <= 1e-12 * t_max, "the step's torque is eq. (3)'s");
                let upper = s.upper_bound(&lim, i);
                assert!(
                    tau <= upper + 1e-9 * upper.abs().max(1.0),
                    "{obj:?}, t = {}: wire {i} above its bound",
                    s.time
                );
                if s.motor_limited(&lim, i) && (upper - tau).abs() <= 1e-9 * upper.abs().max(1.0) {
                    hits[o] += 1;
                    assert!(
                        (torque - t_max).abs() <= 1e-9 * t_max,
                        "{obj:?}, t = {}: T_{} = {torque} at the motor bound, T_max = {t_max}",
                        s.time,
                        i + 1
                    );
                } else {
                    assert!(torque < t_max * (1.0 + 1e-12), "{obj:?}, t = {}: T_{} = {torque} > T_max", s.time, i + 1);
                }
            }
        }
        let feasible = steps.iter().filter(|s| s.solution.feasible).count();
        eprintln!(
            "N = {N}, {obj:?}, T_max = {t_max} N·m: {feasible} of {} samples feasible, {} wire-samples at the motor bound",
            steps.len(),
            hits[o]
        );
    }
    hits
}

#[test]
fn motor_bound_is_eq_3_paper() {
    // Four wires: the null vector is positive, so where the motor bound would bind the
    // interval of λ closes; the bounded fallback holds the wire at its motor bound there.
    let hits = check_eq3::<4>(&Scenario::default(), 700.0);
    assert!(hits.iter().all(|&h| h > 0), "{hits:?}");
}

#[test]
fn motor_bound_is_eq_3_six_wires() {
    let six = Scenario::from_toml(SIX).unwrap();
    let hits = check_eq3::<6>(&six, 500.0);
    assert!(hits.iter().all(|&h| h > 0), "{hits:?}");
}

/// Where the motor bound changes the paper's least-norm tensions, the tensions without it
/// broke it (the motor bound is the only change).
#[test]
fn motor_bound_changes_only_what_breaks_it() {
    let t_max = 700.0;
    let base = common::run(paper_with_motor(None));
    let with = common::run(paper_with_motor(Some(t_max)));
    let lim = paper_with_motor(None).params.limits;
    let mut changed = 0;
    for (a, b) in base.iter().zip(&with) {
        let broke = (0..4).any(|i| a.solution.tensions[i] > b.upper_bound(&lim, i));
        assert_eq!(broke, a.solution.tensions != b.solution.tensions, "t = {}", a.time);
        changed += usize::from(broke);
    }
    assert!(changed > 0);
}

/// Without `motor_torque_max`, or with one so large that it never binds, every step is the
/// same as before, bit for bit (motor_bound aside).
#[test]
fn huge_motor_torque_changes_nothing() {
    let base = common::run(paper_with_motor(None));
    assert!(base.iter().all(|s| s.motor_bound.is_none()));
    for obj in [Objective::LeastNorm, Objective::MaxMargin, Objective::MinMax] {
        let mut a = paper_with_motor(None);
        let mut b = paper_with_motor(Some(1e12));
        (a.params.objective, b.params.objective) = (obj, obj);
        for (x, y) in common::run(a).iter().zip(common::run(b)) {
            assert!(y.motor_bound.is_some());
            assert_eq!(format!("{x:?}"), format!("{:?}", Step { motor_bound: None, ..y }), "{obj:?}");
        }
    }
}

/// An independent feasibility test for n = 4 under per-wire upper bounds: the null vector of
/// Jᵀ and τ_p = J⁺w from nalgebra's SVD, then the interval of λ from the eight inequalities
/// τ_min ≤ τ_p,i + n_i λ ≤ τ_max,i, widened by `slack` (N).
fn feasible_by_svd(step: &Step<4>, sim: &Simulation<4>, slack: f64) -> bool {
    let j = Wires::at(&sim.params.machine, &step.motion.pose).expect("wires").jacobian;
    let jt = DMatrix::from_fn(3, 4, |r, c| j[(c, r)]);
    let svd = SVD::new(jt.clone(), true, true);
    let v_t = svd.v_t.as_ref().expect("V");
    // Jᵀ is 3×4: the full SVD's V_t has 3 rows; the null vector is orthogonal to them.
    let full = DMatrix::from_fn(4, 4, |r, c| if r < 3 { v_t[(r, c)] } else { 0.0 });
    let mut n = PerWire::<4>::from_fn(|i, _| if i == 0 { 1.0 } else { 0.0 });
    for e in 0..4 {
        let mut cand = PerWire::<4>::from_fn(|i, _| if i == e { 1.0 } else { 0.0 });
        for r in 0..3 {
            let row = PerWire::<4>::from_fn(|i, _| full[(r, i)]);
            cand -= row * row.dot(&cand);
        }
        if cand.norm() > n.norm() * 0.5 || e == 0 {
            n = cand / cand.norm();
        }
    }
    let w = DMatrix::from_fn(3, 1, |r, _| step.required[r]);
    let tp = svd.pseudo_inverse(1e-12).expect("pinv") * w;
    let lim = sim.params.limits;
    let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
    for i in 0..4 {
        let (a, b) = (lim.min - slack - tp[i], step.upper_bound(&lim, i) + slack - tp[i]);
        let (a, b) = if n[i] > 0.0 { (a / n[i], b / n[i]) } else { (b / n[i], a / n[i]) };
        lo = lo.max(a);
        hi = hi.min(b);
    }
    lo <= hi
}

/// A motor limit that the cut's tensions exceed: the run is infeasible from some sample on,
/// the first infeasible sample admits no tensions within the motor bounds by the independent
/// interval test (even with 1e-6 N of slack), and the sample before it does.
#[test]
fn weak_motor_makes_the_cut_infeasible() {
    let t_max = 450.0;
    let mut sim = paper_with_motor(Some(t_max));
    let mut first = None;
    for k in 0..=1000 {
        let t = k as f64 * 0.01;
        let tip = sim.planned_tip(t);
        let step = sim.evaluate(t, &tip, common::PAPER_ENERGY, &Default::default()).unwrap();
        if first.is_none() {
            assert_eq!(step.solution.feasible, feasible_by_svd(&step, &sim, 0.0), "t = {t}");
            if !step.solution.feasible {
                assert!(!feasible_by_svd(&step, &sim, 1e-6), "t = {t}: feasible with 1e-6 N of slack");
                first = Some(t);
            }
        }
        sim.commit(&step);
    }
    let first = first.expect("T_max = 450 N·m makes some sample infeasible");
    eprintln!("T_max = {t_max} N·m: first infeasible at t = {first} s");
    assert!(first > 3.0 && first < 7.0, "infeasible while cutting, got t = {first}");
}

/// A motor that cannot hold τ_min even at rest makes every sample infeasible, and the motor
/// bound reported lies below τ_min.
#[test]
fn motor_below_tension_min_is_infeasible() {
    let run = common::run(paper_with_motor(Some(0.05)));
    let lim = paper_with_motor(None).params.limits;
    for s in &run {
        assert!(!s.solution.feasible, "t = {}", s.time);
        let b = s.motor_bound.unwrap();
        assert!((0..4).any(|i| b[i] < lim.min), "t = {}: {b:?}", s.time);
        assert!(s.solution.tensions.iter().all(|t| t.is_finite()));
    }
}
