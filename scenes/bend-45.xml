<?xml version="1.0" encoding="UTF-8"?>
<!--
  S5 of docs/scenes.md: the 45-degree bend of Bathe & Bolourchi (1979), static. A circular
  arc of radius 100 in the x-y plane from (0,0,0) with tangent +y about the centre (100,0,0),
  clamped at the origin; the dead tip force along +z is scheduled to the published 300, 450,
  600 at t = 1, 2, 3 (tip force inputs add to it; tip.schedule = 0 switches it off). No mass:
  the scene solves statics only. Format: scenes/README.md.
-->
<scene name="bend-45"
       description="S5, the 45-degree bend (Bathe and Bolourchi 1979), static: an arc of radius 100 clamped at the origin with a dead tip force input; every fmi2DoStep solves equilibrium under the inputs at its end."
       startTime="0" stopTime="3" stepSize="1">
  <!-- axis 1 along +y; the tangent turns towards +x: a bend about material axis -3 -->
  <geometry rotation="0 0 1.5707963267948966">
    <segment radius="100" angle="0.7853981633974483" bend="0 0 -1" elements="8"/>
  </geometry>
  <section EA="1e7" GA2="4.16667e6" GA3="4.16667e6" GJ="8.333e5" EI2="8.333e5" EI3="8.333e5"/>
  <discretisation order="4" placement="lobatto"/>
  <solver static="true" loadSteps="5" tolerance="1e-10" maxIterations="25" timeLimit="10"/>
  <port name="root" at="start" support="clamped">
    <outputs>force moment</outputs>
  </port>
  <port name="tip" at="end">
    <load force="0 0 0" follower="false"/>
    <!-- the published loads 300, 450, 600 at t = 1, 2, 3 (one communication step each) -->
    <schedule times="0 1 2 3" values="0 300 450 600" force="0 0 1"/>
    <outputs>position orientation</outputs>
  </port>
  <outputs>energy.strain solver.iterations solver.steps</outputs>
</scene>
