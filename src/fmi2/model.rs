//! CableCut as a [`fmi2_export::Model`]: the FMU's parameters, inputs and outputs mapped onto
//! [`crate::model`], one `match` per type from the table's keys to the model's fields.

use std::cell::Cell;
use std::ffi::{CStr, CString};
use std::sync::LazyLock;

use fmi2_export::model::no_value;
use fmi2_export::types::fmi2Status;
use fmi2_export::variables::{Variables, fmi_name};
use fmi2_export::{Context, Experiment, Failure, Info, Model, Outcome, StateReader, StateWriter, States};

pub use super::variables::Input;
use super::variables::{Input as In, Key, UNITS, Variable, WIRES, table};
use crate::model::cutting::MATERIALS;
use crate::model::math::PerWire;
use crate::model::math::{Vec2, Wrench};
use crate::model::scenario::{Degrees, InfeasibleSpec, ObjectiveSpec, SpoolAccelerationSpec};
use crate::model::stiffness::{self, Analysis};
use crate::model::tensions::TensionLimits;
use crate::model::trajectory::ToolPath;
use crate::model::wire_rope::{Catalogue, Family, required_breaking_strength};
use crate::model::{Feedback, ModelError, Peak, Scenario, Simulation, Step};

/// The one place model errors become FMI statuses. Errors of a step's physics (a pose the
/// wires cannot hold, a result that overflowed) discard the step; the rest are errors.
pub fn model_failure(e: &ModelError) -> Failure {
    match e {
        ModelError::ZeroLengthWire { .. }
        | ModelError::Singular { .. }
        | ModelError::NonFiniteResult { .. }
        | ModelError::SolverIterationLimit { .. } => Failure::discard(e.to_string()),
        ModelError::InvalidParameter { .. }
        | ModelError::NonFiniteInput { .. }
        | ModelError::TimeNotIncreasing { .. } => Failure::error(e.to_string()),
    }
}

/// Where the tool path comes from (parameter `path.source`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PathSource {
    Planned = 0,
    Inputs = 1,
    Estimated = 2,
}

/// The Real inputs as the host set them, one element per input variable ([`Input`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inputs(pub [f64; Input::COUNT]);

impl Inputs {
    #[inline]
    pub fn get(&self, i: Input) -> f64 {
        self.0[i as usize]
    }

    /// The tool path (`toolPath.*`).
    #[inline]
    pub fn tip(&self) -> ToolPath {
        use Input::*;
        let a = |i| self.get(i);
        ToolPath {
            pos: Vec2::new(a(TipX), a(TipY)),
            phi: a(TipPhi),
            vel: Vec2::new(a(TipVx), a(TipVy)),
            omega: a(TipOmega),
            acc: Vec2::new(a(TipAx), a(TipAy)),
            alpha: a(TipAlpha),
        }
    }

    /// u_t in J/m³: its one home in the FMU.
    #[inline]
    pub fn specific_energy(&self) -> f64 {
        self.get(Input::SpecificEnergy)
    }

    /// The additional external wrench (`externalWrench.*`).
    #[inline]
    pub fn external(&self) -> Wrench {
        Wrench::new(self.get(Input::ExtFx), self.get(Input::ExtFy), self.get(Input::ExtMz))
    }
}

/// FMU parameters that are not part of the model's scenario.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FmuParams {
    pub path_source: PathSource,
    /// `drive.feedback`: the delivered drive torques are inputs.
    pub drive_feedback: bool,
    /// 0: custom; k: MATERIALS[k − 1].
    pub material: i32,
    pub stop_on_infeasible: bool,
}

/// What every instance reads and none changes: the variable table, the rope catalogue and the
/// rope names GetString hands out. Built once per process, at the first use.
struct Shared {
    table: Variables<Key>,
    catalogue: Catalogue,
    rope_names: Vec<CString>,
    no_rope: CString,
}

static SHARED: LazyLock<Shared> = LazyLock::new(|| {
    let catalogue = Catalogue::builtin();
    Shared {
        table: Variables::new(table()),
        rope_names: catalogue.ropes.iter().map(|r| CString::new(r.describe()).unwrap_or_default()).collect(),
        catalogue,
        no_rope: CString::new("none suffices").unwrap_or_default(),
    }
});

/// The GUID of modelDescription/modelDescription.xml, compiled in by build.rs.
pub const GUID: &str = env!("CABLECUT_GUID");

