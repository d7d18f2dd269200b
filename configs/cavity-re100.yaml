# Lid-driven cavity at Re = 100 (Ghia, Ghia & Shin 1982, J. Comput. Phys. 48, 387-411).
#
# Physics: the unit square, the lid y = 1 moving with u = 1, the other walls at rest; rho = 1,
# nu = 0.01, so Re = U L / nu = 100. The steady flow has one primary vortex slightly above and
# right of the centre and two small corner eddies at the bottom.
#
# What it teaches: an enclosed flow, where the pressure is only defined up to a constant and
# is therefore fixed at one point (pressure_fix); the corner nodes of the lid belong to the
# side walls (later dirichlet entries override earlier ones), which keeps the lid's
# singularity to the two corner cells. Equal-order Q1/Q1 elements with SUPG/PSPG/grad-div, or
# Taylor-Hood Q2/Q1 (element.technology).
#
# Expected: the centreline velocities u(0.5, y) and v(x, 0.5) of Ghia et al. (tabulated to five
# decimals, 129 x 129 grid); tests/fluid/verification/test_cavity.cpp bounds the deviation.
scene: cavity-re100
dimension: 2
time: {end: 1.0, steps: 1}
fields:
  fluid:
    mesh: {generator: rectangle, lower: [0, 0], upper: [1, 1], cells: [32, 32], element: quad9}
    density: 1.0
    viscosity: 0.01
    element: {technology: taylor-hood}
    time_integration: {scheme: stationary}
    nonlinear: {linearization: newton, stokes_initial_guess: true}
    pressure_fix: {position: [0.5, 0.0], value: 0}
    dirichlet:
      - {boundary: ymax, velocity: [1, 0]}      # the lid
      - {boundary: xmin, velocity: [0, 0]}
      - {boundary: xmax, velocity: [0, 0]}
      - {boundary: ymin, velocity: [0, 0]}
    points:
      - {name: u_center, position: [0.5, 0.5], quantity: velocity_x}
solver:
  newton: {max_iterations: 15, residual_tolerance: 1.0e-11, relative_tolerance: 1.0e-10}
