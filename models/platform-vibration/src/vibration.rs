//! The platform's small motion about its planned path (issue 11, item 2):
//!
//! ```text
//! M δq̈ + C δq̇ + K δq = w,    q = (x, y, φ),   M = diag(m, m, I_z)
//! ```
//!
//! with K the platform stiffness (CableCut's `stiffness.*`, K = −∂w/∂q, symmetric), w the
//! wrench the planned motion did not foresee (CableCut's `wrench.unbalanced.*`) and modal
//! damping C = M Φ diag(2 ζ ω_k) Φᵀ M, Φ the mass-normalised modes of K (Φᵀ M Φ = I,
//! Φᵀ K Φ = Λ = diag(λ_k), ω_k = √|λ_k|).
//!
//! # Exact integration
//!
//! Over a step of length h, K and w are held. In modal coordinates η = Φᵀ M δq the system
//! falls apart into three scalar equations
//!
//! ```text
//! η̈_k + 2 ζ ω_k η̇_k + λ_k η_k = f_k,   f = Φᵀ w constant,
//! ```
//!
//! each advanced by its closed-form solution ([`response`]): with g the impulse response
//! (g(0) = 0, ġ(0) = 1) and P = ∫₀ʰ g,
//!
//! ```text
//! η(h) = (ġ + 2αg) η₀ + g η̇₀ + P f,    η̇(h) = −λ g η₀ + ġ η̇₀ + g f,    α = ζ ω.
//! ```
//!
//! This is the exact flow of the held linear system, so the step has no frequency or
//! amplitude error at any h (only round-off), is stable for any h when K is positive
//! definite, and one step of 2h equals two steps of h. When K changes between steps the
//! physical state (δq, δq̇) carries over: it is projected onto the new modes at the start of
//! the next step. K that is not positive definite (a slack wire, an unstable pose) has a
//! mode with λ ≤ 0, whose exact solution grows; it is integrated as it is ([`Step::stable`]
//! says so) and the caller decides whether to warn.
//!
//! Everything is SI: m, rad, N, N·m, kg, kg·m², s.

use nalgebra::{Matrix3, SymmetricEigen, Vector2, Vector3};

/// δq = (δx, δy, δφ) or δq̇, in m, m, rad (m/s, m/s, rad/s).
pub type Coords = Vector3<f64>;
/// A planar wrench (F_x, F_y, M_z) about P, N and N·m.
pub type Wrench = Vector3<f64>;
/// K = −∂w/∂q: N/m, N/rad, N·m/rad, symmetric.
pub type Stiffness = Matrix3<f64>;
/// A point or vector in the base frame.
pub type Vec2 = Vector2<f64>;

/// Relative tolerance below which an eigenvalue counts as not positive (CableCut's
/// `stiffness::EIGEN_TOLERANCE`).
pub const EIGEN_TOLERANCE: f64 = 1e-12;

/// The platform's mass matrix M = diag(m, m, I_z) about P (CableCut's eq. 2 and
/// `stiffness::modes`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inertia {
    /// m (kg).
    pub mass: f64,
    /// I_z about P (kg·m²).
    pub inertia: f64,
}

impl Inertia {
    /// The diagonal of M.
    pub fn diagonal(&self) -> Vector3<f64> {
        Vector3::new(self.mass, self.mass, self.inertia)
    }

    pub fn matrix(&self) -> Matrix3<f64> {
        Matrix3::from_diagonal(&self.diagonal())
    }
}

/// The state: the deviation δq from the planned pose and its rate δq̇.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Motion {
    pub dq: Coords,
    pub dv: Coords,
}

impl Motion {
    /// ½ δq̇ᵀ M δq̇ + ½ δqᵀ K δq (J): conserved without damping and forcing.
    pub fn energy(&self, m: &Inertia, k: &Stiffness) -> f64 {
        0.5 * self.dv.dot(&(m.matrix() * self.dv)) + 0.5 * self.dq.dot(&(k * self.dq))
    }

    pub fn is_finite(&self) -> bool {
        self.dq.iter().chain(self.dv.iter()).all(|v| v.is_finite())
    }
}

