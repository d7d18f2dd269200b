# Cook's membrane: a tapered panel clamped on the left and sheared on the right, at large
# strain (compressible Neo-Hooke, plane strain, quasi-static).
#
# Physics: the trapezoid (0,0), (48,44), (48,60), (0,44) mm, unit thickness; the left edge
# x = 0 is clamped, the right edge x = 48 carries a uniform vertical traction of
# 1/16 N/mm^2 = 62.5 kPa (total 1 N over 16 mm) in the reference configuration (a dead load),
# applied in 10 equal load steps. Units: mm, N, MPa (N/mm^2).
#   Psi = mu/2 (Ibar_1 - 3) + kappa/4 (J^2 - 1 - 2 ln J),  Ibar_1 = J^(-2/3) tr C,
#   mu = 0.4225 MPa (E = 1.0985 MPa, nu = 0.3), kappa = E / (3 (1 - 2 nu)) = 0.915417 MPa;
# in plane strain F_33 = 1, and Ibar_1 uses the 3D J.
#
# What it teaches: a static analysis is a load-stepping run where time is the load parameter
# t in [0, 1] (here through the expression "0.0625*t"); Newton converges in ~4 iterations per
# step; the bending-dominated panel shows how Q1 (quad4) converges slowly and Q2 (quad9) fast.
# The monitor column `uy_tip` is the vertical displacement of the right edge's midpoint.
#
# Expected: u_y(48, 52) -> 14.74 mm on fine meshes (deal.II code gallery, "Quasi-Static
# Finite-Strain Compressible Elasticity", Pelteret & McBride 2016, doi:10.5281/zenodo.1228964,
# README table since 2021: Q2 at 16 x 16: 14.73, Q1 at 16 x 16: 14.49). With the settings below
# (quad9, 16 x 16) this run gives 14.73 mm. Try --set fields.structure.bodies[0].mesh.element=quad4
# to see the slower Q1 convergence, or technology: fbar with quad4 for the locking-free element.
scene: cooks-membrane
dimension: 2
time: {end: 1.0, steps: 10}          # the load parameter t goes 0 -> 1 in 10 steps
fields:
  structure:
    analysis: static
    bodies:
      - name: membrane
        mesh: {generator: cooks-membrane, cells: 16, element: quad9}
        material:
          model: neo-hooke             # linear | stvk | neo-hooke
          youngs_modulus: 1.0985       # MPa
          poisson_ratio: 0.3
        technology: standard           # fbar: locking-free quad4/hex8
    dirichlet:
      - {boundary: left, components: [x, y], value: 0}
    neumann:
      # Dead load: force per reference area, ramped with the load parameter t.
      - {boundary: right, type: dead-traction, value: [0, "0.0625*t"]}
    monitor:
      - {name: uy_tip, quantity: displacement, component: y, point: [48, 52]}
      - {name: ux_tip, quantity: displacement, component: x, point: [48, 52]}
      - {name: reaction_y, quantity: reaction, component: y, boundary: left}
    output: {fields: [displacement, stress, von_mises], stress_recovery: both}
solver:
  structure:
    newton: {max_iterations: 20, residual_tolerance: 1.0e-10, relative_tolerance: 1.0e-12}
output: {every: 1}
# The converged tip displacement (deal.II code gallery, Pelteret & McBride 2016, README table
# since 2021: Q2 at 32 and 64 elements per edge, 14.74 mm; Abaqus CPE4H on 36,864 cells gives
# 14.73 mm). Four digits: errors below ~3e-4 are below the reference's own rounding.
reference:
  source: "deal.II code gallery, Pelteret & McBride 2016"
  values:
    uy_tip: 14.74
