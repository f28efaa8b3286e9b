//! Redundancy resolution at the torque level (eqs. 26–33).
//!
//! Every tension vector that balances the wrench, Jᵀτ = w, is τ = τ_p + Nλ with τ_p the
//! minimum-norm particular solution (eq. 27) and N an orthonormal basis of the null space
//! of Jᵀ (eq. 29). Since τ_p ⟂ range(N), ‖τ‖² = ‖τ_p‖² + ‖λ‖², so the least-norm tension
//! vector within [τ_min, τ_max] is τ_p + Nλ* with λ* the least-norm point of the feasible
//! polytope {λ : τ_min ≤ τ_p + Nλ ≤ τ_max} (SPEC-NOTES 7). For r = 1 that polytope is an
//! interval; for r > 1 a dual active-set method (Goldfarb–Idnani with identity Hessian)
//! finds λ* exactly in finitely many steps, or proves the polytope empty.
//!
//! When the polytope is empty, [`Infeasible`] says what to return: [`Infeasible::Balanced`]
//! balances the wrench with the least squared bound violation ([`solve`]);
//! [`Infeasible::Bounded`] keeps every tension within the bounds and leaves the least weighted
//! wrench residual ([`solve_with`]).
//!
//! The upper bound may differ per wire, τ_min ≤ τ_i ≤ τ_max,i: every function is generic over
//! [`Bounds`], with [`TensionLimits`] (one τ_max, the paper's) and [`WireLimits`] (one per
//! wire, e.g. the rope's τ_max intersected with what each motor can give, eq. 3).

use super::math::{Jacobian, PerWire, Wrench};

type V3 = nalgebra::Vector3<f64>;

/// Largest number of wires the solver's fixed-size workspace holds.
pub const MAX_WIRES: usize = 12;
const MAX_DIM: usize = 2 * MAX_WIRES;
const MAX_CONS: usize = 2 * MAX_WIRES;

/// Tension bounds 0 ≤ τ_min ≤ τ_i ≤ τ_max (eq. 26), N: one upper bound for every wire.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TensionLimits {
    pub min: f64,
    pub max: f64,
}

/// Tension bounds τ_min ≤ τ_i ≤ τ_max,i with an upper bound per wire, N: the rope's τ_max
/// intersected with what each motor can give ([`WireLimits::with_upper`]). An upper bound
/// below τ_min makes every problem infeasible.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WireLimits<const N: usize> {
    pub min: f64,
    pub max: PerWire<N>,
}

impl<const N: usize> WireLimits<N> {
    /// `limits` with the upper bound of every wire lowered to `upper` where that is below
    /// τ_max: τ_max,i = min(τ_max, upper_i).
    pub fn with_upper(limits: &TensionLimits, upper: &PerWire<N>) -> Self {
        Self { min: limits.min, max: upper.map(|u| u.min(limits.max)) }
    }

    /// The first wire whose upper bound lies below τ_min (no tension is admissible there).
    pub fn empty_wire(&self) -> Option<usize> {
        self.max.iter().position(|&m| !(m >= self.min))
    }
}

/// The bounds the solve takes: τ_min common to every wire, τ_max,i per wire. Every function
/// of the solve is generic over it; for [`TensionLimits`] each `upper(i)` is the one τ_max, so
/// that path compiles to the scalar code (the same operations, bit for bit), and
/// [`WireLimits`] with equal upper bounds gives the same results as `TensionLimits`.
pub trait Bounds<const N: usize>: Copy + std::fmt::Debug {
    /// τ_min.
    fn lower(&self) -> f64;
    /// τ_max,i of wire `i`.
    fn upper(&self, i: usize) -> f64;
    /// The bounds moved: [τ_min + lo, τ_max,i + hi].
    fn shifted(&self, lo: f64, hi: f64) -> Self;
    /// The upper bounds capped: [τ_min, min(τ_max,i, top)].
    fn capped(&self, top: f64) -> Self;
    /// Every upper bound raised to τ_min where it lies below (an empty range made a point).
    fn nonempty(&self) -> Self;
    /// The largest finite |τ_max,i| (0 if none), for tolerances.
    fn upper_size(&self) -> f64;
    /// Whether every wire has the same upper bound.
    fn common_upper(&self) -> bool;
}

/// |x| if finite, else 0.
fn finite_abs(x: f64) -> f64 {
    if x.is_finite() { x.abs() } else { 0.0 }
}

impl<const N: usize> Bounds<N> for TensionLimits {
    #[inline(always)]
    fn lower(&self) -> f64 {
        self.min
    }
    #[inline(always)]
    fn upper(&self, _: usize) -> f64 {
        self.max
    }
    fn shifted(&self, lo: f64, hi: f64) -> Self {
        Self { min: self.min + lo, max: self.max + hi }
    }
    fn capped(&self, top: f64) -> Self {
        Self { min: self.min, max: top.min(self.max) }
    }
    fn nonempty(&self) -> Self {
        Self { min: self.min, max: self.max.max(self.min) }
    }
    fn upper_size(&self) -> f64 {
        finite_abs(self.max)
    }
    fn common_upper(&self) -> bool {
        true
    }
}

impl<const N: usize> Bounds<N> for WireLimits<N> {
    #[inline(always)]
    fn lower(&self) -> f64 {
        self.min
    }
    #[inline(always)]
    fn upper(&self, i: usize) -> f64 {
        self.max[i]
    }
    fn shifted(&self, lo: f64, hi: f64) -> Self {
        Self { min: self.min + lo, max: self.max.map(|m| m + hi) }
    }
    fn capped(&self, top: f64) -> Self {
        Self { min: self.min, max: self.max.map(|m| top.min(m)) }
    }
    fn nonempty(&self) -> Self {
        Self { min: self.min, max: self.max.map(|m| m.max(self.min)) }
    }
    fn upper_size(&self) -> f64 {
        self.max.iter().fold(0.0, |s, &m| s.max(finite_abs(m)))
    }
    fn common_upper(&self) -> bool {
        self.max.iter().all(|&m| m == self.max[0])
    }
}

/// Why no tension vector could be computed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SolveError {
    /// Jᵀ has rank < 3: the wires cannot balance every wrench at this pose. `condition` is
    /// the inverse Hadamard ratio of J's columns (∞ when exactly singular).
    Singular { condition: f64 },
    /// The active-set iteration exceeded its bound (never seen; reported, not hidden).
    IterationLimit,
}

/// What [`solve_with`] returns when no tension vector within [τ_min, τ_max] balances the
/// wrench (the parameter `tensions.infeasible`; [`Infeasible::code`] is its value). Either way
/// `feasible` is false.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[repr(u8)]
pub enum Infeasible {
    /// 0 (default): tensions within [τ_min, τ_max] that leave the least wrench residual
    /// ‖(ΔF_x, ΔF_y, ΔM_z/ρ)‖₂, of least ‖τ‖ among those; the residual is
    /// [`TensionSolution::unbalanced`].
    #[default]
    Bounded = 0,
    /// 1: tensions that balance the wrench exactly, with the least squared bound violation
    /// (what [`solve`] returns).
    Balanced = 1,
}

impl Infeasible {
    /// The parameter value: 0 for `Bounded`, 1 for `Balanced`.
    pub const fn code(self) -> u8 {
        self as u8
    }

    /// The mode of a parameter value, `None` for anything but 0 and 1.
    pub const fn from_code(code: u8) -> Option<Self> {
        match code {
            0 => Some(Self::Bounded),
            1 => Some(Self::Balanced),
            _ => None,
        }
    }
}

/// Which tension vector [`solve_objective`] picks among all that balance the wrench within
/// [τ_min, τ_max] (the parameter `tensions.objective`; [`Objective::code`] is its value).
/// Every objective reports the same diagnostics (margin, binding wire, interval); where no
/// tensions within the bounds exist, all return what [`Infeasible`] says.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[repr(u8)]
pub enum Objective {
    /// 0 (default): the least 2-norm ‖τ‖ (SPEC-NOTES 7, the paper's reading): [`solve_with`].
    #[default]
    LeastNorm = 0,
    /// 1: the largest margin t = min_i min(τ_i − τ_min, τ_max − τ_i), the LP
    /// max t s.t. τ_min + t ≤ τ ≤ τ_max − t, Jᵀτ = w; among maximizers the least ‖τ‖.
    MaxMargin = 1,
    /// 2: the smallest largest tension, the LP min t s.t. τ ≤ t, τ_min ≤ τ ≤ τ_max, Jᵀτ = w;
    /// among minimizers the least ‖τ‖.
    MinMax = 2,
}

impl Objective {
    /// The parameter value: 0 least-norm, 1 max-margin, 2 min-max.
    pub const fn code(self) -> u8 {
        self as u8
    }

    /// The objective of a parameter value, `None` for anything but 0, 1 and 2.
    pub const fn from_code(code: u8) -> Option<Self> {
        match code {
            0 => Some(Self::LeastNorm),
            1 => Some(Self::MaxMargin),
            2 => Some(Self::MinMax),
            _ => None,
        }
    }
}

