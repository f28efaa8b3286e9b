//! What a run records: one [`Sample`] per time step, the machine geometry needed to draw
//! it, the CSV time series and the JSON summary.

use std::fmt::Write as _;

use cablecut::model::stiffness::Analysis;
use cablecut::model::tensions::TensionLimits;
use cablecut::model::wire_rope::{self, Catalogue, Family};
use cablecut::model::{BindingBound, Step};
use serde::Serialize;

/// One sample, with per-wire quantities as vectors (wire i at index i − 1).
#[derive(Clone, Debug, PartialEq)]
pub struct Sample {
    pub time: f64,
    /// Tool tip C_2 (m).
    pub tip: [f64; 2],
    /// Platform pose x, y (m), φ (rad).
    pub platform: [f64; 3],
    pub lengths: Vec<f64>,
    pub length_rates: Vec<f64>,
    pub tensions: Vec<f64>,
    pub torques: Vec<f64>,
    pub spool_angles: Vec<f64>,
    pub spool_speeds: Vec<f64>,
    pub cut_active: bool,
    /// F_c, F_t (N) and P_c (W).
    pub cut_force: f64,
    pub thrust: f64,
    pub power: f64,
    pub feasible: bool,
    pub margin: f64,
    /// 0-based.
    pub binding_wire: usize,
    pub violation: f64,
    /// The bound `margin` is measured to (of `binding_wire`).
    pub binding_bound: BindingBound,
    /// The least headroom to an upper bound min_i (τ_max,i − τ_i) (N), its wire (0-based) and
    /// whose bound that is ([`Step::upper_headroom`]).
    pub headroom: (f64, usize, BindingBound),
    /// With `limits.motor_torque_max`: the tension each motor can hold at this sample (N,
    /// [`Step::motor_bound`]).
    pub motor_bound: Option<Vec<f64>>,
    /// K = −∂w/∂q with the winches locked, upper triangle: xx, xy, xφ, yy, yφ, φφ (N/m,
    /// N/m, N/rad, N/m, N/rad, N·m/rad).
    pub stiffness: [f64; 6],
    /// Natural frequencies (Hz), lowest first; 0 for a mode that is not stable.
    pub frequencies: [f64; 3],
    /// The mass-normalized mode shapes (x, y, φ), in the order of `frequencies`.
    pub mode_shapes: [[f64; 3]; 3],
    /// Every mode is stable (K positive definite).
    pub stable: bool,
    /// Tool-tip deflection K⁻¹ w_cut carried to C_2 (m), and its component along the
    /// outward surface normal (m, positive = shallower cut).
    pub tool_deflection: [f64; 2],
    pub depth_error: f64,
    /// The cut's wrench on the platform F_c c (N, N, N·m).
    pub cut_wrench: [f64; 3],
    /// Jᵀτ − w: what the tensions returned leave unbalanced (bounded infeasible tensions).
    pub unbalanced: [f64; 3],
}

impl Sample {
    /// The sample of `s`, with `a` its stiffness analysis ([`cablecut::model::stiffness::analyze`]),
    /// solved within `limits` (and the motors' bounds of `s`).
    pub fn from_step<const N: usize>(s: &Step<N>, a: &Analysis, limits: &TensionLimits) -> Self {
        let v = |x: &cablecut::model::math::PerWire<N>| x.iter().copied().collect::<Vec<f64>>();
        Self {
            time: s.time,
            tip: [s.tip.pos.x, s.tip.pos.y],
            platform: [s.motion.pose.x, s.motion.pose.y, s.motion.pose.z],
            lengths: v(&s.lengths),
            length_rates: v(&s.length_rates),
            tensions: v(&s.solution.tensions),
            torques: v(&s.torques),
            spool_angles: v(&s.spool_angles),
            spool_speeds: v(&s.spool_speeds),
            cut_active: s.contact.active,
            cut_force: s.contact.force,
            thrust: s.contact.thrust,
            power: s.contact.power,
            feasible: s.solution.feasible,
            margin: s.solution.margin,
            binding_wire: s.solution.binding_wire,
            violation: s.solution.violation,
            binding_bound: s.binding_bound(limits),
            headroom: s.upper_headroom(limits),
            motor_bound: s.motor_bound.as_ref().map(v),
            stiffness: {
                let k = &a.stiffness.total;
                [k[(0, 0)], k[(0, 1)], k[(0, 2)], k[(1, 1)], k[(1, 2)], k[(2, 2)]]
            },
            frequencies: a.modes.modes.map(|m| m.frequency),
            mode_shapes: a.modes.modes.map(|m| [m.shape.x, m.shape.y, m.shape.z]),
            stable: a.modes.stable,
            tool_deflection: [a.deflection.tip.x, a.deflection.tip.y],
            depth_error: a.deflection.depth_error,
            cut_wrench: {
                let w = s.contact.wrench();
                [w.x, w.y, w.z]
            },
            unbalanced: [s.unbalanced.x, s.unbalanced.y, s.unbalanced.z],
        }
    }
}

