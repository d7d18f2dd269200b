# DFG benchmark 2D-1: steady laminar flow around a cylinder at Re = 20
# (Schäfer & Turek 1996, "Benchmark computations of laminar flow around a cylinder", NNFM 52).
#
# Physics: a channel [0, 2.2] x [0, 0.41] with a cylinder of diameter D = 0.1 centred at
# (0.2, 0.2); parabolic inflow u = 4 U_m y (H - y)/H^2 with U_m = 0.3 (mean U = 2 U_m/3 = 0.2),
# no-slip walls and cylinder, "do-nothing" outflow nu du/dn - p n = 0 at x = 2.2; rho = 1,
# nu = 1e-3, so Re = U D / nu = 20. The flow is steady: two attached recirculation bubbles.
#
# What it teaches: a stationary Navier-Stokes solve (Newton from a Stokes initial guess) and
# forces from consistent reaction forces: the residual of the momentum equation at the
# cylinder's Dirichlet DOFs, not an interpolated pressure. The Laplacian viscous form is used
# because its natural condition is exactly the benchmark's do-nothing outflow.
#
# Expected (reference values, John & Matthies 2001 high-accuracy computations, as used by
# DuMux and FEATool): c_d = 5.57953523384, c_l = 0.010618948146,
# delta p = p_front - p_back = 0.11752016697. Taylor-Hood Q2/Q1 on the curved mesh gives
# (tests/fluid/verification/test_dfg.cpp, test_dfg_long.cpp) c_d relative errors 1.5e-5 on
# level 0 (11,747 DOFs), 4.5e-6 on level 1 (46,048 DOFs) and 3.7e-7 on level 2 (182,312 DOFs);
# c_l 2.1e-3, 1.2e-4, 7.7e-6; delta p 3.4e-3, 8.4e-4, 2.1e-4.
# Coarser curved meshes are much cheaper and still accurate: with
#   --set fields.fluid.mesh.cells_per_quarter=8 --set fields.fluid.mesh.radial_cells=4
#   --set fields.fluid.mesh.outflow_coarsening=20
# (4,533 DOFs) c_d is within 3.6e-5; 6 and 4 cells (2,861 DOFs) give 5.1e-4. The speed-vs-
# accuracy tables are in bench/results/fluid-dfg.md and fluid-dfg-vs-peer.md.
scene: dfg-2d-1
dimension: 2
time: {end: 1.0, steps: 1}          # one stationary solve
fields:
  fluid:
    mesh: {generator: dfg-channel, level: 1, element: quad9}   # mid-edge nodes on the circle
    density: 1.0
    viscosity: 1.0e-3               # kinematic nu; mu = rho nu
    constants: {U_m: 0.3, H: 0.41}  # usable in every expression below
    # static_condensation: the cell-centre velocities are eliminated cell by cell (exact; the
    # LU then has a quarter fewer velocity unknowns, ~15 % less solve time).
    element: {technology: taylor-hood, viscous_form: laplacian, static_condensation: true}
    time_integration: {scheme: stationary}
    nonlinear: {linearization: newton, stokes_initial_guess: true}
    dirichlet:
      - {boundary: inflow, velocity: ["4*U_m*y*(H - y)/H^2", 0]}
      - {boundary: walls, velocity: [0, 0]}
      - {boundary: cylinder, velocity: [0, 0]}
    # No entry for 'outflow': the natural (do-nothing) condition holds there.
    forces:
      # c = 2 F / (rho U_mean^2 D): monitor columns drag, lift, c_d, c_l
      - {boundary: cylinder, reference_velocity: 0.2, reference_length: 0.1}
    points:
      - {name: p_front, position: [0.15, 0.2], quantity: pressure}
      - {name: p_back, position: [0.25, 0.2], quantity: pressure}
    output: {fields: [velocity, pressure]}
solver:
  linear: {type: umfpack}
  newton: {max_iterations: 15, residual_tolerance: 1.0e-11, relative_tolerance: 1.0e-10}
# The benchmark values the monitor columns converge to (printed against the result by
# `fsci run`; the reference of `fsci bench accuracy`, README "Accuracy studies"). The same
# digits are used by DuMux and FEATool, which cite John & Matthies 2001 and Nabh 1998; FEATool
# gives c_l = 0.010618937712 (the two differ by 1e-6 relative).
reference:
  source: "DFG 2D-1, John & Matthies 2001 / Nabh 1998"
  values:
    c_d: 5.57953523384
    c_l: 0.010618948146