/// The natural modes of M δq̈ + K δq = 0.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Modes {
    /// λ_k = ω_k², ascending (1/s²); may be zero or negative.
    pub eigenvalues: Vector3<f64>,
    /// Column k is mode k, mass-normalised: Φᵀ M Φ = I, Φᵀ K Φ = diag(λ).
    pub shapes: Matrix3<f64>,
}

impl Modes {
    /// Every eigenvalue above [`EIGEN_TOLERANCE`] × the largest |λ|: K is positive definite.
    pub fn stable(&self) -> bool {
        let e = &self.eigenvalues;
        e[0] > EIGEN_TOLERANCE * e[0].abs().max(e[2].abs())
    }

    /// f_k = √λ_k / 2π (Hz), 0 for λ_k ≤ 0.
    pub fn frequencies(&self) -> Vector3<f64> {
        self.eigenvalues.map(|l| if l > 0.0 { l.sqrt() / std::f64::consts::TAU } else { 0.0 })
    }
}

/// K φ = λ M φ through the symmetric M^{-1/2} K M^{-1/2} = U Λ Uᵀ, Φ = M^{-1/2} U. `None`
/// if K or M is not finite, M not positive, or the eigen-solver does not converge.
pub fn modes(k: &Stiffness, m: &Inertia) -> Option<Modes> {
    let d = m.diagonal();
    if !(d.iter().all(|x| *x > 0.0 && x.is_finite()) && k.iter().all(|x| x.is_finite())) {
        return None;
    }
    let s = d.map(|x| 1.0 / x.sqrt());
    // Symmetrised: the six inputs define a symmetric K; this only removes round-off.
    let a = Matrix3::from_fn(|r, c| 0.5 * (k[(r, c)] + k[(c, r)]) * s[r] * s[c]);
    let eig = SymmetricEigen::try_new(a, f64::EPSILON, 10_000)?;
    let mut order = [0usize, 1, 2];
    order.sort_by(|&i, &j| eig.eigenvalues[i].total_cmp(&eig.eigenvalues[j]));
    let eigenvalues = Vector3::from_fn(|k, _| eig.eigenvalues[order[k]]);
    let shapes = Matrix3::from_fn(|r, c| s[r] * eig.eigenvectors[(r, order[c])]);
    let modes = Modes { eigenvalues, shapes };
    (modes.eigenvalues.iter().chain(modes.shapes.iter()).all(|x| x.is_finite())).then_some(modes)
}

/// The exact response over h of one mode, η̈ + 2αη̇ + λη = f with f held, α = ζ√|λ|:
/// η(h) = a η₀ + b η̇₀ + p f and η̇(h) = −λ b η₀ + d η̇₀ + b f.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Response {
    /// ġ + 2αg: the displacement from a unit initial displacement.
    pub a: f64,
    /// g: the impulse response (displacement from a unit initial velocity), in s.
    pub b: f64,
    /// ġ: the velocity from a unit initial velocity.
    pub d: f64,
    /// ∫₀ʰ g: the displacement from a unit force held, in s².
    pub p: f64,
}

