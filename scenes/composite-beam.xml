<?xml version="1.0" encoding="UTF-8"?>
<!--
  A straight composite cantilever with bend-twist and bend-bend coupling: the static benchmark
  of Wang, Sprague, Jonkman, Johnson and Jonkman, "BeamDyn: a high-fidelity wind turbine blade
  solver in the FAST modular framework", Wind Energy 20 (2017) 1439-1462 (the beam of its
  composite static case): length 10 in, clamped at its root, a tip force of 150 lbf along z.
  Its sectional stiffness (axis 1 along the beam; order extension, shear 2, shear 3, torsion,
  bending 2, bending 3), in lbf and lbf.in2:
    diag(1368.17e3, 88.56e3, 38.78e3, 16.96e3, 59.12e3, 141.47e3) with the couplings
    K45 = 17.61e3 (torsion with bending about 2), K46 = -0.351e3, K56 = -0.370e3,
  here in SI (1 in = 0.0254 m, 1 lbf = 4.4482216152605 N exactly; force entries times 4.448...,
  force-moment entries times 0.11298..., moment entries times 0.0028698...). The published
  problem is static and states no mass, so the table has none: the scene solves statics only.
  BeamDyn's converged tip displacement (the paper's, and Kynema's regression value):
  (-9.02726627566e-2, -6.47488486259e-2, 1.22973648292) in, i.e.
  (-2.29292563e-3, -1.64462076e-3, 3.12353067e-2) m; tests/blade_scenes.rs checks quatbeam's.
  Format: scenes/README.md.
-->
<scene name="composite-beam"
       description="A straight composite cantilever with bend-twist coupling (the static benchmark of Wang et al. 2017, BeamDyn): a full 6x6 section table, clamped root, tip force and moment inputs, static equilibrium at every step; tip pose, root reaction and root-section resultants as outputs."
       startTime="0" stopTime="1" stepSize="1">
  <geometry axis="1 0 0">
    <segment length="0.254" elements="4"/>
  </geometry>
  <section>
    <row eta="0" stiffness="6085923.36735 0 0 0 0 0
                             0 393934.506247 0 0 0 0
                             0 0 172502.03424 0 0 0
                             0 0 0 48.6720565878 50.5374361151 -1.00730494471
                             0 0 0 50.5374361151 169.66344254 -1.0618314232
                             0 0 0 -1.00730494471 -1.0618314232 405.992679568"/>
    <row eta="1" stiffness="6085923.36735 0 0 0 0 0
                             0 393934.506247 0 0 0 0
                             0 0 172502.03424 0 0 0
                             0 0 0 48.6720565878 50.5374361151 -1.00730494471
                             0 0 0 50.5374361151 169.66344254 -1.0618314232
                             0 0 0 -1.00730494471 -1.0618314232 405.992679568"/>
  </section>
  <discretisation order="4" placement="lobatto"/>
  <solver tolerance="1e-10" maxIterations="25" static="true" loadSteps="4" timeLimit="10"/>
  <port name="tip" at="end">
    <load force="0 0 667.233242289075" moment="0 0 0" follower="false"/>
    <outputs>position orientation</outputs>
  </port>
  <port name="root" at="start" support="clamped">
    <outputs>force moment</outputs>
  </port>
  <station name="rootSection" at="0">
    <outputs>force moment localForce localMoment</outputs>
  </station>
  <outputs>energy.strain solver.iterations</outputs>
</scene>
