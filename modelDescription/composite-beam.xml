<?xml version="1.0" encoding="UTF-8"?>
<!--
  The FMI 2.0 interface of the quatbeam scene "composite-beam", generated from scenes/composite-beam.xml by
  src/fmi/fmi2/model_description.rs. Do not edit: change the scene file and run `cargo xtask interfaces`.
  The FMU computes this same interface from its resources/scene.xml at fmi2Instantiate and refuses a
  guid that differs (the guid is a hash of the interface: every variable with its attributes).
-->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="quatbeam.composite-beam"
  guid="{4500733d-4e9b-771d-e414-efc8f8670b29}"
  description="A straight composite cantilever with bend-twist coupling (the static benchmark of Wang et al. 2017, BeamDyn): a full 6x6 section table, clamped root, tip force and moment inputs, static equilibrium at every step; tip pose, root reaction and root-section resultants as outputs."
  author="quatbeam developers"
  version="0.2.0"
  copyright="quatbeam developers"
  license="MIT OR Apache-2.0"
  generationTool="quatbeam 0.2.0"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="quatbeam"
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
    <!-- 1 --><ScalarVariable name="time" valueReference="0" causality="independent" variability="continuous" description="Simulation time"><Real unit="s"/></ScalarVariable>
    <!-- 2 --><ScalarVariable name="length" valueReference="100" causality="parameter" variability="fixed" initial="exact" description="Undeformed length of the beam (must be finite and &gt; 0)"><Real unit="m" displayUnit="mm" start="0.254"/></ScalarVariable>
    <!-- 3 --><ScalarVariable name="axis.x" valueReference="101" causality="parameter" variability="fixed" initial="exact" description="Undeformed beam direction, global x component (normalised; the section axes follow by the smallest rotation from global x)"><Real start="1"/></ScalarVariable>
    <!-- 4 --><ScalarVariable name="axis.y" valueReference="102" causality="parameter" variability="fixed" initial="exact" description="Undeformed beam direction, global y component"><Real start="0"/></ScalarVariable>
    <!-- 5 --><ScalarVariable name="axis.z" valueReference="103" causality="parameter" variability="fixed" initial="exact" description="Undeformed beam direction, global z component"><Real start="0"/></ScalarVariable>
    <!-- 6 --><ScalarVariable name="rootSection.at" valueReference="110" causality="parameter" variability="fixed" initial="exact" description="Place of the output station rootSection: fraction of the beam's reference length from its start, 0 to 1"><Real start="0" min="0" max="1"/></ScalarVariable>
    <!-- 7 --><ScalarVariable name="elements" valueReference="150" causality="parameter" variability="fixed" initial="exact" description="Number of finite elements, from 1 to 10000 (the whole model is also bounded by its memory, docs/reliability.md)"><Integer start="4" min="1" max="10000"/></ScalarVariable>
    <!-- 8 --><ScalarVariable name="order" valueReference="151" causality="parameter" variability="fixed" initial="exact" description="Lagrange order of every element, from 1 to 6 (order + 1 nodes per element, reduced integration)"><Integer start="4" min="1" max="6"/></ScalarVariable>
    <!-- 9 --><ScalarVariable name="tolerance" valueReference="152" causality="parameter" variability="fixed" initial="exact" description="Newton convergence tolerance on the relative residual, from 1e-14 to 0.1"><Real start="1e-10" min="1e-14" max="0.1"/></ScalarVariable>
    <!-- 10 --><ScalarVariable name="maxIterations" valueReference="153" causality="parameter" variability="fixed" initial="exact" description="Newton iterations per internal step before the step is halved, from 1 to 1000"><Integer start="25" min="1" max="1000"/></ScalarVariable>
    <!-- 11 --><ScalarVariable name="static" valueReference="154" causality="parameter" variability="fixed" initial="exact" description="true: every fmi2DoStep solves static equilibrium under the inputs at its end (no inertia); false: dynamics"><Boolean start="true"/></ScalarVariable>
    <!-- 12 --><ScalarVariable name="loadSteps" valueReference="155" causality="parameter" variability="fixed" initial="exact" description="Static mode: equal load increments per fmi2DoStep, each halved on failure, from 1 to 10000"><Integer start="4" min="1" max="10000"/></ScalarVariable>
    <!-- 13 --><ScalarVariable name="timeLimit" valueReference="156" causality="parameter" variability="fixed" initial="exact" description="Wall-clock limit of one fmi2DoStep (at least 0.001 s): a step still unfinished then answers fmi2Discard with the state of its last completed internal step"><Real unit="s" start="10" min="1e-3"/></ScalarVariable>
    <!-- 14 --><ScalarVariable name="followerLoad" valueReference="157" causality="parameter" variability="fixed" initial="exact" description="true: the tip force and moment inputs are given in the tip material frame and turn with it; false: global frame (dead load)"><Boolean start="false"/></ScalarVariable>
    <!-- 15 --><ScalarVariable name="tip.force.x" valueReference="200" causality="input" variability="continuous" description="Force at the tip, x component (global, or tip material axis 1 if followerLoad)"><Real unit="N" displayUnit="kN" start="0"/></ScalarVariable>
    <!-- 16 --><ScalarVariable name="tip.force.y" valueReference="201" causality="input" variability="continuous" description="Force at the tip, y component (global, or tip material axis 2 if followerLoad)"><Real unit="N" displayUnit="kN" start="0"/></ScalarVariable>
    <!-- 17 --><ScalarVariable name="tip.force.z" valueReference="202" causality="input" variability="continuous" description="Force at the tip, z component (global, or tip material axis 3 if followerLoad)"><Real unit="N" displayUnit="kN" start="667.233242289075"/></ScalarVariable>
    <!-- 18 --><ScalarVariable name="tip.moment.x" valueReference="203" causality="input" variability="continuous" description="Moment at the tip, x component (global, or tip material axis 1 if followerLoad)"><Real unit="N.m" start="0"/></ScalarVariable>
    <!-- 19 --><ScalarVariable name="tip.moment.y" valueReference="204" causality="input" variability="continuous" description="Moment at the tip, y component (global, or tip material axis 2 if followerLoad)"><Real unit="N.m" start="0"/></ScalarVariable>
    <!-- 20 --><ScalarVariable name="tip.moment.z" valueReference="205" causality="input" variability="continuous" description="Moment at the tip, z component (global, or tip material axis 3 if followerLoad)"><Real unit="N.m" start="0"/></ScalarVariable>
    <!-- 21 --><ScalarVariable name="tip.position.x" valueReference="300" causality="output" variability="continuous" initial="calculated" description="Tip position, global x"><Real unit="m" displayUnit="mm"/></ScalarVariable>
    <!-- 22 --><ScalarVariable name="tip.position.y" valueReference="301" causality="output" variability="continuous" initial="calculated" description="Tip position, global y"><Real unit="m" displayUnit="mm"/></ScalarVariable>
    <!-- 23 --><ScalarVariable name="tip.position.z" valueReference="302" causality="output" variability="continuous" initial="calculated" description="Tip position, global z"><Real unit="m" displayUnit="mm"/></ScalarVariable>
    <!-- 24 --><ScalarVariable name="tip.orientation.w" valueReference="303" causality="output" variability="continuous" initial="calculated" description="Tip orientation: unit quaternion (material to global), scalar part"><Real/></ScalarVariable>
    <!-- 25 --><ScalarVariable name="tip.orientation.x" valueReference="304" causality="output" variability="continuous" initial="calculated" description="Tip orientation quaternion, x part"><Real/></ScalarVariable>
    <!-- 26 --><ScalarVariable name="tip.orientation.y" valueReference="305" causality="output" variability="continuous" initial="calculated" description="Tip orientation quaternion, y part"><Real/></ScalarVariable>
    <!-- 27 --><ScalarVariable name="tip.orientation.z" valueReference="306" causality="output" variability="continuous" initial="calculated" description="Tip orientation quaternion, z part"><Real/></ScalarVariable>
    <!-- 28 --><ScalarVariable name="root.force.x" valueReference="310" causality="output" variability="continuous" initial="calculated" description="Force the beam exerts on its root support, global x"><Real unit="N" displayUnit="kN"/></ScalarVariable>
    <!-- 29 --><ScalarVariable name="root.force.y" valueReference="311" causality="output" variability="continuous" initial="calculated" description="Force the beam exerts on its root support, global y"><Real unit="N" displayUnit="kN"/></ScalarVariable>
    <!-- 30 --><ScalarVariable name="root.force.z" valueReference="312" causality="output" variability="continuous" initial="calculated" description="Force the beam exerts on its root support, global z"><Real unit="N" displayUnit="kN"/></ScalarVariable>
    <!-- 31 --><ScalarVariable name="root.moment.x" valueReference="313" causality="output" variability="continuous" initial="calculated" description="Moment the beam exerts on its root support, about the root point, global x"><Real unit="N.m"/></ScalarVariable>
    <!-- 32 --><ScalarVariable name="root.moment.y" valueReference="314" causality="output" variability="continuous" initial="calculated" description="Moment the beam exerts on its root support, about the root point, global y"><Real unit="N.m"/></ScalarVariable>
    <!-- 33 --><ScalarVariable name="root.moment.z" valueReference="315" causality="output" variability="continuous" initial="calculated" description="Moment the beam exerts on its root support, about the root point, global z"><Real unit="N.m"/></ScalarVariable>
    <!-- 34 --><ScalarVariable name="rootSection.force.x" valueReference="320" causality="output" variability="continuous" initial="calculated" description="Internal force at station rootSection (of the part of the beam beyond the station on the part before it), global x"><Real unit="N" displayUnit="kN"/></ScalarVariable>
    <!-- 35 --><ScalarVariable name="rootSection.force.y" valueReference="321" causality="output" variability="continuous" initial="calculated" description="Internal force at station rootSection (of the part of the beam beyond the station on the part before it), global y"><Real unit="N" displayUnit="kN"/></ScalarVariable>
    <!-- 36 --><ScalarVariable name="rootSection.force.z" valueReference="322" causality="output" variability="continuous" initial="calculated" description="Internal force at station rootSection (of the part of the beam beyond the station on the part before it), global z"><Real unit="N" displayUnit="kN"/></ScalarVariable>
    <!-- 37 --><ScalarVariable name="rootSection.moment.x" valueReference="323" causality="output" variability="continuous" initial="calculated" description="Internal moment at station rootSection (of the part of the beam beyond the station on the part before it, about the station point), global x"><Real unit="N.m" displayUnit="kN.m"/></ScalarVariable>
    <!-- 38 --><ScalarVariable name="rootSection.moment.y" valueReference="324" causality="output" variability="continuous" initial="calculated" description="Internal moment at station rootSection (of the part of the beam beyond the station on the part before it, about the station point), global y"><Real unit="N.m" displayUnit="kN.m"/></ScalarVariable>
    <!-- 39 --><ScalarVariable name="rootSection.moment.z" valueReference="325" causality="output" variability="continuous" initial="calculated" description="Internal moment at station rootSection (of the part of the beam beyond the station on the part before it, about the station point), global z"><Real unit="N.m" displayUnit="kN.m"/></ScalarVariable>
    <!-- 40 --><ScalarVariable name="rootSection.localForce.x" valueReference="326" causality="output" variability="continuous" initial="calculated" description="Internal force at station rootSection, along its material axis 1 (axis 1: axial force)"><Real unit="N" displayUnit="kN"/></ScalarVariable>
    <!-- 41 --><ScalarVariable name="rootSection.localForce.y" valueReference="327" causality="output" variability="continuous" initial="calculated" description="Internal force at station rootSection, along its material axis 2 (axis 1: axial force)"><Real unit="N" displayUnit="kN"/></ScalarVariable>
    <!-- 42 --><ScalarVariable name="rootSection.localForce.z" valueReference="328" causality="output" variability="continuous" initial="calculated" description="Internal force at station rootSection, along its material axis 3 (axis 1: axial force)"><Real unit="N" displayUnit="kN"/></ScalarVariable>
    <!-- 43 --><ScalarVariable name="rootSection.localMoment.x" valueReference="329" causality="output" variability="continuous" initial="calculated" description="Internal moment at station rootSection, about its material axis 1 (axis 1: torsion)"><Real unit="N.m" displayUnit="kN.m"/></ScalarVariable>
    <!-- 44 --><ScalarVariable name="rootSection.localMoment.y" valueReference="330" causality="output" variability="continuous" initial="calculated" description="Internal moment at station rootSection, about its material axis 2 (axis 1: torsion)"><Real unit="N.m" displayUnit="kN.m"/></ScalarVariable>
    <!-- 45 --><ScalarVariable name="rootSection.localMoment.z" valueReference="331" causality="output" variability="continuous" initial="calculated" description="Internal moment at station rootSection, about its material axis 3 (axis 1: torsion)"><Real unit="N.m" displayUnit="kN.m"/></ScalarVariable>
    <!-- 46 --><ScalarVariable name="energy.strain" valueReference="340" causality="output" variability="continuous" initial="calculated" description="Elastic strain energy of the whole beam"><Real unit="J"/></ScalarVariable>
    <!-- 47 --><ScalarVariable name="solver.iterations" valueReference="350" causality="output" variability="discrete" initial="calculated" description="Newton iterations of the last fmi2DoStep, summed over its internal steps (0 after initialisation)"><Integer/></ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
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
    </Outputs>
    <InitialUnknowns>
      <!-- the consistent initial acceleration M a0 = F(t0) - Fint(t0) depends on the load inputs set in initialization mode; every other output at t0 does not -->
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