/// The resolved tensions at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TensionSolution<const N: usize> {
    /// τ = τ_p + Nλ. Jᵀτ = w holds to round-off when feasible and for
    /// [`Infeasible::Balanced`]; for [`Infeasible::Bounded`] and infeasible,
    /// Jᵀτ = w − `unbalanced` and τ_min ≤ τ_i ≤ τ_max.
    pub tensions: PerWire<N>,
    /// τ_p = J^{T#} w (eq. 27); for [`Infeasible::Bounded`] and infeasible, J^{T#} of the
    /// achieved wrench w − `unbalanced` (so are `lambda` and `interval`).
    pub particular: PerWire<N>,
    /// Some tension vector within [τ_min, τ_max] balances the wrench.
    pub feasible: bool,
    /// λ (first r entries used). For r = 1 the null vector is signed so that Σ n_i ≥ 0.
    pub lambda: [f64; N],
    /// For r = 1, the feasible interval [λ_lo, λ_hi] (λ_lo > λ_hi when infeasible).
    pub interval: Option<(f64, f64)>,
    /// min_i min(τ_i − τ_min, τ_max − τ_i): negative when a bound is violated (N).
    pub margin: f64,
    /// The wire that attains `margin` (0-based).
    pub binding_wire: usize,
    /// Largest bound violation max(0, −margin) (N); 0 when feasible and for
    /// [`Infeasible::Bounded`].
    pub violation: f64,
    /// The wrench the tensions leave unbalanced, w − Jᵀτ (N, N, N·m): the least weighted
    /// residual for [`Infeasible::Bounded`] when infeasible, exactly zero otherwise.
    pub unbalanced: Wrench,
}

/// Σ_{i = k}^{n − 1} f(i).
#[inline(always)]
fn sum_from<const N: usize>(k: usize, f: impl Fn(usize) -> f64) -> f64 {
    let mut s = 0.0;
    for i in k..N {
        s += f(i);
    }
    s
}

/// Householder QR of J (n×3), giving τ_p and the null space of Jᵀ.
#[derive(Clone, Copy, Debug)]
pub struct Decomposition<const N: usize> {
    /// Householder vectors v_k (zero above row k), Q = H_0 H_1 H_2, H_k = I − β_k v vᵀ.
    v: [PerWire<N>; 3],
    /// β_k = 2 / vᵀv, or 0 where v_k = 0 (H_k = I). Kept as a factor, so that applying H_k
    /// has no division on its dependency chain.
    beta: [f64; 3],
    /// Upper triangle of R (J = Q [R; 0]).
    r: [[f64; 3]; 3],
}

impl<const N: usize> Decomposition<N> {
    pub fn new(j: &Jacobian<N>) -> Result<Self, SolveError> {
        let mut a = *j;
        let mut v = [PerWire::<N>::zeros(); 3];
        let mut beta = [0.0; 3];
        let mut r = [[0.0; 3]; 3];
        for k in 0..3 {
            let norm2 = sum_from::<N>(k, |i| a[(i, k)] * a[(i, k)]);
            let norm = norm2.sqrt();
            let alpha = if a[(k, k)] > 0.0 { -norm } else { norm };
            let mut vk = PerWire::<N>::zeros();
            for i in k..N {
                vk[i] = a[(i, k)];
            }
            vk[k] -= alpha;
            // vᵀv = 2‖x‖(‖x‖ + |x_k|) for v = x − αe_k, α = ∓‖x‖: no second sum.
            let vv = 2.0 * norm * (norm + a[(k, k)].abs());
            let b = if vv > 0.0 { 2.0 / vv } else { 0.0 };
            // Column k becomes (…, α, 0, …) by construction; the later columns are reflected.
            r[k][k] = if vv > 0.0 { alpha } else { a[(k, k)] };
            for c in k + 1..3 {
                let f = b * sum_from::<N>(k, |i| vk[i] * a[(i, c)]);
                for i in k..N {
                    a[(i, c)] -= f * vk[i];
                }
                r[k][c] = a[(k, c)];
            }
            v[k] = vk;
            beta[k] = b;
        }
        let volume = (r[0][0] * r[1][1] * r[2][2]).abs();
        // |c_1| |c_2| |c_3| with one square root.
        let mut sq = [0.0; 3];
        for i in 0..N {
            for (c, s) in sq.iter_mut().enumerate() {
                *s += j[(i, c)] * j[(i, c)];
            }
        }
        let cols = match (sq[0] * sq[1] * sq[2]).sqrt() {
            c if c > 0.0 && c.is_finite() => c,
            _ => sq[0].sqrt() * sq[1].sqrt() * sq[2].sqrt(), // (the product under- or overflows)
        };
        if !(volume > SINGULAR_RATIO * cols) {
            return Err(SolveError::Singular { condition: if volume > 0.0 { cols / volume } else { f64::INFINITY } });
        }
        Ok(Self { v, beta, r })
    }

    /// y ← H_k y (H_k touches rows k.. only).
    #[inline(always)]
    fn reflect(&self, k: usize, y: &mut PerWire<N>) {
        let vk = &self.v[k];
        let f = self.beta[k] * sum_from::<N>(k, |i| vk[i] * y[i]);
        for i in k..N {
            y[i] -= f * vk[i];
        }
    }

    /// Q y (applies H_0 H_1 H_2 to y).
    #[inline(always)]
    fn q_mul(&self, mut y: PerWire<N>) -> PerWire<N> {
        for k in (0..3).rev() {
            self.reflect(k, &mut y);
        }
        y
    }

    /// [R⁻ᵀ w; 0], by forward substitution: τ_p before Q.
    #[inline(always)]
    fn r_inv_t(&self, w: &Wrench) -> PerWire<N> {
        let r = &self.r;
        let y0 = w[0] / r[0][0];
        let y1 = (w[1] - r[0][1] * y0) / r[1][1];
        let y2 = (w[2] - r[0][2] * y0 - r[1][2] * y1) / r[2][2];
        let mut y = PerWire::<N>::zeros();
        y[0] = y0;
        y[1] = y1;
        y[2] = y2;
        y
    }

    /// For n = 4 the null vector signed so that Σ n_i ≥ 0.
    #[inline(always)]
    fn oriented(n: PerWire<N>) -> PerWire<N> {
        if N == 4 && n.sum() < 0.0 { -n } else { n }
    }

    /// τ_p = J (JᵀJ)⁻¹ w = Q [R⁻ᵀ w; 0] (eq. 27).
    pub fn particular(&self, w: &Wrench) -> PerWire<N> {
        self.q_mul(self.r_inv_t(w))
    }

    /// Column `k` (0 ≤ k < r) of the orthonormal null-space basis N of Jᵀ (eq. 29).
    pub fn null_vector(&self, k: usize) -> PerWire<N> {
        let mut e = PerWire::<N>::zeros();
        e[3 + k] = 1.0;
        Self::oriented(self.q_mul(e))
    }

    /// τ_p ([`particular`](Self::particular)) and N ([`null_space`](Self::null_space))
    /// together, the same values: the r + 1 products with Q, reflection by reflection,
    /// overlap.
    #[inline(always)]
    pub fn particular_and_null_space(&self, w: &Wrench) -> (PerWire<N>, [PerWire<N>; N]) {
        let mut y = self.r_inv_t(w);
        let mut basis = self.null_start();
        for h in [2, 1, 0] {
            self.reflect(h, &mut y);
            if h < 2 {
                for b in basis.iter_mut().take(N - 3) {
                    self.reflect(h, b);
                }
            }
        }
        basis[0] = Self::oriented(basis[0]);
        (y, basis)
    }

    /// H_2 e_{3+k} = e_{3+k} − β_2 v_2,{3+k} v_2 for k < r: the first reflection of N's
    /// columns, which needs no product.
    #[inline(always)]
    fn null_start(&self) -> [PerWire<N>; N] {
        let mut basis = [PerWire::<N>::zeros(); N];
        let (v2, b2) = (&self.v[2], self.beta[2]);
        for (k, y) in basis.iter_mut().enumerate().take(N - 3) {
            let f = b2 * v2[3 + k];
            for i in 2..N {
                y[i] = -f * v2[i];
            }
            y[3 + k] += 1.0;
        }
        basis
    }

    /// All r = n − 3 columns of N (the first r entries; the rest zero), as [`null_vector`]
    /// gives them. Q e_{3+k} is formed reflection by reflection for all k together, so that
    /// the r products overlap, and H_2 e_{3+k} = e_{3+k} − β_2 v_2,{3+k} v_2 needs no product.
    ///
    /// [`null_vector`]: Self::null_vector
    #[inline(always)]
    pub fn null_space(&self) -> [PerWire<N>; N] {
        let mut basis = self.null_start();
        for h in [1, 0] {
            for y in basis.iter_mut().take(N - 3) {
                self.reflect(h, y);
            }
        }
        basis[0] = Self::oriented(basis[0]);
        basis
    }
}

/// Hadamard ratio |det(JᵀJ)|^½ / (|c_1| |c_2| |c_3|) of J's columns below which Jᵀ counts as
/// rank-deficient. It is 1 for orthogonal columns and does not depend on their scale.
pub const SINGULAR_RATIO: f64 = 1e-10;

/// Resolves the redundancy for the wrench `w` the wires must exert (eq. 24). When no tension
/// vector within the bounds balances `w`, the balanced tensions with the least squared bound
/// violation ([`Infeasible::Balanced`]); [`solve_with`] offers the other choice.
pub fn solve<const N: usize, L: Bounds<N>>(
    j: &Jacobian<N>,
    w: &Wrench,
    limits: &L,
) -> Result<TensionSolution<N>, SolveError> {
    solve_as::<N, true, _>(j, w, limits)
}

