<?xml version="1.0" encoding="UTF-8"?>
<!--
  The FMI 3.0 interface of the quatbeam scene "tumbling", generated from scenes/tumbling.xml by
  src/fmi/fmi3/model_description.rs. Do not edit: change the scene file and run `cargo xtask interfaces`.
  The FMU computes this same interface from its resources/scene.xml at fmi3InstantiateCoSimulation and
  refuses an instantiationToken that differs (a hash of the interface, the guid of the FMI 2.0 FMU).
-->
<fmiModelDescription
  fmiVersion="3.0"
  modelName="quatbeam.tumbling"
  instantiationToken="{7c684b0e-9959-98f4-df81-0bf8f66122e0}"
  description="A free steel rod (the S3 section, L = 1 m) tumbling at 50 rad/s about z with a spin about its axis, no load: energies and momenta of the whole beam, end positions."
  author="quatbeam developers"
  version="0.2.0"
  copyright="quatbeam developers"
  license="MIT OR Apache-2.0"
  generationTool="quatbeam scene compiler (scenes/tumbling.xml)"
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
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/><DisplayUnit name="deg/s" factor="57.295779513082323"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/><DisplayUnit name="kN" factor="0.001"/><DisplayUnit name="MN" factor="1e-6"/></Unit>
    <Unit name="N.m2"><BaseUnit kg="1" m="3" s="-2"/><DisplayUnit name="kN.m2" factor="0.001"/></Unit>
    <Unit name="kg/m"><BaseUnit kg="1" m="-1"/></Unit>
    <Unit name="kg.m"><BaseUnit kg="1" m="1"/></Unit>
    <Unit name="J"><BaseUnit kg="1" m="2" s="-2"/><DisplayUnit name="mJ" factor="1000"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/><DisplayUnit name="deg" factor="57.295779513082323"/></Unit>
    <Unit name="N.s"><BaseUnit kg="1" m="1" s="-1"/></Unit>
    <Unit name="N.m.s"><BaseUnit kg="1" m="2" s="-1"/></Unit>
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

  <DefaultExperiment startTime="0" stopTime="12.566370614359172" stepSize="0.01"/>

  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="length" valueReference="100" description="Undeformed length of the beam (must be finite and &gt; 0)" causality="parameter" variability="fixed" unit="m" displayUnit="mm" start="1" initial="exact"/>
    <Float64 name="origin.x" valueReference="101" description="Undeformed position of the first node of the beam, global x" causality="parameter" variability="fixed" unit="m" start="-0.5" initial="exact"/>
    <Float64 name="origin.y" valueReference="102" description="Undeformed position of the first node of the beam, global y" causality="parameter" variability="fixed" unit="m" start="0" initial="exact"/>
    <Float64 name="origin.z" valueReference="103" description="Undeformed position of the first node of the beam, global z" causality="parameter" variability="fixed" unit="m" start="0" initial="exact"/>
    <Float64 name="axis.x" valueReference="104" description="Undeformed beam direction, global x component (normalised; the section axes follow by the smallest rotation from global x)" causality="parameter" variability="fixed" start="1" initial="exact"/>
    <Float64 name="axis.y" valueReference="105" description="Undeformed beam direction, global y component" causality="parameter" variability="fixed" start="0" initial="exact"/>
    <Float64 name="axis.z" valueReference="106" description="Undeformed beam direction, global z component" causality="parameter" variability="fixed" start="0" initial="exact"/>
    <Float64 name="EA" valueReference="110" description="Axial stiffness E A (&gt; 0)" causality="parameter" variability="fixed" unit="N" displayUnit="kN" start="16493360" initial="exact"/>
    <Float64 name="GA2" valueReference="111" description="Shear stiffness along section axis 2, shear coefficient included (&gt; 0)" causality="parameter" variability="fixed" unit="N" displayUnit="kN" start="5620400" initial="exact"/>
    <Float64 name="GA3" valueReference="112" description="Shear stiffness along section axis 3, shear coefficient included (&gt; 0)" causality="parameter" variability="fixed" unit="N" displayUnit="kN" start="5620400" initial="exact"/>
    <Float64 name="GJ" valueReference="113" description="Torsional stiffness G J (&gt; 0)" causality="parameter" variability="fixed" unit="N.m2" start="79.2943" initial="exact"/>
    <Float64 name="EI2" valueReference="114" description="Bending stiffness about section axis 2 (&gt; 0)" causality="parameter" variability="fixed" unit="N.m2" start="103.0835" initial="exact"/>
    <Float64 name="EI3" valueReference="115" description="Bending stiffness about section axis 3 (&gt; 0)" causality="parameter" variability="fixed" unit="N.m2" start="103.0835" initial="exact"/>
    <Float64 name="rhoA" valueReference="116" description="Mass per unit length (&gt; 0 in dynamic mode, &gt;= 0 in static mode)" causality="parameter" variability="fixed" unit="kg/m" start="0.616538" initial="exact"/>
    <Float64 name="rhoJ1" valueReference="117" description="Torsional mass moment of inertia per unit length (&gt; 0 in dynamic mode, &gt;= 0 in static mode)" causality="parameter" variability="fixed" unit="kg.m" start="7.70672e-6" initial="exact"/>
    <Float64 name="rhoJ2" valueReference="118" description="Mass moment of inertia per unit length about section axis 2 (&gt; 0 in dynamic mode)" causality="parameter" variability="fixed" unit="kg.m" start="3.85336e-6" initial="exact"/>
    <Float64 name="rhoJ3" valueReference="119" description="Mass moment of inertia per unit length about section axis 3 (&gt; 0 in dynamic mode)" causality="parameter" variability="fixed" unit="kg.m" start="3.85336e-6" initial="exact"/>
    <Float64 name="initial.velocity.x" valueReference="120" description="Initial rigid-body velocity v0 at the point about, global x (v = v0 + w0 x (r - about) at every free or driven node)" causality="parameter" variability="fixed" unit="m/s" start="0" initial="exact"/>
    <Float64 name="initial.velocity.y" valueReference="121" description="Initial rigid-body velocity v0 at the point about, global y (v = v0 + w0 x (r - about) at every free or driven node)" causality="parameter" variability="fixed" unit="m/s" start="0" initial="exact"/>
    <Float64 name="initial.velocity.z" valueReference="122" description="Initial rigid-body velocity v0 at the point about, global z (v = v0 + w0 x (r - about) at every free or driven node)" causality="parameter" variability="fixed" unit="m/s" start="0" initial="exact"/>
    <Float64 name="initial.angularVelocity.x" valueReference="123" description="Initial rigid-body angular velocity w0, global x (v = v0 + w0 x (r - about) at every free or driven node)" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" start="5" initial="exact"/>
    <Float64 name="initial.angularVelocity.y" valueReference="124" description="Initial rigid-body angular velocity w0, global y (v = v0 + w0 x (r - about) at every free or driven node)" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" start="0" initial="exact"/>
    <Float64 name="initial.angularVelocity.z" valueReference="125" description="Initial rigid-body angular velocity w0, global z (v = v0 + w0 x (r - about) at every free or driven node)" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" start="50" initial="exact"/>
    <Float64 name="initial.about.x" valueReference="126" description="Point about which the initial rigid-body motion is given, global x" causality="parameter" variability="fixed" unit="m" start="0" initial="exact"/>
    <Float64 name="initial.about.y" valueReference="127" description="Point about which the initial rigid-body motion is given, global y" causality="parameter" variability="fixed" unit="m" start="0" initial="exact"/>
    <Float64 name="initial.about.z" valueReference="128" description="Point about which the initial rigid-body motion is given, global z" causality="parameter" variability="fixed" unit="m" start="0" initial="exact"/>
    <Int32 name="elements" valueReference="150" description="Number of finite elements, from 1 to 10000 (the whole model is also bounded by its memory, docs/reliability.md)" causality="parameter" variability="fixed" min="1" max="10000" start="4" initial="exact"/>
    <Int32 name="order" valueReference="151" description="Lagrange order of every element, from 1 to 6 (order + 1 nodes per element)" causality="parameter" variability="fixed" min="1" max="6" start="2" initial="exact"/>
    <Int32 name="quadraturePoints" valueReference="152" description="Gauss-Legendre points per element, from 1 to 10 (order = reduced integration, order + 1 = full)" causality="parameter" variability="fixed" min="1" max="10" start="3" initial="exact"/>
    <Int32 name="scheme" valueReference="153" description="Time scheme: 0 = energy-conserving midpoint, 1 = beta-gamma (Newmark-type, uses beta and gamma)" causality="parameter" variability="fixed" min="0" max="1" start="0" initial="exact"/>
    <Float64 name="beta" valueReference="154" description="beta of the beta-gamma scheme (used when scheme = 1; in (0, 1])" causality="parameter" variability="fixed" max="1" start="0.5" initial="exact"/>
    <Float64 name="gamma" valueReference="155" description="gamma of the beta-gamma scheme (used when scheme = 1; in (0, 1])" causality="parameter" variability="fixed" max="1" start="0.5" initial="exact"/>
    <Float64 name="maxStep" valueReference="156" description="Largest internal time step (at least 1e-9 s; at most 100000 internal steps per fmi3DoStep). Tunable: a new value set in step mode applies from the next fmi3DoStep on" causality="parameter" variability="tunable" unit="s" displayUnit="ms" min="1e-9" start="0.01" initial="exact"/>
    <Float64 name="tolerance" valueReference="157" description="Newton convergence tolerance on the relative residual, from 1e-14 to 0.1" causality="parameter" variability="fixed" min="1e-14" max="0.1" start="1e-8" initial="exact"/>
    <Int32 name="maxIterations" valueReference="158" description="Newton iterations per internal step before the step is halved, from 1 to 1000" causality="parameter" variability="fixed" min="1" max="1000" start="25" initial="exact"/>
    <Float64 name="maxRotationPerStep" valueReference="159" description="Largest rotation per internal step at any node, from 0.001 to 3 rad; longer steps are subdivided" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" min="1e-3" max="3" start="1" initial="exact"/>
    <Float64 name="timeLimit" valueReference="160" description="Wall-clock limit of one fmi3DoStep (at least 0.001 s): a step still unfinished then answers fmi2Discard with the state of its last completed internal step" causality="parameter" variability="fixed" unit="s" min="1e-3" start="10" initial="exact"/>
    <Float64 name="endA.position.x" valueReference="300" description="EndA position, global x" causality="output" variability="continuous" intermediateUpdate="true" unit="m" displayUnit="mm" initial="calculated"/>
    <Float64 name="endA.position.y" valueReference="301" description="EndA position, global y" causality="output" variability="continuous" intermediateUpdate="true" unit="m" displayUnit="mm" initial="calculated"/>
    <Float64 name="endA.position.z" valueReference="302" description="EndA position, global z" causality="output" variability="continuous" intermediateUpdate="true" unit="m" displayUnit="mm" initial="calculated"/>
    <Float64 name="endA.velocity.x" valueReference="303" description="EndA velocity, global x" causality="output" variability="continuous" intermediateUpdate="true" unit="m/s" initial="calculated"/>
    <Float64 name="endA.velocity.y" valueReference="304" description="EndA velocity, global y" causality="output" variability="continuous" intermediateUpdate="true" unit="m/s" initial="calculated"/>
    <Float64 name="endA.velocity.z" valueReference="305" description="EndA velocity, global z" causality="output" variability="continuous" intermediateUpdate="true" unit="m/s" initial="calculated"/>
    <Float64 name="endA.orientation.w" valueReference="306" description="EndA orientation: unit quaternion (material to global), scalar part" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
    <Float64 name="endA.orientation.x" valueReference="307" description="EndA orientation quaternion, x part" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
    <Float64 name="endA.orientation.y" valueReference="308" description="EndA orientation quaternion, y part" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
    <Float64 name="endA.orientation.z" valueReference="309" description="EndA orientation quaternion, z part" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
    <Float64 name="endB.position.x" valueReference="310" description="EndB position, global x" causality="output" variability="continuous" intermediateUpdate="true" unit="m" displayUnit="mm" initial="calculated"/>
    <Float64 name="endB.position.y" valueReference="311" description="EndB position, global y" causality="output" variability="continuous" intermediateUpdate="true" unit="m" displayUnit="mm" initial="calculated"/>
    <Float64 name="endB.position.z" valueReference="312" description="EndB position, global z" causality="output" variability="continuous" intermediateUpdate="true" unit="m" displayUnit="mm" initial="calculated"/>
    <Float64 name="endB.velocity.x" valueReference="313" description="EndB velocity, global x" causality="output" variability="continuous" intermediateUpdate="true" unit="m/s" initial="calculated"/>
    <Float64 name="endB.velocity.y" valueReference="314" description="EndB velocity, global y" causality="output" variability="continuous" intermediateUpdate="true" unit="m/s" initial="calculated"/>
    <Float64 name="endB.velocity.z" valueReference="315" description="EndB velocity, global z" causality="output" variability="continuous" intermediateUpdate="true" unit="m/s" initial="calculated"/>
    <Float64 name="endB.orientation.w" valueReference="316" description="EndB orientation: unit quaternion (material to global), scalar part" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
    <Float64 name="endB.orientation.x" valueReference="317" description="EndB orientation quaternion, x part" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
    <Float64 name="endB.orientation.y" valueReference="318" description="EndB orientation quaternion, y part" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
    <Float64 name="endB.orientation.z" valueReference="319" description="EndB orientation quaternion, z part" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
    <Float64 name="energy.kinetic" valueReference="320" description="Kinetic energy of the whole beam" causality="output" variability="continuous" intermediateUpdate="true" unit="J" initial="calculated"/>
    <Float64 name="energy.strain" valueReference="321" description="Elastic strain energy of the whole beam" causality="output" variability="continuous" intermediateUpdate="true" unit="J" initial="calculated"/>
    <Float64 name="energy.total" valueReference="322" description="Kinetic plus strain energy of the whole beam (work of the loads not included)" causality="output" variability="continuous" intermediateUpdate="true" unit="J" initial="calculated"/>
    <Float64 name="momentum.linear.x" valueReference="330" description="Linear momentum of the whole beam, global x" causality="output" variability="continuous" intermediateUpdate="true" unit="N.s" initial="calculated"/>
    <Float64 name="momentum.linear.y" valueReference="331" description="Linear momentum of the whole beam, global y" causality="output" variability="continuous" intermediateUpdate="true" unit="N.s" initial="calculated"/>
    <Float64 name="momentum.linear.z" valueReference="332" description="Linear momentum of the whole beam, global z" causality="output" variability="continuous" intermediateUpdate="true" unit="N.s" initial="calculated"/>
    <Float64 name="momentum.angular.x" valueReference="333" description="Angular momentum of the whole beam about the global origin, global x" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m.s" initial="calculated"/>
    <Float64 name="momentum.angular.y" valueReference="334" description="Angular momentum of the whole beam about the global origin, global y" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m.s" initial="calculated"/>
    <Float64 name="momentum.angular.z" valueReference="335" description="Angular momentum of the whole beam about the global origin, global z" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m.s" initial="calculated"/>
    <Int32 name="solver.iterations" valueReference="340" description="Newton iterations of the last fmi3DoStep, summed over its internal steps (0 after initialisation)" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="solver.steps" valueReference="341" description="Internal time steps (static: load increments) of the last fmi3DoStep, after subdivision and halving (0 after initialisation)" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="solver.halvings" valueReference="342" description="Step halvings needed in the last fmi3DoStep (0 after initialisation)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="solver.quaternionNormError" valueReference="343" description="Largest | |q| - 1 | over every stored quaternion, nodes and integration points (a diagnostic: round-off level)" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
    <Float64 name="solver.compatibilityDrift" valueReference="344" description="Largest |Gamma - R^T r'| over the integration points: drift of the strain integration from compatibility (a diagnostic)" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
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
    <Output valueReference="313" dependencies=""/>
    <Output valueReference="314" dependencies=""/>
    <Output valueReference="315" dependencies=""/>
    <Output valueReference="316" dependencies=""/>
    <Output valueReference="317" dependencies=""/>
    <Output valueReference="318" dependencies=""/>
    <Output valueReference="319" dependencies=""/>
    <Output valueReference="320" dependencies=""/>
    <Output valueReference="321" dependencies=""/>
    <Output valueReference="322" dependencies=""/>
    <Output valueReference="330" dependencies=""/>
    <Output valueReference="331" dependencies=""/>
    <Output valueReference="332" dependencies=""/>
    <Output valueReference="333" dependencies=""/>
    <Output valueReference="334" dependencies=""/>
    <Output valueReference="335" dependencies=""/>
    <Output valueReference="340" dependencies=""/>
    <Output valueReference="341" dependencies=""/>
    <Output valueReference="342" dependencies=""/>
    <Output valueReference="343" dependencies=""/>
    <Output valueReference="344" dependencies=""/>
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
    <InitialUnknown valueReference="313" dependencies=""/>
    <InitialUnknown valueReference="314" dependencies=""/>
    <InitialUnknown valueReference="315" dependencies=""/>
    <InitialUnknown valueReference="316" dependencies=""/>
    <InitialUnknown valueReference="317" dependencies=""/>
    <InitialUnknown valueReference="318" dependencies=""/>
    <InitialUnknown valueReference="319" dependencies=""/>
    <InitialUnknown valueReference="320" dependencies=""/>
    <InitialUnknown valueReference="321" dependencies=""/>
    <InitialUnknown valueReference="322" dependencies=""/>
    <InitialUnknown valueReference="330" dependencies=""/>
    <InitialUnknown valueReference="331" dependencies=""/>
    <InitialUnknown valueReference="332" dependencies=""/>
    <InitialUnknown valueReference="333" dependencies=""/>
    <InitialUnknown valueReference="334" dependencies=""/>
    <InitialUnknown valueReference="335" dependencies=""/>
    <InitialUnknown valueReference="340" dependencies=""/>
    <InitialUnknown valueReference="341" dependencies=""/>
    <InitialUnknown valueReference="342" dependencies=""/>
    <InitialUnknown valueReference="343" dependencies=""/>
    <InitialUnknown valueReference="344" dependencies=""/>
  </ModelStructure>
</fmiModelDescription>