/// Rotates `v` by `phi` (rad).
pub fn rotate(v: [f64; 2], phi: f64) -> [f64; 2] {
    let (s, c) = phi.sin_cos();
    [c * v[0] - s * v[1], s * v[0] + c * v[1]]
}

/// The machine and workpiece, for drawing.
#[derive(Clone, Debug, PartialEq)]
pub struct Geometry {
    /// Anchors a_i (m).
    pub anchors: Vec<[f64; 2]>,
    /// r_Bi/P in the platform frame (m).
    pub attachments: Vec<[f64; 2]>,
    /// r_C1/P and r_C2/P in the platform frame (m).
    pub tool_mount: [f64; 2],
    pub tool_tip: [f64; 2],
    /// W1…W6 (m).
    pub w: [[f64; 2]; 6],
}

impl Geometry {
    /// B_i in the base frame at platform pose `p`.
    pub fn attachment_points(&self, p: &[f64; 3]) -> Vec<[f64; 2]> {
        self.attachments.iter().map(|b| offset(p, *b)).collect()
    }

    /// The platform outline: the attachment points ordered by their angle on the platform.
    pub fn outline(&self, p: &[f64; 3]) -> Vec<[f64; 2]> {
        let mut order: Vec<usize> = (0..self.attachments.len()).collect();
        let angle = |i: usize| self.attachments[i][1].atan2(self.attachments[i][0]);
        order.sort_by(|&a, &b| angle(a).total_cmp(&angle(b)));
        let pts = self.attachment_points(p);
        order.into_iter().map(|i| pts[i]).collect()
    }

    /// Tool mount C_1 and tip C_2 in the base frame at pose `p`.
    pub fn tool(&self, p: &[f64; 3]) -> ([f64; 2], [f64; 2]) {
        (offset(p, self.tool_mount), offset(p, self.tool_tip))
    }
}

fn offset(p: &[f64; 3], v: [f64; 2]) -> [f64; 2] {
    let r = rotate(v, p[2]);
    [p[0] + r[0], p[1] + r[1]]
}

/// A finished run and what it was run with.
#[derive(Clone, Debug)]
pub struct Run {
    pub wires: usize,
    pub dt: f64,
    pub samples: Vec<Sample>,
    pub geometry: Geometry,
    /// The model's running peak at the last sample: tension (N), wire (0-based), time (s).
    pub peak: (f64, usize, f64),
    pub safety_factor: f64,
    pub family: Family,
    pub tension_limits: (f64, f64),
    /// `limits.motor_torque_max` (N·m).
    pub motor_torque_max: Option<f64>,
    /// `limits.objective`: "least-norm", "max-margin" or "min-max".
    pub objective: &'static str,
    pub material: String,
    /// u_t before the dull-tool factor (J/m³).
    pub specific_energy: f64,
    pub dull_tool: bool,
    /// F_c and F_t at the planned depth of cut (eqs. 17, 21), N.
    pub cut_force: f64,
    pub thrust_force: f64,
    /// The planned depth of cut d_ct (m).
    pub depth_of_cut: f64,
    /// E·A of the wires (N), from the scenario's `[wire]`.
    pub axial_rigidity: f64,
}

/// The stiffness, modes, deflection and cut-wrench columns, after the original ones.
pub const STIFFNESS_COLUMNS: [&str; 18] = [
    "stiffness_xx_n_per_m",
    "stiffness_xy_n_per_m",
    "stiffness_xphi_n_per_rad",
    "stiffness_yy_n_per_m",
    "stiffness_yphi_n_per_rad",
    "stiffness_phiphi_nm_per_rad",
    "mode_1_hz",
    "mode_2_hz",
    "mode_3_hz",
    "tool_deflection_x_m",
    "tool_deflection_y_m",
    "depth_error_m",
    "cut_wrench_fx_n",
    "cut_wrench_fy_n",
    "cut_wrench_mz_nm",
    "unbalanced_fx_n",
    "unbalanced_fy_n",
    "unbalanced_mz_nm",
];

