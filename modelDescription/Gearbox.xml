<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="Gearbox"
  description="Six-speed Lepelletier automatic gearbox (PGS1 with fixed sun, Ravigneaux set, clutches C1 C2 C3, brakes B1 B2) with electro-hydraulic shift elements and built-in pressure control"
  author="powertrain-fmu developers"
  version="0.1.0"
  generationTool="powertrain-fmu"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">

  <CoSimulation modelIdentifier="Gearbox" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>

  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="A">
      <BaseUnit A="1"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="kJ" factor="0.001"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="N.m/s">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="bar" factor="1e-05"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000.0"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
    </Unit>
    <Unit name="m3">
      <BaseUnit m="3"/>
      <DisplayUnit name="cm3" factor="1000000.0"/>
    </Unit>
    <Unit name="m3/(s.Pa)">
      <BaseUnit kg="-1" m="4" s="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit rad="1" s="-1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit rad="1" s="-2"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>

  <LogCategories>
    <Category name="logEvents" description="Discrete events: clutch lock-up and break-away, shifts and their phases, tie-ups"/>
    <Category name="logStatusWarning" description="Messages with status fmi2Warning"/>
    <Category name="logStatusError" description="Messages with status fmi2Error"/>
    <Category name="logStatusFatal" description="Messages with status fmi2Fatal"/>
    <Category name="logCalls" description="Every call of the FMI interface"/>
  </LogCategories>

  <DefaultExperiment startTime="0.0" stopTime="10.0" tolerance="1e-6" stepSize="0.001"/>

  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="inputSpeed" valueReference="1" description="Speed of the shaft driving the gearbox input (engine side)" causality="input" variability="continuous">
      <Real unit="rad/s" min="-2000.0" max="2000.0" displayUnit="rpm" start="0.0"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="outputSpeed" valueReference="2" description="Speed of the shaft the gearbox output drives (towards the differential)" causality="input" variability="continuous">
      <Real unit="rad/s" min="-3000.0" max="3000.0" displayUnit="rpm" start="0.0"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="gearDemand" valueReference="3" description="Demanded gear: -1 reverse, 0 neutral, 1 to 6" causality="input" variability="discrete">
      <Integer min="-1" max="6" start="1"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="transmissionLock" valueReference="4" description="Close C1, C2 and C3 together: holds the input shaft (ICE start by the MG)" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="neutral" valueReference="5" description="Open all shift elements regardless of gearDemand" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="C1.solenoidCurrentCommand" valueReference="6" description="Solenoid current command of C1, used when externalValveControl is true" causality="input" variability="continuous">
      <Real unit="A" min="0.0" max="2.0" start="0.0"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="C2.solenoidCurrentCommand" valueReference="7" description="Solenoid current command of C2, used when externalValveControl is true" causality="input" variability="continuous">
      <Real unit="A" min="0.0" max="2.0" start="0.0"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="C3.solenoidCurrentCommand" valueReference="8" description="Solenoid current command of C3, used when externalValveControl is true" causality="input" variability="continuous">
      <Real unit="A" min="0.0" max="2.0" start="0.0"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="B1.solenoidCurrentCommand" valueReference="9" description="Solenoid current command of B1, used when externalValveControl is true" causality="input" variability="continuous">
      <Real unit="A" min="0.0" max="2.0" start="0.0"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="B2.solenoidCurrentCommand" valueReference="10" description="Solenoid current command of B2, used when externalValveControl is true" causality="input" variability="continuous">
      <Real unit="A" min="0.0" max="2.0" start="0.0"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="pgs1.sunTeeth" valueReference="11" description="Teeth of the PGS1 sun (fixed to the housing); the report's 46 is inconsistent with its ratios, see documentation" causality="parameter" variability="fixed" initial="exact">
      <Integer min="5" max="500" start="29"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="pgs1.ringTeeth" valueReference="12" description="Teeth of the PGS1 ring (driven by the input shaft)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="10" max="1000" start="61"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="ravigneaux.smallSunTeeth" valueReference="13" description="Teeth of the Ravigneaux small sun (double-pinion path)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="5" max="500" start="28"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="ravigneaux.largeSunTeeth" valueReference="14" description="Teeth of the Ravigneaux large sun (single-pinion path)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="5" max="500" start="32"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="ravigneaux.ringTeeth" valueReference="15" description="Teeth of the Ravigneaux ring (the gearbox output)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="10" max="1000" start="67"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="pgs1.meshEfficiency" valueReference="16" description="Basic (carrier-fixed) mesh efficiency of PGS1; 1 is lossless" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.5" max="1.0" start="0.985"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="ravigneaux.meshEfficiency" valueReference="17" description="Basic (carrier-fixed) mesh efficiency of each Ravigneaux path; 1 is lossless" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.5" max="1.0" start="0.98"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="inputShaftInertia" valueReference="18" description="Inertia of the input shaft with the PGS1 ring and the C1 drum" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-05" max="10.0" start="0.02"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="pgs1CarrierInertia" valueReference="19" description="Inertia of the PGS1 carrier with the C2 and C3 drums" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-05" max="10.0" start="0.015"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="ravigneauxCarrierInertia" valueReference="20" description="Inertia of the Ravigneaux carrier with its planets (reduced to the carrier)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-05" max="10.0" start="0.02"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="smallSunInertia" valueReference="21" description="Inertia of the small sun with the C2 hub" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-05" max="10.0" start="0.005"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="largeSunInertia" valueReference="22" description="Inertia of the large sun with the C3 hub and B1 disc carrier" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-05" max="10.0" start="0.008"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="outputShaftInertia" valueReference="23" description="Inertia of the Ravigneaux ring and the output shaft" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-05" max="10.0" start="0.03"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="inputShaft.stiffness" valueReference="24" description="Torsional stiffness coupling the inputSpeed port to the input shaft" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1.0" max="100000000.0" start="5000.0"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="inputShaft.damping" valueReference="25" description="Damping coupling the inputSpeed port to the input shaft" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="100000.0" start="5.0"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="outputShaft.stiffness" valueReference="26" description="Torsional stiffness coupling the output shaft to the outputSpeed port" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1.0" max="100000000.0" start="20000.0"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="outputShaft.damping" valueReference="27" description="Damping coupling the output shaft to the outputSpeed port" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="100000.0" start="50.0"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="externalValveControl" valueReference="28" description="False: the built-in pressure control runs the shifts; true: the inputs X.solenoidCurrentCommand drive the valves" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="C1.valve.current[1]" valueReference="29" description="Shift element C1: solenoid current breakpoint 1 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.0"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="C1.valve.current[2]" valueReference="30" description="Shift element C1: solenoid current breakpoint 2 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.1"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="C1.valve.current[3]" valueReference="31" description="Shift element C1: solenoid current breakpoint 3 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.325"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="C1.valve.current[4]" valueReference="32" description="Shift element C1: solenoid current breakpoint 4 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.55"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="C1.valve.current[5]" valueReference="33" description="Shift element C1: solenoid current breakpoint 5 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.775"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="C1.valve.current[6]" valueReference="34" description="Shift element C1: solenoid current breakpoint 6 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="1.0"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="C1.valve.pressure[1]" valueReference="35" description="Shift element C1: applied (valve output) pressure at breakpoint 1 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="C1.valve.pressure[2]" valueReference="36" description="Shift element C1: applied (valve output) pressure at breakpoint 2 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="C1.valve.pressure[3]" valueReference="37" description="Shift element C1: applied (valve output) pressure at breakpoint 3 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="437500.0"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="C1.valve.pressure[4]" valueReference="38" description="Shift element C1: applied (valve output) pressure at breakpoint 4 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="875000.0"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="C1.valve.pressure[5]" valueReference="39" description="Shift element C1: applied (valve output) pressure at breakpoint 5 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="1312500.0"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="C1.valve.pressure[6]" valueReference="40" description="Shift element C1: applied (valve output) pressure at breakpoint 6 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="1750000.0"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="C1.valve.timeConstant" valueReference="41" description="Shift element C1: first-order time constant of the valve pressure response (0: instantaneous)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="1.0" start="0.005"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="C1.flowConductance" valueReference="42" description="Shift element C1: laminar conductance of valve and feed line, flow = conductance * (applied - chamber pressure)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.Pa)" min="1e-14" max="1e-06" start="2.5e-10"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="C1.clearanceVolume" valueReference="43" description="Shift element C1: oil volume of lines and gaps that must fill before the piston moves" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" displayUnit="cm3" min="0.0" max="0.001" start="5e-06"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="C1.pistonArea" valueReference="44" description="Shift element C1: effective hydraulic area of the piston" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" min="1e-05" max="0.1" start="0.00593"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="C1.actionPointStroke" valueReference="45" description="Shift element C1: piston stroke at which the plates touch (action or kiss point)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0" max="0.05" start="0.0015"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="C1.maxStroke" valueReference="46" description="Shift element C1: piston stroke at the mechanical end stop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-05" max="0.05" start="0.003"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="C1.returnSpringPreload" valueReference="47" description="Shift element C1: return spring force at zero stroke" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="100000.0" start="500.0"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="C1.returnSpringRate" valueReference="48" description="Shift element C1: return spring rate" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="1000000000.0" start="50000.0"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="C1.plateStiffness" valueReference="49" description="Shift element C1: pseudo-stiffness of the plate pack beyond the action point" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1000.0" max="1000000000000.0" start="20000000.0"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="C1.pistonDamping" valueReference="50" description="Shift element C1: viscous damping of the piston (force = damping * stroke rate)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="10000000.0" start="2000.0"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="C1.pistonFriction" valueReference="51" description="Shift element C1: Coulomb friction force of the piston seals" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="100000.0" start="50.0"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="C1.frictionSurfaces" valueReference="52" description="Shift element C1: number of friction surfaces n in T_c = n p_eff A R mu" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="100" start="10"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="C1.effectiveRadius" valueReference="53" description="Shift element C1: effective friction radius R of the plates" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="1.0" start="0.1"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="C1.frictionCoefficient" valueReference="54" description="Shift element C1: kinetic (slipping) friction coefficient mu of the plates" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.12"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="C1.staticFrictionRatio" valueReference="55" description="Shift element C1: static over kinetic friction coefficient; a locked element holds up to this times the kinetic capacity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1.0" max="3.0" start="1.0"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="C1.dragCoefficient" valueReference="56" description="Shift element C1: viscous drag torque per slip speed of the open wet element" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="10.0" start="0.01"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="C2.valve.current[1]" valueReference="57" description="Shift element C2: solenoid current breakpoint 1 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.0"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="C2.valve.current[2]" valueReference="58" description="Shift element C2: solenoid current breakpoint 2 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.1"/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="C2.valve.current[3]" valueReference="59" description="Shift element C2: solenoid current breakpoint 3 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.325"/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="C2.valve.current[4]" valueReference="60" description="Shift element C2: solenoid current breakpoint 4 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.55"/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="C2.valve.current[5]" valueReference="61" description="Shift element C2: solenoid current breakpoint 5 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.775"/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="C2.valve.current[6]" valueReference="62" description="Shift element C2: solenoid current breakpoint 6 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="1.0"/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="C2.valve.pressure[1]" valueReference="63" description="Shift element C2: applied (valve output) pressure at breakpoint 1 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="C2.valve.pressure[2]" valueReference="64" description="Shift element C2: applied (valve output) pressure at breakpoint 2 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="C2.valve.pressure[3]" valueReference="65" description="Shift element C2: applied (valve output) pressure at breakpoint 3 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="437500.0"/>
    </ScalarVariable>
    <!-- 66 -->
    <ScalarVariable name="C2.valve.pressure[4]" valueReference="66" description="Shift element C2: applied (valve output) pressure at breakpoint 4 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="875000.0"/>
    </ScalarVariable>
    <!-- 67 -->
    <ScalarVariable name="C2.valve.pressure[5]" valueReference="67" description="Shift element C2: applied (valve output) pressure at breakpoint 5 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="1312500.0"/>
    </ScalarVariable>
    <!-- 68 -->
    <ScalarVariable name="C2.valve.pressure[6]" valueReference="68" description="Shift element C2: applied (valve output) pressure at breakpoint 6 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="1750000.0"/>
    </ScalarVariable>
    <!-- 69 -->
    <ScalarVariable name="C2.valve.timeConstant" valueReference="69" description="Shift element C2: first-order time constant of the valve pressure response (0: instantaneous)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="1.0" start="0.005"/>
    </ScalarVariable>
    <!-- 70 -->
    <ScalarVariable name="C2.flowConductance" valueReference="70" description="Shift element C2: laminar conductance of valve and feed line, flow = conductance * (applied - chamber pressure)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.Pa)" min="1e-14" max="1e-06" start="2.5e-10"/>
    </ScalarVariable>
    <!-- 71 -->
    <ScalarVariable name="C2.clearanceVolume" valueReference="71" description="Shift element C2: oil volume of lines and gaps that must fill before the piston moves" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" displayUnit="cm3" min="0.0" max="0.001" start="5e-06"/>
    </ScalarVariable>
    <!-- 72 -->
    <ScalarVariable name="C2.pistonArea" valueReference="72" description="Shift element C2: effective hydraulic area of the piston" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" min="1e-05" max="0.1" start="0.00593"/>
    </ScalarVariable>
    <!-- 73 -->
    <ScalarVariable name="C2.actionPointStroke" valueReference="73" description="Shift element C2: piston stroke at which the plates touch (action or kiss point)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0" max="0.05" start="0.0015"/>
    </ScalarVariable>
    <!-- 74 -->
    <ScalarVariable name="C2.maxStroke" valueReference="74" description="Shift element C2: piston stroke at the mechanical end stop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-05" max="0.05" start="0.003"/>
    </ScalarVariable>
    <!-- 75 -->
    <ScalarVariable name="C2.returnSpringPreload" valueReference="75" description="Shift element C2: return spring force at zero stroke" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="100000.0" start="500.0"/>
    </ScalarVariable>
    <!-- 76 -->
    <ScalarVariable name="C2.returnSpringRate" valueReference="76" description="Shift element C2: return spring rate" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="1000000000.0" start="50000.0"/>
    </ScalarVariable>
    <!-- 77 -->
    <ScalarVariable name="C2.plateStiffness" valueReference="77" description="Shift element C2: pseudo-stiffness of the plate pack beyond the action point" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1000.0" max="1000000000000.0" start="20000000.0"/>
    </ScalarVariable>
    <!-- 78 -->
    <ScalarVariable name="C2.pistonDamping" valueReference="78" description="Shift element C2: viscous damping of the piston (force = damping * stroke rate)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="10000000.0" start="2000.0"/>
    </ScalarVariable>
    <!-- 79 -->
    <ScalarVariable name="C2.pistonFriction" valueReference="79" description="Shift element C2: Coulomb friction force of the piston seals" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="100000.0" start="50.0"/>
    </ScalarVariable>
    <!-- 80 -->
    <ScalarVariable name="C2.frictionSurfaces" valueReference="80" description="Shift element C2: number of friction surfaces n in T_c = n p_eff A R mu" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="100" start="12"/>
    </ScalarVariable>
    <!-- 81 -->
    <ScalarVariable name="C2.effectiveRadius" valueReference="81" description="Shift element C2: effective friction radius R of the plates" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="1.0" start="0.095"/>
    </ScalarVariable>
    <!-- 82 -->
    <ScalarVariable name="C2.frictionCoefficient" valueReference="82" description="Shift element C2: kinetic (slipping) friction coefficient mu of the plates" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.12"/>
    </ScalarVariable>
    <!-- 83 -->
    <ScalarVariable name="C2.staticFrictionRatio" valueReference="83" description="Shift element C2: static over kinetic friction coefficient; a locked element holds up to this times the kinetic capacity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1.0" max="3.0" start="1.0"/>
    </ScalarVariable>
    <!-- 84 -->
    <ScalarVariable name="C2.dragCoefficient" valueReference="84" description="Shift element C2: viscous drag torque per slip speed of the open wet element" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="10.0" start="0.01"/>
    </ScalarVariable>
    <!-- 85 -->
    <ScalarVariable name="C3.valve.current[1]" valueReference="85" description="Shift element C3: solenoid current breakpoint 1 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.0"/>
    </ScalarVariable>
    <!-- 86 -->
    <ScalarVariable name="C3.valve.current[2]" valueReference="86" description="Shift element C3: solenoid current breakpoint 2 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.1"/>
    </ScalarVariable>
    <!-- 87 -->
    <ScalarVariable name="C3.valve.current[3]" valueReference="87" description="Shift element C3: solenoid current breakpoint 3 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.325"/>
    </ScalarVariable>
    <!-- 88 -->
    <ScalarVariable name="C3.valve.current[4]" valueReference="88" description="Shift element C3: solenoid current breakpoint 4 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.55"/>
    </ScalarVariable>
    <!-- 89 -->
    <ScalarVariable name="C3.valve.current[5]" valueReference="89" description="Shift element C3: solenoid current breakpoint 5 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.775"/>
    </ScalarVariable>
    <!-- 90 -->
    <ScalarVariable name="C3.valve.current[6]" valueReference="90" description="Shift element C3: solenoid current breakpoint 6 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="1.0"/>
    </ScalarVariable>
    <!-- 91 -->
    <ScalarVariable name="C3.valve.pressure[1]" valueReference="91" description="Shift element C3: applied (valve output) pressure at breakpoint 1 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 92 -->
    <ScalarVariable name="C3.valve.pressure[2]" valueReference="92" description="Shift element C3: applied (valve output) pressure at breakpoint 2 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 93 -->
    <ScalarVariable name="C3.valve.pressure[3]" valueReference="93" description="Shift element C3: applied (valve output) pressure at breakpoint 3 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="437500.0"/>
    </ScalarVariable>
    <!-- 94 -->
    <ScalarVariable name="C3.valve.pressure[4]" valueReference="94" description="Shift element C3: applied (valve output) pressure at breakpoint 4 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="875000.0"/>
    </ScalarVariable>
    <!-- 95 -->
    <ScalarVariable name="C3.valve.pressure[5]" valueReference="95" description="Shift element C3: applied (valve output) pressure at breakpoint 5 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="1312500.0"/>
    </ScalarVariable>
    <!-- 96 -->
    <ScalarVariable name="C3.valve.pressure[6]" valueReference="96" description="Shift element C3: applied (valve output) pressure at breakpoint 6 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="1750000.0"/>
    </ScalarVariable>
    <!-- 97 -->
    <ScalarVariable name="C3.valve.timeConstant" valueReference="97" description="Shift element C3: first-order time constant of the valve pressure response (0: instantaneous)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="1.0" start="0.005"/>
    </ScalarVariable>
    <!-- 98 -->
    <ScalarVariable name="C3.flowConductance" valueReference="98" description="Shift element C3: laminar conductance of valve and feed line, flow = conductance * (applied - chamber pressure)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.Pa)" min="1e-14" max="1e-06" start="2.5e-10"/>
    </ScalarVariable>
    <!-- 99 -->
    <ScalarVariable name="C3.clearanceVolume" valueReference="99" description="Shift element C3: oil volume of lines and gaps that must fill before the piston moves" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" displayUnit="cm3" min="0.0" max="0.001" start="5e-06"/>
    </ScalarVariable>
    <!-- 100 -->
    <ScalarVariable name="C3.pistonArea" valueReference="100" description="Shift element C3: effective hydraulic area of the piston" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" min="1e-05" max="0.1" start="0.00593"/>
    </ScalarVariable>
    <!-- 101 -->
    <ScalarVariable name="C3.actionPointStroke" valueReference="101" description="Shift element C3: piston stroke at which the plates touch (action or kiss point)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0" max="0.05" start="0.0015"/>
    </ScalarVariable>
    <!-- 102 -->
    <ScalarVariable name="C3.maxStroke" valueReference="102" description="Shift element C3: piston stroke at the mechanical end stop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-05" max="0.05" start="0.003"/>
    </ScalarVariable>
    <!-- 103 -->
    <ScalarVariable name="C3.returnSpringPreload" valueReference="103" description="Shift element C3: return spring force at zero stroke" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="100000.0" start="500.0"/>
    </ScalarVariable>
    <!-- 104 -->
    <ScalarVariable name="C3.returnSpringRate" valueReference="104" description="Shift element C3: return spring rate" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="1000000000.0" start="50000.0"/>
    </ScalarVariable>
    <!-- 105 -->
    <ScalarVariable name="C3.plateStiffness" valueReference="105" description="Shift element C3: pseudo-stiffness of the plate pack beyond the action point" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1000.0" max="1000000000000.0" start="20000000.0"/>
    </ScalarVariable>
    <!-- 106 -->
    <ScalarVariable name="C3.pistonDamping" valueReference="106" description="Shift element C3: viscous damping of the piston (force = damping * stroke rate)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="10000000.0" start="2000.0"/>
    </ScalarVariable>
    <!-- 107 -->
    <ScalarVariable name="C3.pistonFriction" valueReference="107" description="Shift element C3: Coulomb friction force of the piston seals" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="100000.0" start="50.0"/>
    </ScalarVariable>
    <!-- 108 -->
    <ScalarVariable name="C3.frictionSurfaces" valueReference="108" description="Shift element C3: number of friction surfaces n in T_c = n p_eff A R mu" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="100" start="12"/>
    </ScalarVariable>
    <!-- 109 -->
    <ScalarVariable name="C3.effectiveRadius" valueReference="109" description="Shift element C3: effective friction radius R of the plates" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="1.0" start="0.095"/>
    </ScalarVariable>
    <!-- 110 -->
    <ScalarVariable name="C3.frictionCoefficient" valueReference="110" description="Shift element C3: kinetic (slipping) friction coefficient mu of the plates" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.12"/>
    </ScalarVariable>
    <!-- 111 -->
    <ScalarVariable name="C3.staticFrictionRatio" valueReference="111" description="Shift element C3: static over kinetic friction coefficient; a locked element holds up to this times the kinetic capacity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1.0" max="3.0" start="1.0"/>
    </ScalarVariable>
    <!-- 112 -->
    <ScalarVariable name="C3.dragCoefficient" valueReference="112" description="Shift element C3: viscous drag torque per slip speed of the open wet element" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="10.0" start="0.01"/>
    </ScalarVariable>
    <!-- 113 -->
    <ScalarVariable name="B1.valve.current[1]" valueReference="113" description="Shift element B1: solenoid current breakpoint 1 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.0"/>
    </ScalarVariable>
    <!-- 114 -->
    <ScalarVariable name="B1.valve.current[2]" valueReference="114" description="Shift element B1: solenoid current breakpoint 2 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.1"/>
    </ScalarVariable>
    <!-- 115 -->
    <ScalarVariable name="B1.valve.current[3]" valueReference="115" description="Shift element B1: solenoid current breakpoint 3 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.325"/>
    </ScalarVariable>
    <!-- 116 -->
    <ScalarVariable name="B1.valve.current[4]" valueReference="116" description="Shift element B1: solenoid current breakpoint 4 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.55"/>
    </ScalarVariable>
    <!-- 117 -->
    <ScalarVariable name="B1.valve.current[5]" valueReference="117" description="Shift element B1: solenoid current breakpoint 5 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.775"/>
    </ScalarVariable>
    <!-- 118 -->
    <ScalarVariable name="B1.valve.current[6]" valueReference="118" description="Shift element B1: solenoid current breakpoint 6 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="1.0"/>
    </ScalarVariable>
    <!-- 119 -->
    <ScalarVariable name="B1.valve.pressure[1]" valueReference="119" description="Shift element B1: applied (valve output) pressure at breakpoint 1 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 120 -->
    <ScalarVariable name="B1.valve.pressure[2]" valueReference="120" description="Shift element B1: applied (valve output) pressure at breakpoint 2 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 121 -->
    <ScalarVariable name="B1.valve.pressure[3]" valueReference="121" description="Shift element B1: applied (valve output) pressure at breakpoint 3 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="437500.0"/>
    </ScalarVariable>
    <!-- 122 -->
    <ScalarVariable name="B1.valve.pressure[4]" valueReference="122" description="Shift element B1: applied (valve output) pressure at breakpoint 4 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="875000.0"/>
    </ScalarVariable>
    <!-- 123 -->
    <ScalarVariable name="B1.valve.pressure[5]" valueReference="123" description="Shift element B1: applied (valve output) pressure at breakpoint 5 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="1312500.0"/>
    </ScalarVariable>
    <!-- 124 -->
    <ScalarVariable name="B1.valve.pressure[6]" valueReference="124" description="Shift element B1: applied (valve output) pressure at breakpoint 6 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="1750000.0"/>
    </ScalarVariable>
    <!-- 125 -->
    <ScalarVariable name="B1.valve.timeConstant" valueReference="125" description="Shift element B1: first-order time constant of the valve pressure response (0: instantaneous)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="1.0" start="0.005"/>
    </ScalarVariable>
    <!-- 126 -->
    <ScalarVariable name="B1.flowConductance" valueReference="126" description="Shift element B1: laminar conductance of valve and feed line, flow = conductance * (applied - chamber pressure)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.Pa)" min="1e-14" max="1e-06" start="2.5e-10"/>
    </ScalarVariable>
    <!-- 127 -->
    <ScalarVariable name="B1.clearanceVolume" valueReference="127" description="Shift element B1: oil volume of lines and gaps that must fill before the piston moves" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" displayUnit="cm3" min="0.0" max="0.001" start="5e-06"/>
    </ScalarVariable>
    <!-- 128 -->
    <ScalarVariable name="B1.pistonArea" valueReference="128" description="Shift element B1: effective hydraulic area of the piston" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" min="1e-05" max="0.1" start="0.00593"/>
    </ScalarVariable>
    <!-- 129 -->
    <ScalarVariable name="B1.actionPointStroke" valueReference="129" description="Shift element B1: piston stroke at which the plates touch (action or kiss point)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0" max="0.05" start="0.0015"/>
    </ScalarVariable>
    <!-- 130 -->
    <ScalarVariable name="B1.maxStroke" valueReference="130" description="Shift element B1: piston stroke at the mechanical end stop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-05" max="0.05" start="0.003"/>
    </ScalarVariable>
    <!-- 131 -->
    <ScalarVariable name="B1.returnSpringPreload" valueReference="131" description="Shift element B1: return spring force at zero stroke" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="100000.0" start="500.0"/>
    </ScalarVariable>
    <!-- 132 -->
    <ScalarVariable name="B1.returnSpringRate" valueReference="132" description="Shift element B1: return spring rate" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="1000000000.0" start="50000.0"/>
    </ScalarVariable>
    <!-- 133 -->
    <ScalarVariable name="B1.plateStiffness" valueReference="133" description="Shift element B1: pseudo-stiffness of the plate pack beyond the action point" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1000.0" max="1000000000000.0" start="20000000.0"/>
    </ScalarVariable>
    <!-- 134 -->
    <ScalarVariable name="B1.pistonDamping" valueReference="134" description="Shift element B1: viscous damping of the piston (force = damping * stroke rate)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="10000000.0" start="2000.0"/>
    </ScalarVariable>
    <!-- 135 -->
    <ScalarVariable name="B1.pistonFriction" valueReference="135" description="Shift element B1: Coulomb friction force of the piston seals" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="100000.0" start="50.0"/>
    </ScalarVariable>
    <!-- 136 -->
    <ScalarVariable name="B1.frictionSurfaces" valueReference="136" description="Shift element B1: number of friction surfaces n in T_c = n p_eff A R mu" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="100" start="6"/>
    </ScalarVariable>
    <!-- 137 -->
    <ScalarVariable name="B1.effectiveRadius" valueReference="137" description="Shift element B1: effective friction radius R of the plates" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="1.0" start="0.085"/>
    </ScalarVariable>
    <!-- 138 -->
    <ScalarVariable name="B1.frictionCoefficient" valueReference="138" description="Shift element B1: kinetic (slipping) friction coefficient mu of the plates" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.12"/>
    </ScalarVariable>
    <!-- 139 -->
    <ScalarVariable name="B1.staticFrictionRatio" valueReference="139" description="Shift element B1: static over kinetic friction coefficient; a locked element holds up to this times the kinetic capacity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1.0" max="3.0" start="1.0"/>
    </ScalarVariable>
    <!-- 140 -->
    <ScalarVariable name="B1.dragCoefficient" valueReference="140" description="Shift element B1: viscous drag torque per slip speed of the open wet element" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="10.0" start="0.01"/>
    </ScalarVariable>
    <!-- 141 -->
    <ScalarVariable name="B2.valve.current[1]" valueReference="141" description="Shift element B2: solenoid current breakpoint 1 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.0"/>
    </ScalarVariable>
    <!-- 142 -->
    <ScalarVariable name="B2.valve.current[2]" valueReference="142" description="Shift element B2: solenoid current breakpoint 2 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.1"/>
    </ScalarVariable>
    <!-- 143 -->
    <ScalarVariable name="B2.valve.current[3]" valueReference="143" description="Shift element B2: solenoid current breakpoint 3 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.325"/>
    </ScalarVariable>
    <!-- 144 -->
    <ScalarVariable name="B2.valve.current[4]" valueReference="144" description="Shift element B2: solenoid current breakpoint 4 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.55"/>
    </ScalarVariable>
    <!-- 145 -->
    <ScalarVariable name="B2.valve.current[5]" valueReference="145" description="Shift element B2: solenoid current breakpoint 5 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.775"/>
    </ScalarVariable>
    <!-- 146 -->
    <ScalarVariable name="B2.valve.current[6]" valueReference="146" description="Shift element B2: solenoid current breakpoint 6 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="1.0"/>
    </ScalarVariable>
    <!-- 147 -->
    <ScalarVariable name="B2.valve.pressure[1]" valueReference="147" description="Shift element B2: applied (valve output) pressure at breakpoint 1 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 148 -->
    <ScalarVariable name="B2.valve.pressure[2]" valueReference="148" description="Shift element B2: applied (valve output) pressure at breakpoint 2 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 149 -->
    <ScalarVariable name="B2.valve.pressure[3]" valueReference="149" description="Shift element B2: applied (valve output) pressure at breakpoint 3 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="437500.0"/>
    </ScalarVariable>
    <!-- 150 -->
    <ScalarVariable name="B2.valve.pressure[4]" valueReference="150" description="Shift element B2: applied (valve output) pressure at breakpoint 4 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="875000.0"/>
    </ScalarVariable>
    <!-- 151 -->
    <ScalarVariable name="B2.valve.pressure[5]" valueReference="151" description="Shift element B2: applied (valve output) pressure at breakpoint 5 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="1312500.0"/>
    </ScalarVariable>
    <!-- 152 -->
    <ScalarVariable name="B2.valve.pressure[6]" valueReference="152" description="Shift element B2: applied (valve output) pressure at breakpoint 6 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="1750000.0"/>
    </ScalarVariable>
    <!-- 153 -->
    <ScalarVariable name="B2.valve.timeConstant" valueReference="153" description="Shift element B2: first-order time constant of the valve pressure response (0: instantaneous)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="1.0" start="0.005"/>
    </ScalarVariable>
    <!-- 154 -->
    <ScalarVariable name="B2.flowConductance" valueReference="154" description="Shift element B2: laminar conductance of valve and feed line, flow = conductance * (applied - chamber pressure)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.Pa)" min="1e-14" max="1e-06" start="2.5e-10"/>
    </ScalarVariable>
    <!-- 155 -->
    <ScalarVariable name="B2.clearanceVolume" valueReference="155" description="Shift element B2: oil volume of lines and gaps that must fill before the piston moves" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" displayUnit="cm3" min="0.0" max="0.001" start="5e-06"/>
    </ScalarVariable>
    <!-- 156 -->
    <ScalarVariable name="B2.pistonArea" valueReference="156" description="Shift element B2: effective hydraulic area of the piston" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" min="1e-05" max="0.1" start="0.00593"/>
    </ScalarVariable>
    <!-- 157 -->
    <ScalarVariable name="B2.actionPointStroke" valueReference="157" description="Shift element B2: piston stroke at which the plates touch (action or kiss point)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0" max="0.05" start="0.0015"/>
    </ScalarVariable>
    <!-- 158 -->
    <ScalarVariable name="B2.maxStroke" valueReference="158" description="Shift element B2: piston stroke at the mechanical end stop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-05" max="0.05" start="0.003"/>
    </ScalarVariable>
    <!-- 159 -->
    <ScalarVariable name="B2.returnSpringPreload" valueReference="159" description="Shift element B2: return spring force at zero stroke" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="100000.0" start="500.0"/>
    </ScalarVariable>
    <!-- 160 -->
    <ScalarVariable name="B2.returnSpringRate" valueReference="160" description="Shift element B2: return spring rate" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="1000000000.0" start="50000.0"/>
    </ScalarVariable>
    <!-- 161 -->
    <ScalarVariable name="B2.plateStiffness" valueReference="161" description="Shift element B2: pseudo-stiffness of the plate pack beyond the action point" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1000.0" max="1000000000000.0" start="20000000.0"/>
    </ScalarVariable>
    <!-- 162 -->
    <ScalarVariable name="B2.pistonDamping" valueReference="162" description="Shift element B2: viscous damping of the piston (force = damping * stroke rate)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="10000000.0" start="2000.0"/>
    </ScalarVariable>
    <!-- 163 -->
    <ScalarVariable name="B2.pistonFriction" valueReference="163" description="Shift element B2: Coulomb friction force of the piston seals" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="100000.0" start="50.0"/>
    </ScalarVariable>
    <!-- 164 -->
    <ScalarVariable name="B2.frictionSurfaces" valueReference="164" description="Shift element B2: number of friction surfaces n in T_c = n p_eff A R mu" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="100" start="14"/>
    </ScalarVariable>
    <!-- 165 -->
    <ScalarVariable name="B2.effectiveRadius" valueReference="165" description="Shift element B2: effective friction radius R of the plates" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="1.0" start="0.13"/>
    </ScalarVariable>
    <!-- 166 -->
    <ScalarVariable name="B2.frictionCoefficient" valueReference="166" description="Shift element B2: kinetic (slipping) friction coefficient mu of the plates" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.12"/>
    </ScalarVariable>
    <!-- 167 -->
    <ScalarVariable name="B2.staticFrictionRatio" valueReference="167" description="Shift element B2: static over kinetic friction coefficient; a locked element holds up to this times the kinetic capacity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1.0" max="3.0" start="1.0"/>
    </ScalarVariable>
    <!-- 168 -->
    <ScalarVariable name="B2.dragCoefficient" valueReference="168" description="Shift element B2: viscous drag torque per slip speed of the open wet element" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="10.0" start="0.01"/>
    </ScalarVariable>
    <!-- 169 -->
    <ScalarVariable name="shift.holdCurrent" valueReference="169" description="Current of an engaged element outside shifts (full pressure) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="1.0"/>
    </ScalarVariable>
    <!-- 170 -->
    <ScalarVariable name="shift.fillPulseCurrent" valueReference="170" description="Fill phase: current of the pulse that fills the oncoming element (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="1.0"/>
    </ScalarVariable>
    <!-- 171 -->
    <ScalarVariable name="shift.fillPulseTime" valueReference="171" description="Fill phase: length of the fill pulse (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0.0" max="1.0" start="0.033"/>
    </ScalarVariable>
    <!-- 172 -->
    <ScalarVariable name="shift.fillHoldCurrent" valueReference="172" description="Fill phase: current held after the pulse, just above the kiss point (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.17"/>
    </ScalarVariable>
    <!-- 173 -->
    <ScalarVariable name="shift.fillHoldTime" valueReference="173" description="Fill phase: longest time the fill-hold current is held after the pulse when no fill is detected (shift.fillDetectionPressure) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0.0" max="2.0" start="0.08"/>
    </ScalarVariable>
    <!-- 174 -->
    <ScalarVariable name="shift.torquePhaseTime" valueReference="174" description="Torque phase: time over which the oncoming element takes over the load and the off-going one is released (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0.001" max="5.0" start="0.15"/>
    </ScalarVariable>
    <!-- 175 -->
    <ScalarVariable name="shift.torqueMargin" valueReference="175" description="Torque phase: oncoming capacity at its end, as a fraction above the torque it must carry in the new gear (a coast downshift's handover rises to a quarter of it half-way and ends at the load itself: there an element short of the load only lets the input lag, while in an upshift the engine would flare) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="0.0" max="5.0" start="0.2"/>
    </ScalarVariable>
    <!-- 176 -->
    <ScalarVariable name="shift.inertiaPhaseMargin" valueReference="176" description="Inertia phase of upshifts and coast downshifts: feedforward of the oncoming element at the steepest point of the speed trajectory, as a fraction of the reference torque (the speed controller adds its correction) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="0.0" max="10.0" start="0.6"/>
    </ScalarVariable>
    <!-- 177 -->
    <ScalarVariable name="shift.inertiaPhaseTimeout" valueReference="177" description="Inertia phase: longest time before the control ends the phase anyway (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0.01" max="10.0" start="1.5"/>
    </ScalarVariable>
    <!-- 178 -->
    <ScalarVariable name="shift.endTime" valueReference="178" description="End phase: ramp of the oncoming element to the hold current (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0.001" max="5.0" start="0.03"/>
    </ScalarVariable>
    <!-- 179 -->
    <ScalarVariable name="shift.torqueReductionFraction" valueReference="179" description="Inertia phase of upshifts: engine torque reduction asked, as a fraction of the input torque at shift start (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.4"/>
    </ScalarVariable>
    <!-- 180 -->
    <ScalarVariable name="shift.minReferenceTorque" valueReference="180" description="Smallest input torque the pressure control assumes (light-load shifts) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m" min="0.0" max="10000.0" start="30.0"/>
    </ScalarVariable>
    <!-- 181 -->
    <ScalarVariable name="shift.downshiftSlipFraction" valueReference="181" description="Power-on downshifts: off-going capacity at the steepest point of the speed trajectory (feedforward), as a fraction of its share of the reference torque (the speed controller adds its correction) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.7"/>
    </ScalarVariable>
    <!-- 182 -->
    <ScalarVariable name="shift.powerOnThreshold" valueReference="182" description="Input torque above which a downshift is treated as power-on (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m" min="0.0" max="10000.0" start="10.0"/>
    </ScalarVariable>
    <!-- 183 -->
    <ScalarVariable name="shift.syncSpeedTolerance" valueReference="183" description="Slip speed of the oncoming element below which it counts as synchronized (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0.001" max="100.0" start="3.0"/>
    </ScalarVariable>
    <!-- 184 -->
    <ScalarVariable name="shift.jerkFilterTimeConstant" valueReference="184" description="Time constant of the output-torque filter used for the shift jerk (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0.0001" max="1.0" start="0.01"/>
    </ScalarVariable>
    <!-- 185 -->
    <ScalarVariable name="shift.tieUpCapacityRatio" valueReference="185" description="An element counts as engaged for tie-up detection when locked or slipping with more than this fraction of its full capacity (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.5"/>
    </ScalarVariable>
    <!-- 186 -->
    <ScalarVariable name="maxInternalStep" valueReference="186" description="Largest internal integration step; communication steps are split into sub-steps no longer than this" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-07" max="0.1" start="0.001"/>
    </ScalarVariable>
    <!-- 187 -->
    <ScalarVariable name="inputTorque" valueReference="187" description="Torque the gearbox applies to the shaft at its input port (negative while the engine drives)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 188 -->
    <ScalarVariable name="outputTorque" valueReference="188" description="Torque the gearbox applies to the shaft at its output port (positive drives the vehicle forward)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 189 -->
    <ScalarVariable name="gear" valueReference="189" description="Engaged gear: -1 reverse, 0 neutral or none, 1 to 6; during a shift the old gear until the new one is locked" causality="output" variability="discrete" initial="calculated">
      <Integer />
    </ScalarVariable>
    <!-- 190 -->
    <ScalarVariable name="shiftActive" valueReference="190" description="True while the built-in pressure control runs a shift" causality="output" variability="discrete" initial="calculated">
      <Boolean />
    </ScalarVariable>
    <!-- 191 -->
    <ScalarVariable name="shiftPhase" valueReference="191" description="Phase of the running shift: 0 none, 1 fill, 2 torque, 3 inertia, 4 end" causality="output" variability="discrete" initial="calculated">
      <Integer />
    </ScalarVariable>
    <!-- 192 -->
    <ScalarVariable name="torqueReductionRequest" valueReference="192" description="Engine torque reduction asked during the inertia phase of a power-on upshift; negative: a torque increase asked of the input's torque source during the inertia phase of a coast downshift (shift.inertiaCoastDownshiftAssist) or a power-on downshift (shift.downshiftAssistRatio)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 193 -->
    <ScalarVariable name="tieUp" valueReference="193" description="True while engaged elements cannot turn together (the gear train brakes itself)" causality="output" variability="discrete" initial="calculated">
      <Boolean />
    </ScalarVariable>
    <!-- 194 -->
    <ScalarVariable name="C1.solenoidCurrent" valueReference="194" description="Solenoid current applied to C1" causality="output" variability="continuous" initial="calculated">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- 195 -->
    <ScalarVariable name="C1.pressure" valueReference="195" description="Chamber pressure of C1" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <!-- 196 -->
    <ScalarVariable name="C1.capacity" valueReference="196" description="Kinetic torque capacity of C1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 197 -->
    <ScalarVariable name="C1.torque" valueReference="197" description="Torque C1 transmits from its first to its second member (see documentation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 198 -->
    <ScalarVariable name="C1.slipSpeed" valueReference="198" description="Slip speed of C1, first minus second member" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- 199 -->
    <ScalarVariable name="C1.state" valueReference="199" description="State of C1: 0 open, 1 slipping, 2 locked" causality="output" variability="discrete" initial="calculated">
      <Integer />
    </ScalarVariable>
    <!-- 200 -->
    <ScalarVariable name="C2.solenoidCurrent" valueReference="200" description="Solenoid current applied to C2" causality="output" variability="continuous" initial="calculated">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- 201 -->
    <ScalarVariable name="C2.pressure" valueReference="201" description="Chamber pressure of C2" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <!-- 202 -->
    <ScalarVariable name="C2.capacity" valueReference="202" description="Kinetic torque capacity of C2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 203 -->
    <ScalarVariable name="C2.torque" valueReference="203" description="Torque C2 transmits from its first to its second member (see documentation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 204 -->
    <ScalarVariable name="C2.slipSpeed" valueReference="204" description="Slip speed of C2, first minus second member" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- 205 -->
    <ScalarVariable name="C2.state" valueReference="205" description="State of C2: 0 open, 1 slipping, 2 locked" causality="output" variability="discrete" initial="calculated">
      <Integer />
    </ScalarVariable>
    <!-- 206 -->
    <ScalarVariable name="C3.solenoidCurrent" valueReference="206" description="Solenoid current applied to C3" causality="output" variability="continuous" initial="calculated">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- 207 -->
    <ScalarVariable name="C3.pressure" valueReference="207" description="Chamber pressure of C3" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <!-- 208 -->
    <ScalarVariable name="C3.capacity" valueReference="208" description="Kinetic torque capacity of C3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 209 -->
    <ScalarVariable name="C3.torque" valueReference="209" description="Torque C3 transmits from its first to its second member (see documentation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 210 -->
    <ScalarVariable name="C3.slipSpeed" valueReference="210" description="Slip speed of C3, first minus second member" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- 211 -->
    <ScalarVariable name="C3.state" valueReference="211" description="State of C3: 0 open, 1 slipping, 2 locked" causality="output" variability="discrete" initial="calculated">
      <Integer />
    </ScalarVariable>
    <!-- 212 -->
    <ScalarVariable name="B1.solenoidCurrent" valueReference="212" description="Solenoid current applied to B1" causality="output" variability="continuous" initial="calculated">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- 213 -->
    <ScalarVariable name="B1.pressure" valueReference="213" description="Chamber pressure of B1" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <!-- 214 -->
    <ScalarVariable name="B1.capacity" valueReference="214" description="Kinetic torque capacity of B1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 215 -->
    <ScalarVariable name="B1.torque" valueReference="215" description="Torque B1 transmits from its first to its second member (see documentation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 216 -->
    <ScalarVariable name="B1.slipSpeed" valueReference="216" description="Slip speed of B1, first minus second member" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- 217 -->
    <ScalarVariable name="B1.state" valueReference="217" description="State of B1: 0 open, 1 slipping, 2 locked" causality="output" variability="discrete" initial="calculated">
      <Integer />
    </ScalarVariable>
    <!-- 218 -->
    <ScalarVariable name="B2.solenoidCurrent" valueReference="218" description="Solenoid current applied to B2" causality="output" variability="continuous" initial="calculated">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- 219 -->
    <ScalarVariable name="B2.pressure" valueReference="219" description="Chamber pressure of B2" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <!-- 220 -->
    <ScalarVariable name="B2.capacity" valueReference="220" description="Kinetic torque capacity of B2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 221 -->
    <ScalarVariable name="B2.torque" valueReference="221" description="Torque B2 transmits from its first to its second member (see documentation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 222 -->
    <ScalarVariable name="B2.slipSpeed" valueReference="222" description="Slip speed of B2, first minus second member" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- 223 -->
    <ScalarVariable name="B2.state" valueReference="223" description="State of B2: 0 open, 1 slipping, 2 locked" causality="output" variability="discrete" initial="calculated">
      <Integer />
    </ScalarVariable>
    <!-- 224 -->
    <ScalarVariable name="lastShiftDuration" valueReference="224" description="Duration of the last completed shift, from the demand to the end of the end phase" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 225 -->
    <ScalarVariable name="lastShiftPeakJerk" valueReference="225" description="Largest rate of change of the filtered output torque during the last completed shift" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/s"/>
    </ScalarVariable>
    <!-- 226 -->
    <ScalarVariable name="lastShiftEnergy" valueReference="226" description="Friction work of all elements during the last completed shift" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 227 -->
    <ScalarVariable name="lastShiftFlare" valueReference="227" description="Largest excess of the input shaft speed over both synchronous speeds during the last completed shift" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- 228 -->
    <ScalarVariable name="shiftCount" valueReference="228" description="Number of completed shifts" causality="output" variability="discrete" initial="calculated">
      <Integer />
    </ScalarVariable>
    <!-- 229 -->
    <ScalarVariable name="internalInputSpeed" valueReference="229" description="Speed of the gearbox input shaft (behind the input compliance)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- 230 -->
    <ScalarVariable name="internalOutputSpeed" valueReference="230" description="Speed of the gearbox output shaft (before the output compliance)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- 231 -->
    <ScalarVariable name="energy.input" valueReference="231" description="Work delivered into the gearbox through the input port since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 232 -->
    <ScalarVariable name="energy.output" valueReference="232" description="Work delivered by the gearbox through the output port since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 233 -->
    <ScalarVariable name="energy.friction" valueReference="233" description="Friction work of all shift elements since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 234 -->
    <ScalarVariable name="energy.mesh" valueReference="234" description="Gear mesh losses since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 235 -->
    <ScalarVariable name="energy.drag" valueReference="235" description="Viscous drag losses of the open wet elements since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 236 -->
    <ScalarVariable name="energy.compliance" valueReference="236" description="Damping losses of the port compliances since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 237 -->
    <ScalarVariable name="energy.stored" valueReference="237" description="Kinetic energy of the gear train plus spring energy of the port compliances now" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 238 -->
    <ScalarVariable name="lastShiftFillTime" valueReference="238" description="Time the last completed shift spent in its fill phase (internal steps)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 239 -->
    <ScalarVariable name="lastShiftTorquePhaseTime" valueReference="239" description="Time the last completed shift spent in its torque phase (internal steps)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 240 -->
    <ScalarVariable name="lastShiftInertiaPhaseTime" valueReference="240" description="Time the last completed shift spent in its inertia phase (internal steps)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 241 -->
    <ScalarVariable name="lastShiftEndPhaseTime" valueReference="241" description="Time the last completed shift spent in its end phase (internal steps)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 242 -->
    <ScalarVariable name="lastShiftTorqueHole" valueReference="242" description="Largest drop of the filtered gearbox output torque below the smaller of its values at the start and at the end of the last completed shift" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 243 -->
    <ScalarVariable name="lastShiftTorqueOvershoot" valueReference="243" description="Largest excess of the filtered gearbox output torque over the larger of its values at the start and at the end of the last completed shift" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 244 -->
    <ScalarVariable name="lastShiftEnergyC1" valueReference="244" description="Friction work of C1 during the last completed shift" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 245 -->
    <ScalarVariable name="lastShiftEnergyC2" valueReference="245" description="Friction work of C2 during the last completed shift" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 246 -->
    <ScalarVariable name="lastShiftEnergyC3" valueReference="246" description="Friction work of C3 during the last completed shift" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 247 -->
    <ScalarVariable name="lastShiftEnergyB1" valueReference="247" description="Friction work of B1 during the last completed shift" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 248 -->
    <ScalarVariable name="lastShiftEnergyB2" valueReference="248" description="Friction work of B2 during the last completed shift" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 249 -->
    <ScalarVariable name="lastShiftTieUp" valueReference="249" description="True if engaged elements could not turn together at some internal step of the last completed shift" causality="output" variability="discrete" initial="calculated">
      <Boolean />
    </ScalarVariable>
    <!-- 260 -->
    <ScalarVariable name="shift.inertiaPhaseTime" valueReference="260" description="Inertia phase: duration of the target trajectory of the input speed from the old to the new synchronous speed that the speed controller tracks (a smooth step in power-on downshifts and coast upshifts; a trapezoidal acceleration, ramps of 0.4 of the duration each, in upshifts and coast downshifts) (must be shorter than shift.inertiaPhaseTimeout) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0.02" max="5.0" start="0.25"/>
    </ScalarVariable>
    <!-- 261 -->
    <ScalarVariable name="shift.slipControlGain" valueReference="261" description="Inertia and torque phases: proportional gain of the speed controller, input torque transmitted by the controlling element per rad/s of speed error (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="1000.0" start="5.0"/>
    </ScalarVariable>
    <!-- 262 -->
    <ScalarVariable name="shift.slipControlIntegralGain" valueReference="262" description="Inertia and torque phases: integral gain of the speed controller, input torque per rad of integrated speed error (the integral stops while the output saturates) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m/rad" min="0.0" max="100000.0" start="50.0"/>
    </ScalarVariable>
    <!-- 263 -->
    <ScalarVariable name="shift.syncSlipOffset" valueReference="263" description="Power-on downshifts: input speed above the new synchronous speed at which the off-going element holds the input while the oncoming element takes over (it then pulls the input to synchronous and locks) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0.0" max="50.0" start="3.0"/>
    </ScalarVariable>
    <!-- 264 -->
    <ScalarVariable name="shift.fillDetectionPressure" valueReference="264" description="Fill phase: chamber pressure of the oncoming element that marks its piston on the plates (the fill is over; checked after the fill pulse, shift.fillHoldTime bounds the wait) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="2000000.0" start="130000.0"/>
    </ScalarVariable>
    <!-- 265 -->
    <ScalarVariable name="shift.slipControlLookAhead" valueReference="265" description="Inertia and torque phases: look-ahead of the speed controller, which acts on the measured input speed plus this time its measured acceleration (makes up for the lag of valve and piston) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0.0" max="0.5" start="0.05"/>
    </ScalarVariable>
    <!-- 266 -->
    <ScalarVariable name="shift.downshiftTorquePhaseTime" valueReference="266" description="Power-on downshifts: time over which the oncoming capacity ramps to its share of the load once the input is synchronous (the off-going element, speed-controlled, lets go of what the oncoming one takes) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0.001" max="5.0" start="0.1"/>
    </ScalarVariable>
    <!-- 267 -->
    <ScalarVariable name="shift.pullTorque" valueReference="267" description="Inertia phase: largest input torque the speed controller lets the oncoming element pull the input with (upshifts and coast downshifts), and the help it may give on power-on downshifts at light load (a larger value: quicker shifts, a deeper torque hole) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m" min="0.0" max="2000.0" start="220.0"/>
    </ScalarVariable>
    <!-- 268 -->
    <ScalarVariable name="shift.downshiftTorqueRate" valueReference="268" description="Power-on downshifts: largest rate of the gearbox output torque while the oncoming element takes over (the handover lasts at least the step from the old gear's output torque to the new gear's over this rate, and at least shift.downshiftTorquePhaseTime; 1800 N.m/s is 8 m/s3 of the default vehicle) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m/s" min="1.0" max="1000000.0" start="1800.0"/>
    </ScalarVariable>
    <!-- 269 -->
    <ScalarVariable name="shift.downshiftSyncTime" valueReference="269" description="Power-on downshifts: duration of the smooth step along which the oncoming element brings the input from shift.syncSlipOffset above the new synchronous speed down to it after the handover, so that it locks without a step in output torque (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0.001" max="5.0" start="0.07"/>
    </ScalarVariable>
    <!-- 270 -->
    <ScalarVariable name="shift.inertiaPhaseAcceleration" valueReference="270" description="Upshifts and coast downshifts (oncoming-controlled): largest input acceleration of the inertia phase's target trajectory, on the flat of its trapezoidal acceleration (1.67 times the speed step over the duration); a larger speed step takes longer than shift.inertiaPhaseTime, up to shift.inertiaPhaseTimeMax, so that the inertia torque passed to the output (and the jerk of its rise and fall) does not grow with the step (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad/s2" min="1.0" max="100000.0" start="350.0"/>
    </ScalarVariable>
    <!-- 271 -->
    <ScalarVariable name="shift.inertiaPhaseTimeMax" valueReference="271" description="Upshifts and coast downshifts (oncoming-controlled): longest target trajectory of the inertia phase (shorter than shift.inertiaPhaseTimeout; below shift.inertiaPhaseTime every trajectory lasts that) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0.02" max="5.0" start="0.45"/>
    </ScalarVariable>
    <!-- 272 -->
    <ScalarVariable name="shift.torquePhaseRate" valueReference="272" description="Upshifts and coast downshifts: rate of the gearbox output torque in the torque phase; the phase lasts the step from the old gear's output torque to the new gear's over this rate, at least 0.05 s (about twice the valve and piston lag) and at most shift.torquePhaseTime (1300 N.m/s is 5.7 m/s3 of the default vehicle) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m/s" min="1.0" max="1000000.0" start="1300.0"/>
    </ScalarVariable>
    <!-- 273 -->
    <ScalarVariable name="shift.fillLandingRise" valueReference="273" description="Power-on downshifts and coast upshifts (off-going-controlled), where the oncoming element waits while the off-going one controls the speed change: rise of the oncoming element's chamber pressure above its lowest value since the fill pulse that marks its piston's landing on the plates (it then goes to its kiss point, before the fill-hold pressure gives it capacity that would pass to the output; the chamber pressure also ends the wait at shift.fillDetectionPressure) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="Pa" min="1.0" max="1000000.0" start="3000.0"/>
    </ScalarVariable>
    <!-- 274 -->
    <ScalarVariable name="shift.inertiaFeedforward" valueReference="274" description="Upshifts and coast downshifts (oncoming-controlled): inertia of the inertia phase's feedforward. The oncoming element carries the larger of this times the target trajectory's acceleration and the shift.inertiaPhaseMargin share of the reference torque from the start of the phase, instead of the speed controller building the inertia torque up with a lag. An effective value rather than the physical input-side inertia (engine, damper, motor-generator and gearbox input shafts): the speed controller carries the rest (0 leaves it all to the controller) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg.m2" min="0.0" max="100.0" start="0.25"/>
    </ScalarVariable>
    <!-- 275 -->
    <ScalarVariable name="shift.inertiaFeedforwardDownshift" valueReference="275" description="Power-on downshifts and coast upshifts (off-going-controlled): inertia of the inertia phase's feedforward. The off-going element holds this times the target trajectory's acceleration less than the load from the start of the phase, instead of the speed controller letting it go with a lag. In a kickdown's handover the oncoming element's share leaves out this times the rise of the input's acceleration from the old gear's to the new synchronous speed's (the inertia torque the input needs to keep pace with the new gear, given back along the sync). An effective value rather than the physical input-side inertia: the speed controller carries the rest (0 leaves it all to the controller) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg.m2" min="0.0" max="100.0" start="0.1"/>
    </ScalarVariable>
    <!-- 276 -->
    <ScalarVariable name="lastShiftOncomingLocks" valueReference="276" description="Times the new gear engaged during the last completed shift: its elements went from not all locked to all locked (the oncoming element locking while the other holds), counted at every internal step, so that a lock that slips again for a millisecond counts twice (1: it locked once; 0: it never locked, or a shift to neutral)" causality="output" variability="discrete" initial="calculated">
      <Integer />
    </ScalarVariable>
    <!-- 277 -->
    <ScalarVariable name="shift.fillAdaptationGain" valueReference="277" description="Fill adaptation: how far an element's learned fill-pulse correction moves per second of error in its landing delay after a shift that filled it from drained (the landing is seen in its chamber pressure; a piston not landed shift.fillHoldTime after the pulse counts as landing then). A late landing lengthens the element's next pulse, an early one shortens it; 0 turns the adaptation off (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.03"/>
    </ScalarVariable>
    <!-- 278 -->
    <ScalarVariable name="shift.fillLandingDelay" valueReference="278" description="Fill adaptation: the delay from the end of the fill pulse to the piston's landing on the plates that the learned corrections aim at: long enough for the valve's pulse pressure to have decayed (a piston landing on it gives a capacity spike), short enough for a quick fill (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0.0" max="0.5" start="0.04"/>
    </ScalarVariable>
    <!-- 279 -->
    <ScalarVariable name="shift.fillAdaptationRange" valueReference="279" description="Fill adaptation: the largest learned correction of an element's fill pulse either way (a correction at this limit is logged: the fill volume then differs from the calibration by more than the adaptation may correct) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0.0" max="0.1" start="0.01"/>
    </ScalarVariable>
    <!-- 280 -->
    <ScalarVariable name="C1.fillAdaptation" valueReference="280" description="Fill adaptation of C1: the learned correction of its fill pulse, added to shift.fillPulseTime when it is the oncoming element of a shift (0 until a shift has measured its fill)" causality="output" variability="discrete" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 281 -->
    <ScalarVariable name="C2.fillAdaptation" valueReference="281" description="Fill adaptation of C2: the learned correction of its fill pulse, added to shift.fillPulseTime when it is the oncoming element of a shift (0 until a shift has measured its fill)" causality="output" variability="discrete" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 282 -->
    <ScalarVariable name="C3.fillAdaptation" valueReference="282" description="Fill adaptation of C3: the learned correction of its fill pulse, added to shift.fillPulseTime when it is the oncoming element of a shift (0 until a shift has measured its fill)" causality="output" variability="discrete" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 283 -->
    <ScalarVariable name="B1.fillAdaptation" valueReference="283" description="Fill adaptation of B1: the learned correction of its fill pulse, added to shift.fillPulseTime when it is the oncoming element of a shift (0 until a shift has measured its fill)" causality="output" variability="discrete" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 284 -->
    <ScalarVariable name="B2.fillAdaptation" valueReference="284" description="Fill adaptation of B2: the learned correction of its fill pulse, added to shift.fillPulseTime when it is the oncoming element of a shift (0 until a shift has measured its fill)" causality="output" variability="discrete" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 285 -->
    <ScalarVariable name="shift.inertiaPhaseEaseTime" valueReference="285" description="Upshifts and coast downshifts (oncoming-controlled): time over which the inertia phase's target trajectory eases its acceleration in and out (its acceleration averaged over this time, so that the inertia torque the oncoming element passes to the output starts and ends without a step in its rate, which rang the driveline; the trajectory lasts this much longer; 0: the plain trapezoid) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0.0" max="0.5" start="0.04"/>
    </ScalarVariable>
    <!-- 286 -->
    <ScalarVariable name="shift.inertiaTorqueRate" valueReference="286" description="Upshifts and coast downshifts (oncoming-controlled): largest rate of change of the inertia torque that the inertia phase's target trajectory passes to the gearbox output, estimated as shift.inertiaFeedforward times the rate of change of the trajectory's acceleration times the new gear's ratio; a trajectory whose ramps would be steeper lasts longer (the vehicle's jerk in the inertia phase follows this rate), but never so long that it ends after shift.shiftTimeTarget (0: no such limit) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m/s" min="0.0" max="1000000.0" start="600.0"/>
    </ScalarVariable>
    <!-- 287 -->
    <ScalarVariable name="shift.shiftTimeTarget" valueReference="287" description="Upshifts and coast downshifts (oncoming-controlled): time from the demand by which a trajectory lengthened for shift.inertiaTorqueRate must end, less shift.inertiaPhaseEaseTime and shift.endTime (it never shortens one that shift.inertiaPhaseAcceleration and shift.inertiaPhaseTime set) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0.0" max="5.0" start="0.85"/>
    </ScalarVariable>
    <!-- 288 -->
    <ScalarVariable name="shift.inertiaRunOnDownshift" valueReference="288" description="Power-on downshifts and coast upshifts (off-going-controlled): the input-side inertia (engine, damper, input shafts) with which the off-going element's speed control foresees the input's run-on, the speed it still gains (a coast upshift: loses) while its acceleration is brought back to zero with the demand moving at shift.downshiftTorqueRate; the element takes torque back as soon as that run-on would carry the input past the new synchronous speed (plus shift.syncSlipOffset), so that the input reaches it without the acceleration a trajectory it could not follow left it (in a coast upshift counting at most the deceleration the load gives). In coast upshifts it also sizes the release: the trajectory lasts as long as its torque change at shift.downshiftTorqueRate asks, within shift.shiftTimeTarget, where the load alone can decelerate the input along it ; in coast downshifts it divides shift.inertiaCoastDownshiftAssist into the share the source takes and the share the oncoming element's feedforward keeps (0: no run-on guard, the look-ahead alone, and the plain shift.inertiaPhaseTime) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg.m2" min="0.0" max="100.0" start="0.4"/>
    </ScalarVariable>
    <!-- 289 -->
    <ScalarVariable name="shift.inertiaCoastDownshiftAssist" valueReference="289" description="Coast downshifts (oncoming-controlled): the input-side inertia whose torque along the inertia phase's trajectory the gearbox asks of the torque source through a negative torqueReductionRequest (a torque increase of the engine or motor driving the input), so that the source rather than the vehicle, through the oncoming element, pulls the input up to the new synchronous speed and the braking torque at the wheels does not rise in the inertia phase ; the oncoming element's inertia feedforward then keeps the share 1 - this / shift.inertiaRunOnDownshift of itself (0: no torque increase asked; the oncoming element pulls the input up alone) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg.m2" min="0.0" max="100.0" start="0.25"/>
    </ScalarVariable>
    <!-- 290 -->
    <ScalarVariable name="shift.breakawayMargin" valueReference="290" description="Power-on downshifts and coast upshifts (off-going-controlled): the margin, as a fraction above its load, to which the off-going element's capacity falls within the oncoming element's fill pulse; from there it falls at shift.downshiftTorqueRate until the element breaks away and the inertia phase's speed control takes it. The smaller, the sooner the input starts to move (each 0.1 of margin is 0.1 of the load times the old gear's ratio over that rate, some 10 to 40 ms of the default vehicle's kickdown from 2nd to 1st between a quarter and full load), but the element then breaks away on the accuracy of its capacity characteristic (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="0.0" max="5.0" start="0.05"/>
    </ScalarVariable>
    <!-- 291 -->
    <ScalarVariable name="shift.downshiftHandoverStretch" valueReference="291" description="Power-on downshifts: the largest factor by which the handover's ramp (the output torque going to the new gear's at shift.downshiftTorqueRate) lengthens where the shift would still end by shift.shiftTimeTarget, with the sync (shift.downshiftSyncTime) and the end (shift.endTime) to follow: a kickdown with time to spare hands over at a lower rate, a lower jerk, and one without hands over at the full rate (1: always the full rate) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="1.0" max="5.0" start="1.1"/>
    </ScalarVariable>
    <!-- 292 -->
    <ScalarVariable name="shift.downshiftAssistRatio" valueReference="292" description="Power-on downshifts (kickdowns): the torque asked of the torque source in the inertia phase, per N·m of help the oncoming element gives (the help pulls the input up with the vehicle's energy while the engine's torque alone cannot raise it in time, and deepens the torque hole), as a negative torqueReductionRequest: a source that adds it (in a hybrid the MG) raises the input with less help, so that a kickdown from a high speed is over sooner; the help fades before synchronous, and the request with it. The source is also asked for the torque the off-going element's speed control wants to let go of and cannot in time (its demand below the band of its rate limit or of the help's) while the input lags its trajectory, which goes as the input catches up. In the HybridVehicle the plant adds it to the MG torque within the MG's and the battery's limits; 0: no request (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="0.0" max="10.0" start="2.0"/>
    </ScalarVariable>
    <!-- 293 -->
    <ScalarVariable name="shift.downshiftHandoverBoost" valueReference="293" description="Power-on downshifts: the largest factor by which the handover's rate rises above shift.downshiftTorqueRate where the shift would otherwise end after shift.shiftTimeLimit, with the sync and the end to follow: a kickdown short of time trades jerk for time, and only then (1: never above the rate) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="1.0" max="5.0" start="1.2"/>
    </ScalarVariable>
    <!-- 294 -->
    <ScalarVariable name="shift.shiftTimeLimit" valueReference="294" description="Power-on downshifts: time from the demand by which the shift should be over at the latest, its sync (shift.downshiftSyncTime) and end (shift.endTime) included; a handover that would end it later runs faster, up to shift.downshiftHandoverBoost times shift.downshiftTorqueRate (where shift.shiftTimeTarget is the time a kickdown with time to spare stretches its handover to) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0.0" max="5.0" start="0.95"/>
    </ScalarVariable>
    <!-- 295 -->
    <ScalarVariable name="shift.engagementTime" valueReference="295" description="Engagements (a gear from neutral, the transmission lock or reverse, e.g. a launch, and shifts that swap more than one element): time over which the engaging elements' current ramps from the fill-hold to the holding current and the elements the new gear does not use are released; the engagement's torque rises with it (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0.001" max="5.0" start="0.2"/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="187" dependencies=""/>
      <Unknown index="188" dependencies=""/>
      <Unknown index="189" dependencies=""/>
      <Unknown index="190" dependencies=""/>
      <Unknown index="191" dependencies=""/>
      <Unknown index="192" dependencies=""/>
      <Unknown index="193" dependencies=""/>
      <Unknown index="194" dependencies=""/>
      <Unknown index="195" dependencies=""/>
      <Unknown index="196" dependencies=""/>
      <Unknown index="197" dependencies=""/>
      <Unknown index="198" dependencies=""/>
      <Unknown index="199" dependencies=""/>
      <Unknown index="200" dependencies=""/>
      <Unknown index="201" dependencies=""/>
      <Unknown index="202" dependencies=""/>
      <Unknown index="203" dependencies=""/>
      <Unknown index="204" dependencies=""/>
      <Unknown index="205" dependencies=""/>
      <Unknown index="206" dependencies=""/>
      <Unknown index="207" dependencies=""/>
      <Unknown index="208" dependencies=""/>
      <Unknown index="209" dependencies=""/>
      <Unknown index="210" dependencies=""/>
      <Unknown index="211" dependencies=""/>
      <Unknown index="212" dependencies=""/>
      <Unknown index="213" dependencies=""/>
      <Unknown index="214" dependencies=""/>
      <Unknown index="215" dependencies=""/>
      <Unknown index="216" dependencies=""/>
      <Unknown index="217" dependencies=""/>
      <Unknown index="218" dependencies=""/>
      <Unknown index="219" dependencies=""/>
      <Unknown index="220" dependencies=""/>
      <Unknown index="221" dependencies=""/>
      <Unknown index="222" dependencies=""/>
      <Unknown index="223" dependencies=""/>
      <Unknown index="224" dependencies=""/>
      <Unknown index="225" dependencies=""/>
      <Unknown index="226" dependencies=""/>
      <Unknown index="227" dependencies=""/>
      <Unknown index="228" dependencies=""/>
      <Unknown index="229" dependencies=""/>
      <Unknown index="230" dependencies=""/>
      <Unknown index="231" dependencies=""/>
      <Unknown index="232" dependencies=""/>
      <Unknown index="233" dependencies=""/>
      <Unknown index="234" dependencies=""/>
      <Unknown index="235" dependencies=""/>
      <Unknown index="236" dependencies=""/>
      <Unknown index="237" dependencies=""/>
      <Unknown index="238" dependencies=""/>
      <Unknown index="239" dependencies=""/>
      <Unknown index="240" dependencies=""/>
      <Unknown index="241" dependencies=""/>
      <Unknown index="242" dependencies=""/>
      <Unknown index="243" dependencies=""/>
      <Unknown index="244" dependencies=""/>
      <Unknown index="245" dependencies=""/>
      <Unknown index="246" dependencies=""/>
      <Unknown index="247" dependencies=""/>
      <Unknown index="248" dependencies=""/>
      <Unknown index="249" dependencies=""/>
      <Unknown index="266" dependencies=""/>
      <Unknown index="270" dependencies=""/>
      <Unknown index="271" dependencies=""/>
      <Unknown index="272" dependencies=""/>
      <Unknown index="273" dependencies=""/>
      <Unknown index="274" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="187" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 250 251 252 253 254 255 256 257"/>
      <Unknown index="188" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 250 251 252 253 254 255 256 257"/>
      <Unknown index="189" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 250 251 252 253 254 255 256 257"/>
      <Unknown index="190" dependencies=""/>
      <Unknown index="191" dependencies=""/>
      <Unknown index="192" dependencies=""/>
      <Unknown index="193" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 250 251 252 253 254 255 256 257"/>
      <Unknown index="194" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 250 251 252 253 254 255 256 257"/>
      <Unknown index="195" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 250 251 252 253 254 255 256 257"/>
      <Unknown index="196" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 250 251 252 253 254 255 256 257"/>
      <Unknown index="197" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 250 251 252 253 254 255 256 257"/>
      <Unknown index="198" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 250 251 252 253 254 255 256 257"/>
      <Unknown index="199" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 250 251 252 253 254 255 256 257"/>
      <Unknown index="200" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 250 251 252 253 254 255 256 257"/>
      <Unknown index="201" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 250 251 252 253 254 255 256 257"/>
      <Unknown index="202" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 250 251 252 253 254 255 256 257"/>
      <Unknown index="203" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 250 251 252 253 254 255 256 257"/>
      <Unknown index="204" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 250 251 252 253 254 255 256 257"/>
      <Unknown index="205" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 250 251 252 253 254 255 256 257"/>
      <Unknown index="206" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 250 251 252 253 254 255 256 257"/>
      <Unknown index="207" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 250 251 252 253 254 255 256 257"/>
      <Unknown index="208" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 250 251 252 253 254 255 256 257"/>
      <Unknown index="209" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 250 251 252 253 254 255 256 257"/>
      <Unknown index="210" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 250 251 252 253 254 255 256 257"/>
      <Unknown index="211" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 250 251 252 253 254 255 256 257"/>
      <Unknown index="212" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 250 251 252 253 254 255 256 257"/>
      <Unknown index="213" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 250 251 252 253 254 255 256 257"/>
      <Unknown index="214" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 250 251 252 253 254 255 256 257"/>
      <Unknown index="215" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 250 251 252 253 254 255 256 257"/>
      <Unknown index="216" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 250 251 252 253 254 255 256 257"/>
      <Unknown index="217" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 250 251 252 253 254 255 256 257"/>
      <Unknown index="218" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 250 251 252 253 254 255 256 257"/>
      <Unknown index="219" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 250 251 252 253 254 255 256 257"/>
      <Unknown index="220" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 250 251 252 253 254 255 256 257"/>
      <Unknown index="221" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 250 251 252 253 254 255 256 257"/>
      <Unknown index="222" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 250 251 252 253 254 255 256 257"/>
      <Unknown index="223" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 250 251 252 253 254 255 256 257"/>
      <Unknown index="224" dependencies=""/>
      <Unknown index="225" dependencies=""/>
      <Unknown index="226" dependencies=""/>
      <Unknown index="227" dependencies=""/>
      <Unknown index="228" dependencies=""/>
      <Unknown index="229" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 250 251 252 253 254 255 256 257"/>
      <Unknown index="230" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 250 251 252 253 254 255 256 257"/>
      <Unknown index="231" dependencies=""/>
      <Unknown index="232" dependencies=""/>
      <Unknown index="233" dependencies=""/>
      <Unknown index="234" dependencies=""/>
      <Unknown index="235" dependencies=""/>
      <Unknown index="236" dependencies=""/>
      <Unknown index="237" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 250 251 252 253 254 255 256 257"/>
      <Unknown index="238" dependencies=""/>
      <Unknown index="239" dependencies=""/>
      <Unknown index="240" dependencies=""/>
      <Unknown index="241" dependencies=""/>
      <Unknown index="242" dependencies=""/>
      <Unknown index="243" dependencies=""/>
      <Unknown index="244" dependencies=""/>
      <Unknown index="245" dependencies=""/>
      <Unknown index="246" dependencies=""/>
      <Unknown index="247" dependencies=""/>
      <Unknown index="248" dependencies=""/>
      <Unknown index="249" dependencies=""/>
      <Unknown index="266" dependencies=""/>
      <Unknown index="270" dependencies=""/>
      <Unknown index="271" dependencies=""/>
      <Unknown index="272" dependencies=""/>
      <Unknown index="273" dependencies=""/>
      <Unknown index="274" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>

</fmiModelDescription>
