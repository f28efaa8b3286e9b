//! Wrench capacity: how far a wrench can be scaled before no tensions within
//! [τ_min, τ_max] balance it (eqs. 26–29, not in the paper).
//!
//! The wires must exert w(s) = w₀ + s w₁ (eq. 24): w₀ the part that does not scale (gravity,
//! inertia), w₁ the part that does (the contact wrench of eqs. 22–25 per unit of cut). Every
//! balancing tension vector is τ = τ_p(w₀) + s τ_p(w₁) + Nλ (eqs. 27–29; τ_p is linear in w),
//! so the **capacity** s* = max { s ≥ 0 : ∃λ, τ_min ≤ τ_p(w₀) + s τ_p(w₁) + Nλ ≤ τ_max } is a
//! linear program in (s, λ) with 2n inequalities:
//! - r = 1 (four wires), closed form: each wire bounds λ from below and from above by a line
//!   in s; eliminating λ (Fourier–Motzkin) leaves one inequality α s ≤ β per pair
//!   (lower bound, upper bound), at most 16 for n = 4, and s* = min β/α over α > 0.
//! - r > 1: a dense tableau simplex with Bland's rule (finite, exact up to round-off in its
//!   pivots) in (s, λ): one phase 1 with a single artificial variable, then max s and min s.
//!
//! The feasible values of s ≥ 0 form an interval [s_lo, s*] (the projection of a convex
//! polytope), or none. s_lo > 0 where the rest wrench w₀ alone cannot be balanced but some cut
//! can (a cut that lifts the platform helps wires at τ_min); [`Capacity::capacity`] is s*,
//! 0 where no s ≥ 0 is feasible, +∞ where the bounds never stop the scaling (w₁ = 0).

use super::math::{Jacobian, PerWire, Wrench};
use super::tensions::{Bounds, Decomposition, MAX_WIRES, SolveError};

/// The capacity of one pose for one wrench direction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Capacity {
    /// [s_lo, s*]: every s ≥ 0 for which tensions within the bounds balance w₀ + s w₁;
    /// `None` when there is none. s* may be +∞.
    pub range: Option<(f64, f64)>,
}

impl Capacity {
    /// s*, the cutting capacity: 0 when no s ≥ 0 is feasible.
    pub fn capacity(&self) -> f64 {
        self.range.map_or(0.0, |r| r.1)
    }

    /// s = 0 (the rest wrench w₀ alone) is feasible.
    pub fn rest_feasible(&self) -> bool {
        matches!(self.range, Some((lo, _)) if lo == 0.0)
    }

    /// s is feasible, by the interval (no round-off margin).
    pub fn contains(&self, s: f64) -> bool {
        matches!(self.range, Some((lo, hi)) if lo <= s && s <= hi)
    }
}

/// The capacity of the pose with Jacobian `j` for w(s) = `w0` + s `w1` (see the module docs).
pub fn capacity<const N: usize, L: Bounds<N>>(
    j: &Jacobian<N>,
    w0: &Wrench,
    w1: &Wrench,
    limits: &L,
) -> Result<Capacity, SolveError> {
    let dec = Decomposition::new(j)?;
    let a = dec.particular(w0);
    let b = dec.particular(w1);
    if N == 4 {
        return Ok(interval_capacity(&a, &b, &dec.null_vector(0), limits));
    }
    let basis = dec.null_space();
    simplex_capacity(&a, &b, &basis[..N - 3], limits)
}

