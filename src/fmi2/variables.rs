//! CableCut's one table of FMI variables. The XML, the value-reference dispatch, the
//! documentation and the serialized state are all views of [`table`] (through the generic
//! layer); start values are read off a fresh model, so they are not written here either.

use fmi2_export::units;
use fmi2_export::variables::Table;
pub use fmi2_export::variables::{Causality, Type, Unit, Variability, fmi_name};

/// A row of CableCut's table.
pub type Variable = fmi2_export::Variable<Key>;

/// Number of wires of the packaged machine (the paper's, Section 3).
pub const WIRES: usize = 4;

/// The Real inputs, in table order: a variable's element of the model's input array.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Input {
    TipX,
    TipY,
    TipPhi,
    TipVx,
    TipVy,
    TipOmega,
    TipAx,
    TipAy,
    TipAlpha,
    SpecificEnergy,
    ExtFx,
    ExtFy,
    ExtMz,
    /// `cut.depthDeviation`: Δd from a vibration model (issue 10).
    DepthDeviation,
    /// `wire[i].driveTorque`: what the drives deliver (issue 10).
    DriveTorque1,
    DriveTorque2,
    DriveTorque3,
    DriveTorque4,
}

impl Input {
    pub const COUNT: usize = 18;
    /// The drive torque inputs, wire by wire.
    pub const DRIVE_TORQUES: [Input; WIRES] =
        [Input::DriveTorque1, Input::DriveTorque2, Input::DriveTorque3, Input::DriveTorque4];

    fn is_drive_torque(self) -> bool {
        Self::DRIVE_TORQUES.contains(&self)
    }
}

/// Which inputs an output depends on (ModelStructure).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Deps {
    /// toolPath.x, .y
    TipPosition,
    /// toolPath.x, .y, .phi
    Position,
    /// position and velocity inputs
    Velocity,
    /// position, velocity, acceleration inputs, specificEnergy and the depth deviation (cut),
    /// not the wrench
    Cut,
    /// every input but the drive torques: the demand never depends on what the drives
    /// deliver, so a master couples them without an algebraic loop
    All,
    /// every input, the drive torques too
    Delivered,
}

impl Deps {
    fn includes(self, input: Input) -> bool {
        use Input::*;
        match self {
            Deps::TipPosition => matches!(input, TipX | TipY),
            Deps::Position => matches!(input, TipX | TipY | TipPhi),
            Deps::Velocity => matches!(input, TipX | TipY | TipPhi | TipVx | TipVy | TipOmega),
            Deps::Cut => !matches!(input, ExtFx | ExtFy | ExtMz) && !input.is_drive_torque(),
            Deps::All => !input.is_drive_torque(),
            Deps::Delivered => true,
        }
    }
}

/// Typed key of a variable: one `match` in the model maps it to a field.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Key {
    // Parameters: machine
    AnchorX(usize),
    AnchorY(usize),
    AttachRadius(usize),
    AttachAngle(usize),
    PlatformMass,
    PlatformInertia,
    SpoolRadius(usize),
    SpoolInertia(usize),
    SpoolDamping(usize),
    Gravity,
    // tool and workpiece
    ToolMountRadius,
    ToolMountAngle,
    ToolLength,
    ToolAngle,
    W1X,
    W1Y,
    W2X,
    W2Y,
    CutDepth,
    CutWidth,
    CutApproach,
    CutRetract,
    Friction,
    RakeAngle,
    Material,
    DullTool,
    // path and limits
    PathSource,
    PathStart,
    PathDuration,
    PathPhiStart,
    PathPhiEnd,
    TensionMin,
    TensionMax,
    SafetyFactor,
    WireFamily,
    SpoolAccelMethod,
    StopOnInfeasible,
    DriveFeedback,
    AxialRigidity,
    InfeasibleMode,
    TensionObjective,
    /// A Real input: its element of the input array.
    Input(Input),
    // Outputs
    Tension(usize),
    Torque(usize),
    Length(usize),
    LengthRate(usize),
    SpoolAngle(usize),
    SpoolSpeed(usize),
    SpoolAccel(usize),
    PlatformX,
    PlatformY,
    PlatformPhi,
    PlatformVx,
    PlatformVy,
    PlatformOmega,
    ToolX,
    ToolY,
    CutActive,
    CutForce,
    CutThrust,
    CutPower,
    CutSpeed,
    WrenchFx,
    WrenchFy,
    WrenchMz,
    Feasible,
    Margin,
    BindingWire,
    Violation,
    Lambda,
    LambdaMin,
    LambdaMax,
    Peak,
    PeakWire,
    PeakTime,
    RequiredStrength,
    RecommendedWire,
    RecommendedDiameter,
    RecommendedStrength,
    CutWrenchFx,
    CutWrenchFy,
    CutWrenchMz,
    UnbalancedFx,
    UnbalancedFy,
    UnbalancedMz,
    /// K = −∂w/∂q, row and column (0 x, 1 y, 2 φ).
    Stiffness(usize, usize),
    /// Natural frequency of mode k (0-based, ascending).
    ModeFrequency(usize),
    ToolDeflectionX,
    ToolDeflectionY,
    DepthError,
    // Bounds from the motors (issue 13)
    MotorTorqueMax,
    /// The upper tension bound of wire i at the sample.
    UpperBound(usize),
    /// Wire i's upper bound is the motor's.
    MotorLimited(usize),
    BindingBound,
}

