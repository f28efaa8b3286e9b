//! A machine and a cut described in a TOML file. Every field defaults to the paper's
//! Section 3; units are SI except angles (degrees, `_deg`) and specific energy (J/mm³).

use serde::Deserialize;

use super::cutting::{self, Cutting, MATERIALS};
use super::dynamics::SpoolAcceleration;
use super::error::ModelError;
use super::geometry::Machine;
use super::math::{PerWire, Vec2};
use super::tensions::{Infeasible, MAX_WIRES, Objective, TensionLimits, mean_radius};
use super::trajectory::{PlannedPath, Tool, Workpiece};
use super::wire_rope::{Catalogue, Family, PAPER_ROPE};
use super::wrench::ContactModel;

/// An angle written in degrees in scenario files and kept in radians, so that a value set in
/// radians (by the FMU) reads back bit for bit.
#[derive(Clone, Copy, Debug, PartialEq, Deserialize)]
#[serde(from = "f64")]
pub struct Degrees {
    pub rad: f64,
}

impl From<f64> for Degrees {
    fn from(deg: f64) -> Self {
        Self { rad: deg.to_radians() }
    }
}

impl Degrees {
    pub fn from_rad(rad: f64) -> Self {
        Self { rad }
    }
    /// The angle in degrees.
    pub fn deg(self) -> f64 {
        self.rad.to_degrees()
    }
}

/// One value for every wire, or one per wire.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(untagged)]
pub enum PerWireValue {
    All(f64),
    Each(Vec<f64>),
}

impl PerWireValue {
    pub fn get(&self, i: usize) -> f64 {
        match self {
            PerWireValue::All(v) => *v,
            PerWireValue::Each(v) => v.get(i).copied().unwrap_or(f64::NAN),
        }
    }

    /// Sets wire `i`'s value, keeping the others (`n` wires in all).
    pub fn set(&mut self, i: usize, n: usize, value: f64) {
        if let PerWireValue::All(v) = *self {
            *self = PerWireValue::Each(vec![v; n]);
        }
        if let PerWireValue::Each(v) = self {
            if v.len() < n {
                v.resize(n, f64::NAN);
            }
            v[i] = value;
        }
    }
}

/// The whole scenario file; its default is the paper's Section 3 scenario.
#[derive(Clone, Debug, Default, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Scenario {
    pub machine: MachineSpec,
    pub platform: PlatformSpec,
    pub spools: SpoolSpec,
    pub tool: ToolSpec,
    pub workpiece: WorkpieceSpec,
    pub cut: CutSpec,
    pub material: MaterialSpec,
    pub trajectory: TrajectorySpec,
    pub limits: LimitSpec,
    pub simulation: SimulationSpec,
    pub wire: WireSpec,
}

#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MachineSpec {
    /// Anchor positions a_i, [x, y] (m); their number is the number of wires.
    pub anchors: Vec<[f64; 2]>,
    /// r_Bi/P (m).
    pub attachment_radius: PerWireValue,
    /// θ_i (deg).
    pub attachment_angles_deg: Vec<Degrees>,
    /// g (m/s²).
    pub gravity: f64,
}

#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PlatformSpec {
    /// m (kg).
    pub mass: f64,
    /// I_z (kg·m²).
    pub inertia: f64,
}

#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SpoolSpec {
    /// r_p (m).
    pub radius: PerWireValue,
    /// I_p (kg·m²).
    pub inertia: PerWireValue,
    /// c_m (N·m·s).
    pub damping: PerWireValue,
}

#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ToolSpec {
    /// |r_C1/P| (m).
    pub mount_radius: f64,
    /// θ_c1 (deg).
    pub mount_angle_deg: Degrees,
    /// |r_C2/C1| (m).
    pub length: f64,
    /// θ_c2 (deg), from the direction of r_C1/P.
    pub angle_deg: Degrees,
}

#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct WorkpieceSpec {
    /// W1 and W2, the ends of the surface to cut (m).
    pub w1: [f64; 2],
    pub w2: [f64; 2],
}