static INFO: Info = Info {
    identifier: "CableCut",
    name: "CableCut",
    description: "Planar 4-wire parallel manipulator machining an oblique cut (Agahi & Notash): platform trajectory, Merchant cutting forces, least-norm wire tensions within bounds, motor torques, wire rope recommendation",
    author: "cablecut",
    version: env!("CARGO_PKG_VERSION"),
    guid: GUID,
    log_categories: [
        "cut start and end, tension feasibility changes, initialization",
        "fmi2Warning: infeasible tensions, specific energy outside the material's range",
        "fmi2Discard: a step that cannot be completed",
        "fmi2Error: illegal calls, bad arguments, invalid parameters",
        "fmi2Fatal: internal failure; the instance is unusable",
    ],
    units: &UNITS,
    // The paper's Section 3 run (the default scenario's simulation.end_time and dt; tested).
    experiment: Experiment { start: 0.0, stop: 10.0, step: 0.01 },
    state_magic: *b"CABLECUT",
    state_version: 2,
    documentation: DOCUMENTATION,
    no_input_derivatives: "; use path.source = 1 and the toolPath derivative inputs",
};

const DOCUMENTATION: &str = "<p>FMI 2.0 Co-Simulation FMU of a planar 4-wire parallel manipulator machining an oblique cut, after Agahi &amp; Notash, <i>Redundancy Resolution of Wire-Actuated Parallel Manipulators Considering Contact Forces in Machining Applications</i>. Equation numbers refer to that paper. With no inputs set it runs the paper's Section 3 scenario (0 to 10 s).</p>
<h2>Usage</h2>
<pre>pip install fmpy
fmpy simulate CableCut.fmu --output-interval 0.01 --output-variables wire[1].tension wire[2].tension wire[3].tension wire[4].tension</pre>
<pre>from fmpy import simulate_fmu
r = simulate_fmu('CableCut.fmu', output_interval=0.01)
print(r['wire[2].tension'].max())   # about 2.16e4 N</pre>
<h2>Timing of inputs and outputs</h2>
<p>Outputs read at a communication point reflect the inputs in force there: after <code>fmi2SetReal</code> on inputs, <code>fmi2GetReal</code> returns outputs for the new inputs at the same time. Over a step the inputs are held; with <code>path.source</code> = 1 the pose at the step's end is extrapolated from the given derivatives (2: from derivatives estimated over the previous communication points). Hosts that read outputs right after <code>fmi2DoStep</code>, before setting the next inputs, see the extrapolated values.</p>
<p>Motor torques use the spool acceleration of eq. (5), a backward difference over the communication step, unless <code>spool.accelerationMethod</code> = 1.</p>
";

/// The FMU's model: the scenario and FMU parameters, the inputs, the simulation (which keeps
/// the history) and the outputs at the current communication point.
#[derive(Clone)]
pub struct CableCut {
    pub scenario: Scenario,
    pub fmu: FmuParams,
    pub inputs: Inputs,
    /// The tip in force after a step, extrapolated from the step's start, until inputs are set.
    pub extrapolated: Option<ToolPath>,
    /// The model; its parameters are the scenario's while `params_current`.
    pub sim: Simulation<WIRES>,
    params_current: bool,
    was_feasible: bool,
    was_cutting: bool,
    energy_warned: bool,
    shared: &'static Shared,
    /// Double buffer: `steps[front]` is current when `has_outputs`; a step is computed into
    /// the other one and becomes current by flipping `front`, so no step is ever copied.
    /// (A bool, so that indexing needs no bounds check.)
    /// Valid unless `dirty`.
    steps: Box<[Step<WIRES>; 2]>,
    front: bool,
    has_outputs: bool,
    dirty: bool,
    /// [`CableCut::analysis`] of `steps[front]`, once computed.
    analysis: Cell<Option<Analysis>>,
}

impl Model for CableCut {
    type Key = Key;

