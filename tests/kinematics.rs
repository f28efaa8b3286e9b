//! Kinematics, trajectory, cutting and contact (eqs. 1, 7–25) against independent computations.

mod common;

use cablecut::model::cutting::Cutting;
use cablecut::model::geometry::Machine;
use cablecut::model::kinematics::Wires;
use cablecut::model::math::{Pose, Twist, Vec2, angle_0_2pi};
use cablecut::model::trajectory::{PlannedPath, Quintic, Tool, ToolPath, Workpiece, platform_motion};
use cablecut::model::wrench::ContactModel;
use common::{Rng, random_machine, random_paper_pose, random_pose};
use std::f64::consts::{PI, TAU};

/// R(φ) r_Bi/P, computed here without the crate.
fn attach<const N: usize>(m: &Machine<N>, i: usize, phi: f64) -> Vec2 {
    let a = phi + m.attach_angle[i];
    Vec2::new(a.cos(), a.sin()) * m.attach_radius[i]
}

/// l_i = |a_i − x_P − R(φ) r_Bi/P|.
fn lengths<const N: usize>(m: &Machine<N>, x: &Pose) -> nalgebra::SVector<f64, N> {
    nalgebra::SVector::<f64, N>::from_fn(|i, _| (m.anchors[i] - Vec2::new(x.x, x.y) - attach(m, i, x.z)).norm())
}

/// J by central differences of the lengths: l̇ = −J ẋ (eq. 1), so column k = −∂l/∂x_k.
fn check_jacobian<const N: usize>(m: &Machine<N>, x: &Pose) {
    let w = Wires::at(m, x).expect("non-degenerate pose");
    let h = 1e-6;
    for k in 0..3 {
        let mut e = Pose::zeros();
        e[k] = h;
        let fd = -(lengths(m, &(x + e)) - lengths(m, &(x - e))) / (2.0 * h);
        for i in 0..N {
            let err = (w.jacobian[(i, k)] - fd[i]).abs();
            assert!(err < 1e-7, "J[{i},{k}] = {} vs FD {} at {x:?}", w.jacobian[(i, k)], fd[i]);
        }
    }
    // Eq. (1) row by row: [cos α, sin α, −r_B sin(φ + θ − α)], and the lengths themselves.
    let l = lengths(m, x);
    for i in 0..N {
        let a = w.angles()[i];
        let row = [a.cos(), a.sin(), -m.attach_radius[i] * (x.z + m.attach_angle[i] - a).sin()];
        for k in 0..3 {
            assert!((w.jacobian[(i, k)] - row[k]).abs() < 1e-12, "eq. (1) row {i} col {k}");
        }
        assert!((w.lengths[i] - l[i]).abs() < 1e-12);
        // α_i points from B_i to A_i.
        let b = Vec2::new(x.x, x.y) + attach(m, i, x.z);
        let d = m.anchors[i] - b;
        assert!((d.y.atan2(d.x) - a).abs() < 1e-12);
    }
    // l̇ = −J ẋ for a random direction.
    let v = Twist::new(0.3, -0.7, 1.1);
    let fd = (lengths(m, &(x + v * h)) - lengths(m, &(x - v * h))) / (2.0 * h);
    assert!((w.length_rates(&v) - fd).amax() < 1e-7);
}

#[test]
fn jacobian_matches_finite_differences_paper_machine() {
    let m = Machine::paper();
    let mut rng = Rng::new(1);
    for _ in 0..500 {
        check_jacobian(&m, &random_paper_pose(&mut rng));
    }
}

#[test]
fn jacobian_matches_finite_differences_random_6_and_8_wire_machines() {
    let mut rng = Rng::new(2);
    for _ in 0..200 {
        let m6 = random_machine::<6>(&mut rng);
        let x = random_pose(&mut rng, &m6);
        check_jacobian(&m6, &x);
        let m8 = random_machine::<8>(&mut rng);
        let x = random_pose(&mut rng, &m8);
        check_jacobian(&m8, &x);
    }
    // A hand-built 6-wire machine too.
    let m6 = Machine::<6> {
        anchors: [
            Vec2::new(-1.5, -1.0),
            Vec2::new(0.0, -1.2),
            Vec2::new(1.5, -1.0),
            Vec2::new(1.5, 1.0),
            Vec2::new(0.0, 1.2),
            Vec2::new(-1.5, 1.0),
        ],
        attach_radius: nalgebra::SVector::<f64, 6>::repeat(0.1),
        attach_angle: nalgebra::SVector::<f64, 6>::from_fn(|i, _| (210.0 + 60.0 * i as f64).to_radians()),
        mass: 3.0,
        inertia: 0.02,
        spool_radius: nalgebra::SVector::<f64, 6>::repeat(0.05),
        spool_inertia: nalgebra::SVector::<f64, 6>::repeat(0.0008),
        spool_damping: nalgebra::SVector::<f64, 6>::repeat(0.01),
        gravity: 9.81,
    };
    for _ in 0..100 {
        let x = random_pose(&mut rng, &m6);
        check_jacobian(&m6, &x);
    }
}

