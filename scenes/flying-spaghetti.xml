<?xml version="1.0" encoding="UTF-8"?>
<!--
  S2 of docs/scenes.md: the flying spaghetti (Simo & Vu-Quoc 1988; Zupan & Zupan 2019,
  Example 5.1). A free beam of length 10 from (6,0,0) (end A) to (0,0,8), thrown by a dead
  force and moments at end A: F_x = p/10, M_y = p, M_z = p/2 with p = 80 t, 400 - 80 t, then 0
  (scheduled; the inputs at end A add to it, endA.schedule = 0 switches it off).
  As published: 2 elements of order 3 with 4 Gauss points, h = 0.1. Format: scenes/README.md.
-->
<scene name="flying-spaghetti"
       description="S2, the flying spaghetti (Simo and Vu-Quoc 1988; Zupan and Zupan 2019): a free beam from (6,0,0) (end A) to (0,0,8), force and moment inputs at end A; energies and momenta of the whole beam."
       startTime="0" stopTime="30" stepSize="0.1">
  <geometry origin="6 0 0" axis="-6 0 8">
    <segment length="10" elements="2"/>
  </geometry>
  <!-- Zupan and Zupan's inertia; Simo and Vu-Quoc used rhoJ1 = 20 -->
  <section EA="1e4" GA2="1e4" GA3="1e4" GJ="500" EI2="500" EI3="500" rhoA="1" rhoJ1="10" rhoJ2="10" rhoJ3="10"/>
  <environment gravity="0 0 0" damping="0"/>
  <discretisation order="3" placement="equispaced" quadraturePoints="4"/>
  <solver scheme="midpoint" beta="0.5" gamma="0.5" maxStep="0.1" tolerance="1e-8" maxIterations="25" timeLimit="10"/>
  <port name="endA" at="start">
    <load force="0 0 0" moment="0 0 0" follower="false"/>
    <!-- p = 80 t, 400 - 80 t, then 0 (peak 200 at t = 2.5); F_x = p/10, M_y = p, M_z = p/2 -->
    <schedule times="0 2.5 5" values="0 200 0" force="0.1 0 0" moment="0 1 0.5"/>
    <outputs>position velocity orientation angularVelocity</outputs>
  </port>
  <port name="endB" at="end">
    <outputs>position velocity orientation</outputs>
  </port>
  <outputs>energy.kinetic energy.strain energy.total momentum.linear momentum.angular solver.iterations solver.steps solver.quaternionNormError</outputs>
</scene>
