//! The physics of one winch drive: a permanent-magnet servo motor behind an ideal gear, fed
//! by a digital PI current loop with bus-voltage and current limits. Pure Rust, SI units,
//! no FFI and no I/O. Equation numbers refer to docs/winch-drive.md.
//!
//! The motor is the DC-equivalent (power-invariant q-axis) model of a PM synchronous motor,
//!
//! ```text
//! L di/dt = v − R i − k_e ω_m,   k_e = k_t,   ω_m = N ω,   T = N k_t i          (1)
//! ```
//!
//! with ω the spool speed, N the gear ratio and T the torque delivered at the spool. The
//! current loop samples i every control period T_s and holds its voltage over the period
//! (ZOH); between samples, with v and ω constant, (1) is integrated exactly (eq. 2), and the
//! energy integrals ∫v i, ∫R i², ∫k_e ω_m i in closed form (eq. 6), so that
//! ∫v i dt = ∫T ω dt + ∫R i² dt + ΔL i²/2 holds to round-off for any communication step.

/// Number of winches of the packaged machine.
pub const CHANNELS: usize = 4;

/// The motor of every winch (one type for all four).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Motor {
    /// k_t, N·m/A; also the back-EMF constant k_e in V·s/rad (SI, power-invariant frame).
    pub torque_constant: f64,
    /// R, Ω (per phase).
    pub resistance: f64,
    /// L, H (per phase, L_d = L_q).
    pub inductance: f64,
}

/// The parameters of the drives: motor, gear, inverter and current loop.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    pub motor: Motor,
    /// N: motor turns per spool turn (ideal, lossless gear).
    pub gear_ratio: f64,
    /// V_dc: DC-link voltage of the inverter, V.
    pub bus_voltage: f64,
    /// I_max: largest current the drive commands (the motor's peak current), A.
    pub current_limit: f64,
    /// f_bw: design bandwidth of the current loop, Hz.
    pub bandwidth: f64,
    /// T_s: sampling period of the current loop, s.
    pub control_period: f64,
    /// Add k_e ω_m to the PI's voltage (back-EMF feedforward).
    pub feedforward: bool,
    /// Conditional integration: the integrator holds while the voltage is limited and its
    /// error would drive it further into the limit.
    pub anti_windup: bool,
    /// Start in steady state on the demands and speeds given at initialization
    /// ([`Drives::settle`]); false: de-energized.
    pub start_settled: bool,
}

impl Default for Params {
    /// A 3,000 rpm, ~3 kW, 600 V PM servo motor class (Siemens 1FK7 / Kollmorgen AKM /
    /// Beckhoff AM8 size 6, stall torque ≈ 11 N·m, peak ≈ 36 N·m) behind a 50:1 two-stage
    /// planetary gearbox, in the power-invariant frame: k_t = k_t,rms/√3 with k_t,rms ≈ 1.9
    /// N·m/A_rms, R and L half the datasheets' line-to-line values. Representative values
    /// of the class, not one datasheet's (docs/winch-drive.md).
    fn default() -> Self {
        Self {
            motor: Motor { torque_constant: 1.1, resistance: 0.4, inductance: 4e-3 },
            gear_ratio: 50.0,
            bus_voltage: 600.0,
            current_limit: 33.0,
            bandwidth: 1000.0,
            control_period: 62.5e-6,
            feedforward: true,
            anti_windup: true,
            start_settled: true,
        }
    }
}

/// A parameter the drive cannot work with: its field name and why.
#[derive(Clone, Debug, PartialEq)]
pub struct InvalidParameter {
    /// The [`Params`] field, e.g. `motor.resistance`.
    pub field: &'static str,
    pub reason: String,
}

impl std::fmt::Display for InvalidParameter {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "invalid parameter {}: {}", self.field, self.reason)
    }
}

/// The current loop's constants, derived from [`Params`] by [`Params::controller`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Controller {
    pub params: Params,
    /// τ_e = L/R, s.
    pub time_constant: f64,
    /// a = e^(−T_s/τ_e): the sampled plant's pole.
    pub plant_pole: f64,
    /// p = e^(−ω_c T_s): the closed loop's pole (eq. 4).
    pub loop_pole: f64,
    /// K_p, V/A (eq. 4).
    pub kp: f64,
    /// K_i T_s, V/A: the integrator's gain per sample (eq. 4).
    pub ki_ts: f64,
    /// V_max = V_dc/√2: the largest voltage the inverter makes (eq. 5).
    pub voltage_limit: f64,
}

