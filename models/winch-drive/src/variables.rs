//! WinchDrive's one table of FMI variables. The XML, the value-reference dispatch, the
//! documentation and the serialized state are views of [`table`]; start values are read off
//! a fresh model ([`crate::drive::Params::default`]).

use fmi2_export::variables::{Base, DisplayUnit, Table};
pub use fmi2_export::variables::{Causality, Type, Unit};

use crate::drive::CHANNELS;

/// A row of WinchDrive's table.
pub type Variable = fmi2_export::Variable<Key>;

/// Typed key of a variable; channel indices are 0-based.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Key {
    // Parameters, shared by the four drives.
    TorqueConstant,
    Resistance,
    Inductance,
    GearRatio,
    BusVoltage,
    CurrentLimit,
    Bandwidth,
    ControlPeriod,
    Feedforward,
    AntiWindup,
    StartSettled,
    // Inputs
    TorqueDemand(usize),
    Speed(usize),
    // Outputs
    Torque(usize),
    Current(usize),
    Voltage(usize),
    Power(usize),
    Energy(usize),
    Saturated(usize),
    CurrentReference(usize),
    CopperLoss(usize),
    MechanicalEnergy(usize),
}

const Z: Base = Base::ZERO;
const fn unit(name: &'static str, base: Base, display: &'static [DisplayUnit]) -> Unit {
    Unit { name, base, display }
}

/// The units of WinchDrive's `<UnitDefinitions>`.
pub mod units {
    use super::*;
    pub const S: Unit = unit("s", Base { s: 1, ..Z }, &[DisplayUnit { name: "us", factor: 1e6 }]);
    pub const A: Unit = unit("A", Base { a: 1, ..Z }, &[]);
    pub const V: Unit = unit("V", Base { kg: 1, m: 2, s: -3, a: -1, ..Z }, &[]);
    pub const W: Unit = unit("W", Base { kg: 1, m: 2, s: -3, ..Z }, &[DisplayUnit { name: "kW", factor: 1e-3 }]);
    pub const J: Unit = unit("J", Base { kg: 1, m: 2, s: -2, ..Z }, &[DisplayUnit { name: "kJ", factor: 1e-3 }]);
    pub const OHM: Unit = unit("Ohm", Base { kg: 1, m: 2, s: -3, a: -2, ..Z }, &[]);
    pub const H: Unit = unit("H", Base { kg: 1, m: 2, s: -2, a: -2, ..Z }, &[DisplayUnit { name: "mH", factor: 1e3 }]);
    pub const N_M_PER_A: Unit = unit("N.m/A", Base { kg: 1, m: 2, s: -2, a: -1, ..Z }, &[]);
    pub const N_M: Unit = unit("N.m", Base { kg: 1, m: 2, s: -2, ..Z }, &[]);
    pub const RAD_PER_S: Unit = unit(
        "rad/s",
        Base { s: -1, rad: 1, ..Z },
        &[DisplayUnit { name: "rpm", factor: 60.0 / std::f64::consts::TAU }],
    );
    pub const HZ: Unit = unit("Hz", Base { s: -1, ..Z }, &[]);
}

/// The units of the XML's `<UnitDefinitions>`, in order.
pub const UNITS: [Unit; 11] = [
    units::S,
    units::A,
    units::V,
    units::W,
    units::J,
    units::OHM,
    units::H,
    units::N_M_PER_A,
    units::N_M,
    units::RAD_PER_S,
    units::HZ,
];

