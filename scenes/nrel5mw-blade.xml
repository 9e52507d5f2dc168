<?xml version="1.0" encoding="UTF-8"?>
<!--
  The NREL 5-MW reference wind turbine blade (Jonkman, Butterfield, Musial and Scott,
  NREL/TP-500-38060, 2009) as OpenFAST BeamDyn models it: 61.5 m along global z from a root at
  (0, 0, 1) m (BeamDyn's hub radius), 49 stations of 6x6 sectional stiffness and mass matrices
  with the initial twist (13.3 degrees at the root to 0 at the tip) in nrel5mw-sections.csv next
  to this file (BeamDyn's example blade table; the packer puts it into the FMU's resources/).
  The table is in BeamDyn's axis convention (axis 3 along the blade), read with
  convention="beamdyn"; the start frame puts quatbeam's material axes (1, 2, 3) on global
  (z, x, y), BeamDyn's section axes (3, 1, 2), a rotation of -120 degrees about (1, 1, 1).
  Damping: BeamDyn's mu = (1e-3, 1e-3, 1e-3, 0.0014, 0.0022, 0.0022) in its order (shear 1,
  shear 2, extension, bending 1, bending 2, torsion) is, in quatbeam's order (extension,
  shear 2, shear 3, torsion, bending 2, bending 3), (1e-3, 1e-3, 1e-3, 0.0022, 0.0014, 0.0022).
  Gravity (0, -9.8, 0) m/s2 as in BeamDyn's case bd_5MW_dynamic_gravity_Az00 (docs/blade.md
  compares the two). The root is a driven support: its velocity and angular velocity are inputs
  (zero: the clamped blade of the BeamDyn case; a spinning hub gives w and v = w x (r_root - hub)).
  Distributed (aerodynamic) loads at six stations are inputs, linear between them. Outputs:
  root reaction, tip kinematics, internal resultants at the root section and at three span
  stations (global and in the section frame). Format: scenes/README.md.
-->
<scene name="nrel5mw-blade"
       description="The NREL 5-MW reference wind turbine blade (61.5 m, 49 stations of 6x6 section matrices from BeamDyn's example blade), root driven (velocity and angular velocity inputs), gravity, distributed line-load inputs at six stations; root reactions, span-station resultants and tip kinematics as outputs."
       startTime="0" stopTime="30" stepSize="0.01">
  <geometry origin="0 0 1" frame="0.5 -0.5 -0.5 -0.5">
    <segment name="blade" length="61.5" elements="6" section="table"/>
  </geometry>
  <section name="table" file="nrel5mw-sections.csv" convention="beamdyn"/>
  <environment gravity="0 -9.8 0" mu="1e-3 1e-3 1e-3 0.0022 0.0014 0.0022"/>
  <discretisation order="4" placement="lobatto" quadraturePoints="6"/>
  <solver scheme="midpoint" beta="0.5" gamma="0.5" maxStep="0.01" tolerance="1e-8" maxIterations="25" timeLimit="10"/>
  <port name="root" at="start" support="driven">
    <outputs>position orientation force moment</outputs>
  </port>
  <port name="tip" at="end">
    <outputs>position velocity orientation angularVelocity</outputs>
  </port>
  <lineLoad name="aero" at="0 0.2 0.4 0.6 0.8 1" force="0 0 0" moment="0 0 0" follower="false"/>
  <station name="rootSection" at="0">
    <outputs>force moment localForce localMoment</outputs>
  </station>
  <station name="span25" at="0.25">
    <outputs>position orientation localForce localMoment</outputs>
  </station>
  <station name="span50" at="0.5">
    <outputs>position orientation velocity angularVelocity localForce localMoment</outputs>
  </station>
  <station name="span75" at="0.75">
    <outputs>position orientation localForce localMoment</outputs>
  </station>
  <outputs>energy.kinetic energy.strain solver.iterations</outputs>
</scene>