/// The CSV header: names with units; with motor bounds (`motor`), the columns
/// `motor_bound_{i}_n` and `binding_bound` last.
pub fn csv_header(n: usize, motor: bool) -> String {
    let mut cols: Vec<String> =
        ["time_s", "tip_x_m", "tip_y_m", "platform_x_m", "platform_y_m", "platform_phi_rad"].map(String::from).to_vec();
    for (name, unit) in [
        ("length", "m"),
        ("length_rate", "m_per_s"),
        ("tension", "n"),
        ("torque", "nm"),
        ("spool_angle", "rad"),
        ("spool_speed", "rad_per_s"),
    ] {
        cols.extend((1..=n).map(|i| format!("{name}_{i}_{unit}")));
    }
    cols.extend(
        [
            "cut_active",
            "cut_force_n",
            "thrust_force_n",
            "cut_power_w",
            "feasible",
            "margin_n",
            "binding_wire",
            "violation_n",
        ]
        .map(String::from),
    );
    cols.extend(STIFFNESS_COLUMNS.map(String::from));
    if motor {
        cols.extend((1..=n).map(|i| format!("motor_bound_{i}_n")));
        cols.push("binding_bound".into());
    }
    cols.join(",")
}

/// The whole time series as CSV, full precision (`{}` round-trips f64).
pub fn csv(run: &Run) -> String {
    let mut out = String::with_capacity(run.samples.len() * (55 + 6 * run.wires) * 20);
    out.push_str(&csv_header(run.wires, run.motor_torque_max.is_some()));
    out.push('\n');
    for s in &run.samples {
        let mut row: Vec<f64> = vec![s.time, s.tip[0], s.tip[1], s.platform[0], s.platform[1], s.platform[2]];
        for v in [&s.lengths, &s.length_rates, &s.tensions, &s.torques, &s.spool_angles, &s.spool_speeds] {
            row.extend_from_slice(v);
        }
        let mut first = true;
        for v in row {
            if !first {
                out.push(',');
            }
            first = false;
            let _ = write!(out, "{v}");
        }
        let _ = write!(
            out,
            ",{},{},{},{},{},{},{},{}",
            u8::from(s.cut_active),
            s.cut_force,
            s.thrust,
            s.power,
            u8::from(s.feasible),
            s.margin,
            s.binding_wire + 1,
            s.violation
        );
        for v in s
            .stiffness
            .iter()
            .chain(&s.frequencies)
            .chain(&s.tool_deflection)
            .chain([&s.depth_error])
            .chain(&s.cut_wrench)
            .chain(&s.unbalanced)
        {
            let _ = write!(out, ",{v}");
        }
        if let Some(bound) = &s.motor_bound {
            for v in bound {
                let _ = write!(out, ",{v}");
            }
            let _ = write!(out, ",{}", s.binding_bound.code());
        }
        out.push('\n');
    }
    out
}

/// A rope of the catalogue, as written to the summary.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RopeOut {
    pub size: String,
    pub diameter_mm: f64,
    pub family: String,
    pub construction: String,
    pub breaking_strength_n: f64,
    pub description: String,
}

/// One natural mode at the sample of the lowest frequency, as written to the summary.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ModeOut {
    pub frequency_hz: f64,
    /// Mass-normalized shape (xᵀ M x = 1): x, y in m/√kg, φ in rad/(√kg·m).
    pub x_m_per_sqrt_kg: f64,
    pub y_m_per_sqrt_kg: f64,
    pub phi_rad_per_sqrt_kg_m: f64,
}

