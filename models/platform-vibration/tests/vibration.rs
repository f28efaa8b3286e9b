//! The physics of PlatformVibration against independent derivations: K⁻¹w by LU, the
//! frequencies √eig(M⁻¹K)/2π by nalgebra's Schur decomposition and by CableCut's own
//! `stiffness::modes`, the step against the matrix exponential of the first-order system and
//! a fine RK4 with C built without modes (a matrix square root by Denman–Beavers), on K from
//! the paper's run (`cablecut::model`).

use cablecut::model::Simulation;
use cablecut::model::math::Wrench as CWrench;
use cablecut::model::stiffness::{self as cs, analyze};
use nalgebra::{Matrix3, SMatrix, Schur, Vector3};
use platform_vibration::model::{DEFAULT_DAMPING_RATIO, paper};
use platform_vibration::vibration::{
    Inertia, Modes, Motion, Stiffness, Vec2, Vibration, modes, response, surface_normal, tip_deviation,
};

const M: Inertia = Inertia { mass: paper::MASS, inertia: paper::INERTIA };

/// The paper run's K, P and tool tip at time `t` (CableCut's Section 3 scenario).
fn paper_at(t: f64) -> (Stiffness, Vec2, Vec2) {
    let sim = Simulation::<4>::paper();
    let tip = sim.planned_tip(t);
    let step = sim.evaluate(t, &tip, 4e8, &CWrench::zeros()).unwrap();
    let a = analyze(&sim.params, &step).unwrap();
    let p = Vec2::new(step.motion.pose.x, step.motion.pose.y);
    (a.stiffness.total, p, step.tip.pos)
}

/// K at t = 0, during the cut, at its end and at 10 s.
fn paper_ks() -> Vec<(f64, Stiffness)> {
    [0.0, 3.5, 5.0, 6.9, 10.0].into_iter().map(|t| (t, paper_at(t).0)).collect()
}

/// √eig(M⁻¹K)/2π, ascending, from the real Schur form of the unsymmetric M⁻¹K.
fn frequencies(k: &Stiffness) -> Vector3<f64> {
    let minv_k = M.matrix().try_inverse().unwrap() * k;
    let mut e: Vec<f64> = Schur::new(minv_k).eigenvalues().unwrap().iter().copied().collect();
    e.sort_by(f64::total_cmp);
    Vector3::from_fn(|i, _| e[i].sqrt() / std::f64::consts::TAU)
}

fn rel(a: &Vector3<f64>, b: &Vector3<f64>) -> f64 {
    (a - b).norm() / b.norm()
}

#[test]
fn start_values_are_cablecuts_at_t0() {
    let (k, p, tool) = paper_at(0.0);
    assert_eq!(paper::STIFFNESS, [k[(0, 0)], k[(0, 1)], k[(0, 2)], k[(1, 1)], k[(1, 2)], k[(2, 2)]]);
    assert_eq!((paper::PLATFORM, paper::TOOL), ([p.x, p.y], [tool.x, tool.y]));
    let s = cablecut::model::Scenario::default();
    assert_eq!((paper::MASS, paper::INERTIA), (s.platform.mass, s.platform.inertia));
    assert_eq!((paper::W1, paper::W2), (s.workpiece.w1, s.workpiece.w2));
    // K at t = 0 is positive definite: an unconnected FMU runs.
    assert!(modes(&k, &M).unwrap().stable());
}

/// The outward normal is CableCut's bit for bit; the tip deviation and its normal component
/// follow CableCut's deflection convention (and the sign of cut.depthError).
#[test]
fn geometry_is_cablecuts() {
    let params = Simulation::<4>::paper().params;
    let n = surface_normal(&Vec2::from(paper::W1), &Vec2::from(paper::W2));
    assert_eq!(n, params.contact.surface_normal());
    for (t, k) in paper_ks() {
        let (_, p, tool) = paper_at(t);
        let r = tool - p;
        let w = CWrench::new(300.0, -800.0, 12.0);
        let d = cs::deflection(&k, &w, &r, &n);
        assert!(d.defined);
        let dq = k.lu().solve(&w).unwrap();
        let tip = tip_deviation(&dq, &r);
        assert!((tip - d.tip).norm() <= 1e-12 * d.tip.norm(), "t = {t}");
        assert!((tip.dot(&n) - d.depth_error).abs() <= 1e-12 * d.tip.norm(), "t = {t}");
    }
}

