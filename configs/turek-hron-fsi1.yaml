# Turek & Hron FSI1: steady flow around a cylinder with an elastic flag attached, Re = 20
# (S. Turek, J. Hron, "Proposal for numerical benchmarking of fluid-structure interaction
# between an elastic object and laminar incompressible flow", in Fluid-Structure Interaction,
# LNCSE 53, Springer 2006, pp. 371-385).
#
# Physics: the channel [0, 2.5] x [0, 0.41] with the rigid cylinder (centre (0.2, 0.2), radius
# 0.05) and the flag [0.249, 0.6] x [0.19, 0.21] clamped to it. Parabolic inflow with mean
# velocity U = 0.2 (u = 1.5 U y (H - y) / (H/2)^2), no slip on the walls and the cylinder, zero
# traction at the outflow. Fluid rho_f = 1000, nu_f = 1e-3 (Re = U D / nu = 20); flag St.
# Venant-Kirchhoff, rho_s = 1000, mu_s = 0.5e6, nu_s = 0.4 (E = 2 mu_s (1 + nu_s) = 1.4e6).
# The flow is steady and bends the flag slightly upwards (the cylinder-flag body is not
# symmetric about the channel's centre line y = 0.205).
#
# What it teaches: a coupled scene. The structure names its side of the interface
# (interface: wet), the fluid its side (interface: flag) and moves its mesh with it
# (mesh_motion: ale); the `coupling` section says how the two iterate. Both fields are
# stationary here, so the "time" is one load step and the coupling solves the steady FSI
# problem: Dirichlet-Neumann with Aitken relaxation (try --set coupling.acceleration=iqn-ils,
# or coupling.algorithm=monolithic: same answer within the coupling tolerance). The two meshes
# come from one generator layout (same `level`), so their interface nodes match.
#
# Expected (Turek & Hron 2006, their finest level): ux_A = 2.27e-5 m, uy_A = 8.209e-4 m,
# drag = 14.295 N/m, lift = 0.7638 N/m on the whole body (cylinder + flag), A = (0.6, 0.2) the
# flag's tip. Level 0 (about 1000 fluid cells) is within 2 % of all four
# (tests/coupling/verification/turek_hron_fsi1_test.cpp); a few coupling iterations, seconds.
scene: turek-hron-fsi1
dimension: 2
time: {end: 1.0, steps: 1}          # one steady (stationary) coupled solve
fields:
  structure:
    analysis: static
    bodies:
      - name: flag
        mesh: {generator: turek-hron-flag, level: 0, element: quad9}
        material: {model: stvk, youngs_modulus: 1.4e6, poisson_ratio: 0.4, density: 1000}
    dirichlet:
      - {boundary: root, components: [x, y], value: 0}    # clamped to the cylinder
    interface: wet                  # top, tip and bottom of the flag
    monitor:
      - {name: ux_A, quantity: displacement, component: x, point: [0.6, 0.2]}
      - {name: uy_A, quantity: displacement, component: y, point: [0.6, 0.2]}
  fluid:
    mesh: {generator: turek-hron-channel, level: 0, element: quad9}
    density: 1000
    viscosity: 1.0e-3               # kinematic; mu = 1 Pa s
    constants: {U: 0.2, H: 0.41}
    # The symmetric viscous form: its natural condition is the true traction, which is what
    # the fluid puts on the flag (and zero traction at the outflow).
    element: {technology: taylor-hood, viscous_form: symmetric}
    time_integration: {scheme: stationary}
    nonlinear: {stokes_initial_guess: true}
    interface: flag                 # its velocity and position come from the structure
    mesh_motion: ale                # the mesh follows the flag (pseudo-elasticity)
    dirichlet:
      - {boundary: inflow, velocity: ["1.5*U*y*(H - y)/(H/2)^2", 0]}
      - {boundary: walls, velocity: [0, 0]}
      - {boundary: cylinder, velocity: [0, 0]}
    forces:
      # drag and lift on cylinder + flag (face set 'obstacle'); c = 2 F / (rho U^2 D)
      - {boundary: obstacle, reference_velocity: 0.2, reference_length: 0.1}
    output: {fields: [velocity, pressure]}
coupling:
  algorithm: dirichlet-neumann      # dirichlet-neumann | monolithic
  scheme: serial                    # serial | parallel
  acceleration: aitken              # none | constant | aitken | iqn-ils | iqn-imvj
  relaxation: 0.5                   # the first omega (Aitken adapts it)
  tolerance: 1.0e-6                 # relative interface residual |d~ - d| / |d~|
  max_iterations: 50
  mapping: matching                 # the meshes match at the flag; else nearest-projection, rbf
solver:
  linear: {type: umfpack}
  newton: {max_iterations: 20, residual_tolerance: 1.0e-9, relative_tolerance: 1.0e-10}
