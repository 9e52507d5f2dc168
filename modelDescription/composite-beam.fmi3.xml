<?xml version="1.0" encoding="UTF-8"?>
<!--
  The FMI 3.0 interface of the quatbeam scene "composite-beam", generated from scenes/composite-beam.xml by
  src/fmi/fmi3/model_description.rs. Do not edit: change the scene file and run `cargo xtask interfaces`.
  The FMU computes this same interface from its resources/scene.xml at fmi3InstantiateCoSimulation and
  refuses an instantiationToken that differs (a hash of the interface, the guid of the FMI 2.0 FMU).
-->
<fmiModelDescription
  fmiVersion="3.0"
  modelName="quatbeam.composite-beam"
  instantiationToken="{4500733d-4e9b-771d-e414-efc8f8670b29}"
  description="A straight composite cantilever with bend-twist coupling (the static benchmark of Wang et al. 2017, BeamDyn): a full 6x6 section table, clamped root, tip force and moment inputs, static equilibrium at every step; tip pose, root reaction and root-section resultants as outputs."
  author="quatbeam developers"
  version="0.2.0"
  copyright="quatbeam developers"
  license="MIT OR Apache-2.0"
  generationTool="quatbeam scene compiler (scenes/composite-beam.xml)"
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

  <DefaultExperiment startTime="0" stopTime="1" stepSize="1"/>

  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="length" valueReference="100" description="Undeformed length of the beam (must be finite and &gt; 0)" causality="parameter" variability="fixed" unit="m" displayUnit="mm" start="0.254" initial="exact"/>
    <Float64 name="axis.x" valueReference="101" description="Undeformed beam direction, global x component (normalised; the section axes follow by the smallest rotation from global x)" causality="parameter" variability="fixed" start="1" initial="exact"/>
    <Float64 name="axis.y" valueReference="102" description="Undeformed beam direction, global y component" causality="parameter" variability="fixed" start="0" initial="exact"/>
    <Float64 name="axis.z" valueReference="103" description="Undeformed beam direction, global z component" causality="parameter" variability="fixed" start="0" initial="exact"/>
    <Float64 name="rootSection.at" valueReference="110" description="Place of the output station rootSection: fraction of the beam's reference length from its start, 0 to 1" causality="parameter" variability="fixed" min="0" max="1" start="0" initial="exact"/>
    <Int32 name="elements" valueReference="150" description="Number of finite elements, from 1 to 10000 (the whole model is also bounded by its memory, docs/reliability.md)" causality="parameter" variability="fixed" min="1" max="10000" start="4" initial="exact"/>
    <Int32 name="order" valueReference="151" description="Lagrange order of every element, from 1 to 6 (order + 1 nodes per element, reduced integration)" causality="parameter" variability="fixed" min="1" max="6" start="4" initial="exact"/>
    <Float64 name="tolerance" valueReference="152" description="Newton convergence tolerance on the relative residual, from 1e-14 to 0.1" causality="parameter" variability="fixed" min="1e-14" max="0.1" start="1e-10" initial="exact"/>
    <Int32 name="maxIterations" valueReference="153" description="Newton iterations per internal step before the step is halved, from 1 to 1000" causality="parameter" variability="fixed" min="1" max="1000" start="25" initial="exact"/>
    <Boolean name="static" valueReference="154" description="true: every fmi3DoStep solves static equilibrium under the inputs at its end (no inertia); false: dynamics" causality="parameter" variability="fixed" start="true" initial="exact"/>
    <Int32 name="loadSteps" valueReference="155" description="Static mode: equal load increments per fmi3DoStep, each halved on failure, from 1 to 10000" causality="parameter" variability="fixed" min="1" max="10000" start="4" initial="exact"/>
    <Float64 name="timeLimit" valueReference="156" description="Wall-clock limit of one fmi3DoStep (at least 0.001 s): a step still unfinished then answers fmi2Discard with the state of its last completed internal step" causality="parameter" variability="fixed" unit="s" min="1e-3" start="10" initial="exact"/>
    <Boolean name="followerLoad" valueReference="157" description="true: the tip force and moment inputs are given in the tip material frame and turn with it; false: global frame (dead load)" causality="parameter" variability="fixed" start="false" initial="exact"/>
    <Float64 name="tip.force.x" valueReference="200" description="Force at the tip, x component (global, or tip material axis 1 if followerLoad)" causality="input" variability="continuous" intermediateUpdate="true" unit="N" displayUnit="kN" start="0"/>
    <Float64 name="tip.force.y" valueReference="201" description="Force at the tip, y component (global, or tip material axis 2 if followerLoad)" causality="input" variability="continuous" intermediateUpdate="true" unit="N" displayUnit="kN" start="0"/>
    <Float64 name="tip.force.z" valueReference="202" description="Force at the tip, z component (global, or tip material axis 3 if followerLoad)" causality="input" variability="continuous" intermediateUpdate="true" unit="N" displayUnit="kN" start="667.233242289075"/>
    <Float64 name="tip.moment.x" valueReference="203" description="Moment at the tip, x component (global, or tip material axis 1 if followerLoad)" causality="input" variability="continuous" intermediateUpdate="true" unit="N.m" start="0"/>
    <Float64 name="tip.moment.y" valueReference="204" description="Moment at the tip, y component (global, or tip material axis 2 if followerLoad)" causality="input" variability="continuous" intermediateUpdate="true" unit="N.m" start="0"/>
    <Float64 name="tip.moment.z" valueReference="205" description="Moment at the tip, z component (global, or tip material axis 3 if followerLoad)" causality="input" variability="continuous" intermediateUpdate="true" unit="N.m" start="0"/>
    <Float64 name="tip.position.x" valueReference="300" description="Tip position, global x" causality="output" variability="continuous" intermediateUpdate="true" unit="m" displayUnit="mm" initial="calculated"/>
    <Float64 name="tip.position.y" valueReference="301" description="Tip position, global y" causality="output" variability="continuous" intermediateUpdate="true" unit="m" displayUnit="mm" initial="calculated"/>
    <Float64 name="tip.position.z" valueReference="302" description="Tip position, global z" causality="output" variability="continuous" intermediateUpdate="true" unit="m" displayUnit="mm" initial="calculated"/>
    <Float64 name="tip.orientation.w" valueReference="303" description="Tip orientation: unit quaternion (material to global), scalar part" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
    <Float64 name="tip.orientation.x" valueReference="304" description="Tip orientation quaternion, x part" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
    <Float64 name="tip.orientation.y" valueReference="305" description="Tip orientation quaternion, y part" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
    <Float64 name="tip.orientation.z" valueReference="306" description="Tip orientation quaternion, z part" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
    <Float64 name="root.force.x" valueReference="310" description="Force the beam exerts on its root support, global x" causality="output" variability="continuous" intermediateUpdate="true" unit="N" displayUnit="kN" initial="calculated"/>
    <Float64 name="root.force.y" valueReference="311" description="Force the beam exerts on its root support, global y" causality="output" variability="continuous" intermediateUpdate="true" unit="N" displayUnit="kN" initial="calculated"/>
    <Float64 name="root.force.z" valueReference="312" description="Force the beam exerts on its root support, global z" causality="output" variability="continuous" intermediateUpdate="true" unit="N" displayUnit="kN" initial="calculated"/>
    <Float64 name="root.moment.x" valueReference="313" description="Moment the beam exerts on its root support, about the root point, global x" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m" initial="calculated"/>
    <Float64 name="root.moment.y" valueReference="314" description="Moment the beam exerts on its root support, about the root point, global y" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m" initial="calculated"/>
    <Float64 name="root.moment.z" valueReference="315" description="Moment the beam exerts on its root support, about the root point, global z" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m" initial="calculated"/>
    <Float64 name="rootSection.force.x" valueReference="320" description="Internal force at station rootSection (of the part of the beam beyond the station on the part before it), global x" causality="output" variability="continuous" intermediateUpdate="true" unit="N" displayUnit="kN" initial="calculated"/>
    <Float64 name="rootSection.force.y" valueReference="321" description="Internal force at station rootSection (of the part of the beam beyond the station on the part before it), global y" causality="output" variability="continuous" intermediateUpdate="true" unit="N" displayUnit="kN" initial="calculated"/>
    <Float64 name="rootSection.force.z" valueReference="322" description="Internal force at station rootSection (of the part of the beam beyond the station on the part before it), global z" causality="output" variability="continuous" intermediateUpdate="true" unit="N" displayUnit="kN" initial="calculated"/>
    <Float64 name="rootSection.moment.x" valueReference="323" description="Internal moment at station rootSection (of the part of the beam beyond the station on the part before it, about the station point), global x" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m" displayUnit="kN.m" initial="calculated"/>
    <Float64 name="rootSection.moment.y" valueReference="324" description="Internal moment at station rootSection (of the part of the beam beyond the station on the part before it, about the station point), global y" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m" displayUnit="kN.m" initial="calculated"/>
    <Float64 name="rootSection.moment.z" valueReference="325" description="Internal moment at station rootSection (of the part of the beam beyond the station on the part before it, about the station point), global z" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m" displayUnit="kN.m" initial="calculated"/>
    <Float64 name="rootSection.localForce.x" valueReference="326" description="Internal force at station rootSection, along its material axis 1 (axis 1: axial force)" causality="output" variability="continuous" intermediateUpdate="true" unit="N" displayUnit="kN" initial="calculated"/>
    <Float64 name="rootSection.localForce.y" valueReference="327" description="Internal force at station rootSection, along its material axis 2 (axis 1: axial force)" causality="output" variability="continuous" intermediateUpdate="true" unit="N" displayUnit="kN" initial="calculated"/>
    <Float64 name="rootSection.localForce.z" valueReference="328" description="Internal force at station rootSection, along its material axis 3 (axis 1: axial force)" causality="output" variability="continuous" intermediateUpdate="true" unit="N" displayUnit="kN" initial="calculated"/>
    <Float64 name="rootSection.localMoment.x" valueReference="329" description="Internal moment at station rootSection, about its material axis 1 (axis 1: torsion)" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m" displayUnit="kN.m" initial="calculated"/>
    <Float64 name="rootSection.localMoment.y" valueReference="330" description="Internal moment at station rootSection, about its material axis 2 (axis 1: torsion)" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m" displayUnit="kN.m" initial="calculated"/>
    <Float64 name="rootSection.localMoment.z" valueReference="331" description="Internal moment at station rootSection, about its material axis 3 (axis 1: torsion)" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m" displayUnit="kN.m" initial="calculated"/>
    <Float64 name="energy.strain" valueReference="340" description="Elastic strain energy of the whole beam" causality="output" variability="continuous" intermediateUpdate="true" unit="J" initial="calculated"/>
    <Int32 name="solver.iterations" valueReference="350" description="Newton iterations of the last fmi3DoStep, summed over its internal steps (0 after initialisation)" causality="output" variability="discrete" initial="calculated"/>
  </ModelVariables>

  <ModelStructure>
    <Output valueReference="300" dependencies=""/>
    <Output valueReference="301" dependencies=""/>
    <Output valueReference="302" dependencies=""/>
    <Output valueReference="303" dependencies=""/>
    <Output valueReference="304" dependencies=""/>
    <Output valueReference="305" dependencies=""/>
    <Output valueReference="306" dependencies=""/>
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
    <Output valueReference="326" dependencies=""/>
    <Output valueReference="327" dependencies=""/>
    <Output valueReference="328" dependencies=""/>
    <Output valueReference="329" dependencies=""/>
    <Output valueReference="330" dependencies=""/>
    <Output valueReference="331" dependencies=""/>
    <Output valueReference="340" dependencies=""/>
    <Output valueReference="350" dependencies=""/>
    <!-- the consistent initial acceleration M a0 = F(t0) - Fint(t0) depends on the load inputs set in initialization mode; every other output at t0 does not -->
    <InitialUnknown valueReference="300" dependencies=""/>
    <InitialUnknown valueReference="301" dependencies=""/>
    <InitialUnknown valueReference="302" dependencies=""/>
    <InitialUnknown valueReference="303" dependencies=""/>
    <InitialUnknown valueReference="304" dependencies=""/>
    <InitialUnknown valueReference="305" dependencies=""/>
    <InitialUnknown valueReference="306" dependencies=""/>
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
    <InitialUnknown valueReference="326" dependencies=""/>
    <InitialUnknown valueReference="327" dependencies=""/>
    <InitialUnknown valueReference="328" dependencies=""/>
    <InitialUnknown valueReference="329" dependencies=""/>
    <InitialUnknown valueReference="330" dependencies=""/>
    <InitialUnknown valueReference="331" dependencies=""/>
    <InitialUnknown valueReference="340" dependencies=""/>
    <InitialUnknown valueReference="350" dependencies=""/>
  </ModelStructure>
</fmiModelDescription>