/// The model's modes are mass-normalised eigenvectors of K φ = λ M φ, and their eigenvalues
/// are CableCut's `stiffness::modes` and nalgebra's Schur ones.
#[test]
fn modes_match_cablecut_and_schur() {
    for (t, k) in paper_ks() {
        let m = modes(&k, &M).unwrap();
        let phi = m.shapes;
        let eye = phi.transpose() * M.matrix() * phi;
        let lam = phi.transpose() * k * phi;
        assert!((eye - Matrix3::identity()).amax() <= 1e-12, "t = {t}: {eye}");
        assert!((lam - Matrix3::from_diagonal(&m.eigenvalues)).amax() <= 1e-9 * m.eigenvalues[2], "t = {t}");
        let c = cs::modes(&k, M.mass, M.inertia);
        for j in 0..3 {
            let e = (m.eigenvalues[j] - c.modes[j].eigenvalue).abs() / c.modes[j].eigenvalue;
            assert!(e <= 1e-10, "t = {t}, mode {j}: {e:e}");
        }
        assert!(rel(&m.frequencies(), &frequencies(&k)) <= 1e-10);
    }
}

/// Under constant K and w the deviation settles to K⁻¹w (LU, not the modal path) within
/// 1e-9, and the rate to zero.
#[test]
fn settles_to_static_deflection() {
    let w = Vector3::new(250.0, -1600.0, 20.0);
    let mut worst = 0.0f64;
    for (t, k) in paper_ks() {
        let exact = k.lu().solve(&w).unwrap();
        let mut v = Vibration::new(M, DEFAULT_DAMPING_RATIO);
        let h = 1e-3;
        for n in 0..5000 {
            v.step(n as f64 * h, h, &k, &w).unwrap();
        }
        let e = rel(&v.motion.dq, &exact);
        worst = worst.max(e);
        assert!(e <= 1e-9, "t = {t}: {e:e}");
        assert!(v.motion.dv.norm() <= 1e-9 * exact.norm() * 2.0 * std::f64::consts::PI * 400.0);
    }
    println!("settled deviation vs K^-1 w (LU): worst relative error {worst:.2e}");
}

/// Free, undamped response of each mode alone: its frequency from the zero crossings of
/// its modal coordinate at h = T_min/20, /40 and /100 matches √eig(M⁻¹K)/2π within 1 % (in
/// fact to ~1e-6, the crossings' interpolation).
#[test]
fn free_response_frequencies() {
    let mut worst = 0.0f64;
    for (t, k) in paper_ks() {
        let expected = frequencies(&k);
        let c = cs::modes(&k, M.mass, M.inertia);
        let t_min = 1.0 / expected[2];
        for div in [20.0, 40.0, 100.0] {
            let h = t_min / div;
            for j in 0..3 {
                // CableCut's shape, independent of the model's eigen-solver.
                let shape = c.modes[j].shape;
                let m_shape = M.diagonal().component_mul(&shape);
                let mut v = Vibration::new(M, 0.0);
                v.motion = Motion { dq: shape, dv: Vector3::zeros() };
                let steps = (30.0 / expected[j] / h).ceil() as usize;
                let mut crossings = Vec::new();
                let mut last = (0.0, 1.0);
                for n in 0..steps {
                    v.step(n as f64 * h, h, &k, &Vector3::zeros()).unwrap();
                    let (tn, y) = ((n + 1) as f64 * h, m_shape.dot(&v.motion.dq));
                    if (y > 0.0) != (last.1 > 0.0) {
                        crossings.push(last.0 + (tn - last.0) * last.1 / (last.1 - y));
                    }
                    last = (tn, y);
                }
                let span = crossings.last().unwrap() - crossings[0];
                let f = (crossings.len() - 1) as f64 / (2.0 * span);
                let e = (f - expected[j]).abs() / expected[j];
                worst = worst.max(e);
                assert!(e < 0.01, "t = {t}, mode {j}, h = T_min/{div}: {f} Hz vs {} Hz", expected[j]);
                assert!((f - c.modes[j].frequency).abs() < 0.01 * c.modes[j].frequency);
            }
        }
    }
    println!("free-response frequencies from zero crossings vs sqrt(eig(M^-1 K))/2pi: worst error {worst:.2e}");
}