#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct CutSpec {
    /// d_ct (m).
    pub depth: f64,
    /// w_c (m).
    pub width: f64,
    /// r_W5/W3 (m).
    pub approach: f64,
    /// r_W6/W4 (m).
    pub retract: f64,
    /// μ_k.
    pub friction: f64,
    /// α_r (deg).
    pub rake_angle_deg: Degrees,
}

/// Specific energy: Table 1's minimum or maximum for the material, or a value in J/mm³.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(untagged)]
pub enum EnergySpec {
    Level(EnergyLevel),
    Value(f64),
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum EnergyLevel {
    Min,
    Max,
}

#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MaterialSpec {
    /// A key of Table 1 (`aluminium`, `steel`, …), or `custom`.
    pub name: String,
    /// "min", "max" or J/mm³.
    pub specific_energy: EnergySpec,
    /// Multiply the specific energy by 1.25 (Table 1).
    pub dull_tool: bool,
}

#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TrajectorySpec {
    /// When the tip leaves W5 (s).
    pub start_time: f64,
    /// Time from W5 to W6 (s).
    pub duration: f64,
    /// φ at W5 and at W6 (deg).
    pub phi_start_deg: Degrees,
    pub phi_end_deg: Degrees,
}

#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct LimitSpec {
    /// τ_min (N).
    pub tension_min: f64,
    /// τ_max (N).
    pub tension_max: f64,
    /// Peak tension × safety factor = required breaking strength.
    pub safety_factor: f64,
    /// Where no tensions within the bounds balance the wrench: "bounded" (tensions within
    /// the bounds, least wrench residual) or "balanced" (the wrench balanced, least squared
    /// bound violation).
    pub infeasible: InfeasibleSpec,
    /// Which tensions among those within the bounds: "least-norm" (least ‖τ‖, the paper's),
    /// "max-margin" (the largest distance to the nearest bound) or "min-max" (the smallest
    /// largest tension).
    pub objective: ObjectiveSpec,
    /// T_max (N·m), optional: the largest torque of each motor. Given, the upper tension bound
    /// of wire i at each sample is what its motor can give after its own inertia and damping,
    /// (T_max − c_m β̇_i − I_p β̈_i)/r_p (eq. 3), where that is below `tension_max`.
    pub motor_torque_max: Option<f64>,
}

/// `limits.objective`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ObjectiveSpec {
    #[default]
    LeastNorm,
    MaxMargin,
    MinMax,
}

impl ObjectiveSpec {
    /// The scenario's spelling: "least-norm", "max-margin" or "min-max".
    pub const fn name(self) -> &'static str {
        match self {
            Self::LeastNorm => "least-norm",
            Self::MaxMargin => "max-margin",
            Self::MinMax => "min-max",
        }
    }
}

/// `limits.infeasible`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum InfeasibleSpec {
    #[default]
    Bounded,
    Balanced,
}

#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SimulationSpec {
    /// Δt (s).
    pub dt: f64,
    /// Last sample time (s).
    pub end_time: f64,
    /// "backward-difference" (eq. 5) or "analytic".
    pub spool_acceleration: SpoolAccelerationSpec,
}

/// Tolerance for including `end_time` as the last sample (s).
pub const END_TOLERANCE: f64 = 1e-9;

impl SimulationSpec {
    /// The number of samples t = 0, Δt, 2Δt, … up to `end_time` (included when within
    /// [`END_TOLERANCE`]). Meaningful for a validated scenario (Δt > 0, `end_time` ≥ 0).
    pub fn sample_count(&self) -> u64 {
        ((self.end_time + END_TOLERANCE) / self.dt).floor() as u64 + 1
    }

    /// The sample times 0, Δt, 2Δt, … of [`SimulationSpec::sample_count`].
    pub fn sample_times(&self) -> impl Iterator<Item = f64> + use<> {
        let dt = self.dt;
        (0..self.sample_count()).map(move |k| k as f64 * dt)
    }
}

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum SpoolAccelerationSpec {
    #[default]
    BackwardDifference,
    Analytic,
}