impl Params {
    /// ω_c = 2π f_bw, rad/s.
    pub fn angular_bandwidth(&self) -> f64 {
        std::f64::consts::TAU * self.bandwidth
    }

    /// V_max = V_dc/√2 (eq. 5): with space-vector PWM in its linear range the phase voltage
    /// reaches V_dc/√3 in amplitude, and the power-invariant transform scales it by √(3/2).
    pub fn voltage_limit(&self) -> f64 {
        self.bus_voltage / std::f64::consts::SQRT_2
    }

    /// Checks the parameters and derives the loop's gains by pole-zero cancellation of the
    /// sampled plant (eq. 4).
    pub fn controller(&self) -> Result<Controller, InvalidParameter> {
        let positive = |field: &'static str, v: f64| {
            if v > 0.0 && v.is_finite() {
                Ok(())
            } else {
                Err(InvalidParameter { field, reason: format!("{v} must be positive") })
            }
        };
        let m = &self.motor;
        positive("motor.torqueConstant", m.torque_constant)?;
        positive("motor.resistance", m.resistance)?;
        positive("motor.inductance", m.inductance)?;
        positive("gear.ratio", self.gear_ratio)?;
        positive("drive.busVoltage", self.bus_voltage)?;
        positive("drive.currentLimit", self.current_limit)?;
        positive("drive.bandwidth", self.bandwidth)?;
        positive("drive.controlPeriod", self.control_period)?;
        if !(self.bandwidth * self.control_period <= 0.5) {
            return Err(InvalidParameter {
                field: "drive.bandwidth",
                reason: format!(
                    "{} Hz is above half the sampling rate 1/drive.controlPeriod = {} Hz",
                    self.bandwidth,
                    1.0 / self.control_period
                ),
            });
        }
        let time_constant = m.inductance / m.resistance;
        let x = self.control_period / time_constant;
        let plant_pole = (-x).exp();
        let loop_pole = (-self.angular_bandwidth() * self.control_period).exp();
        // K_p = R (1 − p)/(1 − a), K_i T_s = K_p (1 − a) = R (1 − p).
        let one_minus_p = -(-self.angular_bandwidth() * self.control_period).exp_m1();
        let kp = m.resistance * one_minus_p / -(-x).exp_m1();
        let ki_ts = m.resistance * one_minus_p;
        if !(kp.is_finite() && ki_ts.is_finite()) {
            return Err(InvalidParameter {
                field: "motor.inductance",
                reason: "the current loop's gains overflow (L/R against drive.controlPeriod)".into(),
            });
        }
        Ok(Controller {
            params: *self,
            time_constant,
            plant_pole,
            loop_pole,
            kp,
            ki_ts,
            voltage_limit: self.voltage_limit(),
        })
    }
}

/// What a winch's drive is told over a communication step (held constant).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Demand {
    /// Torque wanted at the spool, N·m.
    pub torque: f64,
    /// ω: spool speed, rad/s.
    pub speed: f64,
}

/// Energies since the start, J.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Energies {
    /// ∫v i dt: electrical energy into the motor terminals.
    pub electrical: f64,
    /// ∫R i² dt: copper loss.
    pub copper: f64,
    /// ∫T ω dt = ∫k_e ω_m i dt: mechanical energy delivered at the spool.
    pub mechanical: f64,
}

/// The state of one channel: the motor current and the controller's memory.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Channel {
    /// i, A.
    pub current: f64,
    /// The PI's integrator, V.
    pub integrator: f64,
    /// v: the voltage the last sample applied, held until the next (ZOH), V.
    pub voltage: f64,
    /// i*: the current reference of the last sample, A.
    pub reference: f64,
    /// The last sample limited its reference or its voltage.
    pub limited: bool,
    /// Some part of the last communication step was driven by a limited sample.
    pub saturated: bool,
    pub energy: Energies,
}

impl Channel {
    /// T = N k_t i: the torque delivered at the spool, N·m.
    pub fn torque(&self, p: &Params) -> f64 {
        p.gear_ratio * p.motor.torque_constant * self.current
    }

    /// v i: electrical power at the motor terminals, W.
    pub fn power(&self) -> f64 {
        self.voltage * self.current
    }

    /// L i²/2: energy in the motor's inductance, J.
    pub fn magnetic_energy(&self, p: &Params) -> f64 {
        0.5 * p.motor.inductance * self.current * self.current
    }

