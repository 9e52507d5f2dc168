<?xml version="1.0" encoding="UTF-8"?>
<!--
  The FMI 2.0 interface of the quatbeam scene "bend-45", generated from scenes/bend-45.xml by
  src/fmi/fmi2/model_description.rs. Do not edit: change the scene file and run `cargo xtask interfaces`.
  The FMU computes this same interface from its resources/scene.xml at fmi2Instantiate and refuses a
  guid that differs (the guid is a hash of the interface: every variable with its attributes).
-->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="quatbeam.bend-45"
  guid="{7fc76a02-828e-290d-0195-802ba7c5bf79}"
  description="S5, the 45-degree bend (Bathe and Bolourchi 1979), static: an arc of radius 100 clamped at the origin with a dead tip force input; every fmi2DoStep solves equilibrium under the inputs at its end."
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
    <!-- 1 --><ScalarVariable name="time" valueReference="0" causality="independent" variability="continuous" description="Simulation time"><Real unit="s"/></ScalarVariable>
    <!-- 2 --><ScalarVariable name="radius" valueReference="100" causality="parameter" variability="fixed" initial="exact" description="Radius of the circular arc the beam (&gt; 0)"><Real unit="m" start="100"/></ScalarVariable>
    <!-- 3 --><ScalarVariable name="angle" valueReference="101" causality="parameter" variability="fixed" initial="exact" description="Angle the arc the beam turns through (&gt; 0)"><Real unit="rad" displayUnit="deg" start="0.7853981633974483"/></ScalarVariable>
    <!-- 4 --><ScalarVariable name="bend.x" valueReference="102" causality="parameter" variability="fixed" initial="exact" description="Material axis the arc the beam bends about, component x = material axis 1 (normalised; non-zero)"><Real start="0"/></ScalarVariable>
    <!-- 5 --><ScalarVariable name="bend.y" valueReference="103" causality="parameter" variability="fixed" initial="exact" description="Material axis the arc the beam bends about, component y = material axis 2 (normalised; non-zero)"><Real start="0"/></ScalarVariable>
    <!-- 6 --><ScalarVariable name="bend.z" valueReference="104" causality="parameter" variability="fixed" initial="exact" description="Material axis the arc the beam bends about, component z = material axis 3 (normalised; non-zero)"><Real start="-1"/></ScalarVariable>
    <!-- 7 --><ScalarVariable name="rotation.x" valueReference="105" causality="parameter" variability="fixed" initial="exact" description="Rotation vector of the beam material frame from the global axes (axis times angle), global x"><Real unit="rad" start="0"/></ScalarVariable>
    <!-- 8 --><ScalarVariable name="rotation.y" valueReference="106" causality="parameter" variability="fixed" initial="exact" description="Rotation vector of the beam material frame from the global axes (axis times angle), global y"><Real unit="rad" start="0"/></ScalarVariable>
    <!-- 9 --><ScalarVariable name="rotation.z" valueReference="107" causality="parameter" variability="fixed" initial="exact" description="Rotation vector of the beam material frame from the global axes (axis times angle), global z"><Real unit="rad" start="1.5707963267948966"/></ScalarVariable>
    <!-- 10 --><ScalarVariable name="EA" valueReference="110" causality="parameter" variability="fixed" initial="exact" description="Axial stiffness E A (&gt; 0)"><Real unit="N" displayUnit="kN" start="1e7"/></ScalarVariable>
    <!-- 11 --><ScalarVariable name="GA2" valueReference="111" causality="parameter" variability="fixed" initial="exact" description="Shear stiffness along section axis 2, shear coefficient included (&gt; 0)"><Real unit="N" displayUnit="kN" start="4166670"/></ScalarVariable>
    <!-- 12 --><ScalarVariable name="GA3" valueReference="112" causality="parameter" variability="fixed" initial="exact" description="Shear stiffness along section axis 3, shear coefficient included (&gt; 0)"><Real unit="N" displayUnit="kN" start="4166670"/></ScalarVariable>
    <!-- 13 --><ScalarVariable name="GJ" valueReference="113" causality="parameter" variability="fixed" initial="exact" description="Torsional stiffness G J (&gt; 0)"><Real unit="N.m2" start="833300"/></ScalarVariable>
    <!-- 14 --><ScalarVariable name="EI2" valueReference="114" causality="parameter" variability="fixed" initial="exact" description="Bending stiffness about section axis 2 (&gt; 0)"><Real unit="N.m2" start="833300"/></ScalarVariable>
    <!-- 15 --><ScalarVariable name="EI3" valueReference="115" causality="parameter" variability="fixed" initial="exact" description="Bending stiffness about section axis 3 (&gt; 0)"><Real unit="N.m2" start="833300"/></ScalarVariable>
    <!-- 16 --><ScalarVariable name="elements" valueReference="150" causality="parameter" variability="fixed" initial="exact" description="Number of finite elements, from 1 to 10000 (the whole model is also bounded by its memory, docs/reliability.md)"><Integer start="8" min="1" max="10000"/></ScalarVariable>
    <!-- 17 --><ScalarVariable name="order" valueReference="151" causality="parameter" variability="fixed" initial="exact" description="Lagrange order of every element, from 1 to 6 (order + 1 nodes per element, reduced integration)"><Integer start="4" min="1" max="6"/></ScalarVariable>
    <!-- 18 --><ScalarVariable name="tolerance" valueReference="152" causality="parameter" variability="fixed" initial="exact" description="Newton convergence tolerance on the relative residual, from 1e-14 to 0.1"><Real start="1e-10" min="1e-14" max="0.1"/></ScalarVariable>
    <!-- 19 --><ScalarVariable name="maxIterations" valueReference="153" causality="parameter" variability="fixed" initial="exact" description="Newton iterations per internal step before the step is halved, from 1 to 1000"><Integer start="25" min="1" max="1000"/></ScalarVariable>
    <!-- 20 --><ScalarVariable name="static" valueReference="154" causality="parameter" variability="fixed" initial="exact" description="true: every fmi2DoStep solves static equilibrium under the inputs at its end (no inertia); false: dynamics"><Boolean start="true"/></ScalarVariable>
    <!-- 21 --><ScalarVariable name="loadSteps" valueReference="155" causality="parameter" variability="fixed" initial="exact" description="Static mode: equal load increments per fmi2DoStep, each halved on failure, from 1 to 10000"><Integer start="5" min="1" max="10000"/></ScalarVariable>
    <!-- 22 --><ScalarVariable name="timeLimit" valueReference="156" causality="parameter" variability="fixed" initial="exact" description="Wall-clock limit of one fmi2DoStep (at least 0.001 s): a step still unfinished then answers fmi2Discard with the state of its last completed internal step"><Real unit="s" start="10" min="1e-3"/></ScalarVariable>
    <!-- 23 --><ScalarVariable name="followerLoad" valueReference="157" causality="parameter" variability="fixed" initial="exact" description="true: the tip force inputs are given in the tip material frame and turn with it; false: global frame (dead load)"><Boolean start="false"/></ScalarVariable>
    <!-- 24 --><ScalarVariable name="tip.schedule" valueReference="158" causality="parameter" variability="fixed" initial="exact" description="Factor on the scheduled loads or drive of port tip (the &lt;schedule&gt; tables of the scene file; 1 as written, 0 switches them off); they add to the inputs"><Real start="1"/></ScalarVariable>
    <!-- 25 --><ScalarVariable name="tip.force.x" valueReference="200" causality="input" variability="continuous" description="Force at the tip, x component (global, or tip material axis 1 if followerLoad)"><Real unit="N" displayUnit="kN" start="0"/></ScalarVariable>
    <!-- 26 --><ScalarVariable name="tip.force.y" valueReference="201" causality="input" variability="continuous" description="Force at the tip, y component (global, or tip material axis 2 if followerLoad)"><Real unit="N" displayUnit="kN" start="0"/></ScalarVariable>
    <!-- 27 --><ScalarVariable name="tip.force.z" valueReference="202" causality="input" variability="continuous" description="Force at the tip, z component (global, or tip material axis 3 if followerLoad)"><Real unit="N" displayUnit="kN" start="0"/></ScalarVariable>
    <!-- 28 --><ScalarVariable name="root.force.x" valueReference="300" causality="output" variability="continuous" initial="calculated" description="Force the beam exerts on its root support, global x"><Real unit="N" displayUnit="kN"/></ScalarVariable>
    <!-- 29 --><ScalarVariable name="root.force.y" valueReference="301" causality="output" variability="continuous" initial="calculated" description="Force the beam exerts on its root support, global y"><Real unit="N" displayUnit="kN"/></ScalarVariable>
    <!-- 30 --><ScalarVariable name="root.force.z" valueReference="302" causality="output" variability="continuous" initial="calculated" description="Force the beam exerts on its root support, global z"><Real unit="N" displayUnit="kN"/></ScalarVariable>
    <!-- 31 --><ScalarVariable name="root.moment.x" valueReference="303" causality="output" variability="continuous" initial="calculated" description="Moment the beam exerts on its root support, about the root point, global x"><Real unit="N.m"/></ScalarVariable>
    <!-- 32 --><ScalarVariable name="root.moment.y" valueReference="304" causality="output" variability="continuous" initial="calculated" description="Moment the beam exerts on its root support, about the root point, global y"><Real unit="N.m"/></ScalarVariable>
    <!-- 33 --><ScalarVariable name="root.moment.z" valueReference="305" causality="output" variability="continuous" initial="calculated" description="Moment the beam exerts on its root support, about the root point, global z"><Real unit="N.m"/></ScalarVariable>
    <!-- 34 --><ScalarVariable name="tip.position.x" valueReference="310" causality="output" variability="continuous" initial="calculated" description="Tip position, global x"><Real unit="m" displayUnit="mm"/></ScalarVariable>
    <!-- 35 --><ScalarVariable name="tip.position.y" valueReference="311" causality="output" variability="continuous" initial="calculated" description="Tip position, global y"><Real unit="m" displayUnit="mm"/></ScalarVariable>
    <!-- 36 --><ScalarVariable name="tip.position.z" valueReference="312" causality="output" variability="continuous" initial="calculated" description="Tip position, global z"><Real unit="m" displayUnit="mm"/></ScalarVariable>
    <!-- 37 --><ScalarVariable name="tip.orientation.w" valueReference="313" causality="output" variability="continuous" initial="calculated" description="Tip orientation: unit quaternion (material to global), scalar part"><Real/></ScalarVariable>
    <!-- 38 --><ScalarVariable name="tip.orientation.x" valueReference="314" causality="output" variability="continuous" initial="calculated" description="Tip orientation quaternion, x part"><Real/></ScalarVariable>
    <!-- 39 --><ScalarVariable name="tip.orientation.y" valueReference="315" causality="output" variability="continuous" initial="calculated" description="Tip orientation quaternion, y part"><Real/></ScalarVariable>
    <!-- 40 --><ScalarVariable name="tip.orientation.z" valueReference="316" causality="output" variability="continuous" initial="calculated" description="Tip orientation quaternion, z part"><Real/></ScalarVariable>
    <!-- 41 --><ScalarVariable name="energy.strain" valueReference="320" causality="output" variability="continuous" initial="calculated" description="Elastic strain energy of the whole beam"><Real unit="J"/></ScalarVariable>
    <!-- 42 --><ScalarVariable name="solver.iterations" valueReference="330" causality="output" variability="discrete" initial="calculated" description="Newton iterations of the last fmi2DoStep, summed over its internal steps (0 after initialisation)"><Integer/></ScalarVariable>
    <!-- 43 --><ScalarVariable name="solver.steps" valueReference="331" causality="output" variability="discrete" initial="calculated" description="Internal time steps (static: load increments) of the last fmi2DoStep, after subdivision and halving (0 after initialisation)"><Integer/></ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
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
    </Outputs>
    <InitialUnknowns>
      <!-- the consistent initial acceleration M a0 = F(t0) - Fint(t0) depends on the load inputs set in initialization mode; every other output at t0 does not -->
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