/// No phase error at all: after whole periods of a mode, taken in steps of a twentieth of
/// its period, the state is back where it started to round-off.
#[test]
fn whole_periods_return_to_the_start() {
    let k = paper_at(5.0).0;
    let m = modes(&k, &M).unwrap();
    let mut worst = 0.0f64;
    for j in 0..3 {
        let omega = m.eigenvalues[j].sqrt();
        let h = std::f64::consts::TAU / omega / 20.0;
        let mut v = Vibration::new(M, 0.0);
        let start = Motion { dq: m.shapes.column(j).into(), dv: Vector3::zeros() };
        v.motion = start;
        for n in 0..20 * 50 {
            v.step(n as f64 * h, h, &k, &Vector3::zeros()).unwrap();
        }
        let e = rel(&v.motion.dq, &start.dq);
        worst = worst.max(e);
        assert!(e <= 1e-11, "mode {j}: {e:e}");
    }
    println!(
        "after 50 periods in steps of T/20: |dq - dq0| / |dq0| <= {worst:.1e} (a frequency error below {:.0e})",
        worst / (std::f64::consts::TAU * 50.0)
    );
}

/// One step of 2h equals two steps of h (the flow property of an exact integrator), for
/// under-, critically and overdamped modes, at small and large steps, and for a K that is
/// not positive definite.
#[test]
fn two_steps_of_h_equal_one_of_2h() {
    let mut ks: Vec<Stiffness> = paper_ks().into_iter().map(|(_, k)| k).collect();
    let mut indefinite = ks[0];
    indefinite[(2, 2)] = -indefinite[(2, 2)];
    ks.push(indefinite);
    let w = Vector3::new(-40.0, 700.0, -3.0);
    let start = Motion { dq: Vector3::new(1e-5, -2e-5, 3e-4), dv: Vector3::new(-1e-3, 4e-3, 0.2) };
    let mut worst = 0.0f64;
    for k in &ks {
        let omega_max = modes(k, &M).unwrap().eigenvalues.abs().max().sqrt();
        for zeta in [0.0, 0.03, 0.7, 1.0, 2.5] {
            for h in [1e-6, 1e-4, 1e-3, 0.02] {
                let mut one = Vibration::new(M, zeta);
                let mut two = one.clone();
                one.motion = start;
                two.motion = start;
                one.step(0.0, 2.0 * h, k, &w).unwrap();
                two.step(0.0, h, k, &w).unwrap();
                two.step(h, h, k, &w).unwrap();
                // Each against the scale of its kind: displacement amplitudes, and velocities of
                // such amplitudes at the highest frequency (a decayed velocity is a small
                // difference of large terms, so its own norm is no scale).
                let sq = one.motion.dq.norm().max(start.dq.norm());
                let sv = one.motion.dv.norm().max(start.dv.norm()).max(omega_max * sq);
                let e = ((one.motion.dq - two.motion.dq).norm() / sq).max((one.motion.dv - two.motion.dv).norm() / sv);
                worst = worst.max(e);
                assert!(e <= 1e-12, "zeta {zeta}, h {h}: {e:e}");
            }
        }
    }
    println!("one step of 2h vs two of h: worst relative difference {worst:.1e}");
}