/// summary.json. Wires are 1-based; times in s.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Summary {
    pub wires: usize,
    pub samples: usize,
    pub dt_s: f64,
    pub start_time_s: f64,
    pub end_time_s: f64,
    pub material: String,
    pub specific_energy_j_per_mm3: f64,
    pub dull_tool: bool,
    pub cut_force_n: f64,
    pub thrust_force_n: f64,
    pub cut_start_s: Option<f64>,
    pub cut_end_s: Option<f64>,
    pub cut_samples: usize,
    pub max_cut_power_w: f64,
    pub max_tension_n: f64,
    pub max_tension_wire: usize,
    pub max_tension_time_s: f64,
    pub min_tension_n: f64,
    pub max_motor_torque_nm: f64,
    pub max_motor_torque_wire: usize,
    pub max_motor_torque_time_s: f64,
    pub tension_min_n: f64,
    pub tension_max_n: f64,
    /// Which tensions within the bounds were taken (`limits.objective`).
    pub tension_objective: String,
    pub all_feasible: bool,
    pub infeasible_samples: usize,
    pub first_infeasible_s: Option<f64>,
    pub max_violation_n: f64,
    /// Largest |(F_x, F_y)| and |M_z| the tensions returned leave unbalanced (N, N·m): non-zero
    /// only where bounded infeasible tensions (`limits.infeasible = "bounded"`) hold the bounds.
    pub max_unbalanced_force_n: f64,
    pub max_unbalanced_moment_nm: f64,
    pub min_margin_n: f64,
    pub min_margin_wire: usize,
    pub min_margin_time_s: f64,
    /// The bound the least margin is measured to: "tension_min", "tension_max" or
    /// "motor_torque_max" (the motor's torque limit, below tension_max there).
    pub min_margin_bound: String,
    /// The least headroom to an upper bound over the run, min over samples and wires of
    /// τ_max,i − τ_i (N; negative where one is broken), its wire and time, and which upper
    /// bound that was: "tension_max" (the rope's) or "motor_torque_max" (the motor's).
    pub min_headroom_n: f64,
    pub min_headroom_wire: usize,
    pub min_headroom_time_s: f64,
    pub min_headroom_bound: String,
    /// `limits.motor_torque_max` (N·m); null without a motor bound.
    pub motor_torque_max_nm: Option<f64>,
    /// Where the motors' torque limit bounded the tensions; null without `motor_torque_max`.
    pub motor: Option<MotorOut>,
    pub safety_factor: f64,
    pub required_breaking_strength_n: f64,
    pub recommended_wire: Option<RopeOut>,
    /// Why no rope is recommended; null when one is.
    pub recommended_wire_message: Option<String>,
    /// E·A of the wires (N).
    pub axial_rigidity_n: f64,
    /// The lowest natural frequency over the run (Hz; 0 if some sample is unstable), its
    /// first sample, and the three modes there.
    pub min_natural_frequency_hz: f64,
    pub min_natural_frequency_time_s: f64,
    pub modes_at_min_frequency: [ModeOut; 3],
    /// Samples whose K is not positive definite (some frequency reported as 0 Hz).
    pub unstable_samples: usize,
    /// The largest |depth error| over the cutting samples (m), with its sign and first
    /// sample; null without a cut.
    pub max_abs_depth_error_m: Option<f64>,
    pub max_abs_depth_error_signed_m: Option<f64>,
    pub max_abs_depth_error_time_s: Option<f64>,
}

/// What the motors' torque limit did over the run (summary.json's `motor`). Wires are
/// 1-based; the motor bound of wire i is (T_max − c_m β̇_i − I_p β̈_i)/r_p (eq. 3).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MotorOut {
    /// Samples where some wire's motor bound lies below tension_max (the motor's bound is
    /// the one the solve used for that wire).
    pub limited_samples: usize,
    /// Samples where some tension is at its motor's bound (within 1e-9 of it, relative): the
    /// motor's torque limit, not the rope's, bound the tensions there.
    pub binding_samples: usize,
    /// The least headroom τ_max,i − τ_i over every sample and wire whose upper bound is the
    /// motor's (N; negative where broken), its wire, time and motor torque there; null if no
    /// motor bound ever lay below tension_max.
    pub least_headroom_n: Option<f64>,
    pub least_headroom_wire: Option<usize>,
    pub least_headroom_time_s: Option<f64>,
    pub least_headroom_torque_nm: Option<f64>,
    /// The lowest motor bound of the run (N), its wire and time.
    pub lowest_bound_n: f64,
    pub lowest_bound_wire: usize,
    pub lowest_bound_time_s: f64,
    /// Samples where some motor cannot hold even tension_min (bound below it: infeasible), and
    /// the first such sample and wire.
    pub below_min_samples: usize,
    pub first_below_min_s: Option<f64>,
    pub first_below_min_wire: Option<usize>,
    /// Samples where some motor torque lies below −T_max (braking harder than the motor can:
    /// the solve bounds the tensions from above only, and a wire at τ_min cannot pull less),
    /// and the first such sample and wire. Only a spool's inertia and damping can do this,
    /// |c_m β̇ + I_p β̈| > T_max + r_p τ_min.
    pub braking_samples: usize,
    pub first_braking_s: Option<f64>,
    pub first_braking_wire: Option<usize>,
}

