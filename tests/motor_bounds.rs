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

// --- The motors' bounds in the design studies: `check` and the workspace map -------------

#[path = "../benches/common/capacity_lp.rs"]
mod capacity_lp;

use cablecut::model::capacity::capacity;
use cablecut::model::math::Wrench;
use cablecut::model::pathcheck::check_path;
use cablecut::model::scenario::SpoolAccelerationSpec;
use cablecut::model::tensions::{TensionLimits, WireLimits};
use cablecut::model::workspace::{StaticCut, grid};
use capacity_lp::{Lp, clarabel_capacity};
use common::{Rng, capacity_problem, cases, random_machine, random_pose, random_wrench};

/// Capacity with a bound per wire against Clarabel's LP over (τ, s) with the same bounds:
/// random machines, poses and wrenches; each τ_max,i drawn around τ_max, some below the rest
/// tension, so that every kind of range (none, from 0, from some s_lo > 0) occurs.
fn per_wire_capacity_against_clarabel<const N: usize>(seed: u64) {
    let mut rng = Rng::new(seed);
    let (mut compared, mut none, mut lifted, mut unknown) = (0, 0, 0, 0);
    let mut worst = 0.0f64;
    for case in 0..cases(40, 300) {
        let (j, w0, w1, common) = capacity_problem::<N>(&mut rng);
        let (min, max) = (common.min, common.max);
        let upper = PerWire::<N>::from_fn(|_, _| min + (max - min) * rng.range(0.05, 1.0));
        let lim = WireLimits::with_upper(&common, &upper);
        let Ok(ours) = capacity(&j, &w0, &w1, &lim) else { continue };
        let (top, bottom) =
            (clarabel_capacity(&j, &w0, &w1, &lim, 1.0, 1e-11), clarabel_capacity(&j, &w0, &w1, &lim, -1.0, 1e-11));
        let rel = |a: f64, b: f64| (a - b).abs() / b.abs().max(1.0);
        match (top, bottom, ours.range) {
            (Lp::Optimal(hi), Lp::Optimal(lo), Some((a, b))) => {
                let d = rel(b, hi).max(rel(a, lo));
                assert!(d <= 1e-6, "N = {N}, case {case}: ours [{a}, {b}], Clarabel [{lo}, {hi}]");
                worst = worst.max(d);
                compared += 1;
                lifted += usize::from(a > 0.0);
            }
            (Lp::Infeasible, _, None) => none += 1,
            (Lp::Unknown(_), _, _) | (_, Lp::Unknown(_), _) => unknown += 1,
            (top, bottom, range) => panic!("N = {N}, case {case}: Clarabel {top:?} / {bottom:?}, ours {range:?}"),
        }
    }
    eprintln!(
        "N = {N}: {compared} compared (worst {worst:.1e}, {lifted} from s_lo > 0), {none} empty, {unknown} unknown"
    );
    assert!(compared >= cases(10, 100) && none > 0, "too few cases of a kind: {compared} compared, {none} empty");
    assert!(unknown * 20 <= compared, "Clarabel failed too often: {unknown}");
}

#[test]
fn per_wire_capacity_matches_clarabel_n4() {
    per_wire_capacity_against_clarabel::<4>(41);
}

#[test]
fn per_wire_capacity_matches_clarabel_n6() {
    per_wire_capacity_against_clarabel::<6>(61);
}

/// Equal bounds per wire are the common bound: the same capacity, bit for bit.
#[test]
fn equal_per_wire_bounds_give_the_same_capacity() {
    fn same<const N: usize>(seed: u64) {
        let mut rng = Rng::new(seed);
        for _ in 0..200 {
            let m = random_machine::<N>(&mut rng);
            let pose = random_pose(&mut rng, &m);
            let Some(w) = Wires::at(&m, &pose) else { continue };
            let w0 = Wrench::new(0.0, m.mass * 9.81, 0.0);
            let w1 = random_wrench(&mut rng, 50.0, 5000.0);
            let lim = TensionLimits { min: 10.0, max: rng.log_range(300.0, 1e4) };
            let wide = WireLimits::with_upper(&lim, &PerWire::<N>::repeat(f64::INFINITY));
            assert_eq!(capacity(&w.jacobian, &w0, &w1, &lim).ok(), capacity(&w.jacobian, &w0, &w1, &wide).ok());
        }
    }
    same::<4>(5);
    same::<6>(6);
    same::<8>(8);
}

