<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="HybridController"
  description="Reference controller for the HybridVehicle FMU: driver (speed tracking), hybrid control unit (mode choice, torque split, charge sustaining, regenerative braking, start-stop) and transmission control unit (gear schedule)"
  author="powertrain-fmu developers"
  version="0.1.0"
  generationTool="powertrain-fmu"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">

  <CoSimulation modelIdentifier="HybridController" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>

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
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
      <DisplayUnit name="g" factor="1000.0"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000.0"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/h" factor="3.6"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit rad="1" s="-1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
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

  <DefaultExperiment startTime="0.0" stopTime="1800.0" tolerance="1e-6" stepSize="0.01"/>

  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="targetSpeed" valueReference="1" description="Target vehicle speed of the drive cycle" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" min="0.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="vehicleSpeed" valueReference="2" description="Vehicle speed (from HybridVehicle.vehicleSpeed)" causality="input" variability="continuous">
      <Real unit="m/s" min="-100.0" max="100.0" displayUnit="km/h" start="0.0"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="iceSpeed" valueReference="3" description="Engine speed (from HybridVehicle.iceSpeed)" causality="input" variability="continuous">
      <Real unit="rad/s" min="-2000.0" max="2000.0" displayUnit="rpm" start="0.0"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="mgSpeed" valueReference="4" description="Motor-generator speed (from HybridVehicle.mgSpeed)" causality="input" variability="continuous">
      <Real unit="rad/s" min="-5000.0" max="5000.0" displayUnit="rpm" start="0.0"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="gearboxInputSpeed" valueReference="5" description="Gearbox input speed (from HybridVehicle.gearboxInputSpeed)" causality="input" variability="continuous">
      <Real unit="rad/s" min="-5000.0" max="5000.0" displayUnit="rpm" start="0.0"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="gear" valueReference="6" description="Engaged gear (from HybridVehicle.gear)" causality="input" variability="discrete">
      <Integer min="-1" max="6" start="0"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="shiftActive" valueReference="7" description="A shift is running (from HybridVehicle.shiftActive)" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="torqueReductionRequest" valueReference="8" description="Engine torque reduction the gearbox asks for (from HybridVehicle.torqueReductionRequest)" causality="input" variability="continuous">
      <Real unit="N.m" min="-5000.0" max="5000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="k0Locked" valueReference="9" description="K0 is locked (from HybridVehicle.k0Locked)" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="iceRunning" valueReference="10" description="The engine runs (from HybridVehicle.iceRunning)" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="iceTorqueMax" valueReference="11" description="Largest engine torque available now (from HybridVehicle.iceTorqueMax)" causality="input" variability="continuous">
      <Real unit="N.m" min="0.0" max="5000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="mgTorqueMax" valueReference="12" description="Largest MG torque available now (from HybridVehicle.mgTorqueMax)" causality="input" variability="continuous">
      <Real unit="N.m" min="-5000.0" max="5000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="mgTorqueMin" valueReference="13" description="Smallest MG torque available now (from HybridVehicle.mgTorqueMin)" causality="input" variability="continuous">
      <Real unit="N.m" min="-5000.0" max="5000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="soc" valueReference="14" description="Battery state of charge (from HybridVehicle.soc)" causality="input" variability="continuous">
      <Real unit="1" min="0.0" max="1.0" start="0.6"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="driver.proportionalGain" valueReference="15" description="Driver: wheel force per speed error (tunable: a new value takes effect at the next step)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000.0" start="4000.0"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="driver.integralGain" valueReference="16" description="Driver: wheel force per integrated speed error (tunable: a new value takes effect at the next step)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" min="0.0" max="1000000.0" start="800.0"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="driver.massEstimate" valueReference="17" description="Driver feed-forward: vehicle mass including rotating parts" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1.0" max="100000.0" start="2250.0"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="driver.dragArea" valueReference="18" description="Driver feed-forward: Cd*A" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" min="0.0" max="20.0" start="0.98"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="driver.rollingResistance" valueReference="19" description="Driver feed-forward: rolling resistance coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="0.1" start="0.01"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="driver.airDensity" valueReference="20" description="Driver feed-forward: air density" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="0.5" max="2.0" start="1.2"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="driver.wheelRadius" valueReference="21" description="Wheel radius used to turn wheel force into torque" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.05" max="2.0" start="0.36"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="driver.finalDriveRatio" valueReference="22" description="Final drive ratio used to turn wheel torque into gearbox input torque" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.5" max="20.0" start="3.5"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="driver.standstillSpeed" valueReference="23" description="Target speeds below this count as standstill (tunable: a new value takes effect at the next step)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s" min="0.0" max="5.0" start="0.05"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="tcu.ratio[1]" valueReference="24" description="Speed ratio of gear 1 (to turn wheel torque into gearbox input torque)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="10.0" start="3.53"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="tcu.ratio[2]" valueReference="25" description="Speed ratio of gear 2 (to turn wheel torque into gearbox input torque)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="10.0" start="2.14"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="tcu.ratio[3]" valueReference="26" description="Speed ratio of gear 3 (to turn wheel torque into gearbox input torque)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="10.0" start="1.475"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="tcu.ratio[4]" valueReference="27" description="Speed ratio of gear 4 (to turn wheel torque into gearbox input torque)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="10.0" start="1.156"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="tcu.ratio[5]" valueReference="28" description="Speed ratio of gear 5 (to turn wheel torque into gearbox input torque)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="10.0" start="0.867"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="tcu.ratio[6]" valueReference="29" description="Speed ratio of gear 6 (to turn wheel torque into gearbox input torque)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="10.0" start="0.677"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="tcu.upshiftSpeedLow" valueReference="30" description="Gearbox input speed for an upshift at zero load (1800 rpm) (tunable: a new value takes effect at the next step)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="10.0" max="1000.0" start="188.5"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="tcu.upshiftSpeedHigh" valueReference="31" description="Gearbox input speed for an upshift at full load (3500 rpm) (tunable: a new value takes effect at the next step)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="10.0" max="1000.0" start="366.5"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="tcu.downshiftSpeedLow" valueReference="32" description="Gearbox input speed for a downshift at zero load (1000 rpm) (tunable: a new value takes effect at the next step)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="10.0" max="1000.0" start="104.7"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="tcu.downshiftSpeedHigh" valueReference="33" description="Gearbox input speed for a downshift at full load (2000 rpm) (tunable: a new value takes effect at the next step)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="10.0" max="1000.0" start="209.4"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="tcu.loadFilterTime" valueReference="34" description="Time constant of the load filter of the schedule (a pulsing pedal does not move the shift lines) (tunable: a new value takes effect at the next step)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0.0" max="60.0" start="1.0"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="tcu.loadHysteresis" valueReference="35" description="An upshift must keep the input above the downshift line of a load higher by this much (tunable: a new value takes effect at the next step)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.2"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="tcu.loadPeakDecayTime" valueReference="36" description="The upshift check uses the recent peak of the filtered load, which falls by 1 in this time (a pulsing pedal holds the gear) (tunable: a new value takes effect at the next step)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0.01" max="600.0" start="5.0"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="tcu.minimumGearTime" valueReference="37" description="Shortest time in a gear before another shift (no hunting) (tunable: a new value takes effect at the next step)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0.0" max="60.0" start="1.5"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="hcu.socTarget" valueReference="38" description="State of charge the charge-sustaining strategy keeps (tunable: a new value takes effect at the next step)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.6"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="hcu.socGain" valueReference="39" description="Load-point shift: MG generating torque per unit state-of-charge deficit (tunable: a new value takes effect at the next step)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m" min="0.0" max="100000.0" start="2000.0"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="hcu.regenReserve" valueReference="40" description="Share of the kinetic energy kept free in the battery for regenerative braking: the state-of-charge target falls by this share of the kinetic energy over the battery energy (tunable: a new value takes effect at the next step)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.5"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="hcu.batteryEnergy" valueReference="41" description="Battery energy between empty and full, for the regeneration reserve (6.5 Ah at 270 V)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="J" min="1.0" max="10000000000.0" start="6300000.0"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="hcu.electricSocThreshold" valueReference="42" description="Electric driving (engine off, dragged in fuel cut) is allowed above this state of charge (tunable: a new value takes effect at the next step)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.58"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="hcu.electricPowerLimit" valueReference="43" description="Electric driving is used up to this wheel power (tunable: a new value takes effect at the next step)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="W" min="0.0" max="1000000.0" start="12000.0"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="hcu.electricSpeedLimit" valueReference="44" description="Electric driving is used up to this vehicle speed (60 km/h) (tunable: a new value takes effect at the next step)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s" displayUnit="km/h" min="0.0" max="100.0" start="16.7"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="hcu.crankTorque" valueReference="45" description="MG torque magnitude that cranks the engine through the transmission lock" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" max="1000.0" start="100.0"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="hcu.launchIceSpeed" valueReference="46" description="Engine speed held during the geared-neutral launch (1000 rpm)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="10.0" max="1000.0" start="104.7"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="hcu.iceSpeedGain" valueReference="47" description="Engine speed control gain during the geared-neutral launch" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="10000.0" start="2.0"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="hcu.k0CloseSlip" valueReference="48" description="K0 closes when MG and engine speeds differ by less than this" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0.0" max="1000.0" start="8.0"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="hcu.k0OpenSpeed" valueReference="49" description="K0 opens when the gearbox input falls below this speed in 1st gear (900 rpm)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0.0" max="1000.0" start="94.2"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="hcu.k0Current" valueReference="50" description="K0 solenoid current when closed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="1.0"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="hcu.brakeHoldTorque" valueReference="51" description="Friction-brake torque that holds the vehicle at standstill" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" max="100000.0" start="3000.0"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="hcu.regenSpeedMin" valueReference="52" description="Below this vehicle speed braking is left to the friction brakes (tunable: a new value takes effect at the next step)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s" displayUnit="km/h" min="0.0" max="50.0" start="1.5"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="hcu.stopSpeed" valueReference="53" description="Below this speed with a standstill target the vehicle counts as stopped (tunable: a new value takes effect at the next step)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s" displayUnit="km/h" min="0.0" max="5.0" start="0.3"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="iceOn" valueReference="54" description="Engine enable (to HybridVehicle.iceOn)" causality="output" variability="discrete" initial="calculated">
      <Boolean />
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="iceTorqueRequest" valueReference="55" description="Engine torque request (to HybridVehicle.iceTorqueRequest)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" min="-5000.0" max="5000.0"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="mgTorqueRequest" valueReference="56" description="MG torque request (to HybridVehicle.mgTorqueRequest)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" min="-5000.0" max="5000.0"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="brakeTorqueRequest" valueReference="57" description="Friction-brake torque request (to HybridVehicle.brakeTorqueRequest)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="k0SolenoidCurrent" valueReference="58" description="K0 solenoid current (to HybridVehicle.k0SolenoidCurrent)" causality="output" variability="continuous" initial="calculated">
      <Real unit="A" min="0.0" max="2.0"/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="gearDemand" valueReference="59" description="Demanded gear (to HybridVehicle.gearDemand)" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1" max="6" />
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="transmissionLock" valueReference="60" description="Transmission lock for the engine start (to HybridVehicle.transmissionLock)" causality="output" variability="discrete" initial="calculated">
      <Boolean />
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="neutral" valueReference="61" description="Gearbox neutral (to HybridVehicle.neutral)" causality="output" variability="discrete" initial="calculated">
      <Boolean />
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="hcu.mode" valueReference="62" description="Operating mode: 0 stopped, 1 engine start, 2 geared-neutral launch, 3 hybrid, 4 electric, 5 stopping" causality="output" variability="discrete" initial="calculated">
      <Integer />
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="driver.wheelTorqueDemand" valueReference="63" description="Wheel torque the driver asks for (feed-forward plus feedback)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="driver.speedError" valueReference="64" description="Target minus vehicle speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="hcu.boost" valueReference="100" description="Motor-generator boost: with true (the default) the MG adds its torque when the driver asks for more than the engine's full load (hybrid mode); with false the engine alone drives at full load and the MG only keeps charging, as for the performance tests without boost (tunable: a new value takes effect at the next step)" causality="parameter" variability="tunable" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 66 -->
    <ScalarVariable name="tcu.kickdownLoad" valueReference="101" description="Kickdown: when the driver asks for at least this share of the available drive torque (unfiltered), the schedule shifts down at once, past the minimum time in gear, to the lowest gear (at most two down, by a one-element swap 6-4, 5-3, 4-2) whose input speed stays at or below tcu.kickdownSpeedFraction × tcu.upshiftSpeedHigh; above 1 switches kickdown off (tunable: a new value takes effect at the next step)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="0.5" max="2.0" start="0.95"/>
    </ScalarVariable>
    <!-- 67 -->
    <ScalarVariable name="tcu.kickdownSpeedFraction" valueReference="102" description="Kickdown: highest gearbox input speed the kickdown gear may start at, as a share of tcu.upshiftSpeedHigh (0.943: 3300 of 3500 rpm); below 1, so that the full-load upshift out of the kickdown gear comes only after the vehicle has gained speed (tunable: a new value takes effect at the next step)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="0.5" max="0.99" start="0.943"/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="54" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 65 66 67"/>
      <Unknown index="55" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 65 66 67"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 65 66 67"/>
      <Unknown index="57" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 65 66 67"/>
      <Unknown index="58" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 65 66 67"/>
      <Unknown index="59" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 65 66 67"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 65 66 67"/>
      <Unknown index="61" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 65 66 67"/>
      <Unknown index="62" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 65 66 67"/>
      <Unknown index="63" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 65 66 67"/>
      <Unknown index="64" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 65 66 67"/>
    </InitialUnknowns>
  </ModelStructure>

</fmiModelDescription>
