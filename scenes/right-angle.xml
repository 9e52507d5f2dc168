<?xml version="1.0" encoding="UTF-8"?>
<!--
  S1 of docs/scenes.md: the right-angle cantilever of Simo & Vu-Quoc (1988). Leg 1 from
  (0,0,0) to (0,10,0), leg 2 from the elbow to (-10,10,0), a rigid kink at the elbow, clamped
  at the root. The out-of-plane elbow force (F_z = 50 t, 50 (2 - t), then 0) is scheduled (a host's
  force inputs add to it; elbow.schedule = 0 switches it off).
  Format: scenes/README.md.
-->
<scene name="right-angle"
       description="S1, the right-angle cantilever (Simo and Vu-Quoc 1988): two legs of length 10 meeting rigidly at an elbow, clamped at the root, with a force input at the elbow; positions at the elbow and the free end, energies."
       startTime="0" stopTime="30" stepSize="0.1">
  <!-- material axis 1 along +y: the frame is turned by 90 degrees about z -->
  <geometry rotation="0 0 1.5707963267948966">
    <segment name="leg1" length="10" elements="5"/>
    <!-- the kink: leg 2 starts with axis 1 along -x (180 degrees about z) -->
    <segment name="leg2" length="10" elements="5" rotation="0 0 3.141592653589793"/>
  </geometry>
  <section EA="1e6" GA2="1e6" GA3="1e6" GJ="1e3" EI2="1e3" EI3="1e3" rhoA="1" rhoJ1="20" rhoJ2="10" rhoJ3="10"/>
  <environment gravity="0 0 0" damping="0"/>
  <discretisation order="2" placement="equispaced"/>
  <solver scheme="midpoint" beta="0.5" gamma="0.5" maxStep="0.1" tolerance="1e-8" maxIterations="25" timeLimit="10"/>
  <port name="root" at="start" support="clamped">
    <outputs>force moment</outputs>
  </port>
  <port name="elbow" at="leg1.end">
    <load force="0 0 0" follower="false"/>
    <!-- S1's force history, F_z = 50 t, 50 (2 - t), then 0: added to the force inputs -->
    <schedule times="0 1 2" values="0 1 0" force="0 0 50"/>
    <outputs>position velocity</outputs>
  </port>
  <port name="tip" at="end">
    <outputs>position velocity</outputs>
  </port>
  <outputs>energy.kinetic energy.strain energy.total solver.iterations solver.steps solver.quaternionNormError</outputs>
  <accuracy horizon="30" point="tip" inputs=""
            reference="cargo xtask tune at f2915c4: 4+4 el x order 4, h = 0.003125, estimated error 2.6e-5; CPU of this machine at that commit">
    <level error="0.01" elements="1 1" order="4" maxStep="0.1" stepTolerance="0" measuredError="4.997e-3" work="311361" cpu="0.0120"/>
    <level error="1e-3" elements="4 4" order="2" maxStep="0.05" stepTolerance="0" measuredError="6.317e-4" work="635796" cpu="0.0240"/>
  </accuracy>
</scene>