/// [`Response`] of the mode with eigenvalue `lambda` (1/s²) and damping ratio `zeta` over
/// `h` (s), in closed form for every case: underdamped (e^{−αh} cos, sin), critically damped,
/// overdamped and λ < 0 (e^{(±ρ−α)h} with ρ = √(α² − λ)), and by its Taylor series in h
/// when (|λ| + α²) h² < 1, where the closed form would cancel (ω → 0, λ = 0 included).
pub fn response(lambda: f64, zeta: f64, h: f64) -> Response {
    let alpha = zeta * lambda.abs().sqrt();
    // Dimensionless: A = αh, L = λh².
    let (a_h, l) = (alpha * h, lambda * h * h);
    if l.abs() + a_h * a_h < 1.0 {
        return series(a_h, l, h);
    }
    let e = (-a_h).exp();
    let z = a_h * a_h - l;
    // ec = e^{−A} C, es = e^{−A} S / h, with C = cos β / cosh ρ, S/h = sin β/β / sinh ρ/ρ.
    let (ec, es) = if z < 0.0 {
        let beta = (-z).sqrt();
        (e * beta.cos(), e * beta.sin() / beta)
    } else if z == 0.0 {
        (e, e)
    } else {
        let rho = z.sqrt();
        if rho < 1.0 {
            (e * rho.cosh(), e * rho.sinh() / rho)
        } else {
            // e^{−A} cosh ρ and e^{−A} sinh ρ from e^{ρ−A}, e^{−ρ−A}, so that neither
            // factor overflows alone; ρ − A = −L / (ρ + A) without cancellation.
            let ep = (-l / (rho + a_h)).exp();
            let em = (-rho - a_h).exp();
            (0.5 * (ep + em), 0.5 * (ep - em) / rho)
        }
    };
    let a = ec + a_h * es;
    Response { a, b: h * es, d: ec - a_h * es, p: h * h * (1.0 - a) / l }
}

/// [`response`] by the Taylor series of g in h: g⁽ⁿ⁾(0) = c_n with c₀ = 0, c₁ = 1,
/// c_{n+2} = −2α c_{n+1} − λ c_n, scaled as c̃_n = c_n h^{n−1} (so only A = αh and L = λh²
/// enter, both below 1 here).
fn series(a_h: f64, l: f64, h: f64) -> Response {
    let (mut c0, mut c1) = (0.0f64, 1.0f64);
    // Σ c̃_n/n! (g/h), Σ c̃_{n+1}/n! (ġ), Σ c̃_n/(n+1)! (P/h²).
    let (mut g, mut dg, mut p) = (0.0, 0.0, 0.0);
    let mut fact = 1.0; // n!
    for n in 0..80 {
        let (tg, tdg, tp) = (c0 / fact, c1 / fact, c0 / (fact * (n + 1) as f64));
        g += tg;
        dg += tdg;
        p += tp;
        if n > 2 && tg.abs().max(tdg.abs()).max(tp.abs()) <= 1e-18 * dg.abs().max(g.abs()) {
            break;
        }
        (c0, c1) = (c1, -2.0 * a_h * c1 - l * c0);
        fact *= (n + 1) as f64;
    }
    Response { a: dg + 2.0 * a_h * g, b: h * g, d: dg, p: h * h * p }
}

/// Why the model cannot go on.
#[derive(Clone, Debug, PartialEq)]
pub enum VibrationError {
    /// A parameter out of its domain; `name` is the [`Vibration`] field.
    InvalidParameter { name: &'static str, reason: String },
    /// No eigen-decomposition of K (not finite, or the solver did not converge).
    NoModes { k: Stiffness },
    /// The state left the finite numbers (an unstable K integrated for too long).
    NonFinite { t: f64 },
}

impl std::fmt::Display for VibrationError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            VibrationError::InvalidParameter { name, reason } => write!(f, "invalid parameter {name}: {reason}"),
            VibrationError::NoModes { k } => {
                write!(f, "no natural modes of the stiffness K = {:?}", k.as_slice())
            }
            VibrationError::NonFinite { t } => write!(
                f,
                "t = {t} s: the deviation is no longer finite (K was not positive definite long enough for the unstable mode to overflow)"
            ),
        }
    }
}

impl std::error::Error for VibrationError {}

/// What a step found.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Step {
    /// K was positive definite ([`Modes::stable`]).
    pub stable: bool,
    /// The lowest eigenvalue of M⁻¹K (1/s²).
    pub lowest_eigenvalue: f64,
}

/// The platform's vibration: its parameters, its state and the modes of the last K.
#[derive(Clone, Debug, PartialEq)]
pub struct Vibration {
    pub inertia: Inertia,
    /// ζ, the same for every mode.
    pub damping_ratio: f64,
    pub motion: Motion,
    /// The modes of the K and M they were computed for: a cache, a function of those alone.
    cache: Option<(Stiffness, Inertia, Modes)>,
}

