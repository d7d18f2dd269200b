# DFG benchmark 2D-1 with the cylinder embedded in a Cartesian mesh (XFEM fluid): steady flow
# around a cylinder at Re = 20 (Schäfer & Turek 1996, NNFM 52), as configs/dfg-2d-1.yaml but
# on a fixed background grid that knows nothing of the cylinder.
#
# Physics: channel [0, 2.2] x [0, 0.41], cylinder of diameter D = 0.1 centred at (0.2, 0.2),
# parabolic inflow u = 4 U_m y (H - y)/H^2 (U_m = 0.3, mean 0.2), no-slip walls and cylinder,
# do-nothing outflow; rho = 1, nu = 1e-3, Re = 20.
#
# What it teaches: the paper's method on its own (section 3). The cylinder is a polyline (512
# segments, vertices on the circle) that cuts the Q1 background cells; only the fluid part of
# every cut cell is integrated (sub-triangles), the nodes inside the cylinder carry no
# equations, and u = 0 on the cylinder is imposed by the stress-based Lagrange multiplier
# (eq. 21-25), condensed cell by cell (eq. 83), with a face ghost penalty on the cut cells.
# (One addition to the paper's form: the continuity equation carries the interface term
# -(q, (u - g).n), as Nitsche's does; without it the lift depends on how the circle cuts the
# cells by tens of per cent. fluid/xfem/StressMultiplier.hpp says why.)
# The drag and lift are the integrals of the multiplier's traction n.sigma over the interface
# (the force the structure would receive, eq. 50). The mesh is graded towards the cylinder:
# `graded-rectangle` takes per axis [position, cell size] knots: 5e-3 around the cylinder
# (D/h = 20) and across the channel, 6e-2 at the outflow (30,129 DOFs). Switch to Nitsche with
# --set fields.fluid.embedded.method=nitsche.
#
# Expected (reference, John & Matthies 2001 as used by DuMux and FEATool): c_d = 5.57953523384,
# c_l = 0.010618948146, Delta p = p_front - p_back = 0.11752016697. This mesh
# (tests/fluid/xfem/xfem_dfg_test.cpp): multiplier c_d 5.59041 (+1.9e-3), c_l 0.010531
# (-0.8 %), Delta p 0.116845 (-5.7e-3), 5 Newton iterations; Nitsche c_d 5.59126
# (+2.1e-3), c_l 0.010956 (+3.2 %). Under refinement (tests/fluid/xfem/xfem_dfg_long.cpp, 8k to
# 84k DOFs) the drag error falls from 9e-3 to 6e-4 (multiplier), 7e-4 (Nitsche), the lift error to
# +0.4 % (multiplier) and +1.7 % (Nitsche); in between the lift scatters by a few per cent with
# the cut position for both methods: it is 0.2 % of the drag, a sum of local tractions of both
# signs.
scene: dfg-2d-1-xfem
dimension: 2
time: {end: 1.0, steps: 1}          # one stationary solve
fields:
  fluid:
    mesh:
      generator: graded-rectangle
      lower: [0.0, 0.0]
      upper: [2.2, 0.41]
      element: quad4
      x: [[0.0, 0.015], [0.13, 0.005], [0.27, 0.005], [0.5, 0.015], [2.2, 0.06]]
      y: [[0.0, 0.005], [0.41, 0.005]]
    density: 1.0
    viscosity: 1.0e-3
    constants: {U_m: 0.3, H: 0.41}
    element: {technology: stabilized, viscous_form: laplacian}   # laplacian: do-nothing outflow
    time_integration: {scheme: stationary}
    nonlinear: {linearization: newton, stokes_initial_guess: true}
    dirichlet:
      - {boundary: xmin, velocity: ["4*U_m*y*(H - y)/H^2", 0]}
      - {boundary: ymin, velocity: [0, 0]}
      - {boundary: ymax, velocity: [0, 0]}
    embedded:
      method: lagrange-multiplier   # stress-based multiplier (the paper) | nitsche
      ghost_penalty: {velocity: 0.05, pressure: 0.05}
      bodies:
        - name: cylinder
          shape: circle
          center: [0.2, 0.2]
          radius: 0.05
          segments: 512
          # c = 2 F / (rho U_mean^2 D): monitor columns drag, lift, c_d, c_l
          force: {reference_velocity: 0.2, reference_length: 0.1}
      output: {cut_cells: true}     # fluid_cut_fluid_cells.xdmf: the integration cells
    points:
      - {name: p_front, position: [0.15, 0.2], quantity: pressure}
      - {name: p_back, position: [0.25, 0.2], quantity: pressure}
    output: {fields: [velocity, pressure]}
solver:
  linear: {type: umfpack}
  newton: {max_iterations: 15, residual_tolerance: 1.0e-11, relative_tolerance: 1.0e-10}