/// The solve for n wires: the closed form for n = 4, the QR path otherwise; `BALANCE` adds
/// the least-violation fallback where the problem is infeasible.
#[inline(always)]
fn solve_as<const N: usize, const BALANCE: bool, L: Bounds<N>>(
    j: &Jacobian<N>,
    w: &Wrench,
    limits: &L,
) -> Result<TensionSolution<N>, SolveError> {
    if N == 4 {
        let (tau_p, n) = cofactor_r1(j, w)?;
        return finish::<N, BALANCE, _>(tau_p, &[n], limits);
    }
    qr_as::<N, BALANCE, _>(j, w, limits)
}

/// The general path (Householder QR of J) with or without the fallback.
#[inline(always)]
fn qr_as<const N: usize, const BALANCE: bool, L: Bounds<N>>(
    j: &Jacobian<N>,
    w: &Wrench,
    limits: &L,
) -> Result<TensionSolution<N>, SolveError> {
    let dec = Decomposition::new(j)?;
    let (tau_p, basis) = dec.particular_and_null_space(w);
    let r = N - 3;
    finish::<N, BALANCE, _>(tau_p, &basis[..r], limits)
}

/// [`solve`] with the choice of what to return when the problem is infeasible. `rho` (m) is
/// the length that weighs the moment against the forces in the residual of
/// [`Infeasible::Bounded`], ‖(ΔF_x, ΔF_y, ΔM_z/ρ)‖₂: the mean attachment radius of the
/// machine ([`mean_radius`] of `Machine::attach_radius`). A `rho` that is not positive and
/// finite counts as 1 m. Feasible problems give the same result as [`solve`], bit for bit
/// (`solve` runs first, unchanged; the bounded solve is a cold, out-of-line function).
pub fn solve_with<const N: usize, L: Bounds<N>>(
    j: &Jacobian<N>,
    w: &Wrench,
    limits: &L,
    infeasible: Infeasible,
    rho: f64,
) -> Result<TensionSolution<N>, SolveError> {
    if infeasible == Infeasible::Balanced {
        return solve(j, w, limits);
    }
    let s = solve_strict(j, w, limits)?;
    if s.feasible {
        return Ok(s);
    }
    bounded(j, w, limits, rho)
}

/// [`solve_with`] for the objective `objective`. [`Objective::LeastNorm`] is [`solve_with`]
/// itself (bit for bit). The others first make the least-norm solve, which decides
/// feasibility (and, where infeasible, is the answer: `infeasible` applies unchanged), then
/// move λ to the objective's optimum over the same polytope
/// P = {λ : τ_min ≤ τ_p + Nλ ≤ τ_max} ([`optimize`]). Where max-margin is unbounded
/// (τ_max = ∞), the least-norm tensions are returned.
pub fn solve_objective<const N: usize, L: Bounds<N>>(
    j: &Jacobian<N>,
    w: &Wrench,
    limits: &L,
    objective: Objective,
    infeasible: Infeasible,
    rho: f64,
) -> Result<TensionSolution<N>, SolveError> {
    // Least-norm returns solve_with's result as it is: re-wrapping it (`Ok(s)`) copied the
    // whole solution twice per step (+96 Ir on the model step).
    if objective == Objective::LeastNorm {
        return solve_with(j, w, limits, infeasible, rho);
    }
    let s = solve_with(j, w, limits, infeasible, rho)?;
    if !s.feasible {
        return Ok(s);
    }
    optimize(j, w, limits, objective, s)
}

/// Relative width δ/T of the optimal face taken for the least-norm tie-break for r > 1
/// (T = max(|τ_min|, finite |τ_max|, 1)): the optimum's value is met to within δ.
pub const FACE_TOLERANCE: f64 = 1e-11;

/// The objective's optimum from the feasible least-norm solution `ln`.
///
/// - r = 1 (four wires), exact without iteration: along τ = τ_p + nλ the margin
///   m(λ) = min_i min(τ_i − τ_min, τ_max − τ_i) is concave and the largest tension
///   M(λ) = max_i τ_i convex, both piecewise linear, so their optimum over [λ_lo, λ_hi] is
///   an end of it or a crossing of a rising and a falling line; every candidate is
///   evaluated and the best kept. The optimal set is the interval of the bounds moved to
///   the optimum (t* for max-margin: [τ_min + t*, τ_max − t*]; min-max: [τ_min, t*]), and λ is
///   0 clamped into it (least ‖τ‖; the interval is a point unless some n_i = 0), or the best
///   candidate when round-off empties it.
/// - r > 1: the LP in (t, μ), λ = λ_ln + μ, by the Bland's-rule simplex of
///   [`super::capacity`], started at the least-norm point (every row holds at μ = 0, no
///   phase 1). For min-max the rows τ_i ≤ τ_max,i are implied where τ_max,i ≥ max_i τ_ln,i
///   (t* ≤ max_i τ_ln,i) and dropped (all of them for a common bound), and
///   t = max_i τ_ln,i − v, v ≥ 0 maximized. The tie-break is the least-norm
///   point (the active-set LDP) of the optimal face widened by δ = [`FACE_TOLERANCE`]·T,
///   or the simplex's vertex if round-off empties that.
#[cold]
#[inline(never)]
fn optimize<const N: usize, L: Bounds<N>>(
    j: &Jacobian<N>,
    w: &Wrench,
    limits: &L,
    objective: Objective,
    ln: TensionSolution<N>,
) -> Result<TensionSolution<N>, SolveError> {
    let tau_p = ln.particular;
    let r = N - 3;
    let mut basis = [PerWire::<N>::zeros(); N];
    if N == 4 {
        basis[0] = cofactor_r1(j, w)?.1;
    } else {
        basis = Decomposition::new(j)?.null_space();
    }
    let basis = &basis[..r];
    let mut lambda = ln.lambda;
    if r == 1 {
        let Some(l) = optimum_r1(&tau_p, &basis[0], limits, objective, ln.interval.unwrap_or((0.0, 0.0))) else {
            return Ok(ln);
        };
        lambda[0] = l;
    } else {
        let Some(face) = optimum_lp(&ln.tensions, basis, limits, objective)? else {
            return Ok(ln);
        };
        let (vertex, target) = face;
        let ldp = Ldp::tensions(basis, &tau_p, &target);
        match ldp.solve() {
            Ok(Some(x)) => lambda[..r].copy_from_slice(&x[..r]),
            _ => {
                for k in 0..r {
                    lambda[k] += vertex[k];
                }
            }
        }
    }
    let mut tensions = tau_p;
    for (k, b) in basis.iter().enumerate() {
        tensions += b * lambda[k];
    }
    let (margin, binding_wire) = margin(&tensions, limits);
    Ok(TensionSolution { tensions, lambda, margin, binding_wire, ..ln })
}

/// r = 1: λ at the objective's optimum over [λ_lo, λ_hi] = `interval` (see [`optimize`]);
/// `None` where max-margin is unbounded.
fn optimum_r1<const N: usize, L: Bounds<N>>(
    tau_p: &PerWire<N>,
    n: &PerWire<N>,
    limits: &L,
    objective: Objective,
    interval: (f64, f64),
) -> Option<f64> {
    // Lines c + sλ: max-margin the 2n distances to the bounds (finite ones), min-max the n tensions.
    let mut lines = [(0.0, 0.0); 2 * MAX_WIRES];
    let mut m = 0;
    for i in 0..N {
        lines[m] = (tau_p[i] - limits.lower(), n[i]);
        m += 1;
        if objective == Objective::MaxMargin && limits.upper(i).is_finite() {
            lines[m] = (limits.upper(i) - tau_p[i], -n[i]);
            m += 1;
        }
    }
    if objective == Objective::MinMax {
        for l in lines[..m].iter_mut() {
            l.0 += limits.lower(); // τ_i itself
        }
    }
    let lines = &lines[..m];
    // The objective to maximize: m(λ), or −M(λ).
    let value = |l: f64| match objective {
        Objective::MinMax => -lines.iter().fold(f64::NEG_INFINITY, |a, &(c, s)| a.max(c + s * l)),
        _ => lines.iter().fold(f64::INFINITY, |a, &(c, s)| a.min(c + s * l)),
    };
    let (lo, hi) = interval;
    let mut best = (f64::NEG_INFINITY, 0.0);
    let mut consider = |l: f64| {
        if l.is_finite() {
            let l = l.max(lo).min(hi);
            let v = value(l);
            if v > best.0 {
                best = (v, l);
            }
        }
    };
    consider(lo);
    consider(hi);
    for (a, &(c1, s1)) in lines.iter().enumerate() {
        for &(c2, s2) in &lines[a + 1..] {
            if (s1 > 0.0 && s2 < 0.0) || (s1 < 0.0 && s2 > 0.0) {
                consider((c2 - c1) / (s1 - s2));
            }
        }
    }
    if objective == Objective::MaxMargin && !lines.iter().any(|l| l.1 < 0.0) {
        return None; // m rises without end (τ_max = ∞)
    }
    if best.0 == f64::NEG_INFINITY {
        return Some(0f64.max(lo).min(hi));
    }
    let (t, at) = best;
    let face = match objective {
        Objective::MinMax => limits.capped(-t),
        _ => limits.shifted(t, -t),
    };
    let (a, b) = interval_r1(tau_p, n, &face);
    Some(if a <= b { 0f64.max(a).min(b) } else { at })
}