    fn info() -> &'static Info {
        &INFO
    }

    fn variables() -> &'static Variables<Key> {
        &SHARED.table
    }

    /// The Section 3 scenario as the FMU's start values.
    fn new() -> Self {
        let scenario = Scenario::default();
        let sim = Simulation::<WIRES>::new(scenario.params().expect("the default scenario is valid (tested)"));
        let start = sim.planned_tip(scenario.trajectory.start_time);
        let mut inputs = Inputs([0.0; Input::COUNT]);
        for (i, v) in [
            (Input::TipX, start.pos.x),
            (Input::TipY, start.pos.y),
            (Input::TipPhi, start.phi),
            (Input::SpecificEnergy, scenario.specific_energy().expect("default energy is valid")),
        ] {
            inputs.0[i as usize] = v;
        }
        Self {
            scenario,
            fmu: FmuParams {
                path_source: PathSource::Planned,
                drive_feedback: false,
                material: 1,
                stop_on_infeasible: false,
            },
            inputs,
            extrapolated: None,
            sim,
            params_current: true,
            was_feasible: true,
            was_cutting: false,
            energy_warned: false,
            shared: &SHARED,
            steps: Box::new([Step::default(), Step::default()]),
            front: false,
            has_outputs: false,
            dirty: true,
            analysis: Cell::new(None),
        }
    }

    fn update_outputs(&mut self, cx: &Context) -> Result<(), Failure> {
        let stale = self.dirty || !self.params_current;
        let live = cx.state == States::STEP_COMPLETE || cx.state == States::INITIALIZATION_MODE;
        // In Error and StepFailed the last outputs stay readable as they are.
        if (stale && live) || !self.has_outputs {
            self.refresh(cx)?;
        }
        Ok(())
    }

    #[inline]
    fn get_real(&self, var: &Variable) -> Option<f64> {
        use Key::*;
        // Outputs first: they are what a host reads every step.
        if let Some(v) = self.output_real(var.key) {
            return Some(v);
        }
        let s = &self.scenario;
        Some(match var.key {
            AnchorX(k) => s.machine.anchors[k][0],
            AnchorY(k) => s.machine.anchors[k][1],
            AttachRadius(k) => s.machine.attachment_radius.get(k),
            AttachAngle(k) => s.machine.attachment_angles_deg[k].rad,
            PlatformMass => s.platform.mass,
            PlatformInertia => s.platform.inertia,
            SpoolRadius(k) => s.spools.radius.get(k),
            SpoolInertia(k) => s.spools.inertia.get(k),
            SpoolDamping(k) => s.spools.damping.get(k),
            Gravity => s.machine.gravity,
            ToolMountRadius => s.tool.mount_radius,
            ToolMountAngle => s.tool.mount_angle_deg.rad,
            ToolLength => s.tool.length,
            ToolAngle => s.tool.angle_deg.rad,
            W1X => s.workpiece.w1[0],
            W1Y => s.workpiece.w1[1],
            W2X => s.workpiece.w2[0],
            W2Y => s.workpiece.w2[1],
            CutDepth => s.cut.depth,
            CutWidth => s.cut.width,
            CutApproach => s.cut.approach,
            CutRetract => s.cut.retract,
            Friction => s.cut.friction,
            RakeAngle => s.cut.rake_angle_deg.rad,
            PathStart => s.trajectory.start_time,
            PathDuration => s.trajectory.duration,
            PathPhiStart => s.trajectory.phi_start_deg.rad,
            PathPhiEnd => s.trajectory.phi_end_deg.rad,
            TensionMin => s.limits.tension_min,
            TensionMax => s.limits.tension_max,
            SafetyFactor => s.limits.safety_factor,
            MotorTorqueMax => s.limits.motor_torque_max.unwrap_or(0.0),
            // As set (validated at initialization), else the installed rope's.
            AxialRigidity => s.wire.axial_rigidity.or_else(|| s.axial_rigidity().ok())?,
            Input(i) => self.inputs.get(i),
            _ => return None,
        })
    }

    #[inline]
    fn set_real(&mut self, var: &Variable, v: f64, cx: &Context) -> Result<(), Failure> {
        use Key::*;
        if let Input(i) = var.key {
            // The path of every step: a store.
            if i == In::SpecificEnergy && v != self.inputs.get(i) {
                self.energy_warned = false;
            }
            self.inputs.0[i as usize] = v;
            self.extrapolated = None;
            self.dirty = true;
            return Ok(());
        }
        let before = self.tunable_guard(cx);
        let n = WIRES;
        let s = &mut self.scenario;
        match var.key {
            AnchorX(k) => s.machine.anchors[k][0] = v,
            AnchorY(k) => s.machine.anchors[k][1] = v,
            AttachRadius(k) => s.machine.attachment_radius.set(k, n, v),
            AttachAngle(k) => s.machine.attachment_angles_deg[k] = Degrees::from_rad(v),
            PlatformMass => s.platform.mass = v,
            PlatformInertia => s.platform.inertia = v,
            SpoolRadius(k) => s.spools.radius.set(k, n, v),
            SpoolInertia(k) => s.spools.inertia.set(k, n, v),
            SpoolDamping(k) => s.spools.damping.set(k, n, v),
            Gravity => s.machine.gravity = v,
            ToolMountRadius => s.tool.mount_radius = v,
            ToolMountAngle => s.tool.mount_angle_deg = Degrees::from_rad(v),
            ToolLength => s.tool.length = v,
            ToolAngle => s.tool.angle_deg = Degrees::from_rad(v),
            W1X => s.workpiece.w1[0] = v,
            W1Y => s.workpiece.w1[1] = v,
            W2X => s.workpiece.w2[0] = v,
            W2Y => s.workpiece.w2[1] = v,
            CutDepth => s.cut.depth = v,
            CutWidth => s.cut.width = v,
            CutApproach => s.cut.approach = v,
            CutRetract => s.cut.retract = v,
            Friction => s.cut.friction = v,
            RakeAngle => s.cut.rake_angle_deg = Degrees::from_rad(v),
            PathStart => s.trajectory.start_time = v,
            PathDuration => s.trajectory.duration = v,
            PathPhiStart => s.trajectory.phi_start_deg = Degrees::from_rad(v),
            PathPhiEnd => s.trajectory.phi_end_deg = Degrees::from_rad(v),
            TensionMin => s.limits.tension_min = v,
            TensionMax => s.limits.tension_max = v,
            SafetyFactor => s.limits.safety_factor = v,
            MotorTorqueMax => s.limits.motor_torque_max = (v > 0.0).then_some(v),
            AxialRigidity => (s.wire.axial_rigidity, s.wire.installed) = (Some(v), None),
            _ => return Err(no_value(var)),
        }
        self.parameter_changed(var, before)
    }

    fn get_integer(&self, var: &Variable) -> Option<i32> {
        Some(match var.key {
            Key::Material => self.fmu.material,
            Key::PathSource => self.fmu.path_source as i32,
            Key::WireFamily => match self.scenario.wire.family {
                Family::Any => 0,
                Family::Galvanized => 1,
                Family::Stainless => 2,
            },
            Key::SpoolAccelMethod => match self.scenario.simulation.spool_acceleration {
                SpoolAccelerationSpec::BackwardDifference => 0,
                SpoolAccelerationSpec::Analytic => 1,
            },
            Key::InfeasibleMode => match self.scenario.limits.infeasible {
                InfeasibleSpec::Bounded => 0,
                InfeasibleSpec::Balanced => 1,
            },
            Key::TensionObjective => match self.scenario.limits.objective {
                ObjectiveSpec::LeastNorm => 0,
                ObjectiveSpec::MaxMargin => 1,
                ObjectiveSpec::MinMax => 2,
            },
            Key::BindingWire => self.output().solution.binding_wire as i32 + 1,
            Key::PeakWire => self.output().peak.wire as i32 + 1,
            Key::BindingBound => i32::from(self.output().binding_bound(&self.sim.params.limits).code()),
            _ => return None,
        })
    }

    /// `v` is within the row's range (the layer checks it).
    fn set_integer(&mut self, var: &Variable, v: i32, cx: &Context) -> Result<(), Failure> {
        let before = self.tunable_guard(cx);
        let k = v as usize;
        match var.key {
            Key::Material => {
                self.fmu.material = v;
                self.energy_warned = false;
            }
            Key::PathSource => {
                self.fmu.path_source = [PathSource::Planned, PathSource::Inputs, PathSource::Estimated][k];
                self.extrapolated = None;
            }
            Key::WireFamily => self.scenario.wire.family = [Family::Any, Family::Galvanized, Family::Stainless][k],
            Key::SpoolAccelMethod => {
                self.scenario.simulation.spool_acceleration =
                    [SpoolAccelerationSpec::BackwardDifference, SpoolAccelerationSpec::Analytic][k]
            }
            Key::InfeasibleMode => {
                self.scenario.limits.infeasible = [InfeasibleSpec::Bounded, InfeasibleSpec::Balanced][k]
            }
            Key::TensionObjective => {
                self.scenario.limits.objective =
                    [ObjectiveSpec::LeastNorm, ObjectiveSpec::MaxMargin, ObjectiveSpec::MinMax][k]
            }
            _ => return Err(no_value(var)),
        }
        self.parameter_changed(var, before)
    }

    fn get_boolean(&self, var: &Variable) -> Option<bool> {
        Some(match var.key {
            Key::DullTool => self.scenario.material.dull_tool,
            Key::StopOnInfeasible => self.fmu.stop_on_infeasible,
            Key::DriveFeedback => self.fmu.drive_feedback,
            Key::CutActive => self.output().contact.active,
            Key::Feasible => self.output().solution.feasible,
            Key::MotorLimited(k) => self.output().motor_limited(&self.sim.params.limits, k),
            _ => return None,
        })
    }

    fn set_boolean(&mut self, var: &Variable, v: bool, cx: &Context) -> Result<(), Failure> {
        let before = self.tunable_guard(cx);
        match var.key {
            Key::DullTool => self.scenario.material.dull_tool = v,
            Key::StopOnInfeasible => self.fmu.stop_on_infeasible = v,
            Key::DriveFeedback => self.fmu.drive_feedback = v,
            _ => return Err(no_value(var)),
        }
        self.parameter_changed(var, before)
    }

    fn get_string(&self, var: &Variable) -> Option<&CStr> {
        match var.key {
            Key::RecommendedWire => {
                let need = self.required_strength();
                let cat = &self.shared.catalogue;
                let index = cat
                    .select(need, self.scenario.wire.family)
                    .and_then(|r| cat.ropes.iter().position(|x| std::ptr::eq(x, r)));
                Some(match index {
                    Some(i) => &self.shared.rope_names[i],
                    None => &self.shared.no_rope,
                })
            }
            _ => None,
        }
    }

    fn initialize(&mut self, cx: &Context) -> Outcome {
        self.refresh(cx)
    }

    /// Inputs held over the step, outputs at tc + h.
    fn do_step(&mut self, tc: f64, h: f64, cx: &Context) -> Outcome {
        let t = cx.time;
        let t1 = tc + h;
        // The history before this step, to fall back to if the step fails.
        let saved = self.sim.history;
        // The step starts from the outputs in force at `t` (which matches `tc`). If inputs or
        // parameters changed since they were computed and nobody read them, only the
        // kinematics at `t` are committed: the tensions there were never observed.
        let mut status = fmi2Status::fmi2OK;
        let tip0 = if self.dirty && self.params_current {
            let tip0 = self.tip_now(t);
            if !tip0.is_finite() {
                return Err(Failure::discard(format!("t = {t} s: the tool path is not finite")));
            }
            // The stale outputs at `t` were observable (read after the last step): keep their peak.
            if self.has_outputs {
                self.sim.history.peak = self.output().peak;
            }
            if let Err(e) = self.sim.commit_kinematics(t, &tip0) {
                self.sim.history = saved;
                return Err(model_failure(&e));
            }
            status = self.energy_check(cx);
            tip0
        } else {
            // Here the outputs at `t` are current unless the parameters changed.
            if !self.params_current {
                status = status.max(self.refresh(cx)?);
            }
            let step0 = &self.steps[usize::from(self.front)];
            self.sim.commit(step0);
            step0.tip
        };
        let tip = match self.fmu.path_source {
            PathSource::Planned => self.sim.planned_tip(t1),
            _ => tip0.extrapolate(h),
        };
        self.feed();
        let (inputs, back) = (&self.inputs, usize::from(!self.front));
        let result =
            self.sim.evaluate_into(t1, &tip, inputs.specific_energy(), &inputs.external(), &mut self.steps[back]);
        if let Err(e) = result {
            self.sim.history = saved;
            return Err(model_failure(&e));
        }
        if !self.steps[back].solution.feasible && self.fmu.stop_on_infeasible {
            self.sim.history = saved;
            return Err(Failure::discard(infeasible_text(&self.steps[back], &self.sim.params.limits)));
        }
        self.extrapolated = if self.fmu.path_source == PathSource::Planned { None } else { Some(tip) };
        self.front = !self.front;
        self.analysis.set(None);
        self.has_outputs = true;
        self.dirty = false;
        Ok(status.max(self.report_changes(cx)))
    }

    /// The state beyond the table's parameters and inputs: the extrapolated tip, the
    /// model's history and the flags of what was reported.
    fn save(&self, w: &mut StateWriter) {
        w.bool(self.extrapolated.is_some());
        w.f64s(&tip_values(&self.extrapolated.unwrap_or_default()));
        let h = &self.sim.history;
        w.u64(h.count);
        w.f64(h.last_time);
        w.f64s(h.last_spool_speeds.as_slice());
        w.f64s(h.initial_lengths.as_slice());
        w.f64(h.peak.tension);
        w.u64(h.peak.wire as u64);
        w.f64(h.peak.time);
        for (t, pos, phi) in h.tips {
            w.f64s(&[t, pos.x, pos.y, phi]);
        }
        for b in [self.was_feasible, self.was_cutting, self.energy_warned] {
            w.bool(b);
        }
    }

    fn load(&mut self, r: &mut StateReader) -> Result<(), String> {
        let has_tip = r.bool()?;
        let mut v = [0.0; 9];
        r.finites(&mut v, "a tool path value")?;
        self.extrapolated = has_tip.then(|| ToolPath {
            pos: Vec2::new(v[0], v[1]),
            vel: Vec2::new(v[2], v[3]),
            acc: Vec2::new(v[4], v[5]),
            phi: v[6],
            omega: v[7],
            alpha: v[8],
        });
        let h = &mut self.sim.history;
        h.count = r.u64()?;
        h.last_time = r.finite("last time")?;
        r.finites(h.last_spool_speeds.as_mut_slice(), "a spool speed")?;
        r.finites(h.initial_lengths.as_mut_slice(), "an initial wire length")?;
        let tension = r.f64("peak tension")?;
        let wire = r.u64()? as usize;
        let time = r.finite("peak time")?;
        if wire >= WIRES || tension == f64::INFINITY {
            return Err(format!("invalid peak (wire {wire}, tension {tension})"));
        }
        h.peak = Peak { tension, wire, time };
        for k in 0..2 {
            let mut x = [0.0; 4];
            r.finites(&mut x, "a tip time or position")?;
            h.tips[k] = (x[0], Vec2::new(x[1], x[2]), x[3]);
        }
        self.was_feasible = r.bool()?;
        self.was_cutting = r.bool()?;
        self.energy_warned = r.bool()?;
        self.has_outputs = false;
        self.dirty = true;
        Ok(())
    }
}

