//! PlatformVibration's one table of FMI variables. The XML, the value-reference dispatch,
//! the documentation and the serialized state are views of [`table`] (through the generic
//! layer); start values are read off a fresh model.

use fmi2_export::units;
use fmi2_export::variables::Table;
pub use fmi2_export::variables::{Causality, Type, Unit, Variability, fmi_name};

/// A row of PlatformVibration's table.
pub type Variable = fmi2_export::Variable<Key>;

/// The Real inputs, in table order: a variable's element of the model's input array.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Input {
    StiffnessXX,
    StiffnessXY,
    StiffnessXPhi,
    StiffnessYY,
    StiffnessYPhi,
    StiffnessPhiPhi,
    ExcitationFx,
    ExcitationFy,
    ExcitationMz,
    PlatformX,
    PlatformY,
    ToolX,
    ToolY,
}

impl Input {
    pub const COUNT: usize = 13;
    /// The six entries of K's upper triangle: (input, row, column).
    pub const STIFFNESS: [(Input, usize, usize); 6] = [
        (Input::StiffnessXX, 0, 0),
        (Input::StiffnessXY, 0, 1),
        (Input::StiffnessXPhi, 0, 2),
        (Input::StiffnessYY, 1, 1),
        (Input::StiffnessYPhi, 1, 2),
        (Input::StiffnessPhiPhi, 2, 2),
    ];

    /// The tool geometry: what the tip outputs depend on directly.
    fn is_geometry(self) -> bool {
        matches!(self, Input::PlatformX | Input::PlatformY | Input::ToolX | Input::ToolY)
    }
}

/// Typed key of a variable: one `match` in the model maps it to a field.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Key {
    Mass,
    Inertia,
    DampingRatio,
    W1X,
    W1Y,
    W2X,
    W2Y,
    /// A Real input: its element of the input array.
    Input(Input),
    /// δq (0 x, 1 y, 2 φ): a state.
    Deviation(usize),
    /// δq̇: a state.
    Rate(usize),
    TipX,
    TipY,
    Normal,
    Depth,
}

/// The units of the XML's `<UnitDefinitions>`, in order.
pub const UNITS: [Unit; 12] = [
    units::S,
    units::M,
    units::M_PER_S,
    units::RAD,
    units::RAD_PER_S,
    units::KG,
    units::KG_M2,
    units::N,
    units::N_M,
    units::N_PER_M,
    units::N_PER_RAD,
    units::N_M_PER_RAD,
];