/// `Wires::lengths_and_rates` (the FMU's kinematics-only commit) gives the lengths and
/// l̇ = −J ẋ of `Wires::at` + `length_rates` bit for bit, zero twist components included.
fn check_lengths_and_rates<const N: usize>(m: &Machine<N>, x: &Pose, v: &Twist) {
    let w = Wires::at(m, x).expect("non-degenerate pose");
    let rot = nalgebra::Rotation2::new(x.z);
    let (l, r) = Wires::lengths_and_rates(m, &m.body_attachments(), &rot, x, v).expect("non-degenerate pose");
    let bits = |a: &[f64]| a.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(l.as_slice()), bits(w.lengths.as_slice()), "lengths at {x:?}");
    assert_eq!(bits(r.as_slice()), bits(w.length_rates(v).as_slice()), "rates at {x:?}, {v:?}");
}

#[test]
fn lengths_and_rates_equal_wires_bit_for_bit() {
    let mut rng = Rng::new(4);
    let paper = Machine::paper();
    let twist = |rng: &mut Rng| {
        let mut v = Twist::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), rng.range(-2.0, 2.0));
        // zeros and negative zeros, where a sum's sign of zero could differ
        for k in 0..3 {
            match rng.range(0.0, 6.0) as u32 {
                0 => v[k] = 0.0,
                1 => v[k] = -0.0,
                _ => {}
            }
        }
        v
    };
    for _ in 0..2000 {
        let v = twist(&mut rng);
        check_lengths_and_rates(&paper, &random_paper_pose(&mut rng), &v);
        let m6 = random_machine::<6>(&mut rng);
        let (x, v) = (random_pose(&mut rng, &m6), twist(&mut rng));
        check_lengths_and_rates(&m6, &x, &v);
    }
    check_lengths_and_rates(&paper, &Pose::zeros(), &Twist::zeros());
}

/// l̈ from `length_accelerations` vs central differences of l̇ = −J(x(t)) ẋ(t) along a
/// smooth motion x(t) = x0 + A sin(ω t + ψ) (componentwise).
fn check_length_accelerations<const N: usize>(m: &Machine<N>, rng: &mut Rng) {
    let x0 = random_pose(rng, m);
    let amp = Pose::new(rng.range(0.02, 0.1), rng.range(0.02, 0.1), rng.range(0.05, 0.3));
    let om = Pose::new(rng.range(0.5, 3.0), rng.range(0.5, 3.0), rng.range(0.5, 3.0));
    let ps = Pose::new(rng.range(0.0, TAU), rng.range(0.0, TAU), rng.range(0.0, TAU));
    let at = |t: f64| {
        let x = Pose::from_fn(|k, _| x0[k] + amp[k] * (om[k] * t + ps[k]).sin());
        let v = Pose::from_fn(|k, _| amp[k] * om[k] * (om[k] * t + ps[k]).cos());
        let a = Pose::from_fn(|k, _| -amp[k] * om[k] * om[k] * (om[k] * t + ps[k]).sin());
        (x, v, a)
    };
    let rate = |t: f64| {
        let (x, v, _) = at(t);
        Wires::at(m, &x).unwrap().length_rates(&v)
    };
    let h = 1e-5;
    for k in 0..5 {
        let t = 0.37 * k as f64;
        let (x, v, a) = at(t);
        let w = Wires::at(m, &x).unwrap();
        let fd = (rate(t + h) - rate(t - h)) / (2.0 * h);
        let ana = w.length_accelerations(&v, &a);
        let scale = 1.0 + fd.amax();
        assert!((ana - fd).amax() < 1e-7 * scale, "l̈ {ana:?} vs FD {fd:?}");
        // and l̇ vs differences of the lengths along the same motion
        let fdl = (lengths(m, &at(t + h).0) - lengths(m, &at(t - h).0)) / (2.0 * h);
        assert!((w.length_rates(&v) - fdl).amax() < 1e-8);
    }
}

