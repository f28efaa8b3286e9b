//! The physics of the paper, free of FFI and I/O. [`Simulation`] advances one sample at a
//! time: [`Simulation::evaluate`] computes everything at time t from the tool path there,
//! and [`Simulation::commit`] makes that sample the history the next one differences against.

pub mod capacity;
pub mod cutting;
pub mod dynamics;
pub mod error;
pub mod geometry;
pub mod kinematics;
pub mod math;
pub mod pathcheck;
pub mod scenario;
pub mod stiffness;
pub mod tensions;
pub mod trajectory;
pub mod wire_rope;
pub mod workspace;
pub mod wrench;

pub use error::ModelError;
pub use scenario::{Params, Scenario};

use dynamics::SpoolAcceleration;
use kinematics::Wires;
use math::{PerWire, Vec2, Wrench};
use tensions::TensionSolution;
use trajectory::{PlatformMotion, ToolPath};
use wrench::Contact;

/// Everything computed at one sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Step<const N: usize> {
    pub time: f64,
    /// Tool tip C_2 and platform angle, with derivatives.
    pub tip: ToolPath,
    /// Platform pose, velocity and acceleration (eqs. 9, 11, 12).
    pub motion: PlatformMotion,
    pub lengths: PerWire<N>,
    pub length_rates: PerWire<N>,
    /// Spool angles β, speeds β̇ and accelerations β̈ (eqs. 4, 5).
    pub spool_angles: PerWire<N>,
    pub spool_speeds: PerWire<N>,
    pub spool_accels: PerWire<N>,
    pub contact: Contact,
    /// Additional external wrench from the caller.
    pub external: Wrench,
    /// The wrench the wires exert, M ẍ − g − W (eq. 24).
    pub required: Wrench,
    pub solution: TensionSolution<N>,
    /// With `limits.motor_torque_max`: the tension each motor can hold at this sample,
    /// (T_max − c_m β̇ − I_p β̈)/r_p (eq. 3, [`dynamics::motor_tension_bound`]); the solve's
    /// upper bound of wire i is min(τ_max, this) ([`Step::upper_bound`]).
    pub motor_bound: Option<PerWire<N>>,
    /// Motor torques T (eq. 3): what the drives must deliver.
    pub torques: PerWire<N>,
    /// The wrench the platform feels that the plan did not foresee: Jᵀτ_delivered − (M ẍ − g − W)
    /// with τ_delivered from the drive torques fed back ([`Feedback::drive_torques`]); without
    /// feedback, Jᵀτ − (M ẍ − g − W) for the tensions returned: zero where they balance it,
    /// the residual of bounded infeasible tensions ([`tensions::Infeasible::Bounded`]).
    pub unbalanced: Wrench,
    /// Largest tension so far, including this sample, with its wire and time.
    pub peak: Peak,
}

impl<const N: usize> Default for Step<N> {
    /// All zeros: a placeholder for [`Simulation::evaluate_into`] to fill.
    fn default() -> Self {
        let z = PerWire::<N>::zeros();
        Self {
            time: 0.0,
            tip: ToolPath::default(),
            motion: PlatformMotion::default(),
            lengths: z,
            length_rates: z,
            spool_angles: z,
            spool_speeds: z,
            spool_accels: z,
            contact: Contact::default(),
            external: Wrench::zeros(),
            required: Wrench::zeros(),
            solution: TensionSolution {
                tensions: z,
                particular: z,
                feasible: false,
                lambda: [0.0; N],
                interval: None,
                margin: 0.0,
                binding_wire: 0,
                violation: 0.0,
                unbalanced: Wrench::zeros(),
            },
            motor_bound: None,
            torques: z,
            unbalanced: Wrench::zeros(),
            peak: Peak::default(),
        }
    }
}

