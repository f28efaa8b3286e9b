//! The path's pre-check: is the planned path feasible for a specific energy, and how much
//! harder could it cut (not in the paper; built on eqs. 2, 7–16, 22–29 and the capacity).
//!
//! At each sample t_k of the planned path the wires must exert w(s) = w₀ + s w₁ with
//! w₀ = M ẍ − g (eq. 2, the platform's own inertia and weight) and w₁ = −F_c **c** (eqs. 22–25;
//! zero while the tool does not cut), exactly the required wrench of [`Simulation`] at s = 1.
//! A sample is feasible when [`tensions::solve`] finds tensions within the bounds for w(1):
//! the same verdict as the full run, on the same wrench. While the tool cuts, the sample's
//! [capacity](super::capacity) s* says how many times the cut's force it could take.
//!
//! With `limits.motor_torque_max` the upper bounds are the full run's too: at each sample
//! τ_max,i = min(τ_max, (T_max − c_m β̇_i − I_p β̈_i)/r_p) (eq. 3), with β̈ as the run obtains
//! it (the backward difference of eq. 5 over the samples checked, zero at the first, or the
//! analytic one). They do not depend on s: the capacity scales the cut within them.
//!
//! [`Simulation`]: super::Simulation

use super::capacity::capacity;
use super::dynamics::{self, SpoolAcceleration};
use super::error::ModelError;
use super::kinematics::Wires;
use super::math::{Jacobian, PerWire, Vec2, Wrench};
use super::scenario::Params;
use super::tensions::{self, Bounds, SolveError, WireLimits};
use super::trajectory;

/// The verdict on one path at one specific energy.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PathCheck {
    /// Samples checked and, of those, samples where the tool cuts.
    pub samples: usize,
    pub cut_samples: usize,
    /// Every sample is feasible (tensions within the bounds balance the wrench).
    pub feasible: bool,
    /// The first infeasible sample's time (s).
    pub first_infeasible: Option<f64>,
    /// Infeasible samples.
    pub infeasible_samples: usize,
    /// The least capacity s* over the cutting samples (+∞ when the tool never cuts), the
    /// time of that sample and the tool tip there.
    pub least_capacity: f64,
    pub least_time: f64,
    pub least_tip: Vec2,
}

/// Checks `params`' planned path at the sample `times` with specific energy `u_t` (J/m³).
pub fn check_path<const N: usize>(
    params: &Params<N>,
    times: impl IntoIterator<Item = f64>,
    specific_energy: f64,
) -> Result<PathCheck, ModelError> {
    let mut out = PathCheck {
        samples: 0,
        cut_samples: 0,
        feasible: true,
        first_infeasible: None,
        infeasible_samples: 0,
        least_capacity: f64::INFINITY,
        least_time: f64::NAN,
        least_tip: Vec2::repeat(f64::NAN),
    };
    // (t, β̇) of the previous sample, for the backward difference of β̈.
    let mut last: Option<(f64, PerWire<N>)> = None;
    for t in times {
        let tip = params.path.at(t);
        let motion = trajectory::platform_motion(&params.tool, &tip);
        let wires = Wires::at(&params.machine, &motion.pose).ok_or(ModelError::ZeroLengthWire { t, wire: 0 })?;
        let contact = params.contact.contact(&tip, specific_energy);
        let w0 = dynamics::required_wrench(&params.machine, &motion.accel, &Wrench::zeros());
        let w1 = -contact.wrench();
        let w = dynamics::required_wrench(&params.machine, &motion.accel, &(contact.wrench() + Wrench::zeros()));
        let map = |e: SolveError| match e {
            SolveError::Singular { condition } => ModelError::Singular { t, condition },
            SolveError::IterationLimit => ModelError::SolverIterationLimit { t },
        };
        let j = &wires.jacobian;
        let (feasible, s) = match params.motor_torque_max {
            None => verdict(j, &w, &w0, &w1, &params.limits, contact.active),
            Some(torque_max) => {
                let speeds = dynamics::spool_speeds(&params.machine, &wires.length_rates(&motion.twist));
                let accels = match (params.spool_acceleration, last) {
                    (SpoolAcceleration::BackwardDifference, None) => PerWire::zeros(),
                    (SpoolAcceleration::BackwardDifference, Some((t0, s0))) => (speeds - s0) / (t - t0),
                    (SpoolAcceleration::Analytic, _) => -wires
                        .length_accelerations(&motion.twist, &motion.accel)
                        .component_div(&params.machine.spool_radius),
                };
                last = Some((t, speeds));
                let bound = dynamics::motor_tension_bound(&params.machine, torque_max, &speeds, &accels);
                let limits = WireLimits::with_upper(&params.limits, &bound);
                verdict(j, &w, &w0, &w1, &limits, contact.active)
            }
        }
        .map_err(map)?;
        out.samples += 1;
        if !feasible {
            out.feasible = false;
            out.infeasible_samples += 1;
            out.first_infeasible.get_or_insert(t);
        }
        if let Some(s) = s {
            out.cut_samples += 1;
            if s < out.least_capacity || out.least_time.is_nan() {
                out.least_capacity = s;
                out.least_time = t;
                out.least_tip = tip.pos;
            }
        }
    }
    Ok(out)
}

/// Whether tensions within `limits` balance `w`, and while the tool cuts the capacity s* for
/// w₀ + s w₁.
fn verdict<const N: usize, L: Bounds<N>>(
    j: &Jacobian<N>,
    w: &Wrench,
    w0: &Wrench,
    w1: &Wrench,
    limits: &L,
    cutting: bool,
) -> Result<(bool, Option<f64>), SolveError> {
    let feasible = tensions::solve(j, w, limits)?.feasible;
    let s = if cutting { Some(capacity(j, w0, w1, limits)?.capacity()) } else { None };
    Ok((feasible, s))
}