#[derive(Clone, Debug, Default, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct WireSpec {
    /// "any", "galvanized" or "stainless".
    pub family: Family,
    /// The installed rope by its catalogue name (`Rope::name`, e.g. "3/8 in 7x19
    /// galvanized"); its E·A is the wires' axial rigidity. Absent: the paper's rope.
    pub installed: Option<String>,
    /// E·A (N) given directly, instead of `installed`.
    pub axial_rigidity: Option<f64>,
}

impl Default for MachineSpec {
    fn default() -> Self {
        Self {
            anchors: vec![[-1.0, -0.75], [1.0, -0.75], [1.0, 0.75], [-1.0, 0.75]],
            attachment_radius: PerWireValue::All(0.125),
            attachment_angles_deg: [225.0, 315.0, 45.0, 135.0].map(Degrees::from).to_vec(),
            gravity: 9.81,
        }
    }
}
impl Default for PlatformSpec {
    fn default() -> Self {
        Self { mass: 2.0, inertia: 0.0144 }
    }
}
impl Default for SpoolSpec {
    fn default() -> Self {
        Self { radius: PerWireValue::All(0.05), inertia: PerWireValue::All(0.0008), damping: PerWireValue::All(0.01) }
    }
}
impl Default for ToolSpec {
    fn default() -> Self {
        Self { mount_radius: 0.12, mount_angle_deg: 240.0.into(), length: 0.12, angle_deg: 50.0.into() }
    }
}
impl Default for WorkpieceSpec {
    fn default() -> Self {
        Self { w1: [-0.25, -0.4], w2: [0.5, -0.3] }
    }
}
impl Default for CutSpec {
    fn default() -> Self {
        Self { depth: 0.001, width: 0.004, approach: 0.2, retract: 0.2, friction: 0.5, rake_angle_deg: 10.0.into() }
    }
}
impl Default for MaterialSpec {
    fn default() -> Self {
        Self { name: "aluminium".into(), specific_energy: EnergySpec::Level(EnergyLevel::Min), dull_tool: false }
    }
}
impl Default for TrajectorySpec {
    fn default() -> Self {
        Self { start_time: 0.0, duration: 10.0, phi_start_deg: 0.0.into(), phi_end_deg: 2.0.into() }
    }
}
impl Default for LimitSpec {
    fn default() -> Self {
        Self {
            tension_min: 2.0,
            tension_max: DEFAULT_TENSION_MAX,
            safety_factor: 3.0,
            infeasible: InfeasibleSpec::Bounded,
            objective: ObjectiveSpec::LeastNorm,
            motor_torque_max: None,
        }
    }
}
impl Default for SimulationSpec {
    fn default() -> Self {
        Self { dt: 0.01, end_time: 10.0, spool_acceleration: SpoolAccelerationSpec::BackwardDifference }
    }
}
/// τ_max when the scenario gives none (N). The paper sets no upper bound; 70 kN is what the
/// strongest rope of the catalogue (3/4 in, 49,600 lbf = 220.6 kN) carries at the default
/// safety factor of 3, rounded down.
pub const DEFAULT_TENSION_MAX: f64 = 70_000.0;

/// The physics parameters of a scenario for `N` wires, validated.
#[derive(Clone, Debug, PartialEq)]
pub struct Params<const N: usize> {
    pub machine: Machine<N>,
    pub tool: Tool,
    pub contact: ContactModel,
    pub path: PlannedPath,
    pub limits: TensionLimits,
    /// What the tension solve returns where the path is infeasible.
    pub infeasible: Infeasible,
    /// Which tensions within the bounds the solve picks.
    pub objective: Objective,
    /// T_max (N·m): each motor's torque limit, which lowers the upper tension bounds
    /// ([`motor_tension_bound`](super::dynamics::motor_tension_bound)); `None`: τ_max alone.
    pub motor_torque_max: Option<f64>,
    /// ρ, the mean attachment radius: the length that weighs the moment residual of
    /// [`Infeasible::Bounded`] against the forces (m).
    pub rho: f64,
    pub spool_acceleration: SpoolAcceleration,
    pub safety_factor: f64,
    pub family: Family,
    /// Axial rigidity E·A of the wires (N): `wire.axial_rigidity`, or the installed rope's.
    pub axial_rigidity: f64,
}

