//! PlatformVibration as a [`fmi2_export::Model`]: the table's keys mapped onto
//! [`crate::vibration`], one `match` per direction.

use std::sync::LazyLock;

use fmi2_export::model::no_value;
use fmi2_export::types::fmi2Status;
use fmi2_export::variables::{Variables, fmi_name};
use fmi2_export::{Context, Experiment, Failure, Info, Model, Outcome, StateReader, StateWriter, States};

use crate::variables::{Input, Key, UNITS, Variable, table};
use crate::vibration::{Inertia, Stiffness, Vec2, Vibration, VibrationError, Wrench, surface_normal, tip_deviation};

/// The one place model errors become FMI statuses: a step whose physics cannot go on is
/// discarded, a parameter out of its domain is an error.
pub fn model_failure(e: &VibrationError) -> Failure {
    match e {
        VibrationError::NoModes { .. } | VibrationError::NonFinite { .. } => Failure::discard(e.to_string()),
        VibrationError::InvalidParameter { name, reason } => {
            Failure::error(format!("invalid parameter {}: {reason}", fmi_name(&TABLE, name)))
        }
    }
}

/// The paper's values at t = 0, CableCut's outputs there (Section 3 scenario, the installed
/// rope's E·A; a test checks them against `cablecut::model`): the start values of the inputs,
/// so that an unconnected FMU runs on a positive definite K.
pub mod paper {
    /// K at t = 0: xx, xy, xphi, yy, yphi, phiphi (N/m, N/m, N/rad, N/m, N/rad, N·m/rad).
    pub const STIFFNESS: [f64; 6] = [
        9461980.012951378,
        1799797.4380116495,
        201760.53594410376,
        7738451.501056472,
        -211475.6056216511,
        17125.193077241198,
    ];
    /// P at t = 0 (m).
    pub const PLATFORM: [f64; 2] = [-0.42915583361551607, -0.21073780897044464];
    /// The tool tip C₂ at t = 0 (m).
    pub const TOOL: [f64; 2] = [-0.44811341641643593, -0.42742397191888626];
    /// m (kg) and I_z (kg·m²) of Section 3.
    pub const MASS: f64 = 2.0;
    pub const INERTIA: f64 = 0.0144;
    /// W1 and W2 (m) of Section 3.
    pub const W1: [f64; 2] = [-0.25, -0.4];
    pub const W2: [f64; 2] = [0.5, -0.3];
}

/// ζ of every mode: a few per cent, what steel wire ropes' inter-strand friction and the
/// platform's joints give a cable robot (see docs/platform-vibration.md).
pub const DEFAULT_DAMPING_RATIO: f64 = 0.03;

/// The Real inputs as the host set them, one element per input variable ([`Input`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inputs(pub [f64; Input::COUNT]);

impl Inputs {
    #[inline]
    pub fn get(&self, i: Input) -> f64 {
        self.0[i as usize]
    }

    /// K from its six inputs, symmetric by construction.
    pub fn stiffness(&self) -> Stiffness {
        let mut k = Stiffness::zeros();
        for (i, r, c) in Input::STIFFNESS {
            (k[(r, c)], k[(c, r)]) = (self.get(i), self.get(i));
        }
        k
    }

    /// w = (excitation.Fx, .Fy, .Mz).
    pub fn excitation(&self) -> Wrench {
        Wrench::new(self.get(Input::ExcitationFx), self.get(Input::ExcitationFy), self.get(Input::ExcitationMz))
    }

    /// r = C₂ − P in the base frame: tool − platform.
    pub fn tip_offset(&self) -> Vec2 {
        Vec2::new(
            self.get(Input::ToolX) - self.get(Input::PlatformX),
            self.get(Input::ToolY) - self.get(Input::PlatformY),
        )
    }
}

static TABLE: LazyLock<Variables<Key>> = LazyLock::new(|| Variables::new(table()));

/// The GUID of modelDescription/modelDescription.xml, compiled in by build.rs.
pub const GUID: &str = env!("PLATFORM_VIBRATION_GUID");

/// The modelIdentifier, also the name of the shared library in the .fmu.
pub const MODEL_IDENTIFIER: &str = "PlatformVibration";

