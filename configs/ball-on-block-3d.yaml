# A soft ball pressed deep into a softer block: one finite-deformation load step in which the
# semi-smooth Newton method finds the contact zone together with the geometric and material
# nonlinearity.
#
# Physics: a sphere octant (radius R = 1, Neo-Hooke E = 200, nu = 0.3; symmetry planes x = 0 and
# y = 0) starts 0.001 above a block 1.2 x 1.2 x 0.5 (Neo-Hooke E = 100, nu = 0.3) whose bottom
# is fixed and whose symmetry faces x = 0, y = 0 slide. The ball's top is pushed down by
# 0.15 R in a single step, so both bodies deform visibly. The meshes
# do not match: the ball's quad4 surface faces are the slave side, the block's top (7 x 7 quad4
# faces) the master side; segments come from clipping on auxiliary planes.
#
# What it teaches: contact between two deformable bodies with non-matching meshes, and the
# semi-smooth Newton method of Popp et al. (the paper's Algorithm 1): the active set is not
# searched in an outer loop but updated in every Newton iteration from
# z_j - c_n g_j > 0; once it stops changing the iteration is a plain Newton method and
# converges quadratically. c_n only steers the guesses: any c_n from 1e-5 E to 1e1 E gives the
# same iterations here.
#
# Expected (tests/coupling/contact/newton_3d_test.cpp): 5 Newton iterations, the active set
# settled after iteration 2 (24 active slave nodes), the residual falling
# 1.5e1 3.9 5.4e-1 2.4e-2 8.5e-5 7.3e-9 (quadratic at the end).
scene: ball-on-block-3d
dimension: 3
time: {end: 1.0, steps: 1}
fields:
  structure:
    bodies:
      - name: ball
        mesh: {generator: sphere-octant, center: [0, 0, 1.001], radius: 1, cells: 6, grading: 6}
        material: {model: neo-hooke, youngs_modulus: 200, poisson_ratio: 0.3}
      - name: block
        mesh: {generator: box, lower: [0, 0, -0.5], upper: [1.2, 1.2, 0], cells: [7, 7, 2], element: hex8}
        material: {model: neo-hooke, youngs_modulus: 100, poisson_ratio: 0.3}
    dirichlet:
      - {body: ball, boundary: symmetry_x, components: [x], value: 0}
      - {body: ball, boundary: symmetry_y, components: [y], value: 0}
      - {body: ball, boundary: top, components: [z], value: "-0.15*t"}
      - {body: block, boundary: xmin, components: [x], value: 0}
      - {body: block, boundary: ymin, components: [y], value: 0}
      - {body: block, boundary: zmin, components: [z], value: 0}
    output: {fields: [displacement, von_mises]}
  contact:
    pairs:
      # The ball is the slave (the curved, finer surface); c_n in stress per length.
      - {slave: ball/surface, master: block/zmax, c_n: 1000}
solver:
  newton: {max_iterations: 30}
