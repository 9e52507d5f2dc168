<?xml version="1.0" encoding="UTF-8"?>
<!--
  The FMI 3.0 interface of the quatbeam scene "nrel5mw-blade", generated from scenes/nrel5mw-blade.xml by
  src/fmi/fmi3/model_description.rs. Do not edit: change the scene file and run `cargo xtask interfaces`.
  The FMU computes this same interface from its resources/scene.xml at fmi3InstantiateCoSimulation and
  refuses an instantiationToken that differs (a hash of the interface, the guid of the FMI 2.0 FMU).
-->
<fmiModelDescription
  fmiVersion="3.0"
  modelName="quatbeam.nrel5mw-blade"
  instantiationToken="{7e6fb3c9-3708-99d3-f913-356febb91b8a}"
  description="The NREL 5-MW reference wind turbine blade (61.5 m, 49 stations of 6x6 section matrices from BeamDyn's example blade), root driven (velocity and angular velocity inputs), gravity, distributed line-load inputs at six stations; root reactions, span-station resultants and tip kinematics as outputs."
  author="quatbeam developers"
  version="0.2.0"
  copyright="quatbeam developers"
  license="MIT OR Apache-2.0"
  generationTool="quatbeam scene compiler (scenes/nrel5mw-blade.xml)"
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
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="blade.length" valueReference="1000" description="Undeformed length of segment blade (must be finite and &gt; 0)" causality="parameter" variability="fixed" unit="m" displayUnit="mm" start="61.5" initial="exact"/>
    <Float64 name="origin.x" valueReference="1001" description="Undeformed position of the first node of the beam, global x" causality="parameter" variability="fixed" unit="m" start="0" initial="exact"/>
    <Float64 name="origin.y" valueReference="1002" description="Undeformed position of the first node of the beam, global y" causality="parameter" variability="fixed" unit="m" start="0" initial="exact"/>
    <Float64 name="origin.z" valueReference="1003" description="Undeformed position of the first node of the beam, global z" causality="parameter" variability="fixed" unit="m" start="1" initial="exact"/>
    <Float64 name="frame.w" valueReference="1004" description="Unit quaternion of the beam material frame (material to global; normalised), w part" causality="parameter" variability="fixed" start="0.5" initial="exact"/>
    <Float64 name="frame.x" valueReference="1005" description="Unit quaternion of the beam material frame (material to global; normalised), x part" causality="parameter" variability="fixed" start="-0.5" initial="exact"/>
    <Float64 name="frame.y" valueReference="1006" description="Unit quaternion of the beam material frame (material to global; normalised), y part" causality="parameter" variability="fixed" start="-0.5" initial="exact"/>
    <Float64 name="frame.z" valueReference="1007" description="Unit quaternion of the beam material frame (material to global; normalised), z part" causality="parameter" variability="fixed" start="-0.5" initial="exact"/>
    <Float64 name="gravity.x" valueReference="1010" description="Gravitational acceleration, global x (loads the beam with rhoA g)" causality="parameter" variability="fixed" unit="m/s2" start="0" initial="exact"/>
    <Float64 name="gravity.y" valueReference="1011" description="Gravitational acceleration, global y" causality="parameter" variability="fixed" unit="m/s2" start="-9.8" initial="exact"/>
    <Float64 name="gravity.z" valueReference="1012" description="Gravitational acceleration, global z" causality="parameter" variability="fixed" unit="m/s2" start="0" initial="exact"/>
    <Float64 name="mu1" valueReference="1013" description="Stiffness-proportional damping coefficient of strain component 1 (extension): damping stress mu1 times row 1 of the stiffness times the strain rate (&gt;= 0)" causality="parameter" variability="fixed" unit="s" displayUnit="ms" min="0" start="1e-3" initial="exact"/>
    <Float64 name="mu2" valueReference="1014" description="Stiffness-proportional damping coefficient of strain component 2 (shear along axis 2): damping stress mu2 times row 2 of the stiffness times the strain rate (&gt;= 0)" causality="parameter" variability="fixed" unit="s" displayUnit="ms" min="0" start="1e-3" initial="exact"/>
    <Float64 name="mu3" valueReference="1015" description="Stiffness-proportional damping coefficient of strain component 3 (shear along axis 3): damping stress mu3 times row 3 of the stiffness times the strain rate (&gt;= 0)" causality="parameter" variability="fixed" unit="s" displayUnit="ms" min="0" start="1e-3" initial="exact"/>
    <Float64 name="mu4" valueReference="1016" description="Stiffness-proportional damping coefficient of strain component 4 (torsion): damping stress mu4 times row 4 of the stiffness times the strain rate (&gt;= 0)" causality="parameter" variability="fixed" unit="s" displayUnit="ms" min="0" start="0.0022" initial="exact"/>
    <Float64 name="mu5" valueReference="1017" description="Stiffness-proportional damping coefficient of strain component 5 (bending about axis 2): damping stress mu5 times row 5 of the stiffness times the strain rate (&gt;= 0)" causality="parameter" variability="fixed" unit="s" displayUnit="ms" min="0" start="0.0014" initial="exact"/>
    <Float64 name="mu6" valueReference="1018" description="Stiffness-proportional damping coefficient of strain component 6 (bending about axis 3): damping stress mu6 times row 6 of the stiffness times the strain rate (&gt;= 0)" causality="parameter" variability="fixed" unit="s" displayUnit="ms" min="0" start="0.0022" initial="exact"/>
    <Float64 name="rootSection.at" valueReference="1020" description="Place of the output station rootSection: fraction of the beam's reference length from its start, 0 to 1" causality="parameter" variability="fixed" min="0" max="1" start="0" initial="exact"/>
    <Float64 name="span25.at" valueReference="1030" description="Place of the output station span25: fraction of the beam's reference length from its start, 0 to 1" causality="parameter" variability="fixed" min="0" max="1" start="0.25" initial="exact"/>
    <Float64 name="span50.at" valueReference="1040" description="Place of the output station span50: fraction of the beam's reference length from its start, 0 to 1" causality="parameter" variability="fixed" min="0" max="1" start="0.5" initial="exact"/>
    <Float64 name="span75.at" valueReference="1050" description="Place of the output station span75: fraction of the beam's reference length from its start, 0 to 1" causality="parameter" variability="fixed" min="0" max="1" start="0.75" initial="exact"/>
    <Int32 name="blade.elements" valueReference="1500" description="Number of finite elements on segment blade, from 1 to 10000 (the whole model is also bounded by its memory, docs/reliability.md)" causality="parameter" variability="fixed" min="1" max="10000" start="6" initial="exact"/>
    <Int32 name="order" valueReference="1501" description="Lagrange order of every element, from 1 to 6 (order + 1 nodes per element)" causality="parameter" variability="fixed" min="1" max="6" start="4" initial="exact"/>
    <Int32 name="quadraturePoints" valueReference="1502" description="Gauss-Legendre points per element, from 1 to 10 (order = reduced integration, order + 1 = full)" causality="parameter" variability="fixed" min="1" max="10" start="6" initial="exact"/>
    <Int32 name="scheme" valueReference="1503" description="Time scheme: 0 = energy-conserving midpoint, 1 = beta-gamma (Newmark-type, uses beta and gamma)" causality="parameter" variability="fixed" min="0" max="1" start="0" initial="exact"/>
    <Float64 name="beta" valueReference="1504" description="beta of the beta-gamma scheme (used when scheme = 1; in (0, 1])" causality="parameter" variability="fixed" max="1" start="0.5" initial="exact"/>
    <Float64 name="gamma" valueReference="1505" description="gamma of the beta-gamma scheme (used when scheme = 1; in (0, 1])" causality="parameter" variability="fixed" max="1" start="0.5" initial="exact"/>
    <Float64 name="maxStep" valueReference="1506" description="Largest internal time step (at least 1e-9 s; at most 100000 internal steps per fmi3DoStep). Tunable: a new value set in step mode applies from the next fmi3DoStep on" causality="parameter" variability="tunable" unit="s" displayUnit="ms" min="1e-9" start="0.01" initial="exact"/>
    <Float64 name="tolerance" valueReference="1507" description="Newton convergence tolerance on the relative residual, from 1e-14 to 0.1" causality="parameter" variability="fixed" min="1e-14" max="0.1" start="1e-8" initial="exact"/>
    <Int32 name="maxIterations" valueReference="1508" description="Newton iterations per internal step before the step is halved, from 1 to 1000" causality="parameter" variability="fixed" min="1" max="1000" start="25" initial="exact"/>
    <Float64 name="timeLimit" valueReference="1509" description="Wall-clock limit of one fmi3DoStep (at least 0.001 s): a step still unfinished then answers fmi2Discard with the state of its last completed internal step" causality="parameter" variability="fixed" unit="s" min="1e-3" start="10" initial="exact"/>
    <Boolean name="aero.follower" valueReference="1510" description="true: the line loads aero[k] are given in the material frame at their station and turn with it; false: global frame (dead load)" causality="parameter" variability="fixed" start="false" initial="exact"/>
    <Float64 name="root.velocity.x" valueReference="2000" description="Velocity of the driven support root, global x (prescribed: held over a step, or linear with fmi2SetRealInputDerivatives)" causality="input" variability="continuous" intermediateUpdate="true" unit="m/s" start="0"/>
    <Float64 name="root.velocity.y" valueReference="2001" description="Velocity of the driven support root, global y (prescribed: held over a step, or linear with fmi2SetRealInputDerivatives)" causality="input" variability="continuous" intermediateUpdate="true" unit="m/s" start="0"/>
    <Float64 name="root.velocity.z" valueReference="2002" description="Velocity of the driven support root, global z (prescribed: held over a step, or linear with fmi2SetRealInputDerivatives)" causality="input" variability="continuous" intermediateUpdate="true" unit="m/s" start="0"/>
    <Float64 name="root.angularVelocity.x" valueReference="2003" description="Angular velocity of the driven support root, global x (prescribed: held over a step, or linear with fmi2SetRealInputDerivatives)" causality="input" variability="continuous" intermediateUpdate="true" unit="rad/s" displayUnit="deg/s" start="0"/>
    <Float64 name="root.angularVelocity.y" valueReference="2004" description="Angular velocity of the driven support root, global y (prescribed: held over a step, or linear with fmi2SetRealInputDerivatives)" causality="input" variability="continuous" intermediateUpdate="true" unit="rad/s" displayUnit="deg/s" start="0"/>
    <Float64 name="root.angularVelocity.z" valueReference="2005" description="Angular velocity of the driven support root, global z (prescribed: held over a step, or linear with fmi2SetRealInputDerivatives)" causality="input" variability="continuous" intermediateUpdate="true" unit="rad/s" displayUnit="deg/s" start="0"/>
    <Float64 name="aero[1].force.x" valueReference="2010" description="Line force per length of aero at station 1 (fraction 0 of the beam's length; linear between stations), x component (global, or material axis 1 there if aero.follower)" causality="input" variability="continuous" intermediateUpdate="true" unit="N/m" start="0"/>
    <Float64 name="aero[1].force.y" valueReference="2011" description="Line force per length of aero at station 1 (fraction 0 of the beam's length; linear between stations), y component (global, or material axis 2 there if aero.follower)" causality="input" variability="continuous" intermediateUpdate="true" unit="N/m" start="0"/>
    <Float64 name="aero[1].force.z" valueReference="2012" description="Line force per length of aero at station 1 (fraction 0 of the beam's length; linear between stations), z component (global, or material axis 3 there if aero.follower)" causality="input" variability="continuous" intermediateUpdate="true" unit="N/m" start="0"/>
    <Float64 name="aero[1].moment.x" valueReference="2013" description="Line moment per length of aero at station 1 (fraction 0 of the beam's length; linear between stations), x component (global, or material axis 1 there if aero.follower)" causality="input" variability="continuous" intermediateUpdate="true" unit="N.m/m" start="0"/>
    <Float64 name="aero[1].moment.y" valueReference="2014" description="Line moment per length of aero at station 1 (fraction 0 of the beam's length; linear between stations), y component (global, or material axis 2 there if aero.follower)" causality="input" variability="continuous" intermediateUpdate="true" unit="N.m/m" start="0"/>
    <Float64 name="aero[1].moment.z" valueReference="2015" description="Line moment per length of aero at station 1 (fraction 0 of the beam's length; linear between stations), z component (global, or material axis 3 there if aero.follower)" causality="input" variability="continuous" intermediateUpdate="true" unit="N.m/m" start="0"/>
    <Float64 name="aero[2].force.x" valueReference="2016" description="Line force per length of aero at station 2 (fraction 0.2 of the beam's length; linear between stations), x component (global, or material axis 1 there if aero.follower)" causality="input" variability="continuous" intermediateUpdate="true" unit="N/m" start="0"/>
    <Float64 name="aero[2].force.y" valueReference="2017" description="Line force per length of aero at station 2 (fraction 0.2 of the beam's length; linear between stations), y component (global, or material axis 2 there if aero.follower)" causality="input" variability="continuous" intermediateUpdate="true" unit="N/m" start="0"/>
    <Float64 name="aero[2].force.z" valueReference="2018" description="Line force per length of aero at station 2 (fraction 0.2 of the beam's length; linear between stations), z component (global, or material axis 3 there if aero.follower)" causality="input" variability="continuous" intermediateUpdate="true" unit="N/m" start="0"/>
    <Float64 name="aero[2].moment.x" valueReference="2019" description="Line moment per length of aero at station 2 (fraction 0.2 of the beam's length; linear between stations), x component (global, or material axis 1 there if aero.follower)" causality="input" variability="continuous" intermediateUpdate="true" unit="N.m/m" start="0"/>
    <Float64 name="aero[2].moment.y" valueReference="2020" description="Line moment per length of aero at station 2 (fraction 0.2 of the beam's length; linear between stations), y component (global, or material axis 2 there if aero.follower)" causality="input" variability="continuous" intermediateUpdate="true" unit="N.m/m" start="0"/>
    <Float64 name="aero[2].moment.z" valueReference="2021" description="Line moment per length of aero at station 2 (fraction 0.2 of the beam's length; linear between stations), z component (global, or material axis 3 there if aero.follower)" causality="input" variability="continuous" intermediateUpdate="true" unit="N.m/m" start="0"/>
    <Float64 name="aero[3].force.x" valueReference="2022" description="Line force per length of aero at station 3 (fraction 0.4 of the beam's length; linear between stations), x component (global, or material axis 1 there if aero.follower)" causality="input" variability="continuous" intermediateUpdate="true" unit="N/m" start="0"/>
    <Float64 name="aero[3].force.y" valueReference="2023" description="Line force per length of aero at station 3 (fraction 0.4 of the beam's length; linear between stations), y component (global, or material axis 2 there if aero.follower)" causality="input" variability="continuous" intermediateUpdate="true" unit="N/m" start="0"/>
    <Float64 name="aero[3].force.z" valueReference="2024" description="Line force per length of aero at station 3 (fraction 0.4 of the beam's length; linear between stations), z component (global, or material axis 3 there if aero.follower)" causality="input" variability="continuous" intermediateUpdate="true" unit="N/m" start="0"/>
    <Float64 name="aero[3].moment.x" valueReference="2025" description="Line moment per length of aero at station 3 (fraction 0.4 of the beam's length; linear between stations), x component (global, or material axis 1 there if aero.follower)" causality="input" variability="continuous" intermediateUpdate="true" unit="N.m/m" start="0"/>
    <Float64 name="aero[3].moment.y" valueReference="2026" description="Line moment per length of aero at station 3 (fraction 0.4 of the beam's length; linear between stations), y component (global, or material axis 2 there if aero.follower)" causality="input" variability="continuous" intermediateUpdate="true" unit="N.m/m" start="0"/>
    <Float64 name="aero[3].moment.z" valueReference="2027" description="Line moment per length of aero at station 3 (fraction 0.4 of the beam's length; linear between stations), z component (global, or material axis 3 there if aero.follower)" causality="input" variability="continuous" intermediateUpdate="true" unit="N.m/m" start="0"/>
    <Float64 name="aero[4].force.x" valueReference="2028" description="Line force per length of aero at station 4 (fraction 0.6 of the beam's length; linear between stations), x component (global, or material axis 1 there if aero.follower)" causality="input" variability="continuous" intermediateUpdate="true" unit="N/m" start="0"/>
    <Float64 name="aero[4].force.y" valueReference="2029" description="Line force per length of aero at station 4 (fraction 0.6 of the beam's length; linear between stations), y component (global, or material axis 2 there if aero.follower)" causality="input" variability="continuous" intermediateUpdate="true" unit="N/m" start="0"/>
    <Float64 name="aero[4].force.z" valueReference="2030" description="Line force per length of aero at station 4 (fraction 0.6 of the beam's length; linear between stations), z component (global, or material axis 3 there if aero.follower)" causality="input" variability="continuous" intermediateUpdate="true" unit="N/m" start="0"/>
    <Float64 name="aero[4].moment.x" valueReference="2031" description="Line moment per length of aero at station 4 (fraction 0.6 of the beam's length; linear between stations), x component (global, or material axis 1 there if aero.follower)" causality="input" variability="continuous" intermediateUpdate="true" unit="N.m/m" start="0"/>
    <Float64 name="aero[4].moment.y" valueReference="2032" description="Line moment per length of aero at station 4 (fraction 0.6 of the beam's length; linear between stations), y component (global, or material axis 2 there if aero.follower)" causality="input" variability="continuous" intermediateUpdate="true" unit="N.m/m" start="0"/>
    <Float64 name="aero[4].moment.z" valueReference="2033" description="Line moment per length of aero at station 4 (fraction 0.6 of the beam's length; linear between stations), z component (global, or material axis 3 there if aero.follower)" causality="input" variability="continuous" intermediateUpdate="true" unit="N.m/m" start="0"/>
    <Float64 name="aero[5].force.x" valueReference="2034" description="Line force per length of aero at station 5 (fraction 0.8 of the beam's length; linear between stations), x component (global, or material axis 1 there if aero.follower)" causality="input" variability="continuous" intermediateUpdate="true" unit="N/m" start="0"/>
    <Float64 name="aero[5].force.y" valueReference="2035" description="Line force per length of aero at station 5 (fraction 0.8 of the beam's length; linear between stations), y component (global, or material axis 2 there if aero.follower)" causality="input" variability="continuous" intermediateUpdate="true" unit="N/m" start="0"/>
    <Float64 name="aero[5].force.z" valueReference="2036" description="Line force per length of aero at station 5 (fraction 0.8 of the beam's length; linear between stations), z component (global, or material axis 3 there if aero.follower)" causality="input" variability="continuous" intermediateUpdate="true" unit="N/m" start="0"/>
    <Float64 name="aero[5].moment.x" valueReference="2037" description="Line moment per length of aero at station 5 (fraction 0.8 of the beam's length; linear between stations), x component (global, or material axis 1 there if aero.follower)" causality="input" variability="continuous" intermediateUpdate="true" unit="N.m/m" start="0"/>
    <Float64 name="aero[5].moment.y" valueReference="2038" description="Line moment per length of aero at station 5 (fraction 0.8 of the beam's length; linear between stations), y component (global, or material axis 2 there if aero.follower)" causality="input" variability="continuous" intermediateUpdate="true" unit="N.m/m" start="0"/>
    <Float64 name="aero[5].moment.z" valueReference="2039" description="Line moment per length of aero at station 5 (fraction 0.8 of the beam's length; linear between stations), z component (global, or material axis 3 there if aero.follower)" causality="input" variability="continuous" intermediateUpdate="true" unit="N.m/m" start="0"/>
    <Float64 name="aero[6].force.x" valueReference="2040" description="Line force per length of aero at station 6 (fraction 1 of the beam's length; linear between stations), x component (global, or material axis 1 there if aero.follower)" causality="input" variability="continuous" intermediateUpdate="true" unit="N/m" start="0"/>
    <Float64 name="aero[6].force.y" valueReference="2041" description="Line force per length of aero at station 6 (fraction 1 of the beam's length; linear between stations), y component (global, or material axis 2 there if aero.follower)" causality="input" variability="continuous" intermediateUpdate="true" unit="N/m" start="0"/>
    <Float64 name="aero[6].force.z" valueReference="2042" description="Line force per length of aero at station 6 (fraction 1 of the beam's length; linear between stations), z component (global, or material axis 3 there if aero.follower)" causality="input" variability="continuous" intermediateUpdate="true" unit="N/m" start="0"/>
    <Float64 name="aero[6].moment.x" valueReference="2043" description="Line moment per length of aero at station 6 (fraction 1 of the beam's length; linear between stations), x component (global, or material axis 1 there if aero.follower)" causality="input" variability="continuous" intermediateUpdate="true" unit="N.m/m" start="0"/>
    <Float64 name="aero[6].moment.y" valueReference="2044" description="Line moment per length of aero at station 6 (fraction 1 of the beam's length; linear between stations), y component (global, or material axis 2 there if aero.follower)" causality="input" variability="continuous" intermediateUpdate="true" unit="N.m/m" start="0"/>
    <Float64 name="aero[6].moment.z" valueReference="2045" description="Line moment per length of aero at station 6 (fraction 1 of the beam's length; linear between stations), z component (global, or material axis 3 there if aero.follower)" causality="input" variability="continuous" intermediateUpdate="true" unit="N.m/m" start="0"/>
    <Float64 name="root.position.x" valueReference="3000" description="Root position, global x" causality="output" variability="continuous" intermediateUpdate="true" unit="m" displayUnit="mm" initial="calculated"/>
    <Float64 name="root.position.y" valueReference="3001" description="Root position, global y" causality="output" variability="continuous" intermediateUpdate="true" unit="m" displayUnit="mm" initial="calculated"/>
    <Float64 name="root.position.z" valueReference="3002" description="Root position, global z" causality="output" variability="continuous" intermediateUpdate="true" unit="m" displayUnit="mm" initial="calculated"/>
    <Float64 name="root.orientation.w" valueReference="3003" description="Root orientation: unit quaternion (material to global), scalar part" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
    <Float64 name="root.orientation.x" valueReference="3004" description="Root orientation quaternion, x part" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
    <Float64 name="root.orientation.y" valueReference="3005" description="Root orientation quaternion, y part" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
    <Float64 name="root.orientation.z" valueReference="3006" description="Root orientation quaternion, z part" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
    <Float64 name="root.force.x" valueReference="3007" description="Force the beam exerts on its root support, global x" causality="output" variability="continuous" intermediateUpdate="true" unit="N" displayUnit="kN" initial="calculated"/>
    <Float64 name="root.force.y" valueReference="3008" description="Force the beam exerts on its root support, global y" causality="output" variability="continuous" intermediateUpdate="true" unit="N" displayUnit="kN" initial="calculated"/>
    <Float64 name="root.force.z" valueReference="3009" description="Force the beam exerts on its root support, global z" causality="output" variability="continuous" intermediateUpdate="true" unit="N" displayUnit="kN" initial="calculated"/>
    <Float64 name="root.moment.x" valueReference="3010" description="Moment the beam exerts on its root support, about the root point, global x" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m" initial="calculated"/>
    <Float64 name="root.moment.y" valueReference="3011" description="Moment the beam exerts on its root support, about the root point, global y" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m" initial="calculated"/>
    <Float64 name="root.moment.z" valueReference="3012" description="Moment the beam exerts on its root support, about the root point, global z" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m" initial="calculated"/>
    <Float64 name="tip.position.x" valueReference="3020" description="Tip position, global x" causality="output" variability="continuous" intermediateUpdate="true" unit="m" displayUnit="mm" initial="calculated"/>
    <Float64 name="tip.position.y" valueReference="3021" description="Tip position, global y" causality="output" variability="continuous" intermediateUpdate="true" unit="m" displayUnit="mm" initial="calculated"/>
    <Float64 name="tip.position.z" valueReference="3022" description="Tip position, global z" causality="output" variability="continuous" intermediateUpdate="true" unit="m" displayUnit="mm" initial="calculated"/>
    <Float64 name="tip.velocity.x" valueReference="3023" description="Tip velocity, global x" causality="output" variability="continuous" intermediateUpdate="true" unit="m/s" initial="calculated"/>
    <Float64 name="tip.velocity.y" valueReference="3024" description="Tip velocity, global y" causality="output" variability="continuous" intermediateUpdate="true" unit="m/s" initial="calculated"/>
    <Float64 name="tip.velocity.z" valueReference="3025" description="Tip velocity, global z" causality="output" variability="continuous" intermediateUpdate="true" unit="m/s" initial="calculated"/>
    <Float64 name="tip.orientation.w" valueReference="3026" description="Tip orientation: unit quaternion (material to global), scalar part" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
    <Float64 name="tip.orientation.x" valueReference="3027" description="Tip orientation quaternion, x part" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
    <Float64 name="tip.orientation.y" valueReference="3028" description="Tip orientation quaternion, y part" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
    <Float64 name="tip.orientation.z" valueReference="3029" description="Tip orientation quaternion, z part" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
    <Float64 name="tip.angularVelocity.x" valueReference="3030" description="Tip angular velocity, global x" causality="output" variability="continuous" intermediateUpdate="true" unit="rad/s" displayUnit="deg/s" initial="calculated"/>
    <Float64 name="tip.angularVelocity.y" valueReference="3031" description="Tip angular velocity, global y" causality="output" variability="continuous" intermediateUpdate="true" unit="rad/s" displayUnit="deg/s" initial="calculated"/>
    <Float64 name="tip.angularVelocity.z" valueReference="3032" description="Tip angular velocity, global z" causality="output" variability="continuous" intermediateUpdate="true" unit="rad/s" displayUnit="deg/s" initial="calculated"/>
    <Float64 name="rootSection.force.x" valueReference="3040" description="Internal force at station rootSection (of the part of the beam beyond the station on the part before it), global x" causality="output" variability="continuous" intermediateUpdate="true" unit="N" displayUnit="kN" initial="calculated"/>
    <Float64 name="rootSection.force.y" valueReference="3041" description="Internal force at station rootSection (of the part of the beam beyond the station on the part before it), global y" causality="output" variability="continuous" intermediateUpdate="true" unit="N" displayUnit="kN" initial="calculated"/>
    <Float64 name="rootSection.force.z" valueReference="3042" description="Internal force at station rootSection (of the part of the beam beyond the station on the part before it), global z" causality="output" variability="continuous" intermediateUpdate="true" unit="N" displayUnit="kN" initial="calculated"/>
    <Float64 name="rootSection.moment.x" valueReference="3043" description="Internal moment at station rootSection (of the part of the beam beyond the station on the part before it, about the station point), global x" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m" displayUnit="kN.m" initial="calculated"/>
    <Float64 name="rootSection.moment.y" valueReference="3044" description="Internal moment at station rootSection (of the part of the beam beyond the station on the part before it, about the station point), global y" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m" displayUnit="kN.m" initial="calculated"/>
    <Float64 name="rootSection.moment.z" valueReference="3045" description="Internal moment at station rootSection (of the part of the beam beyond the station on the part before it, about the station point), global z" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m" displayUnit="kN.m" initial="calculated"/>
    <Float64 name="rootSection.localForce.x" valueReference="3046" description="Internal force at station rootSection, along its material axis 1 (axis 1: axial force)" causality="output" variability="continuous" intermediateUpdate="true" unit="N" displayUnit="kN" initial="calculated"/>
    <Float64 name="rootSection.localForce.y" valueReference="3047" description="Internal force at station rootSection, along its material axis 2 (axis 1: axial force)" causality="output" variability="continuous" intermediateUpdate="true" unit="N" displayUnit="kN" initial="calculated"/>
    <Float64 name="rootSection.localForce.z" valueReference="3048" description="Internal force at station rootSection, along its material axis 3 (axis 1: axial force)" causality="output" variability="continuous" intermediateUpdate="true" unit="N" displayUnit="kN" initial="calculated"/>
    <Float64 name="rootSection.localMoment.x" valueReference="3049" description="Internal moment at station rootSection, about its material axis 1 (axis 1: torsion)" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m" displayUnit="kN.m" initial="calculated"/>
    <Float64 name="rootSection.localMoment.y" valueReference="3050" description="Internal moment at station rootSection, about its material axis 2 (axis 1: torsion)" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m" displayUnit="kN.m" initial="calculated"/>
    <Float64 name="rootSection.localMoment.z" valueReference="3051" description="Internal moment at station rootSection, about its material axis 3 (axis 1: torsion)" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m" displayUnit="kN.m" initial="calculated"/>
    <Float64 name="span25.position.x" valueReference="3060" description="Span25 station position, global x" causality="output" variability="continuous" intermediateUpdate="true" unit="m" displayUnit="mm" initial="calculated"/>
    <Float64 name="span25.position.y" valueReference="3061" description="Span25 station position, global y" causality="output" variability="continuous" intermediateUpdate="true" unit="m" displayUnit="mm" initial="calculated"/>
    <Float64 name="span25.position.z" valueReference="3062" description="Span25 station position, global z" causality="output" variability="continuous" intermediateUpdate="true" unit="m" displayUnit="mm" initial="calculated"/>
    <Float64 name="span25.orientation.w" valueReference="3063" description="Span25 station orientation: unit quaternion (section frame to global), scalar part" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
    <Float64 name="span25.orientation.x" valueReference="3064" description="Span25 station orientation quaternion, x part" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
    <Float64 name="span25.orientation.y" valueReference="3065" description="Span25 station orientation quaternion, y part" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
    <Float64 name="span25.orientation.z" valueReference="3066" description="Span25 station orientation quaternion, z part" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
    <Float64 name="span25.localForce.x" valueReference="3067" description="Internal force at station span25, along its material axis 1 (axis 1: axial force)" causality="output" variability="continuous" intermediateUpdate="true" unit="N" displayUnit="kN" initial="calculated"/>
    <Float64 name="span25.localForce.y" valueReference="3068" description="Internal force at station span25, along its material axis 2 (axis 1: axial force)" causality="output" variability="continuous" intermediateUpdate="true" unit="N" displayUnit="kN" initial="calculated"/>
    <Float64 name="span25.localForce.z" valueReference="3069" description="Internal force at station span25, along its material axis 3 (axis 1: axial force)" causality="output" variability="continuous" intermediateUpdate="true" unit="N" displayUnit="kN" initial="calculated"/>
    <Float64 name="span25.localMoment.x" valueReference="3070" description="Internal moment at station span25, about its material axis 1 (axis 1: torsion)" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m" displayUnit="kN.m" initial="calculated"/>
    <Float64 name="span25.localMoment.y" valueReference="3071" description="Internal moment at station span25, about its material axis 2 (axis 1: torsion)" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m" displayUnit="kN.m" initial="calculated"/>
    <Float64 name="span25.localMoment.z" valueReference="3072" description="Internal moment at station span25, about its material axis 3 (axis 1: torsion)" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m" displayUnit="kN.m" initial="calculated"/>
    <Float64 name="span50.position.x" valueReference="3080" description="Span50 station position, global x" causality="output" variability="continuous" intermediateUpdate="true" unit="m" displayUnit="mm" initial="calculated"/>
    <Float64 name="span50.position.y" valueReference="3081" description="Span50 station position, global y" causality="output" variability="continuous" intermediateUpdate="true" unit="m" displayUnit="mm" initial="calculated"/>
    <Float64 name="span50.position.z" valueReference="3082" description="Span50 station position, global z" causality="output" variability="continuous" intermediateUpdate="true" unit="m" displayUnit="mm" initial="calculated"/>
    <Float64 name="span50.orientation.w" valueReference="3083" description="Span50 station orientation: unit quaternion (section frame to global), scalar part" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
    <Float64 name="span50.orientation.x" valueReference="3084" description="Span50 station orientation quaternion, x part" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
    <Float64 name="span50.orientation.y" valueReference="3085" description="Span50 station orientation quaternion, y part" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
    <Float64 name="span50.orientation.z" valueReference="3086" description="Span50 station orientation quaternion, z part" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
    <Float64 name="span50.velocity.x" valueReference="3087" description="Span50 station velocity, global x" causality="output" variability="continuous" intermediateUpdate="true" unit="m/s" initial="calculated"/>
    <Float64 name="span50.velocity.y" valueReference="3088" description="Span50 station velocity, global y" causality="output" variability="continuous" intermediateUpdate="true" unit="m/s" initial="calculated"/>
    <Float64 name="span50.velocity.z" valueReference="3089" description="Span50 station velocity, global z" causality="output" variability="continuous" intermediateUpdate="true" unit="m/s" initial="calculated"/>
    <Float64 name="span50.angularVelocity.x" valueReference="3090" description="Span50 station angular velocity, global x" causality="output" variability="continuous" intermediateUpdate="true" unit="rad/s" displayUnit="deg/s" initial="calculated"/>
    <Float64 name="span50.angularVelocity.y" valueReference="3091" description="Span50 station angular velocity, global y" causality="output" variability="continuous" intermediateUpdate="true" unit="rad/s" displayUnit="deg/s" initial="calculated"/>
    <Float64 name="span50.angularVelocity.z" valueReference="3092" description="Span50 station angular velocity, global z" causality="output" variability="continuous" intermediateUpdate="true" unit="rad/s" displayUnit="deg/s" initial="calculated"/>
    <Float64 name="span50.localForce.x" valueReference="3093" description="Internal force at station span50, along its material axis 1 (axis 1: axial force)" causality="output" variability="continuous" intermediateUpdate="true" unit="N" displayUnit="kN" initial="calculated"/>
    <Float64 name="span50.localForce.y" valueReference="3094" description="Internal force at station span50, along its material axis 2 (axis 1: axial force)" causality="output" variability="continuous" intermediateUpdate="true" unit="N" displayUnit="kN" initial="calculated"/>
    <Float64 name="span50.localForce.z" valueReference="3095" description="Internal force at station span50, along its material axis 3 (axis 1: axial force)" causality="output" variability="continuous" intermediateUpdate="true" unit="N" displayUnit="kN" initial="calculated"/>
    <Float64 name="span50.localMoment.x" valueReference="3096" description="Internal moment at station span50, about its material axis 1 (axis 1: torsion)" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m" displayUnit="kN.m" initial="calculated"/>
    <Float64 name="span50.localMoment.y" valueReference="3097" description="Internal moment at station span50, about its material axis 2 (axis 1: torsion)" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m" displayUnit="kN.m" initial="calculated"/>
    <Float64 name="span50.localMoment.z" valueReference="3098" description="Internal moment at station span50, about its material axis 3 (axis 1: torsion)" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m" displayUnit="kN.m" initial="calculated"/>
    <Float64 name="span75.position.x" valueReference="3100" description="Span75 station position, global x" causality="output" variability="continuous" intermediateUpdate="true" unit="m" displayUnit="mm" initial="calculated"/>
    <Float64 name="span75.position.y" valueReference="3101" description="Span75 station position, global y" causality="output" variability="continuous" intermediateUpdate="true" unit="m" displayUnit="mm" initial="calculated"/>
    <Float64 name="span75.position.z" valueReference="3102" description="Span75 station position, global z" causality="output" variability="continuous" intermediateUpdate="true" unit="m" displayUnit="mm" initial="calculated"/>
    <Float64 name="span75.orientation.w" valueReference="3103" description="Span75 station orientation: unit quaternion (section frame to global), scalar part" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
    <Float64 name="span75.orientation.x" valueReference="3104" description="Span75 station orientation quaternion, x part" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
    <Float64 name="span75.orientation.y" valueReference="3105" description="Span75 station orientation quaternion, y part" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
    <Float64 name="span75.orientation.z" valueReference="3106" description="Span75 station orientation quaternion, z part" causality="output" variability="continuous" intermediateUpdate="true" initial="calculated"/>
    <Float64 name="span75.localForce.x" valueReference="3107" description="Internal force at station span75, along its material axis 1 (axis 1: axial force)" causality="output" variability="continuous" intermediateUpdate="true" unit="N" displayUnit="kN" initial="calculated"/>
    <Float64 name="span75.localForce.y" valueReference="3108" description="Internal force at station span75, along its material axis 2 (axis 1: axial force)" causality="output" variability="continuous" intermediateUpdate="true" unit="N" displayUnit="kN" initial="calculated"/>
    <Float64 name="span75.localForce.z" valueReference="3109" description="Internal force at station span75, along its material axis 3 (axis 1: axial force)" causality="output" variability="continuous" intermediateUpdate="true" unit="N" displayUnit="kN" initial="calculated"/>
    <Float64 name="span75.localMoment.x" valueReference="3110" description="Internal moment at station span75, about its material axis 1 (axis 1: torsion)" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m" displayUnit="kN.m" initial="calculated"/>
    <Float64 name="span75.localMoment.y" valueReference="3111" description="Internal moment at station span75, about its material axis 2 (axis 1: torsion)" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m" displayUnit="kN.m" initial="calculated"/>
    <Float64 name="span75.localMoment.z" valueReference="3112" description="Internal moment at station span75, about its material axis 3 (axis 1: torsion)" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m" displayUnit="kN.m" initial="calculated"/>
    <Float64 name="energy.kinetic" valueReference="3120" description="Kinetic energy of the whole beam" causality="output" variability="continuous" intermediateUpdate="true" unit="J" initial="calculated"/>
    <Float64 name="energy.strain" valueReference="3121" description="Elastic strain energy of the whole beam" causality="output" variability="continuous" intermediateUpdate="true" unit="J" initial="calculated"/>
    <Int32 name="solver.iterations" valueReference="3130" description="Newton iterations of the last fmi3DoStep, summed over its internal steps (0 after initialisation)" causality="output" variability="discrete" initial="calculated"/>
  </ModelVariables>

  <ModelStructure>
    <Output valueReference="3000" dependencies=""/>
    <Output valueReference="3001" dependencies=""/>
    <Output valueReference="3002" dependencies=""/>
    <Output valueReference="3003" dependencies=""/>
    <Output valueReference="3004" dependencies=""/>
    <Output valueReference="3005" dependencies=""/>
    <Output valueReference="3006" dependencies=""/>
    <Output valueReference="3007" dependencies=""/>
    <Output valueReference="3008" dependencies=""/>
    <Output valueReference="3009" dependencies=""/>
    <Output valueReference="3010" dependencies=""/>
    <Output valueReference="3011" dependencies=""/>
    <Output valueReference="3012" dependencies=""/>
    <Output valueReference="3020" dependencies=""/>
    <Output valueReference="3021" dependencies=""/>
    <Output valueReference="3022" dependencies=""/>
    <Output valueReference="3023" dependencies=""/>
    <Output valueReference="3024" dependencies=""/>
    <Output valueReference="3025" dependencies=""/>
    <Output valueReference="3026" dependencies=""/>
    <Output valueReference="3027" dependencies=""/>
    <Output valueReference="3028" dependencies=""/>
    <Output valueReference="3029" dependencies=""/>
    <Output valueReference="3030" dependencies=""/>
    <Output valueReference="3031" dependencies=""/>
    <Output valueReference="3032" dependencies=""/>
    <Output valueReference="3040" dependencies=""/>
    <Output valueReference="3041" dependencies=""/>
    <Output valueReference="3042" dependencies=""/>
    <Output valueReference="3043" dependencies=""/>
    <Output valueReference="3044" dependencies=""/>
    <Output valueReference="3045" dependencies=""/>
    <Output valueReference="3046" dependencies=""/>
    <Output valueReference="3047" dependencies=""/>
    <Output valueReference="3048" dependencies=""/>
    <Output valueReference="3049" dependencies=""/>
    <Output valueReference="3050" dependencies=""/>
    <Output valueReference="3051" dependencies=""/>
    <Output valueReference="3060" dependencies=""/>
    <Output valueReference="3061" dependencies=""/>
    <Output valueReference="3062" dependencies=""/>
    <Output valueReference="3063" dependencies=""/>
    <Output valueReference="3064" dependencies=""/>
    <Output valueReference="3065" dependencies=""/>
    <Output valueReference="3066" dependencies=""/>
    <Output valueReference="3067" dependencies=""/>
    <Output valueReference="3068" dependencies=""/>
    <Output valueReference="3069" dependencies=""/>
    <Output valueReference="3070" dependencies=""/>
    <Output valueReference="3071" dependencies=""/>
    <Output valueReference="3072" dependencies=""/>
    <Output valueReference="3080" dependencies=""/>
    <Output valueReference="3081" dependencies=""/>
    <Output valueReference="3082" dependencies=""/>
    <Output valueReference="3083" dependencies=""/>
    <Output valueReference="3084" dependencies=""/>
    <Output valueReference="3085" dependencies=""/>
    <Output valueReference="3086" dependencies=""/>
    <Output valueReference="3087" dependencies=""/>
    <Output valueReference="3088" dependencies=""/>
    <Output valueReference="3089" dependencies=""/>
    <Output valueReference="3090" dependencies=""/>
    <Output valueReference="3091" dependencies=""/>
    <Output valueReference="3092" dependencies=""/>
    <Output valueReference="3093" dependencies=""/>
    <Output valueReference="3094" dependencies=""/>
    <Output valueReference="3095" dependencies=""/>
    <Output valueReference="3096" dependencies=""/>
    <Output valueReference="3097" dependencies=""/>
    <Output valueReference="3098" dependencies=""/>
    <Output valueReference="3100" dependencies=""/>
    <Output valueReference="3101" dependencies=""/>
    <Output valueReference="3102" dependencies=""/>
    <Output valueReference="3103" dependencies=""/>
    <Output valueReference="3104" dependencies=""/>
    <Output valueReference="3105" dependencies=""/>
    <Output valueReference="3106" dependencies=""/>
    <Output valueReference="3107" dependencies=""/>
    <Output valueReference="3108" dependencies=""/>
    <Output valueReference="3109" dependencies=""/>
    <Output valueReference="3110" dependencies=""/>
    <Output valueReference="3111" dependencies=""/>
    <Output valueReference="3112" dependencies=""/>
    <Output valueReference="3120" dependencies=""/>
    <Output valueReference="3121" dependencies=""/>
    <Output valueReference="3130" dependencies=""/>
    <!-- the consistent initial acceleration M a0 = F(t0) - Fint(t0) depends on the load inputs set in initialization mode; every other output at t0 does not -->
    <InitialUnknown valueReference="3000" dependencies=""/>
    <InitialUnknown valueReference="3001" dependencies=""/>
    <InitialUnknown valueReference="3002" dependencies=""/>
    <InitialUnknown valueReference="3003" dependencies=""/>
    <InitialUnknown valueReference="3004" dependencies=""/>
    <InitialUnknown valueReference="3005" dependencies=""/>
    <InitialUnknown valueReference="3006" dependencies=""/>
    <InitialUnknown valueReference="3007" dependencies=""/>
    <InitialUnknown valueReference="3008" dependencies=""/>
    <InitialUnknown valueReference="3009" dependencies=""/>
    <InitialUnknown valueReference="3010" dependencies=""/>
    <InitialUnknown valueReference="3011" dependencies=""/>
    <InitialUnknown valueReference="3012" dependencies=""/>
    <InitialUnknown valueReference="3020" dependencies=""/>
    <InitialUnknown valueReference="3021" dependencies=""/>
    <InitialUnknown valueReference="3022" dependencies=""/>
    <InitialUnknown valueReference="3023" dependencies=""/>
    <InitialUnknown valueReference="3024" dependencies=""/>
    <InitialUnknown valueReference="3025" dependencies=""/>
    <InitialUnknown valueReference="3026" dependencies=""/>
    <InitialUnknown valueReference="3027" dependencies=""/>
    <InitialUnknown valueReference="3028" dependencies=""/>
    <InitialUnknown valueReference="3029" dependencies=""/>
    <InitialUnknown valueReference="3030" dependencies=""/>
    <InitialUnknown valueReference="3031" dependencies=""/>
    <InitialUnknown valueReference="3032" dependencies=""/>
    <InitialUnknown valueReference="3040" dependencies=""/>
    <InitialUnknown valueReference="3041" dependencies=""/>
    <InitialUnknown valueReference="3042" dependencies=""/>
    <InitialUnknown valueReference="3043" dependencies=""/>
    <InitialUnknown valueReference="3044" dependencies=""/>
    <InitialUnknown valueReference="3045" dependencies=""/>
    <InitialUnknown valueReference="3046" dependencies=""/>
    <InitialUnknown valueReference="3047" dependencies=""/>
    <InitialUnknown valueReference="3048" dependencies=""/>
    <InitialUnknown valueReference="3049" dependencies=""/>
    <InitialUnknown valueReference="3050" dependencies=""/>
    <InitialUnknown valueReference="3051" dependencies=""/>
    <InitialUnknown valueReference="3060" dependencies=""/>
    <InitialUnknown valueReference="3061" dependencies=""/>
    <InitialUnknown valueReference="3062" dependencies=""/>
    <InitialUnknown valueReference="3063" dependencies=""/>
    <InitialUnknown valueReference="3064" dependencies=""/>
    <InitialUnknown valueReference="3065" dependencies=""/>
    <InitialUnknown valueReference="3066" dependencies=""/>
    <InitialUnknown valueReference="3067" dependencies=""/>
    <InitialUnknown valueReference="3068" dependencies=""/>
    <InitialUnknown valueReference="3069" dependencies=""/>
    <InitialUnknown valueReference="3070" dependencies=""/>
    <InitialUnknown valueReference="3071" dependencies=""/>
    <InitialUnknown valueReference="3072" dependencies=""/>
    <InitialUnknown valueReference="3080" dependencies=""/>
    <InitialUnknown valueReference="3081" dependencies=""/>
    <InitialUnknown valueReference="3082" dependencies=""/>
    <InitialUnknown valueReference="3083" dependencies=""/>
    <InitialUnknown valueReference="3084" dependencies=""/>
    <InitialUnknown valueReference="3085" dependencies=""/>
    <InitialUnknown valueReference="3086" dependencies=""/>
    <InitialUnknown valueReference="3087" dependencies=""/>
    <InitialUnknown valueReference="3088" dependencies=""/>
    <InitialUnknown valueReference="3089" dependencies=""/>
    <InitialUnknown valueReference="3090" dependencies=""/>
    <InitialUnknown valueReference="3091" dependencies=""/>
    <InitialUnknown valueReference="3092" dependencies=""/>
    <InitialUnknown valueReference="3093" dependencies=""/>
    <InitialUnknown valueReference="3094" dependencies=""/>
    <InitialUnknown valueReference="3095" dependencies=""/>
    <InitialUnknown valueReference="3096" dependencies=""/>
    <InitialUnknown valueReference="3097" dependencies=""/>
    <InitialUnknown valueReference="3098" dependencies=""/>
    <InitialUnknown valueReference="3100" dependencies=""/>
    <InitialUnknown valueReference="3101" dependencies=""/>
    <InitialUnknown valueReference="3102" dependencies=""/>
    <InitialUnknown valueReference="3103" dependencies=""/>
    <InitialUnknown valueReference="3104" dependencies=""/>
    <InitialUnknown valueReference="3105" dependencies=""/>
    <InitialUnknown valueReference="3106" dependencies=""/>
    <InitialUnknown valueReference="3107" dependencies=""/>
    <InitialUnknown valueReference="3108" dependencies=""/>
    <InitialUnknown valueReference="3109" dependencies=""/>
    <InitialUnknown valueReference="3110" dependencies=""/>
    <InitialUnknown valueReference="3111" dependencies=""/>
    <InitialUnknown valueReference="3112" dependencies=""/>
    <InitialUnknown valueReference="3120" dependencies=""/>
    <InitialUnknown valueReference="3121" dependencies=""/>
    <InitialUnknown valueReference="3130" dependencies=""/>
  </ModelStructure>
</fmiModelDescription>