#[test]
fn length_accelerations_match_finite_differences() {
    let mut rng = Rng::new(3);
    let paper = Machine::paper();
    for _ in 0..100 {
        check_length_accelerations(&paper, &mut rng);
        let m6 = random_machine::<6>(&mut rng);
        check_length_accelerations(&m6, &mut rng);
        let m8 = random_machine::<8>(&mut rng);
        check_length_accelerations(&m8, &mut rng);
    }
}

/// r_C2/P at φ = 0 from the paper's numbers (eq. 8, SPEC-NOTES 2), computed here.
fn paper_tip_offset() -> Vec2 {
    let d = f64::to_radians;
    Vec2::new(0.12 * d(240.0).cos() + 0.12 * d(290.0).cos(), 0.12 * d(240.0).sin() + 0.12 * d(290.0).sin())
}

/// Eq. (9) with θ_PC2 = θ_PC2(0) + φ, written independently.
fn eq9(tip: Vec2, phi: f64) -> Pose {
    let r0 = paper_tip_offset();
    let (s, c) = phi.sin_cos();
    let r = Vec2::new(c * r0.x - s * r0.y, s * r0.x + c * r0.y);
    Pose::new(tip.x - r.x, tip.y - r.y, phi)
}

fn check_motion_along(tip_at: &dyn Fn(f64) -> ToolPath, times: &[f64]) {
    let tool = Tool::paper();
    let h = 1e-4;
    let pose = |t: f64| {
        let p = tip_at(t);
        eq9(p.pos, p.phi)
    };
    for &t in times {
        let mo = platform_motion(&tool, &tip_at(t));
        assert!((mo.pose - pose(t)).amax() < 1e-12, "eq. (9) at t = {t}");
        // eq. (11): ẋ = d/dt of eq. (9)
        let fd_v = (pose(t + h) - pose(t - h)) / (2.0 * h);
        let scale_v = 1.0 + fd_v.amax();
        assert!((mo.twist - fd_v).amax() < 1e-7 * scale_v, "eq. (11) at t = {t}: {:?} vs {fd_v:?}", mo.twist);
        // eq. (12): ẍ = second difference of eq. (9) …
        let fd_a = (pose(t + h) - pose(t) * 2.0 + pose(t - h)) / (h * h);
        let scale_a = 1.0 + fd_a.amax();
        assert!((mo.accel - fd_a).amax() < 1e-5 * scale_a, "eq. (12) at t = {t}: {:?} vs {fd_a:?}", mo.accel);
        // … and central difference of eq. (11)
        let tw = |t: f64| platform_motion(&tool, &tip_at(t)).twist;
        let fd_a2 = (tw(t + h) - tw(t - h)) / (2.0 * h);
        assert!((mo.accel - fd_a2).amax() < 1e-7 * scale_a);
    }
}

#[test]
fn platform_motion_eqs_11_12_along_planned_path() {
    let w = Workpiece::paper();
    let path = PlannedPath::new(&w.points(), 0.0, 10.0, 0.0, 2f64.to_radians());
    let times: Vec<f64> = (1..100).map(|k| k as f64 * 0.1 + 0.003).collect();
    check_motion_along(&|t| path.at(t), &times);
}

#[test]
fn platform_motion_eqs_11_12_along_random_smooth_path() {
    let mut rng = Rng::new(4);
    for _ in 0..30 {
        let c = Vec2::new(rng.range(-0.5, 0.5), rng.range(-0.5, 0.5));
        let (ax, ay, af) = (rng.range(0.05, 0.3), rng.range(0.05, 0.3), rng.range(0.1, 1.0));
        let (wx, wy, wf) = (rng.range(0.3, 3.0), rng.range(0.3, 3.0), rng.range(0.3, 3.0));
        let phi0 = rng.range(-1.0, 1.0);
        let tip = move |t: f64| ToolPath {
            pos: c + Vec2::new(ax * (wx * t).sin(), ay * (wy * t).cos()),
            vel: Vec2::new(ax * wx * (wx * t).cos(), -ay * wy * (wy * t).sin()),
            acc: Vec2::new(-ax * wx * wx * (wx * t).sin(), -ay * wy * wy * (wy * t).cos()),
            phi: phi0 + af * (wf * t).sin(),
            omega: af * wf * (wf * t).cos(),
            alpha: -af * wf * wf * (wf * t).sin(),
        };
        let times: Vec<f64> = (0..10).map(|k| k as f64 * 0.71).collect();
        check_motion_along(&tip, &times);
    }
}