impl MotorOut {
    /// The motor summary of `samples` within `limits` (τ_min, τ_max) for the torque limit
    /// `t_max`; `None` without motor bounds.
    fn new(samples: &[Sample], limits: (f64, f64), t_max: Option<f64>) -> Option<Self> {
        let t_max = t_max?;
        let (min, max) = limits;
        let mut out = Self {
            limited_samples: 0,
            binding_samples: 0,
            least_headroom_n: None,
            least_headroom_wire: None,
            least_headroom_time_s: None,
            least_headroom_torque_nm: None,
            lowest_bound_n: f64::INFINITY,
            lowest_bound_wire: 0,
            lowest_bound_time_s: 0.0,
            below_min_samples: 0,
            first_below_min_s: None,
            first_below_min_wire: None,
            braking_samples: 0,
            first_braking_s: None,
            first_braking_wire: None,
        };
        for x in samples {
            let bound = x.motor_bound.as_ref()?;
            out.limited_samples += usize::from(bound.iter().any(|&b| b < max));
            let (h, i, by) = x.headroom;
            out.binding_samples += usize::from(by == BindingBound::MotorTorque && h <= 1e-9 * bound[i].abs().max(1.0));
            if let Some(i) = bound.iter().position(|&b| b < min) {
                out.below_min_samples += 1;
                if out.first_below_min_s.is_none() {
                    (out.first_below_min_s, out.first_below_min_wire) = (Some(x.time), Some(i + 1));
                }
            }
            if let Some(i) = x.torques.iter().position(|&t| t < -t_max) {
                out.braking_samples += 1;
                if out.first_braking_s.is_none() {
                    (out.first_braking_s, out.first_braking_wire) = (Some(x.time), Some(i + 1));
                }
            }
            for (i, &b) in bound.iter().enumerate() {
                if b < out.lowest_bound_n {
                    (out.lowest_bound_n, out.lowest_bound_wire, out.lowest_bound_time_s) = (b, i + 1, x.time);
                }
                let headroom = b - x.tensions[i];
                if b < max && out.least_headroom_n.is_none_or(|h| headroom < h) {
                    out.least_headroom_n = Some(headroom);
                    out.least_headroom_wire = Some(i + 1);
                    out.least_headroom_time_s = Some(x.time);
                    out.least_headroom_torque_nm = Some(x.torques[i]);
                }
            }
        }
        Some(out)
    }
}

/// Index and value of the largest `key` over all samples and wires (first one on ties).
fn arg_max(samples: &[Sample], key: impl Fn(&Sample) -> &[f64], abs: bool) -> (f64, usize, usize) {
    let mut best = (f64::NEG_INFINITY, 0, 0);
    for (k, s) in samples.iter().enumerate() {
        for (i, &v) in key(s).iter().enumerate() {
            let v = if abs { v.abs() } else { v };
            if v > best.0 {
                best = (v, i, k);
            }
        }
    }
    best
}

