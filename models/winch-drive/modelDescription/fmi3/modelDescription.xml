<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="WinchDrive" instantiationToken="{f52fd5ca-20b5-b9de-fb89-7513f749f181}" description="Four winch drives of a cable-driven parallel manipulator: per wire a PM servo motor behind a gear, a digital PI current loop tuned from its bandwidth, bus-voltage and current limits with anti-windup; delivered spool torque, current, voltage, electrical power and energy" author="cablecut" version="0.1.0" generationTool="cablecut fmu packager 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="WinchDrive" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="us" factor="1000000"/>
    </Unit>
    <Unit name="A">
      <BaseUnit A="1"/>
    </Unit>
    <Unit name="V">
      <BaseUnit kg="1" m="2" s="-3" A="-1"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
      <DisplayUnit name="kW" factor="0.001"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="kJ" factor="0.001"/>
    </Unit>
    <Unit name="Ohm">
      <BaseUnit kg="1" m="2" s="-3" A="-2"/>
    </Unit>
    <Unit name="H">
      <BaseUnit kg="1" m="2" s="-2" A="-2"/>
      <DisplayUnit name="mH" factor="1000"/>
    </Unit>
    <Unit name="N.m/A">
      <BaseUnit kg="1" m="2" s="-2" A="-1"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="initialization"/>
    <Category name="logStatusWarning" description="fmi3Warning: not used"/>
    <Category name="logStatusDiscard" description="fmi3Discard: a step that cannot be completed (too long, or a value overflowed)"/>
    <Category name="logStatusError" description="fmi3Error: illegal calls, bad arguments, invalid parameters"/>
    <Category name="logStatusFatal" description="fmi3Fatal: internal failure; the instance is unusable"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="motor.torqueConstant" valueReference="1" description="k_t: motor torque per ampere, also the back-EMF constant k_e in V.s/rad (DC-equivalent, power-invariant q axis; = datasheet k_t,rms / sqrt 3)" causality="parameter" variability="fixed" unit="N.m/A" min="0" start="1.1"/>
    <Float64 name="motor.resistance" valueReference="2" description="R: winding resistance per phase (half the datasheet&apos;s line-to-line value)" causality="parameter" variability="fixed" unit="Ohm" min="0" start="0.4"/>
    <Float64 name="motor.inductance" valueReference="3" description="L: winding inductance per phase, L_d = L_q (half the line-to-line value)" causality="parameter" variability="fixed" unit="H" displayUnit="mH" min="0" start="0.004"/>
    <Float64 name="gear.ratio" valueReference="4" description="N: motor turns per spool turn; ideal gear: the spool sees N k_t i, the motor N times the spool speed" causality="parameter" variability="fixed" min="0" start="50"/>
    <Float64 name="drive.busVoltage" valueReference="5" description="V_dc: inverter DC-link voltage; the terminal voltage is limited to |v| &lt;= V_dc/sqrt 2 (space-vector PWM, power-invariant frame)" causality="parameter" variability="fixed" unit="V" min="0" start="600"/>
    <Float64 name="drive.currentLimit" valueReference="6" description="I_max: the current reference is clamped to +-I_max (the motor&apos;s peak current)" causality="parameter" variability="fixed" unit="A" min="0" start="33"/>
    <Float64 name="drive.bandwidth" valueReference="7" description="f_bw: current loop bandwidth; the sampled closed loop is first order with pole exp(-2 pi f_bw T_s)" causality="parameter" variability="fixed" unit="Hz" min="0" start="1000"/>
    <Float64 name="drive.controlPeriod" valueReference="8" description="T_s: sampling period of the current loop; the voltage is held over each period" causality="parameter" variability="fixed" unit="s" displayUnit="us" min="0" start="0.0000625"/>
    <Boolean name="drive.backEmfFeedforward" valueReference="9" description="add k_e N omega to the PI&apos;s voltage command" causality="parameter" variability="fixed" start="true"/>
    <Boolean name="drive.antiWindup" valueReference="10" description="conditional integration: the integrator holds while the voltage is limited and its error points further into the limit" causality="parameter" variability="fixed" start="true"/>
    <Boolean name="drive.startSettled" valueReference="11" description="start in steady state: at initialization each drive already carries the current and voltage that hold the demand and speed its inputs have then (the winch holds the load when the run starts); false: de-energized drives, i = 0" causality="parameter" variability="fixed" start="true"/>
    <Float64 name="drive.torqueDemand" valueReference="12" description="torque wanted at spool i (CableCut&apos;s wire[i].motorTorque)" causality="input" variability="continuous" unit="N.m" start="0 0 0 0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="drive.speed" valueReference="13" description="spool i speed (CableCut&apos;s wire[i].spoolSpeed); the motor turns gear.ratio times faster" causality="input" variability="continuous" unit="rad/s" displayUnit="rpm" start="0 0 0 0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="drive.torque" valueReference="14" description="N k_t i: torque delivered at spool i (to CableCut&apos;s wire[i].driveTorque)" causality="output" variability="continuous" initial="calculated" unit="N.m">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="drive.current" valueReference="15" description="i: motor current" causality="output" variability="continuous" initial="calculated" unit="A">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="drive.voltage" valueReference="16" description="v: terminal voltage applied over the last control period before this communication point" causality="output" variability="continuous" initial="calculated" unit="V">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="drive.power" valueReference="17" description="v i: electrical power into the motor at this communication point" causality="output" variability="continuous" initial="calculated" unit="W">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="drive.energy" valueReference="18" description="integral of v i dt since the start: electrical energy into the motor" causality="output" variability="continuous" initial="calculated" unit="J">
      <Dimension start="4"/>
    </Float64>
    <Boolean name="drive.saturated" valueReference="19" description="during the last communication step, some of the voltage applied came from a sample whose current reference or voltage was limited" causality="output" variability="discrete" initial="calculated">
      <Dimension start="4"/>
    </Boolean>
    <Float64 name="drive.currentReference" valueReference="20" description="i*: current reference of the last control sample, T*/(N k_t) clamped to +-drive.currentLimit" causality="output" variability="continuous" initial="calculated" unit="A">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="drive.copperLoss" valueReference="21" description="integral of R i^2 dt since the start" causality="output" variability="continuous" initial="calculated" unit="J">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="drive.mechanicalEnergy" valueReference="22" description="integral of T omega dt since the start: energy delivered at the spool" causality="output" variability="continuous" initial="calculated" unit="J">
      <Dimension start="4"/>
    </Float64>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="14" dependencies=""/>
    <Output valueReference="15" dependencies=""/>
    <Output valueReference="16" dependencies=""/>
    <Output valueReference="17" dependencies=""/>
    <Output valueReference="18" dependencies=""/>
    <Output valueReference="19" dependencies=""/>
    <Output valueReference="20" dependencies=""/>
    <Output valueReference="21" dependencies=""/>
    <Output valueReference="22" dependencies=""/>
    <InitialUnknown valueReference="14"/>
    <InitialUnknown valueReference="15"/>
    <InitialUnknown valueReference="16"/>
    <InitialUnknown valueReference="17"/>
    <InitialUnknown valueReference="18"/>
    <InitialUnknown valueReference="19"/>
    <InitialUnknown valueReference="20"/>
    <InitialUnknown valueReference="21"/>
    <InitialUnknown valueReference="22"/>
  </ModelStructure>
</fmiModelDescription>
