//! WinchDrive as a [`fmi2_export::Model`]: the table's keys mapped onto [`crate::drive`].

use std::sync::LazyLock;

use fmi2_export::masks::States;
use fmi2_export::model::no_value;
use fmi2_export::status::ok;
use fmi2_export::variables::Variables;
use fmi2_export::{Context, Experiment, Failure, Info, Model, Outcome, StateReader, StateWriter};

use crate::drive::{CHANNELS, Channel, Controller, Demand, Drives, Energies, Params};
use crate::variables::{Key, UNITS, Variable, table};

/// The GUID of modelDescription/modelDescription.xml, compiled in by build.rs.
pub const GUID: &str = env!("WINCH_DRIVE_GUID");

static TABLE: LazyLock<Variables<Key>> = LazyLock::new(|| Variables::new(table()));

static INFO: Info = Info {
    identifier: "WinchDrive",
    name: "WinchDrive",
    description: "Four winch drives of a cable-driven parallel manipulator: per wire a PM servo motor behind a gear, a digital PI current loop tuned from its bandwidth, bus-voltage and current limits with anti-windup; delivered spool torque, current, voltage, electrical power and energy",
    author: "cablecut",
    version: env!("CARGO_PKG_VERSION"),
    guid: GUID,
    log_categories: [
        "initialization",
        "fmi2Warning: not used",
        "fmi2Discard: a step that cannot be completed (too long, or a value overflowed)",
        "fmi2Error: illegal calls, bad arguments, invalid parameters",
        "fmi2Fatal: internal failure; the instance is unusable",
    ],
    units: &UNITS,
    experiment: Experiment { start: 0.0, stop: 10.0, step: 1e-3 },
    state_magic: *b"WINCHDRV",
    state_version: 1,
    documentation: DOCUMENTATION,
    no_input_derivatives: "",
};

const DOCUMENTATION: &str = "<p>FMI 2.0 Co-Simulation FMU of the four winch drives of CableCut's machine. Per wire <code>drive[i]</code>: a permanent-magnet servo motor (DC-equivalent model L di/dt = v - R i - k_t N omega) behind an ideal gear of ratio N, a digital PI current loop sampled every <code>drive.controlPeriod</code> with the voltage held in between, gains from <code>drive.bandwidth</code> by pole-zero cancellation, the current reference clamped to <code>drive.currentLimit</code> and the voltage to <code>drive.busVoltage</code>/sqrt 2, with conditional-integration anti-windup.</p>
<p>The RL circuit is integrated exactly between samples and the energy integrals in closed form, so any communication step gives the same result as its control periods, and the energy balance holds to round-off. Outputs are functions of the drive's state only: none depends directly on an input.</p>
<h2>Coupling with CableCut</h2>
<pre>CableCut wire[i].motorTorque -> WinchDrive drive[i].torqueDemand
CableCut wire[i].spoolSpeed  -> WinchDrive drive[i].speed
WinchDrive drive[i].torque   -> CableCut wire[i].driveTorque   (CableCut drive.feedback = true)</pre>
<p>Defaults: a 3,000 rpm, 600 V, ~3 kW PM servo motor class (k_t = 1.1 N.m/A power-invariant, peak current 33 A, 36 N.m) behind a 50:1 planetary gearbox: 1.8 kN.m peak at the spool, 1,960 rpm at the paper's 4.1 rad/s.</p>
";

/// The FMU's model: parameters, the demands as set, the drives' state and the loop's
/// constants (derived at initialization).
#[derive(Clone, Debug)]
pub struct WinchDrive {
    pub params: Params,
    pub demand: [Demand; CHANNELS],
    pub drives: Drives,
    /// `Some` from initialization on.
    controller: Option<Controller>,
}

impl WinchDrive {
    /// The loop's constants, once initialized.
    pub fn controller(&self) -> Option<&Controller> {
        self.controller.as_ref()
    }
}

impl Model for WinchDrive {
    type Key = Key;