/// r > 1: the simplex LP of [`optimize`] from the least-norm tensions `tau_ln`. Returns the
/// optimal vertex's μ (λ = λ_ln + μ) and the bounds of the optimal face widened by δ, or
/// `None` where max-margin is unbounded, or where min-max with per-wire bounds needs more
/// rows than the LP holds (2n plus one per wire whose τ_max,i lies below the least-norm
/// solution's largest tension, over [`capacity::MAX_ROWS`](super::capacity::MAX_ROWS) = 24:
/// never for n ≤ 8).
#[allow(clippy::type_complexity)]
fn optimum_lp<const N: usize, L: Bounds<N>>(
    tau_ln: &PerWire<N>,
    basis: &[PerWire<N>],
    limits: &L,
    objective: Objective,
) -> Result<Option<([f64; MAX_WIRES], L)>, SolveError> {
    let r = basis.len();
    let finite = |x: f64| if x.is_finite() { x.abs() } else { 0.0 };
    let scale = finite(limits.lower()).max(limits.upper_size()).max(1.0);
    let top = tau_ln.max();
    // Min-max: τ_i ≤ τ_max,i is implied by τ_i ≤ top − v (v ≥ 0) where τ_max,i ≥ top, and for
    // a common bound (top ≤ τ_max); a wire whose own bound lies below `top` keeps its row.
    let capped = |i: usize| objective == Objective::MinMax && !limits.common_upper() && limits.upper(i) < top;
    let rows = 2 * N + (0..N).filter(|&i| capped(i)).count();
    if rows > super::capacity::MAX_ROWS {
        return Ok(None); // (only for n > 8 wires with many bounds below `top`)
    }
    let mut lp = super::capacity::Lp::new(r, rows);
    // (Every row holds at x = 0, so phase 1 only retires its variable.)
    for i in 0..N {
        let c: [f64; MAX_WIRES] = std::array::from_fn(|k| if k < r { basis[k][i] } else { 0.0 });
        let neg: [f64; MAX_WIRES] = std::array::from_fn(|k| -c[k]);
        // Round-off may leave the least-norm point a hair outside: the rows hold at μ = 0.
        let lower = ((tau_ln[i] - limits.lower()) / scale).max(0.0);
        match objective {
            Objective::MinMax => {
                // τ_i ≤ top − v  ⇔  (Nμ)_i + v ≤ top − τ_ln,i;  τ_i ≥ τ_min.
                lp.row(1.0, &c[..r], ((top - tau_ln[i]) / scale).max(0.0));
                lp.row(0.0, &neg[..r], lower);
                if capped(i) {
                    lp.row(0.0, &c[..r], ((limits.upper(i) - tau_ln[i]) / scale).max(0.0));
                }
            }
            _ => {
                // τ_i ≤ τ_max − t  and  τ_i ≥ τ_min + t.
                lp.row(1.0, &c[..r], ((limits.upper(i) - tau_ln[i]) / scale).max(0.0));
                lp.row(1.0, &neg[..r], lower);
            }
        }
    }
    if !lp.phase1()? {
        return Ok(None); // (the least-norm point is feasible: never)
    }
    let Some(x0) = lp.maximize(1.0)? else {
        return Ok(None);
    };
    let mu: [f64; MAX_WIRES] = std::array::from_fn(|k| if k < r { lp.mu(k) * scale } else { 0.0 });
    let delta = FACE_TOLERANCE * scale;
    let t = x0 * scale;
    let face = match objective {
        Objective::MinMax => limits.capped(top - t + delta),
        _ => limits.shifted(t - delta, -t + delta),
    };
    Ok(Some((mu, face)))
}

/// [`solve`] without the least-violation fallback (λ = 0 when infeasible): the same
/// operations on feasible problems, so the same result bit for bit.
fn solve_strict<const N: usize, L: Bounds<N>>(
    j: &Jacobian<N>,
    w: &Wrench,
    limits: &L,
) -> Result<TensionSolution<N>, SolveError> {
    solve_as::<N, false, _>(j, w, limits)
}

/// The mean attachment radius ρ that [`solve_with`] expects, from `Machine::attach_radius`.
pub fn mean_radius<const N: usize>(attach_radius: &PerWire<N>) -> f64 {
    attach_radius.sum() / N as f64
}

/// The general path (Householder QR of J), for any n ≥ 4; [`solve`] uses it for n > 4.
pub fn solve_qr<const N: usize, L: Bounds<N>>(
    j: &Jacobian<N>,
    w: &Wrench,
    limits: &L,
) -> Result<TensionSolution<N>, SolveError> {
    qr_as::<N, true, _>(j, w, limits)
}

/// For n = 4 (r = 1): the null vector of Jᵀ by cofactors, n_i = (−1)^i det(J without row i)
/// (so |n|² = det(JᵀJ) by Cauchy–Binet), and τ_p from the best-conditioned 3×3 subsystem
/// solved by Cramer's rule, projected onto range(J) (eq. 27).
#[inline(always)]
fn cofactor_r1<const N: usize>(j: &Jacobian<N>, w: &Wrench) -> Result<(PerWire<N>, PerWire<N>), SolveError> {
    let row = |i: usize| nalgebra::Vector3::new(j[(i, 0)], j[(i, 1)], j[(i, 2)]);
    let r = [row(0), row(1), row(2), row(3)];
    let det = |a: &Wrench, b: &Wrench, c: &Wrench| a.dot(&b.cross(c));
    let d = [det(&r[1], &r[2], &r[3]), det(&r[0], &r[2], &r[3]), det(&r[0], &r[1], &r[3]), det(&r[0], &r[1], &r[2])];
    let mut n = PerWire::<N>::zeros();
    for i in 0..4 {
        n[i] = if i % 2 == 0 { d[i] } else { -d[i] };
    }
    let volume = n.norm();
    let cols = j.column(0).norm() * j.column(1).norm() * j.column(2).norm();
    if !(volume > SINGULAR_RATIO * cols) {
        return Err(SolveError::Singular { condition: if volume > 0.0 { cols / volume } else { f64::INFINITY } });
    }
    // Subsystem without wire k, the one with the largest minor.
    let k = (0..4).fold(0, |b, i| if d[i].abs() > d[b].abs() { i } else { b });
    let idx: [usize; 3] = match k {
        0 => [1, 2, 3],
        1 => [0, 2, 3],
        2 => [0, 1, 3],
        _ => [0, 1, 2],
    };
    let [a, b, c] = idx.map(|i| r[i]);
    let mut tau = PerWire::<N>::zeros();
    tau[idx[0]] = det(w, &b, &c) / d[k];
    tau[idx[1]] = det(&a, w, &c) / d[k];
    tau[idx[2]] = det(&a, &b, w) / d[k];
    let unit = n / volume;
    let unit = if unit.sum() < 0.0 { -unit } else { unit };
    let tau_p = tau - unit * unit.dot(&tau);
    Ok((tau_p, unit))
}

/// λ*, the tensions and their diagnostics for τ = τ_p + Nλ; when infeasible and `BALANCE`,
/// the least-violation λ ([`closest`]), else λ = 0.
fn finish<const N: usize, const BALANCE: bool, L: Bounds<N>>(
    tau_p: PerWire<N>,
    basis: &[PerWire<N>],
    limits: &L,
) -> Result<TensionSolution<N>, SolveError> {
    // r = n − 3 always: a constant, so that every loop over λ has a known length.
    let r = N - 3;
    debug_assert_eq!(basis.len(), r);
    let basis = &basis[..r];
    let mut lambda = [0.0; N];
    let mut interval = None;
    let feasible;
    if r == 1 {
        let (lo, hi) = interval_r1(&tau_p, &basis[0], limits);
        interval = Some((lo, hi));
        feasible = lo <= hi;
        if feasible {
            lambda[0] = 0f64.max(lo).min(hi);
        }
    } else {
        let ldp = Ldp::tensions(basis, &tau_p, limits);
        match ldp.solve()? {
            Some(x) => {
                feasible = true;
                lambda[..r].copy_from_slice(&x[..r]);
            }
            None => feasible = false,
        }
    }
    if !feasible && BALANCE {
        closest(&tau_p, basis, limits, &mut lambda)?;
    }
    let mut tensions = tau_p;
    for (k, b) in basis.iter().enumerate() {
        tensions += b * lambda[k];
    }
    let (margin, binding_wire) = margin(&tensions, limits);
    Ok(TensionSolution {
        tensions,
        particular: tau_p,
        feasible,
        lambda,
        interval,
        margin,
        binding_wire,
        violation: if feasible { 0.0 } else { (-margin).max(0.0) },
        unbalanced: Wrench::zeros(),
    })
}

/// The feasible interval of λ for r = 1: τ_min ≤ τ_p,i + n_i λ ≤ τ_max for all i
/// (the eight inequalities of Section 3 when n = 4).
#[inline(always)]
pub fn interval_r1<const N: usize, L: Bounds<N>>(tau_p: &PerWire<N>, n: &PerWire<N>, limits: &L) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
    for i in 0..N {
        let (a, b) = (limits.lower() - tau_p[i], limits.upper(i) - tau_p[i]);
        if n[i] > 0.0 {
            lo = lo.max(a / n[i]);
            hi = hi.min(b / n[i]);
        } else if n[i] < 0.0 {
            lo = lo.max(b / n[i]);
            hi = hi.min(a / n[i]);
        } else if a > 0.0 || b < 0.0 {
            return (f64::INFINITY, f64::NEG_INFINITY);
        }
    }
    (lo, hi)
}

