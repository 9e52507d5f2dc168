<?xml version="1.0" encoding="UTF-8"?>
<!--
  The FMI 2.0 interface of the quatbeam scene "tumbling", generated from scenes/tumbling.xml by
  src/fmi/fmi2/model_description.rs. Do not edit: change the scene file and run `cargo xtask interfaces`.
  The FMU computes this same interface from its resources/scene.xml at fmi2Instantiate and refuses a
  guid that differs (the guid is a hash of the interface: every variable with its attributes).
-->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="quatbeam.tumbling"
  guid="{7c684b0e-9959-98f4-df81-0bf8f66122e0}"
  description="A free steel rod (the S3 section, L = 1 m) tumbling at 50 rad/s about z with a spin about its axis, no load: energies and momenta of the whole beam, end positions."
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
    <!-- 1 --><ScalarVariable name="time" valueReference="0" causality="independent" variability="continuous" description="Simulation time"><Real unit="s"/></ScalarVariable>
    <!-- 2 --><ScalarVariable name="length" valueReference="100" causality="parameter" variability="fixed" initial="exact" description="Undeformed length of the beam (must be finite and &gt; 0)"><Real unit="m" displayUnit="mm" start="1"/></ScalarVariable>
    <!-- 3 --><ScalarVariable name="origin.x" valueReference="101" causality="parameter" variability="fixed" initial="exact" description="Undeformed position of the first node of the beam, global x"><Real unit="m" start="-0.5"/></ScalarVariable>
    <!-- 4 --><ScalarVariable name="origin.y" valueReference="102" causality="parameter" variability="fixed" initial="exact" description="Undeformed position of the first node of the beam, global y"><Real unit="m" start="0"/></ScalarVariable>
    <!-- 5 --><ScalarVariable name="origin.z" valueReference="103" causality="parameter" variability="fixed" initial="exact" description="Undeformed position of the first node of the beam, global z"><Real unit="m" start="0"/></ScalarVariable>
    <!-- 6 --><ScalarVariable name="axis.x" valueReference="104" causality="parameter" variability="fixed" initial="exact" description="Undeformed beam direction, global x component (normalised; the section axes follow by the smallest rotation from global x)"><Real start="1"/></ScalarVariable>
    <!-- 7 --><ScalarVariable name="axis.y" valueReference="105" causality="parameter" variability="fixed" initial="exact" description="Undeformed beam direction, global y component"><Real start="0"/></ScalarVariable>
    <!-- 8 --><ScalarVariable name="axis.z" valueReference="106" causality="parameter" variability="fixed" initial="exact" description="Undeformed beam direction, global z component"><Real start="0"/></ScalarVariable>
    <!-- 9 --><ScalarVariable name="EA" valueReference="110" causality="parameter" variability="fixed" initial="exact" description="Axial stiffness E A (&gt; 0)"><Real unit="N" displayUnit="kN" start="16493360"/></ScalarVariable>
    <!-- 10 --><ScalarVariable name="GA2" valueReference="111" causality="parameter" variability="fixed" initial="exact" description="Shear stiffness along section axis 2, shear coefficient included (&gt; 0)"><Real unit="N" displayUnit="kN" start="5620400"/></ScalarVariable>
    <!-- 11 --><ScalarVariable name="GA3" valueReference="112" causality="parameter" variability="fixed" initial="exact" description="Shear stiffness along section axis 3, shear coefficient included (&gt; 0)"><Real unit="N" displayUnit="kN" start="5620400"/></ScalarVariable>
    <!-- 12 --><ScalarVariable name="GJ" valueReference="113" causality="parameter" variability="fixed" initial="exact" description="Torsional stiffness G J (&gt; 0)"><Real unit="N.m2" start="79.2943"/></ScalarVariable>
    <!-- 13 --><ScalarVariable name="EI2" valueReference="114" causality="parameter" variability="fixed" initial="exact" description="Bending stiffness about section axis 2 (&gt; 0)"><Real unit="N.m2" start="103.0835"/></ScalarVariable>
    <!-- 14 --><ScalarVariable name="EI3" valueReference="115" causality="parameter" variability="fixed" initial="exact" description="Bending stiffness about section axis 3 (&gt; 0)"><Real unit="N.m2" start="103.0835"/></ScalarVariable>
    <!-- 15 --><ScalarVariable name="rhoA" valueReference="116" causality="parameter" variability="fixed" initial="exact" description="Mass per unit length (&gt; 0 in dynamic mode, &gt;= 0 in static mode)"><Real unit="kg/m" start="0.616538"/></ScalarVariable>
    <!-- 16 --><ScalarVariable name="rhoJ1" valueReference="117" causality="parameter" variability="fixed" initial="exact" description="Torsional mass moment of inertia per unit length (&gt; 0 in dynamic mode, &gt;= 0 in static mode)"><Real unit="kg.m" start="7.70672e-6"/></ScalarVariable>
    <!-- 17 --><ScalarVariable name="rhoJ2" valueReference="118" causality="parameter" variability="fixed" initial="exact" description="Mass moment of inertia per unit length about section axis 2 (&gt; 0 in dynamic mode)"><Real unit="kg.m" start="3.85336e-6"/></ScalarVariable>
    <!-- 18 --><ScalarVariable name="rhoJ3" valueReference="119" causality="parameter" variability="fixed" initial="exact" description="Mass moment of inertia per unit length about section axis 3 (&gt; 0 in dynamic mode)"><Real unit="kg.m" start="3.85336e-6"/></ScalarVariable>
    <!-- 19 --><ScalarVariable name="initial.velocity.x" valueReference="120" causality="parameter" variability="fixed" initial="exact" description="Initial rigid-body velocity v0 at the point about, global x (v = v0 + w0 x (r - about) at every free or driven node)"><Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 20 --><ScalarVariable name="initial.velocity.y" valueReference="121" causality="parameter" variability="fixed" initial="exact" description="Initial rigid-body velocity v0 at the point about, global y (v = v0 + w0 x (r - about) at every free or driven node)"><Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 21 --><ScalarVariable name="initial.velocity.z" valueReference="122" causality="parameter" variability="fixed" initial="exact" description="Initial rigid-body velocity v0 at the point about, global z (v = v0 + w0 x (r - about) at every free or driven node)"><Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 22 --><ScalarVariable name="initial.angularVelocity.x" valueReference="123" causality="parameter" variability="fixed" initial="exact" description="Initial rigid-body angular velocity w0, global x (v = v0 + w0 x (r - about) at every free or driven node)"><Real unit="rad/s" displayUnit="deg/s" start="5"/></ScalarVariable>
    <!-- 23 --><ScalarVariable name="initial.angularVelocity.y" valueReference="124" causality="parameter" variability="fixed" initial="exact" description="Initial rigid-body angular velocity w0, global y (v = v0 + w0 x (r - about) at every free or driven node)"><Real unit="rad/s" displayUnit="deg/s" start="0"/></ScalarVariable>
    <!-- 24 --><ScalarVariable name="initial.angularVelocity.z" valueReference="125" causality="parameter" variability="fixed" initial="exact" description="Initial rigid-body angular velocity w0, global z (v = v0 + w0 x (r - about) at every free or driven node)"><Real unit="rad/s" displayUnit="deg/s" start="50"/></ScalarVariable>
    <!-- 25 --><ScalarVariable name="initial.about.x" valueReference="126" causality="parameter" variability="fixed" initial="exact" description="Point about which the initial rigid-body motion is given, global x"><Real unit="m" start="0"/></ScalarVariable>
    <!-- 26 --><ScalarVariable name="initial.about.y" valueReference="127" causality="parameter" variability="fixed" initial="exact" description="Point about which the initial rigid-body motion is given, global y"><Real unit="m" start="0"/></ScalarVariable>
    <!-- 27 --><ScalarVariable name="initial.about.z" valueReference="128" causality="parameter" variability="fixed" initial="exact" description="Point about which the initial rigid-body motion is given, global z"><Real unit="m" start="0"/></ScalarVariable>
    <!-- 28 --><ScalarVariable name="elements" valueReference="150" causality="parameter" variability="fixed" initial="exact" description="Number of finite elements, from 1 to 10000 (the whole model is also bounded by its memory, docs/reliability.md)"><Integer start="4" min="1" max="10000"/></ScalarVariable>
    <!-- 29 --><ScalarVariable name="order" valueReference="151" causality="parameter" variability="fixed" initial="exact" description="Lagrange order of every element, from 1 to 6 (order + 1 nodes per element)"><Integer start="2" min="1" max="6"/></ScalarVariable>
    <!-- 30 --><ScalarVariable name="quadraturePoints" valueReference="152" causality="parameter" variability="fixed" initial="exact" description="Gauss-Legendre points per element, from 1 to 10 (order = reduced integration, order + 1 = full)"><Integer start="3" min="1" max="10"/></ScalarVariable>
    <!-- 31 --><ScalarVariable name="scheme" valueReference="153" causality="parameter" variability="fixed" initial="exact" description="Time scheme: 0 = energy-conserving midpoint, 1 = beta-gamma (Newmark-type, uses beta and gamma)"><Integer start="0" min="0" max="1"/></ScalarVariable>
    <!-- 32 --><ScalarVariable name="beta" valueReference="154" causality="parameter" variability="fixed" initial="exact" description="beta of the beta-gamma scheme (used when scheme = 1; in (0, 1])"><Real start="0.5" max="1"/></ScalarVariable>
    <!-- 33 --><ScalarVariable name="gamma" valueReference="155" causality="parameter" variability="fixed" initial="exact" description="gamma of the beta-gamma scheme (used when scheme = 1; in (0, 1])"><Real start="0.5" max="1"/></ScalarVariable>
    <!-- 34 --><ScalarVariable name="maxStep" valueReference="156" causality="parameter" variability="tunable" initial="exact" description="Largest internal time step (at least 1e-9 s; at most 100000 internal steps per fmi2DoStep). Tunable: a new value set in step mode applies from the next fmi2DoStep on"><Real unit="s" displayUnit="ms" start="0.01" min="1e-9"/></ScalarVariable>
    <!-- 35 --><ScalarVariable name="tolerance" valueReference="157" causality="parameter" variability="fixed" initial="exact" description="Newton convergence tolerance on the relative residual, from 1e-14 to 0.1"><Real start="1e-8" min="1e-14" max="0.1"/></ScalarVariable>
    <!-- 36 --><ScalarVariable name="maxIterations" valueReference="158" causality="parameter" variability="fixed" initial="exact" description="Newton iterations per internal step before the step is halved, from 1 to 1000"><Integer start="25" min="1" max="1000"/></ScalarVariable>
    <!-- 37 --><ScalarVariable name="maxRotationPerStep" valueReference="159" causality="parameter" variability="fixed" initial="exact" description="Largest rotation per internal step at any node, from 0.001 to 3 rad; longer steps are subdivided"><Real unit="rad" displayUnit="deg" start="1" min="1e-3" max="3"/></ScalarVariable>
    <!-- 38 --><ScalarVariable name="timeLimit" valueReference="160" causality="parameter" variability="fixed" initial="exact" description="Wall-clock limit of one fmi2DoStep (at least 0.001 s): a step still unfinished then answers fmi2Discard with the state of its last completed internal step"><Real unit="s" start="10" min="1e-3"/></ScalarVariable>
    <!-- 39 --><ScalarVariable name="endA.position.x" valueReference="300" causality="output" variability="continuous" initial="calculated" description="EndA position, global x"><Real unit="m" displayUnit="mm"/></ScalarVariable>
    <!-- 40 --><ScalarVariable name="endA.position.y" valueReference="301" causality="output" variability="continuous" initial="calculated" description="EndA position, global y"><Real unit="m" displayUnit="mm"/></ScalarVariable>
    <!-- 41 --><ScalarVariable name="endA.position.z" valueReference="302" causality="output" variability="continuous" initial="calculated" description="EndA position, global z"><Real unit="m" displayUnit="mm"/></ScalarVariable>
    <!-- 42 --><ScalarVariable name="endA.velocity.x" valueReference="303" causality="output" variability="continuous" initial="calculated" description="EndA velocity, global x"><Real unit="m/s"/></ScalarVariable>
    <!-- 43 --><ScalarVariable name="endA.velocity.y" valueReference="304" causality="output" variability="continuous" initial="calculated" description="EndA velocity, global y"><Real unit="m/s"/></ScalarVariable>
    <!-- 44 --><ScalarVariable name="endA.velocity.z" valueReference="305" causality="output" variability="continuous" initial="calculated" description="EndA velocity, global z"><Real unit="m/s"/></ScalarVariable>
    <!-- 45 --><ScalarVariable name="endA.orientation.w" valueReference="306" causality="output" variability="continuous" initial="calculated" description="EndA orientation: unit quaternion (material to global), scalar part"><Real/></ScalarVariable>
    <!-- 46 --><ScalarVariable name="endA.orientation.x" valueReference="307" causality="output" variability="continuous" initial="calculated" description="EndA orientation quaternion, x part"><Real/></ScalarVariable>
    <!-- 47 --><ScalarVariable name="endA.orientation.y" valueReference="308" causality="output" variability="continuous" initial="calculated" description="EndA orientation quaternion, y part"><Real/></ScalarVariable>
    <!-- 48 --><ScalarVariable name="endA.orientation.z" valueReference="309" causality="output" variability="continuous" initial="calculated" description="EndA orientation quaternion, z part"><Real/></ScalarVariable>
    <!-- 49 --><ScalarVariable name="endB.position.x" valueReference="310" causality="output" variability="continuous" initial="calculated" description="EndB position, global x"><Real unit="m" displayUnit="mm"/></ScalarVariable>
    <!-- 50 --><ScalarVariable name="endB.position.y" valueReference="311" causality="output" variability="continuous" initial="calculated" description="EndB position, global y"><Real unit="m" displayUnit="mm"/></ScalarVariable>
    <!-- 51 --><ScalarVariable name="endB.position.z" valueReference="312" causality="output" variability="continuous" initial="calculated" description="EndB position, global z"><Real unit="m" displayUnit="mm"/></ScalarVariable>
    <!-- 52 --><ScalarVariable name="endB.velocity.x" valueReference="313" causality="output" variability="continuous" initial="calculated" description="EndB velocity, global x"><Real unit="m/s"/></ScalarVariable>
    <!-- 53 --><ScalarVariable name="endB.velocity.y" valueReference="314" causality="output" variability="continuous" initial="calculated" description="EndB velocity, global y"><Real unit="m/s"/></ScalarVariable>
    <!-- 54 --><ScalarVariable name="endB.velocity.z" valueReference="315" causality="output" variability="continuous" initial="calculated" description="EndB velocity, global z"><Real unit="m/s"/></ScalarVariable>
    <!-- 55 --><ScalarVariable name="endB.orientation.w" valueReference="316" causality="output" variability="continuous" initial="calculated" description="EndB orientation: unit quaternion (material to global), scalar part"><Real/></ScalarVariable>
    <!-- 56 --><ScalarVariable name="endB.orientation.x" valueReference="317" causality="output" variability="continuous" initial="calculated" description="EndB orientation quaternion, x part"><Real/></ScalarVariable>
    <!-- 57 --><ScalarVariable name="endB.orientation.y" valueReference="318" causality="output" variability="continuous" initial="calculated" description="EndB orientation quaternion, y part"><Real/></ScalarVariable>
    <!-- 58 --><ScalarVariable name="endB.orientation.z" valueReference="319" causality="output" variability="continuous" initial="calculated" description="EndB orientation quaternion, z part"><Real/></ScalarVariable>
    <!-- 59 --><ScalarVariable name="energy.kinetic" valueReference="320" causality="output" variability="continuous" initial="calculated" description="Kinetic energy of the whole beam"><Real unit="J"/></ScalarVariable>
    <!-- 60 --><ScalarVariable name="energy.strain" valueReference="321" causality="output" variability="continuous" initial="calculated" description="Elastic strain energy of the whole beam"><Real unit="J"/></ScalarVariable>
    <!-- 61 --><ScalarVariable name="energy.total" valueReference="322" causality="output" variability="continuous" initial="calculated" description="Kinetic plus strain energy of the whole beam (work of the loads not included)"><Real unit="J"/></ScalarVariable>
    <!-- 62 --><ScalarVariable name="momentum.linear.x" valueReference="330" causality="output" variability="continuous" initial="calculated" description="Linear momentum of the whole beam, global x"><Real unit="N.s"/></ScalarVariable>
    <!-- 63 --><ScalarVariable name="momentum.linear.y" valueReference="331" causality="output" variability="continuous" initial="calculated" description="Linear momentum of the whole beam, global y"><Real unit="N.s"/></ScalarVariable>
    <!-- 64 --><ScalarVariable name="momentum.linear.z" valueReference="332" causality="output" variability="continuous" initial="calculated" description="Linear momentum of the whole beam, global z"><Real unit="N.s"/></ScalarVariable>
    <!-- 65 --><ScalarVariable name="momentum.angular.x" valueReference="333" causality="output" variability="continuous" initial="calculated" description="Angular momentum of the whole beam about the global origin, global x"><Real unit="N.m.s"/></ScalarVariable>
    <!-- 66 --><ScalarVariable name="momentum.angular.y" valueReference="334" causality="output" variability="continuous" initial="calculated" description="Angular momentum of the whole beam about the global origin, global y"><Real unit="N.m.s"/></ScalarVariable>
    <!-- 67 --><ScalarVariable name="momentum.angular.z" valueReference="335" causality="output" variability="continuous" initial="calculated" description="Angular momentum of the whole beam about the global origin, global z"><Real unit="N.m.s"/></ScalarVariable>
    <!-- 68 --><ScalarVariable name="solver.iterations" valueReference="340" causality="output" variability="discrete" initial="calculated" description="Newton iterations of the last fmi2DoStep, summed over its internal steps (0 after initialisation)"><Integer/></ScalarVariable>
    <!-- 69 --><ScalarVariable name="solver.steps" valueReference="341" causality="output" variability="discrete" initial="calculated" description="Internal time steps (static: load increments) of the last fmi2DoStep, after subdivision and halving (0 after initialisation)"><Integer/></ScalarVariable>
    <!-- 70 --><ScalarVariable name="solver.halvings" valueReference="342" causality="output" variability="discrete" initial="calculated" description="Step halvings needed in the last fmi2DoStep (0 after initialisation)"><Integer/></ScalarVariable>
    <!-- 71 --><ScalarVariable name="solver.quaternionNormError" valueReference="343" causality="output" variability="continuous" initial="calculated" description="Largest | |q| - 1 | over every stored quaternion, nodes and integration points (a diagnostic: round-off level)"><Real/></ScalarVariable>
    <!-- 72 --><ScalarVariable name="solver.compatibilityDrift" valueReference="344" causality="output" variability="continuous" initial="calculated" description="Largest |Gamma - R^T r'| over the integration points: drift of the strain integration from compatibility (a diagnostic)"><Real/></ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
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
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <!-- the consistent initial acceleration M a0 = F(t0) - Fint(t0) depends on the load inputs set in initialization mode; every other output at t0 does not -->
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
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