/// Undamped and unforced, ½ δq̇ᵀMδq̇ + ½ δqᵀKδq stays constant.
#[test]
fn undamped_energy_is_conserved() {
    const STEPS: usize = 1000;
    let mut worst = 0.0f64;
    for (_, k) in paper_ks() {
        let mut v = Vibration::new(M, 0.0);
        v.motion = Motion { dq: Vector3::new(2e-5, -1e-5, 4e-4), dv: Vector3::new(3e-3, 1e-3, -0.1) };
        let e0 = v.motion.energy(&M, &k);
        let h = 1.3e-4;
        for n in 0..STEPS {
            v.step(n as f64 * h, h, &k, &Vector3::zeros()).unwrap();
            let e = (v.motion.energy(&M, &k) - e0).abs() / e0;
            worst = worst.max(e);
        }
    }
    // Round-off only: each step's map is exact to a few ulps, which add up linearly (the same
    // map every step), 1e-12 over the first thousand steps.
    assert!(worst <= 1e-15 * STEPS as f64, "{worst:e}");
    println!(
        "undamped energy over {STEPS} steps of 1.3e-4 s: worst relative drift {worst:.1e} ({:.1e} per step)",
        worst / STEPS as f64
    );
}

/// A step change of K mid-run (constant w): afterwards the energy about the new equilibrium
/// never grows (ζ > 0), and the deviation settles to the new K⁻¹w.
#[test]
fn step_change_of_k_stays_stable() {
    let (k1, k2) = (paper_at(0.0).0, paper_at(5.0).0);
    let w = Vector3::new(500.0, -1200.0, 15.0);
    let mut v = Vibration::new(M, DEFAULT_DAMPING_RATIO);
    let h = 2e-4;
    for n in 0..137 {
        v.step(n as f64 * h, h, &k1, &w).unwrap();
    }
    let target = k2.lu().solve(&w).unwrap();
    let about = |m: &Motion| Motion { dq: m.dq - target, dv: m.dv }.energy(&M, &k2);
    let mut e = about(&v.motion);
    let e_switch = e;
    for n in 137..30_000 {
        let step = v.step(n as f64 * h, h, &k2, &w).unwrap();
        assert!(step.stable);
        let next = about(&v.motion);
        // Until the deviation from the equilibrium reaches the round-off of the deviation
        // itself (14 orders of magnitude in energy below the switch).
        if e > 1e-14 * e_switch {
            assert!(next <= e * (1.0 + 1e-12), "step {n}: energy grew from {e:e} to {next:e}");
        }
        e = next;
    }
    assert!(rel(&v.motion.dq, &target) <= 1e-9);
    println!("after a step change of K: energy {e_switch:.3e} J decays to {e:.1e} J, never growing");
}