/// Smallest distance of any tension to its bounds, and the wire that has it.
pub fn margin<const N: usize, L: Bounds<N>>(tau: &PerWire<N>, limits: &L) -> (f64, usize) {
    let mut best = (f64::INFINITY, 0);
    for i in 0..N {
        let m = (tau[i] - limits.lower()).min(limits.upper(i) - tau[i]);
        if m < best.0 {
            best = (m, i);
        }
    }
    best
}

/// With no feasible λ: the balanced tensions with the least squared bound violation. For
/// r = 1 exactly, ties broken toward least |λ| ([`closest_r1`]); for r > 1 ties are broken
/// toward least norm with weight `CLOSEST_NORM_WEIGHT` relative to the violation.
#[cold]
#[inline(never)]
fn closest<const N: usize, L: Bounds<N>>(
    tau_p: &PerWire<N>,
    basis: &[PerWire<N>],
    limits: &L,
    lambda: &mut [f64; N],
) -> Result<(), SolveError> {
    let r = basis.len();
    if r == 1 {
        lambda[0] = closest_r1(tau_p, &basis[0], limits);
        return Ok(());
    }
    // Work in units of `scale` so that ε has the same meaning for every problem size.
    // Only finite bounds set the scale: τ_max = ∞ (no upper bound) must not swamp it.
    let finite_or_zero = |x: f64| if x.is_finite() { x.abs() } else { 0.0 };
    let scale = tau_p.amax().max(limits.upper_size()).max(finite_or_zero(limits.lower())).max(1.0);
    let sq = CLOSEST_NORM_WEIGHT.sqrt();
    let mut ldp = Ldp::<MAX_DIM, MAX_CONS>::new(r + N);
    // Variables y = (μ, s) with λ = μ·scale/√ε: ½‖y‖² = ½(ε‖λ/scale‖² + ‖s‖²), s_i ≥ violation_i.
    for k in 0..N {
        let mut row = [0.0; MAX_DIM];
        for (c, b) in basis.iter().enumerate() {
            row[c] = b[k] / sq;
        }
        row[r + k] = 1.0;
        ldp.push(|i| row[i], (limits.lower() - tau_p[k]) / scale);
        for v in row.iter_mut().take(r) {
            *v = -*v;
        }
        ldp.push(|i| row[i], (tau_p[k] - limits.upper(k)) / scale);
    }
    let y = ldp.solve()?.ok_or(SolveError::IterationLimit)?;
    for c in 0..r {
        lambda[c] = y[c] * scale / sq;
    }
    Ok(())
}

/// The minimizers of the squared violation V(λ) = Σ (τ_min − τ_i)₊² + (τ_i − τ_max)₊² along
/// τ = τ_p + nλ (r = 1) form an interval [L, R]; the one nearest 0. V is convex and piecewise
/// quadratic, so V′ is piecewise linear and non-decreasing with kinks where a tension meets a
/// bound: the ends are found exactly on the segments where V′ changes sign. No iteration.
pub fn closest_r1<const N: usize, L: Bounds<N>>(tau_p: &PerWire<N>, n: &PerWire<N>, limits: &L) -> f64 {
    // V′(λ)/2.
    let slope = |l: f64| {
        let mut g = 0.0;
        for i in 0..N {
            let t = tau_p[i] + n[i] * l;
            g += n[i] * ((t - limits.upper(i)).max(0.0) - (limits.lower() - t).max(0.0));
        }
        g
    };
    let mut kinks = [0.0; 2 * MAX_WIRES];
    let mut m = 0;
    for i in 0..N {
        if n[i] != 0.0 {
            for bound in [limits.lower(), limits.upper(i)] {
                let k = (bound - tau_p[i]) / n[i];
                if k.is_finite() {
                    kinks[m] = k;
                    m += 1;
                }
            }
        }
    }
    if m == 0 {
        return 0.0; // n = 0 is no null vector; every λ would be equal
    }
    let kinks = &mut kinks[..m];
    kinks.sort_unstable_by(f64::total_cmp);
    let g: [f64; 2 * MAX_WIRES] = std::array::from_fn(|k| if k < m { slope(kinks[k]) } else { 0.0 });
    // V′ is linear beyond the outer kinks; its slope there from a second point.
    let (first, last) = (kinks[0], kinks[m - 1]);
    let (d0, d1) = (first.abs().max(1.0), last.abs().max(1.0));
    let s_left = (g[0] - slope(first - d0)) / d0;
    let s_right = (slope(last + d1) - g[m - 1]) / d1;
    // The zero of V′ between kinks a and a + 1, where it is linear and changes sign.
    let between = |a: usize| kinks[a] - g[a] * (kinks[a + 1] - kinks[a]) / (g[a + 1] - g[a]);
    // L = inf{λ : V′(λ) ≥ 0}.
    let lo = match (0..m).find(|&k| g[k] >= 0.0) {
        Some(0) if s_left > 0.0 => first - g[0] / s_left,
        Some(0) => f64::NEG_INFINITY, // V′ = 0 all the way left (V′ ≥ 0 there cannot grow)
        Some(k) => between(k - 1),
        None => last - g[m - 1] / s_right, // s_right > 0: V is bounded below
    };
    // R = sup{λ : V′(λ) ≤ 0}.
    let hi = match (0..m).find(|&k| g[k] > 0.0) {
        Some(0) => first - g[0] / s_left, // s_left > 0: V is bounded below
        Some(k) if g[k - 1] == 0.0 => kinks[k - 1],
        Some(k) => between(k - 1),
        None if s_right > 0.0 => last - g[m - 1] / s_right,
        None => f64::INFINITY,
    };
    0f64.max(lo).min(hi.max(lo))
}

/// [`Infeasible::Bounded`]: the tensions within [τ_min, τ_max] that leave the least weighted
/// residual ‖W(w − Jᵀτ)‖₂, W = diag(1, 1, 1/ρ), and the least ‖τ‖ among those.
///
/// With A = W Jᵀ the achieved weighted wrench Aτ ranges over the zonotope
/// Z = {Aτ : τ_min ≤ τ ≤ τ_max}, and ‖Aτ − Ww‖ is strictly convex in Aτ, so every minimizer
/// achieves the same wrench w* = W⁻¹ y*, y* the point of Z nearest Ww. The least-norm
/// minimizer is then the least-norm tension vector within the bounds that balances w*, which
/// the feasible solve finds exactly (w* is feasible by construction). Two exact finite
/// methods give y*:
/// - n = 4, no iteration ([`nearest_enumerated`]): a vertex of the set of minimizing τ has its
///   free wires' columns of A independent (≤ 3 of them) and the others at a bound, and there
///   its free tensions solve an unconstrained least-squares problem; the candidates (80 for
///   n = 4) are every such choice whose free tensions land within the bounds, and y* is the
///   best of them. The least-norm tensions for w* then come from the r = 1 interval.
/// - n > 4 ([`bvls`]): bounded-variable least squares, an active set on the n bounds of the
///   3-row problem (finite, iteration-bounded), gives a minimizer τ̂ and y* = Aτ̂. When τ̂ is
///   the only minimizer ([`unique`]: the wires that could move, free or at a bound with zero
///   gradient, are ≤ 3 with independent columns, the generic case) it is the answer. Else the
///   least-norm feasible solve for w*. Should BVLS exceed its iteration bound (never seen),
///   the enumeration above, exact for any n (Σ_{k≤3} C(n, k) 2^{n−k} candidates), gives y*.
///
/// w* lies on the boundary of Z, so the set of tensions balancing it touches the bounds (or
/// is a single point), and round-off can empty it or distort its least-norm point. The
/// feasible solve for w* is therefore made with the bounds widened by δ = 1e-12 (else 1e-10, 1e-9)
/// of the tension scale max(|τ_min|, |τ_max|, ‖w*‖∞); failing that too (never seen), τ̂
/// itself (least residual, not least norm), or for n = 4 the least-violation λ of the r = 1
/// interval for the exact bounds.
///
/// As a last step every tension is clamped into [τ_min, τ_max] (moving it by at most δ, or by
/// round-off; checked in debug builds); a wire whose column has a clear component along the
/// residual (cosine > 1e-6) is put on the bound it is pulled to, where every minimizer has it;
/// and `unbalanced` is computed from the tensions returned, so that it is exactly what they
/// leave unbalanced. Where some τ_max,i < τ_min (per-wire bounds only), that wire's range is
/// taken as the point τ_min ([`Bounds::nonempty`]) and `margin` is against the bounds given.
#[cold]
#[inline(never)]
fn bounded<const N: usize, L: Bounds<N>>(
    j: &Jacobian<N>,
    w: &Wrench,
    given: &L,
    rho: f64,
) -> Result<TensionSolution<N>, SolveError> {
    // A wire whose upper bound lies below τ_min (a motor that cannot hold even τ_min) admits no
    // tension: it is held at τ_min, the least it may carry, and the margin below is taken
    // against the bounds given (negative there).
    let limits = &given.nonempty();
    let rho = if rho > 0.0 && rho.is_finite() { rho } else { 1.0 };
    let a: [V3; N] = std::array::from_fn(|i| V3::new(j[(i, 0)], j[(i, 1)], j[(i, 2)] / rho));
    let b = V3::new(w[0], w[1], w[2] / rho);
    let (y, witness) = match (N > 4).then(|| bvls(&a, &b, limits)).flatten() {
        Some(tau) => (a.iter().zip(tau.iter()).fold(V3::zeros(), |s, (ai, t)| s + ai * *t), Some(tau)),
        None => (nearest_enumerated(&a, &b, limits), None),
    };
    let target = Wrench::new(y[0], y[1], y[2] * rho);
    let direct = witness.filter(|tau| unique(&a, &b, tau, limits));
    // w* lies on the boundary of Z, where the least-norm tensions that balance it depend on
    // round-off: the set touches the bounds (or is a single point), and a tension meant to
    // sit on a bound lands 1e-16 relative outside, emptying the set or, with a null vector
    // component of round-off size, pinning λ far from its value. So the set is taken with
    // the bounds widened by δ (the clamp below takes the tensions back inside, moving Jᵀτ by
    // ≤ ‖J‖δ).
    let finite = |x: f64| if x.is_finite() { x.abs() } else { 0.0 };
    let size = finite(limits.lower()).max(limits.upper_size()).max(target.amax()).max(1.0);
    // Whether the tensions below balance w* within the (widened) bounds; only then is the
    // clamp a move of round-off size.
    let mut within = direct.is_some();
    let mut s = match direct {
        Some(tau) => with_tensions(j, &target, tau)?,
        None => {
            let mut s = None;
            for delta in [1e-12, 1e-10, 1e-9] {
                let wide = limits.shifted(-delta * size, delta * size);
                let retry = solve(j, &target, &wide)?;
                if retry.feasible {
                    s = Some(retry);
                    within = true;
                    break;
                }
            }
            match s {
                Some(s) => s,
                None => solve(j, &target, limits)?,
            }
        }
    };
    if let (false, None, Some(tau)) = (s.feasible, direct, witness) {
        s = with_tensions(j, &target, tau)?;
        within = true;
    }
    let before = s.tensions;
    for (i, t) in s.tensions.iter_mut().enumerate() {
        *t = t.max(limits.lower()).min(limits.upper(i));
    }
    // The clamp moves a tension by at most the widening δ ≤ 1e-9·size, or by round-off, where
    // the tensions balanced w* within the widened bounds. (Where even the widest solve found
    // none, at poses so ill-conditioned that w* on the boundary of Z is lost to round-off,
    // the clamp takes the least-violation tensions into the bounds: the residual reported
    // is then that of the tensions returned, which is what `unbalanced` says.)
    debug_assert!(
        !within
            || (0..N)
                .all(|i| (s.tensions[i] - before[i]).abs() <= 1e-9 * size * (1.0 + 1e-6) + 1e-12 * before[i].abs()),
        "clamping moved the tensions: {before:?} -> {:?}",
        s.tensions
    );
    // Every minimizer has τ_i on the bound that the residual pulls toward wherever
    // a_iᵀ(b − y*) ≠ 0 (KKT); the widened solve can leave such a wire δ·(conditioning) off
    // it. Where the sign is clear, put it there (a move that lowers the residual).
    let u = b - y;
    if u.norm() > 1e-6 * (b.norm() + y.norm()) {
        for (i, ai) in a.iter().enumerate() {
            let c = ai.dot(&u) / (ai.norm() * u.norm());
            if c > 1e-6 && limits.upper(i).is_finite() {
                s.tensions[i] = limits.upper(i);
            } else if c < -1e-6 {
                s.tensions[i] = limits.lower();
            }
        }
    }
    let (margin, binding_wire) = margin(&s.tensions, given);
    s.feasible = false;
    s.margin = margin;
    s.binding_wire = binding_wire;
    s.violation = 0.0;
    s.unbalanced = w - j.transpose() * s.tensions;
    Ok(s)
}