impl Vibration {
    /// At rest on the planned path (δq = δq̇ = 0).
    pub fn new(inertia: Inertia, damping_ratio: f64) -> Self {
        Self { inertia, damping_ratio, motion: Motion::default(), cache: None }
    }

    /// m > 0, I_z > 0, ζ ≥ 0, all finite.
    pub fn validate(&self) -> Result<(), VibrationError> {
        let positive = |name, v: f64| {
            if v > 0.0 && v.is_finite() {
                Ok(())
            } else {
                Err(VibrationError::InvalidParameter { name, reason: format!("{v} must be positive") })
            }
        };
        positive("mass", self.inertia.mass)?;
        positive("inertia", self.inertia.inertia)?;
        if !(self.damping_ratio >= 0.0 && self.damping_ratio.is_finite()) {
            return Err(VibrationError::InvalidParameter {
                name: "damping_ratio",
                reason: format!("{} must be zero or positive", self.damping_ratio),
            });
        }
        Ok(())
    }

    /// The modes of `k` with this M (cached while K and M stay).
    pub fn modes(&mut self, k: &Stiffness) -> Result<Modes, VibrationError> {
        if let Some((ck, cm, modes)) = &self.cache {
            if ck == k && *cm == self.inertia {
                return Ok(*modes);
            }
        }
        let modes = modes(k, &self.inertia).ok_or(VibrationError::NoModes { k: *k })?;
        self.cache = Some((*k, self.inertia, modes));
        Ok(modes)
    }

    /// Advances the state from `t` over `h` with K = `k` and w = `w` held, exactly. On an
    /// error the state is left as it was.
    pub fn step(&mut self, t: f64, h: f64, k: &Stiffness, w: &Wrench) -> Result<Step, VibrationError> {
        let modes = self.modes(k)?;
        let next = advance(&self.motion, &self.inertia, &modes, self.damping_ratio, w, h);
        if !next.is_finite() {
            return Err(VibrationError::NonFinite { t: t + h });
        }
        self.motion = next;
        Ok(Step { stable: modes.stable(), lowest_eigenvalue: modes.eigenvalues[0] })
    }
}

/// The exact flow over `h` of M δq̈ + C δq̇ + K δq = w with the modes of K and w held:
/// project onto the modes (η = Φᵀ M δq, f = Φᵀ w), advance each by [`response`], project
/// back (δq = Φ η).
pub fn advance(motion: &Motion, m: &Inertia, modes: &Modes, zeta: f64, w: &Wrench, h: f64) -> Motion {
    let phi = &modes.shapes;
    let md = m.diagonal();
    let eta = phi.tr_mul(&motion.dq.component_mul(&md));
    let rate = phi.tr_mul(&motion.dv.component_mul(&md));
    let f = phi.tr_mul(w);
    let mut eta1 = Vector3::zeros();
    let mut rate1 = Vector3::zeros();
    for k in 0..3 {
        let lambda = modes.eigenvalues[k];
        let r = response(lambda, zeta, h);
        eta1[k] = r.a * eta[k] + r.b * rate[k] + r.p * f[k];
        rate1[k] = -lambda * r.b * eta[k] + r.d * rate[k] + r.b * f[k];
    }
    Motion { dq: phi * eta1, dv: phi * rate1 }
}

/// The outward normal of the workpiece surface W1→W2, as CableCut computes it
/// (`ContactModel::surface_normal`): the tangent (cos φ_w, sin φ_w), φ_w = atan2 of W2 − W1,
/// turned by +90°. The material lies below W1→W2, so n points out of it.
pub fn surface_normal(w1: &Vec2, w2: &Vec2) -> Vec2 {
    let d = w2 - w1;
    let (s, c) = d.y.atan2(d.x).sin_cos();
    Vec2::new(-s, c)
}

/// The tool tip's deviation to first order, δtip = (δx, δy) + δφ perp(r), r = C₂ − P in
/// the base frame (CableCut's `stiffness::deflection` convention).
pub fn tip_deviation(dq: &Coords, r: &Vec2) -> Vec2 {
    Vec2::new(dq.x - dq.z * r.y, dq.y + dq.z * r.x)
}
