# DFG benchmark 2D-2: periodic vortex shedding behind a cylinder at Re = 100
# (Schäfer & Turek 1996, "Benchmark computations of laminar flow around a cylinder", NNFM 52).
#
# Physics: the 2D-1 channel and cylinder (see configs/dfg-2d-1.yaml) with U_m = 1.5, i.e. mean
# inflow velocity U = 1 and Re = U D / nu = 100. After a start-up the wake becomes a von Karman
# vortex street; drag and lift oscillate periodically (lift at the shedding frequency f,
# drag at 2f).
#
# What it teaches: transient incompressible flow with a second-order time integrator
# (Crank-Nicolson, theta = 0.5, started by one backward Euler step; bdf2 is the damped
# alternative), the inflow ramped smoothly in time by an expression,
# and the monitor columns c_d, c_l, p_front, p_back from which the Strouhal number St = f D / U
# and the maximum drag and lift coefficients are read off over the last periods.
#
# Expected (FEATFLOW Q2 reference, level 6, dt = 6.25e-4): c_d,max = 3.227393,
# c_l,max = 0.986571, St = 0.301841 (Schäfer & Turek's interval: St in [0.2950, 0.3050]).
# tests/fluid/verification/test_dfg2d2_long.cpp runs this file and checks them within 2%
# (measured on this level-0 mesh, 11,747 DOFs, dt = 0.01, over t in [6, 8]:
# c_d,max 3.2386 (0.35%), c_l,max 0.9898 (0.33%), St 0.2996 (0.73%), 2.7 Newton iterations/step).
scene: dfg-2d-2
dimension: 2
time: {end: 8.0, dt: 0.01}
fields:
  fluid:
    mesh: {generator: dfg-channel, level: 0, element: quad9}
    density: 1.0
    viscosity: 1.0e-3
    constants: {U_m: 1.5, H: 0.41}
    element: {technology: taylor-hood, viscous_form: laplacian}
    time_integration: {scheme: theta, theta: 0.5}
    nonlinear: {linearization: newton}
    dirichlet:
      # ramped over the first second: 0.5 (1 - cos(pi t)) goes from 0 to 1 smoothly
      - {boundary: inflow, velocity: ["4*U_m*y*(H - y)/H^2 * (t < 1 ? 0.5*(1 - cos(pi*t)) : 1)", 0]}
      - {boundary: walls, velocity: [0, 0]}
      - {boundary: cylinder, velocity: [0, 0]}
    forces:
      - {boundary: cylinder, reference_velocity: 1.0, reference_length: 0.1}
    points:
      - {name: p_front, position: [0.15, 0.2], quantity: pressure}
      - {name: p_back, position: [0.25, 0.2], quantity: pressure}
output: {every: 10, checkpoint_every: 100}
solver:
  newton: {max_iterations: 10, residual_tolerance: 1.0e-10, relative_tolerance: 1.0e-8}
