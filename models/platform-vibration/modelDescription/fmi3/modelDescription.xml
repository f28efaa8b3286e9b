<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="PlatformVibration" instantiationToken="{683979fe-6843-d86d-2efd-0b6de5d8488e}" description="Small vibration of CableCut&apos;s platform about its planned path: M dq&apos;&apos; + C dq&apos; + K dq = w with K and w held over each step and integrated exactly (modal closed form, modal damping); the tool tip&apos;s deviation along the surface normal for CableCut&apos;s cut.depthDeviation" author="cablecut" version="0.1.0" generationTool="cablecut fmu packager 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="PlatformVibration" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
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
    <Category name="logEvents" description="initialization, K positive definite again"/>
    <Category name="logStatusWarning" description="fmi3Warning: K not positive definite (the deviation grows)"/>
    <Category name="logStatusDiscard" description="fmi3Discard: a step that cannot be completed (no modes of K, the deviation overflowed)"/>
    <Category name="logStatusError" description="fmi3Error: illegal calls, bad arguments, invalid parameters"/>
    <Category name="logStatusFatal" description="fmi3Fatal: internal failure; the instance is unusable"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="platform.mass" valueReference="1" description="m: platform mass; M = diag(m, m, I_z) about P, as in CableCut (eq. 2)" causality="parameter" variability="fixed" unit="kg" min="0" start="2"/>
    <Float64 name="platform.inertia" valueReference="2" description="I_z: platform moment of inertia about P" causality="parameter" variability="fixed" unit="kg.m2" min="0" start="0.0144"/>
    <Float64 name="platform.dampingRatio" valueReference="3" description="zeta: modal damping ratio of every mode, C = M Phi diag(2 zeta omega_k) Phi^T M for the mass-normalised modes Phi of the K held over the step" causality="parameter" variability="tunable" min="0" start="0.03"/>
    <Float64 name="workpiece.W1.x" valueReference="4" description="x of W1, start of the surface (CableCut&apos;s; the outward normal is perp(W2 - W1) / |W2 - W1|)" causality="parameter" variability="fixed" unit="m" start="-0.25"/>
    <Float64 name="workpiece.W1.y" valueReference="5" description="y of W1" causality="parameter" variability="fixed" unit="m" start="-0.4"/>
    <Float64 name="workpiece.W2.x" valueReference="6" description="x of W2, end of the surface" causality="parameter" variability="fixed" unit="m" start="0.5"/>
    <Float64 name="workpiece.W2.y" valueReference="7" description="y of W2" causality="parameter" variability="fixed" unit="m" start="-0.3"/>
    <Float64 name="stiffness.xx" valueReference="8" description="platform stiffness K = -dw/dq (CableCut&apos;s output of the same name), held over the step" causality="input" variability="continuous" unit="N/m" start="9461980.012951378"/>
    <Float64 name="stiffness.xy" valueReference="9" description="platform stiffness K = -dw/dq (CableCut&apos;s output of the same name), held over the step" causality="input" variability="continuous" unit="N/m" start="1799797.4380116495"/>
    <Float64 name="stiffness.xphi" valueReference="10" description="platform stiffness K = -dw/dq (CableCut&apos;s output of the same name), held over the step" causality="input" variability="continuous" unit="N/rad" start="201760.53594410376"/>
    <Float64 name="stiffness.yy" valueReference="11" description="platform stiffness K = -dw/dq (CableCut&apos;s output of the same name), held over the step" causality="input" variability="continuous" unit="N/m" start="7738451.501056472"/>
    <Float64 name="stiffness.yphi" valueReference="12" description="platform stiffness K = -dw/dq (CableCut&apos;s output of the same name), held over the step" causality="input" variability="continuous" unit="N/rad" start="-211475.6056216511"/>
    <Float64 name="stiffness.phiphi" valueReference="13" description="platform stiffness K = -dw/dq (CableCut&apos;s output of the same name), held over the step" causality="input" variability="continuous" unit="N.m/rad" start="17125.193077241198"/>
    <Float64 name="excitation.Fx" valueReference="14" description="w: x force on the platform (connect CableCut&apos;s wrench.unbalanced.Fx)" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="excitation.Fy" valueReference="15" description="w: y force on the platform (wrench.unbalanced.Fy)" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="excitation.Mz" valueReference="16" description="w: moment on the platform about P (wrench.unbalanced.Mz)" causality="input" variability="continuous" unit="N.m" start="0"/>
    <Float64 name="platform.x" valueReference="17" description="x of P on the planned path (CableCut&apos;s platform.x)" causality="input" variability="continuous" unit="m" start="-0.42915583361551607"/>
    <Float64 name="platform.y" valueReference="18" description="y of P (CableCut&apos;s platform.y)" causality="input" variability="continuous" unit="m" start="-0.21073780897044464"/>
    <Float64 name="tool.x" valueReference="19" description="tool tip x_C2 (CableCut&apos;s tool.x); r = tool - platform" causality="input" variability="continuous" unit="m" start="-0.44811341641643593"/>
    <Float64 name="tool.y" valueReference="20" description="tool tip y_C2 (CableCut&apos;s tool.y)" causality="input" variability="continuous" unit="m" start="-0.42742397191888626"/>
    <Float64 name="deviation.x" valueReference="21" description="dx: x deviation of P from the planned path (state)" causality="output" variability="continuous" initial="calculated" unit="m" displayUnit="mm"/>
    <Float64 name="deviation.y" valueReference="22" description="dy: y deviation of P (state)" causality="output" variability="continuous" initial="calculated" unit="m" displayUnit="mm"/>
    <Float64 name="deviation.phi" valueReference="23" description="dphi: orientation deviation (state)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="deviation.vx" valueReference="24" description="d(dx)/dt (state)" causality="output" variability="continuous" initial="calculated" unit="m/s" displayUnit="mm/s"/>
    <Float64 name="deviation.vy" valueReference="25" description="d(dy)/dt (state)" causality="output" variability="continuous" initial="calculated" unit="m/s" displayUnit="mm/s"/>
    <Float64 name="deviation.omega" valueReference="26" description="d(dphi)/dt (state)" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="deviation.tip.x" valueReference="27" description="x deviation of the tool tip, dx - dphi r_y, r = tool - platform (first order)" causality="output" variability="continuous" initial="calculated" unit="m" displayUnit="mm"/>
    <Float64 name="deviation.tip.y" valueReference="28" description="y deviation of the tool tip, dy + dphi r_x" causality="output" variability="continuous" initial="calculated" unit="m" displayUnit="mm"/>
    <Float64 name="deviation.normal" valueReference="29" description="tool tip deviation along the workpiece&apos;s outward normal: positive when the tool is pushed out of the material (the sign of CableCut&apos;s cut.depthError)" causality="output" variability="continuous" initial="calculated" unit="m" displayUnit="mm"/>
    <Float64 name="deviation.depth" valueReference="30" description="-deviation.normal: the chip depth deviation, positive cuts deeper; connect to CableCut&apos;s cut.depthDeviation" causality="output" variability="continuous" initial="calculated" unit="m" displayUnit="mm"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="21" dependencies=""/>
    <Output valueReference="22" dependencies=""/>
    <Output valueReference="23" dependencies=""/>
    <Output valueReference="24" dependencies=""/>
    <Output valueReference="25" dependencies=""/>
    <Output valueReference="26" dependencies=""/>
    <Output valueReference="27" dependencies="17 18 19 20"/>
    <Output valueReference="28" dependencies="17 18 19 20"/>
    <Output valueReference="29" dependencies="17 18 19 20"/>
    <Output valueReference="30" dependencies="17 18 19 20"/>
    <InitialUnknown valueReference="21"/>
    <InitialUnknown valueReference="22"/>
    <InitialUnknown valueReference="23"/>
    <InitialUnknown valueReference="24"/>
    <InitialUnknown valueReference="25"/>
    <InitialUnknown valueReference="26"/>
    <InitialUnknown valueReference="27"/>
    <InitialUnknown valueReference="28"/>
    <InitialUnknown valueReference="29"/>
    <InitialUnknown valueReference="30"/>
  </ModelStructure>
</fmiModelDescription>