    /// The steady state for demand `d` held: i = i* (clamped to the limit), v = R i + k_e ω_m
    /// within the voltage limit (where the limit binds, the current that voltage holds), and
    /// the integrator that makes the next sample apply v again (eqs. 1 and 3 at rest).
    fn settle(&mut self, c: &Controller, d: &Demand) {
        let p = &c.params;
        let (kt, n, r) = (p.motor.torque_constant, p.gear_ratio, p.motor.resistance);
        let reference = (d.torque / (n * kt)).clamp(-p.current_limit, p.current_limit);
        let emf = kt * n * d.speed;
        let wanted = r * reference + emf;
        let voltage = wanted.clamp(-c.voltage_limit, c.voltage_limit);
        let current = if voltage == wanted { reference } else { (voltage - emf) / r };
        let feedforward = if p.feedforward { emf } else { 0.0 };
        self.integrator = voltage - feedforward - c.kp * (reference - current);
        self.current = current;
        self.voltage = voltage;
        self.reference = reference;
    }

    /// One sample of the current loop (eqs. 3–5) at speed ω and torque demand T*.
    fn sample(&mut self, c: &Controller, d: &Demand) {
        let p = &c.params;
        let (kt, n) = (p.motor.torque_constant, p.gear_ratio);
        let wanted = d.torque / (n * kt);
        let reference = wanted.clamp(-p.current_limit, p.current_limit);
        let error = reference - self.current;
        let feedforward = if p.feedforward { kt * n * d.speed } else { 0.0 };
        let unlimited = c.kp * error + self.integrator + feedforward;
        let voltage = unlimited.clamp(-c.voltage_limit, c.voltage_limit);
        let voltage_limited = voltage != unlimited;
        // Integrating would push the voltage further beyond the limit it is held at.
        let winding = voltage_limited && (error > 0.0) == (unlimited > voltage);
        if !(p.anti_windup && winding) {
            self.integrator += c.ki_ts * error;
        }
        self.reference = reference;
        self.voltage = voltage;
        self.limited = voltage_limited || wanted.abs() > p.current_limit;
    }

    /// Eq. (1) over τ with v and ω_m held: the current exactly (eq. 2) and the energy
    /// integrals in closed form (eq. 6).
    fn hold(&mut self, c: &Controller, speed: f64, e: &Exponentials) {
        let p = &c.params;
        let (r, kt) = (p.motor.resistance, p.motor.torque_constant);
        let emf = kt * p.gear_ratio * speed;
        let i0 = self.current;
        // i(s) = i_∞ + (i0 − i_∞) e^(−s/τ_e), i_∞ = (v − e)/R.
        let d = i0 - (self.voltage - emf) / r;
        let i1 = i0 - d * e.one_minus_e;
        // ∫i ds = τ (i0 − d ψ), ∫i² ds = τ (i0² − 2 i0 d ψ + d² χ).
        let int_i = e.tau * (i0 - d * e.psi);
        let int_i2 = e.tau * (i0 * i0 - 2.0 * i0 * d * e.psi + d * d * e.chi);
        let en = &mut self.energy;
        en.electrical += self.voltage * int_i;
        en.mechanical += emf * int_i;
        en.copper += r * int_i2;
        self.current = i1;
        self.saturated |= self.limited;
    }
}

/// The exponential functions of x = τ/τ_e that (2) and (6) need, accurate for small x.
struct Exponentials {
    tau: f64,
    /// 1 − e^(−x).
    one_minus_e: f64,
    /// ψ(x) = 1 − (1 − e^(−x))/x.
    psi: f64,
    /// χ(x) = 1 − 2 (1 − e^(−x))/x + (1 − e^(−2x))/(2x).
    chi: f64,
}

impl Exponentials {
    fn new(tau: f64, time_constant: f64) -> Self {
        let x = tau / time_constant;
        let one_minus_e = -(-x).exp_m1();
        let (psi, chi) = if x < 1.0 {
            // ψ = Σ_{n≥1} −(−x)^n/(n+1)!, χ = Σ_{n≥2} (−x)^n (2^n − 2)/(n+1)!: no cancellation.
            let (mut psi, mut chi) = (0.0, 0.0);
            let mut term = 1.0; // (−x)^n/(n+1)!
            let mut two_n = 1.0;
            for n in 1..=24 {
                term *= -x / (n as f64 + 1.0);
                two_n *= 2.0;
                psi -= term;
                chi += term * (two_n - 2.0);
            }
            (psi, chi)
        } else {
            let phi1 = one_minus_e / x;
            let phi2 = -(-2.0 * x).exp_m1() / (2.0 * x);
            (1.0 - phi1, 1.0 - 2.0 * phi1 + phi2)
        };
        Self { tau, one_minus_e, psi, chi }
    }
}

