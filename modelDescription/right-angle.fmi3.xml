<?xml version="1.0" encoding="UTF-8"?>
<!--
  The FMI 3.0 interface of the quatbeam scene "right-angle", generated from scenes/right-angle.xml by
  src/fmi/fmi3/model_description.rs. Do not edit: change the scene file and run `cargo xtask interfaces`.
  The FMU computes this same interface from its resources/scene.xml at fmi3InstantiateCoSimulation and
  refuses an instantiationToken that differs (a hash of the interface, the guid of the FMI 2.0 FMU).
-->
<fmiModelDescription
  fmiVersion="3.0"
  modelName="quatbeam.right-angle"
  instantiationToken="{3a1dc0d9-077d-1e0d-89d9-bed6e933b734}"
  description="S1, the right-angle cantilever (Simo and Vu-Quoc 1988): two legs of length 10 meeting rigidly at an elbow, clamped at the root, with a force input at the elbow; positions at the elbow and the free end, energies."
  author="quatbeam developers"
  version="0.2.0"
  copyright="quatbeam developers"
  license="MIT OR Apache-2.0"
  generationTool="quatbeam scene compiler (scenes/right-angle.xml)"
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
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/><DisplayUnit name="kN" factor="0.001"/><DisplayUnit name="MN" factor="1e-6"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/><DisplayUnit name="kN.m" factor="0.001"/></Unit>
    <Unit name="N.m2"><BaseUnit kg="1" m="3" s="-2"/><DisplayUnit name="kN.m2" factor="0.001"/></Unit>
    <Unit name="kg/m"><BaseUnit kg="1" m="-1"/></Unit>
    <Unit name="kg.m"><BaseUnit kg="1" m="1"/></Unit>
    <Unit name="J"><BaseUnit kg="1" m="2" s="-2"/><DisplayUnit name="mJ" factor="1000"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/><DisplayUnit name="deg" factor="57.295779513082323"/></Unit>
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

  <DefaultExperiment startTime="0" stopTime="30" stepSize="0.1"/>

  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="leg1.length" valueReference="100" description="Undeformed length of segment leg1 (must be finite and &gt; 0)" causality="parameter" variability="fixed" unit="m" displayUnit="mm" start="10" initial="exact"/>
    <Float64 name="leg2.length" valueReference="101" description="Undeformed length of segment leg2 (must be finite and &gt; 0)" causality="parameter" variability="fixed" unit="m" displayUnit="mm" start="10" initial="exact"/>
    <Float64 name="leg2.rotation.x" valueReference="102" description="Rotation vector of the segment leg2 material frame from the global axes (axis times angle), global x" causality="parameter" variability="fixed" unit="rad" start="0" initial="exact"/>
    <Float64 name="leg2.rotation.y" valueReference="103" description="Rotation vector of the segment leg2 material frame from the global axes (axis times angle), global y" causality="parameter" variability="fixed" unit="rad" start="0" initial="exact"/>
    <Float64 name="leg2.rotation.z" valueReference="104" description="Rotation vector of the segment leg2 material frame from the global axes (axis times angle), global z" causality="parameter" variability="fixed" unit="rad" start="3.141592653589793" initial="exact"/>
    <Float64 name="rotation.x" valueReference="105" description="Rotation vector of the beam material frame from the global axes (axis times angle), global x" causality="parameter" variability="fixed" unit="rad" start="0" initial="exact"/>
    <Float64 name="rotation.y" valueReference="106" description="Rotation vector of the beam material frame from the global axes (axis times angle), global y" causality="parameter" variability="fixed" unit="rad" start="0" initial="exact"/>
    <Float64 name="rotation.z" valueReference="107" description="Rotation vector of the beam material frame from the global axes (axis times angle), global z" causality="parameter" variability="fixed" unit="rad" start="1.5707963267948966" initial="exact"/>
    <Float64 name="EA" valueReference="110" description="Axial stiffness E A (&gt; 0)" causality="parameter" variability="fixed" unit="N" displayUnit="kN" start="1e6" initial="exact"/>
    <Float64 name="GA2" valueReference="111" description="Shear stiffness along section axis 2, shear coefficient included (&gt; 0)" causality="parameter" variability="fixed" unit="N" displayUnit="kN" start="1e6" initial="exact"/>
    <Float64 name="GA3" valueReference="112" description="Shear stiffness along section axis 3, shear coefficient included (&gt; 0)" causality="parameter" variability="fixed" unit="N" displayUnit="kN" start="1e6" initial="exact"/>
    <Float64 name="GJ" valueReference="113" description="Torsional stiffness G J (&gt; 0)" causality="parameter" variability="fixed" unit="N.m2" start="1e3" initial="exact"/>
    <Float64 name="EI2" valueReference="114" description="Bending stiffness about section axis 2 (&gt; 0)" causality="parameter" variability="fixed" unit="N.m2" start="1e3" initial="exact"/>
    <Float64 name="EI3" valueReference="115" description="Bending stiffness about section axis 3 (&gt; 0)" causality="parameter" variability="fixed" unit="N.m2" start="1e3" initial="exact"/>
    <Float64 name="rhoA" valueReference="116" description="Mass per unit length (&gt; 0 in dynamic mode, &gt;= 0 in static mode)" causality="parameter" variability="fixed" unit="kg/m" start="1" initial="exact"/>
    <Float64 name="rhoJ1" valueReference="117" description="Torsional mass moment of inertia per unit length (&gt; 0 in dynamic mode, &gt;= 0 in static mode)" causality="parameter" variability="fixed" unit="kg.m" start="20" initial="exact"/>
    <Float64 name="rhoJ2" valueReference="118" description="Mass moment of inertia per unit length about section axis 2 (&gt; 0 in dynamic mode)" causality="parameter" variability="fixed" unit="kg.m" start="10" initial="exact"/>
    <Float64 name="rhoJ3" valueReference="119" description="Mass moment of inertia per unit length about section axis 3 (&gt; 0 in dynamic mode)" causality="parameter" variability="fixed" unit="kg.m" start="10" initial="exact"/>
    <Float64 name="gravity.x" valueReference="120" description="Gravitational acceleration, global x (loads the beam with rhoA g)" causality="parameter" variability="fixed" unit="m/s2" start="0" initial="exact"/>
    <Float64 name="gravity.y" valueReference="121" description="Gravitational acceleration, global y" causality="parameter" variability="fixed" unit="m/s2" start="0" initial="exact"/>
    <Float64 name="gravity.z" valueReference="122" description="Gravitational acceleration, global z" causality="parameter" variability="fixed" unit="m/s2" start="0" initial="exact"/>
    <Float64 name="damping" valueReference="123" description="Stiffness-proportional (Kelvin-Voigt) damping time constant; 0 for none (&gt;= 0)" causality="parameter" variability="fixed" unit="s" displayUnit="ms" min="0" start="0" initial="exact"/>
    <Int32 name="leg1.elements" valueReference="150" description="Number of finite elements on segment leg1, from 1 to 10000 (the whole model is also bounded by its memory, docs/reliability.md)" causality="parameter" variability="fixed" min="1" max="10000" start="5" initial="exact"/>
    <Int32 name="leg2.elements" valueReference="151" description="Number of finite elements on segment leg2, from 1 to 10000 (the whole model is also bounded by its memory, docs/reliability.md)" causality="parameter" variability="fixed" min="1" max="10000" start="5" initial="exact"/>
    <Int32 name="order" valueReference="152" description="Lagrange order of every element, from 1 to 6 (order + 1 nodes per element, reduced integration)" causality="parameter" variability="fixed" min="1" max="6" start="2" initial="exact"/>
    <Int32 name="scheme" valueReference="153" description="Time scheme: 0 = energy-conserving midpoint, 1 = beta-gamma (Newmark-type, uses beta and gamma)" causality="parameter" variability="fixed" min="0" max="1" start="0" initial="exact"/>
    <Float64 name="beta" valueReference="154" description="beta of the beta-gamma scheme (used when scheme = 1; in (0, 1])" causality="parameter" variability="fixed" max="1" start="0.5" initial="exact"/>
    <Float64 name="gamma" valueReference="155" description="gamma of the beta-gamma scheme (used when scheme = 1; in (0, 1])" causality="parameter" variability="fixed" max="1" start="0.5" initial="exact"/>
    <Float64 name="maxStep" valueReference="156" description="Largest internal time step (at least 1e-9 s; at most 100000 internal steps per fmi3DoStep). Tunable: a new value set in step mode applies from the next fmi3DoStep on" causality="parameter" variability="tunable" unit="s" displayUnit="ms" min="1e-9" start="0.1" initial="exact"/>
    <Float64 name="tolerance" valueReference="157" description="Newton convergence tolerance on the relative residual, from 1e-14 to 0.1" causality="parameter" variability="fixed" min="1e-14" max="0.1" start="1e-8" initial="exact"/>
    <Int32 name="maxIterations" valueReference="158" description="Newton iterations per internal step before the step is halved, from 1 to 1000" causality="parameter" variability="fixed" min="1" max="1000" start="25" initial="exact"/>
    <Float64 name="timeLimit" valueReference="159" description="Wall-clock limit of one fmi3DoStep (at least 0.001 s): a step still unfinished then answers fmi2Discard with the state of its last completed internal step" causality="parameter" variability="fixed" unit="s" min="1e-3" start="10" initial="exact"/>
    <Boolean name="followerLoad" valueReference="160" description="true: the elbow force inputs are given in the elbow material frame and turn with it; false: global frame (dead load)" causality="parameter" variability="fixed" start="false" initial="exact"/>
    <Float64 name="elbow.schedule" valueReference="161" description="Factor on the scheduled loads or drive of port elbow (the &lt;schedule&gt; tables of the scene file; 1 as written, 0 switches them off); they add to the inputs" causality="parameter" variability="fixed" start="1" initial="exact"/>
    <Float64 name="accuracy" valueReference="170" description="Requested error (the tip position over the beam's length, over 30 s, at the nominal parameters and inputs; docs/tuning.md): the cheapest discretisation of the scene's accuracy table whose level is at most it replaces elements, order, maxStep and stepTolerance; 0 = use them as given. Levels: 0.01, 1e-3" causality="parameter" variability="fixed" min="0" max="1" start="0" initial="exact"/>
    <Float64 name="elbow.force.x" valueReference="200" description="Force at the elbow, x component (global, or elbow material axis 1 if followerLoad)" causality="input" variability="continuous" intermediateUpdate="true" unit="N" displayUnit="kN" start="0"/>
    <Float64 name="elbow.force.y" valueReference="201" description="Force at the elbow, y component (global, or elbow material axis 2 if followerLoad)" causality="input" variability="continuous" intermediateUpdate="true" unit="N" displayUnit="kN" start="0"/>
    <Float64 name="elbow.force.z" valueReference="202" description="Force at the elbow, z component (global, or elbow material axis 3 if followerLoad)" causality="input" variability="continuous" intermediateUpdate="true" unit="N" displayUnit="kN" start="0"/>
    <Float64 name="root.force.x" valueReference="300" description="Force the beam exerts on its root support, global x" causality="output" variability="continuous" intermediateUpdate="true" unit="N" displayUnit="kN" initial="calculated"/>
    <Float64 name="root.force.y" valueReference="301" description="Force the beam exerts on its root support, global y" causality="output" variability="continuous" intermediateUpdate="true" unit="N" displayUnit="kN" initial="calculated"/>
    <Float64 name="root.force.z" valueReference="302" description="Force the beam exerts on its root support, global z" causality="output" variability="continuous" intermediateUpdate="true" unit="N" displayUnit="kN" initial="calculated"/>
    <Float64 name="root.moment.x" valueReference="303" description="Moment the beam exerts on its root support, about the root point, global x" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m" initial="calculated"/>
    <Float64 name="root.moment.y" valueReference="304" description="Moment the beam exerts on its root support, about the root point, global y" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m" initial="calculated"/>
    <Float64 name="root.moment.z" valueReference="305" description="Moment the beam exerts on its root support, about the root point, global z" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m" initial="calculated"/>
    <Float64 name="elbow.position.x" valueReference="310" description="Elbow position, global x" causality="output" variability="continuous" intermediateUpdate="true" unit="m" displayUnit="mm" initial="calculated"/>
    <Float64 name="elbow.position.y" valueReference="311" description="Elbow position, global y" causality="output" variability="continuous" intermediateUpdate="true" unit="m" displayUnit="mm" initial="calculated"/>
    <Float64 name="elbow.position.z" valueReference="312" description="Elbow position, global z" causality="output" variability="continuous" intermediateUpdate="true" unit="m" displayUnit="mm" initial="calculated"/>
    <Float64 name="elbow.velocity.x" valueReference="313" description="Elbow velocity, global x" causality="output" variability="continuous" intermediateUpdate="true" unit="m/s" initial="calculated"/>
    <Float64 name="elbow.velocity.y" valueReference="314" description="Elbow velocity, global y" causality="output" variability="continuous" intermediateUpdate="true" unit="m/s" initial="calculated"/>
    <Float64 name="elbow.velocity.z" valueReference="315" description="Elbow velocity, global z" causality="output" variability="continuous" intermediateUpdate="true" unit="m/s" initial="calculated"/>
    <Float64 name="tip.position.x" valueReference="320" description="Tip position, global x" causality="output" variability="continuous" intermediateUpdate="true" unit="m" displayUnit="mm" initial="calculated"/>
    <Float64 name="tip.position.y" valueReference="321" description="Tip position, global y" causality="output" variability="continuous" intermediateUpdate="true" unit="m" displayUnit="mm" initial="calculated"/>
    <Float64 name="tip.position.z" valueReference="322" description="Tip position, global z" causality="output" variability="continuous" intermediateUpdate="true" unit="m" displayUnit="mm" initial="calculated"/>
    <Float64 name="tip.velocity.x" valueReference="323" description="Tip velocity, global x" causality="output" variability="continuous" intermediateUpdate="true" unit="m/s" initial="calculated"/>
    <Float64 name="tip.velocity.y" valueReference="324" description="Tip velocity, global y" causality="output" variability="continuous" intermediateUpdate="true" unit="m/s" initial="calculated"/>
    <Float64 name="tip.velocity.z" valueReference="325" description="Tip velocity, global z" causality="output" variability="continuous" intermediateUpdate="true" unit="m/s" initial="calculated"/>
    <Float64 name="energy.kinetic" valueReference="330" description="Kinetic energy of the whole beam" causality="output" variability="continuous" intermediateUpdate="true" unit="J" initial="calculated"/>
    <Float64 name="energy.strain" valueReference="331" description="Elastic strain energy of the whole beam" causality="output" variability="continuous" intermediateUpdate="true" unit="J" initial="calculated"/>
    <Float64 name="energy.total" valueReference="332" description="Kinetic plus strain energy of the whole beam (work of the loads not included)" causality="output" variability="continuous" intermediateUpdate="true" unit="J" initial="calculated"/>
    <Int32 name="solver.iterations" valueReference="340" description="Newton iterations of the last fmi3DoStep, summed over its internal steps (0 after initialisation)" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="solver.steps" valueReference="341" description="Internal time steps (static: load increments) of the last fmi3DoStep, after subdivision and halving (0 after initialisation)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="solver.quaternionNormError" valueReference="342" description="Largest | |q| - 1 | over every stored quaternion, nodes and integration points (a diagnostic: round-off level)" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
  </ModelVariables>

  <ModelStructure>
    <Output valueReference="300" dependencies=""/>
    <Output valueReference="301" dependencies=""/>
    <Output valueReference="302" dependencies=""/>
    <Output valueReference="303" dependencies=""/>
    <Output valueReference="304" dependencies=""/>
    <Output valueReference="305" dependencies=""/>
    <Output valueReference="310" dependencies=""/>
    <Output valueReference="311" dependencies=""/>
    <Output valueReference="312" dependencies=""/>
    <Output valueReference="313" dependencies=""/>
    <Output valueReference="314" dependencies=""/>
    <Output valueReference="315" dependencies=""/>
    <Output valueReference="320" dependencies=""/>
    <Output valueReference="321" dependencies=""/>
    <Output valueReference="322" dependencies=""/>
    <Output valueReference="323" dependencies=""/>
    <Output valueReference="324" dependencies=""/>
    <Output valueReference="325" dependencies=""/>
    <Output valueReference="330" dependencies=""/>
    <Output valueReference="331" dependencies=""/>
    <Output valueReference="332" dependencies=""/>
    <Output valueReference="340" dependencies=""/>
    <Output valueReference="341" dependencies=""/>
    <Output valueReference="342" dependencies=""/>
    <!-- the consistent initial acceleration M a0 = F(t0) - Fint(t0) depends on the load inputs set in initialization mode; every other output at t0 does not -->
    <InitialUnknown valueReference="300" dependencies=""/>
    <InitialUnknown valueReference="301" dependencies=""/>
    <InitialUnknown valueReference="302" dependencies=""/>
    <InitialUnknown valueReference="303" dependencies=""/>
    <InitialUnknown valueReference="304" dependencies=""/>
    <InitialUnknown valueReference="305" dependencies=""/>
    <InitialUnknown valueReference="310" dependencies=""/>
    <InitialUnknown valueReference="311" dependencies=""/>
    <InitialUnknown valueReference="312" dependencies=""/>
    <InitialUnknown valueReference="313" dependencies=""/>
    <InitialUnknown valueReference="314" dependencies=""/>
    <InitialUnknown valueReference="315" dependencies=""/>
    <InitialUnknown valueReference="320" dependencies=""/>
    <InitialUnknown valueReference="321" dependencies=""/>
    <InitialUnknown valueReference="322" dependencies=""/>
    <InitialUnknown valueReference="323" dependencies=""/>
    <InitialUnknown valueReference="324" dependencies=""/>
    <InitialUnknown valueReference="325" dependencies=""/>
    <InitialUnknown valueReference="330" dependencies=""/>
    <InitialUnknown valueReference="331" dependencies=""/>
    <InitialUnknown valueReference="332" dependencies=""/>
    <InitialUnknown valueReference="340" dependencies=""/>
    <InitialUnknown valueReference="341" dependencies=""/>
    <InitialUnknown valueReference="342" dependencies=""/>
  </ModelStructure>
</fmiModelDescription>
