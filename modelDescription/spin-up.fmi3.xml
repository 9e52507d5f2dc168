<?xml version="1.0" encoding="UTF-8"?>
<!--
  The FMI 3.0 interface of the quatbeam scene "spin-up", generated from scenes/spin-up.xml by
  src/fmi/fmi3/model_description.rs. Do not edit: change the scene file and run `cargo xtask interfaces`.
  The FMU computes this same interface from its resources/scene.xml at fmi3InstantiateCoSimulation and
  refuses an instantiationToken that differs (a hash of the interface, the guid of the FMI 2.0 FMU).
-->
<fmiModelDescription
  fmiVersion="3.0"
  modelName="quatbeam.spin-up"
  instantiationToken="{f042fbca-6942-c651-0e59-275f953c3ccb}"
  description="S6, the spin-up of a flexible beam (Kane, Ryan and Banerjee 1987; Simo and Vu-Quoc 1986): a beam of length 10 clamped to a driven hub whose velocity and angular velocity are inputs; tip outputs in the global frame and relative to the rotating hub frame."
  author="quatbeam developers"
  version="0.2.0"
  copyright="quatbeam developers"
  license="MIT OR Apache-2.0"
  generationTool="quatbeam scene compiler (scenes/spin-up.xml)"
  variableNamingConvention="structured">

  <CoSimulation
    modelIdentifier="quatbeam"
    needsExecutionTool="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canGetAndSetFMUState="true"
    canSerializeFMUState="true"
    providesDirectionalDerivatives="false"
    providesAdjointDerivatives="false"
    providesPerElementDependencies="false"
    canHandleVariableCommunicationStepSize="true"
    maxOutputDerivativeOrder="0"
    providesIntermediateUpdate="true"
    mightReturnEarlyFromDoStep="false"
    canReturnEarlyAfterIntermediateUpdate="true"
    hasEventMode="false"/>

  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/><DisplayUnit name="mm" factor="1000"/></Unit>
    <Unit name="s"><BaseUnit s="1"/><DisplayUnit name="ms" factor="1000"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/><DisplayUnit name="mm/s" factor="1000"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/><DisplayUnit name="deg/s" factor="57.295779513082323"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/><DisplayUnit name="kN" factor="0.001"/><DisplayUnit name="MN" factor="1e-6"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/><DisplayUnit name="kN.m" factor="0.001"/></Unit>
    <Unit name="N.m2"><BaseUnit kg="1" m="3" s="-2"/><DisplayUnit name="kN.m2" factor="0.001"/></Unit>
    <Unit name="kg/m"><BaseUnit kg="1" m="-1"/></Unit>
    <Unit name="kg.m"><BaseUnit kg="1" m="1"/></Unit>
    <Unit name="J"><BaseUnit kg="1" m="2" s="-2"/><DisplayUnit name="mJ" factor="1000"/></Unit>
  </UnitDefinitions>

  <LogCategories>
    <Category name="logStatusWarning" description="Warnings: the call succeeded with a caveat."/>
    <Category name="logStatusDiscard" description="A communication step that could not be completed (Newton failure after halving)."/>
    <Category name="logStatusError" description="Refused calls: illegal call sequence, bad value reference, invalid value, bad pointer."/>
    <Category name="logStatusFatal" description="Internal failures (a caught panic)."/>
    <Category name="logCalls" description="Every FMI call with its arguments."/>
    <Category name="logSolver" description="Per communication step: internal steps, Newton iterations, halvings."/>
    <Category name="logAll" description="All of the above."/>
  </LogCategories>

  <DefaultExperiment startTime="0" stopTime="30" stepSize="0.02"/>

  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="length" valueReference="100" description="Undeformed length of the beam (must be finite and &gt; 0)" causality="parameter" variability="fixed" unit="m" displayUnit="mm" start="10" initial="exact"/>
    <Float64 name="axis.x" valueReference="101" description="Undeformed beam direction, global x component (normalised; the section axes follow by the smallest rotation from global x)" causality="parameter" variability="fixed" start="1" initial="exact"/>
    <Float64 name="axis.y" valueReference="102" description="Undeformed beam direction, global y component" causality="parameter" variability="fixed" start="0" initial="exact"/>
    <Float64 name="axis.z" valueReference="103" description="Undeformed beam direction, global z component" causality="parameter" variability="fixed" start="0" initial="exact"/>
    <Float64 name="EA" valueReference="110" description="Axial stiffness E A (&gt; 0)" causality="parameter" variability="fixed" unit="N" displayUnit="kN" start="2.8e7" initial="exact"/>
    <Float64 name="GA2" valueReference="111" description="Shear stiffness along section axis 2, shear coefficient included (&gt; 0)" causality="parameter" variability="fixed" unit="N" displayUnit="kN" start="1e7" initial="exact"/>
    <Float64 name="GA3" valueReference="112" description="Shear stiffness along section axis 3, shear coefficient included (&gt; 0)" causality="parameter" variability="fixed" unit="N" displayUnit="kN" start="1e7" initial="exact"/>
    <Float64 name="GJ" valueReference="113" description="Torsional stiffness G J (&gt; 0)" causality="parameter" variability="fixed" unit="N.m2" start="14000" initial="exact"/>
    <Float64 name="EI2" valueReference="114" description="Bending stiffness about section axis 2 (&gt; 0)" causality="parameter" variability="fixed" unit="N.m2" start="14000" initial="exact"/>
    <Float64 name="EI3" valueReference="115" description="Bending stiffness about section axis 3 (&gt; 0)" causality="parameter" variability="fixed" unit="N.m2" start="14000" initial="exact"/>
    <Float64 name="rhoA" valueReference="116" description="Mass per unit length (&gt; 0 in dynamic mode, &gt;= 0 in static mode)" causality="parameter" variability="fixed" unit="kg/m" start="1.2" initial="exact"/>
    <Float64 name="rhoJ1" valueReference="117" description="Torsional mass moment of inertia per unit length (&gt; 0 in dynamic mode, &gt;= 0 in static mode)" causality="parameter" variability="fixed" unit="kg.m" start="0.0012" initial="exact"/>
    <Float64 name="rhoJ2" valueReference="118" description="Mass moment of inertia per unit length about section axis 2 (&gt; 0 in dynamic mode)" causality="parameter" variability="fixed" unit="kg.m" start="6e-4" initial="exact"/>
    <Float64 name="rhoJ3" valueReference="119" description="Mass moment of inertia per unit length about section axis 3 (&gt; 0 in dynamic mode)" causality="parameter" variability="fixed" unit="kg.m" start="6e-4" initial="exact"/>
    <Float64 name="gravity.x" valueReference="120" description="Gravitational acceleration, global x (loads the beam with rhoA g)" causality="parameter" variability="fixed" unit="m/s2" start="0" initial="exact"/>
    <Float64 name="gravity.y" valueReference="121" description="Gravitational acceleration, global y" causality="parameter" variability="fixed" unit="m/s2" start="0" initial="exact"/>
    <Float64 name="gravity.z" valueReference="122" description="Gravitational acceleration, global z" causality="parameter" variability="fixed" unit="m/s2" start="0" initial="exact"/>
    <Float64 name="damping" valueReference="123" description="Stiffness-proportional (Kelvin-Voigt) damping time constant; 0 for none (&gt;= 0)" causality="parameter" variability="fixed" unit="s" displayUnit="ms" min="0" start="0" initial="exact"/>
    <Int32 name="elements" valueReference="150" description="Number of finite elements, from 1 to 10000 (the whole model is also bounded by its memory, docs/reliability.md)" causality="parameter" variability="fixed" min="1" max="10000" start="4" initial="exact"/>
    <Int32 name="order" valueReference="151" description="Lagrange order of every element, from 1 to 6 (order + 1 nodes per element, reduced integration)" causality="parameter" variability="fixed" min="1" max="6" start="3" initial="exact"/>
    <Int32 name="scheme" valueReference="152" description="Time scheme: 0 = energy-conserving midpoint, 1 = beta-gamma (Newmark-type, uses beta and gamma)" causality="parameter" variability="fixed" min="0" max="1" start="0" initial="exact"/>
    <Float64 name="beta" valueReference="153" description="beta of the beta-gamma scheme (used when scheme = 1; in (0, 1])" causality="parameter" variability="fixed" max="1" start="0.5" initial="exact"/>
    <Float64 name="gamma" valueReference="154" description="gamma of the beta-gamma scheme (used when scheme = 1; in (0, 1])" causality="parameter" variability="fixed" max="1" start="0.5" initial="exact"/>
    <Float64 name="maxStep" valueReference="155" description="Largest internal time step (at least 1e-9 s; at most 100000 internal steps per fmi3DoStep). Tunable: a new value set in step mode applies from the next fmi3DoStep on" causality="parameter" variability="tunable" unit="s" displayUnit="ms" min="1e-9" start="0.02" initial="exact"/>
    <Float64 name="tolerance" valueReference="156" description="Newton convergence tolerance on the relative residual, from 1e-14 to 0.1" causality="parameter" variability="fixed" min="1e-14" max="0.1" start="1e-8" initial="exact"/>
    <Int32 name="maxIterations" valueReference="157" description="Newton iterations per internal step before the step is halved, from 1 to 1000" causality="parameter" variability="fixed" min="1" max="1000" start="25" initial="exact"/>
    <Float64 name="timeLimit" valueReference="158" description="Wall-clock limit of one fmi3DoStep (at least 0.001 s): a step still unfinished then answers fmi2Discard with the state of its last completed internal step" causality="parameter" variability="fixed" unit="s" min="1e-3" start="10" initial="exact"/>
    <Float64 name="hub.schedule" valueReference="159" description="Factor on the scheduled loads or drive of port hub (the &lt;schedule&gt; tables of the scene file; 1 as written, 0 switches them off); they add to the inputs" causality="parameter" variability="fixed" start="1" initial="exact"/>
    <Float64 name="hub.velocity.x" valueReference="200" description="Velocity of the driven support hub, global x (prescribed: held over a step, or linear with fmi2SetRealInputDerivatives)" causality="input" variability="continuous" intermediateUpdate="true" unit="m/s" start="0"/>
    <Float64 name="hub.velocity.y" valueReference="201" description="Velocity of the driven support hub, global y (prescribed: held over a step, or linear with fmi2SetRealInputDerivatives)" causality="input" variability="continuous" intermediateUpdate="true" unit="m/s" start="0"/>
    <Float64 name="hub.velocity.z" valueReference="202" description="Velocity of the driven support hub, global z (prescribed: held over a step, or linear with fmi2SetRealInputDerivatives)" causality="input" variability="continuous" intermediateUpdate="true" unit="m/s" start="0"/>
    <Float64 name="hub.angularVelocity.x" valueReference="203" description="Angular velocity of the driven support hub, global x (prescribed: held over a step, or linear with fmi2SetRealInputDerivatives)" causality="input" variability="continuous" intermediateUpdate="true" unit="rad/s" displayUnit="deg/s" start="0"/>
    <Float64 name="hub.angularVelocity.y" valueReference="204" description="Angular velocity of the driven support hub, global y (prescribed: held over a step, or linear with fmi2SetRealInputDerivatives)" causality="input" variability="continuous" intermediateUpdate="true" unit="rad/s" displayUnit="deg/s" start="0"/>
    <Float64 name="hub.angularVelocity.z" valueReference="205" description="Angular velocity of the driven support hub, global z (prescribed: held over a step, or linear with fmi2SetRealInputDerivatives)" causality="input" variability="continuous" intermediateUpdate="true" unit="rad/s" displayUnit="deg/s" start="0"/>
    <Float64 name="hub.position.x" valueReference="300" description="Hub position, global x" causality="output" variability="continuous" intermediateUpdate="true" unit="m" displayUnit="mm" initial="calculated"/>
    <Float64 name="hub.position.y" valueReference="301" description="Hub position, global y" causality="output" variability="continuous" intermediateUpdate="true" unit="m" displayUnit="mm" initial="calculated"/>
    <Float64 name="hub.position.z" valueReference="302" description="Hub position, global z" causality="output" variability="continuous" intermediateUpdate="true" unit="m" displayUnit="mm" initial="calculated"/>
    <Float64 name="hub.orientation.w" valueReference="303" description="Hub orientation: unit quaternion (material to global), scalar part" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
    <Float64 name="hub.orientation.x" valueReference="304" description="Hub orientation quaternion, x part" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
    <Float64 name="hub.orientation.y" valueReference="305" description="Hub orientation quaternion, y part" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
    <Float64 name="hub.orientation.z" valueReference="306" description="Hub orientation quaternion, z part" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
    <Float64 name="hub.force.x" valueReference="307" description="Force the beam exerts on its hub support, global x" causality="output" variability="continuous" intermediateUpdate="true" unit="N" displayUnit="kN" initial="calculated"/>
    <Float64 name="hub.force.y" valueReference="308" description="Force the beam exerts on its hub support, global y" causality="output" variability="continuous" intermediateUpdate="true" unit="N" displayUnit="kN" initial="calculated"/>
    <Float64 name="hub.force.z" valueReference="309" description="Force the beam exerts on its hub support, global z" causality="output" variability="continuous" intermediateUpdate="true" unit="N" displayUnit="kN" initial="calculated"/>
    <Float64 name="hub.moment.x" valueReference="310" description="Moment the beam exerts on its hub support, about the hub point, global x" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m" initial="calculated"/>
    <Float64 name="hub.moment.y" valueReference="311" description="Moment the beam exerts on its hub support, about the hub point, global y" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m" initial="calculated"/>
    <Float64 name="hub.moment.z" valueReference="312" description="Moment the beam exerts on its hub support, about the hub point, global z" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m" initial="calculated"/>
    <Float64 name="tip.position.x" valueReference="320" description="Tip position, global x" causality="output" variability="continuous" intermediateUpdate="true" unit="m" displayUnit="mm" initial="calculated"/>
    <Float64 name="tip.position.y" valueReference="321" description="Tip position, global y" causality="output" variability="continuous" intermediateUpdate="true" unit="m" displayUnit="mm" initial="calculated"/>
    <Float64 name="tip.position.z" valueReference="322" description="Tip position, global z" causality="output" variability="continuous" intermediateUpdate="true" unit="m" displayUnit="mm" initial="calculated"/>
    <Float64 name="tip.velocity.x" valueReference="323" description="Tip velocity, global x" causality="output" variability="continuous" intermediateUpdate="true" unit="m/s" initial="calculated"/>
    <Float64 name="tip.velocity.y" valueReference="324" description="Tip velocity, global y" causality="output" variability="continuous" intermediateUpdate="true" unit="m/s" initial="calculated"/>
    <Float64 name="tip.velocity.z" valueReference="325" description="Tip velocity, global z" causality="output" variability="continuous" intermediateUpdate="true" unit="m/s" initial="calculated"/>
    <Float64 name="tip.orientation.w" valueReference="326" description="Tip orientation: unit quaternion (material to global), scalar part" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
    <Float64 name="tip.orientation.x" valueReference="327" description="Tip orientation quaternion, x part" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
    <Float64 name="tip.orientation.y" valueReference="328" description="Tip orientation quaternion, y part" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
    <Float64 name="tip.orientation.z" valueReference="329" description="Tip orientation quaternion, z part" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
    <Float64 name="tip.relative.position.x" valueReference="330" description="Tip position relative to hub, along hub material axis 1: R_hub^T (r_tip - r_hub)" causality="output" variability="continuous" intermediateUpdate="true" unit="m" displayUnit="mm" initial="calculated"/>
    <Float64 name="tip.relative.position.y" valueReference="331" description="Tip position relative to hub, along hub material axis 2: R_hub^T (r_tip - r_hub)" causality="output" variability="continuous" intermediateUpdate="true" unit="m" displayUnit="mm" initial="calculated"/>
    <Float64 name="tip.relative.position.z" valueReference="332" description="Tip position relative to hub, along hub material axis 3: R_hub^T (r_tip - r_hub)" causality="output" variability="continuous" intermediateUpdate="true" unit="m" displayUnit="mm" initial="calculated"/>
    <Float64 name="tip.relative.velocity.x" valueReference="333" description="Tip velocity relative to the moving frame of hub, along hub material axis 1: R_hub^T (v_tip - v_hub - w_hub x (r_tip - r_hub))" causality="output" variability="continuous" intermediateUpdate="true" unit="m/s" initial="calculated"/>
    <Float64 name="tip.relative.velocity.y" valueReference="334" description="Tip velocity relative to the moving frame of hub, along hub material axis 2: R_hub^T (v_tip - v_hub - w_hub x (r_tip - r_hub))" causality="output" variability="continuous" intermediateUpdate="true" unit="m/s" initial="calculated"/>
    <Float64 name="tip.relative.velocity.z" valueReference="335" description="Tip velocity relative to the moving frame of hub, along hub material axis 3: R_hub^T (v_tip - v_hub - w_hub x (r_tip - r_hub))" causality="output" variability="continuous" intermediateUpdate="true" unit="m/s" initial="calculated"/>
    <Float64 name="tip.relative.orientation.w" valueReference="336" description="Tip orientation relative to hub: unit quaternion q_hub* q_tip, scalar part" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
    <Float64 name="tip.relative.orientation.x" valueReference="337" description="Tip orientation relative to hub (q_hub* q_tip), x part" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
    <Float64 name="tip.relative.orientation.y" valueReference="338" description="Tip orientation relative to hub (q_hub* q_tip), y part" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
    <Float64 name="tip.relative.orientation.z" valueReference="339" description="Tip orientation relative to hub (q_hub* q_tip), z part" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
    <Float64 name="energy.kinetic" valueReference="340" description="Kinetic energy of the whole beam" causality="output" variability="continuous" intermediateUpdate="true" unit="J" initial="calculated"/>
    <Float64 name="energy.strain" valueReference="341" description="Elastic strain energy of the whole beam" causality="output" variability="continuous" intermediateUpdate="true" unit="J" initial="calculated"/>
    <Float64 name="energy.total" valueReference="342" description="Kinetic plus strain energy of the whole beam (work of the loads not included)" causality="output" variability="continuous" intermediateUpdate="true" unit="J" initial="calculated"/>
    <Int32 name="solver.iterations" valueReference="350" description="Newton iterations of the last fmi3DoStep, summed over its internal steps (0 after initialisation)" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="solver.steps" valueReference="351" description="Internal time steps (static: load increments) of the last fmi3DoStep, after subdivision and halving (0 after initialisation)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="solver.quaternionNormError" valueReference="352" description="Largest | |q| - 1 | over every stored quaternion, nodes and integration points (a diagnostic: round-off level)" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
  </ModelVariables>

  <ModelStructure>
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
    <Output valueReference="310" dependencies=""/>
    <Output valueReference="311" dependencies=""/>
    <Output valueReference="312" dependencies=""/>
    <Output valueReference="320" dependencies=""/>
    <Output valueReference="321" dependencies=""/>
    <Output valueReference="322" dependencies=""/>
    <Output valueReference="323" dependencies=""/>
    <Output valueReference="324" dependencies=""/>
    <Output valueReference="325" dependencies=""/>
    <Output valueReference="326" dependencies=""/>
    <Output valueReference="327" dependencies=""/>
    <Output valueReference="328" dependencies=""/>
    <Output valueReference="329" dependencies=""/>
    <Output valueReference="330" dependencies=""/>
    <Output valueReference="331" dependencies=""/>
    <Output valueReference="332" dependencies=""/>
    <Output valueReference="333" dependencies=""/>
    <Output valueReference="334" dependencies=""/>
    <Output valueReference="335" dependencies=""/>
    <Output valueReference="336" dependencies=""/>
    <Output valueReference="337" dependencies=""/>
    <Output valueReference="338" dependencies=""/>
    <Output valueReference="339" dependencies=""/>
    <Output valueReference="340" dependencies=""/>
    <Output valueReference="341" dependencies=""/>
    <Output valueReference="342" dependencies=""/>
    <Output valueReference="350" dependencies=""/>
    <Output valueReference="351" dependencies=""/>
    <Output valueReference="352" dependencies=""/>
    <!-- the consistent initial acceleration M a0 = F(t0) - Fint(t0) depends on the load inputs set in initialization mode; every other output at t0 does not -->
    <InitialUnknown valueReference="300" dependencies=""/>
    <InitialUnknown valueReference="301" dependencies=""/>
    <InitialUnknown valueReference="302" dependencies=""/>
    <InitialUnknown valueReference="303" dependencies=""/>
    <InitialUnknown valueReference="304" dependencies=""/>
    <InitialUnknown valueReference="305" dependencies=""/>
    <InitialUnknown valueReference="306" dependencies=""/>
    <InitialUnknown valueReference="307" dependencies=""/>
    <InitialUnknown valueReference="308" dependencies=""/>
    <InitialUnknown valueReference="309" dependencies=""/>
    <InitialUnknown valueReference="310" dependencies=""/>
    <InitialUnknown valueReference="311" dependencies=""/>
    <InitialUnknown valueReference="312" dependencies=""/>
    <InitialUnknown valueReference="320" dependencies=""/>
    <InitialUnknown valueReference="321" dependencies=""/>
    <InitialUnknown valueReference="322" dependencies=""/>
    <InitialUnknown valueReference="323" dependencies=""/>
    <InitialUnknown valueReference="324" dependencies=""/>
    <InitialUnknown valueReference="325" dependencies=""/>
    <InitialUnknown valueReference="326" dependencies=""/>
    <InitialUnknown valueReference="327" dependencies=""/>
    <InitialUnknown valueReference="328" dependencies=""/>
    <InitialUnknown valueReference="329" dependencies=""/>
    <InitialUnknown valueReference="330" dependencies=""/>
    <InitialUnknown valueReference="331" dependencies=""/>
    <InitialUnknown valueReference="332" dependencies=""/>
    <InitialUnknown valueReference="333" dependencies=""/>
    <InitialUnknown valueReference="334" dependencies=""/>
    <InitialUnknown valueReference="335" dependencies=""/>
    <InitialUnknown valueReference="336" dependencies=""/>
    <InitialUnknown valueReference="337" dependencies=""/>
    <InitialUnknown valueReference="338" dependencies=""/>
    <InitialUnknown valueReference="339" dependencies=""/>
    <InitialUnknown valueReference="340" dependencies=""/>
    <InitialUnknown valueReference="341" dependencies=""/>
    <InitialUnknown valueReference="342" dependencies=""/>
    <InitialUnknown valueReference="350" dependencies=""/>
    <InitialUnknown valueReference="351" dependencies=""/>
    <InitialUnknown valueReference="352" dependencies=""/>
  </ModelStructure>
</fmiModelDescription>
