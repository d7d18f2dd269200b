# A cantilever under a suddenly applied tip load: finite-deformation elastodynamics with
# generalized-alpha time integration.
#
# Physics: a beam L = 10 long, H = 1 high (plane strain, unit thickness), clamped at x = 0,
# St. Venant-Kirchhoff with E = 1.0e4, nu = 0.3, density 1 (consistent units). At t = 0 a
# vertical traction of -1 (force per reference area; total force 1) is switched on at the free
# end x = 10 and held. The beam starts at rest, so the initial acceleration is M^-1 f_ext.
#
# What it teaches: a dynamic analysis (analysis: dynamic, density, integrator), how rho_inf
# trades high-frequency damping against nothing at the resolved frequencies, the built-in
# energy columns, and the dynamic amplification of a step load: an undamped system overshoots
# to about twice its static deflection and oscillates about the static state.
#
# Expected: static tip deflection 0.365 (plane-strain beam theory F L^3 (1 - nu^2) / (3 E I)
# = 0.364 with I = H^3/12, plus 0.003 from shear); first bending period
# T_1 = 2 pi / (1.875^2 sqrt(E' I / (rho A L^4))) ~ 5.9; the tip reaches -0.713 at t ~ 3.0
# (1.96 times the static deflection) and swings back towards 0. With the linear material and
# rho_inf = 1 the peak is 1.95 times the static value (tests/structure/verification/
# scene_configs_test.cpp).
scene: cantilever-dynamics
dimension: 2
time: {end: 12.5, dt: 0.05}          # two periods, ~120 steps per period
fields:
  structure:
    analysis: dynamic
    bodies:
      - name: beam
        mesh: {generator: rectangle, lower: [0, 0], upper: [10, 1], cells: [20, 2], element: quad9}
        material: {model: stvk, youngs_modulus: 1.0e4, poisson_ratio: 0.3, density: 1.0}
    dirichlet:
      - {boundary: xmin, components: [x, y], value: 0}
    neumann:
      - {boundary: xmax, type: dead-traction, value: [0, -1.0]}   # switched on at t = 0
    integrator:
      scheme: generalized-alpha      # or newmark with beta, gamma
      rho_inf: 0.9                   # 1: no numerical damping; 0: strongest
    monitor:
      - {name: uy_tip, quantity: displacement, component: y, point: [10, 0.5]}
      - {name: vy_tip, quantity: velocity, component: y, point: [10, 0.5]}
    # kinetic_energy and strain_energy are added automatically in dynamic runs (their sum is
    # not constant here: the load does work).
    output: {fields: [displacement, velocity, von_mises]}
output: {every: 5}
