<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from src/fmi/variables.rs by package-fmu (option write-model-description). Do not edit. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="TurboRotor"
  guid="e485e158-8680-1c53-c76a-4ee5738d566a"
  description="Rotor dynamics of an automotive turbocharger on two floating-bush (full-floating ring) bearings: prescribed shaft speed and oil supply temperature in; probe displacements, running peak-to-peak amplitudes, sub-synchronous whirl, film eccentricities and thicknesses, transmitted forces and friction power out"
  author="TurboRotor contributors"
  version="0.1.0"
  copyright="Copyright (c) 2026 TurboRotor contributors"
  license="MIT OR Apache-2.0"
  generationTool="turborotor 0.1.0"
  generationDateAndTime="2026-12-13T00:00:00Z"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="TurboRotor"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="true"
    maxOutputDerivativeOrder="0"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000.0"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mil" factor="39370.07874015748"/>
      <DisplayUnit name="um" factor="1000000.0"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="lbf" factor="0.2248089430997105"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
      <DisplayUnit name="kW" factor="0.001"/>
    </Unit>
    <Unit name="K">
      <BaseUnit K="1"/>
      <DisplayUnit name="degC" factor="1.0" offset="-273.15"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
      <DisplayUnit name="cpm" factor="60.0"/>
    </Unit>
    <Unit name="kg.m">
      <BaseUnit kg="1" m="1"/>
      <DisplayUnit name="oz*in" factor="1388.7386594322995"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="lbf.in" factor="8.850745791327185"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="rpm/s" factor="9.549296585513721"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Time">
      <Real quantity="Time" unit="s"/>
    </SimpleType>
    <SimpleType name="AngularVelocity">
      <Real quantity="AngularVelocity" unit="rad/s" displayUnit="rpm"/>
    </SimpleType>
    <SimpleType name="Acceleration">
      <Real quantity="Acceleration" unit="m/s2"/>
    </SimpleType>
    <SimpleType name="Displacement">
      <Real quantity="Length" unit="m" displayUnit="mil"/>
    </SimpleType>
    <SimpleType name="FilmThickness">
      <Real quantity="Length" unit="m" displayUnit="um"/>
    </SimpleType>
    <SimpleType name="Force">
      <Real quantity="Force" unit="N" displayUnit="lbf"/>
    </SimpleType>
    <SimpleType name="Power">
      <Real quantity="Power" unit="W" displayUnit="kW"/>
    </SimpleType>
    <SimpleType name="Ratio">
      <Real quantity="Dimensionless" unit="1"/>
    </SimpleType>
    <SimpleType name="Frequency">
      <Real quantity="Frequency" unit="Hz" displayUnit="cpm"/>
    </SimpleType>
    <SimpleType name="Temperature">
      <Real quantity="ThermodynamicTemperature" unit="K" displayUnit="degC"/>
    </SimpleType>
    <SimpleType name="Angle">
      <Real quantity="Angle" unit="rad" displayUnit="deg"/>
    </SimpleType>
    <SimpleType name="Torque">
      <Real quantity="Torque" unit="N.m" displayUnit="lbf.in"/>
    </SimpleType>
    <SimpleType name="AngularAcceleration">
      <Real quantity="AngularAcceleration" unit="rad/s2" displayUnit="rpm/s"/>
    </SimpleType>
    <SimpleType name="MomentOfInertia">
      <Real quantity="MomentOfInertia" unit="kg.m2"/>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: a call returned fmi2Error (always reported)"/>
    <Category name="logStatusWarning" description="Warnings: a call returned fmi2Warning"/>
    <Category name="logEvents" description="Life-cycle events: instantiation, initialization, parameters applied"/>
    <Category name="logCalls" description="Every FMI function call with its arguments (verbose)"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="0.01" tolerance="0.003" stepSize="0.0001"/>
  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="time" valueReference="0" causality="independent" variability="continuous"
        description="Simulation time">
      <Real declaredType="Time" unit="s"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="shaft.speed" valueReference="1" causality="input" variability="continuous"
        description="Prescribed shaft spin speed: held over a communication step, or extrapolated linearly with the first derivative given by fmi2SetRealInputDerivatives">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="rpm" min="0.0" max="50000.0" start="10471.975511965977"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="model_file" valueReference="1" causality="parameter" variability="fixed" initial="exact"
        description="Rotor model file (TOML or JSON); empty = resources/reference-turbo.toml; a relative path is relative to the FMU&apos;s resources directory">
      <String start=""/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="gravity" valueReference="2" causality="parameter" variability="fixed" initial="exact"
        description="Gravitational acceleration acting along -y">
      <Real declaredType="Acceleration" unit="m/s2" min="0.0" max="100.0" start="9.80665"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="solver.relative_tolerance" valueReference="3" causality="parameter" variability="fixed" initial="exact"
        description="Relative tolerance of the error-controlled time integrator (from 1e-4 up: Rosenbrock-W, fast; below: explicit Dormand-Prince 5(4))">
      <Real declaredType="Ratio" unit="1" min="1e-12" max="0.01" start="0.003"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="compressor_bearing.seized" valueReference="1" causality="parameter" variability="fixed" initial="exact"
        description="True seizes the compressor bearing ring to the shaft (it then acts as a plain journal bearing); false keeps the model file&apos;s">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="turbine_bearing.seized" valueReference="2" causality="parameter" variability="fixed" initial="exact"
        description="True seizes the turbine bearing ring to the shaft (it then acts as a plain journal bearing); false keeps the model file&apos;s">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="compressor_bearing.ring_speed_ratio" valueReference="4" causality="parameter" variability="fixed" initial="exact"
        description="Prescribed ring speed / shaft speed of the compressor bearing, in (0, 1] (1: the ring turns with the journal); 0 keeps the model file&apos;s ring speed (its ratio or its torque balance)">
      <Real declaredType="Ratio" unit="1" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="turbine_bearing.ring_speed_ratio" valueReference="5" causality="parameter" variability="fixed" initial="exact"
        description="Prescribed ring speed / shaft speed of the turbine bearing, in (0, 1] (1: the ring turns with the journal); 0 keeps the model file&apos;s ring speed (its ratio or its torque balance)">
      <Real declaredType="Ratio" unit="1" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="compressor_bearing.ring_torque_balance" valueReference="3" causality="parameter" variability="fixed" initial="exact"
        description="True: the compressor bearing ring spins as the torque balance of its two films gives (a state); false keeps the model file&apos;s ring speed unless ring_speed_ratio prescribes one">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="turbine_bearing.ring_torque_balance" valueReference="4" causality="parameter" variability="fixed" initial="exact"
        description="True: the turbine bearing ring spins as the torque balance of its two films gives (a state); false keeps the model file&apos;s ring speed unless ring_speed_ratio prescribes one">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="compressor_bearing.inner_clearance" valueReference="13" causality="parameter" variability="fixed" initial="exact"
        description="Radial clearance of the compressor bearing&apos;s inner film (journal to ring; of its only film for a plain journal); 0 keeps the model file&apos;s">
      <Real declaredType="Displacement" unit="m" displayUnit="mil" min="0.0" max="0.001" start="0.0"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="compressor_bearing.outer_clearance" valueReference="14" causality="parameter" variability="fixed" initial="exact"
        description="Radial clearance of the compressor bearing&apos;s outer film (ring to housing; floating bush only); 0 keeps the model file&apos;s">
      <Real declaredType="Displacement" unit="m" displayUnit="mil" min="0.0" max="0.001" start="0.0"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="turbine_bearing.inner_clearance" valueReference="15" causality="parameter" variability="fixed" initial="exact"
        description="Radial clearance of the turbine bearing&apos;s inner film (journal to ring; of its only film for a plain journal); 0 keeps the model file&apos;s">
      <Real declaredType="Displacement" unit="m" displayUnit="mil" min="0.0" max="0.001" start="0.0"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="turbine_bearing.outer_clearance" valueReference="16" causality="parameter" variability="fixed" initial="exact"
        description="Radial clearance of the turbine bearing&apos;s outer film (ring to housing; floating bush only); 0 keeps the model file&apos;s">
      <Real declaredType="Displacement" unit="m" displayUnit="mil" min="0.0" max="0.001" start="0.0"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="unbalance[1].phase_shift" valueReference="17" causality="parameter" variability="fixed" initial="exact"
        description="Added to the phase of the model&apos;s first unbalance (the reference turbo: compressor wheel); nonzero needs the model to have it">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="unbalance[2].phase_shift" valueReference="18" causality="parameter" variability="fixed" initial="exact"
        description="Added to the phase of the model&apos;s second unbalance (the reference turbo: turbine wheel); nonzero needs the model to have it">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="alford_scale" valueReference="6" causality="parameter" variability="fixed" initial="exact"
        description="Factor applied to every Alford aerodynamic cross-coupling stiffness of the model">
      <Real declaredType="Ratio" unit="1" min="0.0" max="1000.0" start="1.0"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="unbalance_scale" valueReference="7" causality="parameter" variability="fixed" initial="exact"
        description="Factor applied to every unbalance magnitude of the model">
      <Real declaredType="Ratio" unit="1" min="0.0" max="1000.0" start="1.0"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="oil.supply_temperature" valueReference="8" causality="input" variability="continuous"
        description="Oil supply temperature. With an [oil] in the model file, every film given by a temperature runs at that temperature plus (supply - 90 degC), i.e. keeps its rise over the supply, and takes the Walther viscosity of the oil there; a film given by a viscosity is scaled by mu(supply) / mu(90 degC). Without an [oil]: no effect">
      <Real declaredType="Temperature" unit="K" displayUnit="degC" min="223.15" max="473.15" start="363.15"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="oil.viscosity_scale" valueReference="9" causality="input" variability="continuous"
        description="Factor applied to every film viscosity (after the oil temperature law, if any)">
      <Real declaredType="Ratio" unit="1" min="0.01" max="100.0" start="1.0"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="outputs.pp_window" valueReference="10" causality="parameter" variability="fixed" initial="exact"
        description="Trailing window of the running outputs (p-p amplitudes, orbit diameters, whirl)">
      <Real declaredType="Time" unit="s" min="0.001" max="1.0" start="0.02"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="outputs.sample_interval" valueReference="11" causality="parameter" variability="fixed" initial="exact"
        description="Uniform sample interval of the running outputs (samples interpolated between integrator steps); the window must hold 16 to 131072 samples">
      <Real declaredType="Time" unit="s" min="1e-6" max="0.001" start="2e-5"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="outputs.whirl_threshold" valueReference="12" causality="parameter" variability="fixed" initial="exact"
        description="A sub-synchronous line is reported when its amplitude is at least this fraction of the synchronous (1x) amplitude (and at least 1 nm)">
      <Real declaredType="Ratio" unit="1" min="0.0" max="1000.0" start="0.1"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="probe[1].x" valueReference="100" causality="output" variability="continuous" initial="calculated"
        description="Horizontal displacement at probe 1 (reference model: compressor_nut)">
      <Real declaredType="Displacement" unit="m" displayUnit="mil"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="probe[1].y" valueReference="101" causality="output" variability="continuous" initial="calculated"
        description="Vertical displacement at probe 1 (reference model: compressor_nut)">
      <Real declaredType="Displacement" unit="m" displayUnit="mil"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="probe[2].x" valueReference="102" causality="output" variability="continuous" initial="calculated"
        description="Horizontal displacement at probe 2 (reference model: compressor_wheel)">
      <Real declaredType="Displacement" unit="m" displayUnit="mil"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="probe[2].y" valueReference="103" causality="output" variability="continuous" initial="calculated"
        description="Vertical displacement at probe 2 (reference model: compressor_wheel)">
      <Real declaredType="Displacement" unit="m" displayUnit="mil"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="probe[3].x" valueReference="104" causality="output" variability="continuous" initial="calculated"
        description="Horizontal displacement at probe 3 (reference model: compressor_journal)">
      <Real declaredType="Displacement" unit="m" displayUnit="mil"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="probe[3].y" valueReference="105" causality="output" variability="continuous" initial="calculated"
        description="Vertical displacement at probe 3 (reference model: compressor_journal)">
      <Real declaredType="Displacement" unit="m" displayUnit="mil"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="probe[4].x" valueReference="106" causality="output" variability="continuous" initial="calculated"
        description="Horizontal displacement at probe 4 (reference model: turbine_journal)">
      <Real declaredType="Displacement" unit="m" displayUnit="mil"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="probe[4].y" valueReference="107" causality="output" variability="continuous" initial="calculated"
        description="Vertical displacement at probe 4 (reference model: turbine_journal)">
      <Real declaredType="Displacement" unit="m" displayUnit="mil"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="probe[5].x" valueReference="108" causality="output" variability="continuous" initial="calculated"
        description="Horizontal displacement at probe 5 (reference model: turbine_wheel)">
      <Real declaredType="Displacement" unit="m" displayUnit="mil"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="probe[5].y" valueReference="109" causality="output" variability="continuous" initial="calculated"
        description="Vertical displacement at probe 5 (reference model: turbine_wheel)">
      <Real declaredType="Displacement" unit="m" displayUnit="mil"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="probe[1].pp_x" valueReference="110" causality="output" variability="continuous" initial="calculated"
        description="Peak-to-peak horizontal displacement at probe 1 over the trailing window outputs.pp_window (reference model: compressor_nut)">
      <Real declaredType="Displacement" unit="m" displayUnit="mil"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="probe[1].pp_y" valueReference="111" causality="output" variability="continuous" initial="calculated"
        description="Peak-to-peak vertical displacement at probe 1 over the trailing window outputs.pp_window (reference model: compressor_nut)">
      <Real declaredType="Displacement" unit="m" displayUnit="mil"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="probe[1].orbit_diameter" valueReference="112" causality="output" variability="continuous" initial="calculated"
        description="Orbit diameter (largest extent over 12 directions 15 degrees apart: at most 0.86 % below the true diameter) at probe 1 over the trailing window outputs.pp_window (reference model: compressor_nut)">
      <Real declaredType="Displacement" unit="m" displayUnit="mil"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="probe[2].pp_x" valueReference="113" causality="output" variability="continuous" initial="calculated"
        description="Peak-to-peak horizontal displacement at probe 2 over the trailing window outputs.pp_window (reference model: compressor_wheel)">
      <Real declaredType="Displacement" unit="m" displayUnit="mil"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="probe[2].pp_y" valueReference="114" causality="output" variability="continuous" initial="calculated"
        description="Peak-to-peak vertical displacement at probe 2 over the trailing window outputs.pp_window (reference model: compressor_wheel)">
      <Real declaredType="Displacement" unit="m" displayUnit="mil"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="probe[2].orbit_diameter" valueReference="115" causality="output" variability="continuous" initial="calculated"
        description="Orbit diameter (largest extent over 12 directions 15 degrees apart: at most 0.86 % below the true diameter) at probe 2 over the trailing window outputs.pp_window (reference model: compressor_wheel)">
      <Real declaredType="Displacement" unit="m" displayUnit="mil"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="probe[3].pp_x" valueReference="116" causality="output" variability="continuous" initial="calculated"
        description="Peak-to-peak horizontal displacement at probe 3 over the trailing window outputs.pp_window (reference model: compressor_journal)">
      <Real declaredType="Displacement" unit="m" displayUnit="mil"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="probe[3].pp_y" valueReference="117" causality="output" variability="continuous" initial="calculated"
        description="Peak-to-peak vertical displacement at probe 3 over the trailing window outputs.pp_window (reference model: compressor_journal)">
      <Real declaredType="Displacement" unit="m" displayUnit="mil"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="probe[3].orbit_diameter" valueReference="118" causality="output" variability="continuous" initial="calculated"
        description="Orbit diameter (largest extent over 12 directions 15 degrees apart: at most 0.86 % below the true diameter) at probe 3 over the trailing window outputs.pp_window (reference model: compressor_journal)">
      <Real declaredType="Displacement" unit="m" displayUnit="mil"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="probe[4].pp_x" valueReference="119" causality="output" variability="continuous" initial="calculated"
        description="Peak-to-peak horizontal displacement at probe 4 over the trailing window outputs.pp_window (reference model: turbine_journal)">
      <Real declaredType="Displacement" unit="m" displayUnit="mil"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="probe[4].pp_y" valueReference="120" causality="output" variability="continuous" initial="calculated"
        description="Peak-to-peak vertical displacement at probe 4 over the trailing window outputs.pp_window (reference model: turbine_journal)">
      <Real declaredType="Displacement" unit="m" displayUnit="mil"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="probe[4].orbit_diameter" valueReference="121" causality="output" variability="continuous" initial="calculated"
        description="Orbit diameter (largest extent over 12 directions 15 degrees apart: at most 0.86 % below the true diameter) at probe 4 over the trailing window outputs.pp_window (reference model: turbine_journal)">
      <Real declaredType="Displacement" unit="m" displayUnit="mil"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="probe[5].pp_x" valueReference="122" causality="output" variability="continuous" initial="calculated"
        description="Peak-to-peak horizontal displacement at probe 5 over the trailing window outputs.pp_window (reference model: turbine_wheel)">
      <Real declaredType="Displacement" unit="m" displayUnit="mil"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="probe[5].pp_y" valueReference="123" causality="output" variability="continuous" initial="calculated"
        description="Peak-to-peak vertical displacement at probe 5 over the trailing window outputs.pp_window (reference model: turbine_wheel)">
      <Real declaredType="Displacement" unit="m" displayUnit="mil"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="probe[5].orbit_diameter" valueReference="124" causality="output" variability="continuous" initial="calculated"
        description="Orbit diameter (largest extent over 12 directions 15 degrees apart: at most 0.86 % below the true diameter) at probe 5 over the trailing window outputs.pp_window (reference model: turbine_wheel)">
      <Real declaredType="Displacement" unit="m" displayUnit="mil"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="compressor_bearing.ring_speed" valueReference="200" causality="output" variability="continuous" initial="calculated"
        description="Ring spin speed of the compressor bearing">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="compressor_bearing.ring_speed_ratio_actual" valueReference="201" causality="output" variability="continuous" initial="calculated"
        description="Ring speed / shaft speed of the compressor bearing (0 at rest)">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="compressor_bearing.inner_eccentricity" valueReference="202" causality="output" variability="continuous" initial="calculated"
        description="Inner film eccentricity ratio of the compressor bearing">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="compressor_bearing.outer_eccentricity" valueReference="203" causality="output" variability="continuous" initial="calculated"
        description="Outer film eccentricity ratio of the compressor bearing">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="compressor_bearing.inner_min_film" valueReference="204" causality="output" variability="continuous" initial="calculated"
        description="Minimum inner film thickness of the compressor bearing">
      <Real declaredType="FilmThickness" unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="compressor_bearing.outer_min_film" valueReference="205" causality="output" variability="continuous" initial="calculated"
        description="Minimum outer film thickness of the compressor bearing">
      <Real declaredType="FilmThickness" unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="compressor_bearing.force_x" valueReference="206" causality="output" variability="continuous" initial="calculated"
        description="Horizontal force transmitted by the compressor bearing to the housing">
      <Real declaredType="Force" unit="N" displayUnit="lbf"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="compressor_bearing.force_y" valueReference="207" causality="output" variability="continuous" initial="calculated"
        description="Vertical force transmitted by the compressor bearing to the housing">
      <Real declaredType="Force" unit="N" displayUnit="lbf"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="compressor_bearing.friction_power" valueReference="208" causality="output" variability="continuous" initial="calculated"
        description="Friction power dissipated in both films of the compressor bearing">
      <Real declaredType="Power" unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="compressor_bearing.friction_torque" valueReference="209" causality="output" variability="continuous" initial="calculated"
        description="Drag torque of the compressor bearing&apos;s inner film on the journal (its only film when seized), as a loss: positive when it brakes the spin">
      <Real declaredType="Torque" unit="N.m" displayUnit="lbf.in"/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="turbine_bearing.ring_speed" valueReference="300" causality="output" variability="continuous" initial="calculated"
        description="Ring spin speed of the turbine bearing">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="turbine_bearing.ring_speed_ratio_actual" valueReference="301" causality="output" variability="continuous" initial="calculated"
        description="Ring speed / shaft speed of the turbine bearing (0 at rest)">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="turbine_bearing.inner_eccentricity" valueReference="302" causality="output" variability="continuous" initial="calculated"
        description="Inner film eccentricity ratio of the turbine bearing">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="turbine_bearing.outer_eccentricity" valueReference="303" causality="output" variability="continuous" initial="calculated"
        description="Outer film eccentricity ratio of the turbine bearing">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="turbine_bearing.inner_min_film" valueReference="304" causality="output" variability="continuous" initial="calculated"
        description="Minimum inner film thickness of the turbine bearing">
      <Real declaredType="FilmThickness" unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="turbine_bearing.outer_min_film" valueReference="305" causality="output" variability="continuous" initial="calculated"
        description="Minimum outer film thickness of the turbine bearing">
      <Real declaredType="FilmThickness" unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- 66 -->
    <ScalarVariable name="turbine_bearing.force_x" valueReference="306" causality="output" variability="continuous" initial="calculated"
        description="Horizontal force transmitted by the turbine bearing to the housing">
      <Real declaredType="Force" unit="N" displayUnit="lbf"/>
    </ScalarVariable>
    <!-- 67 -->
    <ScalarVariable name="turbine_bearing.force_y" valueReference="307" causality="output" variability="continuous" initial="calculated"
        description="Vertical force transmitted by the turbine bearing to the housing">
      <Real declaredType="Force" unit="N" displayUnit="lbf"/>
    </ScalarVariable>
    <!-- 68 -->
    <ScalarVariable name="turbine_bearing.friction_power" valueReference="308" causality="output" variability="continuous" initial="calculated"
        description="Friction power dissipated in both films of the turbine bearing">
      <Real declaredType="Power" unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <!-- 69 -->
    <ScalarVariable name="turbine_bearing.friction_torque" valueReference="309" causality="output" variability="continuous" initial="calculated"
        description="Drag torque of the turbine bearing&apos;s inner film on the journal (its only film when seized), as a loss: positive when it brakes the spin">
      <Real declaredType="Torque" unit="N.m" displayUnit="lbf.in"/>
    </ScalarVariable>
    <!-- 70 -->
    <ScalarVariable name="total_friction_power" valueReference="400" causality="output" variability="continuous" initial="calculated"
        description="Friction power of both bearings">
      <Real declaredType="Power" unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <!-- 71 -->
    <ScalarVariable name="whirl.frequency" valueReference="500" causality="output" variability="continuous" initial="calculated"
        description="Dominant forward sub-synchronous whirl frequency at probe 1 over the trailing window (0.05 to 0.95 of the running speed, synchronous line excluded); 0 when no line exceeds outputs.whirl_threshold x the 1x amplitude; updated every quarter window once a full window is sampled">
      <Real declaredType="Frequency" unit="Hz" displayUnit="cpm"/>
    </ScalarVariable>
    <!-- 72 -->
    <ScalarVariable name="whirl.frequency_ratio" valueReference="501" causality="output" variability="continuous" initial="calculated"
        description="whirl.frequency / running frequency (0 when no sub-synchronous line)">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- 73 -->
    <ScalarVariable name="whirl.amplitude" valueReference="502" causality="output" variability="continuous" initial="calculated"
        description="Radius of the forward circular whirl of the strongest sub-synchronous candidate line at probe 1 (also when below the threshold)">
      <Real declaredType="Displacement" unit="m" displayUnit="mil"/>
    </ScalarVariable>
    <!-- 74 -->
    <ScalarVariable name="whirl.synchronous_amplitude" valueReference="503" causality="output" variability="continuous" initial="calculated"
        description="Radius of the forward synchronous (1x) whirl at probe 1 over the trailing window">
      <Real declaredType="Displacement" unit="m" displayUnit="mil"/>
    </ScalarVariable>
    <!-- 75 -->
    <ScalarVariable name="shaft.angle" valueReference="600" causality="output" variability="continuous" initial="calculated"
        description="Rotor angle since the start time (the time integral of the shaft speed, not wrapped): the phase reference of the unbalance forces">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 76 -->
    <ScalarVariable name="shaft.running_speed" valueReference="601" causality="output" variability="continuous" initial="calculated"
        description="Shaft speed the rotor runs at: the input shaft.speed (along its line), or in free-shaft mode the speed from the torque balance">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- 77 -->
    <ScalarVariable name="shaft.acceleration" valueReference="602" causality="output" variability="continuous" initial="calculated"
        description="Time derivative of the shaft speed: in free-shaft mode (turbine.torque - compressor.torque - bearings&apos; and rubs&apos; friction torques) / shaft.polar_moment at the end of the step; with a prescribed speed the slope of its line over the step (0 while held)">
      <Real declaredType="AngularAcceleration" unit="rad/s2" displayUnit="rpm/s"/>
    </ScalarVariable>
    <!-- 78 -->
    <ScalarVariable name="shaft.net_torque" valueReference="603" causality="output" variability="continuous" initial="calculated"
        description="Net spin torque on the rotor, shaft.polar_moment x shaft.acceleration: in free-shaft mode turbine.torque - compressor.torque - the bearings&apos; and rubs&apos; friction torques">
      <Real declaredType="Torque" unit="N.m" displayUnit="lbf.in"/>
    </ScalarVariable>
    <!-- 79 -->
    <ScalarVariable name="shaft.rub_friction_torque" valueReference="604" causality="output" variability="continuous" initial="calculated"
        description="Sum of the wheel-tip rubs&apos; friction torques on the rotor, as a loss (0 out of contact)">
      <Real declaredType="Torque" unit="N.m" displayUnit="lbf.in"/>
    </ScalarVariable>
    <!-- 80 -->
    <ScalarVariable name="free_shaft" valueReference="9" causality="parameter" variability="fixed" initial="exact"
        description="True: free-shaft mode, the shaft speed follows the torque balance I_p dOmega/dt = turbine.torque - compressor.torque - bearings&apos; friction torques - rubs&apos; friction torques from shaft.start_speed on (shaft.speed is then ignored); false: the speed is the input shaft.speed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 81 -->
    <ScalarVariable name="shaft.start_speed" valueReference="21" causality="parameter" variability="fixed" initial="exact"
        description="Free-shaft mode: the shaft speed at the start time (the free speed must stay in (0, 50000) rad/s)">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="rpm" min="0.0" max="50000.0" start="10471.975511965977"/>
    </ScalarVariable>
    <!-- 82 -->
    <ScalarVariable name="turbine.torque" valueReference="19" causality="input" variability="continuous"
        description="Free-shaft mode: torque of the turbine on the shaft, driving for positive values; held over a communication step or extrapolated with its derivative. No effect with a prescribed speed">
      <Real declaredType="Torque" unit="N.m" displayUnit="lbf.in" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 83 -->
    <ScalarVariable name="compressor.torque" valueReference="20" causality="input" variability="continuous"
        description="Free-shaft mode: torque the compressor takes from the shaft, braking for positive values; held over a communication step or extrapolated with its derivative. No effect with a prescribed speed">
      <Real declaredType="Torque" unit="N.m" displayUnit="lbf.in" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 84 -->
    <ScalarVariable name="shaft.polar_moment" valueReference="708" causality="calculatedParameter" variability="fixed" initial="calculated"
        description="Polar moment of inertia of the rotor about its axis (shaft rho J L plus the disks&apos; polar inertias, in full: independent of the disks&apos; gyroscopic factor): the spin inertia of free-shaft mode">
      <Real declaredType="MomentOfInertia" unit="kg.m2"/>
    </ScalarVariable>
    <!-- 85 -->
    <ScalarVariable name="compressor_bearing.in_effect.seized" valueReference="5" causality="calculatedParameter" variability="fixed" initial="calculated"
        description="Whether the compressor bearing ring runs seized to the shaft (the model file&apos;s flag or the seized parameter)">
      <Boolean/>
    </ScalarVariable>
    <!-- 86 -->
    <ScalarVariable name="compressor_bearing.in_effect.ring_torque_balance" valueReference="6" causality="calculatedParameter" variability="fixed" initial="calculated"
        description="Whether the compressor bearing ring spin is a torque-balance state (as the model file says, or as the parameters change it)">
      <Boolean/>
    </ScalarVariable>
    <!-- 87 -->
    <ScalarVariable name="compressor_bearing.in_effect.ring_speed_ratio" valueReference="700" causality="calculatedParameter" variability="fixed" initial="calculated"
        description="The prescribed ring speed / shaft speed the compressor bearing runs with (the model file&apos;s or ring_speed_ratio); 0 when its ring spin is a torque-balance state">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- 88 -->
    <ScalarVariable name="compressor_bearing.in_effect.inner_clearance" valueReference="701" causality="calculatedParameter" variability="fixed" initial="calculated"
        description="The radial clearance of the compressor bearing&apos;s inner film the rotor runs with (the model file&apos;s or the parameter)">
      <Real declaredType="Displacement" unit="m" displayUnit="mil"/>
    </ScalarVariable>
    <!-- 89 -->
    <ScalarVariable name="compressor_bearing.in_effect.outer_clearance" valueReference="702" causality="calculatedParameter" variability="fixed" initial="calculated"
        description="The radial clearance of the compressor bearing&apos;s outer film the rotor runs with (the model file&apos;s or the parameter)">
      <Real declaredType="Displacement" unit="m" displayUnit="mil"/>
    </ScalarVariable>
    <!-- 90 -->
    <ScalarVariable name="turbine_bearing.in_effect.seized" valueReference="7" causality="calculatedParameter" variability="fixed" initial="calculated"
        description="Whether the turbine bearing ring runs seized to the shaft (the model file&apos;s flag or the seized parameter)">
      <Boolean/>
    </ScalarVariable>
    <!-- 91 -->
    <ScalarVariable name="turbine_bearing.in_effect.ring_torque_balance" valueReference="8" causality="calculatedParameter" variability="fixed" initial="calculated"
        description="Whether the turbine bearing ring spin is a torque-balance state (as the model file says, or as the parameters change it)">
      <Boolean/>
    </ScalarVariable>
    <!-- 92 -->
    <ScalarVariable name="turbine_bearing.in_effect.ring_speed_ratio" valueReference="703" causality="calculatedParameter" variability="fixed" initial="calculated"
        description="The prescribed ring speed / shaft speed the turbine bearing runs with (the model file&apos;s or ring_speed_ratio); 0 when its ring spin is a torque-balance state">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- 93 -->
    <ScalarVariable name="turbine_bearing.in_effect.inner_clearance" valueReference="704" causality="calculatedParameter" variability="fixed" initial="calculated"
        description="The radial clearance of the turbine bearing&apos;s inner film the rotor runs with (the model file&apos;s or the parameter)">
      <Real declaredType="Displacement" unit="m" displayUnit="mil"/>
    </ScalarVariable>
    <!-- 94 -->
    <ScalarVariable name="turbine_bearing.in_effect.outer_clearance" valueReference="705" causality="calculatedParameter" variability="fixed" initial="calculated"
        description="The radial clearance of the turbine bearing&apos;s outer film the rotor runs with (the model file&apos;s or the parameter)">
      <Real declaredType="Displacement" unit="m" displayUnit="mil"/>
    </ScalarVariable>
    <!-- 95 -->
    <ScalarVariable name="unbalance[1].in_effect.phase" valueReference="706" causality="calculatedParameter" variability="fixed" initial="calculated"
        description="Phase of the model&apos;s first unbalance with unbalance[1].phase_shift added; 0 when the model has no first unbalance">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 96 -->
    <ScalarVariable name="unbalance[2].in_effect.phase" valueReference="707" causality="calculatedParameter" variability="fixed" initial="calculated"
        description="Phase of the model&apos;s second unbalance with unbalance[2].phase_shift added; 0 when the model has no second unbalance">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