/// Is `tau` (a minimizer of ‖Aτ − b‖ within the bounds) the only one? With r = b − Aτ, any
/// other minimizer achieves the same Aτ and can differ only on the wires that are free or
/// at a bound with a_iᵀr = 0; if those are ≤ 3 with independent columns, it cannot differ.
fn unique<const N: usize, L: Bounds<N>>(a: &[V3; N], b: &V3, tau: &PerWire<N>, lim: &L) -> bool {
    let r = b - a.iter().zip(tau.iter()).fold(V3::zeros(), |s, (ai, t)| s + ai * *t);
    let size = b.norm() + a.iter().zip(tau.iter()).map(|(ai, t)| ai.norm() * t.abs()).sum::<f64>();
    let mut c = [V3::zeros(); 3];
    let mut k = 0;
    for i in 0..N {
        let at_bound = tau[i] <= lim.lower() || tau[i] >= lim.upper(i);
        if !at_bound || a[i].dot(&r).abs() <= 1e-9 * a[i].norm() * (r.norm() + 1e-6 * size) {
            if k == 3 {
                return false;
            }
            c[k] = a[i];
            k += 1;
        }
    }
    free_least_squares(&c, k, &V3::zeros()).is_some()
}

/// The solution record for given tensions `tau` that achieve `target`.
fn with_tensions<const N: usize>(
    j: &Jacobian<N>,
    target: &Wrench,
    tau: PerWire<N>,
) -> Result<TensionSolution<N>, SolveError> {
    let dec = Decomposition::new(j)?;
    let mut lambda = [0.0; N];
    let basis = dec.null_space();
    for (k, l) in lambda.iter_mut().enumerate().take(N - 3) {
        *l = basis[k].dot(&tau);
    }
    Ok(TensionSolution {
        tensions: tau,
        particular: dec.particular(target),
        feasible: false,
        lambda,
        interval: None,
        margin: 0.0,
        binding_wire: 0,
        violation: 0.0,
        unbalanced: Wrench::zeros(),
    })
}

/// Σ over `idx` of the columns times x, for the free wires of a candidate.
fn combine(c: &[V3; 3], x: &[f64; 3], k: usize) -> V3 {
    (0..k).fold(V3::zeros(), |s, i| s + c[i] * x[i])
}

/// The point of Z = {Σ a_i τ_i : τ_min ≤ τ_i ≤ τ_max} nearest `b`, by enumerating every set F
/// of ≤ 3 free wires with independent columns and every assignment of bounds to the others:
/// the free tensions solve min ‖A_F x − (b − Σ_{i∉F} a_i τ_i)‖ in closed form and the
/// candidate counts if they are within the bounds. Exact and without iteration; the count
/// is Σ_{k≤3} C(n, k) 2^{n−k} (80 for n = 4).
fn nearest_enumerated<const N: usize, L: Bounds<N>>(a: &[V3; N], b: &V3, lim: &L) -> V3 {
    let all: u32 = (1u32 << N) - 1;
    let inside = |i: usize, x: f64| x >= lim.lower() && x <= lim.upper(i);
    let mut best = (f64::INFINITY, *b);
    for free in 0..=all {
        let k = free.count_ones() as usize;
        if k > 3 {
            continue;
        }
        let mut c = [V3::zeros(); 3];
        let mut idx = [0; 3];
        let mut m = 0;
        for (i, ai) in a.iter().enumerate() {
            if free & (1 << i) != 0 {
                c[m] = *ai;
                idx[m] = i;
                m += 1;
            }
        }
        // Closed-form least squares on the free columns, skipped only for exactly dependent
        // ones: every candidate within the bounds is a point of Z, its distance computed from
        // that point, so an ill-conditioned one can never win wrongly.
        let gram = [c[0].norm_squared(), c[1].norm_squared(), c[2].norm_squared()];
        let d2 = gram[0] * gram[1] - c[0].dot(&c[1]).powi(2);
        let d3 = c[0].dot(&c[1].cross(&c[2]));
        let usable = match k {
            0 => true,
            1 => gram[0] > 0.0,
            2 => d2 > 0.0,
            _ => d3 != 0.0,
        };
        if !usable {
            continue;
        }
        let fixed = all & !free;
        let mut sub = fixed;
        loop {
            // wires in `sub` at τ_max, the other fixed ones at τ_min
            let mut base = V3::zeros();
            let mut finite = true;
            for (i, ai) in a.iter().enumerate() {
                if fixed & (1 << i) != 0 {
                    let t = if sub & (1 << i) != 0 { lim.upper(i) } else { lim.lower() };
                    finite &= t.is_finite();
                    base += ai * t;
                }
            }
            if finite {
                let r = b - base;
                let x = match k {
                    0 => [0.0; 3],
                    1 => [c[0].dot(&r) / gram[0], 0.0, 0.0],
                    2 => {
                        let (p, q, g01) = (c[0].dot(&r), c[1].dot(&r), c[0].dot(&c[1]));
                        [(gram[1] * p - g01 * q) / d2, (gram[0] * q - g01 * p) / d2, 0.0]
                    }
                    _ => {
                        [r.dot(&c[1].cross(&c[2])) / d3, c[0].dot(&r.cross(&c[2])) / d3, c[0].dot(&c[1].cross(&r)) / d3]
                    }
                };
                if (0..k).all(|f| inside(idx[f], x[f])) {
                    let p = base + combine(&c, &x, k);
                    let d = (b - p).norm_squared();
                    if d < best.0 {
                        best = (d, p);
                    }
                }
            }
            if sub == 0 {
                break;
            }
            sub = (sub - 1) & fixed;
        }
    }
    best.1
}