/// A tool path as the nine values the state bytes hold.
fn tip_values(t: &ToolPath) -> [f64; 9] {
    [t.pos.x, t.pos.y, t.vel.x, t.vel.y, t.acc.x, t.acc.y, t.phi, t.omega, t.alpha]
}

impl CableCut {
    /// Between steps, a tunable parameter must leave a valid scenario: the old one to fall
    /// back to.
    fn tunable_guard(&self, cx: &Context) -> Option<Scenario> {
        (cx.state == States::STEP_COMPLETE).then(|| self.scenario.clone())
    }

    /// After a parameter is set: the model is rebuilt from the scenario when next needed. A
    /// tunable parameter that makes the scenario invalid is refused and the old value kept.
    fn parameter_changed(&mut self, var: &Variable, before: Option<Scenario>) -> Result<(), Failure> {
        if let Some(old) = before {
            if let Err(e) = self.scenario.params::<WIRES>() {
                self.scenario = old;
                return Err(Failure::error(format!("{} refused: {}", var.name, self.describe(&e))));
            }
        }
        self.params_current = false;
        self.dirty = true;
        Ok(())
    }

    /// A scenario error in FMI terms: "invalid parameter spool[2].radius: …".
    fn describe(&self, e: &ModelError) -> String {
        match e {
            ModelError::InvalidParameter { name, reason } => {
                format!("invalid parameter {}: {reason}", fmi_name(&self.shared.table, name))
            }
            e => e.to_string(),
        }
    }

