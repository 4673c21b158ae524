<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from src/fmi/variables.rs by package-fmu (option write-model-description). Do not edit. -->
<fmiModelDescription
  fmiVersion="3.0"
  modelName="TurboRotor"
  instantiationToken="c02845e7-607f-7f11-4b4a-09550215d08c"
  description="Rotor dynamics of an automotive turbocharger on two floating-bush (full-floating ring) bearings: prescribed shaft speed and oil supply temperature in; probe displacements, running peak-to-peak amplitudes, sub-synchronous whirl, film eccentricities and thicknesses, transmitted forces and friction power out"
  author="TurboRotor contributors"
  version="0.1.0"
  copyright="Copyright (c) 2026 TurboRotor contributors"
  license="MIT OR Apache-2.0"
  generationTool="turborotor 0.1.0"
  generationDateAndTime="2026-12-13T00:00:00Z"
  variableNamingConvention="structured">
  <CoSimulation
    modelIdentifier="TurboRotor"
    needsExecutionTool="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canGetAndSetFMUState="true"
    canSerializeFMUState="true"
    providesDirectionalDerivatives="false"
    providesAdjointDerivatives="false"
    providesPerElementDependencies="false"
    canHandleVariableCommunicationStepSize="true"
    maxOutputDerivativeOrder="0"
    providesIntermediateUpdate="false"
    mightReturnEarlyFromDoStep="false"
    canReturnEarlyAfterIntermediateUpdate="false"
    hasEventMode="false"
    providesEvaluateDiscreteStates="false"/>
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
    <Float64Type name="Time" quantity="Time" unit="s"/>
    <Float64Type name="AngularVelocity" quantity="AngularVelocity" unit="rad/s" displayUnit="rpm"/>
    <Float64Type name="Acceleration" quantity="Acceleration" unit="m/s2"/>
    <Float64Type name="Displacement" quantity="Length" unit="m" displayUnit="mil"/>
    <Float64Type name="FilmThickness" quantity="Length" unit="m" displayUnit="um"/>
    <Float64Type name="Force" quantity="Force" unit="N" displayUnit="lbf"/>
    <Float64Type name="Power" quantity="Power" unit="W" displayUnit="kW"/>
    <Float64Type name="Ratio" quantity="Dimensionless" unit="1"/>
    <Float64Type name="Frequency" quantity="Frequency" unit="Hz" displayUnit="cpm"/>
    <Float64Type name="Temperature" quantity="ThermodynamicTemperature" unit="K" displayUnit="degC"/>
    <Float64Type name="Angle" quantity="Angle" unit="rad" displayUnit="deg"/>
    <Float64Type name="Torque" quantity="Torque" unit="N.m" displayUnit="lbf.in"/>
    <Float64Type name="AngularAcceleration" quantity="AngularAcceleration" unit="rad/s2" displayUnit="rpm/s"/>
    <Float64Type name="MomentOfInertia" quantity="MomentOfInertia" unit="kg.m2"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: a call returned fmi3Error (always reported)"/>
    <Category name="logStatusWarning" description="Warnings: a call returned fmi3Warning"/>
    <Category name="logEvents" description="Life-cycle events: instantiation, initialization, parameters applied"/>
    <Category name="logCalls" description="Every FMI function call with its arguments (verbose)"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="0.01" tolerance="0.003" stepSize="0.0001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"
      description="Simulation time" declaredType="Time" unit="s"/>
    <Float64 name="shaft.speed" valueReference="1" causality="input" variability="continuous"
      description="Prescribed shaft spin speed: held over a communication step" declaredType="AngularVelocity" unit="rad/s" displayUnit="rpm" min="0.0" max="50000.0" start="10471.975511965977"/>
    <String name="model_file" valueReference="200001" causality="parameter" variability="fixed" initial="exact"
      description="Rotor model file (TOML or JSON); empty = resources/reference-turbo.toml; a relative path is relative to the FMU&apos;s resources directory">
      <Start value=""/>
    </String>
    <Float64 name="gravity" valueReference="2" causality="parameter" variability="fixed" initial="exact"
      description="Gravitational acceleration acting along -y" declaredType="Acceleration" unit="m/s2" min="0.0" max="100.0" start="9.80665"/>
    <Float64 name="solver.relative_tolerance" valueReference="3" causality="parameter" variability="fixed" initial="exact"
      description="Relative tolerance of the error-controlled time integrator (from 1e-4 up: Rosenbrock-W, fast; below: explicit Dormand-Prince 5(4))" declaredType="Ratio" unit="1" min="1e-12" max="0.01" start="0.003"/>
    <Boolean name="compressor_bearing.seized" valueReference="100001" causality="parameter" variability="fixed" initial="exact"
      description="True seizes the compressor bearing ring to the shaft (it then acts as a plain journal bearing); false keeps the model file&apos;s" start="false"/>
    <Boolean name="turbine_bearing.seized" valueReference="100002" causality="parameter" variability="fixed" initial="exact"
      description="True seizes the turbine bearing ring to the shaft (it then acts as a plain journal bearing); false keeps the model file&apos;s" start="false"/>
    <Float64 name="compressor_bearing.ring_speed_ratio" valueReference="4" causality="parameter" variability="fixed" initial="exact"
      description="Prescribed ring speed / shaft speed of the compressor bearing, in (0, 1] (1: the ring turns with the journal); 0 keeps the model file&apos;s ring speed (its ratio or its torque balance)" declaredType="Ratio" unit="1" min="0.0" max="1.0" start="0.0"/>
    <Float64 name="turbine_bearing.ring_speed_ratio" valueReference="5" causality="parameter" variability="fixed" initial="exact"
      description="Prescribed ring speed / shaft speed of the turbine bearing, in (0, 1] (1: the ring turns with the journal); 0 keeps the model file&apos;s ring speed (its ratio or its torque balance)" declaredType="Ratio" unit="1" min="0.0" max="1.0" start="0.0"/>
    <Boolean name="compressor_bearing.ring_torque_balance" valueReference="100003" causality="parameter" variability="fixed" initial="exact"
      description="True: the compressor bearing ring spins as the torque balance of its two films gives (a state); false keeps the model file&apos;s ring speed unless ring_speed_ratio prescribes one" start="false"/>
    <Boolean name="turbine_bearing.ring_torque_balance" valueReference="100004" causality="parameter" variability="fixed" initial="exact"
      description="True: the turbine bearing ring spins as the torque balance of its two films gives (a state); false keeps the model file&apos;s ring speed unless ring_speed_ratio prescribes one" start="false"/>
    <Float64 name="compressor_bearing.inner_clearance" valueReference="13" causality="parameter" variability="fixed" initial="exact"
      description="Radial clearance of the compressor bearing&apos;s inner film (journal to ring; of its only film for a plain journal); 0 keeps the model file&apos;s" declaredType="Displacement" unit="m" displayUnit="mil" min="0.0" max="0.001" start="0.0"/>
    <Float64 name="compressor_bearing.outer_clearance" valueReference="14" causality="parameter" variability="fixed" initial="exact"
      description="Radial clearance of the compressor bearing&apos;s outer film (ring to housing; floating bush only); 0 keeps the model file&apos;s" declaredType="Displacement" unit="m" displayUnit="mil" min="0.0" max="0.001" start="0.0"/>
    <Float64 name="turbine_bearing.inner_clearance" valueReference="15" causality="parameter" variability="fixed" initial="exact"
      description="Radial clearance of the turbine bearing&apos;s inner film (journal to ring; of its only film for a plain journal); 0 keeps the model file&apos;s" declaredType="Displacement" unit="m" displayUnit="mil" min="0.0" max="0.001" start="0.0"/>
    <Float64 name="turbine_bearing.outer_clearance" valueReference="16" causality="parameter" variability="fixed" initial="exact"
      description="Radial clearance of the turbine bearing&apos;s outer film (ring to housing; floating bush only); 0 keeps the model file&apos;s" declaredType="Displacement" unit="m" displayUnit="mil" min="0.0" max="0.001" start="0.0"/>
    <Float64 name="unbalance[1].phase_shift" valueReference="17" causality="parameter" variability="fixed" initial="exact"
      description="Added to the phase of the model&apos;s first unbalance (the reference turbo: compressor wheel); nonzero needs the model to have it" declaredType="Angle" unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0"/>
    <Float64 name="unbalance[2].phase_shift" valueReference="18" causality="parameter" variability="fixed" initial="exact"
      description="Added to the phase of the model&apos;s second unbalance (the reference turbo: turbine wheel); nonzero needs the model to have it" declaredType="Angle" unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0"/>
    <Float64 name="alford_scale" valueReference="6" causality="parameter" variability="fixed" initial="exact"
      description="Factor applied to every Alford aerodynamic cross-coupling stiffness of the model" declaredType="Ratio" unit="1" min="0.0" max="1000.0" start="1.0"/>
    <Float64 name="unbalance_scale" valueReference="7" causality="parameter" variability="fixed" initial="exact"
      description="Factor applied to every unbalance magnitude of the model" declaredType="Ratio" unit="1" min="0.0" max="1000.0" start="1.0"/>
    <Float64 name="oil.supply_temperature" valueReference="8" causality="input" variability="continuous"
      description="Oil supply temperature. With an [oil] in the model file, every film given by a temperature runs at that temperature plus (supply - 90 degC), i.e. keeps its rise over the supply, and takes the Walther viscosity of the oil there; a film given by a viscosity is scaled by mu(supply) / mu(90 degC). Without an [oil]: no effect" declaredType="Temperature" unit="K" displayUnit="degC" min="223.15" max="473.15" start="363.15"/>
    <Float64 name="oil.viscosity_scale" valueReference="9" causality="input" variability="continuous"
      description="Factor applied to every film viscosity (after the oil temperature law, if any)" declaredType="Ratio" unit="1" min="0.01" max="100.0" start="1.0"/>
    <Float64 name="outputs.pp_window" valueReference="10" causality="parameter" variability="fixed" initial="exact"
      description="Trailing window of the running outputs (p-p amplitudes, orbit diameters, whirl)" declaredType="Time" unit="s" min="0.001" max="1.0" start="0.02"/>
    <Float64 name="outputs.sample_interval" valueReference="11" causality="parameter" variability="fixed" initial="exact"
      description="Uniform sample interval of the running outputs (samples interpolated between integrator steps); the window must hold 16 to 131072 samples" declaredType="Time" unit="s" min="1e-6" max="0.001" start="2e-5"/>
    <Float64 name="outputs.whirl_threshold" valueReference="12" causality="parameter" variability="fixed" initial="exact"
      description="A sub-synchronous line is reported when its amplitude is at least this fraction of the synchronous (1x) amplitude (and at least 1 nm)" declaredType="Ratio" unit="1" min="0.0" max="1000.0" start="0.1"/>
    <Float64 name="probe[1].x" valueReference="100" causality="output" variability="continuous" initial="calculated"
      description="Horizontal displacement at probe 1 (reference model: compressor_nut)" declaredType="Displacement" unit="m" displayUnit="mil"/>
    <Float64 name="probe[1].y" valueReference="101" causality="output" variability="continuous" initial="calculated"
      description="Vertical displacement at probe 1 (reference model: compressor_nut)" declaredType="Displacement" unit="m" displayUnit="mil"/>
    <Float64 name="probe[2].x" valueReference="102" causality="output" variability="continuous" initial="calculated"
      description="Horizontal displacement at probe 2 (reference model: compressor_wheel)" declaredType="Displacement" unit="m" displayUnit="mil"/>
    <Float64 name="probe[2].y" valueReference="103" causality="output" variability="continuous" initial="calculated"
      description="Vertical displacement at probe 2 (reference model: compressor_wheel)" declaredType="Displacement" unit="m" displayUnit="mil"/>
    <Float64 name="probe[3].x" valueReference="104" causality="output" variability="continuous" initial="calculated"
      description="Horizontal displacement at probe 3 (reference model: compressor_journal)" declaredType="Displacement" unit="m" displayUnit="mil"/>
    <Float64 name="probe[3].y" valueReference="105" causality="output" variability="continuous" initial="calculated"
      description="Vertical displacement at probe 3 (reference model: compressor_journal)" declaredType="Displacement" unit="m" displayUnit="mil"/>
    <Float64 name="probe[4].x" valueReference="106" causality="output" variability="continuous" initial="calculated"
      description="Horizontal displacement at probe 4 (reference model: turbine_journal)" declaredType="Displacement" unit="m" displayUnit="mil"/>
    <Float64 name="probe[4].y" valueReference="107" causality="output" variability="continuous" initial="calculated"
      description="Vertical displacement at probe 4 (reference model: turbine_journal)" declaredType="Displacement" unit="m" displayUnit="mil"/>
    <Float64 name="probe[5].x" valueReference="108" causality="output" variability="continuous" initial="calculated"
      description="Horizontal displacement at probe 5 (reference model: turbine_wheel)" declaredType="Displacement" unit="m" displayUnit="mil"/>
    <Float64 name="probe[5].y" valueReference="109" causality="output" variability="continuous" initial="calculated"
      description="Vertical displacement at probe 5 (reference model: turbine_wheel)" declaredType="Displacement" unit="m" displayUnit="mil"/>
    <Float64 name="probe[1].pp_x" valueReference="110" causality="output" variability="continuous" initial="calculated"
      description="Peak-to-peak horizontal displacement at probe 1 over the trailing window outputs.pp_window (reference model: compressor_nut)" declaredType="Displacement" unit="m" displayUnit="mil"/>
    <Float64 name="probe[1].pp_y" valueReference="111" causality="output" variability="continuous" initial="calculated"
      description="Peak-to-peak vertical displacement at probe 1 over the trailing window outputs.pp_window (reference model: compressor_nut)" declaredType="Displacement" unit="m" displayUnit="mil"/>
    <Float64 name="probe[1].orbit_diameter" valueReference="112" causality="output" variability="continuous" initial="calculated"
      description="Orbit diameter (largest extent over 12 directions 15 degrees apart: at most 0.86 % below the true diameter) at probe 1 over the trailing window outputs.pp_window (reference model: compressor_nut)" declaredType="Displacement" unit="m" displayUnit="mil"/>
    <Float64 name="probe[2].pp_x" valueReference="113" causality="output" variability="continuous" initial="calculated"
      description="Peak-to-peak horizontal displacement at probe 2 over the trailing window outputs.pp_window (reference model: compressor_wheel)" declaredType="Displacement" unit="m" displayUnit="mil"/>
    <Float64 name="probe[2].pp_y" valueReference="114" causality="output" variability="continuous" initial="calculated"
      description="Peak-to-peak vertical displacement at probe 2 over the trailing window outputs.pp_window (reference model: compressor_wheel)" declaredType="Displacement" unit="m" displayUnit="mil"/>
    <Float64 name="probe[2].orbit_diameter" valueReference="115" causality="output" variability="continuous" initial="calculated"
      description="Orbit diameter (largest extent over 12 directions 15 degrees apart: at most 0.86 % below the true diameter) at probe 2 over the trailing window outputs.pp_window (reference model: compressor_wheel)" declaredType="Displacement" unit="m" displayUnit="mil"/>
    <Float64 name="probe[3].pp_x" valueReference="116" causality="output" variability="continuous" initial="calculated"
      description="Peak-to-peak horizontal displacement at probe 3 over the trailing window outputs.pp_window (reference model: compressor_journal)" declaredType="Displacement" unit="m" displayUnit="mil"/>
    <Float64 name="probe[3].pp_y" valueReference="117" causality="output" variability="continuous" initial="calculated"
      description="Peak-to-peak vertical displacement at probe 3 over the trailing window outputs.pp_window (reference model: compressor_journal)" declaredType="Displacement" unit="m" displayUnit="mil"/>
    <Float64 name="probe[3].orbit_diameter" valueReference="118" causality="output" variability="continuous" initial="calculated"
      description="Orbit diameter (largest extent over 12 directions 15 degrees apart: at most 0.86 % below the true diameter) at probe 3 over the trailing window outputs.pp_window (reference model: compressor_journal)" declaredType="Displacement" unit="m" displayUnit="mil"/>
    <Float64 name="probe[4].pp_x" valueReference="119" causality="output" variability="continuous" initial="calculated"
      description="Peak-to-peak horizontal displacement at probe 4 over the trailing window outputs.pp_window (reference model: turbine_journal)" declaredType="Displacement" unit="m" displayUnit="mil"/>
    <Float64 name="probe[4].pp_y" valueReference="120" causality="output" variability="continuous" initial="calculated"
      description="Peak-to-peak vertical displacement at probe 4 over the trailing window outputs.pp_window (reference model: turbine_journal)" declaredType="Displacement" unit="m" displayUnit="mil"/>
    <Float64 name="probe[4].orbit_diameter" valueReference="121" causality="output" variability="continuous" initial="calculated"
      description="Orbit diameter (largest extent over 12 directions 15 degrees apart: at most 0.86 % below the true diameter) at probe 4 over the trailing window outputs.pp_window (reference model: turbine_journal)" declaredType="Displacement" unit="m" displayUnit="mil"/>
    <Float64 name="probe[5].pp_x" valueReference="122" causality="output" variability="continuous" initial="calculated"
      description="Peak-to-peak horizontal displacement at probe 5 over the trailing window outputs.pp_window (reference model: turbine_wheel)" declaredType="Displacement" unit="m" displayUnit="mil"/>
    <Float64 name="probe[5].pp_y" valueReference="123" causality="output" variability="continuous" initial="calculated"
      description="Peak-to-peak vertical displacement at probe 5 over the trailing window outputs.pp_window (reference model: turbine_wheel)" declaredType="Displacement" unit="m" displayUnit="mil"/>
    <Float64 name="probe[5].orbit_diameter" valueReference="124" causality="output" variability="continuous" initial="calculated"
      description="Orbit diameter (largest extent over 12 directions 15 degrees apart: at most 0.86 % below the true diameter) at probe 5 over the trailing window outputs.pp_window (reference model: turbine_wheel)" declaredType="Displacement" unit="m" displayUnit="mil"/>
    <Float64 name="compressor_bearing.ring_speed" valueReference="200" causality="output" variability="continuous" initial="calculated"
      description="Ring spin speed of the compressor bearing" declaredType="AngularVelocity" unit="rad/s" displayUnit="rpm"/>
    <Float64 name="compressor_bearing.ring_speed_ratio_actual" valueReference="201" causality="output" variability="continuous" initial="calculated"
      description="Ring speed / shaft speed of the compressor bearing (0 at rest)" declaredType="Ratio" unit="1"/>
    <Float64 name="compressor_bearing.inner_eccentricity" valueReference="202" causality="output" variability="continuous" initial="calculated"
      description="Inner film eccentricity ratio of the compressor bearing" declaredType="Ratio" unit="1"/>
    <Float64 name="compressor_bearing.outer_eccentricity" valueReference="203" causality="output" variability="continuous" initial="calculated"
      description="Outer film eccentricity ratio of the compressor bearing" declaredType="Ratio" unit="1"/>
    <Float64 name="compressor_bearing.inner_min_film" valueReference="204" causality="output" variability="continuous" initial="calculated"
      description="Minimum inner film thickness of the compressor bearing" declaredType="FilmThickness" unit="m" displayUnit="um"/>
    <Float64 name="compressor_bearing.outer_min_film" valueReference="205" causality="output" variability="continuous" initial="calculated"
      description="Minimum outer film thickness of the compressor bearing" declaredType="FilmThickness" unit="m" displayUnit="um"/>
    <Float64 name="compressor_bearing.force_x" valueReference="206" causality="output" variability="continuous" initial="calculated"
      description="Horizontal force transmitted by the compressor bearing to the housing" declaredType="Force" unit="N" displayUnit="lbf"/>
    <Float64 name="compressor_bearing.force_y" valueReference="207" causality="output" variability="continuous" initial="calculated"
      description="Vertical force transmitted by the compressor bearing to the housing" declaredType="Force" unit="N" displayUnit="lbf"/>
    <Float64 name="compressor_bearing.friction_power" valueReference="208" causality="output" variability="continuous" initial="calculated"
      description="Friction power dissipated in both films of the compressor bearing" declaredType="Power" unit="W" displayUnit="kW"/>
    <Float64 name="compressor_bearing.friction_torque" valueReference="209" causality="output" variability="continuous" initial="calculated"
      description="Drag torque of the compressor bearing&apos;s inner film on the journal (its only film when seized), as a loss: positive when it brakes the spin" declaredType="Torque" unit="N.m" displayUnit="lbf.in"/>
    <Float64 name="turbine_bearing.ring_speed" valueReference="300" causality="output" variability="continuous" initial="calculated"
      description="Ring spin speed of the turbine bearing" declaredType="AngularVelocity" unit="rad/s" displayUnit="rpm"/>
    <Float64 name="turbine_bearing.ring_speed_ratio_actual" valueReference="301" causality="output" variability="continuous" initial="calculated"
      description="Ring speed / shaft speed of the turbine bearing (0 at rest)" declaredType="Ratio" unit="1"/>
    <Float64 name="turbine_bearing.inner_eccentricity" valueReference="302" causality="output" variability="continuous" initial="calculated"
      description="Inner film eccentricity ratio of the turbine bearing" declaredType="Ratio" unit="1"/>
    <Float64 name="turbine_bearing.outer_eccentricity" valueReference="303" causality="output" variability="continuous" initial="calculated"
      description="Outer film eccentricity ratio of the turbine bearing" declaredType="Ratio" unit="1"/>
    <Float64 name="turbine_bearing.inner_min_film" valueReference="304" causality="output" variability="continuous" initial="calculated"
      description="Minimum inner film thickness of the turbine bearing" declaredType="FilmThickness" unit="m" displayUnit="um"/>
    <Float64 name="turbine_bearing.outer_min_film" valueReference="305" causality="output" variability="continuous" initial="calculated"
      description="Minimum outer film thickness of the turbine bearing" declaredType="FilmThickness" unit="m" displayUnit="um"/>
    <Float64 name="turbine_bearing.force_x" valueReference="306" causality="output" variability="continuous" initial="calculated"
      description="Horizontal force transmitted by the turbine bearing to the housing" declaredType="Force" unit="N" displayUnit="lbf"/>
    <Float64 name="turbine_bearing.force_y" valueReference="307" causality="output" variability="continuous" initial="calculated"
      description="Vertical force transmitted by the turbine bearing to the housing" declaredType="Force" unit="N" displayUnit="lbf"/>
    <Float64 name="turbine_bearing.friction_power" valueReference="308" causality="output" variability="continuous" initial="calculated"
      description="Friction power dissipated in both films of the turbine bearing" declaredType="Power" unit="W" displayUnit="kW"/>
    <Float64 name="turbine_bearing.friction_torque" valueReference="309" causality="output" variability="continuous" initial="calculated"
      description="Drag torque of the turbine bearing&apos;s inner film on the journal (its only film when seized), as a loss: positive when it brakes the spin" declaredType="Torque" unit="N.m" displayUnit="lbf.in"/>
    <Float64 name="total_friction_power" valueReference="400" causality="output" variability="continuous" initial="calculated"
      description="Friction power of both bearings" declaredType="Power" unit="W" displayUnit="kW"/>
    <Float64 name="whirl.frequency" valueReference="500" causality="output" variability="continuous" initial="calculated"
      description="Dominant forward sub-synchronous whirl frequency at probe 1 over the trailing window (0.05 to 0.95 of the running speed, synchronous line excluded); 0 when no line exceeds outputs.whirl_threshold x the 1x amplitude; updated every quarter window once a full window is sampled" declaredType="Frequency" unit="Hz" displayUnit="cpm"/>
    <Float64 name="whirl.frequency_ratio" valueReference="501" causality="output" variability="continuous" initial="calculated"
      description="whirl.frequency / running frequency (0 when no sub-synchronous line)" declaredType="Ratio" unit="1"/>
    <Float64 name="whirl.amplitude" valueReference="502" causality="output" variability="continuous" initial="calculated"
      description="Radius of the forward circular whirl of the strongest sub-synchronous candidate line at probe 1 (also when below the threshold)" declaredType="Displacement" unit="m" displayUnit="mil"/>
    <Float64 name="whirl.synchronous_amplitude" valueReference="503" causality="output" variability="continuous" initial="calculated"
      description="Radius of the forward synchronous (1x) whirl at probe 1 over the trailing window" declaredType="Displacement" unit="m" displayUnit="mil"/>
    <Float64 name="shaft.angle" valueReference="600" causality="output" variability="continuous" initial="calculated"
      description="Rotor angle since the start time (the time integral of the shaft speed, not wrapped): the phase reference of the unbalance forces" declaredType="Angle" unit="rad" displayUnit="deg"/>
    <Float64 name="shaft.running_speed" valueReference="601" causality="output" variability="continuous" initial="calculated"
      description="Shaft speed the rotor runs at: the input shaft.speed (along its line), or in free-shaft mode the speed from the torque balance" declaredType="AngularVelocity" unit="rad/s" displayUnit="rpm"/>
    <Float64 name="shaft.acceleration" valueReference="602" causality="output" variability="continuous" initial="calculated"
      description="Time derivative of the shaft speed: in free-shaft mode (turbine.torque - compressor.torque - bearings&apos; and rubs&apos; friction torques) / shaft.polar_moment at the end of the step; with a prescribed speed the slope of its line over the step (0 while held)" declaredType="AngularAcceleration" unit="rad/s2" displayUnit="rpm/s"/>
    <Float64 name="shaft.net_torque" valueReference="603" causality="output" variability="continuous" initial="calculated"
      description="Net spin torque on the rotor, shaft.polar_moment x shaft.acceleration: in free-shaft mode turbine.torque - compressor.torque - the bearings&apos; and rubs&apos; friction torques" declaredType="Torque" unit="N.m" displayUnit="lbf.in"/>
    <Float64 name="shaft.rub_friction_torque" valueReference="604" causality="output" variability="continuous" initial="calculated"
      description="Sum of the wheel-tip rubs&apos; friction torques on the rotor, as a loss (0 out of contact)" declaredType="Torque" unit="N.m" displayUnit="lbf.in"/>
    <Boolean name="free_shaft" valueReference="100009" causality="parameter" variability="fixed" initial="exact"
      description="True: free-shaft mode, the shaft speed follows the torque balance I_p dOmega/dt = turbine.torque - compressor.torque - bearings&apos; friction torques - rubs&apos; friction torques from shaft.start_speed on (shaft.speed is then ignored); false: the speed is the input shaft.speed" start="false"/>
    <Float64 name="shaft.start_speed" valueReference="21" causality="parameter" variability="fixed" initial="exact"
      description="Free-shaft mode: the shaft speed at the start time (the free speed must stay in (0, 50000) rad/s)" declaredType="AngularVelocity" unit="rad/s" displayUnit="rpm" min="0.0" max="50000.0" start="10471.975511965977"/>
    <Float64 name="turbine.torque" valueReference="19" causality="input" variability="continuous"
      description="Free-shaft mode: torque of the turbine on the shaft, driving for positive values; held over a communication step or extrapolated with its derivative. No effect with a prescribed speed" declaredType="Torque" unit="N.m" displayUnit="lbf.in" min="-1000.0" max="1000.0" start="0.0"/>
    <Float64 name="compressor.torque" valueReference="20" causality="input" variability="continuous"
      description="Free-shaft mode: torque the compressor takes from the shaft, braking for positive values; held over a communication step or extrapolated with its derivative. No effect with a prescribed speed" declaredType="Torque" unit="N.m" displayUnit="lbf.in" min="-1000.0" max="1000.0" start="0.0"/>
    <Float64 name="shaft.polar_moment" valueReference="708" causality="calculatedParameter" variability="fixed" initial="calculated"
      description="Polar moment of inertia of the rotor about its axis (shaft rho J L plus the disks&apos; polar inertias, in full: independent of the disks&apos; gyroscopic factor): the spin inertia of free-shaft mode" declaredType="MomentOfInertia" unit="kg.m2"/>
    <Boolean name="compressor_bearing.in_effect.seized" valueReference="100005" causality="calculatedParameter" variability="fixed" initial="calculated"
      description="Whether the compressor bearing ring runs seized to the shaft (the model file&apos;s flag or the seized parameter)"/>
    <Boolean name="compressor_bearing.in_effect.ring_torque_balance" valueReference="100006" causality="calculatedParameter" variability="fixed" initial="calculated"
      description="Whether the compressor bearing ring spin is a torque-balance state (as the model file says, or as the parameters change it)"/>
    <Float64 name="compressor_bearing.in_effect.ring_speed_ratio" valueReference="700" causality="calculatedParameter" variability="fixed" initial="calculated"
      description="The prescribed ring speed / shaft speed the compressor bearing runs with (the model file&apos;s or ring_speed_ratio); 0 when its ring spin is a torque-balance state" declaredType="Ratio" unit="1"/>
    <Float64 name="compressor_bearing.in_effect.inner_clearance" valueReference="701" causality="calculatedParameter" variability="fixed" initial="calculated"
      description="The radial clearance of the compressor bearing&apos;s inner film the rotor runs with (the model file&apos;s or the parameter)" declaredType="Displacement" unit="m" displayUnit="mil"/>
    <Float64 name="compressor_bearing.in_effect.outer_clearance" valueReference="702" causality="calculatedParameter" variability="fixed" initial="calculated"
      description="The radial clearance of the compressor bearing&apos;s outer film the rotor runs with (the model file&apos;s or the parameter)" declaredType="Displacement" unit="m" displayUnit="mil"/>
    <Boolean name="turbine_bearing.in_effect.seized" valueReference="100007" causality="calculatedParameter" variability="fixed" initial="calculated"
      description="Whether the turbine bearing ring runs seized to the shaft (the model file&apos;s flag or the seized parameter)"/>
    <Boolean name="turbine_bearing.in_effect.ring_torque_balance" valueReference="100008" causality="calculatedParameter" variability="fixed" initial="calculated"
      description="Whether the turbine bearing ring spin is a torque-balance state (as the model file says, or as the parameters change it)"/>
    <Float64 name="turbine_bearing.in_effect.ring_speed_ratio" valueReference="703" causality="calculatedParameter" variability="fixed" initial="calculated"
      description="The prescribed ring speed / shaft speed the turbine bearing runs with (the model file&apos;s or ring_speed_ratio); 0 when its ring spin is a torque-balance state" declaredType="Ratio" unit="1"/>
    <Float64 name="turbine_bearing.in_effect.inner_clearance" valueReference="704" causality="calculatedParameter" variability="fixed" initial="calculated"
      description="The radial clearance of the turbine bearing&apos;s inner film the rotor runs with (the model file&apos;s or the parameter)" declaredType="Displacement" unit="m" displayUnit="mil"/>
    <Float64 name="turbine_bearing.in_effect.outer_clearance" valueReference="705" causality="calculatedParameter" variability="fixed" initial="calculated"
      description="The radial clearance of the turbine bearing&apos;s outer film the rotor runs with (the model file&apos;s or the parameter)" declaredType="Displacement" unit="m" displayUnit="mil"/>
    <Float64 name="unbalance[1].in_effect.phase" valueReference="706" causality="calculatedParameter" variability="fixed" initial="calculated"
      description="Phase of the model&apos;s first unbalance with unbalance[1].phase_shift added; 0 when the model has no first unbalance" declaredType="Angle" unit="rad" displayUnit="deg"/>
    <Float64 name="unbalance[2].in_effect.phase" valueReference="707" causality="calculatedParameter" variability="fixed" initial="calculated"
      description="Phase of the model&apos;s second unbalance with unbalance[2].phase_shift added; 0 when the model has no second unbalance" declaredType="Angle" unit="rad" displayUnit="deg"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="100" dependencies=""/>
    <Output valueReference="101" dependencies=""/>
    <Output valueReference="102" dependencies=""/>
    <Output valueReference="103" dependencies=""/>
    <Output valueReference="104" dependencies=""/>
    <Output valueReference="105" dependencies=""/>
    <Output valueReference="106" dependencies=""/>
    <Output valueReference="107" dependencies=""/>
    <Output valueReference="108" dependencies=""/>
    <Output valueReference="109" dependencies=""/>
    <Output valueReference="110" dependencies=""/>
    <Output valueReference="111" dependencies=""/>
    <Output valueReference="112" dependencies=""/>
    <Output valueReference="113" dependencies=""/>
    <Output valueReference="114" dependencies=""/>
    <Output valueReference="115" dependencies=""/>
    <Output valueReference="116" dependencies=""/>
    <Output valueReference="117" dependencies=""/>
    <Output valueReference="118" dependencies=""/>
    <Output valueReference="119" dependencies=""/>
    <Output valueReference="120" dependencies=""/>
    <Output valueReference="121" dependencies=""/>
    <Output valueReference="122" dependencies=""/>
    <Output valueReference="123" dependencies=""/>
    <Output valueReference="124" dependencies=""/>
    <Output valueReference="200" dependencies=""/>
    <Output valueReference="201" dependencies=""/>
    <Output valueReference="202" dependencies=""/>
    <Output valueReference="203" dependencies=""/>
    <Output valueReference="204" dependencies=""/>
    <Output valueReference="205" dependencies=""/>
    <Output valueReference="206" dependencies=""/>
    <Output valueReference="207" dependencies=""/>
    <Output valueReference="208" dependencies=""/>
    <Output valueReference="209" dependencies=""/>
    <Output valueReference="300" dependencies=""/>
    <Output valueReference="301" dependencies=""/>
    <Output valueReference="302" dependencies=""/>
    <Output valueReference="303" dependencies=""/>
    <Output valueReference="304" dependencies=""/>
    <Output valueReference="305" dependencies=""/>
    <Output valueReference="306" dependencies=""/>
    <Output valueReference="307" dependencies=""/>
    <Output valueReference="308" dependencies=""/>
    <Output valueReference="309" dependencies=""/>
    <Output valueReference="400" dependencies=""/>
    <Output valueReference="500" dependencies=""/>
    <Output valueReference="501" dependencies=""/>
    <Output valueReference="502" dependencies=""/>
    <Output valueReference="503" dependencies=""/>
    <Output valueReference="600" dependencies=""/>
    <Output valueReference="601" dependencies=""/>
    <Output valueReference="602" dependencies=""/>
    <Output valueReference="603" dependencies=""/>
    <Output valueReference="604" dependencies=""/>
    <InitialUnknown valueReference="100"/>
    <InitialUnknown valueReference="101"/>
    <InitialUnknown valueReference="102"/>
    <InitialUnknown valueReference="103"/>
    <InitialUnknown valueReference="104"/>
    <InitialUnknown valueReference="105"/>
    <InitialUnknown valueReference="106"/>
    <InitialUnknown valueReference="107"/>
    <InitialUnknown valueReference="108"/>
    <InitialUnknown valueReference="109"/>
    <InitialUnknown valueReference="110"/>
    <InitialUnknown valueReference="111"/>
    <InitialUnknown valueReference="112"/>
    <InitialUnknown valueReference="113"/>
    <InitialUnknown valueReference="114"/>
    <InitialUnknown valueReference="115"/>
    <InitialUnknown valueReference="116"/>
    <InitialUnknown valueReference="117"/>
    <InitialUnknown valueReference="118"/>
    <InitialUnknown valueReference="119"/>
    <InitialUnknown valueReference="120"/>
    <InitialUnknown valueReference="121"/>
    <InitialUnknown valueReference="122"/>
    <InitialUnknown valueReference="123"/>
    <InitialUnknown valueReference="124"/>
    <InitialUnknown valueReference="200"/>
    <InitialUnknown valueReference="201"/>
    <InitialUnknown valueReference="202"/>
    <InitialUnknown valueReference="203"/>
    <InitialUnknown valueReference="204"/>
    <InitialUnknown valueReference="205"/>
    <InitialUnknown valueReference="206"/>
    <InitialUnknown valueReference="207"/>
    <InitialUnknown valueReference="208"/>
    <InitialUnknown valueReference="209"/>
    <InitialUnknown valueReference="300"/>
    <InitialUnknown valueReference="301"/>
    <InitialUnknown valueReference="302"/>
    <InitialUnknown valueReference="303"/>
    <InitialUnknown valueReference="304"/>
    <InitialUnknown valueReference="305"/>
    <InitialUnknown valueReference="306"/>
    <InitialUnknown valueReference="307"/>
    <InitialUnknown valueReference="308"/>
    <InitialUnknown valueReference="309"/>
    <InitialUnknown valueReference="400"/>
    <InitialUnknown valueReference="500"/>
    <InitialUnknown valueReference="501"/>
    <InitialUnknown valueReference="502"/>
    <InitialUnknown valueReference="503"/>
    <InitialUnknown valueReference="600"/>
    <InitialUnknown valueReference="601"/>
    <InitialUnknown valueReference="602"/>
    <InitialUnknown valueReference="603"/>
    <InitialUnknown valueReference="604"/>
    <InitialUnknown valueReference="708"/>
    <InitialUnknown valueReference="100005"/>
    <InitialUnknown valueReference="100006"/>
    <InitialUnknown valueReference="700"/>
    <InitialUnknown valueReference="701"/>
    <InitialUnknown valueReference="702"/>
    <InitialUnknown valueReference="100007"/>
    <InitialUnknown valueReference="100008"/>
    <InitialUnknown valueReference="703"/>
    <InitialUnknown valueReference="704"/>
    <InitialUnknown valueReference="705"/>
    <InitialUnknown valueReference="706"/>
    <InitialUnknown valueReference="707"/>
  </ModelStructure>
</fmiModelDescription>
