<?xml version="1.0" encoding="UTF-8"?>
<!--
  The FMI 2.0 interface of the quatbeam scene "nrel5mw-blade", generated from scenes/nrel5mw-blade.xml by
  src/fmi/fmi2/model_description.rs. Do not edit: change the scene file and run `cargo xtask interfaces`.
  The FMU computes this same interface from its resources/scene.xml at fmi2Instantiate and refuses a
  guid that differs (the guid is a hash of the interface: every variable with its attributes).
-->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="quatbeam.nrel5mw-blade"
  guid="{48fd6569-f1d5-65d5-07ee-f3d1f1099f58}"
  description="The NREL 5-MW reference wind turbine blade (61.5 m, 49 stations of 6x6 section matrices from BeamDyn's example blade), root driven (velocity and angular velocity inputs), gravity, distributed line-load inputs at six stations, root reactions, span-station resultants and tip kinematics as outputs."
  author="quatbeam developers"
  version="0.1.0"
  copyright="quatbeam developers"
  license="MIT OR Apache-2.0"
  generationTool="quatbeam scene compiler (scenes/nrel5mw-blade.xml)"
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

  <DefaultExperiment startTime="0" stopTime="30" stepSize="0.01"/>

  <ModelVariables>
    <!-- 1 --><ScalarVariable name="time" valueReference="0" causality="independent" variability="continuous" description="Simulation time"><Real unit="s"/></ScalarVariable>
    <!-- 2 --><ScalarVariable name="blade.length" valueReference="100" causality="parameter" variability="fixed" initial="exact" description="Undeformed length of segment blade (must be finite and &gt; 0)"><Real unit="m" displayUnit="mm" start="61.5"/></ScalarVariable>
    <!-- 3 --><ScalarVariable name="origin.x" valueReference="101" causality="parameter" variability="fixed" initial="exact" description="Undeformed position of the first node of the beam, global x"><Real unit="m" start="0"/></ScalarVariable>
    <!-- 4 --><ScalarVariable name="origin.y" valueReference="102" causality="parameter" variability="fixed" initial="exact" description="Undeformed position of the first node of the beam, global y"><Real unit="m" start="0"/></ScalarVariable>
    <!-- 5 --><ScalarVariable name="origin.z" valueReference="103" causality="parameter" variability="fixed" initial="exact" description="Undeformed position of the first node of the beam, global z"><Real unit="m" start="1"/></ScalarVariable>
    <!-- 6 --><ScalarVariable name="frame.w" valueReference="104" causality="parameter" variability="fixed" initial="exact" description="Unit quaternion of the beam material frame (material to global; normalised), w part"><Real start="0.5"/></ScalarVariable>
    <!-- 7 --><ScalarVariable name="frame.x" valueReference="105" causality="parameter" variability="fixed" initial="exact" description="Unit quaternion of the beam material frame (material to global; normalised), x part"><Real start="-0.5"/></ScalarVariable>
    <!-- 8 --><ScalarVariable name="frame.y" valueReference="106" causality="parameter" variability="fixed" initial="exact" description="Unit quaternion of the beam material frame (material to global; normalised), y part"><Real start="-0.5"/></ScalarVariable>
    <!-- 9 --><ScalarVariable name="frame.z" valueReference="107" causality="parameter" variability="fixed" initial="exact" description="Unit quaternion of the beam material frame (material to global; normalised), z part"><Real start="-0.5"/></ScalarVariable>
    <!-- 10 --><ScalarVariable name="gravity.x" valueReference="110" causality="parameter" variability="fixed" initial="exact" description="Gravitational acceleration, global x (loads the beam with rhoA g)"><Real unit="m/s2" start="0"/></ScalarVariable>
    <!-- 11 --><ScalarVariable name="gravity.y" valueReference="111" causality="parameter" variability="fixed" initial="exact" description="Gravitational acceleration, global y"><Real unit="m/s2" start="-9.8"/></ScalarVariable>
    <!-- 12 --><ScalarVariable name="gravity.z" valueReference="112" causality="parameter" variability="fixed" initial="exact" description="Gravitational acceleration, global z"><Real unit="m/s2" start="0"/></ScalarVariable>
    <!-- 13 --><ScalarVariable name="mu1" valueReference="113" causality="parameter" variability="fixed" initial="exact" description="Stiffness-proportional damping coefficient of strain component 1 (extension): damping stress mu1 times row 1 of the stiffness times the strain rate (&gt;= 0)"><Real unit="s" displayUnit="ms" start="1e-3" min="0"/></ScalarVariable>
    <!-- 14 --><ScalarVariable name="mu2" valueReference="114" causality="parameter" variability="fixed" initial="exact" description="Stiffness-proportional damping coefficient of strain component 2 (shear along axis 2): damping stress mu2 times row 2 of the stiffness times the strain rate (&gt;= 0)"><Real unit="s" displayUnit="ms" start="1e-3" min="0"/></ScalarVariable>
    <!-- 15 --><ScalarVariable name="mu3" valueReference="115" causality="parameter" variability="fixed" initial="exact" description="Stiffness-proportional damping coefficient of strain component 3 (shear along axis 3): damping stress mu3 times row 3 of the stiffness times the strain rate (&gt;= 0)"><Real unit="s" displayUnit="ms" start="1e-3" min="0"/></ScalarVariable>
    <!-- 16 --><ScalarVariable name="mu4" valueReference="116" causality="parameter" variability="fixed" initial="exact" description="Stiffness-proportional damping coefficient of strain component 4 (torsion): damping stress mu4 times row 4 of the stiffness times the strain rate (&gt;= 0)"><Real unit="s" displayUnit="ms" start="0.0022" min="0"/></ScalarVariable>
    <!-- 17 --><ScalarVariable name="mu5" valueReference="117" causality="parameter" variability="fixed" initial="exact" description="Stiffness-proportional damping coefficient of strain component 5 (bending about axis 2): damping stress mu5 times row 5 of the stiffness times the strain rate (&gt;= 0)"><Real unit="s" displayUnit="ms" start="0.0014" min="0"/></ScalarVariable>
    <!-- 18 --><ScalarVariable name="mu6" valueReference="118" causality="parameter" variability="fixed" initial="exact" description="Stiffness-proportional damping coefficient of strain component 6 (bending about axis 3): damping stress mu6 times row 6 of the stiffness times the strain rate (&gt;= 0)"><Real unit="s" displayUnit="ms" start="0.0022" min="0"/></ScalarVariable>
    <!-- 19 --><ScalarVariable name="blade.elements" valueReference="150" causality="parameter" variability="fixed" initial="exact" description="Number of finite elements on segment blade, from 1 to 10000 (the whole model is also bounded by its memory, docs/reliability.md)"><Integer start="6" min="1" max="10000"/></ScalarVariable>
    <!-- 20 --><ScalarVariable name="order" valueReference="151" causality="parameter" variability="fixed" initial="exact" description="Lagrange order of every element, from 1 to 6 (order + 1 nodes per element)"><Integer start="4" min="1" max="6"/></ScalarVariable>
    <!-- 21 --><ScalarVariable name="quadraturePoints" valueReference="152" causality="parameter" variability="fixed" initial="exact" description="Gauss-Legendre points per element, from 1 to 10 (order = reduced integration, order + 1 = full)"><Integer start="6" min="1" max="10"/></ScalarVariable>
    <!-- 22 --><ScalarVariable name="scheme" valueReference="153" causality="parameter" variability="fixed" initial="exact" description="Time scheme: 0 = energy-conserving midpoint, 1 = beta-gamma (Newmark-type, uses beta and gamma)"><Integer start="0" min="0" max="1"/></ScalarVariable>
    <!-- 23 --><ScalarVariable name="beta" valueReference="154" causality="parameter" variability="fixed" initial="exact" description="beta of the beta-gamma scheme (used when scheme = 1; in (0, 1])"><Real start="0.5" max="1"/></ScalarVariable>
    <!-- 24 --><ScalarVariable name="gamma" valueReference="155" causality="parameter" variability="fixed" initial="exact" description="gamma of the beta-gamma scheme (used when scheme = 1; in (0, 1])"><Real start="0.5" max="1"/></ScalarVariable>
    <!-- 25 --><ScalarVariable name="maxStep" valueReference="156" causality="parameter" variability="tunable" initial="exact" description="Largest internal time step (at least 1e-9 s; at most 100000 internal steps per fmi2DoStep). Tunable: a new value set in step mode applies from the next fmi2DoStep on"><Real unit="s" displayUnit="ms" start="0.01" min="1e-9"/></ScalarVariable>
    <!-- 26 --><ScalarVariable name="tolerance" valueReference="157" causality="parameter" variability="fixed" initial="exact" description="Newton convergence tolerance on the relative residual, from 1e-14 to 0.1"><Real start="1e-8" min="1e-14" max="0.1"/></ScalarVariable>
    <!-- 27 --><ScalarVariable name="maxIterations" valueReference="158" causality="parameter" variability="fixed" initial="exact" description="Newton iterations per internal step before the step is halved, from 1 to 1000"><Integer start="25" min="1" max="1000"/></ScalarVariable>
    <!-- 28 --><ScalarVariable name="timeLimit" valueReference="159" causality="parameter" variability="fixed" initial="exact" description="Wall-clock limit of one fmi2DoStep (at least 0.001 s): a step still unfinished then answers fmi2Discard with the state of its last completed internal step"><Real unit="s" start="10" min="1e-3"/></ScalarVariable>
    <!-- 29 --><ScalarVariable name="root.velocity.x" valueReference="200" causality="input" variability="continuous" description="Velocity of the driven support root, global x (prescribed: held over a step, or linear with fmi2SetRealInputDerivatives)"><Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 30 --><ScalarVariable name="root.velocity.y" valueReference="201" causality="input" variability="continuous" description="Velocity of the driven support root, global y (prescribed: held over a step, or linear with fmi2SetRealInputDerivatives)"><Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 31 --><ScalarVariable name="root.velocity.z" valueReference="202" causality="input" variability="continuous" description="Velocity of the driven support root, global z (prescribed: held over a step, or linear with fmi2SetRealInputDerivatives)"><Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 32 --><ScalarVariable name="root.angularVelocity.x" valueReference="203" causality="input" variability="continuous" description="Angular velocity of the driven support root, global x (prescribed: held over a step, or linear with fmi2SetRealInputDerivatives)"><Real unit="rad/s" displayUnit="deg/s" start="0"/></ScalarVariable>
    <!-- 33 --><ScalarVariable name="root.angularVelocity.y" valueReference="204" causality="input" variability="continuous" description="Angular velocity of the driven support root, global y (prescribed: held over a step, or linear with fmi2SetRealInputDerivatives)"><Real unit="rad/s" displayUnit="deg/s" start="0"/></ScalarVariable>
    <!-- 34 --><ScalarVariable name="root.angularVelocity.z" valueReference="205" causality="input" variability="continuous" description="Angular velocity of the driven support root, global z (prescribed: held over a step, or linear with fmi2SetRealInputDerivatives)"><Real unit="rad/s" displayUnit="deg/s" start="0"/></ScalarVariable>
    <!-- 35 --><ScalarVariable name="root.position.x" valueReference="300" causality="output" variability="continuous" initial="calculated" description="Root position, global x"><Real unit="m" displayUnit="mm"/></ScalarVariable>
    <!-- 36 --><ScalarVariable name="root.position.y" valueReference="301" causality="output" variability="continuous" initial="calculated" description="Root position, global y"><Real unit="m" displayUnit="mm"/></ScalarVariable>
    <!-- 37 --><ScalarVariable name="root.position.z" valueReference="302" causality="output" variability="continuous" initial="calculated" description="Root position, global z"><Real unit="m" displayUnit="mm"/></ScalarVariable>
    <!-- 38 --><ScalarVariable name="root.orientation.w" valueReference="303" causality="output" variability="continuous" initial="calculated" description="Root orientation: unit quaternion (material to global), scalar part"><Real/></ScalarVariable>
    <!-- 39 --><ScalarVariable name="root.orientation.x" valueReference="304" causality="output" variability="continuous" initial="calculated" description="Root orientation quaternion, x part"><Real/></ScalarVariable>
    <!-- 40 --><ScalarVariable name="root.orientation.y" valueReference="305" causality="output" variability="continuous" initial="calculated" description="Root orientation quaternion, y part"><Real/></ScalarVariable>
    <!-- 41 --><ScalarVariable name="root.orientation.z" valueReference="306" causality="output" variability="continuous" initial="calculated" description="Root orientation quaternion, z part"><Real/></ScalarVariable>
    <!-- 42 --><ScalarVariable name="root.force.x" valueReference="307" causality="output" variability="continuous" initial="calculated" description="Force the beam exerts on its root support, global x"><Real unit="N" displayUnit="kN"/></ScalarVariable>
    <!-- 43 --><ScalarVariable name="root.force.y" valueReference="308" causality="output" variability="continuous" initial="calculated" description="Force the beam exerts on its root support, global y"><Real unit="N" displayUnit="kN"/></ScalarVariable>
    <!-- 44 --><ScalarVariable name="root.force.z" valueReference="309" causality="output" variability="continuous" initial="calculated" description="Force the beam exerts on its root support, global z"><Real unit="N" displayUnit="kN"/></ScalarVariable>
    <!-- 45 --><ScalarVariable name="root.moment.x" valueReference="310" causality="output" variability="continuous" initial="calculated" description="Moment the beam exerts on its root support, about the root point, global x"><Real unit="N.m"/></ScalarVariable>
    <!-- 46 --><ScalarVariable name="root.moment.y" valueReference="311" causality="output" variability="continuous" initial="calculated" description="Moment the beam exerts on its root support, about the root point, global y"><Real unit="N.m"/></ScalarVariable>
    <!-- 47 --><ScalarVariable name="root.moment.z" valueReference="312" causality="output" variability="continuous" initial="calculated" description="Moment the beam exerts on its root support, about the root point, global z"><Real unit="N.m"/></ScalarVariable>
    <!-- 48 --><ScalarVariable name="tip.position.x" valueReference="320" causality="output" variability="continuous" initial="calculated" description="Tip position, global x"><Real unit="m" displayUnit="mm"/></ScalarVariable>
    <!-- 49 --><ScalarVariable name="tip.position.y" valueReference="321" causality="output" variability="continuous" initial="calculated" description="Tip position, global y"><Real unit="m" displayUnit="mm"/></ScalarVariable>
    <!-- 50 --><ScalarVariable name="tip.position.z" valueReference="322" causality="output" variability="continuous" initial="calculated" description="Tip position, global z"><Real unit="m" displayUnit="mm"/></ScalarVariable>
    <!-- 51 --><ScalarVariable name="tip.velocity.x" valueReference="323" causality="output" variability="continuous" initial="calculated" description="Tip velocity, global x"><Real unit="m/s"/></ScalarVariable>
    <!-- 52 --><ScalarVariable name="tip.velocity.y" valueReference="324" causality="output" variability="continuous" initial="calculated" description="Tip velocity, global y"><Real unit="m/s"/></ScalarVariable>
    <!-- 53 --><ScalarVariable name="tip.velocity.z" valueReference="325" causality="output" variability="continuous" initial="calculated" description="Tip velocity, global z"><Real unit="m/s"/></ScalarVariable>
    <!-- 54 --><ScalarVariable name="tip.orientation.w" valueReference="326" causality="output" variability="continuous" initial="calculated" description="Tip orientation: unit quaternion (material to global), scalar part"><Real/></ScalarVariable>
    <!-- 55 --><ScalarVariable name="tip.orientation.x" valueReference="327" causality="output" variability="continuous" initial="calculated" description="Tip orientation quaternion, x part"><Real/></ScalarVariable>
    <!-- 56 --><ScalarVariable name="tip.orientation.y" valueReference="328" causality="output" variability="continuous" initial="calculated" description="Tip orientation quaternion, y part"><Real/></ScalarVariable>
    <!-- 57 --><ScalarVariable name="tip.orientation.z" valueReference="329" causality="output" variability="continuous" initial="calculated" description="Tip orientation quaternion, z part"><Real/></ScalarVariable>
    <!-- 58 --><ScalarVariable name="tip.angularVelocity.x" valueReference="330" causality="output" variability="continuous" initial="calculated" description="Tip angular velocity, global x"><Real unit="rad/s" displayUnit="deg/s"/></ScalarVariable>
    <!-- 59 --><ScalarVariable name="tip.angularVelocity.y" valueReference="331" causality="output" variability="continuous" initial="calculated" description="Tip angular velocity, global y"><Real unit="rad/s" displayUnit="deg/s"/></ScalarVariable>
    <!-- 60 --><ScalarVariable name="tip.angularVelocity.z" valueReference="332" causality="output" variability="continuous" initial="calculated" description="Tip angular velocity, global z"><Real unit="rad/s" displayUnit="deg/s"/></ScalarVariable>
    <!-- 61 --><ScalarVariable name="energy.kinetic" valueReference="340" causality="output" variability="continuous" initial="calculated" description="Kinetic energy of the whole beam"><Real unit="J"/></ScalarVariable>
    <!-- 62 --><ScalarVariable name="energy.strain" valueReference="341" causality="output" variability="continuous" initial="calculated" description="Elastic strain energy of the whole beam"><Real unit="J"/></ScalarVariable>
    <!-- 63 --><ScalarVariable name="solver.iterations" valueReference="350" causality="output" variability="discrete" initial="calculated" description="Newton iterations of the last fmi2DoStep, summed over its internal steps (0 after initialisation)"><Integer/></ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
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