/// r = 1: τ_i(s, λ) = a_i + b_i s + n_i λ. Each wire with n_i ≠ 0 gives λ ≥ p + q s and
/// λ ≤ p′ + q′ s; every (lower, upper) pair gives (q − q′) s ≤ p′ − p, and a wire with
/// n_i = 0 bounds s directly. With s ≥ 0 these inequalities α s ≤ β are the whole answer:
/// s* = min β/α over α > 0, s_lo = max(0, max β/α over α < 0), empty if some α = 0 has
/// β < 0 or s_lo > s*.
pub fn interval_capacity<const N: usize, L: Bounds<N>>(
    a: &PerWire<N>,
    b: &PerWire<N>,
    n: &PerWire<N>,
    limits: &L,
) -> Capacity {
    // Lines λ = p + q s.
    let mut lower = [(0.0, 0.0); MAX_WIRES];
    let mut upper = [(0.0, 0.0); MAX_WIRES];
    let (mut nl, mut nu) = (0, 0);
    let (mut lo, mut hi) = (0.0f64, f64::INFINITY);
    let mut empty = false;
    // α s ≤ β.
    let mut bound = |alpha: f64, beta: f64| {
        if alpha > 0.0 {
            hi = hi.min(beta / alpha);
        } else if alpha < 0.0 {
            lo = lo.max(beta / alpha);
        } else if !(beta >= 0.0) {
            empty = true;
        }
    };
    for i in 0..N {
        let line = |tau: f64| ((tau - a[i]) / n[i], -b[i] / n[i]);
        if n[i] > 0.0 {
            lower[nl] = line(limits.lower());
            upper[nu] = line(limits.upper(i));
        } else if n[i] < 0.0 {
            lower[nl] = line(limits.upper(i));
            upper[nu] = line(limits.lower());
        } else {
            // τ_min ≤ a_i + b_i s ≤ τ_max,i
            bound(-b[i], a[i] - limits.lower());
            bound(b[i], limits.upper(i) - a[i]);
            continue;
        }
        nl += 1;
        nu += 1;
    }
    for &(p, q) in &lower[..nl] {
        for &(pu, qu) in &upper[..nu] {
            // An infinite τ_max gives lines at ±∞: no constraint.
            if pu == f64::INFINITY || p == f64::NEG_INFINITY {
                continue;
            }
            bound(q - qu, pu - p);
        }
    }
    Capacity { range: (!empty && lo <= hi).then_some((lo, hi)) }
}

/// Most rows (2 per wire) and columns (s, μ⁺, μ⁻, one slack per row, the phase-1 variable,
/// the right-hand side).
const ROWS: usize = 2 * MAX_WIRES;
/// The most rows an [`Lp`] holds.
pub(crate) const MAX_ROWS: usize = ROWS;
const COLS: usize = 1 + 2 * (MAX_WIRES - 3) + ROWS + 2;
const RHS: usize = COLS - 1;
/// Pivots below this (in the scaled tableau, entries of order 1) count as zero.
const PIVOT_TOL: f64 = 1e-11;
/// Phase 1 leaves an infeasibility above this (scaled tensions): no s ≥ 0 is feasible.
const FEASIBILITY_TOL: f64 = 1e-10;
/// Bland's rule terminates; this bound only guards against a bug.
const MAX_PIVOTS: usize = 500;

/// A dense simplex tableau: `m` constraint rows a·x + slack = rhs ≥ 0 and the objective row
/// (reduced costs; the problem maximizes), with the basic variable of each row.
#[derive(Clone, Copy)]
struct Tableau {
    t: [[f64; COLS]; ROWS + 1],
    head: [usize; ROWS],
    m: usize,
    /// Columns that may enter (the phase-1 variable only in phase 1).
    width: usize,
}

impl Tableau {
    const OBJ: usize = ROWS;

    fn pivot(&mut self, p: usize, enter: usize) {
        let piv = self.t[p][enter];
        for c in 0..COLS {
            self.t[p][c] /= piv;
        }
        let prow = self.t[p];
        for k in (0..self.m).chain(std::iter::once(Self::OBJ)) {
            let f = self.t[k][enter];
            if k != p && f != 0.0 {
                for c in 0..COLS {
                    self.t[k][c] -= f * prow[c];
                }
                self.t[k][enter] = 0.0;
            }
        }
        self.head[p] = enter;
    }