static INFO: Info = Info {
    identifier: MODEL_IDENTIFIER,
    name: "PlatformVibration",
    description: "Small vibration of CableCut's platform about its planned path: M dq'' + C dq' + K dq = w with K and w held over each step and integrated exactly (modal closed form, modal damping); the tool tip's deviation along the surface normal for CableCut's cut.depthDeviation",
    author: "cablecut",
    version: env!("CARGO_PKG_VERSION"),
    guid: GUID,
    log_categories: [
        "initialization, K positive definite again",
        "fmi2Warning: K not positive definite (the deviation grows)",
        "fmi2Discard: a step that cannot be completed (no modes of K, the deviation overflowed)",
        "fmi2Error: illegal calls, bad arguments, invalid parameters",
        "fmi2Fatal: internal failure; the instance is unusable",
    ],
    units: &UNITS,
    // 10 s as CableCut's paper run, at a step well below a twentieth of the shortest period
    // (exactness makes any step stable and exact; the step only samples the output).
    experiment: Experiment { start: 0.0, stop: 10.0, step: 1e-3 },
    state_magic: *b"PLATVIBR",
    state_version: 1,
    documentation: DOCUMENTATION,
    no_input_derivatives: "; inputs are held over each step",
};

const DOCUMENTATION: &str = "<p>FMI 2.0 Co-Simulation FMU of the small vibration of CableCut's platform about its planned path: <code>M dq'' + C dq' + K dq = w</code>, q = (x, y, phi), M = diag(m, m, I_z), K from CableCut's <code>stiffness.*</code> outputs, w from its <code>wrench.unbalanced.*</code>, modal damping with one ratio zeta. Over each communication step K and w are held and the linear system is integrated exactly (closed-form modal solution), so any step size is stable and has no frequency error.</p>
<h2>Coupling with CableCut</h2>
<p>CableCut <code>stiffness.xx … stiffness.phiphi</code> → the inputs of the same names; <code>wrench.unbalanced.Fx/.Fy/.Mz</code> → <code>excitation.Fx/.Fy/.Mz</code>; <code>platform.x/.y</code>, <code>tool.x/.y</code> → the inputs of the same names; and <code>deviation.depth</code> → CableCut's <code>cut.depthDeviation</code> (positive cuts deeper; no gain). No output depends directly on the stiffness or excitation inputs, so the loop has no algebraic loop.</p>
<p>With no inputs set it holds the paper's K at t = 0 and stays at rest.</p>
";

/// The FMU's model: the vibration (parameters and state), the workpiece and the inputs.
#[derive(Clone, Debug)]
pub struct PlatformVibration {
    pub vibration: Vibration,
    pub w1: Vec2,
    pub w2: Vec2,
    pub inputs: Inputs,
    /// K was positive definite at the last step (warnings are logged on a change).
    was_stable: bool,
}

impl Model for PlatformVibration {
    type Key = Key;

