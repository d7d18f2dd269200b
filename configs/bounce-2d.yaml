# A ball bouncing off a rigid floor: elastodynamics with frictionless dual mortar contact in
# the structure's generalized-alpha time integration.
#
# Physics: the lower half of a disk (radius R = 1, plane strain, Neo-Hooke E = 200, nu = 0.3,
# density 1; its flat top is free) starts 0.05 above the rigid plane y = 0 with velocity
# v0 = -1 and no gravity. It flies freely, touches down at t ~ 0.05, is compressed (the contact
# zone spreads over up to 9 slave nodes), rebounds and leaves the floor at t ~ 0.34 vibrating.
# The contact pressure is a Lagrange multiplier (condensed, found by the semi-smooth Newton
# method every step); the contact force enters each step at the generalized midpoint like the
# body's internal forces (weights 1 - alpha_f and alpha_f).
#
# What it teaches: contact in a dynamic analysis, the energy columns, and why implicit contact
# wants numerical dissipation. Exact multipliers make the contact zone's edge switch abruptly;
# with rho_inf = 1 (no dissipation) these switches excite unresolved high frequencies and the
# total energy can grow through the impact (measured: +2.0 % at dt = 0.01, +0.75 % at 0.005,
# and chattering with +50 % at 0.0025). rho_inf = 0.8 damps those frequencies: the energy never
# exceeds its initial value.
#
# Expected (tests/coupling/contact/bounce_test.cpp): the total energy kinetic + strain stays
# 0.78394 (1/2 m v0^2 of the meshed half disk, area 1.5679) to round-off in free flight, never
# rises above it, and loses 1.0 % through the impact at this dt (1.8 % at dt = 0.01, 0.6 % at
# 0.0025: the loss shrinks with the step); 1 to 4 Newton iterations per step.
scene: bounce-2d
dimension: 2
time: {end: 0.45, dt: 0.005}         # touch-down to lift-off ~ 0.29: ~60 steps in contact
fields:
  structure:
    analysis: dynamic
    bodies:
      - name: ball
        mesh: {generator: half-disk, center: [0, 1.05], radius: 1, cells: 8, grading: 4}
        material: {model: neo-hooke, youngs_modulus: 200, poisson_ratio: 0.3, density: 1.0}
    initial: {velocity: [0, -1.0]}   # no support: a free body (the mass makes the system regular)
    integrator: {scheme: generalized-alpha, rho_inf: 0.8}
    monitor:
      - {name: vy_top, quantity: velocity, component: y, point: [0, 1.05]}
      # kinetic_energy and strain_energy are added automatically in dynamic runs
    output: {fields: [displacement, velocity]}
  contact:
    pairs:
      - {slave: ball/surface, master: {rigid_plane: {point: [0, 0], normal: [0, 1]}}}
output: {every: 5}
