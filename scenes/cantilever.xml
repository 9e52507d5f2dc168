<?xml version="1.0" encoding="UTF-8"?>
<!--
  S3 of docs/scenes.md, the default scene: a straight steel rod (d = 10 mm, L = 1 m) clamped
  at its root and loaded at its free tip. `cargo xtask fmu` packs it as target/fmu/quatbeam.fmu
  (and `cargo xtask fmu cantilever` as target/fmu/cantilever.fmu). Format: scenes/README.md.
-->
<scene name="cantilever"
       description="Geometrically exact 3D beam (velocity-based quaternion formulation): a straight cantilever clamped at its root and loaded at its free tip. Default parameters: the S3 steel rod, d = 10 mm, L = 1 m."
       startTime="0" stopTime="1" stepSize="0.001">
  <geometry axis="1 0 0">
    <segment length="1" elements="4"/>
  </geometry>
  <section EA="1.649336e7" GA2="5.6204e6" GA3="5.6204e6" GJ="79.2943" EI2="103.0835" EI3="103.0835"
           rhoA="0.616538" rhoJ1="7.70672e-6" rhoJ2="3.85336e-6" rhoJ3="3.85336e-6"/>
  <environment gravity="0 0 0" damping="0"/>
  <discretisation order="2" placement="equispaced"/>
  <solver scheme="midpoint" beta="0.5" gamma="0.5" maxStep="0.001" tolerance="1e-8" maxIterations="25" static="false" timeLimit="10"/>
  <port name="tip" at="end">
    <load force="0 0 0" moment="0 0 0" follower="false"/>
    <outputs>position velocity acceleration orientation angularVelocity</outputs>
  </port>
  <port name="root" at="start" support="clamped">
    <outputs>force moment</outputs>
  </port>
  <outputs>energy.kinetic energy.strain solver.iterations</outputs>
  <accuracy horizon="1" point="tip" inputs="tip.force.y=30 tip.force.z=-80"
            reference="cargo xtask tune at f2915c4: 8 el x order 4, h = 3.90625e-6, estimated error 9.8e-5; CPU of this machine at that commit">
    <level error="0.01" elements="4" order="2" maxStep="1e-3" stepTolerance="0" measuredError="4.707e-3" work="756835" cpu="0.0280"/>
    <level error="1e-3" elements="4" order="3" maxStep="1.25e-4" stepTolerance="0" measuredError="7.252e-4" work="6336396" cpu="0.2440"/>
  </accuracy>
</scene>