/// A forced response (w changing every communication step) against the exact propagator
/// of the first-order 6×6 system by nalgebra's matrix exponential and a fine RK4, with the
/// modal damping matrix C = 2ζ M^{1/2} (M^{-1/2} K M^{-1/2})^{1/2} M^{1/2} built without
/// any eigen-decomposition.
#[test]
fn forced_response_matches_matrix_exponential_and_rk4() {
    let k = paper_at(3.5).0;
    let zeta = 0.05;
    let d = M.diagonal();
    let (s, si) = (d.map(f64::sqrt), d.map(|x| 1.0 / x.sqrt()));
    let a = Matrix3::from_fn(|r, c| k[(r, c)] * si[r] * si[c]);
    let root = sqrt_denman_beavers(&a);
    let c = Matrix3::from_fn(|r, cc| 2.0 * zeta * s[r] * root[(r, cc)] * s[cc]);
    let minv = M.matrix().try_inverse().unwrap();
    // z = (δq, δq̇, w): ż = [[0, I, 0], [−M⁻¹K, −M⁻¹C, M⁻¹], [0, 0, 0]] z.
    let mut sys = SMatrix::<f64, 9, 9>::zeros();
    sys.fixed_view_mut::<3, 3>(0, 3).copy_from(&Matrix3::identity());
    sys.fixed_view_mut::<3, 3>(3, 0).copy_from(&(-minv * k));
    sys.fixed_view_mut::<3, 3>(3, 3).copy_from(&(-minv * c));
    sys.fixed_view_mut::<3, 3>(3, 6).copy_from(&minv);
    let h = 7e-4;
    let propagator = (sys * h).exp();
    let mut v = Vibration::new(M, zeta);
    let mut z = nalgebra::SVector::<f64, 9>::zeros();
    let mut y = nalgebra::SVector::<f64, 9>::zeros();
    let (mut worst_exp, mut worst_rk4) = (0.0f64, 0.0f64);
    let sub = 200;
    for n in 0..400 {
        let t = n as f64 * h;
        let w = Vector3::new(800.0 * (90.0 * t).sin(), -1600.0 + 300.0 * (400.0 * t).cos(), 10.0 * (t * 40.0).sin());
        z.fixed_rows_mut::<3>(6).copy_from(&w);
        y.fixed_rows_mut::<3>(6).copy_from(&w);
        v.step(t, h, &k, &w).unwrap();
        z = propagator * z;
        let dt = h / sub as f64;
        for _ in 0..sub {
            let f = |x: &nalgebra::SVector<f64, 9>| sys * x;
            let k1 = f(&y);
            let k2 = f(&(y + k1 * (dt / 2.0)));
            let k3 = f(&(y + k2 * (dt / 2.0)));
            let k4 = f(&(y + k3 * dt));
            y += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (dt / 6.0);
        }
        let q = z.fixed_rows::<3>(0).into_owned();
        let qr = y.fixed_rows::<3>(0).into_owned();
        worst_exp = worst_exp.max(rel(&v.motion.dq, &q));
        worst_rk4 = worst_rk4.max(rel(&v.motion.dq, &qr));
        let vr = z.fixed_rows::<3>(3).into_owned();
        assert!(rel(&v.motion.dv, &vr) <= 1e-9, "step {n}");
    }
    assert!(worst_exp <= 1e-10, "{worst_exp:e}");
    assert!(worst_rk4 <= 1e-8, "{worst_rk4:e}");
    println!("forced response: vs matrix exponential {worst_exp:.1e}, vs RK4 (h/{sub}) {worst_rk4:.1e} relative");
}

/// The principal square root of a symmetric positive definite matrix (Denman–Beavers).
fn sqrt_denman_beavers(a: &Matrix3<f64>) -> Matrix3<f64> {
    let (mut y, mut z) = (*a, Matrix3::identity());
    for _ in 0..100 {
        let (yi, zi) = (y.try_inverse().unwrap(), z.try_inverse().unwrap());
        let next = (y + zi) * 0.5;
        z = (z + yi) * 0.5;
        let done = (next - y).amax() <= 1e-15 * next.amax();
        y = next;
        if done {
            break;
        }
    }
    (y + y.transpose()) * 0.5
}

