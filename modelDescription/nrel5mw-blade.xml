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
  guid="{7e6fb3c9-3708-99d3-f913-356febb91b8a}"
  description="The NREL 5-MW reference wind turbine blade (61.5 m, 49 stations of 6x6 section matrices from BeamDyn's example blade), root driven (velocity and angular velocity inputs), gravity, distributed line-load inputs at six stations; root reactions, span-station resultants and tip kinematics as outputs."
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
    <Unit name="J"><BaseUnit kg="1" m="2" s="-2"/><DisplayUnit name="mJ" factor="1000"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/><DisplayUnit name="kN/m" factor="0.001"/></Unit>
    <Unit name="N.m/m"><BaseUnit kg="1" m="1" s="-2"/></Unit>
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
    <!-- 2 --><ScalarVariable name="blade.length" valueReference="1000" causality="parameter" variability="fixed" initial="exact" description="Undeformed length of segment blade (must be finite and &gt; 0)"><Real unit="m" displayUnit="mm" start="61.5"/></ScalarVariable>
    <!-- 3 --><ScalarVariable name="origin.x" valueReference="1001" causality="parameter" variability="fixed" initial="exact" description="Undeformed position of the first node of the beam, global x"><Real unit="m" start="0"/></ScalarVariable>
    <!-- 4 --><ScalarVariable name="origin.y" valueReference="1002" causality="parameter" variability="fixed" initial="exact" description="Undeformed position of the first node of the beam, global y"><Real unit="m" start="0"/></ScalarVariable>
    <!-- 5 --><ScalarVariable name="origin.z" valueReference="1003" causality="parameter" variability="fixed" initial="exact" description="Undeformed position of the first node of the beam, global z"><Real unit="m" start="1"/></ScalarVariable>
    <!-- 6 --><ScalarVariable name="frame.w" valueReference="1004" causality="parameter" variability="fixed" initial="exact" description="Unit quaternion of the beam material frame (material to global; normalised), w part"><Real start="0.5"/></ScalarVariable>
    <!-- 7 --><ScalarVariable name="frame.x" valueReference="1005" causality="parameter" variability="fixed" initial="exact" description="Unit quaternion of the beam material frame (material to global; normalised), x part"><Real start="-0.5"/></ScalarVariable>
    <!-- 8 --><ScalarVariable name="frame.y" valueReference="1006" causality="parameter" variability="fixed" initial="exact" description="Unit quaternion of the beam material frame (material to global; normalised), y part"><Real start="-0.5"/></ScalarVariable>
    <!-- 9 --><ScalarVariable name="frame.z" valueReference="1007" causality="parameter" variability="fixed" initial="exact" description="Unit quaternion of the beam material frame (material to global; normalised), z part"><Real start="-0.5"/></ScalarVariable>
    <!-- 10 --><ScalarVariable name="gravity.x" valueReference="1010" causality="parameter" variability="fixed" initial="exact" description="Gravitational acceleration, global x (loads the beam with rhoA g)"><Real unit="m/s2" start="0"/></ScalarVariable>
    <!-- 11 --><ScalarVariable name="gravity.y" valueReference="1011" causality="parameter" variability="fixed" initial="exact" description="Gravitational acceleration, global y"><Real unit="m/s2" start="-9.8"/></ScalarVariable>
    <!-- 12 --><ScalarVariable name="gravity.z" valueReference="1012" causality="parameter" variability="fixed" initial="exact" description="Gravitational acceleration, global z"><Real unit="m/s2" start="0"/></ScalarVariable>
    <!-- 13 --><ScalarVariable name="mu1" valueReference="1013" causality="parameter" variability="fixed" initial="exact" description="Stiffness-proportional damping coefficient of strain component 1 (extension): damping stress mu1 times row 1 of the stiffness times the strain rate (&gt;= 0)"><Real unit="s" displayUnit="ms" start="1e-3" min="0"/></ScalarVariable>
    <!-- 14 --><ScalarVariable name="mu2" valueReference="1014" causality="parameter" variability="fixed" initial="exact" description="Stiffness-proportional damping coefficient of strain component 2 (shear along axis 2): damping stress mu2 times row 2 of the stiffness times the strain rate (&gt;= 0)"><Real unit="s" displayUnit="ms" start="1e-3" min="0"/></ScalarVariable>
    <!-- 15 --><ScalarVariable name="mu3" valueReference="1015" causality="parameter" variability="fixed" initial="exact" description="Stiffness-proportional damping coefficient of strain component 3 (shear along axis 3): damping stress mu3 times row 3 of the stiffness times the strain rate (&gt;= 0)"><Real unit="s" displayUnit="ms" start="1e-3" min="0"/></ScalarVariable>
    <!-- 16 --><ScalarVariable name="mu4" valueReference="1016" causality="parameter" variability="fixed" initial="exact" description="Stiffness-proportional damping coefficient of strain component 4 (torsion): damping stress mu4 times row 4 of the stiffness times the strain rate (&gt;= 0)"><Real unit="s" displayUnit="ms" start="0.0022" min="0"/></ScalarVariable>
    <!-- 17 --><ScalarVariable name="mu5" valueReference="1017" causality="parameter" variability="fixed" initial="exact" description="Stiffness-proportional damping coefficient of strain component 5 (bending about axis 2): damping stress mu5 times row 5 of the stiffness times the strain rate (&gt;= 0)"><Real unit="s" displayUnit="ms" start="0.0014" min="0"/></ScalarVariable>
    <!-- 18 --><ScalarVariable name="mu6" valueReference="1018" causality="parameter" variability="fixed" initial="exact" description="Stiffness-proportional damping coefficient of strain component 6 (bending about axis 3): damping stress mu6 times row 6 of the stiffness times the strain rate (&gt;= 0)"><Real unit="s" displayUnit="ms" start="0.0022" min="0"/></ScalarVariable>
    <!-- 19 --><ScalarVariable name="rootSection.at" valueReference="1020" causality="parameter" variability="fixed" initial="exact" description="Place of the output station rootSection: fraction of the beam's reference length from its start, 0 to 1"><Real start="0" min="0" max="1"/></ScalarVariable>
    <!-- 20 --><ScalarVariable name="span25.at" valueReference="1030" causality="parameter" variability="fixed" initial="exact" description="Place of the output station span25: fraction of the beam's reference length from its start, 0 to 1"><Real start="0.25" min="0" max="1"/></ScalarVariable>
    <!-- 21 --><ScalarVariable name="span50.at" valueReference="1040" causality="parameter" variability="fixed" initial="exact" description="Place of the output station span50: fraction of the beam's reference length from its start, 0 to 1"><Real start="0.5" min="0" max="1"/></ScalarVariable>
    <!-- 22 --><ScalarVariable name="span75.at" valueReference="1050" causality="parameter" variability="fixed" initial="exact" description="Place of the output station span75: fraction of the beam's reference length from its start, 0 to 1"><Real start="0.75" min="0" max="1"/></ScalarVariable>
    <!-- 23 --><ScalarVariable name="blade.elements" valueReference="1500" causality="parameter" variability="fixed" initial="exact" description="Number of finite elements on segment blade, from 1 to 10000 (the whole model is also bounded by its memory, docs/reliability.md)"><Integer start="6" min="1" max="10000"/></ScalarVariable>
    <!-- 24 --><ScalarVariable name="order" valueReference="1501" causality="parameter" variability="fixed" initial="exact" description="Lagrange order of every element, from 1 to 6 (order + 1 nodes per element)"><Integer start="4" min="1" max="6"/></ScalarVariable>
    <!-- 25 --><ScalarVariable name="quadraturePoints" valueReference="1502" causality="parameter" variability="fixed" initial="exact" description="Gauss-Legendre points per element, from 1 to 10 (order = reduced integration, order + 1 = full)"><Integer start="6" min="1" max="10"/></ScalarVariable>
    <!-- 26 --><ScalarVariable name="scheme" valueReference="1503" causality="parameter" variability="fixed" initial="exact" description="Time scheme: 0 = energy-conserving midpoint, 1 = beta-gamma (Newmark-type, uses beta and gamma)"><Integer start="0" min="0" max="1"/></ScalarVariable>
    <!-- 27 --><ScalarVariable name="beta" valueReference="1504" causality="parameter" variability="fixed" initial="exact" description="beta of the beta-gamma scheme (used when scheme = 1; in (0, 1])"><Real start="0.5" max="1"/></ScalarVariable>
    <!-- 28 --><ScalarVariable name="gamma" valueReference="1505" causality="parameter" variability="fixed" initial="exact" description="gamma of the beta-gamma scheme (used when scheme = 1; in (0, 1])"><Real start="0.5" max="1"/></ScalarVariable>
    <!-- 29 --><ScalarVariable name="maxStep" valueReference="1506" causality="parameter" variability="tunable" initial="exact" description="Largest internal time step (at least 1e-9 s; at most 100000 internal steps per fmi2DoStep). Tunable: a new value set in step mode applies from the next fmi2DoStep on"><Real unit="s" displayUnit="ms" start="0.01" min="1e-9"/></ScalarVariable>
    <!-- 30 --><ScalarVariable name="tolerance" valueReference="1507" causality="parameter" variability="fixed" initial="exact" description="Newton convergence tolerance on the relative residual, from 1e-14 to 0.1"><Real start="1e-8" min="1e-14" max="0.1"/></ScalarVariable>
    <!-- 31 --><ScalarVariable name="maxIterations" valueReference="1508" causality="parameter" variability="fixed" initial="exact" description="Newton iterations per internal step before the step is halved, from 1 to 1000"><Integer start="25" min="1" max="1000"/></ScalarVariable>
    <!-- 32 --><ScalarVariable name="timeLimit" valueReference="1509" causality="parameter" variability="fixed" initial="exact" description="Wall-clock limit of one fmi2DoStep (at least 0.001 s): a step still unfinished then answers fmi2Discard with the state of its last completed internal step"><Real unit="s" start="10" min="1e-3"/></ScalarVariable>
    <!-- 33 --><ScalarVariable name="aero.follower" valueReference="1510" causality="parameter" variability="fixed" initial="exact" description="true: the line loads aero[k] are given in the material frame at their station and turn with it; false: global frame (dead load)"><Boolean start="false"/></ScalarVariable>
    <!-- 34 --><ScalarVariable name="root.velocity.x" valueReference="2000" causality="input" variability="continuous" description="Velocity of the driven support root, global x (prescribed: held over a step, or linear with fmi2SetRealInputDerivatives)"><Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 35 --><ScalarVariable name="root.velocity.y" valueReference="2001" causality="input" variability="continuous" description="Velocity of the driven support root, global y (prescribed: held over a step, or linear with fmi2SetRealInputDerivatives)"><Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 36 --><ScalarVariable name="root.velocity.z" valueReference="2002" causality="input" variability="continuous" description="Velocity of the driven support root, global z (prescribed: held over a step, or linear with fmi2SetRealInputDerivatives)"><Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 37 --><ScalarVariable name="root.angularVelocity.x" valueReference="2003" causality="input" variability="continuous" description="Angular velocity of the driven support root, global x (prescribed: held over a step, or linear with fmi2SetRealInputDerivatives)"><Real unit="rad/s" displayUnit="deg/s" start="0"/></ScalarVariable>
    <!-- 38 --><ScalarVariable name="root.angularVelocity.y" valueReference="2004" causality="input" variability="continuous" description="Angular velocity of the driven support root, global y (prescribed: held over a step, or linear with fmi2SetRealInputDerivatives)"><Real unit="rad/s" displayUnit="deg/s" start="0"/></ScalarVariable>
    <!-- 39 --><ScalarVariable name="root.angularVelocity.z" valueReference="2005" causality="input" variability="continuous" description="Angular velocity of the driven support root, global z (prescribed: held over a step, or linear with fmi2SetRealInputDerivatives)"><Real unit="rad/s" displayUnit="deg/s" start="0"/></ScalarVariable>
    <!-- 40 --><ScalarVariable name="aero[1].force.x" valueReference="2010" causality="input" variability="continuous" description="Line force per length of aero at station 1 (fraction 0 of the beam's length; linear between stations), x component (global, or material axis 1 there if aero.follower)"><Real unit="N/m" start="0"/></ScalarVariable>
    <!-- 41 --><ScalarVariable name="aero[1].force.y" valueReference="2011" causality="input" variability="continuous" description="Line force per length of aero at station 1 (fraction 0 of the beam's length; linear between stations), y component (global, or material axis 2 there if aero.follower)"><Real unit="N/m" start="0"/></ScalarVariable>
    <!-- 42 --><ScalarVariable name="aero[1].force.z" valueReference="2012" causality="input" variability="continuous" description="Line force per length of aero at station 1 (fraction 0 of the beam's length; linear between stations), z component (global, or material axis 3 there if aero.follower)"><Real unit="N/m" start="0"/></ScalarVariable>
    <!-- 43 --><ScalarVariable name="aero[1].moment.x" valueReference="2013" causality="input" variability="continuous" description="Line moment per length of aero at station 1 (fraction 0 of the beam's length; linear between stations), x component (global, or material axis 1 there if aero.follower)"><Real unit="N.m/m" start="0"/></ScalarVariable>
    <!-- 44 --><ScalarVariable name="aero[1].moment.y" valueReference="2014" causality="input" variability="continuous" description="Line moment per length of aero at station 1 (fraction 0 of the beam's length; linear between stations), y component (global, or material axis 2 there if aero.follower)"><Real unit="N.m/m" start="0"/></ScalarVariable>
    <!-- 45 --><ScalarVariable name="aero[1].moment.z" valueReference="2015" causality="input" variability="continuous" description="Line moment per length of aero at station 1 (fraction 0 of the beam's length; linear between stations), z component (global, or material axis 3 there if aero.follower)"><Real unit="N.m/m" start="0"/></ScalarVariable>
    <!-- 46 --><ScalarVariable name="aero[2].force.x" valueReference="2016" causality="input" variability="continuous" description="Line force per length of aero at station 2 (fraction 0.2 of the beam's length; linear between stations), x component (global, or material axis 1 there if aero.follower)"><Real unit="N/m" start="0"/></ScalarVariable>
    <!-- 47 --><ScalarVariable name="aero[2].force.y" valueReference="2017" causality="input" variability="continuous" description="Line force per length of aero at station 2 (fraction 0.2 of the beam's length; linear between stations), y component (global, or material axis 2 there if aero.follower)"><Real unit="N/m" start="0"/></ScalarVariable>
    <!-- 48 --><ScalarVariable name="aero[2].force.z" valueReference="2018" causality="input" variability="continuous" description="Line force per length of aero at station 2 (fraction 0.2 of the beam's length; linear between stations), z component (global, or material axis 3 there if aero.follower)"><Real unit="N/m" start="0"/></ScalarVariable>
    <!-- 49 --><ScalarVariable name="aero[2].moment.x" valueReference="2019" causality="input" variability="continuous" description="Line moment per length of aero at station 2 (fraction 0.2 of the beam's length; linear between stations), x component (global, or material axis 1 there if aero.follower)"><Real unit="N.m/m" start="0"/></ScalarVariable>
    <!-- 50 --><ScalarVariable name="aero[2].moment.y" valueReference="2020" causality="input" variability="continuous" description="Line moment per length of aero at station 2 (fraction 0.2 of the beam's length; linear between stations), y component (global, or material axis 2 there if aero.follower)"><Real unit="N.m/m" start="0"/></ScalarVariable>
    <!-- 51 --><ScalarVariable name="aero[2].moment.z" valueReference="2021" causality="input" variability="continuous" description="Line moment per length of aero at station 2 (fraction 0.2 of the beam's length; linear between stations), z component (global, or material axis 3 there if aero.follower)"><Real unit="N.m/m" start="0"/></ScalarVariable>
    <!-- 52 --><ScalarVariable name="aero[3].force.x" valueReference="2022" causality="input" variability="continuous" description="Line force per length of aero at station 3 (fraction 0.4 of the beam's length; linear between stations), x component (global, or material axis 1 there if aero.follower)"><Real unit="N/m" start="0"/></ScalarVariable>
    <!-- 53 --><ScalarVariable name="aero[3].force.y" valueReference="2023" causality="input" variability="continuous" description="Line force per length of aero at station 3 (fraction 0.4 of the beam's length; linear between stations), y component (global, or material axis 2 there if aero.follower)"><Real unit="N/m" start="0"/></ScalarVariable>
    <!-- 54 --><ScalarVariable name="aero[3].force.z" valueReference="2024" causality="input" variability="continuous" description="Line force per length of aero at station 3 (fraction 0.4 of the beam's length; linear between stations), z component (global, or material axis 3 there if aero.follower)"><Real unit="N/m" start="0"/></ScalarVariable>
    <!-- 55 --><ScalarVariable name="aero[3].moment.x" valueReference="2025" causality="input" variability="continuous" description="Line moment per length of aero at station 3 (fraction 0.4 of the beam's length; linear between stations), x component (global, or material axis 1 there if aero.follower)"><Real unit="N.m/m" start="0"/></ScalarVariable>
    <!-- 56 --><ScalarVariable name="aero[3].moment.y" valueReference="2026" causality="input" variability="continuous" description="Line moment per length of aero at station 3 (fraction 0.4 of the beam's length; linear between stations), y component (global, or material axis 2 there if aero.follower)"><Real unit="N.m/m" start="0"/></ScalarVariable>
    <!-- 57 --><ScalarVariable name="aero[3].moment.z" valueReference="2027" causality="input" variability="continuous" description="Line moment per length of aero at station 3 (fraction 0.4 of the beam's length; linear between stations), z component (global, or material axis 3 there if aero.follower)"><Real unit="N.m/m" start="0"/></ScalarVariable>
    <!-- 58 --><ScalarVariable name="aero[4].force.x" valueReference="2028" causality="input" variability="continuous" description="Line force per length of aero at station 4 (fraction 0.6 of the beam's length; linear between stations), x component (global, or material axis 1 there if aero.follower)"><Real unit="N/m" start="0"/></ScalarVariable>
    <!-- 59 --><ScalarVariable name="aero[4].force.y" valueReference="2029" causality="input" variability="continuous" description="Line force per length of aero at station 4 (fraction 0.6 of the beam's length; linear between stations), y component (global, or material axis 2 there if aero.follower)"><Real unit="N/m" start="0"/></ScalarVariable>
    <!-- 60 --><ScalarVariable name="aero[4].force.z" valueReference="2030" causality="input" variability="continuous" description="Line force per length of aero at station 4 (fraction 0.6 of the beam's length; linear between stations), z component (global, or material axis 3 there if aero.follower)"><Real unit="N/m" start="0"/></ScalarVariable>
    <!-- 61 --><ScalarVariable name="aero[4].moment.x" valueReference="2031" causality="input" variability="continuous" description="Line moment per length of aero at station 4 (fraction 0.6 of the beam's length; linear between stations), x component (global, or material axis 1 there if aero.follower)"><Real unit="N.m/m" start="0"/></ScalarVariable>
    <!-- 62 --><ScalarVariable name="aero[4].moment.y" valueReference="2032" causality="input" variability="continuous" description="Line moment per length of aero at station 4 (fraction 0.6 of the beam's length; linear between stations), y component (global, or material axis 2 there if aero.follower)"><Real unit="N.m/m" start="0"/></ScalarVariable>
    <!-- 63 --><ScalarVariable name="aero[4].moment.z" valueReference="2033" causality="input" variability="continuous" description="Line moment per length of aero at station 4 (fraction 0.6 of the beam's length; linear between stations), z component (global, or material axis 3 there if aero.follower)"><Real unit="N.m/m" start="0"/></ScalarVariable>
    <!-- 64 --><ScalarVariable name="aero[5].force.x" valueReference="2034" causality="input" variability="continuous" description="Line force per length of aero at station 5 (fraction 0.8 of the beam's length; linear between stations), x component (global, or material axis 1 there if aero.follower)"><Real unit="N/m" start="0"/></ScalarVariable>
    <!-- 65 --><ScalarVariable name="aero[5].force.y" valueReference="2035" causality="input" variability="continuous" description="Line force per length of aero at station 5 (fraction 0.8 of the beam's length; linear between stations), y component (global, or material axis 2 there if aero.follower)"><Real unit="N/m" start="0"/></ScalarVariable>
    <!-- 66 --><ScalarVariable name="aero[5].force.z" valueReference="2036" causality="input" variability="continuous" description="Line force per length of aero at station 5 (fraction 0.8 of the beam's length; linear between stations), z component (global, or material axis 3 there if aero.follower)"><Real unit="N/m" start="0"/></ScalarVariable>
    <!-- 67 --><ScalarVariable name="aero[5].moment.x" valueReference="2037" causality="input" variability="continuous" description="Line moment per length of aero at station 5 (fraction 0.8 of the beam's length; linear between stations), x component (global, or material axis 1 there if aero.follower)"><Real unit="N.m/m" start="0"/></ScalarVariable>
    <!-- 68 --><ScalarVariable name="aero[5].moment.y" valueReference="2038" causality="input" variability="continuous" description="Line moment per length of aero at station 5 (fraction 0.8 of the beam's length; linear between stations), y component (global, or material axis 2 there if aero.follower)"><Real unit="N.m/m" start="0"/></ScalarVariable>
    <!-- 69 --><ScalarVariable name="aero[5].moment.z" valueReference="2039" causality="input" variability="continuous" description="Line moment per length of aero at station 5 (fraction 0.8 of the beam's length; linear between stations), z component (global, or material axis 3 there if aero.follower)"><Real unit="N.m/m" start="0"/></ScalarVariable>
    <!-- 70 --><ScalarVariable name="aero[6].force.x" valueReference="2040" causality="input" variability="continuous" description="Line force per length of aero at station 6 (fraction 1 of the beam's length; linear between stations), x component (global, or material axis 1 there if aero.follower)"><Real unit="N/m" start="0"/></ScalarVariable>
    <!-- 71 --><ScalarVariable name="aero[6].force.y" valueReference="2041" causality="input" variability="continuous" description="Line force per length of aero at station 6 (fraction 1 of the beam's length; linear between stations), y component (global, or material axis 2 there if aero.follower)"><Real unit="N/m" start="0"/></ScalarVariable>
    <!-- 72 --><ScalarVariable name="aero[6].force.z" valueReference="2042" causality="input" variability="continuous" description="Line force per length of aero at station 6 (fraction 1 of the beam's length; linear between stations), z component (global, or material axis 3 there if aero.follower)"><Real unit="N/m" start="0"/></ScalarVariable>
    <!-- 73 --><ScalarVariable name="aero[6].moment.x" valueReference="2043" causality="input" variability="continuous" description="Line moment per length of aero at station 6 (fraction 1 of the beam's length; linear between stations), x component (global, or material axis 1 there if aero.follower)"><Real unit="N.m/m" start="0"/></ScalarVariable>
    <!-- 74 --><ScalarVariable name="aero[6].moment.y" valueReference="2044" causality="input" variability="continuous" description="Line moment per length of aero at station 6 (fraction 1 of the beam's length; linear between stations), y component (global, or material axis 2 there if aero.follower)"><Real unit="N.m/m" start="0"/></ScalarVariable>
    <!-- 75 --><ScalarVariable name="aero[6].moment.z" valueReference="2045" causality="input" variability="continuous" description="Line moment per length of aero at station 6 (fraction 1 of the beam's length; linear between stations), z component (global, or material axis 3 there if aero.follower)"><Real unit="N.m/m" start="0"/></ScalarVariable>
    <!-- 76 --><ScalarVariable name="root.position.x" valueReference="3000" causality="output" variability="continuous" initial="calculated" description="Root position, global x"><Real unit="m" displayUnit="mm"/></ScalarVariable>
    <!-- 77 --><ScalarVariable name="root.position.y" valueReference="3001" causality="output" variability="continuous" initial="calculated" description="Root position, global y"><Real unit="m" displayUnit="mm"/></ScalarVariable>
    <!-- 78 --><ScalarVariable name="root.position.z" valueReference="3002" causality="output" variability="continuous" initial="calculated" description="Root position, global z"><Real unit="m" displayUnit="mm"/></ScalarVariable>
    <!-- 79 --><ScalarVariable name="root.orientation.w" valueReference="3003" causality="output" variability="continuous" initial="calculated" description="Root orientation: unit quaternion (material to global), scalar part"><Real/></ScalarVariable>
    <!-- 80 --><ScalarVariable name="root.orientation.x" valueReference="3004" causality="output" variability="continuous" initial="calculated" description="Root orientation quaternion, x part"><Real/></ScalarVariable>
    <!-- 81 --><ScalarVariable name="root.orientation.y" valueReference="3005" causality="output" variability="continuous" initial="calculated" description="Root orientation quaternion, y part"><Real/></ScalarVariable>
    <!-- 82 --><ScalarVariable name="root.orientation.z" valueReference="3006" causality="output" variability="continuous" initial="calculated" description="Root orientation quaternion, z part"><Real/></ScalarVariable>
    <!-- 83 --><ScalarVariable name="root.force.x" valueReference="3007" causality="output" variability="continuous" initial="calculated" description="Force the beam exerts on its root support, global x"><Real unit="N" displayUnit="kN"/></ScalarVariable>
    <!-- 84 --><ScalarVariable name="root.force.y" valueReference="3008" causality="output" variability="continuous" initial="calculated" description="Force the beam exerts on its root support, global y"><Real unit="N" displayUnit="kN"/></ScalarVariable>
    <!-- 85 --><ScalarVariable name="root.force.z" valueReference="3009" causality="output" variability="continuous" initial="calculated" description="Force the beam exerts on its root support, global z"><Real unit="N" displayUnit="kN"/></ScalarVariable>
    <!-- 86 --><ScalarVariable name="root.moment.x" valueReference="3010" causality="output" variability="continuous" initial="calculated" description="Moment the beam exerts on its root support, about the root point, global x"><Real unit="N.m"/></ScalarVariable>
    <!-- 87 --><ScalarVariable name="root.moment.y" valueReference="3011" causality="output" variability="continuous" initial="calculated" description="Moment the beam exerts on its root support, about the root point, global y"><Real unit="N.m"/></ScalarVariable>
    <!-- 88 --><ScalarVariable name="root.moment.z" valueReference="3012" causality="output" variability="continuous" initial="calculated" description="Moment the beam exerts on its root support, about the root point, global z"><Real unit="N.m"/></ScalarVariable>
    <!-- 89 --><ScalarVariable name="tip.position.x" valueReference="3020" causality="output" variability="continuous" initial="calculated" description="Tip position, global x"><Real unit="m" displayUnit="mm"/></ScalarVariable>
    <!-- 90 --><ScalarVariable name="tip.position.y" valueReference="3021" causality="output" variability="continuous" initial="calculated" description="Tip position, global y"><Real unit="m" displayUnit="mm"/></ScalarVariable>
    <!-- 91 --><ScalarVariable name="tip.position.z" valueReference="3022" causality="output" variability="continuous" initial="calculated" description="Tip position, global z"><Real unit="m" displayUnit="mm"/></ScalarVariable>
    <!-- 92 --><ScalarVariable name="tip.velocity.x" valueReference="3023" causality="output" variability="continuous" initial="calculated" description="Tip velocity, global x"><Real unit="m/s"/></ScalarVariable>
    <!-- 93 --><ScalarVariable name="tip.velocity.y" valueReference="3024" causality="output" variability="continuous" initial="calculated" description="Tip velocity, global y"><Real unit="m/s"/></ScalarVariable>
    <!-- 94 --><ScalarVariable name="tip.velocity.z" valueReference="3025" causality="output" variability="continuous" initial="calculated" description="Tip velocity, global z"><Real unit="m/s"/></ScalarVariable>
    <!-- 95 --><ScalarVariable name="tip.orientation.w" valueReference="3026" causality="output" variability="continuous" initial="calculated" description="Tip orientation: unit quaternion (material to global), scalar part"><Real/></ScalarVariable>
    <!-- 96 --><ScalarVariable name="tip.orientation.x" valueReference="3027" causality="output" variability="continuous" initial="calculated" description="Tip orientation quaternion, x part"><Real/></ScalarVariable>
    <!-- 97 --><ScalarVariable name="tip.orientation.y" valueReference="3028" causality="output" variability="continuous" initial="calculated" description="Tip orientation quaternion, y part"><Real/></ScalarVariable>
    <!-- 98 --><ScalarVariable name="tip.orientation.z" valueReference="3029" causality="output" variability="continuous" initial="calculated" description="Tip orientation quaternion, z part"><Real/></ScalarVariable>
    <!-- 99 --><ScalarVariable name="tip.angularVelocity.x" valueReference="3030" causality="output" variability="continuous" initial="calculated" description="Tip angular velocity, global x"><Real unit="rad/s" displayUnit="deg/s"/></ScalarVariable>
    <!-- 100 --><ScalarVariable name="tip.angularVelocity.y" valueReference="3031" causality="output" variability="continuous" initial="calculated" description="Tip angular velocity, global y"><Real unit="rad/s" displayUnit="deg/s"/></ScalarVariable>
    <!-- 101 --><ScalarVariable name="tip.angularVelocity.z" valueReference="3032" causality="output" variability="continuous" initial="calculated" description="Tip angular velocity, global z"><Real unit="rad/s" displayUnit="deg/s"/></ScalarVariable>
    <!-- 102 --><ScalarVariable name="rootSection.force.x" valueReference="3040" causality="output" variability="continuous" initial="calculated" description="Internal force at station rootSection (of the part of the beam beyond the station on the part before it), global x"><Real unit="N" displayUnit="kN"/></ScalarVariable>
    <!-- 103 --><ScalarVariable name="rootSection.force.y" valueReference="3041" causality="output" variability="continuous" initial="calculated" description="Internal force at station rootSection (of the part of the beam beyond the station on the part before it), global y"><Real unit="N" displayUnit="kN"/></ScalarVariable>
    <!-- 104 --><ScalarVariable name="rootSection.force.z" valueReference="3042" causality="output" variability="continuous" initial="calculated" description="Internal force at station rootSection (of the part of the beam beyond the station on the part before it), global z"><Real unit="N" displayUnit="kN"/></ScalarVariable>
    <!-- 105 --><ScalarVariable name="rootSection.moment.x" valueReference="3043" causality="output" variability="continuous" initial="calculated" description="Internal moment at station rootSection (of the part of the beam beyond the station on the part before it, about the station point), global x"><Real unit="N.m" displayUnit="kN.m"/></ScalarVariable>
    <!-- 106 --><ScalarVariable name="rootSection.moment.y" valueReference="3044" causality="output" variability="continuous" initial="calculated" description="Internal moment at station rootSection (of the part of the beam beyond the station on the part before it, about the station point), global y"><Real unit="N.m" displayUnit="kN.m"/></ScalarVariable>
    <!-- 107 --><ScalarVariable name="rootSection.moment.z" valueReference="3045" causality="output" variability="continuous" initial="calculated" description="Internal moment at station rootSection (of the part of the beam beyond the station on the part before it, about the station point), global z"><Real unit="N.m" displayUnit="kN.m"/></ScalarVariable>
    <!-- 108 --><ScalarVariable name="rootSection.localForce.x" valueReference="3046" causality="output" variability="continuous" initial="calculated" description="Internal force at station rootSection, along its material axis 1 (axis 1: axial force)"><Real unit="N" displayUnit="kN"/></ScalarVariable>
    <!-- 109 --><ScalarVariable name="rootSection.localForce.y" valueReference="3047" causality="output" variability="continuous" initial="calculated" description="Internal force at station rootSection, along its material axis 2 (axis 1: axial force)"><Real unit="N" displayUnit="kN"/></ScalarVariable>
    <!-- 110 --><ScalarVariable name="rootSection.localForce.z" valueReference="3048" causality="output" variability="continuous" initial="calculated" description="Internal force at station rootSection, along its material axis 3 (axis 1: axial force)"><Real unit="N" displayUnit="kN"/></ScalarVariable>
    <!-- 111 --><ScalarVariable name="rootSection.localMoment.x" valueReference="3049" causality="output" variability="continuous" initial="calculated" description="Internal moment at station rootSection, about its material axis 1 (axis 1: torsion)"><Real unit="N.m" displayUnit="kN.m"/></ScalarVariable>
    <!-- 112 --><ScalarVariable name="rootSection.localMoment.y" valueReference="3050" causality="output" variability="continuous" initial="calculated" description="Internal moment at station rootSection, about its material axis 2 (axis 1: torsion)"><Real unit="N.m" displayUnit="kN.m"/></ScalarVariable>
    <!-- 113 --><ScalarVariable name="rootSection.localMoment.z" valueReference="3051" causality="output" variability="continuous" initial="calculated" description="Internal moment at station rootSection, about its material axis 3 (axis 1: torsion)"><Real unit="N.m" displayUnit="kN.m"/></ScalarVariable>
    <!-- 114 --><ScalarVariable name="span25.position.x" valueReference="3060" causality="output" variability="continuous" initial="calculated" description="Span25 station position, global x"><Real unit="m" displayUnit="mm"/></ScalarVariable>
    <!-- 115 --><ScalarVariable name="span25.position.y" valueReference="3061" causality="output" variability="continuous" initial="calculated" description="Span25 station position, global y"><Real unit="m" displayUnit="mm"/></ScalarVariable>
    <!-- 116 --><ScalarVariable name="span25.position.z" valueReference="3062" causality="output" variability="continuous" initial="calculated" description="Span25 station position, global z"><Real unit="m" displayUnit="mm"/></ScalarVariable>
    <!-- 117 --><ScalarVariable name="span25.orientation.w" valueReference="3063" causality="output" variability="continuous" initial="calculated" description="Span25 station orientation: unit quaternion (section frame to global), scalar part"><Real/></ScalarVariable>
    <!-- 118 --><ScalarVariable name="span25.orientation.x" valueReference="3064" causality="output" variability="continuous" initial="calculated" description="Span25 station orientation quaternion, x part"><Real/></ScalarVariable>
    <!-- 119 --><ScalarVariable name="span25.orientation.y" valueReference="3065" causality="output" variability="continuous" initial="calculated" description="Span25 station orientation quaternion, y part"><Real/></ScalarVariable>
    <!-- 120 --><ScalarVariable name="span25.orientation.z" valueReference="3066" causality="output" variability="continuous" initial="calculated" description="Span25 station orientation quaternion, z part"><Real/></ScalarVariable>
    <!-- 121 --><ScalarVariable name="span25.localForce.x" valueReference="3067" causality="output" variability="continuous" initial="calculated" description="Internal force at station span25, along its material axis 1 (axis 1: axial force)"><Real unit="N" displayUnit="kN"/></ScalarVariable>
    <!-- 122 --><ScalarVariable name="span25.localForce.y" valueReference="3068" causality="output" variability="continuous" initial="calculated" description="Internal force at station span25, along its material axis 2 (axis 1: axial force)"><Real unit="N" displayUnit="kN"/></ScalarVariable>
    <!-- 123 --><ScalarVariable name="span25.localForce.z" valueReference="3069" causality="output" variability="continuous" initial="calculated" description="Internal force at station span25, along its material axis 3 (axis 1: axial force)"><Real unit="N" displayUnit="kN"/></ScalarVariable>
    <!-- 124 --><ScalarVariable name="span25.localMoment.x" valueReference="3070" causality="output" variability="continuous" initial="calculated" description="Internal moment at station span25, about its material axis 1 (axis 1: torsion)"><Real unit="N.m" displayUnit="kN.m"/></ScalarVariable>
    <!-- 125 --><ScalarVariable name="span25.localMoment.y" valueReference="3071" causality="output" variability="continuous" initial="calculated" description="Internal moment at station span25, about its material axis 2 (axis 1: torsion)"><Real unit="N.m" displayUnit="kN.m"/></ScalarVariable>
    <!-- 126 --><ScalarVariable name="span25.localMoment.z" valueReference="3072" causality="output" variability="continuous" initial="calculated" description="Internal moment at station span25, about its material axis 3 (axis 1: torsion)"><Real unit="N.m" displayUnit="kN.m"/></ScalarVariable>
    <!-- 127 --><ScalarVariable name="span50.position.x" valueReference="3080" causality="output" variability="continuous" initial="calculated" description="Span50 station position, global x"><Real unit="m" displayUnit="mm"/></ScalarVariable>
    <!-- 128 --><ScalarVariable name="span50.position.y" valueReference="3081" causality="output" variability="continuous" initial="calculated" description="Span50 station position, global y"><Real unit="m" displayUnit="mm"/></ScalarVariable>
    <!-- 129 --><ScalarVariable name="span50.position.z" valueReference="3082" causality="output" variability="continuous" initial="calculated" description="Span50 station position, global z"><Real unit="m" displayUnit="mm"/></ScalarVariable>
    <!-- 130 --><ScalarVariable name="span50.orientation.w" valueReference="3083" causality="output" variability="continuous" initial="calculated" description="Span50 station orientation: unit quaternion (section frame to global), scalar part"><Real/></ScalarVariable>
    <!-- 131 --><ScalarVariable name="span50.orientation.x" valueReference="3084" causality="output" variability="continuous" initial="calculated" description="Span50 station orientation quaternion, x part"><Real/></ScalarVariable>
    <!-- 132 --><ScalarVariable name="span50.orientation.y" valueReference="3085" causality="output" variability="continuous" initial="calculated" description="Span50 station orientation quaternion, y part"><Real/></ScalarVariable>
    <!-- 133 --><ScalarVariable name="span50.orientation.z" valueReference="3086" causality="output" variability="continuous" initial="calculated" description="Span50 station orientation quaternion, z part"><Real/></ScalarVariable>
    <!-- 134 --><ScalarVariable name="span50.velocity.x" valueReference="3087" causality="output" variability="continuous" initial="calculated" description="Span50 station velocity, global x"><Real unit="m/s"/></ScalarVariable>
    <!-- 135 --><ScalarVariable name="span50.velocity.y" valueReference="3088" causality="output" variability="continuous" initial="calculated" description="Span50 station velocity, global y"><Real unit="m/s"/></ScalarVariable>
    <!-- 136 --><ScalarVariable name="span50.velocity.z" valueReference="3089" causality="output" variability="continuous" initial="calculated" description="Span50 station velocity, global z"><Real unit="m/s"/></ScalarVariable>
    <!-- 137 --><ScalarVariable name="span50.angularVelocity.x" valueReference="3090" causality="output" variability="continuous" initial="calculated" description="Span50 station angular velocity, global x"><Real unit="rad/s" displayUnit="deg/s"/></ScalarVariable>
    <!-- 138 --><ScalarVariable name="span50.angularVelocity.y" valueReference="3091" causality="output" variability="continuous" initial="calculated" description="Span50 station angular velocity, global y"><Real unit="rad/s" displayUnit="deg/s"/></ScalarVariable>
    <!-- 139 --><ScalarVariable name="span50.angularVelocity.z" valueReference="3092" causality="output" variability="continuous" initial="calculated" description="Span50 station angular velocity, global z"><Real unit="rad/s" displayUnit="deg/s"/></ScalarVariable>
    <!-- 140 --><ScalarVariable name="span50.localForce.x" valueReference="3093" causality="output" variability="continuous" initial="calculated" description="Internal force at station span50, along its material axis 1 (axis 1: axial force)"><Real unit="N" displayUnit="kN"/></ScalarVariable>
    <!-- 141 --><ScalarVariable name="span50.localForce.y" valueReference="3094" causality="output" variability="continuous" initial="calculated" description="Internal force at station span50, along its material axis 2 (axis 1: axial force)"><Real unit="N" displayUnit="kN"/></ScalarVariable>
    <!-- 142 --><ScalarVariable name="span50.localForce.z" valueReference="3095" causality="output" variability="continuous" initial="calculated" description="Internal force at station span50, along its material axis 3 (axis 1: axial force)"><Real unit="N" displayUnit="kN"/></ScalarVariable>
    <!-- 143 --><ScalarVariable name="span50.localMoment.x" valueReference="3096" causality="output" variability="continuous" initial="calculated" description="Internal moment at station span50, about its material axis 1 (axis 1: torsion)"><Real unit="N.m" displayUnit="kN.m"/></ScalarVariable>
    <!-- 144 --><ScalarVariable name="span50.localMoment.y" valueReference="3097" causality="output" variability="continuous" initial="calculated" description="Internal moment at station span50, about its material axis 2 (axis 1: torsion)"><Real unit="N.m" displayUnit="kN.m"/></ScalarVariable>
    <!-- 145 --><ScalarVariable name="span50.localMoment.z" valueReference="3098" causality="output" variability="continuous" initial="calculated" description="Internal moment at station span50, about its material axis 3 (axis 1: torsion)"><Real unit="N.m" displayUnit="kN.m"/></ScalarVariable>
    <!-- 146 --><ScalarVariable name="span75.position.x" valueReference="3100" causality="output" variability="continuous" initial="calculated" description="Span75 station position, global x"><Real unit="m" displayUnit="mm"/></ScalarVariable>
    <!-- 147 --><ScalarVariable name="span75.position.y" valueReference="3101" causality="output" variability="continuous" initial="calculated" description="Span75 station position, global y"><Real unit="m" displayUnit="mm"/></ScalarVariable>
    <!-- 148 --><ScalarVariable name="span75.position.z" valueReference="3102" causality="output" variability="continuous" initial="calculated" description="Span75 station position, global z"><Real unit="m" displayUnit="mm"/></ScalarVariable>
    <!-- 149 --><ScalarVariable name="span75.orientation.w" valueReference="3103" causality="output" variability="continuous" initial="calculated" description="Span75 station orientation: unit quaternion (section frame to global), scalar part"><Real/></ScalarVariable>
    <!-- 150 --><ScalarVariable name="span75.orientation.x" valueReference="3104" causality="output" variability="continuous" initial="calculated" description="Span75 station orientation quaternion, x part"><Real/></ScalarVariable>
    <!-- 151 --><ScalarVariable name="span75.orientation.y" valueReference="3105" causality="output" variability="continuous" initial="calculated" description="Span75 station orientation quaternion, y part"><Real/></ScalarVariable>
    <!-- 152 --><ScalarVariable name="span75.orientation.z" valueReference="3106" causality="output" variability="continuous" initial="calculated" description="Span75 station orientation quaternion, z part"><Real/></ScalarVariable>
    <!-- 153 --><ScalarVariable name="span75.localForce.x" valueReference="3107" causality="output" variability="continuous" initial="calculated" description="Internal force at station span75, along its material axis 1 (axis 1: axial force)"><Real unit="N" displayUnit="kN"/></ScalarVariable>
    <!-- 154 --><ScalarVariable name="span75.localForce.y" valueReference="3108" causality="output" variability="continuous" initial="calculated" description="Internal force at station span75, along its material axis 2 (axis 1: axial force)"><Real unit="N" displayUnit="kN"/></ScalarVariable>
    <!-- 155 --><ScalarVariable name="span75.localForce.z" valueReference="3109" causality="output" variability="continuous" initial="calculated" description="Internal force at station span75, along its material axis 3 (axis 1: axial force)"><Real unit="N" displayUnit="kN"/></ScalarVariable>
    <!-- 156 --><ScalarVariable name="span75.localMoment.x" valueReference="3110" causality="output" variability="continuous" initial="calculated" description="Internal moment at station span75, about its material axis 1 (axis 1: torsion)"><Real unit="N.m" displayUnit="kN.m"/></ScalarVariable>
    <!-- 157 --><ScalarVariable name="span75.localMoment.y" valueReference="3111" causality="output" variability="continuous" initial="calculated" description="Internal moment at station span75, about its material axis 2 (axis 1: torsion)"><Real unit="N.m" displayUnit="kN.m"/></ScalarVariable>
    <!-- 158 --><ScalarVariable name="span75.localMoment.z" valueReference="3112" causality="output" variability="continuous" initial="calculated" description="Internal moment at station span75, about its material axis 3 (axis 1: torsion)"><Real unit="N.m" displayUnit="kN.m"/></ScalarVariable>
    <!-- 159 --><ScalarVariable name="energy.kinetic" valueReference="3120" causality="output" variability="continuous" initial="calculated" description="Kinetic energy of the whole beam"><Real unit="J"/></ScalarVariable>
    <!-- 160 --><ScalarVariable name="energy.strain" valueReference="3121" causality="output" variability="continuous" initial="calculated" description="Elastic strain energy of the whole beam"><Real unit="J"/></ScalarVariable>
    <!-- 161 --><ScalarVariable name="solver.iterations" valueReference="3130" causality="output" variability="discrete" initial="calculated" description="Newton iterations of the last fmi2DoStep, summed over its internal steps (0 after initialisation)"><Integer/></ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies=""/>
      <Unknown index="84" dependencies=""/>
      <Unknown index="85" dependencies=""/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies=""/>
      <Unknown index="88" dependencies=""/>
      <Unknown index="89" dependencies=""/>
      <Unknown index="90" dependencies=""/>
      <Unknown index="91" dependencies=""/>
      <Unknown index="92" dependencies=""/>
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies=""/>
      <Unknown index="99" dependencies=""/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies=""/>
      <Unknown index="104" dependencies=""/>
      <Unknown index="105" dependencies=""/>
      <Unknown index="106" dependencies=""/>
      <Unknown index="107" dependencies=""/>
      <Unknown index="108" dependencies=""/>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="111" dependencies=""/>
      <Unknown index="112" dependencies=""/>
      <Unknown index="113" dependencies=""/>
      <Unknown index="114" dependencies=""/>
      <Unknown index="115" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies=""/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies=""/>
      <Unknown index="127" dependencies=""/>
      <Unknown index="128" dependencies=""/>
      <Unknown index="129" dependencies=""/>
      <Unknown index="130" dependencies=""/>
      <Unknown index="131" dependencies=""/>
      <Unknown index="132" dependencies=""/>
      <Unknown index="133" dependencies=""/>
      <Unknown index="134" dependencies=""/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="137" dependencies=""/>
      <Unknown index="138" dependencies=""/>
      <Unknown index="139" dependencies=""/>
      <Unknown index="140" dependencies=""/>
      <Unknown index="141" dependencies=""/>
      <Unknown index="142" dependencies=""/>
      <Unknown index="143" dependencies=""/>
      <Unknown index="144" dependencies=""/>
      <Unknown index="145" dependencies=""/>
      <Unknown index="146" dependencies=""/>
      <Unknown index="147" dependencies=""/>
      <Unknown index="148" dependencies=""/>
      <Unknown index="149" dependencies=""/>
      <Unknown index="150" dependencies=""/>
      <Unknown index="151" dependencies=""/>
      <Unknown index="152" dependencies=""/>
      <Unknown index="153" dependencies=""/>
      <Unknown index="154" dependencies=""/>
      <Unknown index="155" dependencies=""/>
      <Unknown index="156" dependencies=""/>
      <Unknown index="157" dependencies=""/>
      <Unknown index="158" dependencies=""/>
      <Unknown index="159" dependencies=""/>
      <Unknown index="160" dependencies=""/>
      <Unknown index="161" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <!-- the consistent initial acceleration M a0 = F(t0) - Fint(t0) depends on the load inputs set in initialization mode; every other output at t0 does not -->
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies=""/>
      <Unknown index="84" dependencies=""/>
      <Unknown index="85" dependencies=""/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies=""/>
      <Unknown index="88" dependencies=""/>
      <Unknown index="89" dependencies=""/>
      <Unknown index="90" dependencies=""/>
      <Unknown index="91" dependencies=""/>
      <Unknown index="92" dependencies=""/>
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies=""/>
      <Unknown index="99" dependencies=""/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies=""/>
      <Unknown index="104" dependencies=""/>
      <Unknown index="105" dependencies=""/>
      <Unknown index="106" dependencies=""/>
      <Unknown index="107" dependencies=""/>
      <Unknown index="108" dependencies=""/>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="111" dependencies=""/>
      <Unknown index="112" dependencies=""/>
      <Unknown index="113" dependencies=""/>
      <Unknown index="114" dependencies=""/>
      <Unknown index="115" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies=""/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies=""/>
      <Unknown index="127" dependencies=""/>
      <Unknown index="128" dependencies=""/>
      <Unknown index="129" dependencies=""/>
      <Unknown index="130" dependencies=""/>
      <Unknown index="131" dependencies=""/>
      <Unknown index="132" dependencies=""/>
      <Unknown index="133" dependencies=""/>
      <Unknown index="134" dependencies=""/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="137" dependencies=""/>
      <Unknown index="138" dependencies=""/>
      <Unknown index="139" dependencies=""/>
      <Unknown index="140" dependencies=""/>
      <Unknown index="141" dependencies=""/>
      <Unknown index="142" dependencies=""/>
      <Unknown index="143" dependencies=""/>
      <Unknown index="144" dependencies=""/>
      <Unknown index="145" dependencies=""/>
      <Unknown index="146" dependencies=""/>
      <Unknown index="147" dependencies=""/>
      <Unknown index="148" dependencies=""/>
      <Unknown index="149" dependencies=""/>
      <Unknown index="150" dependencies=""/>
      <Unknown index="151" dependencies=""/>
      <Unknown index="152" dependencies=""/>
      <Unknown index="153" dependencies=""/>
      <Unknown index="154" dependencies=""/>
      <Unknown index="155" dependencies=""/>
      <Unknown index="156" dependencies=""/>
      <Unknown index="157" dependencies=""/>
      <Unknown index="158" dependencies=""/>
      <Unknown index="159" dependencies=""/>
      <Unknown index="160" dependencies=""/>
      <Unknown index="161" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