    /// Recomputes the outputs at `cx.time` if anything changed since.
    fn refresh(&mut self, cx: &Context) -> Outcome {
        if !self.params_current {
            let params = self.scenario.params::<WIRES>().map_err(|e| Failure::error(self.describe(&e)))?;
            self.sim.set_params(params);
            self.params_current = true;
            self.dirty = true;
        }
        if !self.dirty {
            return Ok(fmi2Status::fmi2OK);
        }
        let tip = self.tip_now(cx.time);
        self.feed();
        let (inputs, back) = (&self.inputs, usize::from(!self.front));
        self.sim
            .evaluate_into(cx.time, &tip, inputs.specific_energy(), &inputs.external(), &mut self.steps[back])
            .map_err(|e| model_failure(&e))?;
        self.front = !self.front;
        self.analysis.set(None);
        self.has_outputs = true;
        self.dirty = false;
        Ok(self.energy_check(cx))
    }

    /// Hands the partner models' inputs to the model before it evaluates a sample.
    #[inline]
    fn feed(&mut self) {
        let i = &self.inputs;
        self.sim.feedback = Feedback {
            depth_deviation: i.get(In::DepthDeviation),
            drive_torques: self.fmu.drive_feedback.then(|| PerWire::from_fn(|k, _| i.get(In::DRIVE_TORQUES[k]))),
        };
    }

