<?xml version="1.0" encoding="UTF-8"?>
<!--
  The FMI 2.0 interface of the quatbeam scene "right-angle", generated from scenes/right-angle.xml by
  src/fmi/fmi2/model_description.rs. Do not edit: change the scene file and run `cargo xtask interfaces`.
  The FMU computes this same interface from its resources/scene.xml at fmi2Instantiate and refuses a
  guid that differs (the guid is a hash of the interface: every variable with its attributes).
-->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="quatbeam.right-angle"
  guid="{3a1dc0d9-077d-1e0d-89d9-bed6e933b734}"
  description="S1, the right-angle cantilever (Simo and Vu-Quoc 1988): two legs of length 10 meeting rigidly at an elbow, clamped at the root, with a force input at the elbow; positions at the elbow and the free end, energies."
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
    <!-- 1 --><ScalarVariable name="time" valueReference="0" causality="independent" variability="continuous" description="Simulation time"><Real unit="s"/></ScalarVariable>
    <!-- 2 --><ScalarVariable name="leg1.length" valueReference="100" causality="parameter" variability="fixed" initial="exact" description="Undeformed length of segment leg1 (must be finite and &gt; 0)"><Real unit="m" displayUnit="mm" start="10"/></ScalarVariable>
    <!-- 3 --><ScalarVariable name="leg2.length" valueReference="101" causality="parameter" variability="fixed" initial="exact" description="Undeformed length of segment leg2 (must be finite and &gt; 0)"><Real unit="m" displayUnit="mm" start="10"/></ScalarVariable>
    <!-- 4 --><ScalarVariable name="leg2.rotation.x" valueReference="102" causality="parameter" variability="fixed" initial="exact" description="Rotation vector of the segment leg2 material frame from the global axes (axis times angle), global x"><Real unit="rad" start="0"/></ScalarVariable>
    <!-- 5 --><ScalarVariable name="leg2.rotation.y" valueReference="103" causality="parameter" variability="fixed" initial="exact" description="Rotation vector of the segment leg2 material frame from the global axes (axis times angle), global y"><Real unit="rad" start="0"/></ScalarVariable>
    <!-- 6 --><ScalarVariable name="leg2.rotation.z" valueReference="104" causality="parameter" variability="fixed" initial="exact" description="Rotation vector of the segment leg2 material frame from the global axes (axis times angle), global z"><Real unit="rad" start="3.141592653589793"/></ScalarVariable>
    <!-- 7 --><ScalarVariable name="rotation.x" valueReference="105" causality="parameter" variability="fixed" initial="exact" description="Rotation vector of the beam material frame from the global axes (axis times angle), global x"><Real unit="rad" start="0"/></ScalarVariable>
    <!-- 8 --><ScalarVariable name="rotation.y" valueReference="106" causality="parameter" variability="fixed" initial="exact" description="Rotation vector of the beam material frame from the global axes (axis times angle), global y"><Real unit="rad" start="0"/></ScalarVariable>
    <!-- 9 --><ScalarVariable name="rotation.z" valueReference="107" causality="parameter" variability="fixed" initial="exact" description="Rotation vector of the beam material frame from the global axes (axis times angle), global z"><Real unit="rad" start="1.5707963267948966"/></ScalarVariable>
    <!-- 10 --><ScalarVariable name="EA" valueReference="110" causality="parameter" variability="fixed" initial="exact" description="Axial stiffness E A (&gt; 0)"><Real unit="N" displayUnit="kN" start="1e6"/></ScalarVariable>
    <!-- 11 --><ScalarVariable name="GA2" valueReference="111" causality="parameter" variability="fixed" initial="exact" description="Shear stiffness along section axis 2, shear coefficient included (&gt; 0)"><Real unit="N" displayUnit="kN" start="1e6"/></ScalarVariable>
    <!-- 12 --><ScalarVariable name="GA3" valueReference="112" causality="parameter" variability="fixed" initial="exact" description="Shear stiffness along section axis 3, shear coefficient included (&gt; 0)"><Real unit="N" displayUnit="kN" start="1e6"/></ScalarVariable>
    <!-- 13 --><ScalarVariable name="GJ" valueReference="113" causality="parameter" variability="fixed" initial="exact" description="Torsional stiffness G J (&gt; 0)"><Real unit="N.m2" start="1e3"/></ScalarVariable>
    <!-- 14 --><ScalarVariable name="EI2" valueReference="114" causality="parameter" variability="fixed" initial="exact" description="Bending stiffness about section axis 2 (&gt; 0)"><Real unit="N.m2" start="1e3"/></ScalarVariable>
    <!-- 15 --><ScalarVariable name="EI3" valueReference="115" causality="parameter" variability="fixed" initial="exact" description="Bending stiffness about section axis 3 (&gt; 0)"><Real unit="N.m2" start="1e3"/></ScalarVariable>
    <!-- 16 --><ScalarVariable name="rhoA" valueReference="116" causality="parameter" variability="fixed" initial="exact" description="Mass per unit length (&gt; 0 in dynamic mode, &gt;= 0 in static mode)"><Real unit="kg/m" start="1"/></ScalarVariable>
    <!-- 17 --><ScalarVariable name="rhoJ1" valueReference="117" causality="parameter" variability="fixed" initial="exact" description="Torsional mass moment of inertia per unit length (&gt; 0 in dynamic mode, &gt;= 0 in static mode)"><Real unit="kg.m" start="20"/></ScalarVariable>
    <!-- 18 --><ScalarVariable name="rhoJ2" valueReference="118" causality="parameter" variability="fixed" initial="exact" description="Mass moment of inertia per unit length about section axis 2 (&gt; 0 in dynamic mode)"><Real unit="kg.m" start="10"/></ScalarVariable>
    <!-- 19 --><ScalarVariable name="rhoJ3" valueReference="119" causality="parameter" variability="fixed" initial="exact" description="Mass moment of inertia per unit length about section axis 3 (&gt; 0 in dynamic mode)"><Real unit="kg.m" start="10"/></ScalarVariable>
    <!-- 20 --><ScalarVariable name="gravity.x" valueReference="120" causality="parameter" variability="fixed" initial="exact" description="Gravitational acceleration, global x (loads the beam with rhoA g)"><Real unit="m/s2" start="0"/></ScalarVariable>
    <!-- 21 --><ScalarVariable name="gravity.y" valueReference="121" causality="parameter" variability="fixed" initial="exact" description="Gravitational acceleration, global y"><Real unit="m/s2" start="0"/></ScalarVariable>
    <!-- 22 --><ScalarVariable name="gravity.z" valueReference="122" causality="parameter" variability="fixed" initial="exact" description="Gravitational acceleration, global z"><Real unit="m/s2" start="0"/></ScalarVariable>
    <!-- 23 --><ScalarVariable name="damping" valueReference="123" causality="parameter" variability="fixed" initial="exact" description="Stiffness-proportional (Kelvin-Voigt) damping time constant; 0 for none (&gt;= 0)"><Real unit="s" displayUnit="ms" start="0" min="0"/></ScalarVariable>
    <!-- 24 --><ScalarVariable name="leg1.elements" valueReference="150" causality="parameter" variability="fixed" initial="exact" description="Number of finite elements on segment leg1, from 1 to 10000 (the whole model is also bounded by its memory, docs/reliability.md)"><Integer start="5" min="1" max="10000"/></ScalarVariable>
    <!-- 25 --><ScalarVariable name="leg2.elements" valueReference="151" causality="parameter" variability="fixed" initial="exact" description="Number of finite elements on segment leg2, from 1 to 10000 (the whole model is also bounded by its memory, docs/reliability.md)"><Integer start="5" min="1" max="10000"/></ScalarVariable>
    <!-- 26 --><ScalarVariable name="order" valueReference="152" causality="parameter" variability="fixed" initial="exact" description="Lagrange order of every element, from 1 to 6 (order + 1 nodes per element, reduced integration)"><Integer start="2" min="1" max="6"/></ScalarVariable>
    <!-- 27 --><ScalarVariable name="scheme" valueReference="153" causality="parameter" variability="fixed" initial="exact" description="Time scheme: 0 = energy-conserving midpoint, 1 = beta-gamma (Newmark-type, uses beta and gamma)"><Integer start="0" min="0" max="1"/></ScalarVariable>
    <!-- 28 --><ScalarVariable name="beta" valueReference="154" causality="parameter" variability="fixed" initial="exact" description="beta of the beta-gamma scheme (used when scheme = 1; in (0, 1])"><Real start="0.5" max="1"/></ScalarVariable>
    <!-- 29 --><ScalarVariable name="gamma" valueReference="155" causality="parameter" variability="fixed" initial="exact" description="gamma of the beta-gamma scheme (used when scheme = 1; in (0, 1])"><Real start="0.5" max="1"/></ScalarVariable>
    <!-- 30 --><ScalarVariable name="maxStep" valueReference="156" causality="parameter" variability="tunable" initial="exact" description="Largest internal time step (at least 1e-9 s; at most 100000 internal steps per fmi2DoStep). Tunable: a new value set in step mode applies from the next fmi2DoStep on"><Real unit="s" displayUnit="ms" start="0.1" min="1e-9"/></ScalarVariable>
    <!-- 31 --><ScalarVariable name="tolerance" valueReference="157" causality="parameter" variability="fixed" initial="exact" description="Newton convergence tolerance on the relative residual, from 1e-14 to 0.1"><Real start="1e-8" min="1e-14" max="0.1"/></ScalarVariable>
    <!-- 32 --><ScalarVariable name="maxIterations" valueReference="158" causality="parameter" variability="fixed" initial="exact" description="Newton iterations per internal step before the step is halved, from 1 to 1000"><Integer start="25" min="1" max="1000"/></ScalarVariable>
    <!-- 33 --><ScalarVariable name="timeLimit" valueReference="159" causality="parameter" variability="fixed" initial="exact" description="Wall-clock limit of one fmi2DoStep (at least 0.001 s): a step still unfinished then answers fmi2Discard with the state of its last completed internal step"><Real unit="s" start="10" min="1e-3"/></ScalarVariable>
    <!-- 34 --><ScalarVariable name="followerLoad" valueReference="160" causality="parameter" variability="fixed" initial="exact" description="true: the elbow force inputs are given in the elbow material frame and turn with it; false: global frame (dead load)"><Boolean start="false"/></ScalarVariable>
    <!-- 35 --><ScalarVariable name="elbow.schedule" valueReference="161" causality="parameter" variability="fixed" initial="exact" description="Factor on the scheduled loads or drive of port elbow (the &lt;schedule&gt; tables of the scene file; 1 as written, 0 switches them off); they add to the inputs"><Real start="1"/></ScalarVariable>
    <!-- 36 --><ScalarVariable name="accuracy" valueReference="170" causality="parameter" variability="fixed" initial="exact" description="Requested error (the tip position over the beam's length, over 30 s, at the nominal parameters and inputs; docs/tuning.md): the cheapest discretisation of the scene's accuracy table whose level is at most it replaces elements, order, maxStep and stepTolerance; 0 = use them as given. Levels: 0.01, 1e-3"><Real start="0" min="0" max="1"/></ScalarVariable>
    <!-- 37 --><ScalarVariable name="elbow.force.x" valueReference="200" causality="input" variability="continuous" description="Force at the elbow, x component (global, or elbow material axis 1 if followerLoad)"><Real unit="N" displayUnit="kN" start="0"/></ScalarVariable>
    <!-- 38 --><ScalarVariable name="elbow.force.y" valueReference="201" causality="input" variability="continuous" description="Force at the elbow, y component (global, or elbow material axis 2 if followerLoad)"><Real unit="N" displayUnit="kN" start="0"/></ScalarVariable>
    <!-- 39 --><ScalarVariable name="elbow.force.z" valueReference="202" causality="input" variability="continuous" description="Force at the elbow, z component (global, or elbow material axis 3 if followerLoad)"><Real unit="N" displayUnit="kN" start="0"/></ScalarVariable>
    <!-- 40 --><ScalarVariable name="root.force.x" valueReference="300" causality="output" variability="continuous" initial="calculated" description="Force the beam exerts on its root support, global x"><Real unit="N" displayUnit="kN"/></ScalarVariable>
    <!-- 41 --><ScalarVariable name="root.force.y" valueReference="301" causality="output" variability="continuous" initial="calculated" description="Force the beam exerts on its root support, global y"><Real unit="N" displayUnit="kN"/></ScalarVariable>
    <!-- 42 --><ScalarVariable name="root.force.z" valueReference="302" causality="output" variability="continuous" initial="calculated" description="Force the beam exerts on its root support, global z"><Real unit="N" displayUnit="kN"/></ScalarVariable>
    <!-- 43 --><ScalarVariable name="root.moment.x" valueReference="303" causality="output" variability="continuous" initial="calculated" description="Moment the beam exerts on its root support, about the root point, global x"><Real unit="N.m"/></ScalarVariable>
    <!-- 44 --><ScalarVariable name="root.moment.y" valueReference="304" causality="output" variability="continuous" initial="calculated" description="Moment the beam exerts on its root support, about the root point, global y"><Real unit="N.m"/></ScalarVariable>
    <!-- 45 --><ScalarVariable name="root.moment.z" valueReference="305" causality="output" variability="continuous" initial="calculated" description="Moment the beam exerts on its root support, about the root point, global z"><Real unit="N.m"/></ScalarVariable>
    <!-- 46 --><ScalarVariable name="elbow.position.x" valueReference="310" causality="output" variability="continuous" initial="calculated" description="Elbow position, global x"><Real unit="m" displayUnit="mm"/></ScalarVariable>
    <!-- 47 --><ScalarVariable name="elbow.position.y" valueReference="311" causality="output" variability="continuous" initial="calculated" description="Elbow position, global y"><Real unit="m" displayUnit="mm"/></ScalarVariable>
    <!-- 48 --><ScalarVariable name="elbow.position.z" valueReference="312" causality="output" variability="continuous" initial="calculated" description="Elbow position, global z"><Real unit="m" displayUnit="mm"/></ScalarVariable>
    <!-- 49 --><ScalarVariable name="elbow.velocity.x" valueReference="313" causality="output" variability="continuous" initial="calculated" description="Elbow velocity, global x"><Real unit="m/s"/></ScalarVariable>
    <!-- 50 --><ScalarVariable name="elbow.velocity.y" valueReference="314" causality="output" variability="continuous" initial="calculated" description="Elbow velocity, global y"><Real unit="m/s"/></ScalarVariable>
    <!-- 51 --><ScalarVariable name="elbow.velocity.z" valueReference="315" causality="output" variability="continuous" initial="calculated" description="Elbow velocity, global z"><Real unit="m/s"/></ScalarVariable>
    <!-- 52 --><ScalarVariable name="tip.position.x" valueReference="320" causality="output" variability="continuous" initial="calculated" description="Tip position, global x"><Real unit="m" displayUnit="mm"/></ScalarVariable>
    <!-- 53 --><ScalarVariable name="tip.position.y" valueReference="321" causality="output" variability="continuous" initial="calculated" description="Tip position, global y"><Real unit="m" displayUnit="mm"/></ScalarVariable>
    <!-- 54 --><ScalarVariable name="tip.position.z" valueReference="322" causality="output" variability="continuous" initial="calculated" description="Tip position, global z"><Real unit="m" displayUnit="mm"/></ScalarVariable>
    <!-- 55 --><ScalarVariable name="tip.velocity.x" valueReference="323" causality="output" variability="continuous" initial="calculated" description="Tip velocity, global x"><Real unit="m/s"/></ScalarVariable>
    <!-- 56 --><ScalarVariable name="tip.velocity.y" valueReference="324" causality="output" variability="continuous" initial="calculated" description="Tip velocity, global y"><Real unit="m/s"/></ScalarVariable>
    <!-- 57 --><ScalarVariable name="tip.velocity.z" valueReference="325" causality="output" variability="continuous" initial="calculated" description="Tip velocity, global z"><Real unit="m/s"/></ScalarVariable>
    <!-- 58 --><ScalarVariable name="energy.kinetic" valueReference="330" causality="output" variability="continuous" initial="calculated" description="Kinetic energy of the whole beam"><Real unit="J"/></ScalarVariable>
    <!-- 59 --><ScalarVariable name="energy.strain" valueReference="331" causality="output" variability="continuous" initial="calculated" description="Elastic strain energy of the whole beam"><Real unit="J"/></ScalarVariable>
    <!-- 60 --><ScalarVariable name="energy.total" valueReference="332" causality="output" variability="continuous" initial="calculated" description="Kinetic plus strain energy of the whole beam (work of the loads not included)"><Real unit="J"/></ScalarVariable>
    <!-- 61 --><ScalarVariable name="solver.iterations" valueReference="340" causality="output" variability="discrete" initial="calculated" description="Newton iterations of the last fmi2DoStep, summed over its internal steps (0 after initialisation)"><Integer/></ScalarVariable>
    <!-- 62 --><ScalarVariable name="solver.steps" valueReference="341" causality="output" variability="discrete" initial="calculated" description="Internal time steps (static: load increments) of the last fmi2DoStep, after subdivision and halving (0 after initialisation)"><Integer/></ScalarVariable>
    <!-- 63 --><ScalarVariable name="solver.quaternionNormError" valueReference="342" causality="output" variability="continuous" initial="calculated" description="Largest | |q| - 1 | over every stored quaternion, nodes and integration points (a diagnostic: round-off level)"><Real/></ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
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
    </Outputs>
    <InitialUnknowns>
      <!-- the consistent initial acceleration M a0 = F(t0) - Fint(t0) depends on the load inputs set in initialization mode; every other output at t0 does not -->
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