#[test]
fn quintic_boundary_conditions_and_derivatives() {
    let mut rng = Rng::new(5);
    for _ in 0..200 {
        let t0 = rng.range(-5.0, 5.0);
        let dur = rng.range(0.5, 20.0);
        let s = (rng.range(-2.0, 2.0), rng.range(-1.0, 1.0), rng.range(-1.0, 1.0));
        let e = (rng.range(-2.0, 2.0), rng.range(-1.0, 1.0), rng.range(-1.0, 1.0));
        let q = Quintic::new(t0, dur, s, e);
        // Just inside the ends, the polynomial itself (not the held values) must meet them.
        let d = 1e-9 * dur;
        let (a, b) = (q.eval(t0 + d), q.eval(t0 + dur - d));
        let tol = 1e-6;
        assert!((a.0 - s.0).abs() < tol && (a.1 - s.1).abs() < tol && (a.2 - s.2).abs() < tol, "start {a:?} vs {s:?}");
        assert!((b.0 - e.0).abs() < tol && (b.1 - e.1).abs() < tol && (b.2 - e.2).abs() < tol, "end {b:?} vs {e:?}");
        // Held outside the interval.
        assert_eq!(q.eval(t0 + dur + 1.0), e);
        // q̇, q̈ vs central differences inside.
        let h = 1e-5 * dur;
        for k in 1..10 {
            let t = t0 + dur * k as f64 / 10.0;
            let (_, v, acc) = q.eval(t);
            let fd_v = (q.eval(t + h).0 - q.eval(t - h).0) / (2.0 * h);
            let fd_a = (q.eval(t + h).1 - q.eval(t - h).1) / (2.0 * h);
            let sc = 1.0 + (s.0 - e.0).abs() / dur + s.1.abs() + e.1.abs() + s.2.abs() + e.2.abs();
            assert!((v - fd_v).abs() < 1e-7 * sc, "q̇ {v} vs {fd_v}");
            assert!((acc - fd_a).abs() < 1e-6 * sc, "q̈ {acc} vs {fd_a}");
        }
    }
    // Rest-to-rest: q(T/2) = mid value, peak speed 15/8 Δq/T (10s³ − 15s⁴ + 6s⁵).
    let q = Quintic::rest_to_rest(1.0, 10.0, 0.0, 2.0);
    let (qm, vm, am) = q.eval(6.0);
    assert!((qm - 1.0).abs() < 1e-14 && (vm - 15.0 / 8.0 * 2.0 / 10.0).abs() < 1e-14 && am.abs() < 1e-14);
    let (q1, v1, a1) = q.eval(1.0 + 2.5);
    let s: f64 = 0.25;
    assert!((q1 - 2.0 * (10.0 * s.powi(3) - 15.0 * s.powi(4) + 6.0 * s.powi(5))).abs() < 1e-14);
    assert!((v1 - 2.0 / 10.0 * (30.0 * s * s - 60.0 * s.powi(3) + 30.0 * s.powi(4))).abs() < 1e-14);
    assert!((a1 - 2.0 / 100.0 * (60.0 * s - 180.0 * s * s + 120.0 * s.powi(3))).abs() < 1e-14);
    assert_eq!(q.eval(0.0), (0.0, 0.0, 0.0));
}

// W3…W6 by eqs. (13)–(15), hand-computed: φ_w = atan2(0.1, 0.75), sin = 0.1/√0.5725,
// cos = 0.75/√0.5725.
const W3: [f64; 2] = [-0.249867836280, -0.400991227901];
const W4: [f64; 2] = [0.500132163720, -0.300991227901];
const W5: [f64; 2] = [-0.448113416416, -0.427423971919];
const W6: [f64; 2] = [0.698377743857, -0.274558483882];

