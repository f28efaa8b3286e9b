<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="CableCut" guid="{7c378f59-fdb4-777b-1891-a6720ac49001}" description="Planar 4-wire parallel manipulator machining an oblique cut (Agahi &amp; Notash): platform trajectory, Merchant cutting forces, least-norm wire tensions within bounds, motor torques, wire rope recommendation" author="cablecut" version="0.1.0" generationTool="cablecut fmu packager 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="CableCut" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Category name="logStatusWarning" description="fmi2Warning: infeasible tensions, specific energy outside the material&apos;s range"/>
    <Category name="logStatusDiscard" description="fmi2Discard: a step that cannot be completed"/>
    <Category name="logStatusError" description="fmi2Error: illegal calls, bad arguments, invalid parameters"/>
    <Category name="logStatusFatal" description="fmi2Fatal: internal failure; the instance is unusable"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="anchor[1].x" valueReference="0" description="x of anchor A1, a_1 (Section 2.1)" causality="parameter" variability="fixed">
      <Real unit="m" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="anchor[1].y" valueReference="1" description="y of anchor A1" causality="parameter" variability="fixed">
      <Real unit="m" start="-0.75"/>
    </ScalarVariable>
    <ScalarVariable name="anchor[2].x" valueReference="2" description="x of anchor A2, a_2 (Section 2.1)" causality="parameter" variability="fixed">
      <Real unit="m" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="anchor[2].y" valueReference="3" description="y of anchor A2" causality="parameter" variability="fixed">
      <Real unit="m" start="-0.75"/>
    </ScalarVariable>
    <ScalarVariable name="anchor[3].x" valueReference="4" description="x of anchor A3, a_3 (Section 2.1)" causality="parameter" variability="fixed">
      <Real unit="m" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="anchor[3].y" valueReference="5" description="y of anchor A3" causality="parameter" variability="fixed">
      <Real unit="m" start="0.75"/>
    </ScalarVariable>
    <ScalarVariable name="anchor[4].x" valueReference="6" description="x of anchor A4, a_4 (Section 2.1)" causality="parameter" variability="fixed">
      <Real unit="m" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="anchor[4].y" valueReference="7" description="y of anchor A4" causality="parameter" variability="fixed">
      <Real unit="m" start="0.75"/>
    </ScalarVariable>
    <ScalarVariable name="attachment[1].radius" valueReference="8" description="r_B1/P: distance of attachment B1 from P" causality="parameter" variability="fixed">
      <Real unit="m" min="0" start="0.125"/>
    </ScalarVariable>
    <ScalarVariable name="attachment[1].angle" valueReference="9" description="theta_1: orientation of r_B1/P in the platform frame" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="3.9269908169872414"/>
    </ScalarVariable>
    <ScalarVariable name="attachment[2].radius" valueReference="10" description="r_B2/P: distance of attachment B2 from P" causality="parameter" variability="fixed">
      <Real unit="m" min="0" start="0.125"/>
    </ScalarVariable>
    <ScalarVariable name="attachment[2].angle" valueReference="11" description="theta_2: orientation of r_B2/P in the platform frame" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="5.497787143782138"/>
    </ScalarVariable>
    <ScalarVariable name="attachment[3].radius" valueReference="12" description="r_B3/P: distance of attachment B3 from P" causality="parameter" variability="fixed">
      <Real unit="m" min="0" start="0.125"/>
    </ScalarVariable>
    <ScalarVariable name="attachment[3].angle" valueReference="13" description="theta_3: orientation of r_B3/P in the platform frame" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.7853981633974483"/>
    </ScalarVariable>
    <ScalarVariable name="attachment[4].radius" valueReference="14" description="r_B4/P: distance of attachment B4 from P" causality="parameter" variability="fixed">
      <Real unit="m" min="0" start="0.125"/>
    </ScalarVariable>
    <ScalarVariable name="attachment[4].angle" valueReference="15" description="theta_4: orientation of r_B4/P in the platform frame" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="2.356194490192345"/>
    </ScalarVariable>
    <ScalarVariable name="platform.mass" valueReference="16" description="m: platform mass (eq. 2)" causality="parameter" variability="fixed">
      <Real unit="kg" min="0" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="platform.inertia" valueReference="17" description="I_z: platform moment of inertia about P (eq. 2)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" start="0.0144"/>
    </ScalarVariable>
    <ScalarVariable name="spool[1].radius" valueReference="18" description="r_p1: spool radius (eq. 3)" causality="parameter" variability="fixed">
      <Real unit="m" min="0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="spool[1].inertia" valueReference="19" description="I_p1: spool moment of inertia (eq. 3)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" start="0.0008"/>
    </ScalarVariable>
    <ScalarVariable name="spool[1].damping" valueReference="20" description="c_m1: viscous damping at motor shaft 1 (eq. 3)" causality="parameter" variability="fixed">
      <Real unit="N.m.s" min="0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="spool[2].radius" valueReference="21" description="r_p2: spool radius (eq. 3)" causality="parameter" variability="fixed">
      <Real unit="m" min="0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="spool[2].inertia" valueReference="22" description="I_p2: spool moment of inertia (eq. 3)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" start="0.0008"/>
    </ScalarVariable>
    <ScalarVariable name="spool[2].damping" valueReference="23" description="c_m2: viscous damping at motor shaft 2 (eq. 3)" causality="parameter" variability="fixed">
      <Real unit="N.m.s" min="0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="spool[3].radius" valueReference="24" description="r_p3: spool radius (eq. 3)" causality="parameter" variability="fixed">
      <Real unit="m" min="0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="spool[3].inertia" valueReference="25" description="I_p3: spool moment of inertia (eq. 3)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" start="0.0008"/>
    </ScalarVariable>
    <ScalarVariable name="spool[3].damping" valueReference="26" description="c_m3: viscous damping at motor shaft 3 (eq. 3)" causality="parameter" variability="fixed">
      <Real unit="N.m.s" min="0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="spool[4].radius" valueReference="27" description="r_p4: spool radius (eq. 3)" causality="parameter" variability="fixed">
      <Real unit="m" min="0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="spool[4].inertia" valueReference="28" description="I_p4: spool moment of inertia (eq. 3)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" start="0.0008"/>
    </ScalarVariable>
    <ScalarVariable name="spool[4].damping" valueReference="29" description="c_m4: viscous damping at motor shaft 4 (eq. 3)" causality="parameter" variability="fixed">
      <Real unit="N.m.s" min="0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="gravity" valueReference="30" description="g, acting along -Y (eq. 2)" causality="parameter" variability="fixed">
      <Real unit="m/s2" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="tool.mountRadius" valueReference="31" description="|r_C1/P|: distance of the tool mount C1 from P" causality="parameter" variability="fixed">
      <Real unit="m" min="0" start="0.12"/>
    </ScalarVariable>
    <ScalarVariable name="tool.mountAngle" valueReference="32" description="theta_c1: orientation of r_C1/P in the platform frame" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="4.1887902047863905"/>
    </ScalarVariable>
    <ScalarVariable name="tool.length" valueReference="33" description="|r_C2/C1|: tool length from C1 to the tip C2" causality="parameter" variability="fixed">
      <Real unit="m" min="0" start="0.12"/>
    </ScalarVariable>
    <ScalarVariable name="tool.angle" valueReference="34" description="theta_c2: orientation of r_C2/C1 from the direction of r_C1/P" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.8726646259971648"/>
    </ScalarVariable>
    <ScalarVariable name="workpiece.W1.x" valueReference="35" description="x of W1, start of the surface to cut (Figure 5)" causality="parameter" variability="fixed">
      <Real unit="m" start="-0.25"/>
    </ScalarVariable>
    <ScalarVariable name="workpiece.W1.y" valueReference="36" description="y of W1" causality="parameter" variability="fixed">
      <Real unit="m" start="-0.4"/>
    </ScalarVariable>
    <ScalarVariable name="workpiece.W2.x" valueReference="37" description="x of W2, end of the surface to cut" causality="parameter" variability="fixed">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="workpiece.W2.y" valueReference="38" description="y of W2" causality="parameter" variability="fixed">
      <Real unit="m" start="-0.3"/>
    </ScalarVariable>
    <ScalarVariable name="cut.depth" valueReference="39" description="d_ct: depth of cut of the planned path (eq. 13)" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="cut.width" valueReference="40" description="w_c: width of cut (eq. 21)" causality="parameter" variability="tunable">
      <Real unit="m" displayUnit="mm" min="0" start="0.004"/>
    </ScalarVariable>
    <ScalarVariable name="cut.approach" valueReference="41" description="r_W5/W3: approach distance before the cut (eq. 14)" causality="parameter" variability="fixed">
      <Real unit="m" min="0" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="cut.retract" valueReference="42" description="r_W6/W4: retract distance after the cut (eq. 15)" causality="parameter" variability="fixed">
      <Real unit="m" min="0" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="cut.friction" valueReference="43" description="mu_k: chip-tool friction coefficient (eq. 18)" causality="parameter" variability="tunable">
      <Real min="0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="cut.rakeAngle" valueReference="44" description="alpha_r: rake angle (eq. 17)" causality="parameter" variability="tunable">
      <Real unit="rad" displayUnit="deg" start="0.17453292519943295"/>
    </ScalarVariable>
    <ScalarVariable name="material" valueReference="45" description="Table 1 material the specific energy is checked against: 0 custom (no check), 1 aluminium, 2 cast iron, 3 copper, 4 high-temperature, 5 magnesium, 6 nickel, 7 refractory, 8 stainless steel, 9 steel, 10 titanium alloys" causality="parameter" variability="tunable">
      <Integer min="0" max="10" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="material.dullTool" valueReference="46" description="dull tool: multiply the specific energy by 1.25 (Table 1)" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="path.source" valueReference="47" description="0: built-in paper path (Section 3); 1: tool path from the toolPath inputs with their derivatives; 2: tool path from toolPath.x/.y/.phi, derivatives estimated from the previous communication points" causality="parameter" variability="fixed">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="path.startTime" valueReference="48" description="built-in path: time the tip leaves W5" causality="parameter" variability="fixed">
      <Real unit="s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="path.duration" valueReference="49" description="built-in path: time from W5 to W6 (quintic, Section 3)" causality="parameter" variability="fixed">
      <Real unit="s" min="0" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="path.phiStart" valueReference="50" description="built-in path: platform orientation at W5" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="path.phiEnd" valueReference="51" description="built-in path: platform orientation at W6" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.03490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="tension.min" valueReference="52" description="tau_min: least allowed wire tension (eq. 26)" causality="parameter" variability="tunable">
      <Real unit="N" min="0" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="tension.max" valueReference="53" description="tau_max: largest allowed wire tension (eq. 26)" causality="parameter" variability="tunable">
      <Real unit="N" min="0" start="70000"/>
    </ScalarVariable>
    <ScalarVariable name="wire.safetyFactor" valueReference="54" description="required breaking strength = peak tension x safety factor" causality="parameter" variability="tunable">
      <Real min="1" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wire.family" valueReference="55" description="ropes the recommendation may pick: 0 any, 1 galvanized, 2 stainless" causality="parameter" variability="tunable">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="spool.accelerationMethod" valueReference="56" description="0: backward difference over the communication step (eq. 5); 1: analytic (J&apos;x&apos; + J x&apos;&apos;)/r_p" causality="parameter" variability="fixed">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tensions.stopOnInfeasible" valueReference="57" description="false: continue with a warning and tensions.feasible = false; true: fmi2DoStep returns fmi2Discard and the FMU asks to terminate" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="toolPath.x" valueReference="58" description="tool tip x_C2 (path.source 1, 2)" causality="input" variability="continuous">
      <Real unit="m" start="-0.44811341641643593"/>
    </ScalarVariable>
    <ScalarVariable name="toolPath.y" valueReference="59" description="tool tip y_C2 (path.source 1, 2)" causality="input" variability="continuous">
      <Real unit="m" start="-0.42742397191888626"/>
    </ScalarVariable>
    <ScalarVariable name="toolPath.phi" valueReference="60" description="platform orientation phi (path.source 1, 2)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="toolPath.vx" valueReference="61" description="tool tip velocity x (path.source 1)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="toolPath.vy" valueReference="62" description="tool tip velocity y (path.source 1)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="toolPath.omega" valueReference="63" description="platform angular velocity (path.source 1)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="toolPath.ax" valueReference="64" description="tool tip acceleration x (path.source 1)" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="toolPath.ay" valueReference="65" description="tool tip acceleration y (path.source 1)" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="toolPath.alpha" valueReference="66" description="platform angular acceleration (path.source 1)" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="specificEnergy" valueReference="67" description="u_t: specific cutting energy (eq. 20, Table 1)" causality="input" variability="continuous">
      <Real unit="J/m3" displayUnit="J/mm3" min="0" start="400000000"/>
    </ScalarVariable>
    <ScalarVariable name="externalWrench.Fx" valueReference="68" description="additional external force on the platform, x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="externalWrench.Fy" valueReference="69" description="additional external force on the platform, y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="externalWrench.Mz" valueReference="70" description="additional external moment on the platform about P" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wire[1].tension" valueReference="71" description="tau_1: least-norm tension within [tension.min, tension.max] (eqs. 26-33)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wire[1].motorTorque" valueReference="72" description="T_1: motor torque (eq. 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wire[1].length" valueReference="73" description="l_1: wire length" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wire[1].lengthRate" valueReference="74" description="dl_1/dt (eq. 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wire[1].spoolAngle" valueReference="75" description="beta_1: spool rotation, 0 at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="wire[1].spoolSpeed" valueReference="76" description="dbeta_1/dt (eq. 4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wire[1].spoolAcceleration" valueReference="77" description="d2beta_1/dt2 (eq. 5 or analytic)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="wire[2].tension" valueReference="78" description="tau_2: least-norm tension within [tension.min, tension.max] (eqs. 26-33)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wire[2].motorTorque" valueReference="79" description="T_2: motor torque (eq. 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wire[2].length" valueReference="80" description="l_2: wire length" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wire[2].lengthRate" valueReference="81" description="dl_2/dt (eq. 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wire[2].spoolAngle" valueReference="82" description="beta_2: spool rotation, 0 at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="wire[2].spoolSpeed" valueReference="83" description="dbeta_2/dt (eq. 4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wire[2].spoolAcceleration" valueReference="84" description="d2beta_2/dt2 (eq. 5 or analytic)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="wire[3].tension" valueReference="85" description="tau_3: least-norm tension within [tension.min, tension.max] (eqs. 26-33)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wire[3].motorTorque" valueReference="86" description="T_3: motor torque (eq. 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wire[3].length" valueReference="87" description="l_3: wire length" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wire[3].lengthRate" valueReference="88" description="dl_3/dt (eq. 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wire[3].spoolAngle" valueReference="89" description="beta_3: spool rotation, 0 at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="wire[3].spoolSpeed" valueReference="90" description="dbeta_3/dt (eq. 4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wire[3].spoolAcceleration" valueReference="91" description="d2beta_3/dt2 (eq. 5 or analytic)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="wire[4].tension" valueReference="92" description="tau_4: least-norm tension within [tension.min, tension.max] (eqs. 26-33)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wire[4].motorTorque" valueReference="93" description="T_4: motor torque (eq. 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wire[4].length" valueReference="94" description="l_4: wire length" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wire[4].lengthRate" valueReference="95" description="dl_4/dt (eq. 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wire[4].spoolAngle" valueReference="96" description="beta_4: spool rotation, 0 at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="wire[4].spoolSpeed" valueReference="97" description="dbeta_4/dt (eq. 4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wire[4].spoolAcceleration" valueReference="98" description="d2beta_4/dt2 (eq. 5 or analytic)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="platform.x" valueReference="99" description="x of P (eq. 9)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="platform.y" valueReference="100" description="y of P (eq. 9)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="platform.phi" valueReference="101" description="platform orientation" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="platform.vx" valueReference="102" description="x velocity of P (eq. 11)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="platform.vy" valueReference="103" description="y velocity of P (eq. 11)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="platform.omega" valueReference="104" description="platform angular velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="tool.x" valueReference="105" description="tool tip x_C2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tool.y" valueReference="106" description="tool tip y_C2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cut.active" valueReference="107" description="the tool tip is in the material and moving along the surface" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="cut.force" valueReference="108" description="F_c = w_c d u_t (eq. 21), d the tip&apos;s depth below the surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cut.thrust" valueReference="109" description="F_t = F_c tan(beta_f - alpha_r) (eq. 17)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cut.power" valueReference="110" description="P_c = F_c v_t (eq. 19)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="cut.speed" valueReference="111" description="v_t: cutting speed along the surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wrench.Fx" valueReference="112" description="x force the wires exert, J^T tau (eq. 24)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wrench.Fy" valueReference="113" description="y force the wires exert" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wrench.Mz" valueReference="114" description="moment the wires exert about P" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tensions.feasible" valueReference="115" description="some tensions within [tension.min, tension.max] balance the wrench" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="tensions.margin" valueReference="116" description="distance of the nearest tension to its bound; negative when violated" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tensions.bindingWire" valueReference="117" description="wire (1-based) nearest to or furthest beyond its bound" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="tensions.violation" valueReference="118" description="largest bound violation when infeasible, else 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tensions.lambda" valueReference="119" description="lambda: weight of the null-space vector (eq. 29), signed so that its entries sum &gt;= 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tensions.lambdaMin" valueReference="120" description="lower end of the feasible interval of lambda (Section 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tensions.lambdaMax" valueReference="121" description="upper end of the feasible interval of lambda" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tensions.peak" valueReference="122" description="largest wire tension so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tensions.peakWire" valueReference="123" description="wire (1-based) of tensions.peak" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="tensions.peakTime" valueReference="124" description="time of tensions.peak" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="wire.requiredBreakingStrength" valueReference="125" description="tensions.peak x wire.safetyFactor" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wire.recommended" valueReference="126" description="smallest catalogue rope (MIL-DTL-83420) meeting the required breaking strength, or &apos;none suffices&apos;" causality="output" variability="discrete" initial="calculated">
      <String/>
    </ScalarVariable>
    <ScalarVariable name="wire.recommendedDiameter" valueReference="127" description="diameter of wire.recommended, 0 if none suffices" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wire.recommendedBreakingStrength" valueReference="128" description="minimum breaking strength of wire.recommended, 0 if none suffices" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="drive.feedback" valueReference="129" description="false: the drives deliver the demanded motor torques exactly; true: the tensions they deliver follow from wire[i].driveTorque (eq. 3 solved for tau) and decide wrench.unbalanced" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="cut.depthDeviation" valueReference="130" description="chip depth deviation from a vibration model: F_c = w_c (d + deviation) u_t, no cut where d + deviation &lt;= 0; positive cuts deeper" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wire[1].driveTorque" valueReference="131" description="T_1 the drive delivers (used with drive.feedback = true)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wire[2].driveTorque" valueReference="132" description="T_2 the drive delivers (used with drive.feedback = true)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wire[3].driveTorque" valueReference="133" description="T_3 the drive delivers (used with drive.feedback = true)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wire[4].driveTorque" valueReference="134" description="T_4 the drive delivers (used with drive.feedback = true)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="cut.wrench.Fx" valueReference="135" description="x force of the cut on the platform, W (eqs. 22-25)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cut.wrench.Fy" valueReference="136" description="y force of the cut on the platform" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cut.wrench.Mz" valueReference="137" description="moment of the cut on the platform about P" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wrench.unbalanced.Fx" valueReference="138" description="x force the platform feels that the plan did not foresee: J^T tau_delivered - (M x&apos;&apos; - g - W) with drive.feedback, else J^T tau - (M x&apos;&apos; - g - W), 0 where the tensions balance the wrench" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wrench.unbalanced.Fy" valueReference="139" description="y force the platform feels that the plan did not foresee" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wrench.unbalanced.Mz" valueReference="140" description="moment about P the platform feels that the plan did not foresee" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wire.axialRigidity" valueReference="141" description="E A of the wires: axial stiffness k_i = E A / L_i; the start value is the installed rope&apos;s (the paper&apos;s 3/8 in 7x19 galvanized, data/wire_ropes.toml)" causality="parameter" variability="tunable">
      <Real unit="N" min="0" start="4468079.7474714825"/>
    </ScalarVariable>
    <ScalarVariable name="tensions.infeasible" valueReference="142" description="where no tensions within [tension.min, tension.max] balance the wrench: 0 tensions within the bounds with the least wrench residual |(dFx, dFy, dMz/rho)| (rho the mean attachment radius; ties to least |tau|), reported in wrench.unbalanced; 1 the wrench balanced with the least squared bound violation. Either way tensions.feasible is false there" causality="parameter" variability="tunable">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="stiffness.xx" valueReference="143" description="platform stiffness K = -dw/dq at the current pose and tensions, winches locked: sum of k_i a_i a_i^T and the tensions&apos; geometric term (symmetric)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="stiffness.xy" valueReference="144" description="platform stiffness K = -dw/dq at the current pose and tensions, winches locked: sum of k_i a_i a_i^T and the tensions&apos; geometric term (symmetric)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="stiffness.xphi" valueReference="145" description="platform stiffness K = -dw/dq at the current pose and tensions, winches locked: sum of k_i a_i a_i^T and the tensions&apos; geometric term (symmetric)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/rad"/>
    </ScalarVariable>
    <ScalarVariable name="stiffness.yy" valueReference="146" description="platform stiffness K = -dw/dq at the current pose and tensions, winches locked: sum of k_i a_i a_i^T and the tensions&apos; geometric term (symmetric)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="stiffness.yphi" valueReference="147" description="platform stiffness K = -dw/dq at the current pose and tensions, winches locked: sum of k_i a_i a_i^T and the tensions&apos; geometric term (symmetric)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/rad"/>
    </ScalarVariable>
    <ScalarVariable name="stiffness.phiphi" valueReference="148" description="platform stiffness K = -dw/dq at the current pose and tensions, winches locked: sum of k_i a_i a_i^T and the tensions&apos; geometric term (symmetric)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].frequency" valueReference="149" description="natural frequency of M q&apos;&apos; + K q = 0, M = diag(m, m, I_z), ascending; 0 for a mode that is not stable" causality="output" variability="continuous" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].frequency" valueReference="150" description="natural frequency of M q&apos;&apos; + K q = 0, M = diag(m, m, I_z), ascending; 0 for a mode that is not stable" causality="output" variability="continuous" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].frequency" valueReference="151" description="natural frequency of M q&apos;&apos; + K q = 0, M = diag(m, m, I_z), ascending; 0 for a mode that is not stable" causality="output" variability="continuous" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="tool.deflection.x" valueReference="152" description="x deflection of the tool tip under the cutting load, from dq = K^-1 w_cut" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="tool.deflection.y" valueReference="153" description="y deflection of the tool tip under the cutting load" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="cut.depthError" valueReference="154" description="tool deflection along the surface&apos;s outward normal: positive when the tool is pushed out of the material (the cut is shallower than planned)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="tensions.objective" valueReference="155" description="which tensions among those within [tension.min, tension.max] that balance the wrench: 0 least 2-norm (the paper&apos;s); 1 max-margin, the largest min_i min(tau_i - tension.min, tension.max - tau_i); 2 min-max, the smallest largest tension; ties to least |tau|. Where infeasible, tensions.infeasible decides" causality="parameter" variability="tunable">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torqueMax" valueReference="156" description="T_max: largest torque of each motor; the upper tension bound of wire i becomes min(tension.max, (T_max - c_m dbeta_i/dt - I_p d2beta_i/dt2)/r_p) (eq. 3), what the motor can give after its own inertia and damping. 0: no motor bound (tension.max alone)" causality="parameter" variability="tunable">
      <Real unit="N.m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wire[1].tensionMax" valueReference="157" description="upper tension bound of wire 1 at this sample: tension.max, or the motor&apos;s (T_max - c_m dbeta_1/dt - I_p d2beta_1/dt2)/r_p where that is lower" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wire[1].motorLimited" valueReference="158" description="the upper bound of wire 1 is the motor&apos;s torque limit (below tension.max), not the rope&apos;s" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="wire[2].tensionMax" valueReference="159" description="upper tension bound of wire 2 at this sample: tension.max, or the motor&apos;s (T_max - c_m dbeta_2/dt - I_p d2beta_2/dt2)/r_p where that is lower" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wire[2].motorLimited" valueReference="160" description="the upper bound of wire 2 is the motor&apos;s torque limit (below tension.max), not the rope&apos;s" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="wire[3].tensionMax" valueReference="161" description="upper tension bound of wire 3 at this sample: tension.max, or the motor&apos;s (T_max - c_m dbeta_3/dt - I_p d2beta_3/dt2)/r_p where that is lower" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wire[3].motorLimited" valueReference="162" description="the upper bound of wire 3 is the motor&apos;s torque limit (below tension.max), not the rope&apos;s" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="wire[4].tensionMax" valueReference="163" description="upper tension bound of wire 4 at this sample: tension.max, or the motor&apos;s (T_max - c_m dbeta_4/dt - I_p d2beta_4/dt2)/r_p where that is lower" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wire[4].motorLimited" valueReference="164" description="the upper bound of wire 4 is the motor&apos;s torque limit (below tension.max), not the rope&apos;s" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="tensions.bindingBound" valueReference="165" description="the bound tensions.margin is measured to, of tensions.bindingWire: 1 tension.min, 2 tension.max, 3 the motor&apos;s torque limit (motor.torqueMax)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="72" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 131"/>
      <Unknown index="73" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 131"/>
      <Unknown index="74" dependencies="59 60 61"/>
      <Unknown index="75" dependencies="59 60 61 62 63 64"/>
      <Unknown index="76" dependencies="59 60 61"/>
      <Unknown index="77" dependencies="59 60 61 62 63 64"/>
      <Unknown index="78" dependencies="59 60 61 62 63 64 65 66 67 68 131"/>
      <Unknown index="79" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 131"/>
      <Unknown index="80" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 131"/>
      <Unknown index="81" dependencies="59 60 61"/>
      <Unknown index="82" dependencies="59 60 61 62 63 64"/>
      <Unknown index="83" dependencies="59 60 61"/>
      <Unknown index="84" dependencies="59 60 61 62 63 64"/>
      <Unknown index="85" dependencies="59 60 61 62 63 64 65 66 67 68 131"/>
      <Unknown index="86" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 131"/>
      <Unknown index="87" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 131"/>
      <Unknown index="88" dependencies="59 60 61"/>
      <Unknown index="89" dependencies="59 60 61 62 63 64"/>
      <Unknown index="90" dependencies="59 60 61"/>
      <Unknown index="91" dependencies="59 60 61 62 63 64"/>
      <Unknown index="92" dependencies="59 60 61 62 63 64 65 66 67 68 131"/>
      <Unknown index="93" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 131"/>
      <Unknown index="94" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 131"/>
      <Unknown index="95" dependencies="59 60 61"/>
      <Unknown index="96" dependencies="59 60 61 62 63 64"/>
      <Unknown index="97" dependencies="59 60 61"/>
      <Unknown index="98" dependencies="59 60 61 62 63 64"/>
      <Unknown index="99" dependencies="59 60 61 62 63 64 65 66 67 68 131"/>
      <Unknown index="100" dependencies="59 60 61"/>
      <Unknown index="101" dependencies="59 60 61"/>
      <Unknown index="102" dependencies="59 60 61"/>
      <Unknown index="103" dependencies="59 60 61 62 63 64"/>
      <Unknown index="104" dependencies="59 60 61 62 63 64"/>
      <Unknown index="105" dependencies="59 60 61 62 63 64"/>
      <Unknown index="106" dependencies="59 60"/>
      <Unknown index="107" dependencies="59 60"/>
      <Unknown index="108" dependencies="59 60 61 62 63 64 65 66 67 68 131"/>
      <Unknown index="109" dependencies="59 60 61 62 63 64 65 66 67 68 131"/>
      <Unknown index="110" dependencies="59 60 61 62 63 64 65 66 67 68 131"/>
      <Unknown index="111" dependencies="59 60 61 62 63 64 65 66 67 68 131"/>
      <Unknown index="112" dependencies="59 60 61 62 63 64 65 66 67 68 131"/>
      <Unknown index="113" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 131"/>
      <Unknown index="114" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 131"/>
      <Unknown index="115" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 131"/>
      <Unknown index="116" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 131"/>
      <Unknown index="117" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 131"/>
      <Unknown index="118" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 131"/>
      <Unknown index="119" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 131"/>
      <Unknown index="120" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 131"/>
      <Unknown index="121" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 131"/>
      <Unknown index="122" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 131"/>
      <Unknown index="123" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 131"/>
      <Unknown index="124" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 131"/>
      <Unknown index="125" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 131"/>
      <Unknown index="126" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 131"/>
      <Unknown index="127" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 131"/>
      <Unknown index="128" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 131"/>
      <Unknown index="129" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 131"/>
      <Unknown index="136" dependencies="59 60 61 62 63 64 65 66 67 68 131"/>
      <Unknown index="137" dependencies="59 60 61 62 63 64 65 66 67 68 131"/>
      <Unknown index="138" dependencies="59 60 61 62 63 64 65 66 67 68 131"/>
      <Unknown index="139" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 131 132 133 134 135"/>
      <Unknown index="140" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 131 132 133 134 135"/>
      <Unknown index="141" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 131 132 133 134 135"/>
      <Unknown index="144" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 131"/>
      <Unknown index="145" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 131"/>
      <Unknown index="146" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 131"/>
      <Unknown index="147" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 131"/>
      <Unknown index="148" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 131"/>
      <Unknown index="149" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 131"/>
      <Unknown index="150" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 131"/>
      <Unknown index="151" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 131"/>
      <Unknown index="152" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 131"/>
      <Unknown index="153" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 131"/>
      <Unknown index="154" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 131"/>
      <Unknown index="155" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 131"/>
      <Unknown index="158" dependencies="59 60 61 62 63 64 65 66 67 68 131"/>
      <Unknown index="159" dependencies="59 60 61 62 63 64 65 66 67 68 131"/>
      <Unknown index="160" dependencies="59 60 61 62 63 64 65 66 67 68 131"/>
      <Unknown index="161" dependencies="59 60 61 62 63 64 65 66 67 68 131"/>
      <Unknown index="162" dependencies="59 60 61 62 63 64 65 66 67 68 131"/>
      <Unknown index="163" dependencies="59 60 61 62 63 64 65 66 67 68 131"/>
      <Unknown index="164" dependencies="59 60 61 62 63 64 65 66 67 68 131"/>
      <Unknown index="165" dependencies="59 60 61 62 63 64 65 66 67 68 131"/>
      <Unknown index="166" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 131"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