fn check(name: &str, value: f64, ok: bool, rule: &str) -> Result<f64, ModelError> {
    if value.is_finite() && ok { Ok(value) } else { Err(ModelError::invalid(name, format!("{rule}, got {value}"))) }
}
fn positive(name: &str, v: f64) -> Result<f64, ModelError> {
    check(name, v, v > 0.0, "must be a positive number")
}
fn non_negative(name: &str, v: f64) -> Result<f64, ModelError> {
    check(name, v, v >= 0.0, "must be zero or positive")
}
fn finite(name: &str, v: f64) -> Result<f64, ModelError> {
    check(name, v, true, "must be finite")
}

impl Scenario {
    /// Parses a scenario file; errors name the field and what is wrong with it.
    pub fn from_toml(text: &str) -> Result<Self, String> {
        let s: Scenario = toml::from_str(text).map_err(|e| e.to_string())?;
        s.validate().map_err(|e| e.to_string())?;
        Ok(s)
    }

    /// The number of wires (anchors).
    pub fn wires(&self) -> usize {
        self.machine.anchors.len()
    }

    /// The specific energy u_t before the dull-tool factor (J/m³).
    pub fn specific_energy(&self) -> Result<f64, ModelError> {
        let name = "material.specific_energy";
        match (&self.material.specific_energy, cutting::material(&self.material.name)) {
            (EnergySpec::Value(v), _) => Ok(non_negative(name, *v)? * 1e9),
            (EnergySpec::Level(level), Some(m)) => {
                Ok(if *level == EnergyLevel::Min { m.min_energy } else { m.max_energy })
            }
            (EnergySpec::Level(_), None) => Err(ModelError::invalid(
                name,
                format!("\"min\"/\"max\" need a Table 1 material, but material.name is {:?}", self.material.name),
            )),
        }
    }

    /// The wires' axial rigidity E·A (N): `wire.axial_rigidity` if given, else the E·A of
    /// `wire.installed` in the built-in catalogue, else that of the paper's rope.
    pub fn axial_rigidity(&self) -> Result<f64, ModelError> {
        let w = &self.wire;
        match (&w.axial_rigidity, &w.installed) {
            (Some(_), Some(_)) => Err(ModelError::invalid(
                "wire.axial_rigidity",
                "give either wire.axial_rigidity or wire.installed, not both",
            )),
            (Some(ea), None) => positive("wire.axial_rigidity", *ea),
            (None, name) => {
                let name = name.as_deref().unwrap_or(PAPER_ROPE);
                Catalogue::shared().find(name).map(|r| r.axial_rigidity()).ok_or_else(|| {
                    ModelError::invalid(
                        "wire.installed",
                        format!(
                            "unknown rope {name:?}; use a catalogue name such as \"{PAPER_ROPE}\" \
                             (size in inches, construction, family)"
                        ),
                    )
                })
            }
        }
    }