    /// Runs the simplex with Bland's rule to an optimum (`Ok(true)`) or an unbounded ray
    /// (`Ok(false)`).
    fn run(&mut self) -> Result<bool, SolveError> {
        for _ in 0..MAX_PIVOTS {
            let Some(enter) = (0..self.width).find(|&c| self.t[Self::OBJ][c] < -PIVOT_TOL) else {
                return Ok(true);
            };
            let mut leave: Option<(usize, f64)> = None;
            for k in 0..self.m {
                let a = self.t[k][enter];
                if a > PIVOT_TOL {
                    let ratio = self.t[k][RHS] / a;
                    let better = match leave {
                        None => true,
                        Some((l, best)) => ratio < best || (ratio == best && self.head[k] < self.head[l]),
                    };
                    if better {
                        leave = Some((k, ratio));
                    }
                }
            }
            let Some((p, _)) = leave else { return Ok(false) };
            self.pivot(p, enter);
        }
        Err(SolveError::IterationLimit)
    }

    /// Sets the objective to maximize `sign`·x₀ (x₀ = s), in terms of the current basis.
    fn objective(&mut self, sign: f64) {
        self.t[Self::OBJ] = [0.0; COLS];
        self.t[Self::OBJ][0] = -sign;
        if let Some(k) = (0..self.m).find(|&k| self.head[k] == 0) {
            let row = self.t[k];
            for c in 0..COLS {
                self.t[Self::OBJ][c] += sign * row[c];
            }
        }
    }

    /// The value of column `c` at the current basis (0 if non-basic).
    fn value(&self, c: usize) -> f64 {
        (0..self.m).find(|&k| self.head[k] == c).map_or(0.0, |k| self.t[k][RHS])
    }

    /// The value of x₀ = s at the current basis.
    fn s(&self) -> f64 {
        self.value(0)
    }
}

/// A small linear program over x = (x₀, μ⁺, μ⁻) ≥ 0 with μ = μ⁺ − μ⁻ ∈ ℝʳ free: at most
/// 2·[`MAX_WIRES`] rows c₀ x₀ + cᵀμ ≤ rhs, maximize ±x₀. The same Bland's-rule tableau as the
/// capacity's, for the tension objectives of [`super::tensions`] (whose rows hold at x = 0,
/// so phase 1 is a no-op there). Entries should be of order 1 (the caller scales).
#[derive(Clone, Copy)]
pub(crate) struct Lp {
    tab: Tableau,
    r: usize,
    art: usize,
}

impl Lp {
    /// An empty program in x₀ and r free variables, for at most `max_rows` rows.
    pub(crate) fn new(r: usize, max_rows: usize) -> Self {
        let ncol = 1 + 2 * r;
        let art = ncol + max_rows;
        Self { tab: Tableau { t: [[0.0; COLS]; ROWS + 1], head: [0; ROWS], m: 0, width: art + 1 }, r, art }
    }

    /// Adds the row c₀ x₀ + Σ_k c_k μ_k ≤ rhs (none if rhs = +∞).
    pub(crate) fn row(&mut self, c0: f64, c: &[f64], rhs: f64) {
        if !rhs.is_finite() && rhs > 0.0 {
            return;
        }
        let (m, r, ncol) = (self.tab.m, self.r, 1 + 2 * self.r);
        let row = &mut self.tab.t[m];
        row[0] = c0;
        for k in 0..r {
            row[1 + k] = c[k];
            row[1 + r + k] = -c[k];
        }
        row[ncol + m] = 1.0;
        row[self.art] = -1.0;
        row[RHS] = rhs;
        self.tab.head[m] = ncol + m;
        self.tab.m += 1;
    }