/// The bound a wire's margin is measured to ([`Step::binding_bound`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[repr(u8)]
pub enum BindingBound {
    /// 1: τ_min.
    TensionMin = 1,
    /// 2: the rope's τ_max (`limits.tension_max`).
    TensionMax = 2,
    /// 3: the motor's torque limit (`limits.motor_torque_max`), below τ_max there.
    MotorTorque = 3,
}

impl BindingBound {
    /// 1 τ_min, 2 τ_max, 3 the motor's torque (the FMU output `tensions.bindingBound`).
    pub const fn code(self) -> u8 {
        self as u8
    }

    /// The scenario keys' spelling: "tension_min", "tension_max" or "motor_torque_max".
    pub const fn name(self) -> &'static str {
        match self {
            Self::TensionMin => "tension_min",
            Self::TensionMax => "tension_max",
            Self::MotorTorque => "motor_torque_max",
        }
    }
}

impl<const N: usize> Step<N> {
    /// The upper tension bound of wire `i` at this sample: `limits.max`, or the motor's bound
    /// where that is lower ([`Step::motor_bound`]).
    pub fn upper_bound(&self, limits: &tensions::TensionLimits, i: usize) -> f64 {
        self.motor_bound.map_or(limits.max, |b| b[i].min(limits.max))
    }

    /// Wire `i`'s upper bound at this sample is the motor's (below the rope's τ_max).
    pub fn motor_limited(&self, limits: &tensions::TensionLimits, i: usize) -> bool {
        self.motor_bound.is_some_and(|b| b[i] < limits.max)
    }

    /// The least headroom to an upper bound, min_i (τ_max,i − τ_i) (negative where one is
    /// broken), its wire, and whose bound that is: the rope's τ_max or the motor's.
    pub fn upper_headroom(&self, limits: &tensions::TensionLimits) -> (f64, usize, BindingBound) {
        let mut best = (f64::INFINITY, 0);
        for (i, t) in self.solution.tensions.iter().enumerate() {
            let h = self.upper_bound(limits, i) - t;
            if h < best.0 {
                best = (h, i);
            }
        }
        let bound =
            if self.motor_limited(limits, best.1) { BindingBound::MotorTorque } else { BindingBound::TensionMax };
        (best.0, best.1, bound)
    }

    /// The bound that sets the margin: that of the binding wire nearest to (or furthest
    /// beyond) its tension, τ_min on a tie.
    pub fn binding_bound(&self, limits: &tensions::TensionLimits) -> BindingBound {
        let i = self.solution.binding_wire;
        let t = self.solution.tensions[i];
        if t - limits.min <= self.upper_bound(limits, i) - t {
            BindingBound::TensionMin
        } else if self.motor_limited(limits, i) {
            BindingBound::MotorTorque
        } else {
            BindingBound::TensionMax
        }
    }
}

/// What partner models feed back into a coupled run, beyond the tool path (inputs of the
/// FMU). The default is the plan: no depth deviation, drives delivering the demand exactly.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Feedback<const N: usize> {
    /// Δd: the chip is deeper than the tip's geometric depth by this much (m), from a
    /// vibration model; F_c = w_c (d + Δd) u_t, no cut where d + Δd ≤ 0.
    pub depth_deviation: f64,
    /// The motor torques the drives deliver (N·m), if fed back; they decide
    /// [`Step::unbalanced`], not the demanded torques.
    pub drive_torques: Option<PerWire<N>>,
}

/// All finite? (x − x is 0 for finite x and NaN otherwise, so one sum tells.)
#[inline]
#[allow(clippy::eq_op)]
fn finite(values: &[f64]) -> bool {
    finite_all(&[values], &[])
}

/// [`finite`] over every slice of `a` and `b`, with one comparison.
#[inline(always)]
#[allow(clippy::eq_op)]
fn finite_all(a: &[&[f64]], b: &[&[f64]]) -> bool {
    let sum = |s: &[&[f64]]| s.iter().fold(0.0, |acc, v| v.iter().fold(acc, |acc, v| acc + (v - v)));
    sum(a) + sum(b) == 0.0
}