    /// Checks every field that the type does not already constrain.
    pub fn validate(&self) -> Result<(), ModelError> {
        let n = self.wires();
        if !(4..=MAX_WIRES).contains(&n) {
            return Err(ModelError::invalid("machine.anchors", format!("needs 4 to {MAX_WIRES} anchors, got {n}")));
        }
        if self.machine.attachment_angles_deg.len() != n {
            return Err(ModelError::invalid(
                "machine.attachment_angles_deg",
                format!("needs one angle per anchor ({n}), got {}", self.machine.attachment_angles_deg.len()),
            ));
        }
        for (field, v) in [
            ("machine.attachment_radius", &self.machine.attachment_radius),
            ("spools.radius", &self.spools.radius),
            ("spools.inertia", &self.spools.inertia),
            ("spools.damping", &self.spools.damping),
        ] {
            if let PerWireValue::Each(list) = v {
                if list.len() != n {
                    return Err(ModelError::invalid(
                        field,
                        format!("needs one value per anchor ({n}), got {}", list.len()),
                    ));
                }
            }
        }
        for (i, a) in self.machine.anchors.iter().enumerate() {
            finite(&format!("machine.anchors[{}].x", i + 1), a[0])?;
            finite(&format!("machine.anchors[{}].y", i + 1), a[1])?;
        }
        for i in 0..n {
            non_negative(&format!("machine.attachment_radius[{}]", i + 1), self.machine.attachment_radius.get(i))?;
            finite(&format!("machine.attachment_angles_deg[{}]", i + 1), self.machine.attachment_angles_deg[i].deg())?;
            positive(&format!("spools.radius[{}]", i + 1), self.spools.radius.get(i))?;
            non_negative(&format!("spools.inertia[{}]", i + 1), self.spools.inertia.get(i))?;
            non_negative(&format!("spools.damping[{}]", i + 1), self.spools.damping.get(i))?;
        }
        finite("machine.gravity", self.machine.gravity)?;
        positive("platform.mass", self.platform.mass)?;
        positive("platform.inertia", self.platform.inertia)?;
        non_negative("tool.mount_radius", self.tool.mount_radius)?;
        finite("tool.mount_angle_deg", self.tool.mount_angle_deg.deg())?;
        non_negative("tool.length", self.tool.length)?;
        finite("tool.angle_deg", self.tool.angle_deg.deg())?;
        for (k, w) in [("workpiece.w1", self.workpiece.w1), ("workpiece.w2", self.workpiece.w2)] {
            finite(&format!("{k}[0]"), w[0])?;
            finite(&format!("{k}[1]"), w[1])?;
        }
        if self.workpiece.w1 == self.workpiece.w2 {
            return Err(ModelError::invalid(
                "workpiece.w2",
                "must differ from workpiece.w1 (the surface has no extent)",
            ));
        }
        non_negative("cut.depth", self.cut.depth)?;
        non_negative("cut.width", self.cut.width)?;
        non_negative("cut.approach", self.cut.approach)?;
        non_negative("cut.retract", self.cut.retract)?;
        non_negative("cut.friction", self.cut.friction)?;
        let rake = self.cut.rake_angle_deg;
        check(
            "cut.rake_angle_deg",
            rake.deg(),
            rake.rad.abs() < std::f64::consts::FRAC_PI_2,
            "must lie in (−90, 90) degrees",
        )?;
        if self.material.name != "custom" && cutting::material(&self.material.name).is_none() {
            let keys: Vec<&str> = MATERIALS.iter().map(|m| m.key).collect();
            return Err(ModelError::invalid(
                "material.name",
                format!("unknown material {:?}; use one of {} or \"custom\"", self.material.name, keys.join(", ")),
            ));
        }
        self.specific_energy()?;
        finite("trajectory.start_time", self.trajectory.start_time)?;
        positive("trajectory.duration", self.trajectory.duration)?;
        finite("trajectory.phi_start_deg", self.trajectory.phi_start_deg.deg())?;
        finite("trajectory.phi_end_deg", self.trajectory.phi_end_deg.deg())?;
        non_negative("limits.tension_min", self.limits.tension_min)?;
        check(
            "limits.tension_max",
            self.limits.tension_max,
            self.limits.tension_max > self.limits.tension_min,
            &format!("must exceed the minimum tension ({} N)", self.limits.tension_min),
        )?;
        if let Some(t) = self.limits.motor_torque_max {
            positive("limits.motor_torque_max", t)?;
        }
        check(
            "limits.safety_factor",
            self.limits.safety_factor,
            self.limits.safety_factor >= 1.0,
            "must be at least 1",
        )?;
        self.axial_rigidity()?;
        positive("simulation.dt", self.simulation.dt)?;
        check(
            "simulation.end_time",
            self.simulation.end_time,
            self.simulation.end_time >= 0.0,
            "must be zero or positive",
        )?;
        let steps = self.simulation.end_time / self.simulation.dt;
        check(
            "simulation.dt",
            self.simulation.dt,
            steps <= 1e8,
            "gives more than 10^8 samples over simulation.end_time",
        )?;
        check(
            "simulation.dt",
            self.simulation.dt,
            self.simulation.sample_count() >= 2,
            &format!(
                "must not exceed simulation.end_time = {} s (a run needs at least two samples)",
                self.simulation.end_time
            ),
        )?;
        Ok(())
    }