/// The units of the XML's `<UnitDefinitions>`, in order.
pub const UNITS: [Unit; 18] = [
    units::S,
    units::M,
    units::M_PER_S,
    units::M_PER_S2,
    units::RAD,
    units::RAD_PER_S,
    units::RAD_PER_S2,
    units::KG,
    units::KG_M2,
    units::N,
    units::N_M,
    units::N_M_S,
    units::W,
    units::J_PER_M3,
    units::HZ,
    units::N_PER_M,
    units::N_PER_RAD,
    units::N_M_PER_RAD,
];

/// Short names for the table below.
#[allow(non_upper_case_globals)]
mod u {
    use fmi2_export::{Unit, units};
    pub const One: Option<Unit> = None;
    pub const S: Option<Unit> = Some(units::S);
    pub const M: Option<Unit> = Some(units::M);
    pub const MPerS: Option<Unit> = Some(units::M_PER_S);
    pub const MPerS2: Option<Unit> = Some(units::M_PER_S2);
    pub const Rad: Option<Unit> = Some(units::RAD);
    pub const RadPerS: Option<Unit> = Some(units::RAD_PER_S);
    pub const RadPerS2: Option<Unit> = Some(units::RAD_PER_S2);
    pub const Kg: Option<Unit> = Some(units::KG);
    pub const KgM2: Option<Unit> = Some(units::KG_M2);
    pub const N: Option<Unit> = Some(units::N);
    pub const NM: Option<Unit> = Some(units::N_M);
    pub const NMS: Option<Unit> = Some(units::N_M_S);
    pub const W: Option<Unit> = Some(units::W);
    pub const JPerM3: Option<Unit> = Some(units::J_PER_M3);
    pub const Hz: Option<Unit> = Some(units::HZ);
    pub const NPerM: Option<Unit> = Some(units::N_PER_M);
    pub const NPerRad: Option<Unit> = Some(units::N_PER_RAD);
    pub const NMPerRad: Option<Unit> = Some(units::N_M_PER_RAD);
}

/// The table under construction, and the outputs whose dependencies are resolved once every
/// input is in it.
struct Builder(Table<Key>, Vec<(usize, Deps)>);

impl Builder {
    fn param(
        &mut self,
        name: impl Into<String>,
        unit: Option<Unit>,
        key: Key,
        text: impl Into<String>,
    ) -> &mut Variable {
        self.0.push(name, Type::Real, Causality::Parameter, key).unit(unit).describe(text)
    }
    fn input(&mut self, name: &str, unit: Option<Unit>, key: Key, text: &str) -> &mut Variable {
        self.0.push(name, Type::Real, Causality::Input, key).unit(unit).describe(text)
    }
    fn output(
        &mut self,
        name: impl Into<String>,
        unit: Option<Unit>,
        key: Key,
        deps: Deps,
        text: impl Into<String>,
    ) -> &mut Variable {
        self.1.push((self.0.rows.len(), deps));
        self.0.push(name, Type::Real, Causality::Output, key).unit(unit).describe(text)
    }