/// Least squares on ≤ 3 free columns in closed form: x minimizing ‖Σ c_k x_k − r‖, `None`
/// when the columns are (numerically) dependent.
fn free_least_squares(c: &[V3; 3], k: usize, r: &V3) -> Option<[f64; 3]> {
    let gram = [c[0].norm_squared(), c[1].norm_squared(), c[2].norm_squared()];
    match k {
        0 => Some([0.0; 3]),
        1 => (gram[0] > 0.0).then(|| [c[0].dot(r) / gram[0], 0.0, 0.0]),
        2 => {
            let g01 = c[0].dot(&c[1]);
            let d2 = gram[0] * gram[1] - g01 * g01;
            let (p, q) = (c[0].dot(r), c[1].dot(r));
            (d2 > 1e-14 * gram[0] * gram[1]).then(|| [(gram[1] * p - g01 * q) / d2, (gram[0] * q - g01 * p) / d2, 0.0])
        }
        _ => {
            let d3 = c[0].dot(&c[1].cross(&c[2]));
            (d3.abs() > 1e-10 * (gram[0] * gram[1] * gram[2]).sqrt()).then(|| {
                [r.dot(&c[1].cross(&c[2])) / d3, c[0].dot(&r.cross(&c[2])) / d3, c[0].dot(&c[1].cross(r)) / d3]
            })
        }
    }
}

/// Bounded-variable least squares (Stark & Parker 1995, the Lawson–Hanson active set with two
/// bounds) for min ‖Aτ − b‖ over τ_min ≤ τ ≤ τ_max, A = [a_1 … a_n] with 3 rows. From every
/// wire at τ_min, a wire whose bound the gradient pulls away from is freed, and the free
/// wires' unconstrained least squares is taken, stepping back to the first bound met and
/// fixing that wire, until no bound is pulled at (KKT: optimal, the problem being convex).
/// Each outer step lowers the residual, so no free set repeats and the method is finite; the
/// free set stays ≤ 3 independent columns. `None` if `max_iter` is exceeded (never seen) or
/// the bounds are not finite where needed.
fn bvls<const N: usize, L: Bounds<N>>(a: &[V3; N], b: &V3, lim: &L) -> Option<PerWire<N>> {
    if !lim.lower().is_finite() {
        return None;
    }
    let mut tau = PerWire::<N>::repeat(lim.lower());
    let mut free = [usize::MAX; 3];
    let mut nf = 0;
    let norms: [f64; N] = std::array::from_fn(|i| a[i].norm());
    let max_iter = 10 * N + 50;
    let mut rejected = 0u32; // entering candidates refused since the last change
    for _ in 0..max_iter {
        let achieved = a.iter().zip(tau.iter()).fold(V3::zeros(), |s, (ai, t)| s + ai * *t);
        let r = b - achieved;
        let size = b.norm() + a.iter().zip(tau.iter()).map(|(ai, t)| ai.norm() * t.abs()).sum::<f64>();
        // The wire at a bound most pulled away from it, by −∂/∂τ_i ½‖Aτ − b‖² = a_iᵀr.
        let mut enter = usize::MAX;
        let mut best = 1e-13 * size;
        for i in 0..N {
            if free[..nf].contains(&i) || rejected & (1 << i) != 0 || norms[i] == 0.0 {
                continue;
            }
            let g = a[i].dot(&r) / norms[i];
            let pull = if tau[i] <= lim.lower() { g } else { -g };
            if pull > best {
                best = pull;
                enter = i;
            }
        }
        if enter == usize::MAX {
            return Some(tau);
        }
        if nf == 3 {
            // Three independent free columns span R³: r ⟂ them means r = 0. Round-off only.
            return Some(tau);
        }
        free[nf] = enter;
        nf += 1;
        let from = tau[enter];
        let mut entered = true;
        loop {
            let c: [V3; 3] = std::array::from_fn(|k| if k < nf { a[free[k]] } else { V3::zeros() });
            let mut rest = *b;
            for i in 0..N {
                if !free[..nf].contains(&i) {
                    rest -= a[i] * tau[i];
                }
            }
            let Some(mut z) = free_least_squares(&c, nf, &rest) else {
                // The entering column depends on the free ones: refuse it.
                nf -= 1;
                rejected |= 1 << enter;
                break;
            };
            if (0..nf).all(|k| z[k] > lim.lower() && z[k] < lim.upper(free[k])) {
                for k in 0..nf {
                    tau[free[k]] = z[k];
                }
                rejected = 0;
                break;
            }
            // Step from τ_F toward z up to the first bound.
            let mut alpha = 1.0f64;
            for k in 0..nf {
                let (t, zk, max) = (tau[free[k]], z[k], lim.upper(free[k]));
                let to = if zk <= lim.lower() {
                    (lim.lower() - t) / (zk - t)
                } else if zk >= max {
                    (max - t) / (zk - t)
                } else {
                    continue;
                };
                alpha = alpha.min(if to.is_finite() { to.max(0.0) } else { 0.0 });
            }
            if entered && alpha == 0.0 {
                // The entering wire would leave its bound the wrong way (round-off): refuse it.
                nf -= 1;
                tau[enter] = from;
                rejected |= 1 << enter;
                break;
            }
            entered = false;
            let mut k = 0;
            while k < nf {
                let i = free[k];
                let (t, max) = (tau[i] + alpha * (z[k] - tau[i]), lim.upper(i));
                let hit = if z[k] <= lim.lower() && t <= lim.lower() + 1e-14 * lim.lower().abs().max(max.abs()) {
                    Some(lim.lower())
                } else if z[k] >= max && t >= max - 1e-14 * max.abs() {
                    Some(max)
                } else {
                    None
                };
                match hit {
                    Some(v) => {
                        tau[i] = v;
                        free[k] = free[nf - 1];
                        z[k] = z[nf - 1];
                        nf -= 1;
                    }
                    None => {
                        tau[i] = t;
                        k += 1;
                    }
                }
            }
            rejected = 0;
        }
    }
    None
}

/// Weight ε of ‖λ‖² against the squared violation when no feasible tension exists.
pub const CLOSEST_NORM_WEIGHT: f64 = 1e-8;

/// Least-distance problem min ½‖x‖² subject to a_jᵀ x ≥ b_j, on a fixed-size workspace of
/// at most `D` unknowns and `M` rows. A row holds one constraint a·x ≥ b or a pair,
/// a·x ≥ b and −a·x ≥ c (a tension's two bounds), whose second shares the first's normal,
/// norm and product a·x: constraint 2j is row j's first, 2j + 1 its second. The workspace is
/// sized by the caller (`D` = n for λ, which has r = n − 3 entries; the hot solve for six
/// wires once spent more than half its time clearing a workspace sized for the largest
/// problem), and λ's is built in place ([`Ldp::tensions`]). The solve itself works in
/// vectors of r entries for five to eight wires.
struct Ldp<const D: usize, const M: usize> {
    dim: usize,
    m: usize,
    /// Constraints pushed (a pair counts two): sets the iteration limit.
    count: usize,
    a: [[f64; D]; M],
    /// b and c of each row; c = −∞ (never violated) for a single constraint.
    b: [[f64; 2]; M],
    /// 1/‖a_j‖ (‖a_j‖ at least the smallest positive normal), for the distances of violated
    /// rows: a product in the scan, where a quotient cost a division per constraint.
    inv_norm: [f64; M],
    /// max(1, |b|) over the finite b and c, which sets the tolerance: an infinite b (a bound
    /// that is absent) is always met and must not set it.
    scale: f64,
}

impl<const N: usize> Ldp<N, N> {
    /// λ's constraints τ_min − τ_p,k ≤ (Bλ)_k ≤ τ_max,k − τ_p,k, k < n, for the r columns of
    /// `basis` (B), a pair per row, built in place: no workspace to clear first.
    #[inline(always)]
    fn tensions<L: Bounds<N>>(basis: &[PerWire<N>], tau_p: &PerWire<N>, limits: &L) -> Self {
        let dim = basis.len();
        debug_assert!(dim <= N);
        let a: [[f64; N]; N] =
            std::array::from_fn(|k| std::array::from_fn(|c| if c < dim { basis[c][k] } else { 0.0 }));
        let b: [[f64; 2]; N] = std::array::from_fn(|k| [limits.lower() - tau_p[k], tau_p[k] - limits.upper(k)]);
        let inv_norm = std::array::from_fn(|k| {
            1.0 / (0..dim).map(|i| a[k][i] * a[k][i]).sum::<f64>().sqrt().max(f64::MIN_POSITIVE)
        });
        let mut scale = 1.0;
        for v in b.iter().flatten() {
            if v.is_finite() && v.abs() > scale {
                scale = v.abs();
            }
        }
        Self { dim, m: N, count: 2 * N, a, b, inv_norm, scale }
    }
}

impl<const D: usize, const M: usize> Ldp<D, M> {
    fn new(dim: usize) -> Self {
        debug_assert!(dim <= D);
        Self { dim, m: 0, count: 0, a: [[0.0; D]; M], b: [[0.0; 2]; M], inv_norm: [0.0; M], scale: 1.0 }
    }

    /// a·x ≥ b with a = (`a(0)`, …, `a(dim − 1)`).
    fn push(&mut self, a: impl Fn(usize) -> f64, b: f64) {
        self.push_row(a, [b, f64::NEG_INFINITY]);
        self.count += 1;
    }

    fn push_row(&mut self, a: impl Fn(usize) -> f64, b: [f64; 2]) {
        let row = &mut self.a[self.m];
        for (i, v) in row.iter_mut().enumerate().take(self.dim) {
            *v = a(i);
        }
        self.inv_norm[self.m] = 1.0 / (0..self.dim).map(|i| row[i] * row[i]).sum::<f64>().sqrt().max(f64::MIN_POSITIVE);
        self.b[self.m] = b;
        for b in b {
            if b.is_finite() {
                // (b finite: a compare, not f64::max's NaN handling)
                self.scale = if b.abs() > self.scale { b.abs() } else { self.scale };
            }
        }
        self.m += 1;
    }