    /// The tool path in force at `t`.
    fn tip_now(&self, t: f64) -> ToolPath {
        match (self.fmu.path_source, self.extrapolated) {
            (PathSource::Planned, _) => self.sim.planned_tip(t),
            (_, Some(tip)) => tip,
            (PathSource::Inputs, None) => self.inputs.tip(),
            (PathSource::Estimated, None) => {
                let tip = self.inputs.tip();
                self.sim.estimate_tip(t, tip.pos, tip.phi)
            }
        }
    }

    /// Warns once when the specific energy leaves the chosen material's Table 1 range.
    #[inline]
    fn energy_check(&mut self, cx: &Context) -> fmi2Status {
        let Some(m) = (self.fmu.material >= 1).then(|| MATERIALS.get(self.fmu.material as usize - 1)).flatten() else {
            return fmi2Status::fmi2OK;
        };
        let u = self.inputs.specific_energy();
        if m.energy_in_range(u) || self.energy_warned {
            return fmi2Status::fmi2OK;
        }
        self.energy_warned = true;
        let (lo, hi) = m.range_j_mm3();
        cx.log.log(
            fmi2Status::fmi2Warning,
            &format!(
                "specificEnergy = {} J/mm3 lies outside Table 1's {lo} to {hi} J/mm3 for {} (material = {}); the value is used as given",
                u * 1e-9,
                m.name,
                self.fmu.material
            ),
        );
        fmi2Status::fmi2Warning
    }

