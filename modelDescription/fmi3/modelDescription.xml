<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="CableCut" instantiationToken="{c3bd69f6-b95a-32e0-fbfd-ac6fd59c7866}" description="Planar 4-wire parallel manipulator machining an oblique cut (Agahi &amp; Notash): platform trajectory, Merchant cutting forces, least-norm wire tensions within bounds, motor torques, wire rope recommendation" author="cablecut" version="0.1.0" generationTool="cablecut fmu packager 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="CableCut" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="mm/s" factor="1000"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m.s">
      <BaseUnit kg="1" m="2" s="-1"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
    <Unit name="J/m3">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="J/mm3" factor="0.000000001"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
      <DisplayUnit name="N/um" factor="0.000001"/>
    </Unit>
    <Unit name="N/rad">
      <BaseUnit kg="1" m="1" s="-2" rad="-1"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="cut start and end, tension feasibility changes, initialization"/>
    <Category name="logStatusWarning" description="fmi3Warning: infeasible tensions, specific energy outside the material&apos;s range"/>
    <Category name="logStatusDiscard" description="fmi3Discard: a step that cannot be completed"/>
    <Category name="logStatusError" description="fmi3Error: illegal calls, bad arguments, invalid parameters"/>
    <Category name="logStatusFatal" description="fmi3Fatal: internal failure; the instance is unusable"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="anchor.x" valueReference="1" description="x of anchor Ai, a_i (Section 2.1)" causality="parameter" variability="fixed" unit="m" start="-1 1 1 -1">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="anchor.y" valueReference="2" description="y of anchor Ai" causality="parameter" variability="fixed" unit="m" start="-0.75 -0.75 0.75 0.75">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="attachment.radius" valueReference="3" description="r_Bi/P: distance of attachment Bi from P" causality="parameter" variability="fixed" unit="m" min="0" start="0.125 0.125 0.125 0.125">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="attachment.angle" valueReference="4" description="theta_i: orientation of r_Bi/P in the platform frame" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" start="3.9269908169872414 5.497787143782138 0.7853981633974483 2.356194490192345">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="platform.mass" valueReference="5" description="m: platform mass (eq. 2)" causality="parameter" variability="fixed" unit="kg" min="0" start="2"/>
    <Float64 name="platform.inertia" valueReference="6" description="I_z: platform moment of inertia about P (eq. 2)" causality="parameter" variability="fixed" unit="kg.m2" min="0" start="0.0144"/>
    <Float64 name="spool.radius" valueReference="7" description="r_pi: spool radius (eq. 3)" causality="parameter" variability="fixed" unit="m" min="0" start="0.05 0.05 0.05 0.05">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="spool.inertia" valueReference="8" description="I_pi: spool moment of inertia (eq. 3)" causality="parameter" variability="fixed" unit="kg.m2" min="0" start="0.0008 0.0008 0.0008 0.0008">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="spool.damping" valueReference="9" description="c_mi: viscous damping at motor shaft i (eq. 3)" causality="parameter" variability="fixed" unit="N.m.s" min="0" start="0.01 0.01 0.01 0.01">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="gravity" valueReference="10" description="g, acting along -Y (eq. 2)" causality="parameter" variability="fixed" unit="m/s2" start="9.81"/>
    <Float64 name="tool.mountRadius" valueReference="11" description="|r_C1/P|: distance of the tool mount C1 from P" causality="parameter" variability="fixed" unit="m" min="0" start="0.12"/>
    <Float64 name="tool.mountAngle" valueReference="12" description="theta_c1: orientation of r_C1/P in the platform frame" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" start="4.1887902047863905"/>
    <Float64 name="tool.length" valueReference="13" description="|r_C2/C1|: tool length from C1 to the tip C2" causality="parameter" variability="fixed" unit="m" min="0" start="0.12"/>
    <Float64 name="tool.angle" valueReference="14" description="theta_c2: orientation of r_C2/C1 from the direction of r_C1/P" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" start="0.8726646259971648"/>
    <Float64 name="workpiece.W1.x" valueReference="15" description="x of W1, start of the surface to cut (Figure 5)" causality="parameter" variability="fixed" unit="m" start="-0.25"/>
    <Float64 name="workpiece.W1.y" valueReference="16" description="y of W1" causality="parameter" variability="fixed" unit="m" start="-0.4"/>
    <Float64 name="workpiece.W2.x" valueReference="17" description="x of W2, end of the surface to cut" causality="parameter" variability="fixed" unit="m" start="0.5"/>
    <Float64 name="workpiece.W2.y" valueReference="18" description="y of W2" causality="parameter" variability="fixed" unit="m" start="-0.3"/>
    <Float64 name="cut.depth" valueReference="19" description="d_ct: depth of cut of the planned path (eq. 13)" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0" start="0.001"/>
    <Float64 name="cut.width" valueReference="20" description="w_c: width of cut (eq. 21)" causality="parameter" variability="tunable" unit="m" displayUnit="mm" min="0" start="0.004"/>
    <Float64 name="cut.approach" valueReference="21" description="r_W5/W3: approach distance before the cut (eq. 14)" causality="parameter" variability="fixed" unit="m" min="0" start="0.2"/>
    <Float64 name="cut.retract" valueReference="22" description="r_W6/W4: retract distance after the cut (eq. 15)" causality="parameter" variability="fixed" unit="m" min="0" start="0.2"/>
    <Float64 name="cut.friction" valueReference="23" description="mu_k: chip-tool friction coefficient (eq. 18)" causality="parameter" variability="tunable" min="0" start="0.5"/>
    <Float64 name="cut.rakeAngle" valueReference="24" description="alpha_r: rake angle (eq. 17)" causality="parameter" variability="tunable" unit="rad" displayUnit="deg" start="0.17453292519943295"/>
    <Int32 name="material" valueReference="25" description="Table 1 material the specific energy is checked against: 0 custom (no check), 1 aluminium, 2 cast iron, 3 copper, 4 high-temperature, 5 magnesium, 6 nickel, 7 refractory, 8 stainless steel, 9 steel, 10 titanium alloys" causality="parameter" variability="tunable" min="0" max="10" start="1"/>
    <Boolean name="material.dullTool" valueReference="26" description="dull tool: multiply the specific energy by 1.25 (Table 1)" causality="parameter" variability="tunable" start="false"/>
    <Int32 name="path.source" valueReference="27" description="0: built-in paper path (Section 3); 1: tool path from the toolPath inputs with their derivatives; 2: tool path from toolPath.x/.y/.phi, derivatives estimated from the previous communication points" causality="parameter" variability="fixed" min="0" max="2" start="0"/>
    <Float64 name="path.startTime" valueReference="28" description="built-in path: time the tip leaves W5" causality="parameter" variability="fixed" unit="s" start="0"/>
    <Float64 name="path.duration" valueReference="29" description="built-in path: time from W5 to W6 (quintic, Section 3)" causality="parameter" variability="fixed" unit="s" min="0" start="10"/>
    <Float64 name="path.phiStart" valueReference="30" description="built-in path: platform orientation at W5" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="path.phiEnd" valueReference="31" description="built-in path: platform orientation at W6" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" start="0.03490658503988659"/>
    <Float64 name="tension.min" valueReference="32" description="tau_min: least allowed wire tension (eq. 26)" causality="parameter" variability="tunable" unit="N" min="0" start="2"/>
    <Float64 name="tension.max" valueReference="33" description="tau_max: largest allowed wire tension (eq. 26)" causality="parameter" variability="tunable" unit="N" min="0" start="70000"/>
    <Float64 name="wire.safetyFactor" valueReference="34" description="required breaking strength = peak tension x safety factor" causality="parameter" variability="tunable" min="1" start="3"/>
    <Int32 name="wire.family" valueReference="35" description="ropes the recommendation may pick: 0 any, 1 galvanized, 2 stainless" causality="parameter" variability="tunable" min="0" max="2" start="0"/>
    <Int32 name="spool.accelerationMethod" valueReference="36" description="0: backward difference over the communication step (eq. 5); 1: analytic (J&apos;x&apos; + J x&apos;&apos;)/r_p" causality="parameter" variability="fixed" min="0" max="1" start="0"/>
    <Boolean name="tensions.stopOnInfeasible" valueReference="37" description="false: continue with a warning and tensions.feasible = false; true: fmi3DoStep returns fmi3Discard and the FMU asks to terminate" causality="parameter" variability="tunable" start="false"/>
    <Float64 name="toolPath.x" valueReference="38" description="tool tip x_C2 (path.source 1, 2)" causality="input" variability="continuous" unit="m" start="-0.44811341641643593"/>
    <Float64 name="toolPath.y" valueReference="39" description="tool tip y_C2 (path.source 1, 2)" causality="input" variability="continuous" unit="m" start="-0.42742397191888626"/>
    <Float64 name="toolPath.phi" valueReference="40" description="platform orientation phi (path.source 1, 2)" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="toolPath.vx" valueReference="41" description="tool tip velocity x (path.source 1)" causality="input" variability="continuous" unit="m/s" start="0"/>
    <Float64 name="toolPath.vy" valueReference="42" description="tool tip velocity y (path.source 1)" causality="input" variability="continuous" unit="m/s" start="0"/>
    <Float64 name="toolPath.omega" valueReference="43" description="platform angular velocity (path.source 1)" causality="input" variability="continuous" unit="rad/s" start="0"/>
    <Float64 name="toolPath.ax" valueReference="44" description="tool tip acceleration x (path.source 1)" causality="input" variability="continuous" unit="m/s2" start="0"/>
    <Float64 name="toolPath.ay" valueReference="45" description="tool tip acceleration y (path.source 1)" causality="input" variability="continuous" unit="m/s2" start="0"/>
    <Float64 name="toolPath.alpha" valueReference="46" description="platform angular acceleration (path.source 1)" causality="input" variability="continuous" unit="rad/s2" start="0"/>
    <Float64 name="specificEnergy" valueReference="47" description="u_t: specific cutting energy (eq. 20, Table 1)" causality="input" variability="continuous" unit="J/m3" displayUnit="J/mm3" min="0" start="400000000"/>
    <Float64 name="externalWrench.Fx" valueReference="48" description="additional external force on the platform, x" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="externalWrench.Fy" valueReference="49" description="additional external force on the platform, y" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="externalWrench.Mz" valueReference="50" description="additional external moment on the platform about P" causality="input" variability="continuous" unit="N.m" start="0"/>
    <Float64 name="wire.tension" valueReference="51" description="tau_i: least-norm tension within [tension.min, tension.max] (eqs. 26-33)" causality="output" variability="continuous" initial="calculated" unit="N">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="wire.motorTorque" valueReference="52" description="T_i: motor torque (eq. 3)" causality="output" variability="continuous" initial="calculated" unit="N.m">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="wire.length" valueReference="53" description="l_i: wire length" causality="output" variability="continuous" initial="calculated" unit="m">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="wire.lengthRate" valueReference="54" description="dl_i/dt (eq. 1)" causality="output" variability="continuous" initial="calculated" unit="m/s">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="wire.spoolAngle" valueReference="55" description="beta_i: spool rotation, 0 at the start" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="wire.spoolSpeed" valueReference="56" description="dbeta_i/dt (eq. 4)" causality="output" variability="continuous" initial="calculated" unit="rad/s">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="wire.spoolAcceleration" valueReference="57" description="d2beta_i/dt2 (eq. 5 or analytic)" causality="output" variability="continuous" initial="calculated" unit="rad/s2">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="platform.x" valueReference="58" description="x of P (eq. 9)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="platform.y" valueReference="59" description="y of P (eq. 9)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="platform.phi" valueReference="60" description="platform orientation" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="platform.vx" valueReference="61" description="x velocity of P (eq. 11)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="platform.vy" valueReference="62" description="y velocity of P (eq. 11)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="platform.omega" valueReference="63" description="platform angular velocity" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="tool.x" valueReference="64" description="tool tip x_C2" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="tool.y" valueReference="65" description="tool tip y_C2" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Boolean name="cut.active" valueReference="66" description="the tool tip is in the material and moving along the surface" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="cut.force" valueReference="67" description="F_c = w_c d u_t (eq. 21), d the tip&apos;s depth below the surface" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="cut.thrust" valueReference="68" description="F_t = F_c tan(beta_f - alpha_r) (eq. 17)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="cut.power" valueReference="69" description="P_c = F_c v_t (eq. 19)" causality="output" variability="continuous" initial="calculated" unit="W"/>
    <Float64 name="cut.speed" valueReference="70" description="v_t: cutting speed along the surface" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="wrench.Fx" valueReference="71" description="x force the wires exert, J^T tau (eq. 24)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="wrench.Fy" valueReference="72" description="y force the wires exert" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="wrench.Mz" valueReference="73" description="moment the wires exert about P" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Boolean name="tensions.feasible" valueReference="74" description="some tensions within [tension.min, tension.max] balance the wrench" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="tensions.margin" valueReference="75" description="distance of the nearest tension to its bound; negative when violated" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Int32 name="tensions.bindingWire" valueReference="76" description="wire (1-based) nearest to or furthest beyond its bound" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="tensions.violation" valueReference="77" description="largest bound violation when infeasible, else 0" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="tensions.lambda" valueReference="78" description="lambda: weight of the null-space vector (eq. 29), signed so that its entries sum &gt;= 0" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="tensions.lambdaMin" valueReference="79" description="lower end of the feasible interval of lambda (Section 3)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="tensions.lambdaMax" valueReference="80" description="upper end of the feasible interval of lambda" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="tensions.peak" valueReference="81" description="largest wire tension so far" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Int32 name="tensions.peakWire" valueReference="82" description="wire (1-based) of tensions.peak" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="tensions.peakTime" valueReference="83" description="time of tensions.peak" causality="output" variability="continuous" initial="calculated" unit="s"/>
    <Float64 name="wire.requiredBreakingStrength" valueReference="84" description="tensions.peak x wire.safetyFactor" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <String name="wire.recommended" valueReference="85" description="smallest catalogue rope (MIL-DTL-83420) meeting the required breaking strength, or &apos;none suffices&apos;" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="wire.recommendedDiameter" valueReference="86" description="diameter of wire.recommended, 0 if none suffices" causality="output" variability="continuous" initial="calculated" unit="m" displayUnit="mm"/>
    <Float64 name="wire.recommendedBreakingStrength" valueReference="87" description="minimum breaking strength of wire.recommended, 0 if none suffices" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Boolean name="drive.feedback" valueReference="88" description="false: the drives deliver the demanded motor torques exactly; true: the tensions they deliver follow from wire[i].driveTorque (eq. 3 solved for tau) and decide wrench.unbalanced" causality="parameter" variability="tunable" start="false"/>
    <Float64 name="cut.depthDeviation" valueReference="89" description="chip depth deviation from a vibration model: F_c = w_c (d + deviation) u_t, no cut where d + deviation &lt;= 0; positive cuts deeper" causality="input" variability="continuous" unit="m" displayUnit="mm" start="0"/>
    <Float64 name="wire.driveTorque" valueReference="90" description="T_i the drive delivers (used with drive.feedback = true)" causality="input" variability="continuous" unit="N.m" start="0 0 0 0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="cut.wrench.Fx" valueReference="91" description="x force of the cut on the platform, W (eqs. 22-25)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="cut.wrench.Fy" valueReference="92" description="y force of the cut on the platform" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="cut.wrench.Mz" valueReference="93" description="moment of the cut on the platform about P" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="wrench.unbalanced.Fx" valueReference="94" description="x force the platform feels that the plan did not foresee: J^T tau_delivered - (M x&apos;&apos; - g - W) with drive.feedback, else J^T tau - (M x&apos;&apos; - g - W), 0 where the tensions balance the wrench" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="wrench.unbalanced.Fy" valueReference="95" description="y force the platform feels that the plan did not foresee" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="wrench.unbalanced.Mz" valueReference="96" description="moment about P the platform feels that the plan did not foresee" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="wire.axialRigidity" valueReference="97" description="E A of the wires: axial stiffness k_i = E A / L_i; the start value is the installed rope&apos;s (the paper&apos;s 3/8 in 7x19 galvanized, data/wire_ropes.toml)" causality="parameter" variability="tunable" unit="N" min="0" start="4468079.7474714825"/>
    <Int32 name="tensions.infeasible" valueReference="98" description="where no tensions within [tension.min, tension.max] balance the wrench: 0 tensions within the bounds with the least wrench residual |(dFx, dFy, dMz/rho)| (rho the mean attachment radius; ties to least |tau|), reported in wrench.unbalanced; 1 the wrench balanced with the least squared bound violation. Either way tensions.feasible is false there" causality="parameter" variability="tunable" min="0" max="1" start="0"/>
    <Float64 name="stiffness.xx" valueReference="99" description="platform stiffness K = -dw/dq at the current pose and tensions, winches locked: sum of k_i a_i a_i^T and the tensions&apos; geometric term (symmetric)" causality="output" variability="continuous" initial="calculated" unit="N/m"/>
    <Float64 name="stiffness.xy" valueReference="100" description="platform stiffness K = -dw/dq at the current pose and tensions, winches locked: sum of k_i a_i a_i^T and the tensions&apos; geometric term (symmetric)" causality="output" variability="continuous" initial="calculated" unit="N/m"/>
    <Float64 name="stiffness.xphi" valueReference="101" description="platform stiffness K = -dw/dq at the current pose and tensions, winches locked: sum of k_i a_i a_i^T and the tensions&apos; geometric term (symmetric)" causality="output" variability="continuous" initial="calculated" unit="N/rad"/>
    <Float64 name="stiffness.yy" valueReference="102" description="platform stiffness K = -dw/dq at the current pose and tensions, winches locked: sum of k_i a_i a_i^T and the tensions&apos; geometric term (symmetric)" causality="output" variability="continuous" initial="calculated" unit="N/m"/>
    <Float64 name="stiffness.yphi" valueReference="103" description="platform stiffness K = -dw/dq at the current pose and tensions, winches locked: sum of k_i a_i a_i^T and the tensions&apos; geometric term (symmetric)" causality="output" variability="continuous" initial="calculated" unit="N/rad"/>
    <Float64 name="stiffness.phiphi" valueReference="104" description="platform stiffness K = -dw/dq at the current pose and tensions, winches locked: sum of k_i a_i a_i^T and the tensions&apos; geometric term (symmetric)" causality="output" variability="continuous" initial="calculated" unit="N.m/rad"/>
    <Float64 name="mode.frequency" valueReference="105" description="natural frequency of M q&apos;&apos; + K q = 0, M = diag(m, m, I_z), ascending; 0 for a mode that is not stable" causality="output" variability="continuous" initial="calculated" unit="Hz">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="tool.deflection.x" valueReference="106" description="x deflection of the tool tip under the cutting load, from dq = K^-1 w_cut" causality="output" variability="continuous" initial="calculated" unit="m" displayUnit="mm"/>
    <Float64 name="tool.deflection.y" valueReference="107" description="y deflection of the tool tip under the cutting load" causality="output" variability="continuous" initial="calculated" unit="m" displayUnit="mm"/>
    <Float64 name="cut.depthError" valueReference="108" description="tool deflection along the surface&apos;s outward normal: positive when the tool is pushed out of the material (the cut is shallower than planned)" causality="output" variability="continuous" initial="calculated" unit="m" displayUnit="mm"/>
    <Int32 name="tensions.objective" valueReference="109" description="which tensions among those within [tension.min, tension.max] that balance the wrench: 0 least 2-norm (the paper&apos;s); 1 max-margin, the largest min_i min(tau_i - tension.min, tension.max - tau_i); 2 min-max, the smallest largest tension; ties to least |tau|. Where infeasible, tensions.infeasible decides" causality="parameter" variability="tunable" min="0" max="2" start="0"/>
    <Float64 name="motor.torqueMax" valueReference="110" description="T_max: largest torque of each motor; the upper tension bound of wire i becomes min(tension.max, (T_max - c_m dbeta_i/dt - I_p d2beta_i/dt2)/r_p) (eq. 3), what the motor can give after its own inertia and damping. 0: no motor bound (tension.max alone)" causality="parameter" variability="tunable" unit="N.m" min="0" start="0"/>
    <Float64 name="wire.tensionMax" valueReference="111" description="upper tension bound of wire i at this sample: tension.max, or the motor&apos;s (T_max - c_m dbeta_i/dt - I_p d2beta_i/dt2)/r_p where that is lower" causality="output" variability="continuous" initial="calculated" unit="N">
      <Dimension start="4"/>
    </Float64>
    <Boolean name="wire.motorLimited" valueReference="112" description="the upper bound of wire i is the motor&apos;s torque limit (below tension.max), not the rope&apos;s" causality="output" variability="discrete" initial="calculated">
      <Dimension start="4"/>
    </Boolean>
    <Int32 name="tensions.bindingBound" valueReference="113" description="the bound tensions.margin is measured to, of tensions.bindingWire: 1 tension.min, 2 tension.max, 3 the motor&apos;s torque limit (motor.torqueMax)" causality="output" variability="discrete" initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="51" dependencies="38 39 40 41 42 43 44 45 46 47 48 49 50 89"/>
    <Output valueReference="52" dependencies="38 39 40 41 42 43 44 45 46 47 48 49 50 89"/>
    <Output valueReference="53" dependencies="38 39 40"/>
    <Output valueReference="54" dependencies="38 39 40 41 42 43"/>
    <Output valueReference="55" dependencies="38 39 40"/>
    <Output valueReference="56" dependencies="38 39 40 41 42 43"/>
    <Output valueReference="57" dependencies="38 39 40 41 42 43 44 45 46 47 89"/>
    <Output valueReference="58" dependencies="38 39 40"/>
    <Output valueReference="59" dependencies="38 39 40"/>
    <Output valueReference="60" dependencies="38 39 40"/>
    <Output valueReference="61" dependencies="38 39 40 41 42 43"/>
    <Output valueReference="62" dependencies="38 39 40 41 42 43"/>
    <Output valueReference="63" dependencies="38 39 40 41 42 43"/>
    <Output valueReference="64" dependencies="38 39"/>
    <Output valueReference="65" dependencies="38 39"/>
    <Output valueReference="66" dependencies="38 39 40 41 42 43 44 45 46 47 89"/>
    <Output valueReference="67" dependencies="38 39 40 41 42 43 44 45 46 47 89"/>
    <Output valueReference="68" dependencies="38 39 40 41 42 43 44 45 46 47 89"/>
    <Output valueReference="69" dependencies="38 39 40 41 42 43 44 45 46 47 89"/>
    <Output valueReference="70" dependencies="38 39 40 41 42 43 44 45 46 47 89"/>
    <Output valueReference="71" dependencies="38 39 40 41 42 43 44 45 46 47 48 49 50 89"/>
    <Output valueReference="72" dependencies="38 39 40 41 42 43 44 45 46 47 48 49 50 89"/>
    <Output valueReference="73" dependencies="38 39 40 41 42 43 44 45 46 47 48 49 50 89"/>
    <Output valueReference="74" dependencies="38 39 40 41 42 43 44 45 46 47 48 49 50 89"/>
    <Output valueReference="75" dependencies="38 39 40 41 42 43 44 45 46 47 48 49 50 89"/>
    <Output valueReference="76" dependencies="38 39 40 41 42 43 44 45 46 47 48 49 50 89"/>
    <Output valueReference="77" dependencies="38 39 40 41 42 43 44 45 46 47 48 49 50 89"/>
    <Output valueReference="78" dependencies="38 39 40 41 42 43 44 45 46 47 48 49 50 89"/>
    <Output valueReference="79" dependencies="38 39 40 41 42 43 44 45 46 47 48 49 50 89"/>
    <Output valueReference="80" dependencies="38 39 40 41 42 43 44 45 46 47 48 49 50 89"/>
    <Output valueReference="81" dependencies="38 39 40 41 42 43 44 45 46 47 48 49 50 89"/>
    <Output valueReference="82" dependencies="38 39 40 41 42 43 44 45 46 47 48 49 50 89"/>
    <Output valueReference="83" dependencies="38 39 40 41 42 43 44 45 46 47 48 49 50 89"/>
    <Output valueReference="84" dependencies="38 39 40 41 42 43 44 45 46 47 48 49 50 89"/>
    <Output valueReference="85" dependencies="38 39 40 41 42 43 44 45 46 47 48 49 50 89"/>
    <Output valueReference="86" dependencies="38 39 40 41 42 43 44 45 46 47 48 49 50 89"/>
    <Output valueReference="87" dependencies="38 39 40 41 42 43 44 45 46 47 48 49 50 89"/>
    <Output valueReference="91" dependencies="38 39 40 41 42 43 44 45 46 47 89"/>
    <Output valueReference="92" dependencies="38 39 40 41 42 43 44 45 46 47 89"/>
    <Output valueReference="93" dependencies="38 39 40 41 42 43 44 45 46 47 89"/>
    <Output valueReference="94" dependencies="38 39 40 41 42 43 44 45 46 47 48 49 50 89 90"/>
    <Output valueReference="95" dependencies="38 39 40 41 42 43 44 45 46 47 48 49 50 89 90"/>
    <Output valueReference="96" dependencies="38 39 40 41 42 43 44 45 46 47 48 49 50 89 90"/>
    <Output valueReference="99" dependencies="38 39 40 41 42 43 44 45 46 47 48 49 50 89"/>
    <Output valueReference="100" dependencies="38 39 40 41 42 43 44 45 46 47 48 49 50 89"/>
    <Output valueReference="101" dependencies="38 39 40 41 42 43 44 45 46 47 48 49 50 89"/>
    <Output valueReference="102" dependencies="38 39 40 41 42 43 44 45 46 47 48 49 50 89"/>
    <Output valueReference="103" dependencies="38 39 40 41 42 43 44 45 46 47 48 49 50 89"/>
    <Output valueReference="104" dependencies="38 39 40 41 42 43 44 45 46 47 48 49 50 89"/>
    <Output valueReference="105" dependencies="38 39 40 41 42 43 44 45 46 47 48 49 50 89"/>
    <Output valueReference="106" dependencies="38 39 40 41 42 43 44 45 46 47 48 49 50 89"/>
    <Output valueReference="107" dependencies="38 39 40 41 42 43 44 45 46 47 48 49 50 89"/>
    <Output valueReference="108" dependencies="38 39 40 41 42 43 44 45 46 47 48 49 50 89"/>
    <Output valueReference="111" dependencies="38 39 40 41 42 43 44 45 46 47 89"/>
    <Output valueReference="112" dependencies="38 39 40 41 42 43 44 45 46 47 89"/>
    <Output valueReference="113" dependencies="38 39 40 41 42 43 44 45 46 47 48 49 50 89"/>
    <InitialUnknown valueReference="51"/>
    <InitialUnknown valueReference="52"/>
    <InitialUnknown valueReference="53"/>
    <InitialUnknown valueReference="54"/>
    <InitialUnknown valueReference="55"/>
    <InitialUnknown valueReference="56"/>
    <InitialUnknown valueReference="57"/>
    <InitialUnknown valueReference="58"/>
    <InitialUnknown valueReference="59"/>
    <InitialUnknown valueReference="60"/>
    <InitialUnknown valueReference="61"/>
    <InitialUnknown valueReference="62"/>
    <InitialUnknown valueReference="63"/>
    <InitialUnknown valueReference="64"/>
    <InitialUnknown valueReference="65"/>
    <InitialUnknown valueReference="66"/>
    <InitialUnknown valueReference="67"/>
    <InitialUnknown valueReference="68"/>
    <InitialUnknown valueReference="69"/>
    <InitialUnknown valueReference="70"/>
    <InitialUnknown valueReference="71"/>
    <InitialUnknown valueReference="72"/>
    <InitialUnknown valueReference="73"/>
    <InitialUnknown valueReference="74"/>
    <InitialUnknown valueReference="75"/>
    <InitialUnknown valueReference="76"/>
    <InitialUnknown valueReference="77"/>
    <InitialUnknown valueReference="78"/>
    <InitialUnknown valueReference="79"/>
    <InitialUnknown valueReference="80"/>
    <InitialUnknown valueReference="81"/>
    <InitialUnknown valueReference="82"/>
    <InitialUnknown valueReference="83"/>
    <InitialUnknown valueReference="84"/>
    <InitialUnknown valueReference="85"/>
    <InitialUnknown valueReference="86"/>
    <InitialUnknown valueReference="87"/>
    <InitialUnknown valueReference="91"/>
    <InitialUnknown valueReference="92"/>
    <InitialUnknown valueReference="93"/>
    <InitialUnknown valueReference="94"/>
    <InitialUnknown valueReference="95"/>
    <InitialUnknown valueReference="96"/>
    <InitialUnknown valueReference="99"/>
    <InitialUnknown valueReference="100"/>
    <InitialUnknown valueReference="101"/>
    <InitialUnknown valueReference="102"/>
    <InitialUnknown valueReference="103"/>
    <InitialUnknown valueReference="104"/>
    <InitialUnknown valueReference="105"/>
    <InitialUnknown valueReference="106"/>
    <InitialUnknown valueReference="107"/>
    <InitialUnknown valueReference="108"/>
    <InitialUnknown valueReference="111"/>
    <InitialUnknown valueReference="112"/>
    <InitialUnknown valueReference="113"/>
  </ModelStructure>
</fmiModelDescription>