/// The variables of PlatformVibration.fmu, in ModelVariables order; `vr` is the row index.
pub fn table() -> Vec<Variable> {
    use crate::variables::Input as I;
    use Key::*;
    let (m, rad, mps, radps) = (Some(units::M), Some(units::RAD), Some(units::M_PER_S), Some(units::RAD_PER_S));
    let mut t: Table<Key> = Table::default();
    let param = |t: &mut Table<Key>, name: &str, unit: Option<Unit>, key: Key, field: &str, text: &str| {
        t.push(name, Type::Real, Causality::Parameter, key).unit(unit).field(field).describe(text);
    };
    param(
        &mut t,
        "platform.mass",
        Some(units::KG),
        Mass,
        "mass",
        "m: platform mass; M = diag(m, m, I_z) about P, as in CableCut (eq. 2)",
    );
    param(
        &mut t,
        "platform.inertia",
        Some(units::KG_M2),
        Inertia,
        "inertia",
        "I_z: platform moment of inertia about P",
    );
    param(
        &mut t,
        "platform.dampingRatio",
        None,
        DampingRatio,
        "damping_ratio",
        "zeta: modal damping ratio of every mode, C = M Phi diag(2 zeta omega_k) Phi^T M for the mass-normalised modes Phi of the K held over the step",
    );
    param(
        &mut t,
        "workpiece.W1.x",
        m,
        W1X,
        "w1[0]",
        "x of W1, start of the surface (CableCut's; the outward normal is perp(W2 - W1) / |W2 - W1|)",
    );
    param(&mut t, "workpiece.W1.y", m, W1Y, "w1[1]", "y of W1");
    param(&mut t, "workpiece.W2.x", m, W2X, "w2[0]", "x of W2, end of the surface");
    param(&mut t, "workpiece.W2.y", m, W2Y, "w2[1]", "y of W2");
    for row in t.rows.iter_mut().filter(|v| matches!(v.key, Mass | Inertia | DampingRatio)) {
        row.min(0.0);
    }
    t.rows.iter_mut().filter(|v| v.key == DampingRatio).for_each(|v| {
        v.tunable();
    });

    let k_text = "platform stiffness K = -dw/dq (CableCut's output of the same name), held over the step";
    for (input, name, unit) in [
        (I::StiffnessXX, "stiffness.xx", units::N_PER_M),
        (I::StiffnessXY, "stiffness.xy", units::N_PER_M),
        (I::StiffnessXPhi, "stiffness.xphi", units::N_PER_RAD),
        (I::StiffnessYY, "stiffness.yy", units::N_PER_M),
        (I::StiffnessYPhi, "stiffness.yphi", units::N_PER_RAD),
        (I::StiffnessPhiPhi, "stiffness.phiphi", units::N_M_PER_RAD),
    ] {
        t.push(name, Type::Real, Causality::Input, Input(input)).unit(Some(unit)).describe(k_text);
    }
    for (input, name, unit, text) in [
        (
            I::ExcitationFx,
            "excitation.Fx",
            units::N,
            "w: x force on the platform (connect CableCut's wrench.unbalanced.Fx)",
        ),
        (I::ExcitationFy, "excitation.Fy", units::N, "w: y force on the platform (wrench.unbalanced.Fy)"),
        (I::ExcitationMz, "excitation.Mz", units::N_M, "w: moment on the platform about P (wrench.unbalanced.Mz)"),
        (I::PlatformX, "platform.x", units::M, "x of P on the planned path (CableCut's platform.x)"),
        (I::PlatformY, "platform.y", units::M, "y of P (CableCut's platform.y)"),
        (I::ToolX, "tool.x", units::M, "tool tip x_C2 (CableCut's tool.x); r = tool - platform"),
        (I::ToolY, "tool.y", units::M, "tool tip y_C2 (CableCut's tool.y)"),
    ] {
        t.push(name, Type::Real, Causality::Input, Input(input)).unit(Some(unit)).describe(text);
    }

    let geometry = t.inputs_where(|k| matches!(k, Input(i) if i.is_geometry()));
    let output =
        |t: &mut Table<Key>, name: &str, unit: Option<Unit>, key: Key, text: &str, display: Option<&'static str>| {
            let row = t.push(name, Type::Real, Causality::Output, key).unit(unit).describe(text);
            if let Some(d) = display {
                row.show(d);
            }
            if matches!(key, TipX | TipY | Normal | Depth) {
                row.depends_on(geometry.clone());
            }
        };
    // The states: no direct feedthrough (dependencies = "").
    output(&mut t, "deviation.x", m, Deviation(0), "dx: x deviation of P from the planned path (state)", Some("mm"));
    output(&mut t, "deviation.y", m, Deviation(1), "dy: y deviation of P (state)", Some("mm"));
    output(&mut t, "deviation.phi", rad, Deviation(2), "dphi: orientation deviation (state)", Some("deg"));
    output(&mut t, "deviation.vx", mps, Rate(0), "d(dx)/dt (state)", Some("mm/s"));
    output(&mut t, "deviation.vy", mps, Rate(1), "d(dy)/dt (state)", Some("mm/s"));
    output(&mut t, "deviation.omega", radps, Rate(2), "d(dphi)/dt (state)", Some("deg/s"));
    output(
        &mut t,
        "deviation.tip.x",
        m,
        TipX,
        "x deviation of the tool tip, dx - dphi r_y, r = tool - platform (first order)",
        Some("mm"),
    );
    output(&mut t, "deviation.tip.y", m, TipY, "y deviation of the tool tip, dy + dphi r_x", Some("mm"));
    output(
        &mut t,
        "deviation.normal",
        m,
        Normal,
        "tool tip deviation along the workpiece's outward normal: positive when the tool is pushed out of the material (the sign of CableCut's cut.depthError)",
        Some("mm"),
    );
    output(
        &mut t,
        "deviation.depth",
        m,
        Depth,
        "-deviation.normal: the chip depth deviation, positive cuts deeper; connect to CableCut's cut.depthDeviation",
        Some("mm"),
    );
    t.rows
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every input has its own element of the input array, in table order.
    #[test]
    fn inputs_are_the_input_array_in_order() {
        let t = table();
        let inputs: Vec<Input> = t
            .iter()
            .filter(|v| v.causality == Causality::Input)
            .map(|v| match v.key {
                Key::Input(i) => i,
                k => panic!("input {} has key {k:?}", v.name),
            })
            .collect();
        assert_eq!(inputs.len(), Input::COUNT);
        for (k, i) in inputs.iter().enumerate() {
            assert_eq!(*i as usize, k, "{i:?} is input {k} of the table");
        }
    }
}