    /// Logs the cut starting or ending and feasibility being lost or regained.
    fn report_changes(&mut self, cx: &Context) -> fmi2Status {
        let step = &self.steps[usize::from(self.front)];
        let mut status = fmi2Status::fmi2OK;
        if step.contact.active != self.was_cutting {
            self.was_cutting = step.contact.active;
            if cx.log.events_on() {
                cx.log.event(&format!(
                    "t = {} s: cut {}",
                    step.time,
                    if step.contact.active { "starts" } else { "ends" }
                ));
            }
        }
        let feasible = step.solution.feasible;
        if !feasible {
            status = fmi2Status::fmi2Warning;
            if self.was_feasible {
                cx.log.log(fmi2Status::fmi2Warning, &infeasible_text(step, &self.sim.params.limits));
            }
        } else if !self.was_feasible && cx.log.events_on() {
            cx.log.event(&format!("t = {} s: tensions feasible again", step.time));
        }
        self.was_feasible = feasible;
        status
    }

    /// The outputs as of the last [`Model::update_outputs`].
    #[inline]
    fn output(&self) -> &Step<WIRES> {
        &self.steps[usize::from(self.front)]
    }

    /// Stiffness, natural modes and tool deflection at the current outputs, computed when
    /// first read after they changed (a host that reads none pays nothing). `None` only at
    /// a pose with a zero-length wire, where no outputs exist either.
    fn analysis(&self) -> Option<Analysis> {
        if let Some(a) = self.analysis.get() {
            return Some(a);
        }
        let a = stiffness::analyze(&self.sim.params, self.output())?;
        self.analysis.set(Some(a));
        Some(a)
    }

    fn required_strength(&self) -> f64 {
        required_breaking_strength(self.output().peak.tension, self.scenario.limits.safety_factor)
    }