/// `check` with `limits.motor_torque_max` gives the full run's verdict at every sample (the
/// same feasible count and first infeasible time), for every material of Table 1 at its
/// highest energy with a dull tool and at its lowest with a sharp one, with β̈ by backward
/// difference (the default) and analytic. At 450 N·m some of them fail where they pass
/// without the motors' bound; at 1e9 N·m the verdicts are those without it.
#[test]
fn path_check_with_motor_bound_agrees_with_full_runs() {
    use cablecut::model::cutting::MATERIALS;
    use cablecut::model::scenario::{EnergyLevel, EnergySpec};
    let (mut motor_failures, mut failures_without) = (0, 0);
    for analytic in [false, true] {
        for m in &MATERIALS {
            for (level, dull) in [(EnergyLevel::Max, true), (EnergyLevel::Min, false)] {
                let mut s = Scenario::default();
                s.material.name = m.key.into();
                s.material.specific_energy = EnergySpec::Level(level);
                s.material.dull_tool = dull;
                if analytic {
                    s.simulation.spool_acceleration = SpoolAccelerationSpec::Analytic;
                }
                let u = s.specific_energy().unwrap();
                let without = check_path(&s.params::<4>().unwrap(), s.simulation.sample_times(), u).unwrap();
                failures_without += usize::from(!without.feasible);
                for t_max in [450.0, 1e9] {
                    s.limits.motor_torque_max = Some(t_max);
                    let params = s.params::<4>().unwrap();
                    let check = check_path(&params, s.simulation.sample_times(), u).unwrap();
                    let mut sim = Simulation::new(params);
                    let (mut bad, mut first) = (0, None);
                    for t in s.simulation.sample_times() {
                        let step = sim.evaluate(t, &sim.planned_tip(t), u, &Wrench::zeros()).unwrap();
                        if !step.solution.feasible {
                            bad += 1;
                            first.get_or_insert(t);
                        }
                        sim.commit(&step);
                    }
                    let case = format!("{} {level:?} dull {dull}, T_max {t_max}, analytic β̈ {analytic}", m.key);
                    assert_eq!((check.infeasible_samples, check.first_infeasible), (bad, first), "{case}");
                    assert_eq!(check.feasible, bad == 0, "{case}");
                    if t_max == 1e9 {
                        assert_eq!(check, without, "{case}");
                    } else {
                        assert!(check.infeasible_samples >= without.infeasible_samples, "{case}");
                        assert!(check.least_capacity <= without.least_capacity, "{case}");
                        motor_failures += usize::from(!check.feasible && without.feasible);
                    }
                }
                s.limits.motor_torque_max = None;
            }
        }
    }
    eprintln!("failing without the motors: {failures_without}; failing only with them: {motor_failures}");
    assert!(motor_failures > 0, "450 N·m fails no path that passes without it");
}

/// The workspace map with `limits.motor_torque_max` = T_max takes each wire's static bound
/// T_max/r_p (eq. 3 at rest): for the paper's equal spools that is the map with
/// `tension_max` = T_max/r_p, point for point and bit for bit; for the six-wire machine with
/// two smaller spools, the per-wire solve and capacity with min(τ_max, T_max/r_p,i). A motor
/// strong enough never to bind leaves the map as it is.
#[test]
fn workspace_takes_the_motors_static_bound() {
    let paper = Scenario::default();
    let r_p = paper.spools.radius.get(0);
    assert!((0..4).all(|i| paper.spools.radius.get(i) == r_p));
    let map = |s: &Scenario| {
        let params = s.params::<4>().unwrap();
        let cut = StaticCut::new(&params, 0.0, common::PAPER_ENERGY);
        grid(&params.machine, 21).into_iter().map(|tip| cut.evaluate(tip)).collect::<Vec<_>>()
    };
    let none = map(&paper);
    let t_max = 0.5 * paper.limits.tension_max * r_p;
    let mut motor = paper.clone();
    motor.limits.motor_torque_max = Some(t_max);
    let mut rope = paper.clone();
    rope.limits.tension_max = t_max / r_p;
    let (with_motor, with_rope) = (map(&motor), map(&rope));
    assert_eq!(with_motor, with_rope);
    assert!(with_motor.iter().zip(&none).all(|(a, b)| a.capacity.capacity() <= b.capacity.capacity()));
    assert!(with_motor.iter().zip(&none).any(|(a, b)| a.capacity.capacity() < b.capacity.capacity()));
    let mut strong = paper.clone();
    strong.limits.motor_torque_max = Some(1e9);
    assert_eq!(map(&strong), none);

    let mut six = Scenario::from_toml(SIX).unwrap();
    // T_max/r_p,i = 10 and 12.5 kN, below the rope's 70 kN.
    let t_max = 500.0;
    six.limits.motor_torque_max = Some(t_max);
    let params = six.params::<6>().unwrap();
    let cut = StaticCut::new(&params, 0.0, common::PAPER_ENERGY);
    let upper = PerWire::<6>::from_fn(|i, _| t_max / six.spools.radius.get(i));
    let lim = WireLimits::with_upper(&params.limits, &upper);
    // (A smaller spool holds more tension for the same torque.)
    assert!(lim.max[0] < lim.max[4] && lim.max[4] < params.limits.max, "{lim:?}");
    let (mut feasible, mut regular) = (0, 0);
    for tip in grid(&params.machine, 15) {
        let p = cut.evaluate(tip);
        let Some(j) = cut.jacobian(&tip) else { continue };
        let (Ok(s), Ok(c)) =
            (cablecut::model::tensions::solve(&j, &(cut.w0 + cut.w1), &lim), capacity(&j, &cut.w0, &cut.w1, &lim))
        else {
            continue;
        };
        regular += 1;
        feasible += usize::from(s.feasible);
        assert_eq!((p.feasible, p.margin, p.capacity), (s.feasible, s.margin, c), "tip {tip:?}");
    }
    let free = StaticCut::new(&Scenario::from_toml(SIX).unwrap().params::<6>().unwrap(), 0.0, common::PAPER_ENERGY);
    let without = grid(&params.machine, 15).into_iter().filter(|&tip| free.evaluate(tip).feasible).count();
    eprintln!("six wires, T_max = {t_max} N·m: {feasible} of {regular} regular points feasible ({without} without)");
    assert!(
        feasible > 0 && feasible < without,
        "{feasible} feasible, {without} without the motors: no test of the bound"
    );
}