#[test]
fn paper_cut_points_eqs_13_15() {
    let p = Workpiece::paper().points();
    assert!((p.slope - 0.132_551_532_296_674).abs() < 1e-14);
    assert!((p.slope.to_degrees() - 7.594_643_368_591).abs() < 1e-9);
    for (got, want) in [(p.w3, W3), (p.w4, W4), (p.w5, W5), (p.w6, W6)] {
        assert!((got.x - want[0]).abs() < 1e-11 && (got.y - want[1]).abs() < 1e-11, "{got:?} vs {want:?}");
    }
    // W3W4 is parallel to W1W2 at distance d_ct = 1 mm; W5–W3 and W6–W4 are 0.2 m.
    assert!(((p.w5 - p.w3).norm() - 0.2).abs() < 1e-12 && ((p.w6 - p.w4).norm() - 0.2).abs() < 1e-12);
}

#[test]
fn planned_tip_lies_on_line_eq_16() {
    let sim = cablecut::model::Simulation::<4>::paper();
    let (x5, y5, x6, y6) = (W5[0], W5[1], W6[0], W6[1]);
    // eq. (16)
    let slope = (y5 - y6) / (x5 - x6);
    let icpt = (x5 * y6 - x6 * y5) / (x5 - x6);
    for k in 0..=1000 {
        let t = k as f64 * 0.01;
        let tip = sim.planned_tip(t);
        assert!((tip.pos.y - (slope * tip.pos.x + icpt)).abs() < 1e-10, "t = {t}: {:?}", tip.pos);
        // velocity and acceleration along the line too
        assert!((tip.vel.y - slope * tip.vel.x).abs() < 1e-12 && (tip.acc.y - slope * tip.acc.x).abs() < 1e-12);
    }
    let (a, b) = (sim.planned_tip(0.0), sim.planned_tip(10.0));
    assert!((a.pos - Vec2::new(x5, y5)).norm() < 1e-10 && a.vel.norm() == 0.0 && a.acc.norm() == 0.0 && a.phi == 0.0);
    assert!((b.pos - Vec2::new(x6, y6)).norm() < 1e-10 && b.vel.norm() == 0.0 && b.acc.norm() == 0.0);
    assert!((b.phi - 2f64.to_radians()).abs() < 1e-15 && b.omega == 0.0 && b.alpha == 0.0);
    // x_C2 is a rest-to-rest quintic: halfway at t = 5 s.
    let m = sim.planned_tip(5.0);
    assert!((m.pos.x - 0.5 * (x5 + x6)).abs() < 1e-10 && (m.phi - 1f64.to_radians()).abs() < 1e-15);
}

#[test]
fn tool_tip_offset_spec_note_2() {
    let tool = Tool::paper();
    let r = tool.tip_offset();
    assert!((r.x - -0.0190).abs() < 5e-5 && (r.y - -0.2167).abs() < 5e-5, "{r:?}");
    assert!((r - paper_tip_offset()).norm() < 1e-15);
    // Two 0.12 m vectors at 240° and 290°: |r| = 0.24 cos 25°, at 265°.
    let (len, ang) = tool.polar();
    assert!((len - 0.24 * 25f64.to_radians().cos()).abs() < 1e-15);
    assert!((ang - 265f64.to_radians()).abs() < 1e-14);
}

#[test]
fn theta_pc2_eq_10_equals_atan2_in_0_2pi() {
    let mut rng = Rng::new(6);
    let reference = |v: &Vec2| {
        let a = v.y.atan2(v.x);
        if a < 0.0 { a + TAU } else { a }
    };
    for _ in 0..20000 {
        let r = rng.log_range(1e-6, 1e6);
        let a = rng.range(-PI, PI);
        let v = Vec2::new(r * a.cos(), r * a.sin());
        let (got, want) = (angle_0_2pi(&v), reference(&v));
        assert!((0.0..=TAU).contains(&got));
        let d = (got - want).abs();
        assert!(d.min(TAU - d) < 1e-12, "{v:?}: {got} vs {want}");
    }
    // Axes and the negative x axis, where the ratio of eq. (10) is y/0.
    for (v, want) in [
        (Vec2::new(2.0, 0.0), 0.0),
        (Vec2::new(0.0, 3.0), PI / 2.0),
        (Vec2::new(-4.0, 0.0), PI),
        (Vec2::new(0.0, -5.0), 1.5 * PI),
        (Vec2::new(-1.0, 1e-3), PI - 1e-3),
        (Vec2::new(-1.0, -1e-3), PI + 1e-3),
    ] {
        assert!((angle_0_2pi(&v) - want).abs() < 1e-9, "{v:?}");
    }
    // Close to the negative x axis (cancellation in |v| + x): still within 1e-7.
    for k in 1..12 {
        let y = 10f64.powi(-k);
        for s in [1.0, -1.0] {
            let v = Vec2::new(-1.0, s * y);
            assert!((angle_0_2pi(&v) - reference(&v)).abs() < 1e-7, "{v:?}");
        }
    }
}

