<?xml version="1.0" encoding="UTF-8"?>
<!--
  S6 of docs/scenes.md: the spin-up of a flexible beam (Kane, Ryan & Banerjee 1987; Simo &
  Vu-Quoc 1986). A beam of length 10 along +x clamped to a hub at its root. The hub is a driven
  support: the host gives its velocity and angular velocity (global; with slopes through
  fmi2SetRealInputDerivatives) on top of the scheduled spin-up w_z = theta'(t) of docs/scenes.md
  (hub.schedule = 0 switches it off); the FMU reports the
  hub pose and the reaction, and the tip both globally and relative to the rotating hub frame
  (the chord: tip.relative.position.y is the tip deflection). Format: scenes/README.md.
-->
<scene name="spin-up"
       description="S6, the spin-up of a flexible beam (Kane, Ryan and Banerjee 1987; Simo and Vu-Quoc 1986): a beam of length 10 clamped to a driven hub whose velocity and angular velocity are inputs; tip outputs in the global frame and relative to the rotating hub frame."
       startTime="0" stopTime="30" stepSize="0.02">
  <geometry axis="1 0 0">
    <segment length="10" elements="4"/>
  </geometry>
  <section EA="2.8e7" GA2="1e7" GA3="1e7" GJ="1.4e4" EI2="1.4e4" EI3="1.4e4" rhoA="1.2" rhoJ1="1.2e-3" rhoJ2="6e-4" rhoJ3="6e-4"/>
  <environment gravity="0 0 0" damping="0"/>
  <discretisation order="3" placement="lobatto"/>
  <solver scheme="midpoint" beta="0.5" gamma="0.5" maxStep="0.02" tolerance="1e-8" maxIterations="25" timeLimit="10"/>
  <port name="hub" at="start" support="driven">
    <!-- w_z = theta'(t) = w_s (s - sin(2 pi s) / (2 pi)), s = t / T_s, T_s = 15, w_s = 6; then w_s -->
    <schedule ramp="cycloidal" start="0" duration="15" angularVelocity="0 0 6"/>
    <outputs>position orientation force moment</outputs>
  </port>
  <port name="tip" at="end">
    <outputs>position velocity orientation</outputs>
    <outputs relativeTo="hub">position velocity orientation</outputs>
  </port>
  <outputs>energy.kinetic energy.strain energy.total solver.iterations solver.steps solver.quaternionNormError</outputs>
</scene>
