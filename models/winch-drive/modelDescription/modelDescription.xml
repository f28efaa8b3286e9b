<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="WinchDrive" guid="{8be53476-c5c4-d4aa-282d-511812414850}" description="Four winch drives of a cable-driven parallel manipulator: per wire a PM servo motor behind a gear, a digital PI current loop tuned from its bandwidth, bus-voltage and current limits with anti-windup; delivered spool torque, current, voltage, electrical power and energy" author="cablecut" version="0.1.0" generationTool="cablecut fmu packager 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="WinchDrive" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Category name="logStatusWarning" description="fmi2Warning: not used"/>
    <Category name="logStatusDiscard" description="fmi2Discard: a step that cannot be completed (too long, or a value overflowed)"/>
    <Category name="logStatusError" description="fmi2Error: illegal calls, bad arguments, invalid parameters"/>
    <Category name="logStatusFatal" description="fmi2Fatal: internal failure; the instance is unusable"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="motor.torqueConstant" valueReference="0" description="k_t: motor torque per ampere, also the back-EMF constant k_e in V.s/rad (DC-equivalent, power-invariant q axis; = datasheet k_t,rms / sqrt 3)" causality="parameter" variability="fixed">
      <Real unit="N.m/A" min="0" start="1.1"/>
    </ScalarVariable>
    <ScalarVariable name="motor.resistance" valueReference="1" description="R: winding resistance per phase (half the datasheet&apos;s line-to-line value)" causality="parameter" variability="fixed">
      <Real unit="Ohm" min="0" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="motor.inductance" valueReference="2" description="L: winding inductance per phase, L_d = L_q (half the line-to-line value)" causality="parameter" variability="fixed">
      <Real unit="H" displayUnit="mH" min="0" start="0.004"/>
    </ScalarVariable>
    <ScalarVariable name="gear.ratio" valueReference="3" description="N: motor turns per spool turn; ideal gear: the spool sees N k_t i, the motor N times the spool speed" causality="parameter" variability="fixed">
      <Real min="0" start="50"/>
    </ScalarVariable>
    <ScalarVariable name="drive.busVoltage" valueReference="4" description="V_dc: inverter DC-link voltage; the terminal voltage is limited to |v| &lt;= V_dc/sqrt 2 (space-vector PWM, power-invariant frame)" causality="parameter" variability="fixed">
      <Real unit="V" min="0" start="600"/>
    </ScalarVariable>
    <ScalarVariable name="drive.currentLimit" valueReference="5" description="I_max: the current reference is clamped to +-I_max (the motor&apos;s peak current)" causality="parameter" variability="fixed">
      <Real unit="A" min="0" start="33"/>
    </ScalarVariable>
    <ScalarVariable name="drive.bandwidth" valueReference="6" description="f_bw: current loop bandwidth; the sampled closed loop is first order with pole exp(-2 pi f_bw T_s)" causality="parameter" variability="fixed">
      <Real unit="Hz" min="0" start="1000"/>
    </ScalarVariable>
    <ScalarVariable name="drive.controlPeriod" valueReference="7" description="T_s: sampling period of the current loop; the voltage is held over each period" causality="parameter" variability="fixed">
      <Real unit="s" displayUnit="us" min="0" start="0.0000625"/>
    </ScalarVariable>
    <ScalarVariable name="drive.backEmfFeedforward" valueReference="8" description="add k_e N omega to the PI&apos;s voltage command" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="drive.antiWindup" valueReference="9" description="conditional integration: the integrator holds while the voltage is limited and its error points further into the limit" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="drive.startSettled" valueReference="10" description="start in steady state: at initialization each drive already carries the current and voltage that hold the demand and speed its inputs have then (the winch holds the load when the run starts); false: de-energized drives, i = 0" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="drive[1].torqueDemand" valueReference="11" description="torque wanted at spool 1 (CableCut&apos;s wire[1].motorTorque)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[1].speed" valueReference="12" description="spool 1 speed (CableCut&apos;s wire[1].spoolSpeed); the motor turns gear.ratio times faster" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[2].torqueDemand" valueReference="13" description="torque wanted at spool 2 (CableCut&apos;s wire[2].motorTorque)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[2].speed" valueReference="14" description="spool 2 speed (CableCut&apos;s wire[2].spoolSpeed); the motor turns gear.ratio times faster" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[3].torqueDemand" valueReference="15" description="torque wanted at spool 3 (CableCut&apos;s wire[3].motorTorque)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[3].speed" valueReference="16" description="spool 3 speed (CableCut&apos;s wire[3].spoolSpeed); the motor turns gear.ratio times faster" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[4].torqueDemand" valueReference="17" description="torque wanted at spool 4 (CableCut&apos;s wire[4].motorTorque)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[4].speed" valueReference="18" description="spool 4 speed (CableCut&apos;s wire[4].spoolSpeed); the motor turns gear.ratio times faster" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[1].torque" valueReference="19" description="N k_t i: torque delivered at spool 1 (to CableCut&apos;s wire[1].driveTorque)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="drive[1].current" valueReference="20" description="i: motor current" causality="output" variability="continuous" initial="calculated">
      <Real unit="A"/>
    </ScalarVariable>
    <ScalarVariable name="drive[1].voltage" valueReference="21" description="v: terminal voltage applied over the last control period before this communication point" causality="output" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <ScalarVariable name="drive[1].power" valueReference="22" description="v i: electrical power into the motor at this communication point" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="drive[1].energy" valueReference="23" description="integral of v i dt since the start: electrical energy into the motor" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="drive[1].saturated" valueReference="24" description="during the last communication step, some of the voltage applied came from a sample whose current reference or voltage was limited" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="drive[1].currentReference" valueReference="25" description="i*: current reference of the last control sample, T*/(N k_t) clamped to +-drive.currentLimit" causality="output" variability="continuous" initial="calculated">
      <Real unit="A"/>
    </ScalarVariable>
    <ScalarVariable name="drive[1].copperLoss" valueReference="26" description="integral of R i^2 dt since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="drive[1].mechanicalEnergy" valueReference="27" description="integral of T omega dt since the start: energy delivered at the spool" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="drive[2].torque" valueReference="28" description="N k_t i: torque delivered at spool 2 (to CableCut&apos;s wire[2].driveTorque)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="drive[2].current" valueReference="29" description="i: motor current" causality="output" variability="continuous" initial="calculated">
      <Real unit="A"/>
    </ScalarVariable>
    <ScalarVariable name="drive[2].voltage" valueReference="30" description="v: terminal voltage applied over the last control period before this communication point" causality="output" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <ScalarVariable name="drive[2].power" valueReference="31" description="v i: electrical power into the motor at this communication point" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="drive[2].energy" valueReference="32" description="integral of v i dt since the start: electrical energy into the motor" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="drive[2].saturated" valueReference="33" description="during the last communication step, some of the voltage applied came from a sample whose current reference or voltage was limited" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="drive[2].currentReference" valueReference="34" description="i*: current reference of the last control sample, T*/(N k_t) clamped to +-drive.currentLimit" causality="output" variability="continuous" initial="calculated">
      <Real unit="A"/>
    </ScalarVariable>
    <ScalarVariable name="drive[2].copperLoss" valueReference="35" description="integral of R i^2 dt since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="drive[2].mechanicalEnergy" valueReference="36" description="integral of T omega dt since the start: energy delivered at the spool" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="drive[3].torque" valueReference="37" description="N k_t i: torque delivered at spool 3 (to CableCut&apos;s wire[3].driveTorque)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="drive[3].current" valueReference="38" description="i: motor current" causality="output" variability="continuous" initial="calculated">
      <Real unit="A"/>
    </ScalarVariable>
    <ScalarVariable name="drive[3].voltage" valueReference="39" description="v: terminal voltage applied over the last control period before this communication point" causality="output" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <ScalarVariable name="drive[3].power" valueReference="40" description="v i: electrical power into the motor at this communication point" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="drive[3].energy" valueReference="41" description="integral of v i dt since the start: electrical energy into the motor" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="drive[3].saturated" valueReference="42" description="during the last communication step, some of the voltage applied came from a sample whose current reference or voltage was limited" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="drive[3].currentReference" valueReference="43" description="i*: current reference of the last control sample, T*/(N k_t) clamped to +-drive.currentLimit" causality="output" variability="continuous" initial="calculated">
      <Real unit="A"/>
    </ScalarVariable>
    <ScalarVariable name="drive[3].copperLoss" valueReference="44" description="integral of R i^2 dt since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="drive[3].mechanicalEnergy" valueReference="45" description="integral of T omega dt since the start: energy delivered at the spool" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="drive[4].torque" valueReference="46" description="N k_t i: torque delivered at spool 4 (to CableCut&apos;s wire[4].driveTorque)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="drive[4].current" valueReference="47" description="i: motor current" causality="output" variability="continuous" initial="calculated">
      <Real unit="A"/>
    </ScalarVariable>
    <ScalarVariable name="drive[4].voltage" valueReference="48" description="v: terminal voltage applied over the last control period before this communication point" causality="output" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <ScalarVariable name="drive[4].power" valueReference="49" description="v i: electrical power into the motor at this communication point" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="drive[4].energy" valueReference="50" description="integral of v i dt since the start: electrical energy into the motor" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="drive[4].saturated" valueReference="51" description="during the last communication step, some of the voltage applied came from a sample whose current reference or voltage was limited" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="drive[4].currentReference" valueReference="52" description="i*: current reference of the last control sample, T*/(N k_t) clamped to +-drive.currentLimit" causality="output" variability="continuous" initial="calculated">
      <Real unit="A"/>
    </ScalarVariable>
    <ScalarVariable name="drive[4].copperLoss" valueReference="53" description="integral of R i^2 dt since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="drive[4].mechanicalEnergy" valueReference="54" description="integral of T omega dt since the start: energy delivered at the spool" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="20"/>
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
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