    /// The normal of constraint `c` in its first `K` entries: a of its row, negated for a
    /// pair's second.
    #[inline(always)]
    fn normal<const K: usize>(&self, c: usize) -> [f64; K] {
        let a = &self.a[c / 2];
        let sign = if c % 2 == 0 { 1.0 } else { -1.0 };
        std::array::from_fn(|i| if i < D { sign * a[i] } else { 0.0 })
    }

    /// Goldfarb–Idnani dual active set with H = I, started at the unconstrained minimum
    /// x = 0. `Ok(None)`: the constraints are inconsistent.
    fn solve(&self) -> Result<Option<[f64; D]>, SolveError> {
        // λ for five to eight wires in vectors of its dimension, known at compile time (the
        // loops unrolled, the workspace no larger than it needs); larger problems in vectors
        // of `D` entries, `dim` of them used.
        let x = match self.dim {
            2 if D <= MAX_WIRES => self.solve_in::<2, true>()?.map(|x| self.widen(&x)),
            3 if D <= MAX_WIRES => self.solve_in::<3, true>()?.map(|x| self.widen(&x)),
            4 if D <= MAX_WIRES => self.solve_in::<4, true>()?.map(|x| self.widen(&x)),
            5 if D <= MAX_WIRES => self.solve_in::<5, true>()?.map(|x| self.widen(&x)),
            _ => self.solve_in::<D, false>()?,
        };
        Ok(x)
    }

    /// x in `D` entries.
    #[inline(always)]
    fn widen<const K: usize>(&self, x: &[f64; K]) -> [f64; D] {
        std::array::from_fn(|i| if i < K { x[i] } else { 0.0 })
    }

    /// [`Ldp::solve`] in vectors of `K` entries: `dim` = `K` when `FIXED` (then `K` ≤ `D`),
    /// else `self.dim` ≤ `K` = `D`.
    #[inline(always)]
    fn solve_in<const K: usize, const FIXED: bool>(&self) -> Result<Option<[f64; K]>, SolveError> {
        let dim = if FIXED { K } else { self.dim };
        let dot = |a: &[f64; K], x: &[f64; K]| (0..dim).map(|i| a[i] * x[i]).sum::<f64>();
        let tol = 1e-12 * self.scale;
        let mut x = [0.0; K];
        let mut active = [0usize; K]; // constraint numbers 2j + side
        // b and c of each row as the scan sees them: −∞ (always met) for an active constraint.
        let mut open = self.b;
        let mut u = [0.0; K]; // multipliers of the active constraints
        let mut q = 0usize;
        let mut basis = Basis::<K>::new();
        let max_iter = 10 * (self.count + dim) + 50;
        let mut iter = 0;
        // Most violated constraint, measured in distance (|a_j| normalized); −a·x is −(a·x)
        // exactly, so a pair's second costs no product of its own. Selects, not branches:
        // which constraint is most violated is data. At x = 0 (`origin`) a·x is 0.
        // The rows' first and second constraints are two independent chains of selects, and
        // the lower-numbered constraint wins a tie between them: the pick of a scan in order.
        let scan = |x: &[f64; K], open: &[[f64; 2]; M], origin: bool| {
            let (mut p0, mut p1) = (usize::MAX, usize::MAX);
            let (mut worst0, mut worst1) = (-tol, -tol);
            for j in 0..self.m {
                let d = if origin { 0.0 } else { (0..dim).map(|i| self.a[j][i] * x[i]).sum::<f64>() };
                let [b, c] = open[j];
                let s = (d - b) * self.inv_norm[j];
                let take = s < worst0;
                worst0 = if take { s } else { worst0 };
                p0 = if take { 2 * j } else { p0 };
                let s = (-d - c) * self.inv_norm[j];
                let take = s < worst1;
                worst1 = if take { s } else { worst1 };
                p1 = if take { 2 * j + 1 } else { p1 };
            }
            if worst1 < worst0 || (worst1 == worst0 && p1 < p0) { p1 } else { p0 }
        };
        let mut p = scan(&x, &open, true);
        loop {
            if p == usize::MAX {
                return Ok(Some(x));
            }
            let bp = self.b[p / 2][p % 2];
            let np = self.normal::<K>(p);
            let mut up = 0.0;
            loop {
                iter += 1;
                if iter > max_iter {
                    return Err(SolveError::IterationLimit);
                }
                let (z, d, rr) = basis.directions(&np, dim);
                let zn = dot(&z, &np);
                let np_norm2 = dot(&np, &np);
                let full_step = zn > 1e-14 * np_norm2;
                // Partial step: the largest t keeping the active multipliers ≥ 0.
                let mut t1 = f64::INFINITY;
                let mut l = usize::MAX;
                for i in 0..q {
                    if rr[i] > 0.0 {
                        let t = u[i] / rr[i];
                        if t < t1 {
                            t1 = t;
                            l = i;
                        }
                    }
                }
                let t2 = if full_step { -(dot(&np, &x) - bp) / zn } else { f64::INFINITY };
                if !full_step && l == usize::MAX {
                    return Ok(None);
                }
                let t = t1.min(t2);
                if full_step {
                    for i in 0..dim {
                        x[i] += t * z[i];
                    }
                }
                for i in 0..q {
                    u[i] -= t * rr[i];
                }
                up += t;
                if full_step && t2 <= t1 {
                    active[q] = p;
                    open[p / 2][p % 2] = f64::NEG_INFINITY;
                    u[q] = up;
                    q += 1;
                    // z is the new normal orthogonalized against the basis as it is, and d
                    // its coefficients: the new column, as `rebuild_from` would make it.
                    basis.append(&z, &d, dim);
                    break;
                }
                // Drop constraint l and try p again: the columns before l stay as they are.
                let dropped = active[l];
                open[dropped / 2][dropped % 2] = self.b[dropped / 2][dropped % 2];
                for i in l..q - 1 {
                    active[i] = active[i + 1];
                    u[i] = u[i + 1];
                }
                q -= 1;
                basis.rebuild_from(|c| self.normal::<K>(c), &active[..q], l, dim);
            }
            p = scan(&x, &open, false);
        }
    }
}

/// Orthonormal basis U of the active normals with N_A = U R, by Gram–Schmidt twice.
struct Basis<const D: usize> {
    q: usize,
    u: [[f64; D]; D],
    r: [[f64; D]; D],
}

impl<const D: usize> Basis<D> {
    fn new() -> Self {
        Self { q: 0, u: [[0.0; D]; D], r: [[0.0; D]; D] }
    }

    /// Columns `from..` of U and R for the active normals `active` (columns before `from`
    /// are those of `active[..from]` already: each column depends only on the ones before
    /// it, so this is the same, bit for bit, as building all of them).
    #[inline(always)]
    fn rebuild_from(&mut self, normal: impl Fn(usize) -> [f64; D], active: &[usize], from: usize, dim: usize) {
        self.q = from;
        for (k, &j) in active.iter().enumerate().skip(from) {
            let mut v = normal(j);
            for c in 0..k {
                self.r[c][k] = 0.0;
            }
            for _ in 0..2 {
                for c in 0..k {
                    let d: f64 = (0..dim).map(|i| self.u[c][i] * v[i]).sum();
                    self.r[c][k] += d;
                    for i in 0..dim {
                        v[i] -= d * self.u[c][i];
                    }
                }
            }
            let norm = (0..dim).map(|i| v[i] * v[i]).sum::<f64>().sqrt();
            self.r[k][k] = norm;
            for i in 0..dim {
                self.u[k][i] = if norm > 0.0 { v[i] / norm } else { 0.0 };
            }
            self.q = k + 1;
        }
    }

    /// Appends the column for the normal n given z = (I − UUᵀ) n and d = Uᵀ n as
    /// [`directions`](Self::directions) computes them: the same operations, in the same
    /// order, as [`rebuild_from`](Self::rebuild_from) for that normal.
    #[inline(always)]
    fn append(&mut self, z: &[f64; D], d: &[f64; D], dim: usize) {
        let k = self.q;
        for c in 0..k {
            self.r[c][k] = d[c];
        }
        let norm = (0..dim).map(|i| z[i] * z[i]).sum::<f64>().sqrt();
        self.r[k][k] = norm;
        for i in 0..dim {
            self.u[k][i] = if norm > 0.0 { z[i] / norm } else { 0.0 };
        }
        self.q = k + 1;
    }

    /// z = (I − UUᵀ) n (primal direction), d = Uᵀ n (by Gram–Schmidt twice, as
    /// [`rebuild_from`](Self::rebuild_from)) and R⁻¹ d (dual direction).
    #[inline(always)]
    fn directions(&self, n: &[f64; D], dim: usize) -> ([f64; D], [f64; D], [f64; D]) {
        let mut z = *n;
        let mut d = [0.0; D];
        for _ in 0..2 {
            for c in 0..self.q {
                let dc: f64 = (0..dim).map(|i| self.u[c][i] * z[i]).sum();
                d[c] += dc;
                for i in 0..dim {
                    z[i] -= dc * self.u[c][i];
                }
            }
        }
        let mut rr = [0.0; D];
        for k in (0..self.q).rev() {
            let mut s = d[k];
            for c in k + 1..self.q {
                s -= self.r[k][c] * rr[c];
            }
            rr[k] = s / self.r[k][k];
        }
        (z, d, rr)
    }
}