/// The largest tension seen.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Peak {
    pub tension: f64,
    pub wire: usize,
    pub time: f64,
}

impl Default for Peak {
    fn default() -> Self {
        Self { tension: f64::NEG_INFINITY, wire: 0, time: 0.0 }
    }
}

/// What the next sample needs from the committed ones.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct History<const N: usize> {
    /// Samples committed so far.
    pub count: u64,
    pub last_time: f64,
    pub last_spool_speeds: PerWire<N>,
    /// Wire lengths at the first sample, where β = 0.
    pub initial_lengths: PerWire<N>,
    pub peak: Peak,
    /// The last two committed tips (newest first), for derivative estimates.
    pub tips: [(f64, Vec2, f64); 2],
}

impl<const N: usize> Default for History<N> {
    fn default() -> Self {
        Self {
            count: 0,
            last_time: 0.0,
            last_spool_speeds: PerWire::zeros(),
            initial_lengths: PerWire::zeros(),
            peak: Peak::default(),
            tips: [(0.0, Vec2::zeros(), 0.0); 2],
        }
    }
}

/// The model, stepped sample by sample.
#[derive(Clone, Debug, PartialEq)]
pub struct Simulation<const N: usize> {
    pub params: Params<N>,
    pub history: History<N>,
    /// The partner models' inputs for the next evaluations.
    pub feedback: Feedback<N>,
    /// `params.machine.body_attachments()` and the (radii, angles) it was computed from, so
    /// that a change to `params` is never answered from a stale cache.
    body: [Vec2; N],
    body_of: (PerWire<N>, PerWire<N>),
    /// `params.tool.tip_offset()` and the tool it was computed from, likewise.
    tip_offset: Vec2,
    tip_of: trajectory::Tool,
}

impl<const N: usize> Simulation<N> {
    pub fn new(params: Params<N>) -> Self {
        let _ = geometry::Machine::<N>::REDUNDANCY;
        let body = params.machine.body_attachments();
        let body_of = (params.machine.attach_radius, params.machine.attach_angle);
        let (tip_offset, tip_of) = (params.tool.tip_offset(), params.tool.clone());
        Self { params, history: History::default(), feedback: Feedback::default(), body, body_of, tip_offset, tip_of }
    }

    /// New parameters, the history kept: the next sample differences against the committed
    /// ones as before (the FMU's tunable parameters change between steps).
    pub fn set_params(&mut self, params: Params<N>) {
        let (history, feedback) = (self.history, self.feedback);
        *self = Self::new(params);
        (self.history, self.feedback) = (history, feedback);
    }

    /// The tool tip of the planned path (Section 3) at time `t`.
    pub fn planned_tip(&self, t: f64) -> ToolPath {
        self.params.path.at(t)
    }

    /// A tip at `pos`, φ = `phi` with velocity and acceleration estimated by backward
    /// differences over the last committed samples (second order once two exist).
    pub fn estimate_tip(&self, t: f64, pos: Vec2, phi: f64) -> ToolPath {
        let mut tip = ToolPath { pos, phi, ..ToolPath::default() };
        let h = &self.history;
        if h.count >= 1 && t > h.tips[0].0 {
            let (t1, p1, f1) = h.tips[0];
            let h1 = t - t1;
            let v = (pos - p1) / h1;
            let w = (phi - f1) / h1;
            tip.vel = v;
            tip.omega = w;
            if h.count >= 2 && t1 > h.tips[1].0 {
                let (t2, p2, f2) = h.tips[1];
                let h2 = t1 - t2;
                let (v2, w2) = ((p1 - p2) / h2, (f1 - f2) / h2);
                // Quadratic through the three samples, differentiated at t.
                let (ap, aw) = ((v - v2) / (h1 + h2), (w - w2) / (h1 + h2));
                tip.vel = v + ap * h1;
                tip.omega = w + aw * h1;
                tip.acc = ap * 2.0;
                tip.alpha = aw * 2.0;
            }
        }
        tip
    }

