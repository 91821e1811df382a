<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="HybridVehicle"
  description="Hybrid SUV drivetrain and vehicle: ICE, dual mass flywheel, K0 wet clutch, input planetary set with motor-generator, battery, 6-speed Lepelletier gearbox with pressure control, final drive, wheels, brakes and longitudinal dynamics"
  author="powertrain-fmu developers"
  version="0.1.0"
  generationTool="powertrain-fmu"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">

  <CoSimulation modelIdentifier="HybridVehicle" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>

  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="A">
      <BaseUnit A="1"/>
    </Unit>
    <Unit name="A.s">
      <BaseUnit A="1" s="1"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="kJ" factor="0.001"/>
    </Unit>
    <Unit name="J/kg">
      <BaseUnit m="2" s="-2"/>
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
    <Unit name="Ohm">
      <BaseUnit kg="1" m="2" s="-3" A="-2"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="bar" factor="1e-05"/>
    </Unit>
    <Unit name="Pa.s/m">
      <BaseUnit kg="1" m="-2" s="-1"/>
    </Unit>
    <Unit name="Pa.s2/m2">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="V">
      <BaseUnit kg="1" m="2" s="-3" A="-1"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
    <Unit name="W.s/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="W.s2/rad2">
      <BaseUnit kg="1" m="2" s="-1" rad="-2"/>
    </Unit>
    <Unit name="W/(N.m)2">
      <BaseUnit kg="-1" m="-2" s="1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
      <DisplayUnit name="g" factor="1000.0"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="kg/s">
      <BaseUnit kg="1" s="-1"/>
      <DisplayUnit name="g/s" factor="1000.0"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000.0"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/h" factor="3.6"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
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
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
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
    <Unit name="m/s3">
      <BaseUnit m="1" s="-3"/>
    </Unit>
    <Unit name="m/s1.75">
      <!-- m·s^-1.75, the unit of a vibration dose value: FMI base-unit exponents are integers, so it has no BaseUnit -->
    </Unit>
    <Unit name="K">
      <BaseUnit K="1"/>
    </Unit>
    <Unit name="J/K">
      <BaseUnit kg="1" m="2" s="-2" K="-1"/>
    </Unit>
    <Unit name="W/K">
      <BaseUnit kg="1" m="2" s="-3" K="-1"/>
    </Unit>
    <Unit name="W/(N.m)">
      <BaseUnit s="-1"/>
    </Unit>
  </UnitDefinitions>

  <LogCategories>
    <Category name="logEvents" description="Discrete events: clutch lock-up and break-away, shifts and their phases, tie-ups"/>
    <Category name="logStatusWarning" description="Messages with status fmi2Warning"/>
    <Category name="logStatusError" description="Messages with status fmi2Error"/>
    <Category name="logStatusFatal" description="Messages with status fmi2Fatal"/>
    <Category name="logCalls" description="Every call of the FMI interface"/>
  </LogCategories>

  <DefaultExperiment startTime="0.0" stopTime="60.0" tolerance="1e-6" stepSize="0.001"/>

  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="iceOn" valueReference="1" description="Engine enable: the engine fires when cranked above its firing speed and runs while true" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="iceTorqueRequest" valueReference="2" description="Requested net engine torque (brake torque at the crankshaft); below zero: fuel cut" causality="input" variability="continuous">
      <Real unit="N.m" min="-5000.0" max="5000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="mgTorqueRequest" valueReference="3" description="Requested motor-generator torque on its shaft (the sun of the input planetary set); positive accelerates it forward" causality="input" variability="continuous">
      <Real unit="N.m" min="-5000.0" max="5000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="brakeTorqueRequest" valueReference="4" description="Requested friction-brake torque at the wheels (all wheels together)" causality="input" variability="continuous">
      <Real unit="N.m" min="0.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="k0SolenoidCurrent" valueReference="5" description="Solenoid current of the K0 clutch valve (locks ring to sun of the input planetary set)" causality="input" variability="continuous">
      <Real unit="A" min="0.0" max="2.0" start="0.0"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="gearDemand" valueReference="6" description="Demanded gear: -1 reverse, 0 neutral, 1 to 6" causality="input" variability="discrete">
      <Integer min="-1" max="6" start="1"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="transmissionLock" valueReference="7" description="Close C1, C2 and C3 together: holds the gearbox input (ICE start by the MG)" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="neutral" valueReference="8" description="Open all gearbox shift elements regardless of gearDemand" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="roadGrade" valueReference="9" description="Road grade angle, positive uphill" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-0.5" max="0.5" start="0.0"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="gearbox.C1.solenoidCurrentCommand" valueReference="10" description="Solenoid current command of gearbox element C1, used when gearbox.externalValveControl is true" causality="input" variability="continuous">
      <Real unit="A" min="0.0" max="2.0" start="0.0"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="gearbox.C2.solenoidCurrentCommand" valueReference="11" description="Solenoid current command of gearbox element C2, used when gearbox.externalValveControl is true" causality="input" variability="continuous">
      <Real unit="A" min="0.0" max="2.0" start="0.0"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="gearbox.C3.solenoidCurrentCommand" valueReference="12" description="Solenoid current command of gearbox element C3, used when gearbox.externalValveControl is true" causality="input" variability="continuous">
      <Real unit="A" min="0.0" max="2.0" start="0.0"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="gearbox.B1.solenoidCurrentCommand" valueReference="13" description="Solenoid current command of gearbox element B1, used when gearbox.externalValveControl is true" causality="input" variability="continuous">
      <Real unit="A" min="0.0" max="2.0" start="0.0"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="gearbox.B2.solenoidCurrentCommand" valueReference="14" description="Solenoid current command of gearbox element B2, used when gearbox.externalValveControl is true" causality="input" variability="continuous">
      <Real unit="A" min="0.0" max="2.0" start="0.0"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="vehicle.mass" valueReference="15" description="Vehicle mass (mid-size hybrid SUV, spec section 5: 2000-2200 kg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1.0" max="100000.0" start="2150.0"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="vehicle.dragArea" valueReference="16" description="Drag coefficient times frontal area Cd*A (spec section 5: 0.9-1.05 m2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" min="0.0" max="20.0" start="0.98"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="vehicle.rollingResistance" valueReference="17" description="Rolling resistance coefficient (spec section 5: 0.009-0.012)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="0.1" start="0.01"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="vehicle.wheelRadius" valueReference="18" description="Dynamic rolling radius of the tyres (spec section 5: 0.35-0.37 m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.05" max="2.0" start="0.36"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="vehicle.wheelInertia" valueReference="19" description="Inertia of one wheel with tyre, brake disc and half shaft (spec section 5: 0.8-1.2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" max="100.0" start="1.0"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="vehicle.wheelCount" valueReference="20" description="Number of wheels" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="20" start="4"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="vehicle.airDensity" valueReference="21" description="Density of the air" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="0.5" max="2.0" start="1.2"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="vehicle.speedStart" valueReference="22" description="Vehicle speed at the start time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/h" min="0.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="finalDrive.ratio" valueReference="23" description="Final drive ratio, gearbox output speed / wheel speed (spec section 5: 3.2-3.9)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.5" max="20.0" start="3.5"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="finalDrive.efficiency" valueReference="24" description="Efficiency of final drive and differential; 1 is lossless" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.5" max="1.0" start="0.97"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="finalDrive.inertia" valueReference="25" description="Inertia of the gearbox output shaft, final drive pinion and propeller shaft" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-05" max="10.0" start="0.02"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="brake.maxTorque" valueReference="26" description="Largest friction-brake torque of all wheels together; larger requests are limited (and reported)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" max="1000000.0" start="9000.0"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="ice.fullLoad.speed[1]" valueReference="27" description="Engine speed breakpoint 1 of the full-load torque curve (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0.0" max="2000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="ice.fullLoad.speed[2]" valueReference="28" description="Engine speed breakpoint 2 of the full-load torque curve (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0.0" max="2000.0" start="83.8"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="ice.fullLoad.speed[3]" valueReference="29" description="Engine speed breakpoint 3 of the full-load torque curve (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0.0" max="2000.0" start="104.7"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="ice.fullLoad.speed[4]" valueReference="30" description="Engine speed breakpoint 4 of the full-load torque curve (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0.0" max="2000.0" start="209.4"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="ice.fullLoad.speed[5]" valueReference="31" description="Engine speed breakpoint 5 of the full-load torque curve (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0.0" max="2000.0" start="314.2"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="ice.fullLoad.speed[6]" valueReference="32" description="Engine speed breakpoint 6 of the full-load torque curve (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0.0" max="2000.0" start="471.2"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="ice.fullLoad.speed[7]" valueReference="33" description="Engine speed breakpoint 7 of the full-load torque curve (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0.0" max="2000.0" start="628.3"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="ice.fullLoad.speed[8]" valueReference="34" description="Engine speed breakpoint 8 of the full-load torque curve (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0.0" max="2000.0" start="680.7"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="ice.fullLoad.torque[1]" valueReference="35" description="Full-load net engine torque at speed breakpoint 1 (about 150 kW, 330 N.m from 2000 to 4500 rpm)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" max="5000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="ice.fullLoad.torque[2]" valueReference="36" description="Full-load net engine torque at speed breakpoint 2 (about 150 kW, 330 N.m from 2000 to 4500 rpm)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" max="5000.0" start="180.0"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="ice.fullLoad.torque[3]" valueReference="37" description="Full-load net engine torque at speed breakpoint 3 (about 150 kW, 330 N.m from 2000 to 4500 rpm)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" max="5000.0" start="230.0"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="ice.fullLoad.torque[4]" valueReference="38" description="Full-load net engine torque at speed breakpoint 4 (about 150 kW, 330 N.m from 2000 to 4500 rpm)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" max="5000.0" start="330.0"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="ice.fullLoad.torque[5]" valueReference="39" description="Full-load net engine torque at speed breakpoint 5 (about 150 kW, 330 N.m from 2000 to 4500 rpm)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" max="5000.0" start="330.0"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="ice.fullLoad.torque[6]" valueReference="40" description="Full-load net engine torque at speed breakpoint 6 (about 150 kW, 330 N.m from 2000 to 4500 rpm)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" max="5000.0" start="330.0"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="ice.fullLoad.torque[7]" valueReference="41" description="Full-load net engine torque at speed breakpoint 7 (about 150 kW, 330 N.m from 2000 to 4500 rpm)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" max="5000.0" start="260.0"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="ice.fullLoad.torque[8]" valueReference="42" description="Full-load net engine torque at speed breakpoint 8 (about 150 kW, 330 N.m from 2000 to 4500 rpm)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" max="5000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="ice.inertia" valueReference="43" description="Inertia of the crank train (spec section 5: 0.10-0.20)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0001" max="10.0" start="0.15"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="ice.timeConstant" valueReference="44" description="Time constant of the first-order torque response" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0001" max="5.0" start="0.08"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="ice.idleSpeed" valueReference="45" description="Idle speed held by the idle speed control (800 rpm)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="10.0" max="500.0" start="83.8"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="ice.idleGain" valueReference="46" description="Proportional gain of the idle speed control" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="10000.0" start="4.0"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="ice.idleIntegralGain" valueReference="47" description="Integral gain of the idle speed control" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0.0" max="100000.0" start="20.0"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="ice.firingSpeed" valueReference="48" description="Speed the crankshaft must be cranked above for the engine to fire (400 rpm)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="1.0" max="500.0" start="41.9"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="ice.stallSpeed" valueReference="49" description="Speed below which a running engine stalls (300 rpm)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0.0" max="500.0" start="31.4"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="ice.maxSpeed" valueReference="50" description="Speed limiter: fuel is cut above this speed (6500 rpm)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="50.0" max="2000.0" start="680.7"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="ice.frictionTorque" valueReference="51" description="Constant part of the engine friction and pumping torque (acts also when off)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" max="1000.0" start="15.0"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="ice.viscousFriction" valueReference="52" description="Speed-proportional part of the engine friction torque" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="100.0" start="0.03"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="ice.indicatedEfficiency" valueReference="53" description="Gross indicated efficiency of the Willans line: fuel power = gross indicated power (net + part-load friction and pumping) / efficiency (0.37: best BSFC about 245 g/kWh with the default losses)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.05" max="0.7" start="0.37"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="ice.fuelHeatingValue" valueReference="54" description="Lower heating value of the fuel (petrol 43 MJ/kg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="J/kg" min="1000000.0" max="150000000.0" start="43000000.0"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="ice.fuelDensity" valueReference="55" description="Fuel density (petrol 745 kg/m3), for consumption in litres" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="100.0" max="2000.0" start="745.0"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="dmf.primaryInertia" valueReference="56" description="Primary flywheel inertia (spec section 5: 0.08-0.15)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0001" max="10.0" start="0.1"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="dmf.secondaryInertia" valueReference="57" description="Secondary flywheel inertia with the ring of the input planetary set (spec section 5: 0.04-0.08)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0001" max="10.0" start="0.06"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="dmf.stiffness" valueReference="58" description="Torsional stiffness of the dual-mass-flywheel arc springs (about 10 N.m/deg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1.0" max="10000000.0" start="600.0"/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="dmf.damping" valueReference="59" description="Damping of the dual mass flywheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="10000.0" start="3.0"/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="inputPgs.sunTeeth" valueReference="60" description="Teeth of the input planetary sun (on the MG rotor)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="5" max="500" start="28"/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="inputPgs.ringTeeth" valueReference="61" description="Teeth of the input planetary ring (on the DMF secondary)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="10" max="1000" start="67"/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="inputPgs.meshEfficiency" valueReference="62" description="Basic (carrier-fixed) mesh efficiency of the input planetary set; 1 is lossless" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.5" max="1.0" start="0.985"/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="inputPgs.carrierInertia" valueReference="63" description="Inertia of the input planetary carrier with the gearbox input shaft" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-05" max="10.0" start="0.03"/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="mg.inertia" valueReference="64" description="Rotor inertia with the sun of the input planetary set (spec section 5: 0.03-0.08)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0001" max="10.0" start="0.05"/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="mg.maxTorque" valueReference="65" description="Peak torque up to the base speed (spec section 5: 200-250 N.m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" max="5000.0" start="240.0"/>
    </ScalarVariable>
    <!-- 66 -->
    <ScalarVariable name="mg.maxPower" valueReference="66" description="Peak power above the base speed (about 40 kW; base speed = maxPower/maxTorque, 1670 rpm)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W" min="0.0" max="1000000.0" start="42000.0"/>
    </ScalarVariable>
    <!-- 67 -->
    <ScalarVariable name="mg.maxSpeed" valueReference="67" description="Largest speed (7000 rpm); above it the machine gives no torque" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="10.0" max="5000.0" start="733.0"/>
    </ScalarVariable>
    <!-- 68 -->
    <ScalarVariable name="mg.copperLossCoefficient" valueReference="68" description="Copper loss per squared torque: P = k*T^2 (2.3 kW at 240 N.m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W/(N.m)2" min="0.0" max="10.0" start="0.04"/>
    </ScalarVariable>
    <!-- 69 -->
    <ScalarVariable name="mg.ironLossCoefficient" valueReference="69" description="Iron loss per squared speed: P = k*w^2 (0.8 kW at 7000 rpm)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W.s2/rad2" min="0.0" max="10.0" start="0.0015"/>
    </ScalarVariable>
    <!-- 70 -->
    <ScalarVariable name="mg.frictionLossCoefficient" valueReference="70" description="Bearing friction loss per speed: P = k*|w|" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W.s/rad" min="0.0" max="100.0" start="0.1"/>
    </ScalarVariable>
    <!-- 71 -->
    <ScalarVariable name="battery.ocv.soc[1]" valueReference="71" description="State-of-charge breakpoint 1 of the open-circuit voltage table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- 72 -->
    <ScalarVariable name="battery.ocv.soc[2]" valueReference="72" description="State-of-charge breakpoint 2 of the open-circuit voltage table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.2"/>
    </ScalarVariable>
    <!-- 73 -->
    <ScalarVariable name="battery.ocv.soc[3]" valueReference="73" description="State-of-charge breakpoint 3 of the open-circuit voltage table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.5"/>
    </ScalarVariable>
    <!-- 74 -->
    <ScalarVariable name="battery.ocv.soc[4]" valueReference="74" description="State-of-charge breakpoint 4 of the open-circuit voltage table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.8"/>
    </ScalarVariable>
    <!-- 75 -->
    <ScalarVariable name="battery.ocv.soc[5]" valueReference="75" description="State-of-charge breakpoint 5 of the open-circuit voltage table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="1.0"/>
    </ScalarVariable>
    <!-- 76 -->
    <ScalarVariable name="battery.ocv.voltage[1]" valueReference="76" description="Open-circuit voltage at state-of-charge breakpoint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="V" min="1.0" max="2000.0" start="240.0"/>
    </ScalarVariable>
    <!-- 77 -->
    <ScalarVariable name="battery.ocv.voltage[2]" valueReference="77" description="Open-circuit voltage at state-of-charge breakpoint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="V" min="1.0" max="2000.0" start="262.0"/>
    </ScalarVariable>
    <!-- 78 -->
    <ScalarVariable name="battery.ocv.voltage[3]" valueReference="78" description="Open-circuit voltage at state-of-charge breakpoint 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="V" min="1.0" max="2000.0" start="270.0"/>
    </ScalarVariable>
    <!-- 79 -->
    <ScalarVariable name="battery.ocv.voltage[4]" valueReference="79" description="Open-circuit voltage at state-of-charge breakpoint 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="V" min="1.0" max="2000.0" start="278.0"/>
    </ScalarVariable>
    <!-- 80 -->
    <ScalarVariable name="battery.ocv.voltage[5]" valueReference="80" description="Open-circuit voltage at state-of-charge breakpoint 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="V" min="1.0" max="2000.0" start="292.0"/>
    </ScalarVariable>
    <!-- 81 -->
    <ScalarVariable name="battery.capacity" valueReference="81" description="Charge capacity (6.5 Ah: about 1.75 kWh at 270 V)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A.s" min="0.0" max="100000000.0" start="23400.0"/>
    </ScalarVariable>
    <!-- 82 -->
    <ScalarVariable name="battery.resistance" valueReference="82" description="Internal resistance" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Ohm" min="0.0" max="100.0" start="0.2"/>
    </ScalarVariable>
    <!-- 83 -->
    <ScalarVariable name="battery.maxDischargeCurrent" valueReference="83" description="Largest discharge current" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="5000.0" start="200.0"/>
    </ScalarVariable>
    <!-- 84 -->
    <ScalarVariable name="battery.maxChargeCurrent" valueReference="84" description="Largest charge current" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="5000.0" start="150.0"/>
    </ScalarVariable>
    <!-- 85 -->
    <ScalarVariable name="battery.maxDischargePower" valueReference="85" description="Largest discharge power at the terminals" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W" min="0.0" max="10000000.0" start="45000.0"/>
    </ScalarVariable>
    <!-- 86 -->
    <ScalarVariable name="battery.maxChargePower" valueReference="86" description="Largest charge power at the terminals" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W" min="0.0" max="10000000.0" start="35000.0"/>
    </ScalarVariable>
    <!-- 87 -->
    <ScalarVariable name="battery.socMin" valueReference="87" description="Lowest usable state of charge: no discharge below it" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.2"/>
    </ScalarVariable>
    <!-- 88 -->
    <ScalarVariable name="battery.socMax" valueReference="88" description="Highest usable state of charge: no charge above it" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.85"/>
    </ScalarVariable>
    <!-- 89 -->
    <ScalarVariable name="battery.socStart" valueReference="89" description="State of charge at the start time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.6"/>
    </ScalarVariable>
    <!-- 90 -->
    <ScalarVariable name="battery.auxiliaryPower" valueReference="90" description="Electrical load of the auxiliaries, drawn from the battery (shed as far as the battery cannot supply it); tunable: a new value takes effect at the next step (an air-conditioning load switched on, or 0 for a key-off soak)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="W" min="0.0" max="100000.0" start="400.0"/>
    </ScalarVariable>
    <!-- 91 -->
    <ScalarVariable name="k0.valve.current[1]" valueReference="91" description="K0 clutch: solenoid current breakpoint 1 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.0"/>
    </ScalarVariable>
    <!-- 92 -->
    <ScalarVariable name="k0.valve.current[2]" valueReference="92" description="K0 clutch: solenoid current breakpoint 2 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.1"/>
    </ScalarVariable>
    <!-- 93 -->
    <ScalarVariable name="k0.valve.current[3]" valueReference="93" description="K0 clutch: solenoid current breakpoint 3 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.325"/>
    </ScalarVariable>
    <!-- 94 -->
    <ScalarVariable name="k0.valve.current[4]" valueReference="94" description="K0 clutch: solenoid current breakpoint 4 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.55"/>
    </ScalarVariable>
    <!-- 95 -->
    <ScalarVariable name="k0.valve.current[5]" valueReference="95" description="K0 clutch: solenoid current breakpoint 5 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.775"/>
    </ScalarVariable>
    <!-- 96 -->
    <ScalarVariable name="k0.valve.current[6]" valueReference="96" description="K0 clutch: solenoid current breakpoint 6 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="1.0"/>
    </ScalarVariable>
    <!-- 97 -->
    <ScalarVariable name="k0.valve.pressure[1]" valueReference="97" description="K0 clutch: applied (valve output) pressure at breakpoint 1 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 98 -->
    <ScalarVariable name="k0.valve.pressure[2]" valueReference="98" description="K0 clutch: applied (valve output) pressure at breakpoint 2 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 99 -->
    <ScalarVariable name="k0.valve.pressure[3]" valueReference="99" description="K0 clutch: applied (valve output) pressure at breakpoint 3 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="437500.0"/>
    </ScalarVariable>
    <!-- 100 -->
    <ScalarVariable name="k0.valve.pressure[4]" valueReference="100" description="K0 clutch: applied (valve output) pressure at breakpoint 4 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="875000.0"/>
    </ScalarVariable>
    <!-- 101 -->
    <ScalarVariable name="k0.valve.pressure[5]" valueReference="101" description="K0 clutch: applied (valve output) pressure at breakpoint 5 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="1312500.0"/>
    </ScalarVariable>
    <!-- 102 -->
    <ScalarVariable name="k0.valve.pressure[6]" valueReference="102" description="K0 clutch: applied (valve output) pressure at breakpoint 6 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="1750000.0"/>
    </ScalarVariable>
    <!-- 103 -->
    <ScalarVariable name="k0.valve.timeConstant" valueReference="103" description="K0 clutch: first-order time constant of the valve pressure response (0: instantaneous)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="1.0" start="0.005"/>
    </ScalarVariable>
    <!-- 104 -->
    <ScalarVariable name="k0.flowConductance" valueReference="104" description="K0 clutch: laminar conductance of valve and feed line, flow = conductance * (applied - chamber pressure)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.Pa)" min="1e-14" max="1e-06" start="2.5e-10"/>
    </ScalarVariable>
    <!-- 105 -->
    <ScalarVariable name="k0.clearanceVolume" valueReference="105" description="K0 clutch: oil volume of lines and gaps that must fill before the piston moves" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" displayUnit="cm3" min="0.0" max="0.001" start="5e-06"/>
    </ScalarVariable>
    <!-- 106 -->
    <ScalarVariable name="k0.pistonArea" valueReference="106" description="K0 clutch: effective hydraulic area of the piston" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" min="1e-05" max="0.1" start="0.00593"/>
    </ScalarVariable>
    <!-- 107 -->
    <ScalarVariable name="k0.actionPointStroke" valueReference="107" description="K0 clutch: piston stroke at which the plates touch (action or kiss point)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0" max="0.05" start="0.0015"/>
    </ScalarVariable>
    <!-- 108 -->
    <ScalarVariable name="k0.maxStroke" valueReference="108" description="K0 clutch: piston stroke at the mechanical end stop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-05" max="0.05" start="0.003"/>
    </ScalarVariable>
    <!-- 109 -->
    <ScalarVariable name="k0.returnSpringPreload" valueReference="109" description="K0 clutch: return spring force at zero stroke" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="100000.0" start="500.0"/>
    </ScalarVariable>
    <!-- 110 -->
    <ScalarVariable name="k0.returnSpringRate" valueReference="110" description="K0 clutch: return spring rate" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="1000000000.0" start="50000.0"/>
    </ScalarVariable>
    <!-- 111 -->
    <ScalarVariable name="k0.plateStiffness" valueReference="111" description="K0 clutch: pseudo-stiffness of the plate pack beyond the action point" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1000.0" max="1000000000000.0" start="20000000.0"/>
    </ScalarVariable>
    <!-- 112 -->
    <ScalarVariable name="k0.pistonDamping" valueReference="112" description="K0 clutch: viscous damping of the piston (force = damping * stroke rate)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="10000000.0" start="2000.0"/>
    </ScalarVariable>
    <!-- 113 -->
    <ScalarVariable name="k0.pistonFriction" valueReference="113" description="K0 clutch: Coulomb friction force of the piston seals" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="100000.0" start="50.0"/>
    </ScalarVariable>
    <!-- 114 -->
    <ScalarVariable name="k0.frictionSurfaces" valueReference="114" description="K0 clutch: number of friction surfaces n in T_c = n p_eff A R mu" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="100" start="8"/>
    </ScalarVariable>
    <!-- 115 -->
    <ScalarVariable name="k0.effectiveRadius" valueReference="115" description="K0 clutch: effective friction radius R of the plates" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="1.0" start="0.075"/>
    </ScalarVariable>
    <!-- 116 -->
    <ScalarVariable name="k0.frictionCoefficient" valueReference="116" description="K0 clutch: kinetic (slipping) friction coefficient mu of the plates" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.12"/>
    </ScalarVariable>
    <!-- 117 -->
    <ScalarVariable name="k0.staticFrictionRatio" valueReference="117" description="K0 clutch: static over kinetic friction coefficient; a locked element holds up to this times the kinetic capacity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1.0" max="3.0" start="1.0"/>
    </ScalarVariable>
    <!-- 118 -->
    <ScalarVariable name="k0.dragCoefficient" valueReference="118" description="K0 clutch: viscous drag torque per slip speed of the open wet clutch" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="10.0" start="0.01"/>
    </ScalarVariable>
    <!-- 119 -->
    <ScalarVariable name="gearbox.pgs1.sunTeeth" valueReference="119" description="Teeth of the PGS1 sun (fixed to the housing); the report's 46 is inconsistent with its ratios, see documentation" causality="parameter" variability="fixed" initial="exact">
      <Integer min="5" max="500" start="29"/>
    </ScalarVariable>
    <!-- 120 -->
    <ScalarVariable name="gearbox.pgs1.ringTeeth" valueReference="120" description="Teeth of the PGS1 ring (driven by the input shaft)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="10" max="1000" start="61"/>
    </ScalarVariable>
    <!-- 121 -->
    <ScalarVariable name="gearbox.ravigneaux.smallSunTeeth" valueReference="121" description="Teeth of the Ravigneaux small sun (double-pinion path)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="5" max="500" start="28"/>
    </ScalarVariable>
    <!-- 122 -->
    <ScalarVariable name="gearbox.ravigneaux.largeSunTeeth" valueReference="122" description="Teeth of the Ravigneaux large sun (single-pinion path)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="5" max="500" start="32"/>
    </ScalarVariable>
    <!-- 123 -->
    <ScalarVariable name="gearbox.ravigneaux.ringTeeth" valueReference="123" description="Teeth of the Ravigneaux ring (the gearbox output)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="10" max="1000" start="67"/>
    </ScalarVariable>
    <!-- 124 -->
    <ScalarVariable name="gearbox.pgs1.meshEfficiency" valueReference="124" description="Basic (carrier-fixed) mesh efficiency of PGS1; 1 is lossless" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.5" max="1.0" start="0.985"/>
    </ScalarVariable>
    <!-- 125 -->
    <ScalarVariable name="gearbox.ravigneaux.meshEfficiency" valueReference="125" description="Basic (carrier-fixed) mesh efficiency of each Ravigneaux path; 1 is lossless" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.5" max="1.0" start="0.98"/>
    </ScalarVariable>
    <!-- 126 -->
    <ScalarVariable name="gearbox.pgs1CarrierInertia" valueReference="126" description="Inertia of the PGS1 carrier with the C2 and C3 drums" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-05" max="10.0" start="0.015"/>
    </ScalarVariable>
    <!-- 127 -->
    <ScalarVariable name="gearbox.ravigneauxCarrierInertia" valueReference="127" description="Inertia of the Ravigneaux carrier with its planets (reduced to the carrier)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-05" max="10.0" start="0.02"/>
    </ScalarVariable>
    <!-- 128 -->
    <ScalarVariable name="gearbox.smallSunInertia" valueReference="128" description="Inertia of the small sun with the C2 hub" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-05" max="10.0" start="0.005"/>
    </ScalarVariable>
    <!-- 129 -->
    <ScalarVariable name="gearbox.largeSunInertia" valueReference="129" description="Inertia of the large sun with the C3 hub and B1 disc carrier" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-05" max="10.0" start="0.008"/>
    </ScalarVariable>
    <!-- 130 -->
    <ScalarVariable name="gearbox.externalValveControl" valueReference="130" description="False: the built-in pressure control runs the shifts; true: the inputs X.solenoidCurrentCommand drive the valves" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 131 -->
    <ScalarVariable name="gearbox.C1.valve.current[1]" valueReference="131" description="Shift element C1: solenoid current breakpoint 1 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.0"/>
    </ScalarVariable>
    <!-- 132 -->
    <ScalarVariable name="gearbox.C1.valve.current[2]" valueReference="132" description="Shift element C1: solenoid current breakpoint 2 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.1"/>
    </ScalarVariable>
    <!-- 133 -->
    <ScalarVariable name="gearbox.C1.valve.current[3]" valueReference="133" description="Shift element C1: solenoid current breakpoint 3 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.325"/>
    </ScalarVariable>
    <!-- 134 -->
    <ScalarVariable name="gearbox.C1.valve.current[4]" valueReference="134" description="Shift element C1: solenoid current breakpoint 4 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.55"/>
    </ScalarVariable>
    <!-- 135 -->
    <ScalarVariable name="gearbox.C1.valve.current[5]" valueReference="135" description="Shift element C1: solenoid current breakpoint 5 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.775"/>
    </ScalarVariable>
    <!-- 136 -->
    <ScalarVariable name="gearbox.C1.valve.current[6]" valueReference="136" description="Shift element C1: solenoid current breakpoint 6 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="1.0"/>
    </ScalarVariable>
    <!-- 137 -->
    <ScalarVariable name="gearbox.C1.valve.pressure[1]" valueReference="137" description="Shift element C1: applied (valve output) pressure at breakpoint 1 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 138 -->
    <ScalarVariable name="gearbox.C1.valve.pressure[2]" valueReference="138" description="Shift element C1: applied (valve output) pressure at breakpoint 2 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 139 -->
    <ScalarVariable name="gearbox.C1.valve.pressure[3]" valueReference="139" description="Shift element C1: applied (valve output) pressure at breakpoint 3 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="437500.0"/>
    </ScalarVariable>
    <!-- 140 -->
    <ScalarVariable name="gearbox.C1.valve.pressure[4]" valueReference="140" description="Shift element C1: applied (valve output) pressure at breakpoint 4 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="875000.0"/>
    </ScalarVariable>
    <!-- 141 -->
    <ScalarVariable name="gearbox.C1.valve.pressure[5]" valueReference="141" description="Shift element C1: applied (valve output) pressure at breakpoint 5 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="1312500.0"/>
    </ScalarVariable>
    <!-- 142 -->
    <ScalarVariable name="gearbox.C1.valve.pressure[6]" valueReference="142" description="Shift element C1: applied (valve output) pressure at breakpoint 6 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="1750000.0"/>
    </ScalarVariable>
    <!-- 143 -->
    <ScalarVariable name="gearbox.C1.valve.timeConstant" valueReference="143" description="Shift element C1: first-order time constant of the valve pressure response (0: instantaneous)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="1.0" start="0.005"/>
    </ScalarVariable>
    <!-- 144 -->
    <ScalarVariable name="gearbox.C1.flowConductance" valueReference="144" description="Shift element C1: laminar conductance of valve and feed line, flow = conductance * (applied - chamber pressure)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.Pa)" min="1e-14" max="1e-06" start="2.5e-10"/>
    </ScalarVariable>
    <!-- 145 -->
    <ScalarVariable name="gearbox.C1.clearanceVolume" valueReference="145" description="Shift element C1: oil volume of lines and gaps that must fill before the piston moves" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" displayUnit="cm3" min="0.0" max="0.001" start="5e-06"/>
    </ScalarVariable>
    <!-- 146 -->
    <ScalarVariable name="gearbox.C1.pistonArea" valueReference="146" description="Shift element C1: effective hydraulic area of the piston" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" min="1e-05" max="0.1" start="0.00593"/>
    </ScalarVariable>
    <!-- 147 -->
    <ScalarVariable name="gearbox.C1.actionPointStroke" valueReference="147" description="Shift element C1: piston stroke at which the plates touch (action or kiss point)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0" max="0.05" start="0.0015"/>
    </ScalarVariable>
    <!-- 148 -->
    <ScalarVariable name="gearbox.C1.maxStroke" valueReference="148" description="Shift element C1: piston stroke at the mechanical end stop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-05" max="0.05" start="0.003"/>
    </ScalarVariable>
    <!-- 149 -->
    <ScalarVariable name="gearbox.C1.returnSpringPreload" valueReference="149" description="Shift element C1: return spring force at zero stroke" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="100000.0" start="500.0"/>
    </ScalarVariable>
    <!-- 150 -->
    <ScalarVariable name="gearbox.C1.returnSpringRate" valueReference="150" description="Shift element C1: return spring rate" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="1000000000.0" start="50000.0"/>
    </ScalarVariable>
    <!-- 151 -->
    <ScalarVariable name="gearbox.C1.plateStiffness" valueReference="151" description="Shift element C1: pseudo-stiffness of the plate pack beyond the action point" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1000.0" max="1000000000000.0" start="20000000.0"/>
    </ScalarVariable>
    <!-- 152 -->
    <ScalarVariable name="gearbox.C1.pistonDamping" valueReference="152" description="Shift element C1: viscous damping of the piston (force = damping * stroke rate)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="10000000.0" start="2000.0"/>
    </ScalarVariable>
    <!-- 153 -->
    <ScalarVariable name="gearbox.C1.pistonFriction" valueReference="153" description="Shift element C1: Coulomb friction force of the piston seals" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="100000.0" start="50.0"/>
    </ScalarVariable>
    <!-- 154 -->
    <ScalarVariable name="gearbox.C1.frictionSurfaces" valueReference="154" description="Shift element C1: number of friction surfaces n in T_c = n p_eff A R mu" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="100" start="10"/>
    </ScalarVariable>
    <!-- 155 -->
    <ScalarVariable name="gearbox.C1.effectiveRadius" valueReference="155" description="Shift element C1: effective friction radius R of the plates" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="1.0" start="0.1"/>
    </ScalarVariable>
    <!-- 156 -->
    <ScalarVariable name="gearbox.C1.frictionCoefficient" valueReference="156" description="Shift element C1: kinetic (slipping) friction coefficient mu of the plates" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.12"/>
    </ScalarVariable>
    <!-- 157 -->
    <ScalarVariable name="gearbox.C1.staticFrictionRatio" valueReference="157" description="Shift element C1: static over kinetic friction coefficient; a locked element holds up to this times the kinetic capacity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1.0" max="3.0" start="1.0"/>
    </ScalarVariable>
    <!-- 158 -->
    <ScalarVariable name="gearbox.C1.dragCoefficient" valueReference="158" description="Shift element C1: viscous drag torque per slip speed of the open wet element" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="10.0" start="0.01"/>
    </ScalarVariable>
    <!-- 159 -->
    <ScalarVariable name="gearbox.C2.valve.current[1]" valueReference="159" description="Shift element C2: solenoid current breakpoint 1 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.0"/>
    </ScalarVariable>
    <!-- 160 -->
    <ScalarVariable name="gearbox.C2.valve.current[2]" valueReference="160" description="Shift element C2: solenoid current breakpoint 2 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.1"/>
    </ScalarVariable>
    <!-- 161 -->
    <ScalarVariable name="gearbox.C2.valve.current[3]" valueReference="161" description="Shift element C2: solenoid current breakpoint 3 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.325"/>
    </ScalarVariable>
    <!-- 162 -->
    <ScalarVariable name="gearbox.C2.valve.current[4]" valueReference="162" description="Shift element C2: solenoid current breakpoint 4 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.55"/>
    </ScalarVariable>
    <!-- 163 -->
    <ScalarVariable name="gearbox.C2.valve.current[5]" valueReference="163" description="Shift element C2: solenoid current breakpoint 5 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.775"/>
    </ScalarVariable>
    <!-- 164 -->
    <ScalarVariable name="gearbox.C2.valve.current[6]" valueReference="164" description="Shift element C2: solenoid current breakpoint 6 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="1.0"/>
    </ScalarVariable>
    <!-- 165 -->
    <ScalarVariable name="gearbox.C2.valve.pressure[1]" valueReference="165" description="Shift element C2: applied (valve output) pressure at breakpoint 1 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 166 -->
    <ScalarVariable name="gearbox.C2.valve.pressure[2]" valueReference="166" description="Shift element C2: applied (valve output) pressure at breakpoint 2 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 167 -->
    <ScalarVariable name="gearbox.C2.valve.pressure[3]" valueReference="167" description="Shift element C2: applied (valve output) pressure at breakpoint 3 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="437500.0"/>
    </ScalarVariable>
    <!-- 168 -->
    <ScalarVariable name="gearbox.C2.valve.pressure[4]" valueReference="168" description="Shift element C2: applied (valve output) pressure at breakpoint 4 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="875000.0"/>
    </ScalarVariable>
    <!-- 169 -->
    <ScalarVariable name="gearbox.C2.valve.pressure[5]" valueReference="169" description="Shift element C2: applied (valve output) pressure at breakpoint 5 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="1312500.0"/>
    </ScalarVariable>
    <!-- 170 -->
    <ScalarVariable name="gearbox.C2.valve.pressure[6]" valueReference="170" description="Shift element C2: applied (valve output) pressure at breakpoint 6 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="1750000.0"/>
    </ScalarVariable>
    <!-- 171 -->
    <ScalarVariable name="gearbox.C2.valve.timeConstant" valueReference="171" description="Shift element C2: first-order time constant of the valve pressure response (0: instantaneous)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="1.0" start="0.005"/>
    </ScalarVariable>
    <!-- 172 -->
    <ScalarVariable name="gearbox.C2.flowConductance" valueReference="172" description="Shift element C2: laminar conductance of valve and feed line, flow = conductance * (applied - chamber pressure)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.Pa)" min="1e-14" max="1e-06" start="2.5e-10"/>
    </ScalarVariable>
    <!-- 173 -->
    <ScalarVariable name="gearbox.C2.clearanceVolume" valueReference="173" description="Shift element C2: oil volume of lines and gaps that must fill before the piston moves" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" displayUnit="cm3" min="0.0" max="0.001" start="5e-06"/>
    </ScalarVariable>
    <!-- 174 -->
    <ScalarVariable name="gearbox.C2.pistonArea" valueReference="174" description="Shift element C2: effective hydraulic area of the piston" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" min="1e-05" max="0.1" start="0.00593"/>
    </ScalarVariable>
    <!-- 175 -->
    <ScalarVariable name="gearbox.C2.actionPointStroke" valueReference="175" description="Shift element C2: piston stroke at which the plates touch (action or kiss point)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0" max="0.05" start="0.0015"/>
    </ScalarVariable>
    <!-- 176 -->
    <ScalarVariable name="gearbox.C2.maxStroke" valueReference="176" description="Shift element C2: piston stroke at the mechanical end stop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-05" max="0.05" start="0.003"/>
    </ScalarVariable>
    <!-- 177 -->
    <ScalarVariable name="gearbox.C2.returnSpringPreload" valueReference="177" description="Shift element C2: return spring force at zero stroke" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="100000.0" start="500.0"/>
    </ScalarVariable>
    <!-- 178 -->
    <ScalarVariable name="gearbox.C2.returnSpringRate" valueReference="178" description="Shift element C2: return spring rate" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="1000000000.0" start="50000.0"/>
    </ScalarVariable>
    <!-- 179 -->
    <ScalarVariable name="gearbox.C2.plateStiffness" valueReference="179" description="Shift element C2: pseudo-stiffness of the plate pack beyond the action point" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1000.0" max="1000000000000.0" start="20000000.0"/>
    </ScalarVariable>
    <!-- 180 -->
    <ScalarVariable name="gearbox.C2.pistonDamping" valueReference="180" description="Shift element C2: viscous damping of the piston (force = damping * stroke rate)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="10000000.0" start="2000.0"/>
    </ScalarVariable>
    <!-- 181 -->
    <ScalarVariable name="gearbox.C2.pistonFriction" valueReference="181" description="Shift element C2: Coulomb friction force of the piston seals" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="100000.0" start="50.0"/>
    </ScalarVariable>
    <!-- 182 -->
    <ScalarVariable name="gearbox.C2.frictionSurfaces" valueReference="182" description="Shift element C2: number of friction surfaces n in T_c = n p_eff A R mu" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="100" start="12"/>
    </ScalarVariable>
    <!-- 183 -->
    <ScalarVariable name="gearbox.C2.effectiveRadius" valueReference="183" description="Shift element C2: effective friction radius R of the plates" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="1.0" start="0.095"/>
    </ScalarVariable>
    <!-- 184 -->
    <ScalarVariable name="gearbox.C2.frictionCoefficient" valueReference="184" description="Shift element C2: kinetic (slipping) friction coefficient mu of the plates" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.12"/>
    </ScalarVariable>
    <!-- 185 -->
    <ScalarVariable name="gearbox.C2.staticFrictionRatio" valueReference="185" description="Shift element C2: static over kinetic friction coefficient; a locked element holds up to this times the kinetic capacity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1.0" max="3.0" start="1.0"/>
    </ScalarVariable>
    <!-- 186 -->
    <ScalarVariable name="gearbox.C2.dragCoefficient" valueReference="186" description="Shift element C2: viscous drag torque per slip speed of the open wet element" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="10.0" start="0.01"/>
    </ScalarVariable>
    <!-- 187 -->
    <ScalarVariable name="gearbox.C3.valve.current[1]" valueReference="187" description="Shift element C3: solenoid current breakpoint 1 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.0"/>
    </ScalarVariable>
    <!-- 188 -->
    <ScalarVariable name="gearbox.C3.valve.current[2]" valueReference="188" description="Shift element C3: solenoid current breakpoint 2 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.1"/>
    </ScalarVariable>
    <!-- 189 -->
    <ScalarVariable name="gearbox.C3.valve.current[3]" valueReference="189" description="Shift element C3: solenoid current breakpoint 3 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.325"/>
    </ScalarVariable>
    <!-- 190 -->
    <ScalarVariable name="gearbox.C3.valve.current[4]" valueReference="190" description="Shift element C3: solenoid current breakpoint 4 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.55"/>
    </ScalarVariable>
    <!-- 191 -->
    <ScalarVariable name="gearbox.C3.valve.current[5]" valueReference="191" description="Shift element C3: solenoid current breakpoint 5 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.775"/>
    </ScalarVariable>
    <!-- 192 -->
    <ScalarVariable name="gearbox.C3.valve.current[6]" valueReference="192" description="Shift element C3: solenoid current breakpoint 6 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="1.0"/>
    </ScalarVariable>
    <!-- 193 -->
    <ScalarVariable name="gearbox.C3.valve.pressure[1]" valueReference="193" description="Shift element C3: applied (valve output) pressure at breakpoint 1 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 194 -->
    <ScalarVariable name="gearbox.C3.valve.pressure[2]" valueReference="194" description="Shift element C3: applied (valve output) pressure at breakpoint 2 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 195 -->
    <ScalarVariable name="gearbox.C3.valve.pressure[3]" valueReference="195" description="Shift element C3: applied (valve output) pressure at breakpoint 3 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="437500.0"/>
    </ScalarVariable>
    <!-- 196 -->
    <ScalarVariable name="gearbox.C3.valve.pressure[4]" valueReference="196" description="Shift element C3: applied (valve output) pressure at breakpoint 4 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="875000.0"/>
    </ScalarVariable>
    <!-- 197 -->
    <ScalarVariable name="gearbox.C3.valve.pressure[5]" valueReference="197" description="Shift element C3: applied (valve output) pressure at breakpoint 5 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="1312500.0"/>
    </ScalarVariable>
    <!-- 198 -->
    <ScalarVariable name="gearbox.C3.valve.pressure[6]" valueReference="198" description="Shift element C3: applied (valve output) pressure at breakpoint 6 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="1750000.0"/>
    </ScalarVariable>
    <!-- 199 -->
    <ScalarVariable name="gearbox.C3.valve.timeConstant" valueReference="199" description="Shift element C3: first-order time constant of the valve pressure response (0: instantaneous)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="1.0" start="0.005"/>
    </ScalarVariable>
    <!-- 200 -->
    <ScalarVariable name="gearbox.C3.flowConductance" valueReference="200" description="Shift element C3: laminar conductance of valve and feed line, flow = conductance * (applied - chamber pressure)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.Pa)" min="1e-14" max="1e-06" start="2.5e-10"/>
    </ScalarVariable>
    <!-- 201 -->
    <ScalarVariable name="gearbox.C3.clearanceVolume" valueReference="201" description="Shift element C3: oil volume of lines and gaps that must fill before the piston moves" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" displayUnit="cm3" min="0.0" max="0.001" start="5e-06"/>
    </ScalarVariable>
    <!-- 202 -->
    <ScalarVariable name="gearbox.C3.pistonArea" valueReference="202" description="Shift element C3: effective hydraulic area of the piston" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" min="1e-05" max="0.1" start="0.00593"/>
    </ScalarVariable>
    <!-- 203 -->
    <ScalarVariable name="gearbox.C3.actionPointStroke" valueReference="203" description="Shift element C3: piston stroke at which the plates touch (action or kiss point)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0" max="0.05" start="0.0015"/>
    </ScalarVariable>
    <!-- 204 -->
    <ScalarVariable name="gearbox.C3.maxStroke" valueReference="204" description="Shift element C3: piston stroke at the mechanical end stop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-05" max="0.05" start="0.003"/>
    </ScalarVariable>
    <!-- 205 -->
    <ScalarVariable name="gearbox.C3.returnSpringPreload" valueReference="205" description="Shift element C3: return spring force at zero stroke" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="100000.0" start="500.0"/>
    </ScalarVariable>
    <!-- 206 -->
    <ScalarVariable name="gearbox.C3.returnSpringRate" valueReference="206" description="Shift element C3: return spring rate" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="1000000000.0" start="50000.0"/>
    </ScalarVariable>
    <!-- 207 -->
    <ScalarVariable name="gearbox.C3.plateStiffness" valueReference="207" description="Shift element C3: pseudo-stiffness of the plate pack beyond the action point" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1000.0" max="1000000000000.0" start="20000000.0"/>
    </ScalarVariable>
    <!-- 208 -->
    <ScalarVariable name="gearbox.C3.pistonDamping" valueReference="208" description="Shift element C3: viscous damping of the piston (force = damping * stroke rate)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="10000000.0" start="2000.0"/>
    </ScalarVariable>
    <!-- 209 -->
    <ScalarVariable name="gearbox.C3.pistonFriction" valueReference="209" description="Shift element C3: Coulomb friction force of the piston seals" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="100000.0" start="50.0"/>
    </ScalarVariable>
    <!-- 210 -->
    <ScalarVariable name="gearbox.C3.frictionSurfaces" valueReference="210" description="Shift element C3: number of friction surfaces n in T_c = n p_eff A R mu" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="100" start="12"/>
    </ScalarVariable>
    <!-- 211 -->
    <ScalarVariable name="gearbox.C3.effectiveRadius" valueReference="211" description="Shift element C3: effective friction radius R of the plates" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="1.0" start="0.095"/>
    </ScalarVariable>
    <!-- 212 -->
    <ScalarVariable name="gearbox.C3.frictionCoefficient" valueReference="212" description="Shift element C3: kinetic (slipping) friction coefficient mu of the plates" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.12"/>
    </ScalarVariable>
    <!-- 213 -->
    <ScalarVariable name="gearbox.C3.staticFrictionRatio" valueReference="213" description="Shift element C3: static over kinetic friction coefficient; a locked element holds up to this times the kinetic capacity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1.0" max="3.0" start="1.0"/>
    </ScalarVariable>
    <!-- 214 -->
    <ScalarVariable name="gearbox.C3.dragCoefficient" valueReference="214" description="Shift element C3: viscous drag torque per slip speed of the open wet element" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="10.0" start="0.01"/>
    </ScalarVariable>
    <!-- 215 -->
    <ScalarVariable name="gearbox.B1.valve.current[1]" valueReference="215" description="Shift element B1: solenoid current breakpoint 1 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.0"/>
    </ScalarVariable>
    <!-- 216 -->
    <ScalarVariable name="gearbox.B1.valve.current[2]" valueReference="216" description="Shift element B1: solenoid current breakpoint 2 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.1"/>
    </ScalarVariable>
    <!-- 217 -->
    <ScalarVariable name="gearbox.B1.valve.current[3]" valueReference="217" description="Shift element B1: solenoid current breakpoint 3 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.325"/>
    </ScalarVariable>
    <!-- 218 -->
    <ScalarVariable name="gearbox.B1.valve.current[4]" valueReference="218" description="Shift element B1: solenoid current breakpoint 4 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.55"/>
    </ScalarVariable>
    <!-- 219 -->
    <ScalarVariable name="gearbox.B1.valve.current[5]" valueReference="219" description="Shift element B1: solenoid current breakpoint 5 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.775"/>
    </ScalarVariable>
    <!-- 220 -->
    <ScalarVariable name="gearbox.B1.valve.current[6]" valueReference="220" description="Shift element B1: solenoid current breakpoint 6 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="1.0"/>
    </ScalarVariable>
    <!-- 221 -->
    <ScalarVariable name="gearbox.B1.valve.pressure[1]" valueReference="221" description="Shift element B1: applied (valve output) pressure at breakpoint 1 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 222 -->
    <ScalarVariable name="gearbox.B1.valve.pressure[2]" valueReference="222" description="Shift element B1: applied (valve output) pressure at breakpoint 2 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 223 -->
    <ScalarVariable name="gearbox.B1.valve.pressure[3]" valueReference="223" description="Shift element B1: applied (valve output) pressure at breakpoint 3 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="437500.0"/>
    </ScalarVariable>
    <!-- 224 -->
    <ScalarVariable name="gearbox.B1.valve.pressure[4]" valueReference="224" description="Shift element B1: applied (valve output) pressure at breakpoint 4 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="875000.0"/>
    </ScalarVariable>
    <!-- 225 -->
    <ScalarVariable name="gearbox.B1.valve.pressure[5]" valueReference="225" description="Shift element B1: applied (valve output) pressure at breakpoint 5 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="1312500.0"/>
    </ScalarVariable>
    <!-- 226 -->
    <ScalarVariable name="gearbox.B1.valve.pressure[6]" valueReference="226" description="Shift element B1: applied (valve output) pressure at breakpoint 6 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="1750000.0"/>
    </ScalarVariable>
    <!-- 227 -->
    <ScalarVariable name="gearbox.B1.valve.timeConstant" valueReference="227" description="Shift element B1: first-order time constant of the valve pressure response (0: instantaneous)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="1.0" start="0.005"/>
    </ScalarVariable>
    <!-- 228 -->
    <ScalarVariable name="gearbox.B1.flowConductance" valueReference="228" description="Shift element B1: laminar conductance of valve and feed line, flow = conductance * (applied - chamber pressure)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.Pa)" min="1e-14" max="1e-06" start="2.5e-10"/>
    </ScalarVariable>
    <!-- 229 -->
    <ScalarVariable name="gearbox.B1.clearanceVolume" valueReference="229" description="Shift element B1: oil volume of lines and gaps that must fill before the piston moves" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" displayUnit="cm3" min="0.0" max="0.001" start="5e-06"/>
    </ScalarVariable>
    <!-- 230 -->
    <ScalarVariable name="gearbox.B1.pistonArea" valueReference="230" description="Shift element B1: effective hydraulic area of the piston" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" min="1e-05" max="0.1" start="0.00593"/>
    </ScalarVariable>
    <!-- 231 -->
    <ScalarVariable name="gearbox.B1.actionPointStroke" valueReference="231" description="Shift element B1: piston stroke at which the plates touch (action or kiss point)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0" max="0.05" start="0.0015"/>
    </ScalarVariable>
    <!-- 232 -->
    <ScalarVariable name="gearbox.B1.maxStroke" valueReference="232" description="Shift element B1: piston stroke at the mechanical end stop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-05" max="0.05" start="0.003"/>
    </ScalarVariable>
    <!-- 233 -->
    <ScalarVariable name="gearbox.B1.returnSpringPreload" valueReference="233" description="Shift element B1: return spring force at zero stroke" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="100000.0" start="500.0"/>
    </ScalarVariable>
    <!-- 234 -->
    <ScalarVariable name="gearbox.B1.returnSpringRate" valueReference="234" description="Shift element B1: return spring rate" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="1000000000.0" start="50000.0"/>
    </ScalarVariable>
    <!-- 235 -->
    <ScalarVariable name="gearbox.B1.plateStiffness" valueReference="235" description="Shift element B1: pseudo-stiffness of the plate pack beyond the action point" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1000.0" max="1000000000000.0" start="20000000.0"/>
    </ScalarVariable>
    <!-- 236 -->
    <ScalarVariable name="gearbox.B1.pistonDamping" valueReference="236" description="Shift element B1: viscous damping of the piston (force = damping * stroke rate)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="10000000.0" start="2000.0"/>
    </ScalarVariable>
    <!-- 237 -->
    <ScalarVariable name="gearbox.B1.pistonFriction" valueReference="237" description="Shift element B1: Coulomb friction force of the piston seals" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="100000.0" start="50.0"/>
    </ScalarVariable>
    <!-- 238 -->
    <ScalarVariable name="gearbox.B1.frictionSurfaces" valueReference="238" description="Shift element B1: number of friction surfaces n in T_c = n p_eff A R mu" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="100" start="6"/>
    </ScalarVariable>
    <!-- 239 -->
    <ScalarVariable name="gearbox.B1.effectiveRadius" valueReference="239" description="Shift element B1: effective friction radius R of the plates" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="1.0" start="0.085"/>
    </ScalarVariable>
    <!-- 240 -->
    <ScalarVariable name="gearbox.B1.frictionCoefficient" valueReference="240" description="Shift element B1: kinetic (slipping) friction coefficient mu of the plates" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.12"/>
    </ScalarVariable>
    <!-- 241 -->
    <ScalarVariable name="gearbox.B1.staticFrictionRatio" valueReference="241" description="Shift element B1: static over kinetic friction coefficient; a locked element holds up to this times the kinetic capacity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1.0" max="3.0" start="1.0"/>
    </ScalarVariable>
    <!-- 242 -->
    <ScalarVariable name="gearbox.B1.dragCoefficient" valueReference="242" description="Shift element B1: viscous drag torque per slip speed of the open wet element" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="10.0" start="0.01"/>
    </ScalarVariable>
    <!-- 243 -->
    <ScalarVariable name="gearbox.B2.valve.current[1]" valueReference="243" description="Shift element B2: solenoid current breakpoint 1 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.0"/>
    </ScalarVariable>
    <!-- 244 -->
    <ScalarVariable name="gearbox.B2.valve.current[2]" valueReference="244" description="Shift element B2: solenoid current breakpoint 2 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.1"/>
    </ScalarVariable>
    <!-- 245 -->
    <ScalarVariable name="gearbox.B2.valve.current[3]" valueReference="245" description="Shift element B2: solenoid current breakpoint 3 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.325"/>
    </ScalarVariable>
    <!-- 246 -->
    <ScalarVariable name="gearbox.B2.valve.current[4]" valueReference="246" description="Shift element B2: solenoid current breakpoint 4 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.55"/>
    </ScalarVariable>
    <!-- 247 -->
    <ScalarVariable name="gearbox.B2.valve.current[5]" valueReference="247" description="Shift element B2: solenoid current breakpoint 5 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.775"/>
    </ScalarVariable>
    <!-- 248 -->
    <ScalarVariable name="gearbox.B2.valve.current[6]" valueReference="248" description="Shift element B2: solenoid current breakpoint 6 of the current-to-pressure table (strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="1.0"/>
    </ScalarVariable>
    <!-- 249 -->
    <ScalarVariable name="gearbox.B2.valve.pressure[1]" valueReference="249" description="Shift element B2: applied (valve output) pressure at breakpoint 1 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 250 -->
    <ScalarVariable name="gearbox.B2.valve.pressure[2]" valueReference="250" description="Shift element B2: applied (valve output) pressure at breakpoint 2 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 251 -->
    <ScalarVariable name="gearbox.B2.valve.pressure[3]" valueReference="251" description="Shift element B2: applied (valve output) pressure at breakpoint 3 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="437500.0"/>
    </ScalarVariable>
    <!-- 252 -->
    <ScalarVariable name="gearbox.B2.valve.pressure[4]" valueReference="252" description="Shift element B2: applied (valve output) pressure at breakpoint 4 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="875000.0"/>
    </ScalarVariable>
    <!-- 253 -->
    <ScalarVariable name="gearbox.B2.valve.pressure[5]" valueReference="253" description="Shift element B2: applied (valve output) pressure at breakpoint 5 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="1312500.0"/>
    </ScalarVariable>
    <!-- 254 -->
    <ScalarVariable name="gearbox.B2.valve.pressure[6]" valueReference="254" description="Shift element B2: applied (valve output) pressure at breakpoint 6 of the current-to-pressure table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="5000000.0" start="1750000.0"/>
    </ScalarVariable>
    <!-- 255 -->
    <ScalarVariable name="gearbox.B2.valve.timeConstant" valueReference="255" description="Shift element B2: first-order time constant of the valve pressure response (0: instantaneous)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="1.0" start="0.005"/>
    </ScalarVariable>
    <!-- 256 -->
    <ScalarVariable name="gearbox.B2.flowConductance" valueReference="256" description="Shift element B2: laminar conductance of valve and feed line, flow = conductance * (applied - chamber pressure)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.Pa)" min="1e-14" max="1e-06" start="2.5e-10"/>
    </ScalarVariable>
    <!-- 257 -->
    <ScalarVariable name="gearbox.B2.clearanceVolume" valueReference="257" description="Shift element B2: oil volume of lines and gaps that must fill before the piston moves" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" displayUnit="cm3" min="0.0" max="0.001" start="5e-06"/>
    </ScalarVariable>
    <!-- 258 -->
    <ScalarVariable name="gearbox.B2.pistonArea" valueReference="258" description="Shift element B2: effective hydraulic area of the piston" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" min="1e-05" max="0.1" start="0.00593"/>
    </ScalarVariable>
    <!-- 259 -->
    <ScalarVariable name="gearbox.B2.actionPointStroke" valueReference="259" description="Shift element B2: piston stroke at which the plates touch (action or kiss point)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0" max="0.05" start="0.0015"/>
    </ScalarVariable>
    <!-- 260 -->
    <ScalarVariable name="gearbox.B2.maxStroke" valueReference="260" description="Shift element B2: piston stroke at the mechanical end stop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-05" max="0.05" start="0.003"/>
    </ScalarVariable>
    <!-- 261 -->
    <ScalarVariable name="gearbox.B2.returnSpringPreload" valueReference="261" description="Shift element B2: return spring force at zero stroke" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="100000.0" start="500.0"/>
    </ScalarVariable>
    <!-- 262 -->
    <ScalarVariable name="gearbox.B2.returnSpringRate" valueReference="262" description="Shift element B2: return spring rate" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="1000000000.0" start="50000.0"/>
    </ScalarVariable>
    <!-- 263 -->
    <ScalarVariable name="gearbox.B2.plateStiffness" valueReference="263" description="Shift element B2: pseudo-stiffness of the plate pack beyond the action point" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1000.0" max="1000000000000.0" start="20000000.0"/>
    </ScalarVariable>
    <!-- 264 -->
    <ScalarVariable name="gearbox.B2.pistonDamping" valueReference="264" description="Shift element B2: viscous damping of the piston (force = damping * stroke rate)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="10000000.0" start="2000.0"/>
    </ScalarVariable>
    <!-- 265 -->
    <ScalarVariable name="gearbox.B2.pistonFriction" valueReference="265" description="Shift element B2: Coulomb friction force of the piston seals" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="100000.0" start="50.0"/>
    </ScalarVariable>
    <!-- 266 -->
    <ScalarVariable name="gearbox.B2.frictionSurfaces" valueReference="266" description="Shift element B2: number of friction surfaces n in T_c = n p_eff A R mu" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="100" start="14"/>
    </ScalarVariable>
    <!-- 267 -->
    <ScalarVariable name="gearbox.B2.effectiveRadius" valueReference="267" description="Shift element B2: effective friction radius R of the plates" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="1.0" start="0.13"/>
    </ScalarVariable>
    <!-- 268 -->
    <ScalarVariable name="gearbox.B2.frictionCoefficient" valueReference="268" description="Shift element B2: kinetic (slipping) friction coefficient mu of the plates" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.12"/>
    </ScalarVariable>
    <!-- 269 -->
    <ScalarVariable name="gearbox.B2.staticFrictionRatio" valueReference="269" description="Shift element B2: static over kinetic friction coefficient; a locked element holds up to this times the kinetic capacity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1.0" max="3.0" start="1.0"/>
    </ScalarVariable>
    <!-- 270 -->
    <ScalarVariable name="gearbox.B2.dragCoefficient" valueReference="270" description="Shift element B2: viscous drag torque per slip speed of the open wet element" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="10.0" start="0.01"/>
    </ScalarVariable>
    <!-- 271 -->
    <ScalarVariable name="gearbox.shift.holdCurrent" valueReference="271" description="Current of an engaged element outside shifts (full pressure) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="1.0"/>
    </ScalarVariable>
    <!-- 272 -->
    <ScalarVariable name="gearbox.shift.fillPulseCurrent" valueReference="272" description="Fill phase: current of the pulse that fills the oncoming element (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="1.0"/>
    </ScalarVariable>
    <!-- 273 -->
    <ScalarVariable name="gearbox.shift.fillPulseTime" valueReference="273" description="Fill phase: length of the fill pulse (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0.0" max="1.0" start="0.033"/>
    </ScalarVariable>
    <!-- 274 -->
    <ScalarVariable name="gearbox.shift.fillHoldCurrent" valueReference="274" description="Fill phase: current held after the pulse, just above the kiss point (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="A" min="0.0" max="2.0" start="0.17"/>
    </ScalarVariable>
    <!-- 275 -->
    <ScalarVariable name="gearbox.shift.fillHoldTime" valueReference="275" description="Fill phase: longest time the fill-hold current is held after the pulse when no fill is detected (shift.fillDetectionPressure) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0.0" max="2.0" start="0.08"/>
    </ScalarVariable>
    <!-- 276 -->
    <ScalarVariable name="gearbox.shift.torquePhaseTime" valueReference="276" description="Torque phase: time over which the oncoming element takes over the load and the off-going one is released (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0.001" max="5.0" start="0.15"/>
    </ScalarVariable>
    <!-- 277 -->
    <ScalarVariable name="gearbox.shift.torqueMargin" valueReference="277" description="Torque phase: oncoming capacity at its end, as a fraction above the torque it must carry in the new gear (a coast downshift's handover rises to a quarter of it half-way and ends at the load itself: there an element short of the load only lets the input lag, while in an upshift the engine would flare) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="0.0" max="5.0" start="0.2"/>
    </ScalarVariable>
    <!-- 278 -->
    <ScalarVariable name="gearbox.shift.inertiaPhaseMargin" valueReference="278" description="Inertia phase of upshifts and coast downshifts: feedforward of the oncoming element at the steepest point of the speed trajectory, as a fraction of the reference torque (the speed controller adds its correction) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="0.0" max="10.0" start="0.6"/>
    </ScalarVariable>
    <!-- 279 -->
    <ScalarVariable name="gearbox.shift.inertiaPhaseTimeout" valueReference="279" description="Inertia phase: longest time before the control ends the phase anyway (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0.01" max="10.0" start="1.5"/>
    </ScalarVariable>
    <!-- 280 -->
    <ScalarVariable name="gearbox.shift.endTime" valueReference="280" description="End phase: ramp of the oncoming element to the hold current (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0.001" max="5.0" start="0.03"/>
    </ScalarVariable>
    <!-- 281 -->
    <ScalarVariable name="gearbox.shift.torqueReductionFraction" valueReference="281" description="Inertia phase of upshifts: engine torque reduction asked, as a fraction of the input torque at shift start (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.4"/>
    </ScalarVariable>
    <!-- 282 -->
    <ScalarVariable name="gearbox.shift.minReferenceTorque" valueReference="282" description="Smallest input torque the pressure control assumes (light-load shifts) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m" min="0.0" max="10000.0" start="30.0"/>
    </ScalarVariable>
    <!-- 283 -->
    <ScalarVariable name="gearbox.shift.downshiftSlipFraction" valueReference="283" description="Power-on downshifts: off-going capacity at the steepest point of the speed trajectory (feedforward), as a fraction of its share of the reference torque (the speed controller adds its correction) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.7"/>
    </ScalarVariable>
    <!-- 284 -->
    <ScalarVariable name="gearbox.shift.powerOnThreshold" valueReference="284" description="Input torque above which a downshift is treated as power-on (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m" min="0.0" max="10000.0" start="10.0"/>
    </ScalarVariable>
    <!-- 285 -->
    <ScalarVariable name="gearbox.shift.syncSpeedTolerance" valueReference="285" description="Slip speed of the oncoming element below which it counts as synchronized (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0.001" max="100.0" start="3.0"/>
    </ScalarVariable>
    <!-- 286 -->
    <ScalarVariable name="gearbox.shift.jerkFilterTimeConstant" valueReference="286" description="Time constant of the output-torque filter used for the shift jerk (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0.0001" max="1.0" start="0.01"/>
    </ScalarVariable>
    <!-- 287 -->
    <ScalarVariable name="gearbox.shift.tieUpCapacityRatio" valueReference="287" description="An element counts as engaged for tie-up detection when locked or slipping with more than this fraction of its full capacity (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.5"/>
    </ScalarVariable>
    <!-- 288 -->
    <ScalarVariable name="maxInternalStep" valueReference="288" description="Largest internal integration step; communication steps are split into sub-steps no longer than this" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-07" max="0.1" start="0.001"/>
    </ScalarVariable>
    <!-- 289 -->
    <ScalarVariable name="vehicleSpeed" valueReference="289" description="Vehicle speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <!-- 290 -->
    <ScalarVariable name="vehicleAcceleration" valueReference="290" description="Vehicle acceleration, the mean over the last internal step (its speed change over the step)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 291 -->
    <ScalarVariable name="distance" valueReference="291" description="Distance travelled since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 292 -->
    <ScalarVariable name="wheelSpeed" valueReference="292" description="Wheel speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- 293 -->
    <ScalarVariable name="iceSpeed" valueReference="293" description="Engine (crankshaft) speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- 294 -->
    <ScalarVariable name="mgSpeed" valueReference="294" description="Motor-generator speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- 295 -->
    <ScalarVariable name="gearboxInputSpeed" valueReference="295" description="Gearbox input shaft speed (carrier of the input planetary set)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- 296 -->
    <ScalarVariable name="gearboxOutputSpeed" valueReference="296" description="Gearbox output shaft speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- 297 -->
    <ScalarVariable name="gear" valueReference="297" description="Engaged gear (as the Gearbox FMU)" causality="output" variability="discrete" initial="calculated">
      <Integer />
    </ScalarVariable>
    <!-- 298 -->
    <ScalarVariable name="shiftActive" valueReference="298" description="True while the built-in pressure control runs a shift" causality="output" variability="discrete" initial="calculated">
      <Boolean />
    </ScalarVariable>
    <!-- 299 -->
    <ScalarVariable name="shiftPhase" valueReference="299" description="Phase of the running shift: 0 none, 1 fill, 2 torque, 3 inertia, 4 end" causality="output" variability="discrete" initial="calculated">
      <Integer />
    </ScalarVariable>
    <!-- 300 -->
    <ScalarVariable name="torqueReductionRequest" valueReference="300" description="Engine torque reduction asked by the gearbox during the inertia phase of a power-on upshift (the torque increase a coast downshift or a kickdown asks, gearbox.shift.inertiaCoastDownshiftAssist and gearbox.shift.downshiftAssistRatio, goes to the MG within the plant, added to mgTorqueRequest, and is not output here)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 301 -->
    <ScalarVariable name="tieUp" valueReference="301" description="True while engaged gearbox elements cannot turn together" causality="output" variability="discrete" initial="calculated">
      <Boolean />
    </ScalarVariable>
    <!-- 302 -->
    <ScalarVariable name="k0Locked" valueReference="302" description="True while the K0 clutch is locked (the input planetary set turns as one block)" causality="output" variability="discrete" initial="calculated">
      <Boolean />
    </ScalarVariable>
    <!-- 303 -->
    <ScalarVariable name="k0Capacity" valueReference="303" description="Kinetic torque capacity of K0" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 304 -->
    <ScalarVariable name="iceRunning" valueReference="304" description="True while the engine runs (fired and not stalled)" causality="output" variability="discrete" initial="calculated">
      <Boolean />
    </ScalarVariable>
    <!-- 305 -->
    <ScalarVariable name="iceTorque" valueReference="305" description="Net engine torque at the crankshaft (negative: friction and pumping when off or in fuel cut)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 306 -->
    <ScalarVariable name="iceTorqueMax" valueReference="306" description="Largest net torque the engine can give now (0 when not running)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 307 -->
    <ScalarVariable name="mgTorque" valueReference="307" description="Motor-generator torque on its shaft" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 308 -->
    <ScalarVariable name="mgTorqueMax" valueReference="308" description="Largest MG torque available now (machine and battery limits)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 309 -->
    <ScalarVariable name="mgTorqueMin" valueReference="309" description="Smallest (most negative) MG torque available now (machine and battery limits)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 310 -->
    <ScalarVariable name="mgTorqueLimited" valueReference="310" description="True while the MG torque request is cut to its limits" causality="output" variability="discrete" initial="calculated">
      <Boolean />
    </ScalarVariable>
    <!-- 311 -->
    <ScalarVariable name="mgElectricPower" valueReference="311" description="Electrical power the MG draws (negative when generating)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- 312 -->
    <ScalarVariable name="soc" valueReference="312" description="Battery state of charge" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 313 -->
    <ScalarVariable name="batteryVoltage" valueReference="313" description="Battery terminal voltage" causality="output" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- 314 -->
    <ScalarVariable name="batteryCurrent" valueReference="314" description="Battery current, positive discharging" causality="output" variability="continuous" initial="calculated">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- 315 -->
    <ScalarVariable name="batteryPower" valueReference="315" description="Battery terminal power, positive discharging" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- 316 -->
    <ScalarVariable name="fuelMassFlow" valueReference="316" description="Fuel mass flow" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s" displayUnit="g/s"/>
    </ScalarVariable>
    <!-- 317 -->
    <ScalarVariable name="fuelMass" valueReference="317" description="Fuel used since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg" displayUnit="g"/>
    </ScalarVariable>
    <!-- 318 -->
    <ScalarVariable name="iceStarts" valueReference="318" description="Number of engine starts since the start time" causality="output" variability="discrete" initial="calculated">
      <Integer />
    </ScalarVariable>
    <!-- 319 -->
    <ScalarVariable name="brakeTorque" valueReference="319" description="Friction-brake torque applied (after its limit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 320 -->
    <ScalarVariable name="energy.fuel" valueReference="320" description="Fuel energy (lower heating value) used since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 321 -->
    <ScalarVariable name="energy.battery" valueReference="321" description="Chemical energy taken from the battery since the start (open-circuit voltage times current)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 322 -->
    <ScalarVariable name="energy.road" valueReference="322" description="Work against the road since the start: rolling resistance, aerodynamic drag and climbing" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 323 -->
    <ScalarVariable name="energy.brake" valueReference="323" description="Work of the friction brakes since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 324 -->
    <ScalarVariable name="energy.iceLoss" valueReference="324" description="Engine losses since the start: fuel energy not turned into work on the crankshaft beyond the motoring drag (heat, and the firing friction and pumping of the fuel map)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 325 -->
    <ScalarVariable name="energy.iceFriction" valueReference="325" description="Engine friction and pumping work since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 326 -->
    <ScalarVariable name="energy.mgLoss" valueReference="326" description="Motor-generator losses (copper, iron, friction) since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 327 -->
    <ScalarVariable name="energy.batteryLoss" valueReference="327" description="Battery resistive losses since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 328 -->
    <ScalarVariable name="energy.auxiliary" valueReference="328" description="Energy of the auxiliary load since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 329 -->
    <ScalarVariable name="energy.clutchLoss" valueReference="329" description="Friction work of K0 and the gearbox elements since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 330 -->
    <ScalarVariable name="energy.gearLoss" valueReference="330" description="Mesh losses of the planetary sets and the final drive, and drag of open wet clutches, since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 331 -->
    <ScalarVariable name="energy.dmfLoss" valueReference="331" description="Damping losses of the dual mass flywheel since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 332 -->
    <ScalarVariable name="energy.stored" valueReference="332" description="Kinetic energy of all rotating parts and the vehicle plus the DMF spring energy now" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 333 -->
    <ScalarVariable name="energy.balanceError" valueReference="333" description="fuel + battery - road - brake - all losses - change of stored energy, since the start (should be about zero)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 334 -->
    <ScalarVariable name="ice.displacement" valueReference="334" description="Displaced volume (2.5 l V6 of a 2005-era SUV); turns mean effective pressures into torques, T = mep * displacement / (4 pi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" min="0.0001" max="0.05" start="0.0025"/>
    </ScalarVariable>
    <!-- 335 -->
    <ScalarVariable name="ice.stroke" valueReference="335" description="Piston stroke, for the mean piston speed c_m = stroke * speed / pi of the friction mep" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.01" max="1.0" start="0.09"/>
    </ScalarVariable>
    <!-- 336 -->
    <ScalarVariable name="ice.fmep.constant" valueReference="336" description="Friction mep, constant term C of fmep = C + A*bmep + B*c_m + Q*c_m^2 (Chen and Flynn form, SAE 650733)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="0.0" max="1000000.0" start="40000.0"/>
    </ScalarVariable>
    <!-- 337 -->
    <ScalarVariable name="ice.fmep.loadCoefficient" valueReference="337" description="Friction mep, load coefficient A (fmep per bmep; stands for the peak-pressure term of Chen and Flynn)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="0.5" start="0.02"/>
    </ScalarVariable>
    <!-- 338 -->
    <ScalarVariable name="ice.fmep.pistonSpeedCoefficient" valueReference="338" description="Friction mep, mean-piston-speed coefficient B" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s/m" min="0.0" max="100000.0" start="8000.0"/>
    </ScalarVariable>
    <!-- 339 -->
    <ScalarVariable name="ice.fmep.pistonSpeedSquaredCoefficient" valueReference="339" description="Friction mep, coefficient Q of the mean piston speed squared" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s2/m2" min="0.0" max="10000.0" start="500.0"/>
    </ScalarVariable>
    <!-- 340 -->
    <ScalarVariable name="ice.pmep.noLoad" valueReference="340" description="Pumping mep at no load (throttle closed); falls linearly to zero at full load, pmep = P0 * (1 - torque / full-load torque). With the friction mep it sets the warm idle fuel, 0.74 l/h" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="0.0" max="200000.0" start="84300.0"/>
    </ScalarVariable>
    <!-- 341 -->
    <ScalarVariable name="lastShiftDuration" valueReference="341" description="Duration of the last completed shift, from the demand to the end of the end phase" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 342 -->
    <ScalarVariable name="lastShiftFillTime" valueReference="342" description="Time the last completed shift spent in its fill phase (internal steps)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 343 -->
    <ScalarVariable name="lastShiftTorquePhaseTime" valueReference="343" description="Time the last completed shift spent in its torque phase (internal steps)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 344 -->
    <ScalarVariable name="lastShiftInertiaPhaseTime" valueReference="344" description="Time the last completed shift spent in its inertia phase (internal steps)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 345 -->
    <ScalarVariable name="lastShiftEndPhaseTime" valueReference="345" description="Time the last completed shift spent in its end phase (internal steps)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 346 -->
    <ScalarVariable name="lastShiftTorqueHole" valueReference="346" description="Largest drop of the filtered gearbox output torque below the smaller of its values at the start and at the end of the last completed shift" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 347 -->
    <ScalarVariable name="lastShiftTorqueOvershoot" valueReference="347" description="Largest excess of the filtered gearbox output torque over the larger of its values at the start and at the end of the last completed shift" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 348 -->
    <ScalarVariable name="lastShiftEnergyC1" valueReference="348" description="Friction work of C1 during the last completed shift" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 349 -->
    <ScalarVariable name="lastShiftEnergyC2" valueReference="349" description="Friction work of C2 during the last completed shift" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 350 -->
    <ScalarVariable name="lastShiftEnergyC3" valueReference="350" description="Friction work of C3 during the last completed shift" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 351 -->
    <ScalarVariable name="lastShiftEnergyB1" valueReference="351" description="Friction work of B1 during the last completed shift" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 352 -->
    <ScalarVariable name="lastShiftEnergyB2" valueReference="352" description="Friction work of B2 during the last completed shift" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 353 -->
    <ScalarVariable name="lastShiftTieUp" valueReference="353" description="True if engaged elements could not turn together at some internal step of the last completed shift" causality="output" variability="discrete" initial="calculated">
      <Boolean />
    </ScalarVariable>
    <!-- 354 -->
    <ScalarVariable name="lastShiftFlare" valueReference="354" description="Largest excess of the gearbox input speed over both synchronous speeds during the last completed shift" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- 355 -->
    <ScalarVariable name="lastShiftEnergy" valueReference="355" description="Friction work of all gearbox elements during the last completed shift" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 356 -->
    <ScalarVariable name="lastShiftPeakJerk" valueReference="356" description="Largest rate of change of the filtered longitudinal vehicle acceleration during the last completed shift" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s3"/>
    </ScalarVariable>
    <!-- 357 -->
    <ScalarVariable name="lastShiftVdv" valueReference="357" description="Vibration dose value (integral of the fourth power over the shift, to the power 1/4) of the longitudinal vehicle acceleration weighted with ISO 2631-1 Wd, during the last completed shift" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s1.75"/>
    </ScalarVariable>
    <!-- 358 -->
    <ScalarVariable name="shiftCount" valueReference="358" description="Number of completed shifts" causality="output" variability="discrete" initial="calculated">
      <Integer />
    </ScalarVariable>
    <!-- 359 -->
    <ScalarVariable name="gearbox.shift.inertiaPhaseTime" valueReference="400" description="Inertia phase: duration of the target trajectory of the input speed from the old to the new synchronous speed that the speed controller tracks (a smooth step in power-on downshifts and coast upshifts; a trapezoidal acceleration, ramps of 0.4 of the duration each, in upshifts and coast downshifts) (must be shorter than shift.inertiaPhaseTimeout) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0.02" max="5.0" start="0.25"/>
    </ScalarVariable>
    <!-- 360 -->
    <ScalarVariable name="gearbox.shift.slipControlGain" valueReference="401" description="Inertia and torque phases: proportional gain of the speed controller, input torque transmitted by the controlling element per rad/s of speed error (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="1000.0" start="5.0"/>
    </ScalarVariable>
    <!-- 361 -->
    <ScalarVariable name="gearbox.shift.slipControlIntegralGain" valueReference="402" description="Inertia and torque phases: integral gain of the speed controller, input torque per rad of integrated speed error (the integral stops while the output saturates) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m/rad" min="0.0" max="100000.0" start="50.0"/>
    </ScalarVariable>
    <!-- 362 -->
    <ScalarVariable name="gearbox.shift.syncSlipOffset" valueReference="403" description="Power-on downshifts: input speed above the new synchronous speed at which the off-going element holds the input while the oncoming element takes over (it then pulls the input to synchronous and locks) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0.0" max="50.0" start="3.0"/>
    </ScalarVariable>
    <!-- 363 -->
    <ScalarVariable name="gearbox.shift.fillDetectionPressure" valueReference="404" description="Fill phase: chamber pressure of the oncoming element that marks its piston on the plates (the fill is over; checked after the fill pulse, shift.fillHoldTime bounds the wait) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="2000000.0" start="130000.0"/>
    </ScalarVariable>
    <!-- 364 -->
    <ScalarVariable name="gearbox.shift.slipControlLookAhead" valueReference="405" description="Inertia and torque phases: look-ahead of the speed controller, which acts on the measured input speed plus this time its measured acceleration (makes up for the lag of valve and piston) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0.0" max="0.5" start="0.05"/>
    </ScalarVariable>
    <!-- 365 -->
    <ScalarVariable name="gearbox.shift.downshiftTorquePhaseTime" valueReference="406" description="Power-on downshifts: time over which the oncoming capacity ramps to its share of the load once the input is synchronous (the off-going element, speed-controlled, lets go of what the oncoming one takes) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0.001" max="5.0" start="0.1"/>
    </ScalarVariable>
    <!-- 366 -->
    <ScalarVariable name="gearbox.shift.pullTorque" valueReference="407" description="Inertia phase: largest input torque the speed controller lets the oncoming element pull the input with (upshifts and coast downshifts), and the help it may give on power-on downshifts at light load (a larger value: quicker shifts, a deeper torque hole) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m" min="0.0" max="2000.0" start="220.0"/>
    </ScalarVariable>
    <!-- 367 -->
    <ScalarVariable name="engine.initialCoolantTemperature" valueReference="440" description="Engine coolant and oil temperature at the start (363.15 K = 90 C: fully warm, the friction of the fuel map; 296.15 K for a WLTP or FTP-75 cold start)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" min="220.0" max="420.0" start="363.15"/>
    </ScalarVariable>
    <!-- 368 -->
    <ScalarVariable name="ambient.temperature" valueReference="441" description="Ambient air temperature the engine cools to (296.15 K = 23 C, the WLTP test cell)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" min="220.0" max="330.0" start="296.15"/>
    </ScalarVariable>
    <!-- 369 -->
    <ScalarVariable name="engine.thermalCapacity" valueReference="442" description="Heat capacity of the lumped engine thermal mass: coolant (about 7 l), oil (about 5 l) and the metal that warms with them" causality="parameter" variability="fixed" initial="exact">
      <Real unit="J/K" min="1000.0" max="1000000.0" start="40000.0"/>
    </ScalarVariable>
    <!-- 370 -->
    <ScalarVariable name="engine.heatFraction" valueReference="443" description="Share of the fuel power that heats coolant and oil (Heywood 1988, ch. 12: about a quarter to a third at part load)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.3"/>
    </ScalarVariable>
    <!-- 371 -->
    <ScalarVariable name="engine.ambientConductance" valueReference="444" description="Heat loss of the engine to ambient with the thermostat closed, per kelvin above ambient (cool-down time constant thermalCapacity/ambientConductance = 44 min)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W/K" min="0.0" max="10000.0" start="15.0"/>
    </ScalarVariable>
    <!-- 372 -->
    <ScalarVariable name="engine.radiatorConductance" valueReference="445" description="Radiator heat rejection per kelvin above ambient with the thermostat fully open" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W/K" min="0.0" max="100000.0" start="800.0"/>
    </ScalarVariable>
    <!-- 373 -->
    <ScalarVariable name="engine.thermostatTemperature" valueReference="446" description="Coolant temperature at which the thermostat starts to open (88 C)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" min="250.0" max="420.0" start="361.15"/>
    </ScalarVariable>
    <!-- 374 -->
    <ScalarVariable name="engine.thermostatBand" valueReference="447" description="Temperature rise over which the thermostat opens fully" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" min="0.0" max="50.0" start="12.0"/>
    </ScalarVariable>
    <!-- 375 -->
    <ScalarVariable name="engine.frictionReferenceTemperature" valueReference="448" description="Oil temperature at which the engine friction is the warm friction of the fuel map (ice.frictionTorque, ice.viscousFriction, ice.fmep.*)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" min="250.0" max="420.0" start="363.15"/>
    </ScalarVariable>
    <!-- 376 -->
    <ScalarVariable name="engine.frictionViscosityExponent" valueReference="449" description="Exponent n of the friction factor (oil viscosity / viscosity at the reference temperature)^n; 0 makes the friction independent of temperature (the warm engine throughout). 0.3: twice the warm friction at 23 C" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.3"/>
    </ScalarVariable>
    <!-- 377 -->
    <ScalarVariable name="engine.oil.vogelB" valueReference="450" description="Vogel constant B of the engine oil viscosity, ln(nu) = ln(A) + B/(T - C) (SAE 5W-30: 62 cSt at 40 C, 10.5 cSt at 100 C)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" min="100.0" max="5000.0" start="1195.0"/>
    </ScalarVariable>
    <!-- 378 -->
    <ScalarVariable name="engine.oil.vogelC" valueReference="451" description="Vogel constant C of the engine oil viscosity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" min="0.0" max="250.0" start="140.0"/>
    </ScalarVariable>
    <!-- 379 -->
    <ScalarVariable name="engine.coolantTemperature" valueReference="452" description="Lumped engine coolant and oil temperature" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 380 -->
    <ScalarVariable name="engine.frictionFactor" valueReference="453" description="Engine friction over its warm value, from the oil viscosity at engine.coolantTemperature (1 when warm)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 381 -->
    <ScalarVariable name="mg.inverter.linearLossCoefficient" valueReference="454" description="Inverter losses growing with the phase current (switching, device threshold voltage): P = k*|T| (1.44 kW at 240 N.m; 0 removes them)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W/(N.m)" min="0.0" max="1000.0" start="6.0"/>
    </ScalarVariable>
    <!-- 382 -->
    <ScalarVariable name="mg.inverter.quadraticLossCoefficient" valueReference="455" description="Inverter conduction losses in the devices' on-resistance: P = k*T^2 (0.58 kW at 240 N.m; 0 removes them)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W/(N.m)2" min="0.0" max="10.0" start="0.01"/>
    </ScalarVariable>
    <!-- 383 -->
    <ScalarVariable name="energy.inverterLoss" valueReference="456" description="Inverter losses since the start (part of energy.mgLoss)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 384 -->
    <ScalarVariable name="ice.oneWayClutch.torqueCapacity" valueReference="457" description="Torque a one-way clutch (freewheel) between the DMF secondary (ring of the input planetary set) and the housing holds against backward rotation; it overruns freely forwards. Default 1000 N.m: the ring reacts z = ringTeeth/sunTeeth = 2.39 times the MG torque in an electric drive with K0 open (574 N.m at mg.maxTorque), with a service factor of about 1.7 for the torque peaks of the DMF spring. 0: no one-way clutch, the engine side may turn backwards" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" max="10000.0" start="1000.0"/>
    </ScalarVariable>
    <!-- 385 -->
    <ScalarVariable name="drag.oilTemperature" valueReference="458" description="Transmission fluid temperature for the drag of the open wet clutches (K0 and the five shift elements)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" min="240.0" max="420.0" start="353.15"/>
    </ScalarVariable>
    <!-- 386 -->
    <ScalarVariable name="drag.referenceTemperature" valueReference="459" description="Fluid temperature at which the drag coefficients (k0.dragCoefficient, gearbox.X.dragCoefficient) are given (80 C)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" min="240.0" max="420.0" start="353.15"/>
    </ScalarVariable>
    <!-- 387 -->
    <ScalarVariable name="drag.oil.vogelB" valueReference="460" description="Vogel constant B of the transmission fluid viscosity, ln(nu) = ln(A) + B/(T - C) (ATF: 29.5 cSt at 40 C, 6.0 cSt at 100 C)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" min="100.0" max="5000.0" start="1072.0"/>
    </ScalarVariable>
    <!-- 388 -->
    <ScalarVariable name="drag.oil.vogelC" valueReference="461" description="Vogel constant C of the transmission fluid viscosity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" min="0.0" max="220.0" start="140.0"/>
    </ScalarVariable>
    <!-- 389 -->
    <ScalarVariable name="drag.clearance" valueReference="462" description="Clearance per friction surface of an open wet clutch; the film drag is inverse to it (Newtonian shear)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-06" max="0.01" start="0.0001"/>
    </ScalarVariable>
    <!-- 390 -->
    <ScalarVariable name="drag.referenceClearance" valueReference="463" description="Clearance per friction surface at which the drag coefficients are given" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-06" max="0.01" start="0.0001"/>
    </ScalarVariable>
    <!-- 391 -->
    <ScalarVariable name="drag.criticalSlipSpeed" valueReference="464" description="Slip speed above which the oil film of an open wet clutch breaks up and its drag falls (1430 rpm; 1e6 keeps the drag linear in the slip, the former law)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="1.0" max="1000000.0" start="150.0"/>
    </ScalarVariable>
    <!-- 392 -->
    <ScalarVariable name="drag.decayExponent" valueReference="465" description="Exponent m of the fall of the drag torque above the critical slip speed, T = T_peak (criticalSlipSpeed/slip)^m (1: constant drag power)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="3.0" start="1.0"/>
    </ScalarVariable>
    <!-- 393 -->
    <ScalarVariable name="energy.clutchDrag" valueReference="466" description="Drag of the open wet clutches (K0 and the five shift elements) since the start (part of energy.gearLoss)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 394 -->
    <ScalarVariable name="energy.tyreLoss" valueReference="467" description="Longitudinal slip losses of the driven tyres since the start (sliding, and the relaxation of the tread deflection)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 395 -->
    <ScalarVariable name="tyreSlip" valueReference="468" description="Longitudinal slip of the driven tyres, (wheel speed * radius - vehicle speed) / max(|vehicle speed|, 0.5 m/s)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 396 -->
    <ScalarVariable name="tyreForce" valueReference="469" description="Longitudinal force of the driven tyres on the vehicle (positive driving)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 397 -->
    <ScalarVariable name="road.frictionCoefficient" valueReference="470" description="Peak tyre-road friction coefficient (dry asphalt 0.8-0.9, wet 0.5-0.7, snow 0.2, ice 0.1: Wong, Theory of Ground Vehicles, table 1.3); the driven axle transmits at most this times its normal load" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.05" max="1.5" start="0.9"/>
    </ScalarVariable>
    <!-- 398 -->
    <ScalarVariable name="tyre.slidingFrictionRatio" valueReference="471" description="Sliding over peak friction coefficient (dry asphalt 0.75/0.9): a spinning or locked tyre transmits this share of the peak force" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="1.0" start="0.83"/>
    </ScalarVariable>
    <!-- 399 -->
    <ScalarVariable name="tyre.slipStiffnessCoefficient" valueReference="472" description="Longitudinal slip stiffness of the driven axle per normal load at its static load, C_kappa / F_z (passenger-car tyres 15-20)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1.0" max="100.0" start="16.0"/>
    </ScalarVariable>
    <!-- 400 -->
    <ScalarVariable name="tyre.relaxationLength" valueReference="473" description="Longitudinal relaxation length sigma = C_kappa / C_x (slip stiffness over carcass stiffness): the tread deflection follows the slip over this distance rolled" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.01" max="2.0" start="0.2"/>
    </ScalarVariable>
    <!-- 401 -->
    <ScalarVariable name="tyre.damping" valueReference="474" description="Damping of the tyre's tread deflection at the wheel (low-speed damping of the wheel's oscillation on the tyre compliance)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="10000.0" start="20.0"/>
    </ScalarVariable>
    <!-- 402 -->
    <ScalarVariable name="tyre.rigid" valueReference="475" description="false (default): longitudinal slip of the driven tyres with the road friction limit (road.frictionCoefficient, tyre.*), so a launch is limited by the driven axle's grip; true: rigid tyres without slip or friction limit (wheels and vehicle one body, the former model)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 403 -->
    <ScalarVariable name="vehicle.drivenAxleLoadShare" valueReference="476" description="Share of the vehicle weight on the driven (rear) axle at rest on the level" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="0.9" start="0.48"/>
    </ScalarVariable>
    <!-- 404 -->
    <ScalarVariable name="vehicle.cgHeight" valueReference="477" description="Height of the centre of gravity (load transfer to the driven rear axle: m a h / L)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.1" max="2.0" start="0.68"/>
    </ScalarVariable>
    <!-- 405 -->
    <ScalarVariable name="vehicle.wheelbase" valueReference="478" description="Wheelbase L" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1.0" max="6.0" start="2.9"/>
    </ScalarVariable>
    <!-- 406 -->
    <ScalarVariable name="vehicle.drivenWheelCount" valueReference="479" description="Wheels on the driven axle (their inertia turns with the drivetrain; the others with the vehicle)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="10" start="2"/>
    </ScalarVariable>
    <!-- 407 -->
    <ScalarVariable name="gearbox.shift.downshiftTorqueRate" valueReference="408" description="Power-on downshifts: largest rate of the gearbox output torque while the oncoming element takes over (the handover lasts at least the step from the old gear's output torque to the new gear's over this rate, and at least gearbox.shift.downshiftTorquePhaseTime; 1800 N.m/s is 8 m/s3 of the default vehicle) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m/s" min="1.0" max="1000000.0" start="1800.0"/>
    </ScalarVariable>
    <!-- 408 -->
    <ScalarVariable name="gearbox.shift.downshiftSyncTime" valueReference="409" description="Power-on downshifts: duration of the smooth step along which the oncoming element brings the input from gearbox.shift.syncSlipOffset above the new synchronous speed down to it after the handover, so that it locks without a step in output torque (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0.001" max="5.0" start="0.07"/>
    </ScalarVariable>
    <!-- 480 -->
    <ScalarVariable name="gearbox.shift.inertiaPhaseAcceleration" valueReference="480" description="Upshifts and coast downshifts (oncoming-controlled): largest input acceleration of the inertia phase's target trajectory, on the flat of its trapezoidal acceleration (1.67 times the speed step over the duration); a larger speed step takes longer than gearbox.shift.inertiaPhaseTime, up to gearbox.shift.inertiaPhaseTimeMax, so that the inertia torque passed to the output (and the jerk of its rise and fall) does not grow with the step (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad/s2" min="1.0" max="100000.0" start="350.0"/>
    </ScalarVariable>
    <!-- 481 -->
    <ScalarVariable name="gearbox.shift.inertiaPhaseTimeMax" valueReference="481" description="Upshifts and coast downshifts (oncoming-controlled): longest target trajectory of the inertia phase (shorter than gearbox.shift.inertiaPhaseTimeout; below gearbox.shift.inertiaPhaseTime every trajectory lasts that) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0.02" max="5.0" start="0.45"/>
    </ScalarVariable>
    <!-- 482 -->
    <ScalarVariable name="gearbox.shift.torquePhaseRate" valueReference="482" description="Upshifts and coast downshifts: rate of the gearbox output torque in the torque phase; the phase lasts the step from the old gear's output torque to the new gear's over this rate, at least 0.05 s (about twice the valve and piston lag) and at most gearbox.shift.torquePhaseTime (1300 N.m/s is 5.7 m/s3 of the default vehicle) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m/s" min="1.0" max="1000000.0" start="1300.0"/>
    </ScalarVariable>
    <!-- 483 -->
    <ScalarVariable name="gearbox.shift.fillLandingRise" valueReference="483" description="Power-on downshifts and coast upshifts (off-going-controlled), where the oncoming element waits while the off-going one controls the speed change: rise of the oncoming element's chamber pressure above its lowest value since the fill pulse that marks its piston's landing on the plates (it then goes to its kiss point, before the fill-hold pressure gives it capacity that would pass to the output; the chamber pressure also ends the wait at gearbox.shift.fillDetectionPressure) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="Pa" min="1.0" max="1000000.0" start="3000.0"/>
    </ScalarVariable>
    <!-- 484 -->
    <ScalarVariable name="gearbox.shift.inertiaFeedforward" valueReference="484" description="Upshifts and coast downshifts (oncoming-controlled): inertia of the inertia phase's feedforward. The oncoming element carries the larger of this times the target trajectory's acceleration and the gearbox.shift.inertiaPhaseMargin share of the reference torque from the start of the phase, instead of the speed controller building the inertia torque up with a lag. An effective value rather than the physical input-side inertia (engine, damper, motor-generator and gearbox input shafts): the speed controller carries the rest (0 leaves it all to the controller) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg.m2" min="0.0" max="100.0" start="0.25"/>
    </ScalarVariable>
    <!-- 485 -->
    <ScalarVariable name="gearbox.shift.inertiaFeedforwardDownshift" valueReference="485" description="Power-on downshifts and coast upshifts (off-going-controlled): inertia of the inertia phase's feedforward. The off-going element holds this times the target trajectory's acceleration less than the load from the start of the phase, instead of the speed controller letting it go with a lag. In a kickdown's handover the oncoming element's share leaves out this times the rise of the input's acceleration from the old gear's to the new synchronous speed's (the inertia torque the input needs to keep pace with the new gear, given back along the sync). An effective value rather than the physical input-side inertia: the speed controller carries the rest (0 leaves it all to the controller) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg.m2" min="0.0" max="100.0" start="0.1"/>
    </ScalarVariable>
    <!-- 486 -->
    <ScalarVariable name="lastShiftOncomingLocks" valueReference="486" description="Times the new gear engaged during the last completed shift: its elements went from not all locked to all locked (the oncoming element locking while the other holds), counted at every internal step, so that a lock that slips again for a millisecond counts twice (1: it locked once; 0: it never locked, or a shift to neutral)" causality="output" variability="discrete" initial="calculated">
      <Integer />
    </ScalarVariable>
    <!-- 487 -->
    <ScalarVariable name="gearbox.shift.fillAdaptationGain" valueReference="487" description="Fill adaptation: how far an element's learned fill-pulse correction moves per second of error in its landing delay after a shift that filled it from drained (the landing is seen in its chamber pressure; a piston not landed gearbox.shift.fillHoldTime after the pulse counts as landing then). A late landing lengthens the element's next pulse, an early one shortens it; 0 turns the adaptation off (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.03"/>
    </ScalarVariable>
    <!-- 488 -->
    <ScalarVariable name="gearbox.shift.fillLandingDelay" valueReference="488" description="Fill adaptation: the delay from the end of the fill pulse to the piston's landing on the plates that the learned corrections aim at: long enough for the valve's pulse pressure to have decayed (a piston landing on it gives a capacity spike), short enough for a quick fill (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0.0" max="0.5" start="0.04"/>
    </ScalarVariable>
    <!-- 489 -->
    <ScalarVariable name="gearbox.shift.fillAdaptationRange" valueReference="489" description="Fill adaptation: the largest learned correction of an element's fill pulse either way (a correction at this limit is logged: the fill volume then differs from the calibration by more than the adaptation may correct) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0.0" max="0.1" start="0.01"/>
    </ScalarVariable>
    <!-- 490 -->
    <ScalarVariable name="gearbox.C1.fillAdaptation" valueReference="490" description="Fill adaptation of C1: the learned correction of its fill pulse, added to gearbox.shift.fillPulseTime when it is the oncoming element of a shift (0 until a shift has measured its fill)" causality="output" variability="discrete" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 491 -->
    <ScalarVariable name="gearbox.C2.fillAdaptation" valueReference="491" description="Fill adaptation of C2: the learned correction of its fill pulse, added to gearbox.shift.fillPulseTime when it is the oncoming element of a shift (0 until a shift has measured its fill)" causality="output" variability="discrete" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 492 -->
    <ScalarVariable name="gearbox.C3.fillAdaptation" valueReference="492" description="Fill adaptation of C3: the learned correction of its fill pulse, added to gearbox.shift.fillPulseTime when it is the oncoming element of a shift (0 until a shift has measured its fill)" causality="output" variability="discrete" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 493 -->
    <ScalarVariable name="gearbox.B1.fillAdaptation" valueReference="493" description="Fill adaptation of B1: the learned correction of its fill pulse, added to gearbox.shift.fillPulseTime when it is the oncoming element of a shift (0 until a shift has measured its fill)" causality="output" variability="discrete" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 494 -->
    <ScalarVariable name="gearbox.B2.fillAdaptation" valueReference="494" description="Fill adaptation of B2: the learned correction of its fill pulse, added to gearbox.shift.fillPulseTime when it is the oncoming element of a shift (0 until a shift has measured its fill)" causality="output" variability="discrete" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 495 -->
    <ScalarVariable name="gearbox.shift.inertiaPhaseEaseTime" valueReference="495" description="Upshifts and coast downshifts (oncoming-controlled): time over which the inertia phase's target trajectory eases its acceleration in and out (its acceleration averaged over this time, so that the inertia torque the oncoming element passes to the output starts and ends without a step in its rate, which rang the driveline; the trajectory lasts this much longer; 0: the plain trapezoid) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0.0" max="0.5" start="0.04"/>
    </ScalarVariable>
    <!-- 496 -->
    <ScalarVariable name="gearbox.shift.inertiaTorqueRate" valueReference="496" description="Upshifts and coast downshifts (oncoming-controlled): largest rate of change of the inertia torque that the inertia phase's target trajectory passes to the gearbox output, estimated as gearbox.shift.inertiaFeedforward times the rate of change of the trajectory's acceleration times the new gear's ratio; a trajectory whose ramps would be steeper lasts longer (the vehicle's jerk in the inertia phase follows this rate), but never so long that it ends after gearbox.shift.shiftTimeTarget (0: no such limit) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m/s" min="0.0" max="1000000.0" start="600.0"/>
    </ScalarVariable>
    <!-- 497 -->
    <ScalarVariable name="gearbox.shift.shiftTimeTarget" valueReference="497" description="Upshifts and coast downshifts (oncoming-controlled): time from the demand by which a trajectory lengthened for gearbox.shift.inertiaTorqueRate must end, less gearbox.shift.inertiaPhaseEaseTime and gearbox.shift.endTime (it never shortens one that gearbox.shift.inertiaPhaseAcceleration and gearbox.shift.inertiaPhaseTime set) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0.0" max="5.0" start="0.85"/>
    </ScalarVariable>
    <!-- 498 -->
    <ScalarVariable name="gearbox.shift.inertiaRunOnDownshift" valueReference="498" description="Power-on downshifts and coast upshifts (off-going-controlled): the input-side inertia (engine, damper, input shafts) with which the off-going element's speed control foresees the input's run-on, the speed it still gains (a coast upshift: loses) while its acceleration is brought back to zero with the demand moving at gearbox.shift.downshiftTorqueRate; the element takes torque back as soon as that run-on would carry the input past the new synchronous speed (plus gearbox.shift.syncSlipOffset), so that the input reaches it without the acceleration a trajectory it could not follow left it (in a coast upshift counting at most the deceleration the load gives). In coast upshifts it also sizes the release: the trajectory lasts as long as its torque change at gearbox.shift.downshiftTorqueRate asks, within gearbox.shift.shiftTimeTarget, where the load alone can decelerate the input along it ; in coast downshifts it divides gearbox.shift.inertiaCoastDownshiftAssist into the share the source takes and the share the oncoming element's feedforward keeps (0: no run-on guard, the look-ahead alone, and the plain gearbox.shift.inertiaPhaseTime) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg.m2" min="0.0" max="100.0" start="0.4"/>
    </ScalarVariable>
    <!-- 499 -->
    <ScalarVariable name="gearbox.shift.inertiaCoastDownshiftAssist" valueReference="499" description="Coast downshifts (oncoming-controlled): the input-side inertia whose torque along the inertia phase's trajectory the gearbox asks of the torque source added to the MG torque within the plant (mgTorqueRequest plus it, within the MG's limits: it recuperates less or drives), so that the source rather than the vehicle, through the oncoming element, pulls the input up to the new synchronous speed and the braking torque at the wheels does not rise in the inertia phase ; the oncoming element's inertia feedforward then keeps the share 1 - this / gearbox.shift.inertiaRunOnDownshift of itself (0: no torque increase asked; the oncoming element pulls the input up alone) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg.m2" min="0.0" max="100.0" start="0.25"/>
    </ScalarVariable>
    <!-- 500 -->
    <ScalarVariable name="gearbox.shift.breakawayMargin" valueReference="500" description="Power-on downshifts and coast upshifts (off-going-controlled): the margin, as a fraction above its load, to which the off-going element's capacity falls within the oncoming element's fill pulse; from there it falls at gearbox.shift.downshiftTorqueRate until the element breaks away and the inertia phase's speed control takes it. The smaller, the sooner the input starts to move (each 0.1 of margin is 0.1 of the load times the old gear's ratio over that rate, some 10 to 40 ms of the default vehicle's kickdown from 2nd to 1st between a quarter and full load), but the element then breaks away on the accuracy of its capacity characteristic (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="0.0" max="5.0" start="0.05"/>
    </ScalarVariable>
    <!-- 501 -->
    <ScalarVariable name="gearbox.shift.downshiftHandoverStretch" valueReference="501" description="Power-on downshifts: the largest factor by which the handover's ramp (the output torque going to the new gear's at gearbox.shift.downshiftTorqueRate) lengthens where the shift would still end by gearbox.shift.shiftTimeTarget, with the sync (gearbox.shift.downshiftSyncTime) and the end (gearbox.shift.endTime) to follow: a kickdown with time to spare hands over at a lower rate, a lower jerk, and one without hands over at the full rate (1: always the full rate) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="1.0" max="5.0" start="1.1"/>
    </ScalarVariable>
    <!-- 502 -->
    <ScalarVariable name="gearbox.shift.downshiftAssistRatio" valueReference="502" description="Power-on downshifts (kickdowns): the torque asked of the torque source in the inertia phase, per N·m of help the oncoming element gives (the help pulls the input up with the vehicle's energy while the engine's torque alone cannot raise it in time, and deepens the torque hole), as a torque increase of the MG (not in torqueReductionRequest, which carries only the engine's reduction): the MG raises the input with less help, so that a kickdown from a high speed is over sooner; the help fades before synchronous, and the request with it. The source is also asked for the torque the off-going element's speed control wants to let go of and cannot in time (its demand below the band of its rate limit or of the help's) while the input lags its trajectory, which goes as the input catches up. the plant adds it to the MG torque within the MG's and the battery's limits; 0: none (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="0.0" max="10.0" start="2.0"/>
    </ScalarVariable>
    <!-- 503 -->
    <ScalarVariable name="gearbox.shift.downshiftHandoverBoost" valueReference="503" description="Power-on downshifts: the largest factor by which the handover's rate rises above gearbox.shift.downshiftTorqueRate where the shift would otherwise end after gearbox.shift.shiftTimeLimit, with the sync and the end to follow: a kickdown short of time trades jerk for time, and only then (1: never above the rate) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="1.0" max="5.0" start="1.2"/>
    </ScalarVariable>
    <!-- 504 -->
    <ScalarVariable name="gearbox.shift.shiftTimeLimit" valueReference="504" description="Power-on downshifts: time from the demand by which the shift should be over at the latest, its sync (gearbox.shift.downshiftSyncTime) and end (gearbox.shift.endTime) included; a handover that would end it later runs faster, up to gearbox.shift.downshiftHandoverBoost times gearbox.shift.downshiftTorqueRate (where gearbox.shift.shiftTimeTarget is the time a kickdown with time to spare stretches its handover to) (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0.0" max="5.0" start="0.95"/>
    </ScalarVariable>
    <!-- 505 -->
    <ScalarVariable name="gearbox.shift.engagementTime" valueReference="505" description="Engagements (a gear from neutral, the transmission lock or reverse, e.g. a launch, and shifts that swap more than one element): time over which the engaging elements' current ramps from the fill-hold to the holding current and the elements the new gear does not use are released; the engagement's torque rises with it (tunable: a new value takes effect at the next shift, a running shift ends with the value it started with)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0.001" max="5.0" start="0.2"/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="289" dependencies=""/>
      <Unknown index="290" dependencies=""/>
      <Unknown index="291" dependencies=""/>
      <Unknown index="292" dependencies=""/>
      <Unknown index="293" dependencies=""/>
      <Unknown index="294" dependencies=""/>
      <Unknown index="295" dependencies=""/>
      <Unknown index="296" dependencies=""/>
      <Unknown index="297" dependencies=""/>
      <Unknown index="298" dependencies=""/>
      <Unknown index="299" dependencies=""/>
      <Unknown index="300" dependencies=""/>
      <Unknown index="301" dependencies=""/>
      <Unknown index="302" dependencies=""/>
      <Unknown index="303" dependencies=""/>
      <Unknown index="304" dependencies=""/>
      <Unknown index="305" dependencies=""/>
      <Unknown index="306" dependencies=""/>
      <Unknown index="307" dependencies=""/>
      <Unknown index="308" dependencies=""/>
      <Unknown index="309" dependencies=""/>
      <Unknown index="310" dependencies=""/>
      <Unknown index="311" dependencies=""/>
      <Unknown index="312" dependencies=""/>
      <Unknown index="313" dependencies=""/>
      <Unknown index="314" dependencies=""/>
      <Unknown index="315" dependencies=""/>
      <Unknown index="316" dependencies=""/>
      <Unknown index="317" dependencies=""/>
      <Unknown index="318" dependencies=""/>
      <Unknown index="319" dependencies=""/>
      <Unknown index="320" dependencies=""/>
      <Unknown index="321" dependencies=""/>
      <Unknown index="322" dependencies=""/>
      <Unknown index="323" dependencies=""/>
      <Unknown index="324" dependencies=""/>
      <Unknown index="325" dependencies=""/>
      <Unknown index="326" dependencies=""/>
      <Unknown index="327" dependencies=""/>
      <Unknown index="328" dependencies=""/>
      <Unknown index="329" dependencies=""/>
      <Unknown index="330" dependencies=""/>
      <Unknown index="331" dependencies=""/>
      <Unknown index="332" dependencies=""/>
      <Unknown index="333" dependencies=""/>
      <Unknown index="341" dependencies=""/>
      <Unknown index="342" dependencies=""/>
      <Unknown index="343" dependencies=""/>
      <Unknown index="344" dependencies=""/>
      <Unknown index="345" dependencies=""/>
      <Unknown index="346" dependencies=""/>
      <Unknown index="347" dependencies=""/>
      <Unknown index="348" dependencies=""/>
      <Unknown index="349" dependencies=""/>
      <Unknown index="350" dependencies=""/>
      <Unknown index="351" dependencies=""/>
      <Unknown index="352" dependencies=""/>
      <Unknown index="353" dependencies=""/>
      <Unknown index="354" dependencies=""/>
      <Unknown index="355" dependencies=""/>
      <Unknown index="356" dependencies=""/>
      <Unknown index="357" dependencies=""/>
      <Unknown index="358" dependencies=""/>
      <Unknown index="379" dependencies=""/>
      <Unknown index="380" dependencies=""/>
      <Unknown index="383" dependencies=""/>
      <Unknown index="393" dependencies=""/>
      <Unknown index="394" dependencies=""/>
      <Unknown index="395" dependencies=""/>
      <Unknown index="396" dependencies=""/>
      <Unknown index="415" dependencies=""/>
      <Unknown index="419" dependencies=""/>
      <Unknown index="420" dependencies=""/>
      <Unknown index="421" dependencies=""/>
      <Unknown index="422" dependencies=""/>
      <Unknown index="423" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="289" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 359 360 361 362 363 364 365 366"/>
      <Unknown index="290" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 359 360 361 362 363 364 365 366"/>
      <Unknown index="291" dependencies=""/>
      <Unknown index="292" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 359 360 361 362 363 364 365 366"/>
      <Unknown index="293" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 359 360 361 362 363 364 365 366"/>
      <Unknown index="294" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 359 360 361 362 363 364 365 366"/>
      <Unknown index="295" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 359 360 361 362 363 364 365 366"/>
      <Unknown index="296" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 359 360 361 362 363 364 365 366"/>
      <Unknown index="297" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 359 360 361 362 363 364 365 366"/>
      <Unknown index="298" dependencies=""/>
      <Unknown index="299" dependencies=""/>
      <Unknown index="300" dependencies=""/>
      <Unknown index="301" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 359 360 361 362 363 364 365 366"/>
      <Unknown index="302" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 359 360 361 362 363 364 365 366"/>
      <Unknown index="303" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 359 360 361 362 363 364 365 366"/>
      <Unknown index="304" dependencies=""/>
      <Unknown index="305" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 359 360 361 362 363 364 365 366"/>
      <Unknown index="306" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 359 360 361 362 363 364 365 366"/>
      <Unknown index="307" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 359 360 361 362 363 364 365 366"/>
      <Unknown index="308" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 359 360 361 362 363 364 365 366"/>
      <Unknown index="309" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 359 360 361 362 363 364 365 366"/>
      <Unknown index="310" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 359 360 361 362 363 364 365 366"/>
      <Unknown index="311" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 359 360 361 362 363 364 365 366"/>
      <Unknown index="312" dependencies="89"/>
      <Unknown index="313" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 359 360 361 362 363 364 365 366"/>
      <Unknown index="314" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 359 360 361 362 363 364 365 366"/>
      <Unknown index="315" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 359 360 361 362 363 364 365 366"/>
      <Unknown index="316" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 359 360 361 362 363 364 365 366"/>
      <Unknown index="317" dependencies=""/>
      <Unknown index="318" dependencies=""/>
      <Unknown index="319" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 359 360 361 362 363 364 365 366"/>
      <Unknown index="320" dependencies=""/>
      <Unknown index="321" dependencies=""/>
      <Unknown index="322" dependencies=""/>
      <Unknown index="323" dependencies=""/>
      <Unknown index="324" dependencies=""/>
      <Unknown index="325" dependencies=""/>
      <Unknown index="326" dependencies=""/>
      <Unknown index="327" dependencies=""/>
      <Unknown index="328" dependencies=""/>
      <Unknown index="329" dependencies=""/>
      <Unknown index="330" dependencies=""/>
      <Unknown index="331" dependencies=""/>
      <Unknown index="332" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 359 360 361 362 363 364 365 366"/>
      <Unknown index="333" dependencies=""/>
      <Unknown index="341" dependencies=""/>
      <Unknown index="342" dependencies=""/>
      <Unknown index="343" dependencies=""/>
      <Unknown index="344" dependencies=""/>
      <Unknown index="345" dependencies=""/>
      <Unknown index="346" dependencies=""/>
      <Unknown index="347" dependencies=""/>
      <Unknown index="348" dependencies=""/>
      <Unknown index="349" dependencies=""/>
      <Unknown index="350" dependencies=""/>
      <Unknown index="351" dependencies=""/>
      <Unknown index="352" dependencies=""/>
      <Unknown index="353" dependencies=""/>
      <Unknown index="354" dependencies=""/>
      <Unknown index="355" dependencies=""/>
      <Unknown index="356" dependencies=""/>
      <Unknown index="357" dependencies=""/>
      <Unknown index="358" dependencies=""/>
      <Unknown index="379" dependencies=""/>
      <Unknown index="380" dependencies=""/>
      <Unknown index="383" dependencies=""/>
      <Unknown index="393" dependencies=""/>
      <Unknown index="394" dependencies=""/>
      <Unknown index="395" dependencies=""/>
      <Unknown index="396" dependencies=""/>
      <Unknown index="415" dependencies=""/>
      <Unknown index="419" dependencies=""/>
      <Unknown index="420" dependencies=""/>
      <Unknown index="421" dependencies=""/>
      <Unknown index="422" dependencies=""/>
      <Unknown index="423" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>

</fmiModelDescription>