    /// Phase 1: `Ok(false)` when the rows have no solution x ≥ 0 (infeasibility above
    /// `FEASIBILITY_TOL`); then the phase-1 variable is dropped.
    pub(crate) fn phase1(&mut self) -> Result<bool, SolveError> {
        let tab = &mut self.tab;
        let art = self.art;
        let worst = (0..tab.m).fold(0, |w, k| if tab.t[k][RHS] < tab.t[w][RHS] { k } else { w });
        if tab.t[worst][RHS] < 0.0 {
            tab.t[Tableau::OBJ][art] = 1.0;
            tab.pivot(worst, art);
            tab.run()?;
            if -tab.t[Tableau::OBJ][RHS] > FEASIBILITY_TOL {
                return Ok(false);
            }
            // t leaves the basis (degenerately) if it is still in it.
            if let Some(k) = (0..tab.m).find(|&k| tab.head[k] == art) {
                if let Some(c) = (0..art).max_by(|&x, &y| tab.t[k][x].abs().total_cmp(&tab.t[k][y].abs())) {
                    if tab.t[k][c].abs() > PIVOT_TOL {
                        tab.pivot(k, c);
                    }
                }
            }
        }
        for k in 0..=ROWS {
            tab.t[k][art] = 0.0;
        }
        tab.width = art;
        Ok(true)
    }

    /// Maximizes `sign`·x₀ from the current (feasible) basis: `Ok(Some(x₀))` at an optimum,
    /// `Ok(None)` when unbounded.
    pub(crate) fn maximize(&mut self, sign: f64) -> Result<Option<f64>, SolveError> {
        self.tab.objective(sign);
        Ok(self.tab.run()?.then(|| self.tab.s()))
    }

    /// μ_k = μ⁺_k − μ⁻_k at the current basis.
    pub(crate) fn mu(&self, k: usize) -> f64 {
        self.tab.value(1 + k) - self.tab.value(1 + self.r + k)
    }
}

/// r > 1: min and max of s s.t. τ_min ≤ a + s b + Nμ ≤ τ_max, s ≥ 0, μ free (μ = μ⁺ − μ⁻),
/// by the tableau simplex with Bland's rule. Phase 1 adds one variable t ≥ 0 to every row
/// (a·x − t ≤ rhs), pivots it in at the most violated row so that the basis is feasible, and
/// minimizes it; t* > 0 proves that no s ≥ 0 is feasible. Scaled so that every entry is of
/// order 1: tensions by T = max(τ_min, finite τ_max, 1), s by T/‖b‖∞.
fn simplex_capacity<const N: usize, L: Bounds<N>>(
    a: &PerWire<N>,
    b: &PerWire<N>,
    basis: &[PerWire<N>],
    limits: &L,
) -> Result<Capacity, SolveError> {
    let r = basis.len();
    let bmax = b.amax();
    let scale = limits.lower().abs().max(limits.upper_size()).max(1.0);
    // b = 0: w₁ = 0, the same verdict at every s.
    let bs = if bmax > 0.0 { bmax } else { 1.0 };
    let mut lp = Lp::new(r, 2 * N);
    // Row: sign·(b_i s + n_i μ) ≤ rhs.
    let mut row = |sign: f64, rhs: f64, i: usize| {
        let c: [f64; MAX_WIRES] = std::array::from_fn(|k| if k < r { sign * basis[k][i] } else { 0.0 });
        lp.row(sign * b[i] / bs, &c[..r], rhs / scale);
    };
    for i in 0..N {
        row(1.0, limits.upper(i) - a[i], i);
        row(-1.0, a[i] - limits.lower(), i);
    }
    if !lp.phase1()? {
        return Ok(Capacity { range: None });
    }
    if !(bmax > 0.0) {
        return Ok(Capacity { range: Some((0.0, f64::INFINITY)) });
    }
    let mut low = lp;
    let hi = lp.maximize(1.0)?.map_or(f64::INFINITY, |s| s * scale / bs);
    let s_lo = low.maximize(-1.0)?.unwrap_or(0.0);
    // A basic s at round-off level is s = 0.
    let lo = if s_lo > FEASIBILITY_TOL { s_lo * scale / bs } else { 0.0 };
    Ok(Capacity { range: Some((lo.max(0.0), hi.max(lo))) })
}