/// F_c = 1600 N, F_t = F_c tan(β_f − α_r) for the paper's cut (eqs. 17, 21, SPEC-NOTES 3).
const FC: f64 = 1600.0;
fn paper_thrust() -> f64 {
    FC * (0.5f64.atan() - 10f64.to_radians()).tan()
}

#[test]
fn cutting_force_eq_21_and_thrust_eq_17() {
    let c = Cutting::paper();
    assert!((c.cutting_force(0.001, common::PAPER_ENERGY) - 1600.0).abs() < 1e-9);
    assert!((c.friction_angle() - 0.5f64.atan()).abs() < 1e-15);
    assert!((c.thrust_ratio() * 1600.0 - paper_thrust()).abs() < 1e-9);
    assert!((paper_thrust() - 475.918_219_511).abs() < 1e-6);
    let dull = Cutting { dull_tool: true, ..Cutting::paper() };
    assert!((dull.cutting_force(0.001, common::PAPER_ENERGY) - 2000.0).abs() < 1e-9);
    // Table 1: aluminium 0.4–1.1 J/mm³.
    let al = cablecut::model::cutting::material("aluminium").unwrap();
    assert_eq!((al.min_energy, al.max_energy), (4e8, 1.1e9));
}

/// Eq. (18). Merchant's circle: with the resultant R at angle β_f − α_r to the cutting
/// direction, the friction force along the rake face is F_f = F_c sin α_r + F_t cos α_r and
/// the normal force is N = F_c cos α_r − F_t sin α_r, so
///   μ_k = tan β_f = (F_t + F_c tan α_r) / (F_c − F_t tan α_r).
/// The paper prints the denominator as "F_t − F_c tan α_r", which is garbled.
#[test]
fn merchant_identity_eq_18() {
    let mut rng = Rng::new(7);
    for _ in 0..1000 {
        let mu = rng.range(0.3, 2.0);
        let alpha = rng.range(-20.0, 25.0).to_radians();
        let fc = rng.range(10.0, 5000.0);
        let ft = fc * (mu.atan() - alpha).tan(); // eq. (17)
        let ratio = (ft + fc * alpha.tan()) / (fc - ft * alpha.tan());
        assert!((ratio - mu).abs() < 1e-9 * mu, "μ {mu}, α {alpha}: {ratio}");
    }
    // The paper's cut: μ_k = 0.5, α_r = 10°.
    let (fc, ft, ta) = (FC, paper_thrust(), 10f64.to_radians().tan());
    assert!(((ft + fc * ta) / (fc - ft * ta) - 0.5).abs() < 1e-12);
    // The printed form does not give μ_k.
    assert!(((ft + fc * ta) / (ft - fc * ta) - 0.5).abs() > 0.1);
}