    /// The rows, with each output's dependencies on the inputs it names.
    fn finish(mut self) -> Vec<Variable> {
        for (row, deps) in std::mem::take(&mut self.1) {
            let inputs = self.0.inputs_where(|k| matches!(k, Key::Input(i) if deps.includes(*i)));
            self.0.rows[row].depends_on(inputs);
        }
        self.0.rows
    }
}

/// The variables of CableCut.fmu, in ModelVariables order; `vr` is the row index.
pub fn table() -> Vec<Variable> {
    use crate::fmi2::variables::Input as I;
    use Key::*;
    use u::*;
    let mut t = Builder(Table::default(), Vec::new());
    for i in 0..WIRES {
        let w = i + 1;
        t.param(format!("anchor[{w}].x"), M, AnchorX(i), format!("x of anchor A{w}, a_{w} (Section 2.1)"))
            .field(format!("machine.anchors[{w}].x"));
        t.param(format!("anchor[{w}].y"), M, AnchorY(i), format!("y of anchor A{w}"))
            .field(format!("machine.anchors[{w}].y"));
    }
    for i in 0..WIRES {
        let w = i + 1;
        t.param(
            format!("attachment[{w}].radius"),
            M,
            AttachRadius(i),
            format!("r_B{w}/P: distance of attachment B{w} from P"),
        )
        .min(0.0)
        .field(format!("machine.attachment_radius[{w}]"));
        t.param(
            format!("attachment[{w}].angle"),
            Rad,
            AttachAngle(i),
            format!("theta_{w}: orientation of r_B{w}/P in the platform frame"),
        )
        .show("deg")
        .field(format!("machine.attachment_angles_deg[{w}]"));
    }
    t.param("platform.mass", Kg, PlatformMass, "m: platform mass (eq. 2)").min(0.0).field("platform.mass");
    t.param("platform.inertia", KgM2, PlatformInertia, "I_z: platform moment of inertia about P (eq. 2)")
        .min(0.0)
        .field("platform.inertia");
    for i in 0..WIRES {
        let w = i + 1;
        t.param(format!("spool[{w}].radius"), M, SpoolRadius(i), format!("r_p{w}: spool radius (eq. 3)"))
            .min(0.0)
            .field(format!("spools.radius[{w}]"));
        t.param(
            format!("spool[{w}].inertia"),
            KgM2,
            SpoolInertia(i),
            format!("I_p{w}: spool moment of inertia (eq. 3)"),
        )
        .min(0.0)
        .field(format!("spools.inertia[{w}]"));
        t.param(
            format!("spool[{w}].damping"),
            NMS,
            SpoolDamping(i),
            format!("c_m{w}: viscous damping at motor shaft {w} (eq. 3)"),
        )
        .min(0.0)
        .field(format!("spools.damping[{w}]"));
    }
    t.param("gravity", MPerS2, Gravity, "g, acting along -Y (eq. 2)").field("machine.gravity");
    t.param("tool.mountRadius", M, ToolMountRadius, "|r_C1/P|: distance of the tool mount C1 from P")
        .min(0.0)
        .field("tool.mount_radius");
    t.param("tool.mountAngle", Rad, ToolMountAngle, "theta_c1: orientation of r_C1/P in the platform frame")
        .show("deg")
        .field("tool.mount_angle_deg");
    t.param("tool.length", M, ToolLength, "|r_C2/C1|: tool length from C1 to the tip C2").min(0.0).field("tool.length");
    t.param("tool.angle", Rad, ToolAngle, "theta_c2: orientation of r_C2/C1 from the direction of r_C1/P")
        .show("deg")
        .field("tool.angle_deg");
    t.param("workpiece.W1.x", M, W1X, "x of W1, start of the surface to cut (Figure 5)").field("workpiece.w1[0]");
    t.param("workpiece.W1.y", M, W1Y, "y of W1").field("workpiece.w1[1]");
    t.param("workpiece.W2.x", M, W2X, "x of W2, end of the surface to cut").field("workpiece.w2[0]");
    t.param("workpiece.W2.y", M, W2Y, "y of W2").field("workpiece.w2[1]");
    t.param("cut.depth", M, CutDepth, "d_ct: depth of cut of the planned path (eq. 13)")
        .min(0.0)
        .show("mm")
        .field("cut.depth");
    t.param("cut.width", M, CutWidth, "w_c: width of cut (eq. 21)").min(0.0).show("mm").tunable().field("cut.width");
    t.param("cut.approach", M, CutApproach, "r_W5/W3: approach distance before the cut (eq. 14)")
        .min(0.0)
        .field("cut.approach");
    t.param("cut.retract", M, CutRetract, "r_W6/W4: retract distance after the cut (eq. 15)")
        .min(0.0)
        .field("cut.retract");
    t.param("cut.friction", One, Friction, "mu_k: chip-tool friction coefficient (eq. 18)")
        .min(0.0)
        .tunable()
        .field("cut.friction");
    t.param("cut.rakeAngle", Rad, RakeAngle, "alpha_r: rake angle (eq. 17)")
        .show("deg")
        .tunable()
        .field("cut.rake_angle_deg");
    t.param("material", One, Material, "Table 1 material the specific energy is checked against: 0 custom (no check), 1 aluminium, 2 cast iron, 3 copper, 4 high-temperature, 5 magnesium, 6 nickel, 7 refractory, 8 stainless steel, 9 steel, 10 titanium alloys")
        .typed(Type::Integer).range(0.0, 10.0).tunable().field("material.name");
    t.param("material.dullTool", One, DullTool, "dull tool: multiply the specific energy by 1.25 (Table 1)")
        .typed(Type::Boolean)
        .tunable()
        .field("material.dull_tool");
    t.param("path.source", One, PathSource, "0: built-in paper path (Section 3); 1: tool path from the toolPath inputs with their derivatives; 2: tool path from toolPath.x/.y/.phi, derivatives estimated from the previous communication points")
        .typed(Type::Integer).range(0.0, 2.0);
    t.param("path.startTime", S, PathStart, "built-in path: time the tip leaves W5").field("trajectory.start_time");
    t.param("path.duration", S, PathDuration, "built-in path: time from W5 to W6 (quintic, Section 3)")
        .min(0.0)
        .field("trajectory.duration");
    t.param("path.phiStart", Rad, PathPhiStart, "built-in path: platform orientation at W5")
        .show("deg")
        .field("trajectory.phi_start_deg");
    t.param("path.phiEnd", Rad, PathPhiEnd, "built-in path: platform orientation at W6")
        .show("deg")
        .field("trajectory.phi_end_deg");
    t.param("tension.min", N, TensionMin, "tau_min: least allowed wire tension (eq. 26)")
        .min(0.0)
        .tunable()
        .field("limits.tension_min");
    t.param("tension.max", N, TensionMax, "tau_max: largest allowed wire tension (eq. 26)")
        .min(0.0)
        .tunable()
        .field("limits.tension_max");
    t.param("wire.safetyFactor", One, SafetyFactor, "required breaking strength = peak tension x safety factor")
        .min(1.0)
        .tunable()
        .field("limits.safety_factor");
    t.param("wire.family", One, WireFamily, "ropes the recommendation may pick: 0 any, 1 galvanized, 2 stainless")
        .typed(Type::Integer)
        .range(0.0, 2.0)
        .tunable()
        .field("wire.family");
    t.param(
        "spool.accelerationMethod",
        One,
        SpoolAccelMethod,
        "0: backward difference over the communication step (eq. 5); 1: analytic (J'x' + J x'')/r_p",
    )
    .typed(Type::Integer)
    .range(0.0, 1.0)
    .field("simulation.spool_acceleration");
    t.param("tensions.stopOnInfeasible", One, StopOnInfeasible, "false: continue with a warning and tensions.feasible = false; true: fmi2DoStep returns fmi2Discard and the FMU asks to terminate")
        .typed(Type::Boolean).tunable();

    t.input("toolPath.x", M, Input(I::TipX), "tool tip x_C2 (path.source 1, 2)");
    t.input("toolPath.y", M, Input(I::TipY), "tool tip y_C2 (path.source 1, 2)");
    t.input("toolPath.phi", Rad, Input(I::TipPhi), "platform orientation phi (path.source 1, 2)").show("deg");
    t.input("toolPath.vx", MPerS, Input(I::TipVx), "tool tip velocity x (path.source 1)");
    t.input("toolPath.vy", MPerS, Input(I::TipVy), "tool tip velocity y (path.source 1)");
    t.input("toolPath.omega", RadPerS, Input(I::TipOmega), "platform angular velocity (path.source 1)");
    t.input("toolPath.ax", MPerS2, Input(I::TipAx), "tool tip acceleration x (path.source 1)");
    t.input("toolPath.ay", MPerS2, Input(I::TipAy), "tool tip acceleration y (path.source 1)");
    t.input("toolPath.alpha", RadPerS2, Input(I::TipAlpha), "platform angular acceleration (path.source 1)");
    t.input("specificEnergy", JPerM3, Input(I::SpecificEnergy), "u_t: specific cutting energy (eq. 20, Table 1)")
        .min(0.0)
        .show("J/mm3")
        .field("material.specific_energy");
    t.input("externalWrench.Fx", N, Input(I::ExtFx), "additional external force on the platform, x");
    t.input("externalWrench.Fy", N, Input(I::ExtFy), "additional external force on the platform, y");
    t.input("externalWrench.Mz", NM, Input(I::ExtMz), "additional external moment on the platform about P");

    for i in 0..WIRES {
        let w = i + 1;
        t.output(
            format!("wire[{w}].tension"),
            N,
            Tension(i),
            Deps::All,
            format!("tau_{w}: least-norm tension within [tension.min, tension.max] (eqs. 26-33)"),
        );
        t.output(format!("wire[{w}].motorTorque"), NM, Torque(i), Deps::All, format!("T_{w}: motor torque (eq. 3)"));
        t.output(format!("wire[{w}].length"), M, Length(i), Deps::Position, format!("l_{w}: wire length"));
        t.output(format!("wire[{w}].lengthRate"), MPerS, LengthRate(i), Deps::Velocity, format!("dl_{w}/dt (eq. 1)"));
        t.output(
            format!("wire[{w}].spoolAngle"),
            Rad,
            SpoolAngle(i),
            Deps::Position,
            format!("beta_{w}: spool rotation, 0 at the start"),
        )
        .show("deg");
        t.output(
            format!("wire[{w}].spoolSpeed"),
            RadPerS,
            SpoolSpeed(i),
            Deps::Velocity,
            format!("dbeta_{w}/dt (eq. 4)"),
        );
        t.output(
            format!("wire[{w}].spoolAcceleration"),
            RadPerS2,
            SpoolAccel(i),
            Deps::Cut,
            format!("d2beta_{w}/dt2 (eq. 5 or analytic)"),
        );
    }
    t.output("platform.x", M, PlatformX, Deps::Position, "x of P (eq. 9)");
    t.output("platform.y", M, PlatformY, Deps::Position, "y of P (eq. 9)");
    t.output("platform.phi", Rad, PlatformPhi, Deps::Position, "platform orientation").show("deg");
    t.output("platform.vx", MPerS, PlatformVx, Deps::Velocity, "x velocity of P (eq. 11)");
    t.output("platform.vy", MPerS, PlatformVy, Deps::Velocity, "y velocity of P (eq. 11)");
    t.output("platform.omega", RadPerS, PlatformOmega, Deps::Velocity, "platform angular velocity");
    t.output("tool.x", M, ToolX, Deps::TipPosition, "tool tip x_C2");
    t.output("tool.y", M, ToolY, Deps::TipPosition, "tool tip y_C2");
    t.output("cut.active", One, CutActive, Deps::Cut, "the tool tip is in the material and moving along the surface")
        .typed(Type::Boolean);
    t.output("cut.force", N, CutForce, Deps::Cut, "F_c = w_c d u_t (eq. 21), d the tip's depth below the surface");
    t.output("cut.thrust", N, CutThrust, Deps::Cut, "F_t = F_c tan(beta_f - alpha_r) (eq. 17)");
    t.output("cut.power", W, CutPower, Deps::Cut, "P_c = F_c v_t (eq. 19)");
    t.output("cut.speed", MPerS, CutSpeed, Deps::Cut, "v_t: cutting speed along the surface");
    t.output("wrench.Fx", N, WrenchFx, Deps::All, "x force the wires exert, J^T tau (eq. 24)");
    t.output("wrench.Fy", N, WrenchFy, Deps::All, "y force the wires exert");
    t.output("wrench.Mz", NM, WrenchMz, Deps::All, "moment the wires exert about P");
    t.output(
        "tensions.feasible",
        One,
        Feasible,
        Deps::All,
        "some tensions within [tension.min, tension.max] balance the wrench",
    )
    .typed(Type::Boolean);
    t.output(
        "tensions.margin",
        N,
        Margin,
        Deps::All,
        "distance of the nearest tension to its bound; negative when violated",
    );
    t.output(
        "tensions.bindingWire",
        One,
        BindingWire,
        Deps::All,
        "wire (1-based) nearest to or furthest beyond its bound",
    )
    .typed(Type::Integer);
    t.output("tensions.violation", N, Violation, Deps::All, "largest bound violation when infeasible, else 0");
    t.output(
        "tensions.lambda",
        N,
        Lambda,
        Deps::All,
        "lambda: weight of the null-space vector (eq. 29), signed so that its entries sum >= 0",
    );
    t.output("tensions.lambdaMin", N, LambdaMin, Deps::All, "lower end of the feasible interval of lambda (Section 3)");
    t.output("tensions.lambdaMax", N, LambdaMax, Deps::All, "upper end of the feasible interval of lambda");
    t.output("tensions.peak", N, Peak, Deps::All, "largest wire tension so far");
    t.output("tensions.peakWire", One, PeakWire, Deps::All, "wire (1-based) of tensions.peak").typed(Type::Integer);
    t.output("tensions.peakTime", S, PeakTime, Deps::All, "time of tensions.peak");
    t.output("wire.requiredBreakingStrength", N, RequiredStrength, Deps::All, "tensions.peak x wire.safetyFactor");
    t.output(
        "wire.recommended",
        One,
        RecommendedWire,
        Deps::All,
        "smallest catalogue rope (MIL-DTL-83420) meeting the required breaking strength, or 'none suffices'",
    )
    .typed(Type::String);
    t.output(
        "wire.recommendedDiameter",
        M,
        RecommendedDiameter,
        Deps::All,
        "diameter of wire.recommended, 0 if none suffices",
    )
    .show("mm");
    t.output(
        "wire.recommendedBreakingStrength",
        N,
        RecommendedStrength,
        Deps::All,
        "minimum breaking strength of wire.recommended, 0 if none suffices",
    );

    // Coupling (issue 10), after the rows above so that their value references stay.
    t.param("drive.feedback", One, DriveFeedback, "false: the drives deliver the demanded motor torques exactly; true: the tensions they deliver follow from wire[i].driveTorque (eq. 3 solved for tau) and decide wrench.unbalanced")
        .typed(Type::Boolean)
        .tunable();
    t.input("cut.depthDeviation", M, Input(I::DepthDeviation), "chip depth deviation from a vibration model: F_c = w_c (d + deviation) u_t, no cut where d + deviation <= 0; positive cuts deeper")
        .show("mm");
    for (i, input) in I::DRIVE_TORQUES.into_iter().enumerate() {
        let w = i + 1;
        t.input(
            &format!("wire[{w}].driveTorque"),
            NM,
            Input(input),
            &format!("T_{w} the drive delivers (used with drive.feedback = true)"),
        );
    }
    t.output("cut.wrench.Fx", N, CutWrenchFx, Deps::Cut, "x force of the cut on the platform, W (eqs. 22-25)");
    t.output("cut.wrench.Fy", N, CutWrenchFy, Deps::Cut, "y force of the cut on the platform");
    t.output("cut.wrench.Mz", NM, CutWrenchMz, Deps::Cut, "moment of the cut on the platform about P");
    t.output("wrench.unbalanced.Fx", N, UnbalancedFx, Deps::Delivered, "x force the platform feels that the plan did not foresee: J^T tau_delivered - (M x'' - g - W) with drive.feedback, else J^T tau - (M x'' - g - W), 0 where the tensions balance the wrench");
    t.output(
        "wrench.unbalanced.Fy",
        N,
        UnbalancedFy,
        Deps::Delivered,
        "y force the platform feels that the plan did not foresee",
    );
    t.output(
        "wrench.unbalanced.Mz",
        NM,
        UnbalancedMz,
        Deps::Delivered,
        "moment about P the platform feels that the plan did not foresee",
    );
    t.param("wire.axialRigidity", N, AxialRigidity, "E A of the wires: axial stiffness k_i = E A / L_i; the start value is the installed rope's (the paper's 3/8 in 7x19 galvanized, data/wire_ropes.toml)")
        .min(0.0)
        .tunable()
        .field("wire.axial_rigidity");
    t.param("tensions.infeasible", One, InfeasibleMode, "where no tensions within [tension.min, tension.max] balance the wrench: 0 tensions within the bounds with the least wrench residual |(dFx, dFy, dMz/rho)| (rho the mean attachment radius; ties to least |tau|), reported in wrench.unbalanced; 1 the wrench balanced with the least squared bound violation. Either way tensions.feasible is false there")
        .typed(Type::Integer)
        .range(0.0, 1.0)
        .tunable()
        .field("limits.infeasible");
    for (r, c, name, unit) in [
        (0, 0, "xx", NPerM),
        (0, 1, "xy", NPerM),
        (0, 2, "xphi", NPerRad),
        (1, 1, "yy", NPerM),
        (1, 2, "yphi", NPerRad),
        (2, 2, "phiphi", NMPerRad),
    ] {
        t.output(
            format!("stiffness.{name}"),
            unit,
            Stiffness(r, c),
            Deps::All,
            "platform stiffness K = -dw/dq at the current pose and tensions, winches locked: sum of k_i a_i a_i^T and the tensions' geometric term (symmetric)",
        );
    }
    for k in 0..3 {
        t.output(
            format!("mode[{}].frequency", k + 1),
            Hz,
            ModeFrequency(k),
            Deps::All,
            "natural frequency of M q'' + K q = 0, M = diag(m, m, I_z), ascending; 0 for a mode that is not stable",
        );
    }
    t.output(
        "tool.deflection.x",
        M,
        ToolDeflectionX,
        Deps::All,
        "x deflection of the tool tip under the cutting load, from dq = K^-1 w_cut",
    )
    .show("mm");
    t.output("tool.deflection.y", M, ToolDeflectionY, Deps::All, "y deflection of the tool tip under the cutting load")
        .show("mm");
    t.output("cut.depthError", M, DepthError, Deps::All, "tool deflection along the surface's outward normal: positive when the tool is pushed out of the material (the cut is shallower than planned)")
        .show("mm");
    t.param("tensions.objective", One, TensionObjective, "which tensions among those within [tension.min, tension.max] that balance the wrench: 0 least 2-norm (the paper's); 1 max-margin, the largest min_i min(tau_i - tension.min, tension.max - tau_i); 2 min-max, the smallest largest tension; ties to least |tau|. Where infeasible, tensions.infeasible decides")
        .typed(Type::Integer)
        .range(0.0, 2.0)
        .tunable()
        .field("limits.objective");

    // Bounds from the motors (issue 13), after the rows above so that their value references stay.
    t.param("motor.torqueMax", NM, MotorTorqueMax, "T_max: largest torque of each motor; the upper tension bound of wire i becomes min(tension.max, (T_max - c_m dbeta_i/dt - I_p d2beta_i/dt2)/r_p) (eq. 3), what the motor can give after its own inertia and damping. 0: no motor bound (tension.max alone)")
        .min(0.0)
        .tunable()
        .field("limits.motor_torque_max");
    for i in 0..WIRES {
        let w = i + 1;
        t.output(
            format!("wire[{w}].tensionMax"),
            N,
            UpperBound(i),
            Deps::Cut,
            format!("upper tension bound of wire {w} at this sample: tension.max, or the motor's (T_max - c_m dbeta_{w}/dt - I_p d2beta_{w}/dt2)/r_p where that is lower"),
        );
        t.output(
            format!("wire[{w}].motorLimited"),
            One,
            MotorLimited(i),
            Deps::Cut,
            format!("the upper bound of wire {w} is the motor's torque limit (below tension.max), not the rope's"),
        )
        .typed(Type::Boolean);
    }
    t.output(
        "tensions.bindingBound",
        One,
        BindingBound,
        Deps::All,
        "the bound tensions.margin is measured to, of tensions.bindingWire: 1 tension.min, 2 tension.max, 3 the motor's torque limit (motor.torqueMax)",
    )
    .typed(Type::Integer);
    t.finish()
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
        assert!(t.iter().all(|v| v.causality == Causality::Input || !matches!(v.key, Key::Input(_))));
    }
}
