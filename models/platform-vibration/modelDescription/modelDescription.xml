<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="PlatformVibration" guid="{1903cd66-d63e-689d-8bdc-5359d4446deb}" description="Small vibration of CableCut&apos;s platform about its planned path: M dq&apos;&apos; + C dq&apos; + K dq = w with K and w held over each step and integrated exactly (modal closed form, modal damping); the tool tip&apos;s deviation along the surface normal for CableCut&apos;s cut.depthDeviation" author="cablecut" version="0.1.0" generationTool="cablecut fmu packager 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="PlatformVibration" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Category name="logStatusWarning" description="fmi2Warning: K not positive definite (the deviation grows)"/>
    <Category name="logStatusDiscard" description="fmi2Discard: a step that cannot be completed (no modes of K, the deviation overflowed)"/>
    <Category name="logStatusError" description="fmi2Error: illegal calls, bad arguments, invalid parameters"/>
    <Category name="logStatusFatal" description="fmi2Fatal: internal failure; the instance is unusable"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="platform.mass" valueReference="0" description="m: platform mass; M = diag(m, m, I_z) about P, as in CableCut (eq. 2)" causality="parameter" variability="fixed">
      <Real unit="kg" min="0" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="platform.inertia" valueReference="1" description="I_z: platform moment of inertia about P" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" start="0.0144"/>
    </ScalarVariable>
    <ScalarVariable name="platform.dampingRatio" valueReference="2" description="zeta: modal damping ratio of every mode, C = M Phi diag(2 zeta omega_k) Phi^T M for the mass-normalised modes Phi of the K held over the step" causality="parameter" variability="tunable">
      <Real min="0" start="0.03"/>
    </ScalarVariable>
    <ScalarVariable name="workpiece.W1.x" valueReference="3" description="x of W1, start of the surface (CableCut&apos;s; the outward normal is perp(W2 - W1) / |W2 - W1|)" causality="parameter" variability="fixed">
      <Real unit="m" start="-0.25"/>
    </ScalarVariable>
    <ScalarVariable name="workpiece.W1.y" valueReference="4" description="y of W1" causality="parameter" variability="fixed">
      <Real unit="m" start="-0.4"/>
    </ScalarVariable>
    <ScalarVariable name="workpiece.W2.x" valueReference="5" description="x of W2, end of the surface" causality="parameter" variability="fixed">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="workpiece.W2.y" valueReference="6" description="y of W2" causality="parameter" variability="fixed">
      <Real unit="m" start="-0.3"/>
    </ScalarVariable>
    <ScalarVariable name="stiffness.xx" valueReference="7" description="platform stiffness K = -dw/dq (CableCut&apos;s output of the same name), held over the step" causality="input" variability="continuous">
      <Real unit="N/m" start="9461980.012951378"/>
    </ScalarVariable>
    <ScalarVariable name="stiffness.xy" valueReference="8" description="platform stiffness K = -dw/dq (CableCut&apos;s output of the same name), held over the step" causality="input" variability="continuous">
      <Real unit="N/m" start="1799797.4380116495"/>
    </ScalarVariable>
    <ScalarVariable name="stiffness.xphi" valueReference="9" description="platform stiffness K = -dw/dq (CableCut&apos;s output of the same name), held over the step" causality="input" variability="continuous">
      <Real unit="N/rad" start="201760.53594410376"/>
    </ScalarVariable>
    <ScalarVariable name="stiffness.yy" valueReference="10" description="platform stiffness K = -dw/dq (CableCut&apos;s output of the same name), held over the step" causality="input" variability="continuous">
      <Real unit="N/m" start="7738451.501056472"/>
    </ScalarVariable>
    <ScalarVariable name="stiffness.yphi" valueReference="11" description="platform stiffness K = -dw/dq (CableCut&apos;s output of the same name), held over the step" causality="input" variability="continuous">
      <Real unit="N/rad" start="-211475.6056216511"/>
    </ScalarVariable>
    <ScalarVariable name="stiffness.phiphi" valueReference="12" description="platform stiffness K = -dw/dq (CableCut&apos;s output of the same name), held over the step" causality="input" variability="continuous">
      <Real unit="N.m/rad" start="17125.193077241198"/>
    </ScalarVariable>
    <ScalarVariable name="excitation.Fx" valueReference="13" description="w: x force on the platform (connect CableCut&apos;s wrench.unbalanced.Fx)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="excitation.Fy" valueReference="14" description="w: y force on the platform (wrench.unbalanced.Fy)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="excitation.Mz" valueReference="15" description="w: moment on the platform about P (wrench.unbalanced.Mz)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="platform.x" valueReference="16" description="x of P on the planned path (CableCut&apos;s platform.x)" causality="input" variability="continuous">
      <Real unit="m" start="-0.42915583361551607"/>
    </ScalarVariable>
    <ScalarVariable name="platform.y" valueReference="17" description="y of P (CableCut&apos;s platform.y)" causality="input" variability="continuous">
      <Real unit="m" start="-0.21073780897044464"/>
    </ScalarVariable>
    <ScalarVariable name="tool.x" valueReference="18" description="tool tip x_C2 (CableCut&apos;s tool.x); r = tool - platform" causality="input" variability="continuous">
      <Real unit="m" start="-0.44811341641643593"/>
    </ScalarVariable>
    <ScalarVariable name="tool.y" valueReference="19" description="tool tip y_C2 (CableCut&apos;s tool.y)" causality="input" variability="continuous">
      <Real unit="m" start="-0.42742397191888626"/>
    </ScalarVariable>
    <ScalarVariable name="deviation.x" valueReference="20" description="dx: x deviation of P from the planned path (state)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="deviation.y" valueReference="21" description="dy: y deviation of P (state)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="deviation.phi" valueReference="22" description="dphi: orientation deviation (state)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="deviation.vx" valueReference="23" description="d(dx)/dt (state)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="deviation.vy" valueReference="24" description="d(dy)/dt (state)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="deviation.omega" valueReference="25" description="d(dphi)/dt (state)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="deviation.tip.x" valueReference="26" description="x deviation of the tool tip, dx - dphi r_y, r = tool - platform (first order)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="deviation.tip.y" valueReference="27" description="y deviation of the tool tip, dy + dphi r_x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="deviation.normal" valueReference="28" description="tool tip deviation along the workpiece&apos;s outward normal: positive when the tool is pushed out of the material (the sign of CableCut&apos;s cut.depthError)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="deviation.depth" valueReference="29" description="-deviation.normal: the chip depth deviation, positive cuts deeper; connect to CableCut&apos;s cut.depthDeviation" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies="17 18 19 20"/>
      <Unknown index="28" dependencies="17 18 19 20"/>
      <Unknown index="29" dependencies="17 18 19 20"/>
      <Unknown index="30" dependencies="17 18 19 20"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
