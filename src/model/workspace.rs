//! The wrench-feasible workspace of the cut and its cutting capacity (not in the paper;
//! built from eqs. 1, 2, 22–29).
//!
//! At a tool-tip position x_C2 and platform angle φ, held still (no inertia), the wires must
//! exert w(s) = −g − s F_c **c** = [0, m g, 0]ᵀ − s F_c **c** (eqs. 2, 24): gravity plus s times
//! the scenario's contact wrench, with **c** from eq. (25) for the cut direction W1→W2
//! (sgn = +1) and F_c = w_c d_ct u_t (eq. 21). **c** depends on φ only, not on the position,
//! so w₀ = [0, m g, 0]ᵀ and w₁ = −F_c **c** are the same over a map; only J changes.
//!
//! Per point: `feasible` is whether tensions within the bounds balance w(1), `margin` the
//! [margin](super::tensions::margin) of the least-norm tensions for w(1) (negative where
//! infeasible: the balanced least-violation tensions), and `capacity` the largest s ≥ 0
//! with w(s) feasible ([`capacity::capacity`]).
//!
//! With `limits.motor_torque_max`, each wire's upper bound is also what its motor holds at
//! rest, τ_max,i = min(τ_max, T_max/r_p) (eq. 3 with β̇ = β̈ = 0: the map is static).

use nalgebra::Rotation2;

use super::capacity::{self, Capacity};
use super::dynamics;
use super::geometry::Machine;
use super::kinematics::Wires;
use super::math::{PerWire, Pose, Twist, Vec2, Wrench};
use super::scenario::Params;
use super::tensions::{self, WireLimits};

/// One point of the map.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointResult {
    /// The tool tip x_C2 (m).
    pub tip: Vec2,
    /// J is defined and of rank 3 here (no zero-length wire, no singular pose). Where it is
    /// not, every other field is false / 0 / NaN.
    pub regular: bool,
    /// Tensions within [τ_min, τ_max] balance the wrench with the full cut (s = 1).
    pub feasible: bool,
    /// Margin of the least-norm tensions at s = 1 (N): ≥ 0 where feasible.
    pub margin: f64,
    /// The wire that attains the margin (0-based).
    pub binding_wire: usize,
    /// Largest tension of the least-norm solution at s = 1 (N).
    pub max_tension: f64,
    /// The capacity at this point (see [`Capacity`]).
    pub capacity: Capacity,
}

/// What a map needs, derived once from the scenario's parameters.
#[derive(Clone, Debug)]
pub struct StaticCut<const N: usize> {
    machine: Machine<N>,
    /// R(φ) r_Bi/P.
    attachments: [Vec2; N],
    /// R(φ) r_C2/P: from P to the tip.
    tip_offset: Vec2,
    phi: f64,
    /// [τ_min, τ_max,i]: τ_max, or the motor's static bound where it is lower.
    limits: WireLimits<N>,
    /// w₀ = [0, m g, 0]ᵀ and w₁ = −F_c c (eqs. 2, 24, 25).
    pub w0: Wrench,
    pub w1: Wrench,
    /// F_c (N) and c (eq. 25).
    pub cut_force: f64,
    pub c: Wrench,
}

/// The vector c of eq. (25) for sgn = +1: the contact wrench per newton of F_c at platform
/// angle φ, from the surface slope φ_w, the thrust ratio k = tan(β_f − α_r) and r_C2/P in the
/// base frame, `rc`.
pub fn contact_direction(slope: f64, thrust_ratio: f64, rc: &Vec2) -> Wrench {
    let (sw, cw) = slope.sin_cos();
    let k = thrust_ratio;
    // r cos(φ_w − θ_PC2) = t·rc, r sin(φ_w − θ_PC2) = rc × t, t = (cos φ_w, sin φ_w).
    let rcos = cw * rc.x + sw * rc.y;
    let rsin = rc.x * sw - rc.y * cw;
    Wrench::new(-cw - k * sw, -sw + k * cw, k * rcos - rsin)
}

