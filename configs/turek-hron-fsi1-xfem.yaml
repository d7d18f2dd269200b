# Turek & Hron FSI1 with the XFEM fluid: the same steady FSI problem as
# configs/turek-hron-fsi1.yaml (S. Turek, J. Hron, "Proposal for numerical benchmarking of
# fluid-structure interaction between an elastic object and laminar incompressible flow", in
# Fluid-Structure Interaction, LNCSE 53, Springer 2006, pp. 371-385), but the fluid mesh is a
# fixed Cartesian grid that knows neither the cylinder nor the flag: the flag's surface cuts it
# (the paper, section 5).
#
# Physics: the channel [0, 2.5] x [0, 0.41], the rigid cylinder (centre (0.2, 0.2), radius
# 0.05) and the elastic flag [0.249, 0.6] x [0.19, 0.21] clamped to it. Parabolic inflow with
# mean velocity U = 0.2, no slip on the walls, the cylinder and the flag, zero traction at the
# outflow. Fluid rho_f = 1000, nu_f = 1e-3 (Re = 20); flag St. Venant-Kirchhoff, rho_s = 1000,
# mu_s = 0.5e6, nu_s = 0.4 (E = 1.4e6).
#
# What it teaches: one word, `discretization: xfem`, makes the fluid the XFEM fluid (the default
# is the body-fitted fluid, which configs/turek-hron-fsi1.yaml moves with ALE). The structure is
# unchanged; the fluid section has no `interface` and no `mesh_motion`: the coupling hands the
# structure's interface (`wet`: top, tip and bottom of the flag) to the fluid, which embeds it
# in its mesh, re-cuts it in every coupling iteration with the positions the structure returned,
# imposes the structure's velocity there by the stress-based Lagrange multiplier (or Nitsche)
# and returns the consistent nodal forces on the structure's own surface nodes (eq. 50), so the
# interface mapping is the identity (mapping: matching). Two interfaces cut the fluid at once:
# the rigid cylinder (a config body) and the flag's surface.
#
# How the flag is embedded: the cut needs closed surfaces to tell fluid from structure, but the
# wet surface is open (its two ends are where the flag's top and bottom meet the cylinder). The
# fluid closes it by the chord through the flag's root, which lies inside the cylinder; the
# fluid is outside both bodies, so that chord, and the lens between it and the cylinder's arc,
# are in the cylinder's fictitious region and cut nothing (fluid/xfem/SurfaceClosure.hpp).
# Closing by the chord, not by the structure's curved root face set, keeps the coupling surface
# exactly the structure's interface (no extra structural nodes in the mapping).
#
# Mesh: `graded-rectangle` with cells of 3.5e-3 around the cylinder and along the flag
# (D/h = 29, 6 cells across the flag), growing to 8e-2 at the outflow: about 18,000 nodes with
# fluid, a Q1 stabilized fluid. The drag and lift on the whole body (cylinder + flag) are the monitor
# columns drag, lift (embedded.coupled.force with with_bodies: [cylinder]).
#
# Expected (Turek & Hron 2006, finest level): ux_A = 2.27e-5 m, uy_A = 8.209e-4 m, drag =
# 14.295 N/m, lift = 0.7638 N/m. Measured with this file (multiplier): ux_A -0.02 %, uy_A -2.6 %,
# drag +0.09 %, lift +0.4 %; 9 IQN-ILS coupling iterations, 8 s CPU (the ALE scene: 8
# iterations, 0.8 s on the same machine). With
# --set fields.fluid.embedded.method=nitsche: forces within 2 %, but uy_A +18 % (open).
# Both: tests/coupling/verification/turek_hron_fsi1_xfem_long.cpp.
scene: turek-hron-fsi1-xfem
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
    interface: wet                  # top, tip and bottom: embedded in the fluid
    monitor:
      - {name: ux_A, quantity: displacement, component: x, point: [0.6, 0.2]}
      - {name: uy_A, quantity: displacement, component: y, point: [0.6, 0.2]}
  fluid:
    discretization: xfem            # body-fitted (default) | xfem
    mesh:
      generator: graded-rectangle
      lower: [0.0, 0.0]
      upper: [2.5, 0.41]
      element: quad4
      # [position, cell size] knots: 3.5e-3 from just before the cylinder to behind the tip
      x: [[0.0, 0.02], [0.12, 0.0035], [0.65, 0.0035], [0.9, 0.03], [2.5, 0.08]]
      y: [[0.0, 0.01], [0.13, 0.0035], [0.28, 0.0035], [0.41, 0.01]]
    density: 1000
    viscosity: 1.0e-3               # kinematic; mu = 1 Pa s
    constants: {U: 0.2, H: 0.41}
    # The Laplacian viscous form (do-nothing outflow): the multiplier approximates the pseudo-
    # stress -p I + mu grad u, whose traction on a no-slip wall at rest equals the Cauchy
    # traction (there grad u^T n = grad(u.n) = 0: u = 0 along the wall and div u = 0), and the
    # steady flag is at rest.
    element: {technology: stabilized, viscous_form: laplacian}
    time_integration: {scheme: stationary}
    nonlinear: {stokes_initial_guess: true}
    dirichlet:
      - {boundary: xmin, velocity: ["1.5*U*y*(H - y)/(H/2)^2", 0]}
      - {boundary: ymin, velocity: [0, 0]}
      - {boundary: ymax, velocity: [0, 0]}
    embedded:
      method: lagrange-multiplier   # stress-based multiplier (the paper) | nitsche
      bodies:
        - name: cylinder
          shape: circle
          center: [0.2, 0.2]
          radius: 0.05
          segments: 512
          force: {prefix: cylinder_, reference_velocity: 0.2, reference_length: 0.1}
      coupled:                      # the structure's interface, handed over by the coupling
        # drag and lift on flag + cylinder; c = 2 F / (rho U^2 D)
        force: {reference_velocity: 0.2, reference_length: 0.1, with_bodies: [cylinder]}
    output: {fields: [velocity, pressure]}
coupling:
  algorithm: dirichlet-neumann      # monolithic is refused for the XFEM fluid (not built)
  scheme: serial
  # IQN-ILS: 9 coupling iterations; Aitken (--set coupling.acceleration=aitken) needs 45 here
  # (against 8 with the ALE fluid): the fluid's forces change a little unevenly with the
  # interface position because the cut does, which slows the secant estimate of one omega.
  acceleration: iqn-ils             # none | constant | aitken | iqn-ils | iqn-imvj
  relaxation: 0.5
  tolerance: 1.0e-6                 # relative interface residual |d~ - d| / |d~|
  max_iterations: 100
  mapping: matching                 # the same surface on both sides: the identity
solver:
  linear: {type: umfpack}
  newton: {max_iterations: 20, residual_tolerance: 1.0e-9, relative_tolerance: 1.0e-10}