    /// Everything at time `t` for the tool tip `tip`, specific energy `u_t` (J/m³) and an
    /// additional external wrench on the platform.
    pub fn evaluate(
        &self,
        t: f64,
        tip: &ToolPath,
        specific_energy: f64,
        external: &Wrench,
    ) -> Result<Step<N>, ModelError> {
        let mut step = Step::default();
        self.evaluate_into(t, tip, specific_energy, external, &mut step)?;
        Ok(step)
    }

    /// [`Simulation::evaluate`] into `out`, which is left as it was on an error (saves
    /// copying the step for callers that keep it, such as the FMU).
    #[inline(always)]
    pub fn evaluate_into(
        &self,
        t: f64,
        tip: &ToolPath,
        specific_energy: f64,
        external: &Wrench,
        out: &mut Step<N>,
    ) -> Result<(), ModelError> {
        let p = &self.params;
        let h = &self.history;
        let (rot, rc, motion) = self.frame(t, tip)?;
        let mut fresh = None;
        let body = self.body_attachments(&mut fresh);
        let wires = Wires::with_attachments(&p.machine, body, &rot, &motion.pose)
            .ok_or_else(|| self.zero_length(t, body, &rot, &motion))?;
        let length_rates = wires.length_rates(&motion.twist);
        let contact = p.contact.contact_at(tip, &rc, specific_energy, self.feedback.depth_deviation);
        let required = dynamics::required_wrench(&p.machine, &motion.accel, &(contact.wrench() + external));
        if !finite(required.as_slice()) {
            return Err(ModelError::NonFiniteResult { t, what: "the wrench on the platform" });
        }
        let spool_speeds = dynamics::spool_speeds(&p.machine, &length_rates);
        let initial = if h.count == 0 { wires.lengths } else { h.initial_lengths };
        let spool_angles = dynamics::spool_angles(&p.machine, &wires.lengths, &initial);
        let spool_accels = match p.spool_acceleration {
            SpoolAcceleration::BackwardDifference if h.count == 0 => PerWire::zeros(),
            SpoolAcceleration::BackwardDifference => (spool_speeds - h.last_spool_speeds) / (t - h.last_time),
            SpoolAcceleration::Analytic => {
                -wires.length_accelerations(&motion.twist, &motion.accel).component_div(&p.machine.spool_radius)
            }
        };
        // β̇ and β̈ come from the kinematics: the motors' bound is known before the solve.
        let (solution, motor_bound) = match p.motor_torque_max {
            None => (
                tensions::solve_objective(&wires.jacobian, &required, &p.limits, p.objective, p.infeasible, p.rho),
                None,
            ),
            Some(t_max) => {
                let (s, bound) = self.solve_motor_limited(&wires, &required, t_max, &spool_speeds, &spool_accels);
                (s, Some(bound))
            }
        };
        let solution = solution.map_err(|e| match e {
            tensions::SolveError::Singular { condition } => ModelError::Singular { t, condition },
            tensions::SolveError::IterationLimit => ModelError::SolverIterationLimit { t },
        })?;
        let torques = dynamics::motor_torques(&p.machine, &solution.tensions, &spool_speeds, &spool_accels);
        let unbalanced = match &self.feedback.drive_torques {
            // Jᵀτ − w: what bounded infeasible tensions leave unbalanced (zero otherwise).
            None => Wrench::zeros() - solution.unbalanced,
            Some(delivered) => self.unbalanced(&wires, &required, delivered, &spool_speeds, &spool_accels),
        };
        let sol = &solution;
        let diagnostics = [
            sol.margin,
            sol.violation,
            sol.interval.map_or(0.0, |i| i.0.max(-f64::MAX)),
            sol.interval.map_or(0.0, |i| i.1.min(f64::MAX)),
        ];
        // One test for all of them (a sum of x − x), the message chosen only on failure.
        let primary = [solution.tensions.as_slice(), torques.as_slice()];
        let secondary = [
            &diagnostics[..],
            &sol.lambda[..N - 3],
            spool_accels.as_slice(),
            spool_angles.as_slice(),
            unbalanced.as_slice(),
        ];
        if !finite_all(&primary, &secondary) {
            let what = if finite_all(&primary, &[]) {
                "a tension diagnostic, spool quantity or unbalanced wrench"
            } else {
                "a wire tension or motor torque"
            };
            return Err(ModelError::NonFiniteResult { t, what });
        }
        let (wire, &tension) =
            solution.tensions.iter().enumerate().fold((0, &f64::NEG_INFINITY), |a, b| if b.1 > a.1 { b } else { a });
        let peak = if tension > h.peak.tension { Peak { tension, wire, time: t } } else { h.peak };
        *out = Step {
            time: t,
            tip: *tip,
            motion,
            lengths: wires.lengths,
            length_rates,
            spool_angles,
            spool_speeds,
            spool_accels,
            contact,
            external: *external,
            required,
            solution,
            motor_bound,
            torques,
            unbalanced,
            peak,
        };
        Ok(())
    }

