<?xml version="1.0" encoding="UTF-8"?>
<!--
  The FMI 2.0 interface of the quatbeam scene "cantilever", generated from scenes/cantilever.xml by
  src/fmi/fmi2/model_description.rs. Do not edit: change the scene file and run `cargo xtask interfaces`.
  The FMU computes this same interface from its resources/scene.xml at fmi2Instantiate and refuses a
  guid that differs (the guid is a hash of the interface: every variable with its attributes).
-->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="quatbeam.cantilever"
  guid="{65378160-7b9b-ae19-7817-cd5db44de5b6}"
  description="Geometrically exact 3D beam (velocity-based quaternion formulation): a straight cantilever clamped at its root and loaded at its free tip. Default parameters: the S3 steel rod, d = 10 mm, L = 1 m."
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

  <DefaultExperiment startTime="0" stopTime="1" stepSize="1e-3"/>

  <ModelVariables>
    <!-- 1 --><ScalarVariable name="time" valueReference="0" causality="independent" variability="continuous" description="Simulation time"><Real unit="s"/></ScalarVariable>
    <!-- 2 --><ScalarVariable name="length" valueReference="100" causality="parameter" variability="fixed" initial="exact" description="Undeformed length of the beam (must be finite and &gt; 0)"><Real unit="m" displayUnit="mm" start="1"/></ScalarVariable>
    <!-- 3 --><ScalarVariable name="axis.x" valueReference="101" causality="parameter" variability="fixed" initial="exact" description="Undeformed beam direction, global x component (normalised; the section axes follow by the smallest rotation from global x)"><Real start="1"/></ScalarVariable>
    <!-- 4 --><ScalarVariable name="axis.y" valueReference="102" causality="parameter" variability="fixed" initial="exact" description="Undeformed beam direction, global y component"><Real start="0"/></ScalarVariable>
    <!-- 5 --><ScalarVariable name="axis.z" valueReference="103" causality="parameter" variability="fixed" initial="exact" description="Undeformed beam direction, global z component"><Real start="0"/></ScalarVariable>
    <!-- 6 --><ScalarVariable name="EA" valueReference="110" causality="parameter" variability="fixed" initial="exact" description="Axial stiffness E A (&gt; 0)"><Real unit="N" displayUnit="kN" start="16493360"/></ScalarVariable>
    <!-- 7 --><ScalarVariable name="GA2" valueReference="111" causality="parameter" variability="fixed" initial="exact" description="Shear stiffness along section axis 2, shear coefficient included (&gt; 0)"><Real unit="N" displayUnit="kN" start="5620400"/></ScalarVariable>
    <!-- 8 --><ScalarVariable name="GA3" valueReference="112" causality="parameter" variability="fixed" initial="exact" description="Shear stiffness along section axis 3, shear coefficient included (&gt; 0)"><Real unit="N" displayUnit="kN" start="5620400"/></ScalarVariable>
    <!-- 9 --><ScalarVariable name="GJ" valueReference="113" causality="parameter" variability="fixed" initial="exact" description="Torsional stiffness G J (&gt; 0)"><Real unit="N.m2" start="79.2943"/></ScalarVariable>
    <!-- 10 --><ScalarVariable name="EI2" valueReference="114" causality="parameter" variability="fixed" initial="exact" description="Bending stiffness about section axis 2 (&gt; 0)"><Real unit="N.m2" start="103.0835"/></ScalarVariable>
    <!-- 11 --><ScalarVariable name="EI3" valueReference="115" causality="parameter" variability="fixed" initial="exact" description="Bending stiffness about section axis 3 (&gt; 0)"><Real unit="N.m2" start="103.0835"/></ScalarVariable>
    <!-- 12 --><ScalarVariable name="rhoA" valueReference="116" causality="parameter" variability="fixed" initial="exact" description="Mass per unit length (&gt; 0 in dynamic mode, &gt;= 0 in static mode)"><Real unit="kg/m" start="0.616538"/></ScalarVariable>
    <!-- 13 --><ScalarVariable name="rhoJ1" valueReference="117" causality="parameter" variability="fixed" initial="exact" description="Torsional mass moment of inertia per unit length (&gt; 0 in dynamic mode, &gt;= 0 in static mode)"><Real unit="kg.m" start="7.70672e-6"/></ScalarVariable>
    <!-- 14 --><ScalarVariable name="rhoJ2" valueReference="118" causality="parameter" variability="fixed" initial="exact" description="Mass moment of inertia per unit length about section axis 2 (&gt; 0 in dynamic mode)"><Real unit="kg.m" start="3.85336e-6"/></ScalarVariable>
    <!-- 15 --><ScalarVariable name="rhoJ3" valueReference="119" causality="parameter" variability="fixed" initial="exact" description="Mass moment of inertia per unit length about section axis 3 (&gt; 0 in dynamic mode)"><Real unit="kg.m" start="3.85336e-6"/></ScalarVariable>
    <!-- 16 --><ScalarVariable name="gravity.x" valueReference="120" causality="parameter" variability="fixed" initial="exact" description="Gravitational acceleration, global x (loads the beam with rhoA g)"><Real unit="m/s2" start="0"/></ScalarVariable>
    <!-- 17 --><ScalarVariable name="gravity.y" valueReference="121" causality="parameter" variability="fixed" initial="exact" description="Gravitational acceleration, global y"><Real unit="m/s2" start="0"/></ScalarVariable>
    <!-- 18 --><ScalarVariable name="gravity.z" valueReference="122" causality="parameter" variability="fixed" initial="exact" description="Gravitational acceleration, global z"><Real unit="m/s2" start="0"/></ScalarVariable>
    <!-- 19 --><ScalarVariable name="damping" valueReference="123" causality="parameter" variability="fixed" initial="exact" description="Stiffness-proportional (Kelvin-Voigt) damping time constant; 0 for none (&gt;= 0)"><Real unit="s" displayUnit="ms" start="0" min="0"/></ScalarVariable>
    <!-- 20 --><ScalarVariable name="elements" valueReference="150" causality="parameter" variability="fixed" initial="exact" description="Number of finite elements, from 1 to 10000 (the whole model is also bounded by its memory, docs/reliability.md)"><Integer start="4" min="1" max="10000"/></ScalarVariable>
    <!-- 21 --><ScalarVariable name="order" valueReference="151" causality="parameter" variability="fixed" initial="exact" description="Lagrange order of every element, from 1 to 6 (order + 1 nodes per element, reduced integration)"><Integer start="2" min="1" max="6"/></ScalarVariable>
    <!-- 22 --><ScalarVariable name="scheme" valueReference="152" causality="parameter" variability="fixed" initial="exact" description="Time scheme: 0 = energy-conserving midpoint, 1 = beta-gamma (Newmark-type, uses beta and gamma)"><Integer start="0" min="0" max="1"/></ScalarVariable>
    <!-- 23 --><ScalarVariable name="beta" valueReference="153" causality="parameter" variability="fixed" initial="exact" description="beta of the beta-gamma scheme (used when scheme = 1; in (0, 1])"><Real start="0.5" max="1"/></ScalarVariable>
    <!-- 24 --><ScalarVariable name="gamma" valueReference="154" causality="parameter" variability="fixed" initial="exact" description="gamma of the beta-gamma scheme (used when scheme = 1; in (0, 1])"><Real start="0.5" max="1"/></ScalarVariable>
    <!-- 25 --><ScalarVariable name="maxStep" valueReference="155" causality="parameter" variability="tunable" initial="exact" description="Largest internal time step (at least 1e-9 s; at most 100000 internal steps per fmi2DoStep). Tunable: a new value set in step mode applies from the next fmi2DoStep on"><Real unit="s" displayUnit="ms" start="1e-3" min="1e-9"/></ScalarVariable>
    <!-- 26 --><ScalarVariable name="tolerance" valueReference="156" causality="parameter" variability="fixed" initial="exact" description="Newton convergence tolerance on the relative residual, from 1e-14 to 0.1"><Real start="1e-8" min="1e-14" max="0.1"/></ScalarVariable>
    <!-- 27 --><ScalarVariable name="maxIterations" valueReference="157" causality="parameter" variability="fixed" initial="exact" description="Newton iterations per internal step before the step is halved, from 1 to 1000"><Integer start="25" min="1" max="1000"/></ScalarVariable>
    <!-- 28 --><ScalarVariable name="static" valueReference="158" causality="parameter" variability="fixed" initial="exact" description="true: every fmi2DoStep solves static equilibrium under the inputs at its end (no inertia); false: dynamics"><Boolean start="false"/></ScalarVariable>
    <!-- 29 --><ScalarVariable name="timeLimit" valueReference="159" causality="parameter" variability="fixed" initial="exact" description="Wall-clock limit of one fmi2DoStep (at least 0.001 s): a step still unfinished then answers fmi2Discard with the state of its last completed internal step"><Real unit="s" start="10" min="1e-3"/></ScalarVariable>
    <!-- 30 --><ScalarVariable name="followerLoad" valueReference="160" causality="parameter" variability="fixed" initial="exact" description="true: the tip force and moment inputs are given in the tip material frame and turn with it; false: global frame (dead load)"><Boolean start="false"/></ScalarVariable>
    <!-- 31 --><ScalarVariable name="accuracy" valueReference="170" causality="parameter" variability="fixed" initial="exact" description="Requested error (the tip position over the beam's length, over 1 s, at the nominal parameters and inputs; docs/tuning.md): the cheapest discretisation of the scene's accuracy table whose level is at most it replaces elements, order, maxStep and stepTolerance; 0 = use them as given. Levels: 0.01, 1e-3"><Real start="0" min="0" max="1"/></ScalarVariable>
    <!-- 32 --><ScalarVariable name="tip.force.x" valueReference="200" causality="input" variability="continuous" description="Force at the tip, x component (global, or tip material axis 1 if followerLoad)"><Real unit="N" displayUnit="kN" start="0"/></ScalarVariable>
    <!-- 33 --><ScalarVariable name="tip.force.y" valueReference="201" causality="input" variability="continuous" description="Force at the tip, y component (global, or tip material axis 2 if followerLoad)"><Real unit="N" displayUnit="kN" start="0"/></ScalarVariable>
    <!-- 34 --><ScalarVariable name="tip.force.z" valueReference="202" causality="input" variability="continuous" description="Force at the tip, z component (global, or tip material axis 3 if followerLoad)"><Real unit="N" displayUnit="kN" start="0"/></ScalarVariable>
    <!-- 35 --><ScalarVariable name="tip.moment.x" valueReference="203" causality="input" variability="continuous" description="Moment at the tip, x component (global, or tip material axis 1 if followerLoad)"><Real unit="N.m" start="0"/></ScalarVariable>
    <!-- 36 --><ScalarVariable name="tip.moment.y" valueReference="204" causality="input" variability="continuous" description="Moment at the tip, y component (global, or tip material axis 2 if followerLoad)"><Real unit="N.m" start="0"/></ScalarVariable>
    <!-- 37 --><ScalarVariable name="tip.moment.z" valueReference="205" causality="input" variability="continuous" description="Moment at the tip, z component (global, or tip material axis 3 if followerLoad)"><Real unit="N.m" start="0"/></ScalarVariable>
    <!-- 38 --><ScalarVariable name="tip.position.x" valueReference="300" causality="output" variability="continuous" initial="calculated" description="Tip position, global x"><Real unit="m" displayUnit="mm"/></ScalarVariable>
    <!-- 39 --><ScalarVariable name="tip.position.y" valueReference="301" causality="output" variability="continuous" initial="calculated" description="Tip position, global y"><Real unit="m" displayUnit="mm"/></ScalarVariable>
    <!-- 40 --><ScalarVariable name="tip.position.z" valueReference="302" causality="output" variability="continuous" initial="calculated" description="Tip position, global z"><Real unit="m" displayUnit="mm"/></ScalarVariable>
    <!-- 41 --><ScalarVariable name="tip.velocity.x" valueReference="303" causality="output" variability="continuous" initial="calculated" description="Tip velocity, global x"><Real unit="m/s"/></ScalarVariable>
    <!-- 42 --><ScalarVariable name="tip.velocity.y" valueReference="304" causality="output" variability="continuous" initial="calculated" description="Tip velocity, global y"><Real unit="m/s"/></ScalarVariable>
    <!-- 43 --><ScalarVariable name="tip.velocity.z" valueReference="305" causality="output" variability="continuous" initial="calculated" description="Tip velocity, global z"><Real unit="m/s"/></ScalarVariable>
    <!-- 44 --><ScalarVariable name="tip.acceleration.x" valueReference="306" causality="output" variability="continuous" initial="calculated" description="Tip acceleration, global x"><Real unit="m/s2"/></ScalarVariable>
    <!-- 45 --><ScalarVariable name="tip.acceleration.y" valueReference="307" causality="output" variability="continuous" initial="calculated" description="Tip acceleration, global y"><Real unit="m/s2"/></ScalarVariable>
    <!-- 46 --><ScalarVariable name="tip.acceleration.z" valueReference="308" causality="output" variability="continuous" initial="calculated" description="Tip acceleration, global z"><Real unit="m/s2"/></ScalarVariable>
    <!-- 47 --><ScalarVariable name="tip.orientation.w" valueReference="309" causality="output" variability="continuous" initial="calculated" description="Tip orientation: unit quaternion (material to global), scalar part"><Real/></ScalarVariable>
    <!-- 48 --><ScalarVariable name="tip.orientation.x" valueReference="310" causality="output" variability="continuous" initial="calculated" description="Tip orientation quaternion, x part"><Real/></ScalarVariable>
    <!-- 49 --><ScalarVariable name="tip.orientation.y" valueReference="311" causality="output" variability="continuous" initial="calculated" description="Tip orientation quaternion, y part"><Real/></ScalarVariable>
    <!-- 50 --><ScalarVariable name="tip.orientation.z" valueReference="312" causality="output" variability="continuous" initial="calculated" description="Tip orientation quaternion, z part"><Real/></ScalarVariable>
    <!-- 51 --><ScalarVariable name="tip.angularVelocity.x" valueReference="313" causality="output" variability="continuous" initial="calculated" description="Tip angular velocity, global x"><Real unit="rad/s" displayUnit="deg/s"/></ScalarVariable>
    <!-- 52 --><ScalarVariable name="tip.angularVelocity.y" valueReference="314" causality="output" variability="continuous" initial="calculated" description="Tip angular velocity, global y"><Real unit="rad/s" displayUnit="deg/s"/></ScalarVariable>
    <!-- 53 --><ScalarVariable name="tip.angularVelocity.z" valueReference="315" causality="output" variability="continuous" initial="calculated" description="Tip angular velocity, global z"><Real unit="rad/s" displayUnit="deg/s"/></ScalarVariable>
    <!-- 54 --><ScalarVariable name="root.force.x" valueReference="320" causality="output" variability="continuous" initial="calculated" description="Force the beam exerts on its root support, global x"><Real unit="N" displayUnit="kN"/></ScalarVariable>
    <!-- 55 --><ScalarVariable name="root.force.y" valueReference="321" causality="output" variability="continuous" initial="calculated" description="Force the beam exerts on its root support, global y"><Real unit="N" displayUnit="kN"/></ScalarVariable>
    <!-- 56 --><ScalarVariable name="root.force.z" valueReference="322" causality="output" variability="continuous" initial="calculated" description="Force the beam exerts on its root support, global z"><Real unit="N" displayUnit="kN"/></ScalarVariable>
    <!-- 57 --><ScalarVariable name="root.moment.x" valueReference="323" causality="output" variability="continuous" initial="calculated" description="Moment the beam exerts on its root support, about the root point, global x"><Real unit="N.m"/></ScalarVariable>
    <!-- 58 --><ScalarVariable name="root.moment.y" valueReference="324" causality="output" variability="continuous" initial="calculated" description="Moment the beam exerts on its root support, about the root point, global y"><Real unit="N.m"/></ScalarVariable>
    <!-- 59 --><ScalarVariable name="root.moment.z" valueReference="325" causality="output" variability="continuous" initial="calculated" description="Moment the beam exerts on its root support, about the root point, global z"><Real unit="N.m"/></ScalarVariable>
    <!-- 60 --><ScalarVariable name="energy.kinetic" valueReference="330" causality="output" variability="continuous" initial="calculated" description="Kinetic energy of the whole beam"><Real unit="J"/></ScalarVariable>
    <!-- 61 --><ScalarVariable name="energy.strain" valueReference="331" causality="output" variability="continuous" initial="calculated" description="Elastic strain energy of the whole beam"><Real unit="J"/></ScalarVariable>
    <!-- 62 --><ScalarVariable name="solver.iterations" valueReference="340" causality="output" variability="discrete" initial="calculated" description="Newton iterations of the last fmi2DoStep, summed over its internal steps (0 after initialisation)"><Integer/></ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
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
    </Outputs>
    <InitialUnknowns>
      <!-- the consistent initial acceleration M a0 = F(t0) - Fint(t0) depends on the load inputs set in initialization mode; every other output at t0 does not -->
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies="32 33 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="45" dependencies="32 33 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="46" dependencies="32 33 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