/// A step that cannot be computed.
#[derive(Clone, Debug, PartialEq)]
pub enum StepError {
    /// More control periods than [`MAX_PERIODS`] in one step.
    TooLong { periods: f64 },
    /// A current or energy overflowed (inputs far outside any motor's range).
    NonFinite { channel: usize },
}

impl std::fmt::Display for StepError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            StepError::TooLong { periods } => write!(
                f,
                "the step spans {periods:.3e} control periods, more than {MAX_PERIODS:e}; use shorter communication steps"
            ),
            StepError::NonFinite { channel } => {
                write!(f, "drive[{}]: the current or an energy is no longer finite", channel + 1)
            }
        }
    }
}

/// The most control periods one step may span (the bound of its loop).
pub const MAX_PERIODS: f64 = 1e8;

/// The four drives and their common sampling clock.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Drives {
    pub channels: [Channel; CHANNELS],
    /// Time of sample 0 (the start time), s.
    pub origin: f64,
    /// Index of the next sample: it falls at `origin + next_sample · T_s`.
    pub next_sample: u64,
}

impl Drives {
    /// De-energized drives (i = 0, v = 0) whose first sample falls at `origin`.
    pub fn new(origin: f64) -> Self {
        Self { origin, ..Self::default() }
    }

    /// Every channel in the steady state of its demand (a winch holding its load at the start).
    pub fn settle(&mut self, c: &Controller, demand: &[Demand; CHANNELS]) {
        for (ch, d) in self.channels.iter_mut().zip(demand) {
            ch.settle(c, d);
        }
    }

    /// Advances from `t` to `t1` with the demands held: samples of the loop at
    /// `origin + k T_s` in [t, t1), eq. (1) integrated exactly in between. A sample within
    /// 10⁻⁶ T_s of a communication point is taken at that point.
    pub fn advance(&mut self, c: &Controller, t: f64, t1: f64, demand: &[Demand; CHANNELS]) -> Result<(), StepError> {
        let ts = c.params.control_period;
        let periods = (t1 - t) / ts;
        if !(periods <= MAX_PERIODS) {
            return Err(StepError::TooLong { periods });
        }
        let slack = 1e-6 * ts;
        for ch in &mut self.channels {
            ch.saturated = false;
        }
        let mut now = t;
        // Bounded: each pass takes a sample or ends the step; samples are at most h/T_s + 2.
        loop {
            let next = self.origin + self.next_sample as f64 * ts;
            if next <= now + slack {
                for (ch, d) in self.channels.iter_mut().zip(demand) {
                    ch.sample(c, d);
                }
                self.next_sample += 1;
                continue;
            }
            let end = if next >= t1 - slack { t1 } else { next };
            if end > now {
                let e = Exponentials::new(end - now, c.time_constant);
                for (ch, d) in self.channels.iter_mut().zip(demand) {
                    ch.hold(c, d.speed, &e);
                }
            }
            now = end;
            if end == t1 {
                break;
            }
        }
        for (k, ch) in self.channels.iter().enumerate() {
            let en = &ch.energy;
            if ![ch.current, ch.integrator, en.electrical, en.copper, en.mechanical].iter().all(|v| v.is_finite()) {
                return Err(StepError::NonFinite { channel: k });
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The series and the closed forms of ψ and χ agree where they meet, and match a direct
    /// quadrature of their defining integrals.
    #[test]
    fn exponential_functions_are_accurate() {
        for x in [1e-9, 1e-4, 0.00625, 0.3, 0.999_999, 1.0, 2.0, 40.0] {
            let e = Exponentials::new(x, 1.0);
            // Quadrature of ∫0^1 e^(−x u) du = 1 − ψ and ∫0^1 (1 − e^(−xu))² du = χ.
            let n = 200_000;
            let (mut q1, mut q2) = (0.0, 0.0);
            for k in 0..n {
                let u = (k as f64 + 0.5) / n as f64;
                q1 += (-x * u).exp() / n as f64;
                q2 += (-(-x * u).exp_m1()).powi(2) / n as f64;
            }
            assert!(((1.0 - e.psi) - q1).abs() <= 1e-8 * q1, "ψ({x})");
            assert!((e.chi - q2).abs() <= 1e-7 * q2.max(1e-300), "χ({x}): {} vs {q2}", e.chi);
        }
    }
}
