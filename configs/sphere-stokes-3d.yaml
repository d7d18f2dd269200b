# A sphere in Stokes flow, embedded in a hexahedral background mesh (XFEM fluid, 3D): uniform
# flow U past a fixed sphere of radius a at Reynolds number rho U 2a / mu = 1e-3.
#
# Physics: Stokes' solution (Stokes 1851; e.g. Happel & Brenner, Low Reynolds Number
# Hydrodynamics, 1965, sec. 4-17) for a sphere of radius a at the origin in a flow U e_x:
#   u = U e_x - (3a/4) U (e_x/r + x x_vec/r^3) - (a^3/4) U (e_x/r^3 - 3 x x_vec/r^5),
#   p = -(3/2) mu a U x / r^3,
# with the drag F = 6 pi mu a U. The domain is a box around the sphere, and the box boundary
# carries this unbounded solution (its velocity on the inflow and side faces, its traction
# sigma e_x on the outflow face x = 1.5), so the drag of the box problem is exactly 6 pi mu a U:
# no wall correction is needed (the correction factor is 1 by construction; with no-slip walls
# instead the drag would grow, e.g. by Haberman & Sayre's factor in a tube). Symmetry: only the
# quarter y >= 0, z >= 0 is meshed, with u_y = 0 on y = 0 and u_z = 0 on z = 0 (the other
# components free, which is the symmetry condition of the symmetric viscous form), and the
# monitored force is a quarter of the sphere's. Re = 1e-3: the convective term changes the drag
# by O(Re), far below the discretization error (steady Navier-Stokes is solved).
#
# What it teaches: the XFEM fluid in 3D. The sphere is an icosphere (20 * 4^3 triangles,
# vertices on the sphere) that cuts the hex8 background cells, including the cells on the
# symmetry planes, which the sphere crosses; the fluid part of every cut cell is integrated by
# sub-tetrahedra, the no-slip condition imposed by the stress-based multiplier (the paper,
# eq. 21-25, 83), the ghost penalty on the faces of cut cells. Output: velocity, pressure and
# the cut cells (fluid_cut_*.xdmf) for ParaView.
#
# Expected: 4 * drag = 6 pi mu a U = 9.42478e-3 (a = 0.5, U = 1e-3, mu = 1) within 5 % (the
# issue's bound). This mesh (cells 0.1 near the sphere, D/h = 10; 16,900 DOFs;
# tests/fluid/xfem/xfem_sphere_test.cpp): 4 * drag = 9.44270e-3 (+0.19 %), 2 Newton iterations.
# Switch to Nitsche with --set fields.fluid.embedded.method=nitsche.
scene: sphere-stokes-3d
dimension: 3
time: {end: 1.0, steps: 1}          # one stationary solve
fields:
  fluid:
    mesh:
      generator: graded-box
      lower: [-1.5, 0.0, 0.0]
      upper: [1.5, 1.5, 1.5]
      element: hex8
      # [position, cell size] knots: 0.1 around the sphere, 0.2 at the box faces
      x: [[-1.5, 0.2], [-0.6, 0.1], [0.6, 0.1], [1.5, 0.2]]
      y: [[0.0, 0.1], [0.6, 0.1], [1.5, 0.2]]
      z: [[0.0, 0.1], [0.6, 0.1], [1.5, 0.2]]
    density: 1.0
    viscosity: 1.0                  # rho = 1: mu = 1
    constants: {a: 0.5, U: 1.0e-3, mu: 1.0}
    element: {technology: stabilized, viscous_form: symmetric}
    time_integration: {scheme: stationary}
    dirichlet:                      # later entries win on shared nodes
      - {boundary: ymin, velocity: [free, 0, free]}       # symmetry plane y = 0
      - {boundary: zmin, velocity: [free, free, 0]}       # symmetry plane z = 0
      # Stokes' solution on the inflow face and the far side faces
      - boundary: xmin
        velocity:
          - "U*(1 - 3*a/4*(1/sqrt(x^2+y^2+z^2) + x^2/sqrt(x^2+y^2+z^2)^3) - a^3/4*(1/sqrt(x^2+y^2+z^2)^3 - 3*x^2/sqrt(x^2+y^2+z^2)^5))"
          - "3*a*U/4*x*y*(a^2 - x^2 - y^2 - z^2)/sqrt(x^2+y^2+z^2)^5"
          - "3*a*U/4*x*z*(a^2 - x^2 - y^2 - z^2)/sqrt(x^2+y^2+z^2)^5"
      - boundary: ymax
        velocity:
          - "U*(1 - 3*a/4*(1/sqrt(x^2+y^2+z^2) + x^2/sqrt(x^2+y^2+z^2)^3) - a^3/4*(1/sqrt(x^2+y^2+z^2)^3 - 3*x^2/sqrt(x^2+y^2+z^2)^5))"
          - "3*a*U/4*x*y*(a^2 - x^2 - y^2 - z^2)/sqrt(x^2+y^2+z^2)^5"
          - "3*a*U/4*x*z*(a^2 - x^2 - y^2 - z^2)/sqrt(x^2+y^2+z^2)^5"
      - boundary: zmax
        velocity:
          - "U*(1 - 3*a/4*(1/sqrt(x^2+y^2+z^2) + x^2/sqrt(x^2+y^2+z^2)^3) - a^3/4*(1/sqrt(x^2+y^2+z^2)^3 - 3*x^2/sqrt(x^2+y^2+z^2)^5))"
          - "3*a*U/4*x*y*(a^2 - x^2 - y^2 - z^2)/sqrt(x^2+y^2+z^2)^5"
          - "3*a*U/4*x*z*(a^2 - x^2 - y^2 - z^2)/sqrt(x^2+y^2+z^2)^5"
    traction:                       # sigma e_x of Stokes' solution (symmetric form)
      - boundary: xmax
        value:
          - "3*mu*a*U*x/(2*sqrt(x^2+y^2+z^2)^7)*(3*x^2*(x^2+y^2+z^2) - a^2*(2*x^2 - 3*y^2 - 3*z^2))"
          - "3*mu*a*U*y/(2*sqrt(x^2+y^2+z^2)^7)*(3*x^2*(x^2+y^2+z^2) - 4*a^2*x^2 + a^2*(y^2 + z^2))"
          - "3*mu*a*U*z/(2*sqrt(x^2+y^2+z^2)^7)*(3*x^2*(x^2+y^2+z^2) - 4*a^2*x^2 + a^2*(y^2 + z^2))"
    embedded:
      method: lagrange-multiplier   # stress-based multiplier (the paper) | nitsche
      bodies:
        - name: sphere
          shape: sphere
          center: [0, 0, 0]
          radius: 0.5
          refinement: 3             # icosphere: 1280 triangles
          # c = 2 F / (rho U^2 L depth) with L = depth = 1: monitor c_d = 2 drag / U^2
          force: {reference_velocity: 1.0e-3, reference_length: 1.0}
      output: {cut_cells: true}
    output: {fields: [velocity, pressure]}
solver:
  linear: {type: umfpack}
  newton: {max_iterations: 10, residual_tolerance: 1.0e-14, relative_tolerance: 1.0e-10}