impl<const N: usize> StaticCut<N> {
    /// The static cut of `params` at platform angle `phi` (rad) with specific energy `u_t`
    /// (J/m³), scaled by s = 1 at the scenario's depth of cut.
    pub fn new(params: &Params<N>, phi: f64, specific_energy: f64) -> Self {
        let rot = Rotation2::new(phi);
        let body = params.machine.body_attachments();
        let attachments = std::array::from_fn(|i| rot * body[i]);
        let tip_offset = rot * params.tool.tip_offset();
        let wp = params.contact.workpiece();
        let cutting = params.contact.cutting();
        let cut_force = cutting.cutting_force(wp.depth, specific_energy);
        let c = contact_direction(wp.slope(), cutting.thrust_ratio(), &tip_offset);
        let w0 = dynamics::required_wrench(&params.machine, &Twist::zeros(), &Wrench::zeros());
        let upper = match params.motor_torque_max {
            Some(t_max) => {
                let rest = PerWire::<N>::zeros();
                dynamics::motor_tension_bound(&params.machine, t_max, &rest, &rest)
            }
            None => PerWire::repeat(params.limits.max),
        };
        Self {
            machine: params.machine.clone(),
            attachments,
            tip_offset,
            phi,
            limits: WireLimits::with_upper(&params.limits, &upper),
            w0,
            w1: -c * cut_force,
            cut_force,
            c,
        }
    }

    /// The platform pose that puts the tip at `tip` (eqs. 7–9).
    pub fn pose(&self, tip: &Vec2) -> Pose {
        let p = tip - self.tip_offset;
        Pose::new(p.x, p.y, self.phi)
    }

    /// Evaluates one tip position.
    pub fn evaluate(&self, tip: Vec2) -> PointResult {
        let irregular = PointResult {
            tip,
            regular: false,
            feasible: false,
            margin: f64::NAN,
            binding_wire: 0,
            max_tension: f64::NAN,
            capacity: Capacity { range: None },
        };
        let Some(j) = self.jacobian(&tip) else { return irregular };
        let w = self.w0 + self.w1;
        let (Ok(sol), Ok(capacity)) =
            (tensions::solve(&j, &w, &self.limits), capacity::capacity(&j, &self.w0, &self.w1, &self.limits))
        else {
            return irregular;
        };
        PointResult {
            tip,
            regular: true,
            feasible: sol.feasible,
            margin: sol.margin,
            binding_wire: sol.binding_wire,
            max_tension: sol.tensions.max(),
            capacity,
        }
    }

    /// J at the tip position `tip` (eq. 1), `None` where a wire has zero length.
    pub fn jacobian(&self, tip: &Vec2) -> Option<super::math::Jacobian<N>> {
        let pose = self.pose(tip);
        Wires::with_attachments(&self.machine, &self.attachments, &Rotation2::identity(), &pose).map(|w| w.jacobian)
    }
}

/// The grid of the map: `n` × `n` tip positions spanning the bounding box of the anchors,
/// edges included, row by row from the lowest y, x increasing within a row.
pub fn grid<const N: usize>(machine: &Machine<N>, n: usize) -> Vec<Vec2> {
    let (lo, hi) = frame(machine);
    let at = |k: usize, a: f64, b: f64| if n < 2 { 0.5 * (a + b) } else { a + (b - a) * k as f64 / (n - 1) as f64 };
    (0..n).flat_map(|r| (0..n).map(move |c| Vec2::new(at(c, lo.x, hi.x), at(r, lo.y, hi.y)))).collect()
}

/// The anchors' bounding box (lower left, upper right).
pub fn frame<const N: usize>(machine: &Machine<N>) -> (Vec2, Vec2) {
    let mut lo = Vec2::repeat(f64::INFINITY);
    let mut hi = Vec2::repeat(f64::NEG_INFINITY);
    for a in &machine.anchors {
        lo = lo.inf(a);
        hi = hi.sup(a);
    }
    (lo, hi)
}