    /// The solve with the motors' bounds: τ_max,i = min(τ_max, (T_max − c_m β̇_i − I_p β̈_i)/r_p)
    /// (eq. 3), and that motor bound (cold: only runs with `limits.motor_torque_max` take it).
    #[cold]
    #[inline(never)]
    fn solve_motor_limited(
        &self,
        wires: &Wires<N>,
        required: &Wrench,
        torque_max: f64,
        speeds: &PerWire<N>,
        accels: &PerWire<N>,
    ) -> (Result<TensionSolution<N>, tensions::SolveError>, PerWire<N>) {
        let p = &self.params;
        let bound = dynamics::motor_tension_bound(&p.machine, torque_max, speeds, accels);
        let limits = tensions::WireLimits::with_upper(&p.limits, &bound);
        (tensions::solve_objective(&wires.jacobian, required, &limits, p.objective, p.infeasible, p.rho), bound)
    }

    /// Jᵀτ_delivered − w_required for drive torques `delivered` (cold: only coupled runs with
    /// drive feedback take it).
    #[cold]
    #[inline(never)]
    fn unbalanced(
        &self,
        wires: &Wires<N>,
        required: &Wrench,
        delivered: &PerWire<N>,
        speeds: &PerWire<N>,
        accels: &PerWire<N>,
    ) -> Wrench {
        let tau = dynamics::delivered_tensions(&self.params.machine, delivered, speeds, accels);
        wires.jacobian.transpose() * tau - required
    }

    /// Makes `step` the latest sample of the history.
    pub fn commit(&mut self, step: &Step<N>) {
        let h = &mut self.history;
        if h.count == 0 {
            h.initial_lengths = step.lengths;
        }
        h.count = h.count.saturating_add(1);
        h.last_time = step.time;
        h.last_spool_speeds = step.spool_speeds;
        h.peak = step.peak;
        h.tips = [(step.time, step.tip.pos, step.tip.phi), h.tips[0]];
    }

    /// Commits the sample at `t` for `tip` without resolving its tensions: the history needs
    /// only kinematics (β̇ for eq. 5, lengths, the tip for derivative estimates). The peak
    /// keeps the samples that were evaluated in full. The wires' lengths and rates come
    /// without the Jacobian's other uses ([`Wires::lengths_and_rates`]): the same values as
    /// [`Simulation::evaluate`]'s, for less work.
    pub fn commit_kinematics(&mut self, t: f64, tip: &ToolPath) -> Result<(), ModelError> {
        let (rot, _, motion) = self.frame(t, tip)?;
        let mut fresh = None;
        let body = self.body_attachments(&mut fresh);
        let m = &self.params.machine;
        let (lengths, rates) = Wires::lengths_and_rates(m, body, &rot, &motion.pose, &motion.twist)
            .ok_or_else(|| self.zero_length(t, body, &rot, &motion))?;
        let speeds = dynamics::spool_speeds(m, &rates);
        if !(finite(speeds.as_slice()) && finite(lengths.as_slice())) {
            return Err(ModelError::NonFiniteResult { t, what: "a wire length or spool speed" });
        }
        let h = &mut self.history;
        if h.count == 0 {
            h.initial_lengths = lengths;
        }
        h.count = h.count.saturating_add(1);
        h.last_time = t;
        h.last_spool_speeds = speeds;
        h.tips = [(t, tip.pos, tip.phi), h.tips[0]];
        Ok(())
    }