/// The variables of WinchDrive.fmu, in ModelVariables order; `vr` is the row index.
pub fn table() -> Vec<Variable> {
    use Key::*;
    use units::*;
    let mut t: Table<Key> = Table::default();
    let param = |t: &mut Table<Key>, name: &str, unit: Option<Unit>, key: Key, text: &str| {
        t.push(name, Type::Real, Causality::Parameter, key).unit(unit).describe(text).field(name);
    };
    param(
        &mut t,
        "motor.torqueConstant",
        Some(N_M_PER_A),
        TorqueConstant,
        "k_t: motor torque per ampere, also the back-EMF constant k_e in V.s/rad (DC-equivalent, power-invariant q axis; = datasheet k_t,rms / sqrt 3)",
    );
    param(
        &mut t,
        "motor.resistance",
        Some(OHM),
        Resistance,
        "R: winding resistance per phase (half the datasheet's line-to-line value)",
    );
    param(
        &mut t,
        "motor.inductance",
        Some(H),
        Inductance,
        "L: winding inductance per phase, L_d = L_q (half the line-to-line value)",
    );
    param(
        &mut t,
        "gear.ratio",
        None,
        GearRatio,
        "N: motor turns per spool turn; ideal gear: the spool sees N k_t i, the motor N times the spool speed",
    );
    param(
        &mut t,
        "drive.busVoltage",
        Some(V),
        BusVoltage,
        "V_dc: inverter DC-link voltage; the terminal voltage is limited to |v| <= V_dc/sqrt 2 (space-vector PWM, power-invariant frame)",
    );
    param(
        &mut t,
        "drive.currentLimit",
        Some(A),
        CurrentLimit,
        "I_max: the current reference is clamped to +-I_max (the motor's peak current)",
    );
    param(
        &mut t,
        "drive.bandwidth",
        Some(HZ),
        Bandwidth,
        "f_bw: current loop bandwidth; the sampled closed loop is first order with pole exp(-2 pi f_bw T_s)",
    );
    param(
        &mut t,
        "drive.controlPeriod",
        Some(S),
        ControlPeriod,
        "T_s: sampling period of the current loop; the voltage is held over each period",
    );
    for row in t.rows.iter_mut() {
        row.min(0.0);
    }
    t.rows.iter_mut().find(|v| v.key == ControlPeriod).expect("just pushed").show("us");
    t.rows.iter_mut().find(|v| v.key == Inductance).expect("just pushed").show("mH");
    t.push("drive.backEmfFeedforward", Type::Boolean, Causality::Parameter, Feedforward)
        .describe("add k_e N omega to the PI's voltage command")
        .field("drive.backEmfFeedforward");
    t.push("drive.antiWindup", Type::Boolean, Causality::Parameter, AntiWindup)
        .describe("conditional integration: the integrator holds while the voltage is limited and its error points further into the limit")
        .field("drive.antiWindup");
    t.push("drive.startSettled", Type::Boolean, Causality::Parameter, StartSettled)
        .describe("start in steady state: at initialization each drive already carries the current and voltage that hold the demand and speed its inputs have then (the winch holds the load when the run starts); false: de-energized drives, i = 0")
        .field("drive.startSettled");

    for i in 0..CHANNELS {
        let w = i + 1;
        t.push(format!("drive[{w}].torqueDemand"), Type::Real, Causality::Input, TorqueDemand(i))
            .unit(Some(N_M))
            .describe(format!("torque wanted at spool {w} (CableCut's wire[{w}].motorTorque)"));
        t.push(format!("drive[{w}].speed"), Type::Real, Causality::Input, Speed(i))
            .unit(Some(RAD_PER_S))
            .show("rpm")
            .describe(format!(
                "spool {w} speed (CableCut's wire[{w}].spoolSpeed); the motor turns gear.ratio times faster"
            ));
    }
    // Every output is a function of the drives' state (current, held voltage, integrals):
    // none depends directly on an input, so coupling with CableCut has no algebraic loop.
    for i in 0..CHANNELS {
        let w = i + 1;
        let mut out = |name: &str, ty: Type, unit: Option<Unit>, key: Key, text: String| {
            t.push(format!("drive[{w}].{name}"), ty, Causality::Output, key).unit(unit).describe(text);
        };
        out(
            "torque",
            Type::Real,
            Some(N_M),
            Torque(i),
            format!("N k_t i: torque delivered at spool {w} (to CableCut's wire[{w}].driveTorque)"),
        );
        out("current", Type::Real, Some(A), Current(i), "i: motor current".into());
        out(
            "voltage",
            Type::Real,
            Some(V),
            Voltage(i),
            "v: terminal voltage applied over the last control period before this communication point".into(),
        );
        out(
            "power",
            Type::Real,
            Some(W),
            Power(i),
            "v i: electrical power into the motor at this communication point".into(),
        );
        out(
            "energy",
            Type::Real,
            Some(J),
            Energy(i),
            "integral of v i dt since the start: electrical energy into the motor".into(),
        );
        out("saturated", Type::Boolean, None, Saturated(i), "during the last communication step, some of the voltage applied came from a sample whose current reference or voltage was limited".into());
        out(
            "currentReference",
            Type::Real,
            Some(A),
            CurrentReference(i),
            "i*: current reference of the last control sample, T*/(N k_t) clamped to +-drive.currentLimit".into(),
        );
        out("copperLoss", Type::Real, Some(J), CopperLoss(i), "integral of R i^2 dt since the start".into());
        out(
            "mechanicalEnergy",
            Type::Real,
            Some(J),
            MechanicalEnergy(i),
            "integral of T omega dt since the start: energy delivered at the spool".into(),
        );
    }
    t.rows
}