/// The one-mode response in every case (under-, critically, overdamped, λ → 0, λ = 0,
/// λ < 0, both sides of the series/closed-form switch) against the exponential of
/// [[0, 1, 0], [−λ, −2ζ√|λ|, 1], [0, 0, 0]] h.
#[test]
fn mode_response_matches_exponential_in_every_case() {
    let h = 1e-3;
    let mut worst = 0.0f64;
    for l in [-200.0, -1.0, -1e-3, -1e-12, 0.0, 1e-20, 1e-6, 0.3, 0.999_999, 1.000_001, 3.0, 50.0, 900.0] {
        for zeta in [0.0, 0.03, 0.5, 0.999_999, 1.0, 1.000_001, 2.0, 8.0] {
            let lambda = l / (h * h);
            let r = response(lambda, zeta, h);
            let alpha = zeta * lambda.abs().sqrt();
            let sys = SMatrix::<f64, 3, 3>::new(0.0, 1.0, 0.0, -lambda, -2.0 * alpha, 1.0, 0.0, 0.0, 0.0);
            let e = (sys * h).exp();
            let got = [r.a, r.b, r.p, -lambda * r.b, r.d, r.b];
            let want = [e[(0, 0)], e[(0, 1)], e[(0, 2)], e[(1, 0)], e[(1, 1)], e[(1, 2)]];
            // Each entry against its own scale (a, d ~ 1; b ~ h; p ~ h²; λb ~ λh).
            let scales = [1.0, h, h * h, lambda.abs().max(1.0) * h, 1.0, h];
            for ((g, w), s) in got.iter().zip(want).zip(scales) {
                let mag = w.abs().max(s);
                let err = (g - w).abs() / mag;
                worst = worst.max(err);
                assert!(err <= 1e-10, "lambda h^2 = {l}, zeta = {zeta}: {g} vs {w} ({err:e})");
            }
        }
    }
    println!("one-mode response vs the matrix exponential: worst {worst:.1e}");
}

/// λ → 0 tends to the free mass, and the response is continuous through critical damping.
#[test]
fn mode_response_limits() {
    let h = 0.01;
    let free = response(0.0, 0.03, h);
    assert_eq!((free.a, free.b, free.d), (1.0, h, 1.0));
    assert!((free.p - h * h / 2.0).abs() <= 1e-18);
    let near = response(1e-12, 0.03, h);
    // α h = ζ √λ h = 3e-10: the free mass to that order.
    assert!((near.p - h * h / 2.0).abs() <= 1e-9 * h * h && (near.b - h).abs() <= 1e-9 * h);
    let lambda = 3e4;
    let (below, at, above) =
        (response(lambda, 1.0 - 1e-9, h), response(lambda, 1.0, h), response(lambda, 1.0 + 1e-9, h));
    for (x, y) in [(below, at), (above, at)] {
        assert!((x.a - y.a).abs() <= 1e-8 && (x.b - y.b).abs() <= 1e-8 * h && (x.p - y.p).abs() <= 1e-8 * h * h);
    }
}

/// A K that is not positive definite is integrated as it is, and reported: the unstable mode
/// grows like cosh(√|λ| t).
#[test]
fn indefinite_k_grows_and_says_so() {
    let mut k = paper_at(0.0).0;
    k[(2, 2)] = -1.0e3;
    let m: Modes = modes(&k, &M).unwrap();
    assert!(!m.stable() && m.eigenvalues[0] < 0.0);
    let mut v = Vibration::new(M, 0.0);
    let shape: Vector3<f64> = m.shapes.column(0).into();
    v.motion.dq = shape;
    let h = 1e-3;
    let step = v.step(0.0, h, &k, &Vector3::zeros()).unwrap();
    assert!(!step.stable);
    let growth = M.diagonal().component_mul(&shape).dot(&v.motion.dq);
    let expected = ((-m.eigenvalues[0]).sqrt() * h).cosh();
    assert!((growth - expected).abs() <= 1e-12 * expected, "{growth} vs {expected}");
    // Integrated long enough, the deviation overflows: an error, the state left as it was.
    let before = v.motion;
    let err = v.step(h, 1e6, &k, &Vector3::zeros()).unwrap_err();
    assert!(err.to_string().contains("no longer finite"), "{err}");
    assert_eq!(v.motion, before);
}

#[test]
fn invalid_parameters_are_refused() {
    for (m, i, z, name) in [(0.0, 1.0, 0.0, "mass"), (1.0, -1.0, 0.0, "inertia"), (1.0, 1.0, -0.1, "damping_ratio")] {
        let v = Vibration::new(Inertia { mass: m, inertia: i }, z);
        assert!(v.validate().unwrap_err().to_string().contains(name));
    }
}
