# Turek & Hron FSI2: large periodic oscillation of a heavy, soft flag at Re = 100 (S. Turek,
# J. Hron, in Fluid-Structure Interaction, LNCSE 53, Springer 2006, pp. 371-385).
#
# Physics: the geometry and boundaries of FSI1 (configs/turek-hron-fsi1.yaml) with mean inflow
# U = 1 (Re = 100), ramped as u(t) (1 - cos(pi t / 2)) / 2 over the first 2 s; fluid rho_f =
# 1000, nu_f = 1e-3; flag St. Venant-Kirchhoff, rho_s = 10000, mu_s = 0.5e6, nu_s = 0.4
# (E = 1.4e6). The flag swings through about +-8 cm at its tip (four flag thicknesses), at
# about 2 Hz; the mesh around it deforms strongly.
#
# What it teaches: large structural motion on an ALE mesh (pseudo-elastic mesh motion,
# stiffened by the distance to the flag - fluid/ale/MeshMotion.hpp says why; the fluid checks
# every cell after each mesh solve and stops the step cleanly when one inverts) and a
# moderately strong coupling (rho_s / rho_f = 10), for which Aitken and IQN-ILS are the
# partitioned choices (try --set coupling.acceleration=aitken, or coupling.algorithm=monolithic).
#
# Expected (Turek & Hron 2006, mean +- amplitude [frequency]): ux_A = -14.58e-3 +- 12.44e-3 m
# [3.8 Hz], uy_A = 1.23e-3 +- 80.6e-3 m [2.0 Hz], drag = 208.83 +- 73.75 N/m [3.8],
# lift = 0.88 +- 234.2 N/m [2.0]. The oscillation develops after about 8-10 s of flow.
# Status: not yet run to the developed oscillation in this version (7500 steps); the values
# above are the benchmark's, not a measured result of this file.
scene: turek-hron-fsi2
dimension: 2
time: {end: 15.0, dt: 0.002}
fields:
  structure:
    analysis: dynamic
    bodies:
      - name: flag
        mesh: {generator: turek-hron-flag, level: 1, element: quad9}
        material: {model: stvk, youngs_modulus: 1.4e6, poisson_ratio: 0.4, density: 10000}
    dirichlet:
      - {boundary: root, components: [x, y], value: 0}
    integrator: {scheme: generalized-alpha, rho_inf: 0.9}
    interface: wet
    monitor:
      - {name: ux_A, quantity: displacement, component: x, point: [0.6, 0.2]}
      - {name: uy_A, quantity: displacement, component: y, point: [0.6, 0.2]}
    output: {fields: [displacement, velocity, von_mises]}
  fluid:
    mesh: {generator: turek-hron-channel, level: 1, element: quad9}
    density: 1000
    viscosity: 1.0e-3
    constants: {U: 1.0, H: 0.41}
    element: {technology: taylor-hood, viscous_form: symmetric}
    time_integration: {scheme: bdf2}
    interface: flag
    mesh_motion: ale
    dirichlet:
      - {boundary: inflow,
         velocity: ["1.5*U*y*(H - y)/(H/2)^2 * (t < 2 ? 0.5*(1 - cos(pi*t/2)) : 1)", 0]}
      - {boundary: walls, velocity: [0, 0]}
      - {boundary: cylinder, velocity: [0, 0]}
    forces:
      - {boundary: obstacle, reference_velocity: 1.0, reference_length: 0.1}
    output: {fields: [velocity, pressure]}
coupling:
  algorithm: dirichlet-neumann
  scheme: serial
  acceleration: iqn-ils
  reuse_steps: 8
  predictor: linear
  tolerance: 1.0e-6
  # At the start of the inflow ramp the interface moves by 1e-10 m, below what the fields'
  # own Newton tolerances resolve: the relative test alone never passes there (measured on
  # FSI3: IQN-ILS stalls at 2e-5 in step 1); an absolute floor in metres.
  absolute_tolerance: 1.0e-9
  max_iterations: 50
  mapping: matching
solver:
  linear: {type: umfpack}
  newton: {max_iterations: 15, residual_tolerance: 1.0e-8, relative_tolerance: 1.0e-9}
output: {every: 20, checkpoint_every: 200}