    /// The sample's time check, R(φ), r_C2/P in the base frame and the platform motion
    /// (eqs. 9–12). One rotation R(φ) serves the tool, the wires (eq. 1) and, through r_C2/P,
    /// the contact (eq. 25).
    #[inline(always)]
    fn frame(&self, t: f64, tip: &ToolPath) -> Result<(nalgebra::Rotation2<f64>, Vec2, PlatformMotion), ModelError> {
        let h = &self.history;
        if h.count > 0 && !(t > h.last_time) {
            return Err(ModelError::TimeNotIncreasing { t, last: h.last_time });
        }
        let p = &self.params;
        let rot = nalgebra::Rotation2::new(tip.phi);
        let offset = if p.tool == self.tip_of { self.tip_offset } else { p.tool.tip_offset() };
        let rc = rot * offset;
        Ok((rot, rc, trajectory::platform_motion_from(&rc, tip)))
    }

    /// The attachments r_Bi/P in the platform frame: the cached ones while the parameters
    /// they came from are unchanged (by reference: they are not copied), else computed
    /// into `fresh`.
    #[inline(always)]
    fn body_attachments<'a>(&'a self, fresh: &'a mut Option<[Vec2; N]>) -> &'a [Vec2; N] {
        let m = &self.params.machine;
        if (m.attach_radius, m.attach_angle) == self.body_of { &self.body } else { fresh.insert(m.body_attachments()) }
    }

    /// The error for a pose where some wire has zero length, naming the first such wire.
    fn zero_length(
        &self,
        t: f64,
        body: &[Vec2; N],
        rot: &nalgebra::Rotation2<f64>,
        motion: &PlatformMotion,
    ) -> ModelError {
        let p = Vec2::new(motion.pose.x, motion.pose.y);
        let wire = (0..N)
            .find(|&i| (self.params.machine.anchors[i] - p - rot * body[i]).norm() <= kinematics::MIN_WIRE_LENGTH)
            .unwrap_or(0);
        ModelError::ZeroLengthWire { t, wire }
    }

    /// Forgets the history: the next sample is a first one again.
    pub fn reset(&mut self) {
        self.history = History::default();
    }
}

impl Simulation<4> {
    /// The paper's Section 3 scenario.
    pub fn paper() -> Self {
        Self::new(Scenario::default().params().expect("the default scenario is valid (tested)"))
    }
}

#[cfg(test)]
mod tests {
    use super::{finite, finite_all};

    #[test]
    fn one_sum_finds_any_non_finite_value_in_either_group() {
        let ok: &[f64] = &[1.0, -2.5e300, 0.0, f64::MIN_POSITIVE];
        assert!(finite(ok) && finite_all(&[ok, ok], &[ok]));
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let b: &[f64] = &[3.0, bad];
            assert!(!finite(b));
            assert!(!finite_all(&[ok, b], &[ok]), "{bad} in the first group");
            assert!(!finite_all(&[ok], &[ok, b]), "{bad} in the second group");
        }
        // +∞ and −∞ in different slices do not cancel: ∞ − ∞ is NaN in each term.
        assert!(!finite_all(&[&[f64::INFINITY]], &[&[f64::NEG_INFINITY]]));
    }
}