impl Summary {
    pub fn new(run: &Run) -> Self {
        let s = &run.samples;
        let cut: Vec<&Sample> = s.iter().filter(|x| x.cut_active).collect();
        let (max_t, _, _) = arg_max(s, |x| &x.tensions, false);
        let (peak, peak_wire, peak_time) = run.peak;
        debug_assert_eq!(max_t, peak);
        let min_tension = s.iter().flat_map(|x| x.tensions.iter().copied()).fold(f64::INFINITY, f64::min);
        let (torque, torque_wire, torque_k) = arg_max(s, |x| &x.torques, true);
        let infeasible: Vec<&Sample> = s.iter().filter(|x| !x.feasible).collect();
        let (mut min_margin, mut margin_wire, mut margin_time) = (f64::INFINITY, 0, 0.0);
        let mut margin_bound = BindingBound::TensionMin;
        let (mut headroom, mut headroom_time) = ((f64::INFINITY, 0, BindingBound::TensionMax), 0.0);
        for x in s {
            if x.headroom.0 < headroom.0 {
                (headroom, headroom_time) = (x.headroom, x.time);
            }
        }
        for x in s {
            if x.margin < min_margin {
                (min_margin, margin_wire, margin_time, margin_bound) =
                    (x.margin, x.binding_wire, x.time, x.binding_bound);
            }
        }
        let mut low = &s[0];
        for x in s {
            if x.frequencies[0] < low.frequencies[0] {
                low = x;
            }
        }
        let modes_at_low = std::array::from_fn(|k| ModeOut {
            frequency_hz: low.frequencies[k],
            x_m_per_sqrt_kg: low.mode_shapes[k][0],
            y_m_per_sqrt_kg: low.mode_shapes[k][1],
            phi_rad_per_sqrt_kg_m: low.mode_shapes[k][2],
        });
        let mut depth: Option<&Sample> = None;
        for &x in &cut {
            if depth.is_none_or(|d| x.depth_error.abs() > d.depth_error.abs()) {
                depth = Some(x);
            }
        }
        let required = wire_rope::required_breaking_strength(peak, run.safety_factor);
        let catalogue = Catalogue::builtin();
        let rope = catalogue.select(required, run.family).map(|r| RopeOut {
            size: r.size.clone(),
            diameter_mm: r.diameter * 1e3,
            family: r.family.clone(),
            construction: r.construction.clone(),
            breaking_strength_n: r.breaking_strength,
            description: r.describe(),
        });
        let message = rope.is_none().then(|| {
            let strongest = catalogue
                .ropes
                .iter()
                .filter(|r| run.family.admits(&r.family))
                .map(|r| r.breaking_strength)
                .fold(0.0, f64::max);
            format!(
                "none suffices: the required breaking strength {required:.1} N exceeds the strongest admitted rope of the catalogue ({strongest:.1} N)"
            )
        });
        Self {
            wires: run.wires,
            samples: s.len(),
            dt_s: run.dt,
            start_time_s: s.first().map_or(0.0, |x| x.time),
            end_time_s: s.last().map_or(0.0, |x| x.time),
            material: run.material.clone(),
            specific_energy_j_per_mm3: run.specific_energy / 1e9,
            dull_tool: run.dull_tool,
            cut_force_n: run.cut_force,
            thrust_force_n: run.thrust_force,
            cut_start_s: cut.first().map(|x| x.time),
            cut_end_s: cut.last().map(|x| x.time),
            cut_samples: cut.len(),
            max_cut_power_w: s.iter().map(|x| x.power).fold(0.0, f64::max),
            max_tension_n: peak,
            max_tension_wire: peak_wire + 1,
            max_tension_time_s: peak_time,
            min_tension_n: min_tension,
            max_motor_torque_nm: torque,
            max_motor_torque_wire: torque_wire + 1,
            max_motor_torque_time_s: s[torque_k].time,
            tension_min_n: run.tension_limits.0,
            tension_max_n: run.tension_limits.1,
            tension_objective: run.objective.to_string(),
            all_feasible: infeasible.is_empty(),
            infeasible_samples: infeasible.len(),
            first_infeasible_s: infeasible.first().map(|x| x.time),
            max_violation_n: s.iter().map(|x| x.violation).fold(0.0, f64::max),
            max_unbalanced_force_n: s.iter().map(|x| x.unbalanced[0].hypot(x.unbalanced[1])).fold(0.0, f64::max),
            max_unbalanced_moment_nm: s.iter().map(|x| x.unbalanced[2].abs()).fold(0.0, f64::max),
            min_margin_n: min_margin,
            min_margin_wire: margin_wire + 1,
            min_margin_time_s: margin_time,
            min_margin_bound: margin_bound.name().to_string(),
            min_headroom_n: headroom.0,
            min_headroom_wire: headroom.1 + 1,
            min_headroom_time_s: headroom_time,
            min_headroom_bound: headroom.2.name().to_string(),
            motor_torque_max_nm: run.motor_torque_max,
            motor: MotorOut::new(s, run.tension_limits, run.motor_torque_max),
            safety_factor: run.safety_factor,
            required_breaking_strength_n: required,
            recommended_wire: rope,
            recommended_wire_message: message,
            axial_rigidity_n: run.axial_rigidity,
            min_natural_frequency_hz: low.frequencies[0],
            min_natural_frequency_time_s: low.time,
            modes_at_min_frequency: modes_at_low,
            unstable_samples: s.iter().filter(|x| !x.stable).count(),
            max_abs_depth_error_m: depth.map(|x| x.depth_error.abs()),
            max_abs_depth_error_signed_m: depth.map(|x| x.depth_error),
            max_abs_depth_error_time_s: depth.map(|x| x.time),
        }
    }
}

/// Contiguous runs of cutting samples as (first, last) sample times.
pub fn cut_intervals(samples: &[Sample]) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    let mut start: Option<f64> = None;
    let mut last = 0.0;
    for s in samples {
        match (s.cut_active, start) {
            (true, None) => start = Some(s.time),
            (false, Some(a)) => {
                out.push((a, last));
                start = None;
            }
            _ => {}
        }
        last = s.time;
    }
    if let Some(a) = start {
        out.push((a, last));
    }
    out
}
