# Turek & Hron FSI3: the flag in periodic oscillation at Re = 200, with a structure as dense as
# the fluid (S. Turek, J. Hron, in Fluid-Structure Interaction, LNCSE 53, Springer 2006,
# pp. 371-385; refined values: Turek et al., Fluid Structure Interaction II, Springer 2010).
#
# Physics: the geometry and boundaries of FSI1 (configs/turek-hron-fsi1.yaml) with mean inflow
# U = 2 (Re = 200), ramped as u(t) (1 - cos(pi t / 2)) / 2 over the first 2 s; fluid rho_f =
# 1000, nu_f = 1e-3; flag St. Venant-Kirchhoff, rho_s = 1000, mu_s = 2e6, nu_s = 0.4
# (E = 5.6e6). The wake sheds vortices, the flag swings up and down at about 5.5 Hz (its
# second bending mode couples to the shedding), drag oscillates at twice that.
#
# What it teaches: strong coupling. rho_s / rho_f = 1 is the hard case of the benchmark for
# partitioned schemes (the added-mass effect): as on configs/added-mass.yaml at the same
# ratio, the plain Dirichlet-Neumann iteration should diverge, Aitken converge slowly and
# IQN-ILS with reuse of the last steps need few iterations per step (published IQN-ILS runs:
# about 10); the monolithic Newton solves the coupled system directly. Both fields integrate in
# time with second order (BDF2; generalized-alpha with little damping) and a step of 1 ms.
#
# Expected (Turek & Hron 2006, mean +- amplitude [frequency] over a period of the developed
# oscillation): ux_A = -2.69e-3 +- 2.53e-3 m [10.9 Hz], uy_A = 1.48e-3 +- 34.38e-3 m [5.3 Hz],
# drag = 457.3 +- 22.66 N/m [10.9], lift = 2.22 +- 149.78 N/m [5.3]. The oscillation develops
# after about 4-5 s of flow. Status: not yet run to the developed oscillation in this version
# (10000 steps); the values above are the benchmark's, not a measured result of this file.
# `fsci bench coupling configs/turek-hron-fsi3.yaml --steps N` compares the algorithms over
# the first N steps.
scene: turek-hron-fsi3
dimension: 2
time: {end: 10.0, dt: 0.001}
fields:
  structure:
    analysis: dynamic
    bodies:
      - name: flag
        mesh: {generator: turek-hron-flag, level: 1, element: quad9}
        material: {model: stvk, youngs_modulus: 5.6e6, poisson_ratio: 0.4, density: 1000}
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
    constants: {U: 2.0, H: 0.41}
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
      - {boundary: obstacle, reference_velocity: 2.0, reference_length: 0.1}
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
