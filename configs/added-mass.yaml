# The added-mass effect: a pressure pulse in a 2D channel whose upper wall is an elastic plate
# (after Causin, Gerbeau & Nobile, "Added-mass effect in the design of partitioned algorithms
# for fluid-structure problems", CMAME 194, 2005; Foerster, Wall & Ramm, CMAME 196, 2007).
#
# Physics (cgs units): fluid rho_f = 1 g/cm^3, mu = 0.035 poise in the half channel
# [0, 5] x [0, 1] cm (symmetry at y = 0, the lower half of a 2 cm channel); the upper wall is a
# plate [0, 5] x [1, 1.1] cm clamped at both ends, St. Venant-Kirchhoff, E = 1e8 dyn/cm^2,
# nu = 0.3, density rho_s. A pressure pulse p(t) = p0 (1 - cos(2 pi t / T)) / 2, p0 = 100
# dyn/cm^2, T = 10 ms enters at x = 0; the outlet x = 5 is traction-free. Because the fluid
# fills the channel and cannot be compressed, a wall that moves must move the fluid with it:
# the fluid acts on the interface like an added mass of order rho_f L^2 / (pi^2 H) per unit
# length, here about 2.5 rho_f against the plate's rho_s h = 0.1 rho_s. The density ratio
# rho_s / rho_f is the one key to vary: fields.structure.bodies[0].material.density (rho_f = 1).
#
# What it teaches: why partitioned coupling needs acceleration. The Dirichlet-Neumann
# iteration operator has eigenvalues of about -(added mass) / (structure mass), so the plain
# iteration (acceleration: none) converges only for heavy walls and diverges - it does not
# just slow down - once the wall is light; the time step does not help (the mass terms scale
# alike). Aitken relaxation and IQN-ILS converge for every ratio, with more iterations as the
# ratio drops; the monolithic algorithm (coupling.algorithm: monolithic) does not care.
#
# Expected: `fsci bench coupling configs/added-mass.yaml` and the sweep in
# tests/coupling/verification/added_mass_test.cpp (table: bench/results/coupling-added-mass.md):
# with rho_s / rho_f = 1000 every algorithm converges; at 1 the plain iteration stops in the
# first step with exit code 2 and "coupling diverged ... added-mass effect"; Aitken and
# IQN-ILS converge down to 0.1; the monolithic Newton takes 2 iterations per step at 1
# (tests/coupling/monolithic/monolithic_test.cpp).
#
# The monolithic linear solve: one factorization of the whole block system (default), or
# GMRES with a block preconditioner (coupling.monolithic.linear_solver: block-gauss-seidel or
# block-jacobi; each field's block factorized on its own), the option for systems too large to
# factorize at once. Both give the same Newton iterates (to the GMRES tolerance); at density
# ratio 1 block Gauss-Seidel needs about 11 GMRES iterations per solve, block Jacobi about 18
# (the monitor's linear_iterations column; asserted in the same test).
scene: added-mass
dimension: 2
time: {end: 0.01, dt: 0.001}
fields:
  structure:
    analysis: dynamic
    bodies:
      - name: wall
        mesh: {generator: rectangle, lower: [0, 1], upper: [5, 1.1], cells: [20, 1], element: quad9}
        material: {model: stvk, youngs_modulus: 1.0e8, poisson_ratio: 0.3, density: 1.0}
    dirichlet:
      - {boundary: xmin, components: [x, y], value: 0}
      - {boundary: xmax, components: [x, y], value: 0}
    integrator: {scheme: generalized-alpha, rho_inf: 0.8}
    interface: ymin
    monitor:
      - {name: uy_mid, quantity: displacement, component: y, point: [2.5, 1.0]}
  fluid:
    mesh: {generator: rectangle, lower: [0, 0], upper: [5, 1], cells: [20, 4], element: quad9}
    density: 1.0
    dynamic_viscosity: 0.035
    constants: {p0: 100, T: 0.01}
    element: {technology: taylor-hood, viscous_form: symmetric}
    time_integration: {scheme: bdf2}
    interface: ymax
    mesh_motion: ale
    dirichlet:
      - {boundary: ymin, velocity: [free, 0]}      # symmetry line
    traction:
      - {boundary: xmin, value: ["t < T ? p0*(1 - cos(2*pi*t/T))/2 : 0", 0]}
    points:
      - {name: p_mid, position: [2.5, 0.5], quantity: pressure}
coupling:
  algorithm: dirichlet-neumann
  acceleration: aitken
  tolerance: 1.0e-6
  max_iterations: 100
  mapping: matching
solver:
  linear: {type: umfpack}
  newton: {max_iterations: 15, residual_tolerance: 1.0e-10, relative_tolerance: 1.0e-10}
  # The stiff plate's residual has a round-off floor of about 1e-8 (E = 1e8).
  structure: {newton: {max_iterations: 15, residual_tolerance: 1.0e-7, relative_tolerance: 1.0e-9}}
output: {fields: false}