    /// The validated physics for `N` wires (`N` must equal `self.wires()`).
    pub fn params<const N: usize>(&self) -> Result<Params<N>, ModelError> {
        self.validate()?;
        if self.wires() != N {
            return Err(ModelError::invalid(
                "machine.anchors",
                format!("this build needs exactly {N} anchors, got {}", self.wires()),
            ));
        }
        let m = &self.machine;
        let machine = Machine::<N> {
            anchors: std::array::from_fn(|i| Vec2::new(m.anchors[i][0], m.anchors[i][1])),
            attach_radius: PerWire::from_fn(|i, _| m.attachment_radius.get(i)),
            attach_angle: PerWire::from_fn(|i, _| m.attachment_angles_deg[i].rad),
            mass: self.platform.mass,
            inertia: self.platform.inertia,
            spool_radius: PerWire::from_fn(|i, _| self.spools.radius.get(i)),
            spool_inertia: PerWire::from_fn(|i, _| self.spools.inertia.get(i)),
            spool_damping: PerWire::from_fn(|i, _| self.spools.damping.get(i)),
            gravity: m.gravity,
        };
        let tool = Tool {
            mount_radius: self.tool.mount_radius,
            mount_angle: self.tool.mount_angle_deg.rad,
            length: self.tool.length,
            angle: self.tool.angle_deg.rad,
        };
        let w = &self.workpiece;
        let workpiece = Workpiece {
            w1: Vec2::new(w.w1[0], w.w1[1]),
            w2: Vec2::new(w.w2[0], w.w2[1]),
            depth: self.cut.depth,
            approach: self.cut.approach,
            retract: self.cut.retract,
        };
        let cutting = Cutting {
            width: self.cut.width,
            friction: self.cut.friction,
            rake_angle: self.cut.rake_angle_deg.rad,
            dull_tool: self.material.dull_tool,
        };
        let tr = &self.trajectory;
        let path =
            PlannedPath::new(&workpiece.points(), tr.start_time, tr.duration, tr.phi_start_deg.rad, tr.phi_end_deg.rad);
        let rho = mean_radius(&machine.attach_radius);
        Ok(Params {
            contact: ContactModel::new(workpiece, cutting, &tool),
            machine,
            tool,
            path,
            limits: TensionLimits { min: self.limits.tension_min, max: self.limits.tension_max },
            infeasible: match self.limits.infeasible {
                InfeasibleSpec::Bounded => Infeasible::Bounded,
                InfeasibleSpec::Balanced => Infeasible::Balanced,
            },
            objective: match self.limits.objective {
                ObjectiveSpec::LeastNorm => Objective::LeastNorm,
                ObjectiveSpec::MaxMargin => Objective::MaxMargin,
                ObjectiveSpec::MinMax => Objective::MinMax,
            },
            motor_torque_max: self.limits.motor_torque_max,
            rho,
            spool_acceleration: match self.simulation.spool_acceleration {
                SpoolAccelerationSpec::BackwardDifference => SpoolAcceleration::BackwardDifference,
                SpoolAccelerationSpec::Analytic => SpoolAcceleration::Analytic,
            },
            safety_factor: self.limits.safety_factor,
            family: self.wire.family,
            axial_rigidity: self.axial_rigidity()?,
        })
    }
}
