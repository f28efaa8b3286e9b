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
//! [`Simulation`]: super::Simulation

use super::capacity::capacity;
use super::dynamics;
use super::error::ModelError;
use super::kinematics::Wires;
use super::math::{Vec2, Wrench};
use super::scenario::Params;
use super::tensions;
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
    for t in times {
        let tip = params.path.at(t);
        let motion = trajectory::platform_motion(&params.tool, &tip);
        let wires = Wires::at(&params.machine, &motion.pose).ok_or(ModelError::ZeroLengthWire { t, wire: 0 })?;
        let contact = params.contact.contact(&tip, specific_energy);
        let w0 = dynamics::required_wrench(&params.machine, &motion.accel, &Wrench::zeros());
        let w1 = -contact.wrench();
        let w = dynamics::required_wrench(&params.machine, &motion.accel, &(contact.wrench() + Wrench::zeros()));
        let map = |e: tensions::SolveError| match e {
            tensions::SolveError::Singular { condition } => ModelError::Singular { t, condition },
            tensions::SolveError::IterationLimit => ModelError::SolverIterationLimit { t },
        };
        let feasible = tensions::solve(&wires.jacobian, &w, &params.limits).map_err(map)?.feasible;
        out.samples += 1;
        if !feasible {
            out.feasible = false;
            out.infeasible_samples += 1;
            out.first_infeasible.get_or_insert(t);
        }
        if contact.active {
            out.cut_samples += 1;
            let s = capacity(&wires.jacobian, &w0, &w1, &params.limits).map_err(map)?.capacity();
            if s < out.least_capacity || out.least_time.is_nan() {
                out.least_capacity = s;
                out.least_time = t;
                out.least_tip = tip.pos;
            }
        }
    }
    Ok(out)
}