/// Eqs. (22)–(25): the contact wrench is F and r_C2/P × F with
/// F = F_c (−sgn cos φ_w, −sgn sin φ_w) + F_t (−sin φ_w, cos φ_w).
#[test]
fn contact_moment_eq_23_25_is_cross_product() {
    let model = ContactModel::new(Workpiece::paper(), Cutting::paper(), &Tool::paper());
    let sim = cablecut::model::Simulation::<4>::paper();
    let phi_w = 0.1f64.atan2(0.75);
    let (sw, cw) = phi_w.sin_cos();
    let ft = paper_thrust();
    let mut rng = Rng::new(8);
    let mut checked = [0usize; 2];
    for k in 0..200 {
        // Inside the material: on the cutting line at t ∈ (3.2, 6.8) s, random φ.
        let t = 3.2 + 3.6 * k as f64 / 200.0;
        let mut tip = sim.planned_tip(t);
        tip.phi = rng.range(-0.5, 0.5);
        for sgn in [1.0, -1.0] {
            let tip = ToolPath { vel: tip.vel * sgn, ..tip };
            let c = model.contact(&tip, common::PAPER_ENERGY);
            assert!(c.active, "t = {t}");
            assert_eq!(c.direction, sgn);
            assert!((c.force - FC).abs() < 1e-6 && (c.thrust - ft).abs() < 1e-6);
            assert!((c.depth - 0.001).abs() < 1e-12);
            let speed = (tip.vel.x * cw + tip.vel.y * sw).abs();
            assert!((c.speed - speed).abs() < 1e-15 && (c.power - c.force * speed).abs() < 1e-9); // eq. (19)
            let f = Vec2::new(-sgn * cw, -sgn * sw) * c.force + Vec2::new(-sw, cw) * c.thrust;
            let r0 = paper_tip_offset();
            let (s, co) = tip.phi.sin_cos();
            let r = Vec2::new(co * r0.x - s * r0.y, s * r0.x + co * r0.y);
            let m = r.x * f.y - r.y * f.x;
            let w = c.wrench();
            assert!((w.x - f.x).abs() < 1e-9 && (w.y - f.y).abs() < 1e-9, "force {w:?} vs {f:?}");
            assert!((w.z - m).abs() < 1e-9, "moment {} vs {m} (sgn {sgn})", w.z);
            checked[(sgn < 0.0) as usize] += 1;
        }
    }
    assert_eq!(checked, [200, 200]);
    // Outside the material (approach, retract, above the surface) there is no contact.
    for t in [0.0, 1.0, 2.5, 7.5, 10.0] {
        let c = model.contact(&sim.planned_tip(t), common::PAPER_ENERGY);
        assert!(!c.active && c.wrench() == cablecut::model::math::Wrench::zeros(), "t = {t}");
    }
    let mut above = sim.planned_tip(5.0);
    above.pos += Vec2::new(-sw, cw) * 0.002;
    assert!(!model.contact(&above, common::PAPER_ENERGY).active);
}

/// `Simulation::params` is public: a change to it must take effect, as it does for the
/// machine's attachments (no stale caches). `ContactModel` keeps its inputs private, so a
/// changed cut is a new model. These recompute eqs. (9), (17) and the depth of cut.
#[test]
fn changed_tool_takes_effect() {
    let tip = cablecut::model::Simulation::<4>::paper().planned_tip(5.0);
    // A different tool: 0.10 m at 250°, then 0.15 m turned by 40°.
    let tool = Tool { mount_radius: 0.10, mount_angle: 250f64.to_radians(), length: 0.15, angle: 40f64.to_radians() };
    let mut sim = cablecut::model::Simulation::<4>::paper();
    sim.params.tool = tool.clone();
    let st = sim.evaluate(5.0, &tip, common::PAPER_ENERGY, &cablecut::model::math::Wrench::zeros()).unwrap();
    let want = platform_motion(&tool, &tip);
    assert!(
        (st.motion.pose - want.pose).amax() < 1e-12,
        "eq. (9) ignores params.tool: {:?} vs {:?}",
        st.motion.pose,
        want.pose
    );
}

#[test]
fn changed_friction_takes_effect() {
    let tip = cablecut::model::Simulation::<4>::paper().planned_tip(5.0);
    let model = ContactModel::new(Workpiece::paper(), Cutting { friction: 1.0, ..Cutting::paper() }, &Tool::paper());
    let c = model.contact(&tip, common::PAPER_ENERGY);
    let ft = FC * (1f64.atan() - 10f64.to_radians()).tan(); // eq. (17)
    assert!((c.thrust - ft).abs() < 1e-6, "eq. (17) ignores cutting.friction: F_t = {} vs {ft}", c.thrust);
}

#[test]
fn changed_workpiece_takes_effect() {
    let tip = cablecut::model::Simulation::<4>::paper().planned_tip(5.0);
    // W2 moved up: the tip at t = 5 s is now deeper than 1 mm.
    let model = ContactModel::new(
        Workpiece { w2: Vec2::new(0.5, -0.2), ..Workpiece::paper() },
        Cutting::paper(),
        &Tool::paper(),
    );
    let c = model.contact(&tip, common::PAPER_ENERGY);
    let want = model.workpiece().depth_at(&tip.pos).unwrap();
    assert!((c.depth - want).abs() < 1e-12, "depth {} vs Workpiece::depth_at {want}", c.depth);
}
