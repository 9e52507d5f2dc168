<?xml version="1.0" encoding="UTF-8"?>
<!--
  The FMI 3.0 interface of the quatbeam scene "bend-45", generated from scenes/bend-45.xml by
  src/fmi/fmi3/model_description.rs. Do not edit: change the scene file and run `cargo xtask interfaces`.
  The FMU computes this same interface from its resources/scene.xml at fmi3InstantiateCoSimulation and
  refuses an instantiationToken that differs (a hash of the interface, the guid of the FMI 2.0 FMU).
-->
<fmiModelDescription
  fmiVersion="3.0"
  modelName="quatbeam.bend-45"
  instantiationToken="{7fc76a02-828e-290d-0195-802ba7c5bf79}"
  description="S5, the 45-degree bend (Bathe and Bolourchi 1979), static: an arc of radius 100 clamped at the origin with a dead tip force input; every fmi2DoStep solves equilibrium under the inputs at its end."
  author="quatbeam developers"
  version="0.2.0"
  copyright="quatbeam developers"
  license="MIT OR Apache-2.0"
  generationTool="quatbeam scene compiler (scenes/bend-45.xml)"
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
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/><DisplayUnit name="kN" factor="0.001"/><DisplayUnit name="MN" factor="1e-6"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/><DisplayUnit name="kN.m" factor="0.001"/></Unit>
    <Unit name="N.m2"><BaseUnit kg="1" m="3" s="-2"/><DisplayUnit name="kN.m2" factor="0.001"/></Unit>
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

  <DefaultExperiment startTime="0" stopTime="3" stepSize="1"/>

  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="radius" valueReference="100" description="Radius of the circular arc the beam (&gt; 0)" causality="parameter" variability="fixed" unit="m" start="100" initial="exact"/>
    <Float64 name="angle" valueReference="101" description="Angle the arc the beam turns through (&gt; 0)" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" start="0.7853981633974483" initial="exact"/>
    <Float64 name="bend.x" valueReference="102" description="Material axis the arc the beam bends about, component x = material axis 1 (normalised; non-zero)" causality="parameter" variability="fixed" start="0" initial="exact"/>
    <Float64 name="bend.y" valueReference="103" description="Material axis the arc the beam bends about, component y = material axis 2 (normalised; non-zero)" causality="parameter" variability="fixed" start="0" initial="exact"/>
    <Float64 name="bend.z" valueReference="104" description="Material axis the arc the beam bends about, component z = material axis 3 (normalised; non-zero)" causality="parameter" variability="fixed" start="-1" initial="exact"/>
    <Float64 name="rotation.x" valueReference="105" description="Rotation vector of the beam material frame from the global axes (axis times angle), global x" causality="parameter" variability="fixed" unit="rad" start="0" initial="exact"/>
    <Float64 name="rotation.y" valueReference="106" description="Rotation vector of the beam material frame from the global axes (axis times angle), global y" causality="parameter" variability="fixed" unit="rad" start="0" initial="exact"/>
    <Float64 name="rotation.z" valueReference="107" description="Rotation vector of the beam material frame from the global axes (axis times angle), global z" causality="parameter" variability="fixed" unit="rad" start="1.5707963267948966" initial="exact"/>
    <Float64 name="EA" valueReference="110" description="Axial stiffness E A (&gt; 0)" causality="parameter" variability="fixed" unit="N" displayUnit="kN" start="1e7" initial="exact"/>
    <Float64 name="GA2" valueReference="111" description="Shear stiffness along section axis 2, shear coefficient included (&gt; 0)" causality="parameter" variability="fixed" unit="N" displayUnit="kN" start="4166670" initial="exact"/>
    <Float64 name="GA3" valueReference="112" description="Shear stiffness along section axis 3, shear coefficient included (&gt; 0)" causality="parameter" variability="fixed" unit="N" displayUnit="kN" start="4166670" initial="exact"/>
    <Float64 name="GJ" valueReference="113" description="Torsional stiffness G J (&gt; 0)" causality="parameter" variability="fixed" unit="N.m2" start="833300" initial="exact"/>
    <Float64 name="EI2" valueReference="114" description="Bending stiffness about section axis 2 (&gt; 0)" causality="parameter" variability="fixed" unit="N.m2" start="833300" initial="exact"/>
    <Float64 name="EI3" valueReference="115" description="Bending stiffness about section axis 3 (&gt; 0)" causality="parameter" variability="fixed" unit="N.m2" start="833300" initial="exact"/>
    <Int32 name="elements" valueReference="150" description="Number of finite elements, from 1 to 10000 (the whole model is also bounded by its memory, docs/reliability.md)" causality="parameter" variability="fixed" min="1" max="10000" start="8" initial="exact"/>
    <Int32 name="order" valueReference="151" description="Lagrange order of every element, from 1 to 6 (order + 1 nodes per element, reduced integration)" causality="parameter" variability="fixed" min="1" max="6" start="4" initial="exact"/>
    <Float64 name="tolerance" valueReference="152" description="Newton convergence tolerance on the relative residual, from 1e-14 to 0.1" causality="parameter" variability="fixed" min="1e-14" max="0.1" start="1e-10" initial="exact"/>
    <Int32 name="maxIterations" valueReference="153" description="Newton iterations per internal step before the step is halved, from 1 to 1000" causality="parameter" variability="fixed" min="1" max="1000" start="25" initial="exact"/>
    <Boolean name="static" valueReference="154" description="true: every fmi3DoStep solves static equilibrium under the inputs at its end (no inertia); false: dynamics" causality="parameter" variability="fixed" start="true" initial="exact"/>
    <Int32 name="loadSteps" valueReference="155" description="Static mode: equal load increments per fmi3DoStep, each halved on failure, from 1 to 10000" causality="parameter" variability="fixed" min="1" max="10000" start="5" initial="exact"/>
    <Float64 name="timeLimit" valueReference="156" description="Wall-clock limit of one fmi3DoStep (at least 0.001 s): a step still unfinished then answers fmi2Discard with the state of its last completed internal step" causality="parameter" variability="fixed" unit="s" min="1e-3" start="10" initial="exact"/>
    <Boolean name="followerLoad" valueReference="157" description="true: the tip force inputs are given in the tip material frame and turn with it; false: global frame (dead load)" causality="parameter" variability="fixed" start="false" initial="exact"/>
    <Float64 name="tip.schedule" valueReference="158" description="Factor on the scheduled loads or drive of port tip (the &lt;schedule&gt; tables of the scene file; 1 as written, 0 switches them off); they add to the inputs" causality="parameter" variability="fixed" start="1" initial="exact"/>
    <Float64 name="tip.force.x" valueReference="200" description="Force at the tip, x component (global, or tip material axis 1 if followerLoad)" causality="input" variability="continuous" intermediateUpdate="true" unit="N" displayUnit="kN" start="0"/>
    <Float64 name="tip.force.y" valueReference="201" description="Force at the tip, y component (global, or tip material axis 2 if followerLoad)" causality="input" variability="continuous" intermediateUpdate="true" unit="N" displayUnit="kN" start="0"/>
    <Float64 name="tip.force.z" valueReference="202" description="Force at the tip, z component (global, or tip material axis 3 if followerLoad)" causality="input" variability="continuous" intermediateUpdate="true" unit="N" displayUnit="kN" start="0"/>
    <Float64 name="root.force.x" valueReference="300" description="Force the beam exerts on its root support, global x" causality="output" variability="continuous" intermediateUpdate="true" unit="N" displayUnit="kN" initial="calculated"/>
    <Float64 name="root.force.y" valueReference="301" description="Force the beam exerts on its root support, global y" causality="output" variability="continuous" intermediateUpdate="true" unit="N" displayUnit="kN" initial="calculated"/>
    <Float64 name="root.force.z" valueReference="302" description="Force the beam exerts on its root support, global z" causality="output" variability="continuous" intermediateUpdate="true" unit="N" displayUnit="kN" initial="calculated"/>
    <Float64 name="root.moment.x" valueReference="303" description="Moment the beam exerts on its root support, about the root point, global x" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m" initial="calculated"/>
    <Float64 name="root.moment.y" valueReference="304" description="Moment the beam exerts on its root support, about the root point, global y" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m" initial="calculated"/>
    <Float64 name="root.moment.z" valueReference="305" description="Moment the beam exerts on its root support, about the root point, global z" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m" initial="calculated"/>
    <Float64 name="tip.position.x" valueReference="310" description="Tip position, global x" causality="output" variability="continuous" intermediateUpdate="true" unit="m" displayUnit="mm" initial="calculated"/>
    <Float64 name="tip.position.y" valueReference="311" description="Tip position, global y" causality="output" variability="continuous" intermediateUpdate="true" unit="m" displayUnit="mm" initial="calculated"/>
    <Float64 name="tip.position.z" valueReference="312" description="Tip position, global z" causality="output" variability="continuous" intermediateUpdate="true" unit="m" displayUnit="mm" initial="calculated"/>
    <Float64 name="tip.orientation.w" valueReference="313" description="Tip orientation: unit quaternion (material to global), scalar part" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
    <Float64 name="tip.orientation.x" valueReference="314" description="Tip orientation quaternion, x part" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
    <Float64 name="tip.orientation.y" valueReference="315" description="Tip orientation quaternion, y part" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
    <Float64 name="tip.orientation.z" valueReference="316" description="Tip orientation quaternion, z part" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
    <Float64 name="energy.strain" valueReference="320" description="Elastic strain energy of the whole beam" causality="output" variability="continuous" intermediateUpdate="true" unit="J" initial="calculated"/>
    <Int32 name="solver.iterations" valueReference="330" description="Newton iterations of the last fmi3DoStep, summed over its internal steps (0 after initialisation)" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="solver.steps" valueReference="331" description="Internal time steps (static: load increments) of the last fmi3DoStep, after subdivision and halving (0 after initialisation)" causality="output" variability="discrete" initial="calculated"/>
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
    <Output valueReference="316" dependencies=""/>
    <Output valueReference="320" dependencies=""/>
    <Output valueReference="330" dependencies=""/>
    <Output valueReference="331" dependencies=""/>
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
    <InitialUnknown valueReference="316" dependencies=""/>
    <InitialUnknown valueReference="320" dependencies=""/>
    <InitialUnknown valueReference="330" dependencies=""/>
    <InitialUnknown valueReference="331" dependencies=""/>
  </ModelStructure>
</fmiModelDescription>