    fn info() -> &'static Info {
        &INFO
    }

    fn variables() -> &'static Variables<Key> {
        &TABLE
    }

    fn new() -> Self {
        Self {
            params: Params::default(),
            demand: [Demand::default(); CHANNELS],
            drives: Drives::new(0.0),
            controller: None,
        }
    }

    /// The outputs are the state's: nothing to compute, and nothing a Set changes once
    /// stepping. In Initialization Mode with drive.startSettled they are the settled state of
    /// the inputs as set so far, what fmi2ExitInitializationMode will start from: a master
    /// that propagates the initial values (libcosim, Ecos, run.py) hands CableCut the torques
    /// the drives will hold at the start.
    fn update_outputs(&mut self, cx: &Context) -> Result<(), Failure> {
        if cx.state == States::INITIALIZATION_MODE && self.params.start_settled {
            self.drives = Drives::new(cx.time);
            if let Ok(c) = self.params.controller() {
                self.drives.settle(&c, &self.demand);
            }
        }
        Ok(())
    }

    fn get_real(&self, var: &Variable) -> Option<f64> {
        use Key::*;
        let p = &self.params;
        let ch = |i: usize| &self.drives.channels[i];
        Some(match var.key {
            TorqueConstant => p.motor.torque_constant,
            Resistance => p.motor.resistance,
            Inductance => p.motor.inductance,
            GearRatio => p.gear_ratio,
            BusVoltage => p.bus_voltage,
            CurrentLimit => p.current_limit,
            Bandwidth => p.bandwidth,
            ControlPeriod => p.control_period,
            TorqueDemand(i) => self.demand[i].torque,
            Speed(i) => self.demand[i].speed,
            Torque(i) => ch(i).torque(p),
            Current(i) => ch(i).current,
            Voltage(i) => ch(i).voltage,
            Power(i) => ch(i).power(),
            Energy(i) => ch(i).energy.electrical,
            CurrentReference(i) => ch(i).reference,
            CopperLoss(i) => ch(i).energy.copper,
            MechanicalEnergy(i) => ch(i).energy.mechanical,
            Feedforward | AntiWindup | StartSettled | Saturated(_) => return None,
        })
    }

    fn set_real(&mut self, var: &Variable, v: f64, _cx: &Context) -> Result<(), Failure> {
        use Key::*;
        let p = &mut self.params;
        match var.key {
            TorqueDemand(i) => self.demand[i].torque = v,
            Speed(i) => self.demand[i].speed = v,
            TorqueConstant => p.motor.torque_constant = v,
            Resistance => p.motor.resistance = v,
            Inductance => p.motor.inductance = v,
            GearRatio => p.gear_ratio = v,
            BusVoltage => p.bus_voltage = v,
            CurrentLimit => p.current_limit = v,
            Bandwidth => p.bandwidth = v,
            ControlPeriod => p.control_period = v,
            _ => return Err(no_value(var)),
        }
        Ok(())
    }

    fn get_boolean(&self, var: &Variable) -> Option<bool> {
        Some(match var.key {
            Key::Feedforward => self.params.feedforward,
            Key::AntiWindup => self.params.anti_windup,
            Key::StartSettled => self.params.start_settled,
            Key::Saturated(i) => self.drives.channels[i].saturated,
            _ => return None,
        })
    }

    fn set_boolean(&mut self, var: &Variable, v: bool, _cx: &Context) -> Result<(), Failure> {
        match var.key {
            Key::Feedforward => self.params.feedforward = v,
            Key::AntiWindup => self.params.anti_windup = v,
            Key::StartSettled => self.params.start_settled = v,
            _ => return Err(no_value(var)),
        }
        Ok(())
    }

    /// Validates the parameters, derives the loop's gains, and starts the drives (settled
    /// on the inputs as set, or de-energized) with their first sample at the start time.
    fn initialize(&mut self, cx: &Context) -> Outcome {
        let c = self.params.controller().map_err(|e| Failure::error(e.to_string()))?;
        self.controller = Some(c);
        self.drives = Drives::new(cx.time);
        if self.params.start_settled {
            self.drives.settle(&c, &self.demand);
        }
        if cx.log.events_on() {
            cx.log.event(&format!(
                "current loop: K_p = {:.4} V/A, K_i = {:.4} V/(A.s), closed-loop pole {:.6} per {} s, voltage limit {} V",
                c.kp,
                c.ki_ts / c.params.control_period,
                c.loop_pole,
                c.params.control_period,
                c.voltage_limit
            ));
        }
        ok()
    }

    /// Demands held from `cx.time` (= `tc`) to `tc + h`; a failed step leaves the drives
    /// as they were.
    fn do_step(&mut self, tc: f64, h: f64, cx: &Context) -> Outcome {
        let c = self.controller.ok_or_else(|| Failure::error("fmi2DoStep before initialization"))?;
        let mut next = self.drives;
        next.advance(&c, cx.time, tc + h, &self.demand).map_err(|e| Failure::discard(format!("t = {tc} s: {e}")))?;
        self.drives = next;
        ok()
    }

    /// The drives' state: whether initialized, the sampling clock, per channel current,
    /// integrator, held voltage, reference, flags and energies.
    fn save(&self, w: &mut StateWriter) {
        w.bool(self.controller.is_some());
        w.f64(self.drives.origin);
        w.u64(self.drives.next_sample);
        for ch in &self.drives.channels {
            w.f64s(&[ch.current, ch.integrator, ch.voltage, ch.reference]);
            w.bool(ch.limited);
            w.bool(ch.saturated);
            w.f64s(&[ch.energy.electrical, ch.energy.copper, ch.energy.mechanical]);
        }
    }

    fn load(&mut self, r: &mut StateReader) -> Result<(), String> {
        let initialized = r.bool()?;
        self.controller = if initialized { Some(self.params.controller().map_err(|e| e.to_string())?) } else { None };
        self.drives.origin = r.finite("the sampling origin")?;
        self.drives.next_sample = r.u64()?;
        for k in 0..CHANNELS {
            let mut v = [0.0; 4];
            r.finites(&mut v, "a drive current, integrator, voltage or reference")?;
            let (limited, saturated) = (r.bool()?, r.bool()?);
            let mut e = [0.0; 3];
            r.finites(&mut e, "a drive energy")?;
            let ch = Channel {
                current: v[0],
                integrator: v[1],
                voltage: v[2],
                reference: v[3],
                limited,
                saturated,
                energy: Energies { electrical: e[0], copper: e[1], mechanical: e[2] },
            };
            if let Some(c) = &self.controller {
                if ch.voltage.abs() > c.voltage_limit || ch.reference.abs() > c.params.current_limit {
                    return Err(format!("drive[{}]: voltage or current reference beyond its limit", k + 1));
                }
            }
            if ch.energy.copper < 0.0 {
                return Err(format!("drive[{}]: negative copper loss", k + 1));
            }
            self.drives.channels[k] = ch;
        }
        Ok(())
    }
}