    /// A Real output as of the last [`Model::update_outputs`].
    #[inline]
    fn output_real(&self, key: Key) -> Option<f64> {
        use Key::*;
        let o = self.output();
        let sol = &o.solution;
        Some(match key {
            Tension(k) => sol.tensions[k],
            Torque(k) => o.torques[k],
            Length(k) => o.lengths[k],
            LengthRate(k) => o.length_rates[k],
            SpoolAngle(k) => o.spool_angles[k],
            SpoolSpeed(k) => o.spool_speeds[k],
            SpoolAccel(k) => o.spool_accels[k],
            PlatformX => o.motion.pose.x,
            PlatformY => o.motion.pose.y,
            PlatformPhi => o.motion.pose.z,
            PlatformVx => o.motion.twist.x,
            PlatformVy => o.motion.twist.y,
            PlatformOmega => o.motion.twist.z,
            ToolX => o.tip.pos.x,
            ToolY => o.tip.pos.y,
            CutForce => o.contact.force,
            CutThrust => o.contact.thrust,
            CutPower => o.contact.power,
            CutSpeed => o.contact.speed,
            WrenchFx => o.required.x,
            WrenchFy => o.required.y,
            WrenchMz => o.required.z,
            Margin => sol.margin,
            UpperBound(k) => o.upper_bound(&self.sim.params.limits, k),
            Violation => sol.violation,
            Lambda => sol.lambda[0],
            // An unbounded end of the interval reads as ±f64::MAX: outputs are always finite.
            LambdaMin => sol.interval.map_or(0.0, |i| i.0.clamp(-f64::MAX, f64::MAX)),
            LambdaMax => sol.interval.map_or(0.0, |i| i.1.clamp(-f64::MAX, f64::MAX)),
            Peak => o.peak.tension,
            PeakTime => o.peak.time,
            CutWrenchFx => o.contact.wrench().x,
            CutWrenchFy => o.contact.wrench().y,
            CutWrenchMz => o.contact.wrench().z,
            UnbalancedFx => o.unbalanced.x,
            UnbalancedFy => o.unbalanced.y,
            UnbalancedMz => o.unbalanced.z,
            Stiffness(r, c) => self.analysis()?.stiffness.total[(r, c)],
            ModeFrequency(k) => self.analysis()?.modes.modes[k].frequency,
            ToolDeflectionX => self.analysis()?.deflection.tip.x,
            ToolDeflectionY => self.analysis()?.deflection.tip.y,
            DepthError => self.analysis()?.deflection.depth_error,
            RequiredStrength => self.required_strength(),
            RecommendedDiameter | RecommendedStrength => {
                let need = self.required_strength();
                match self.shared.catalogue.select(need, self.scenario.wire.family) {
                    Some(r) if key == RecommendedDiameter => r.diameter,
                    Some(r) => r.breaking_strength,
                    None => 0.0,
                }
            }
            _ => return None,
        })
    }
}

/// "t = … s: no tensions within [τ_min, τ_max] balance the wrench; …": what the tensions
/// returned do instead (leave a residual, or break a bound).
fn infeasible_text(step: &Step<WIRES>, limits: &TensionLimits) -> String {
    let s = &step.solution;
    let r = &s.unbalanced;
    // A motor that cannot hold even tension.min makes the sample infeasible by itself.
    let motor = (0..WIRES)
        .find(|&i| step.upper_bound(limits, i) < limits.min)
        .map(|i| {
            format!(
                "; motor {} cannot hold tension.min = {} N here (it gives at most {:.3} N after its inertia and damping, motor.torqueMax)",
                i + 1,
                limits.min,
                step.upper_bound(limits, i)
            )
        })
        .unwrap_or_default();
    if *r != crate::model::math::Wrench::zeros() {
        return format!(
            "t = {} s: no wire tensions within the bounds balance the wrench (path outside what the wires can do); tensions held within the bounds leave ({:.3} N, {:.3} N, {:.3} N.m) unbalanced (wrench.unbalanced){motor}",
            step.time, -r.x, -r.y, -r.z
        );
    }
    let k = s.binding_wire;
    format!(
        "t = {} s: no wire tensions within the bounds balance the wrench (path outside what the wires can do); closest tensions leave wire {} at {:.3} N, {:.3} N beyond its bound{motor}",
        step.time,
        k + 1,
        s.tensions[k],
        s.violation
    )
}