    fn info() -> &'static Info {
        &INFO
    }

    fn variables() -> &'static Variables<Key> {
        &TABLE
    }

    fn new() -> Self {
        let mut inputs = Inputs([0.0; Input::COUNT]);
        for ((i, _, _), v) in Input::STIFFNESS.into_iter().zip(paper::STIFFNESS) {
            inputs.0[i as usize] = v;
        }
        for (i, v) in [
            (Input::PlatformX, paper::PLATFORM[0]),
            (Input::PlatformY, paper::PLATFORM[1]),
            (Input::ToolX, paper::TOOL[0]),
            (Input::ToolY, paper::TOOL[1]),
        ] {
            inputs.0[i as usize] = v;
        }
        Self {
            vibration: Vibration::new(Inertia { mass: paper::MASS, inertia: paper::INERTIA }, DEFAULT_DAMPING_RATIO),
            w1: Vec2::from(paper::W1),
            w2: Vec2::from(paper::W2),
            inputs,
            was_stable: true,
        }
    }

    /// The outputs are the state and cheap functions of the inputs: read when asked.
    fn update_outputs(&mut self, _cx: &Context) -> Result<(), Failure> {
        Ok(())
    }

    fn get_real(&self, var: &Variable) -> Option<f64> {
        use Key::*;
        let v = &self.vibration;
        let motion = &v.motion;
        Some(match var.key {
            Deviation(k) => motion.dq[k],
            Rate(k) => motion.dv[k],
            TipX => self.tip().x,
            TipY => self.tip().y,
            Normal => self.normal_deviation(),
            Depth => -self.normal_deviation(),
            Input(i) => self.inputs.get(i),
            Mass => v.inertia.mass,
            Inertia => v.inertia.inertia,
            DampingRatio => v.damping_ratio,
            W1X => self.w1.x,
            W1Y => self.w1.y,
            W2X => self.w2.x,
            W2Y => self.w2.y,
        })
    }

    fn set_real(&mut self, var: &Variable, x: f64, cx: &Context) -> Result<(), Failure> {
        use Key::*;
        let v = &mut self.vibration;
        match var.key {
            Input(i) => self.inputs.0[i as usize] = x,
            Mass => v.inertia.mass = x,
            Inertia => v.inertia.inertia = x,
            DampingRatio => {
                // Tunable: between steps a value must be valid at once.
                if cx.state == States::STEP_COMPLETE && !(x >= 0.0) {
                    return Err(Failure::error(format!("{} = {x} refused: it cannot be negative", var.name)));
                }
                v.damping_ratio = x;
            }
            W1X => self.w1.x = x,
            W1Y => self.w1.y = x,
            W2X => self.w2.x = x,
            W2Y => self.w2.y = x,
            _ => return Err(no_value(var)),
        }
        Ok(())
    }

    fn initialize(&mut self, cx: &Context) -> Outcome {
        self.vibration.validate().map_err(|e| model_failure(&e))?;
        if self.w1 == self.w2 {
            return Err(Failure::error(format!(
                "invalid parameter {}: W2 must differ from W1 (the surface has no extent)",
                fmi_name(&TABLE, "w2")
            )));
        }
        cx.log.event(&format!("at rest on the planned path at t = {} s", cx.time));
        Ok(fmi2Status::fmi2OK)
    }

    /// K and w held over [tc, tc + h]: the exact flow of the linear system.
    fn do_step(&mut self, tc: f64, h: f64, cx: &Context) -> Outcome {
        let (k, w) = (self.inputs.stiffness(), self.inputs.excitation());
        let step = self.vibration.step(tc, h, &k, &w).map_err(|e| model_failure(&e))?;
        let mut status = fmi2Status::fmi2OK;
        if !step.stable {
            status = fmi2Status::fmi2Warning;
            if self.was_stable {
                cx.log.log(
                    fmi2Status::fmi2Warning,
                    &format!(
                        "t = {tc} s: the stiffness K is not positive definite (lowest eigenvalue of M^-1 K {} 1/s^2): the deviation of that mode grows; it is integrated as it is",
                        step.lowest_eigenvalue
                    ),
                );
            }
        } else if !self.was_stable && cx.log.events_on() {
            cx.log.event(&format!("t = {tc} s: K positive definite again"));
        }
        self.was_stable = step.stable;
        Ok(status)
    }

    /// δq, δq̇ and the stability flag; the modes are a cache of K and M, recomputed.
    fn save(&self, w: &mut StateWriter) {
        let m = &self.vibration.motion;
        w.f64s(m.dq.as_slice());
        w.f64s(m.dv.as_slice());
        w.bool(self.was_stable);
    }

    fn load(&mut self, r: &mut StateReader) -> Result<(), String> {
        let mut x = [0.0; 6];
        r.finites(&mut x, "a deviation or its rate")?;
        let m = &mut self.vibration.motion;
        m.dq.copy_from_slice(&x[..3]);
        m.dv.copy_from_slice(&x[3..]);
        self.was_stable = r.bool()?;
        Ok(())
    }
}

impl PlatformVibration {
    /// δtip = (δx, δy) + δφ perp(r), r = tool − platform.
    fn tip(&self) -> Vec2 {
        tip_deviation(&self.vibration.motion.dq, &self.inputs.tip_offset())
    }

    /// δtip · n, n the outward surface normal.
    fn normal_deviation(&self) -> f64 {
        self.tip().dot(&surface_normal(&self.w1, &self.w2))
    }
}
