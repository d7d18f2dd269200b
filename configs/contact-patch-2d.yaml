# The contact patch test: two stacked elastic blocks with non-matching meshes, pressed together
# by a uniform displacement, must transmit a uniform contact pressure.
#
# Physics (after the solids4foam contact patch tutorial): two blocks 1 wide and 0.5 high each,
# plane strain, linear elastic E = 1e6, nu = 0 (so the blocks do not widen and nothing slides).
# The lower block is fixed at its bottom; the top of the upper block is moved down by
# Delta = 0.01 in one static step. The interface has 7 faces on the lower block and 5 on the
# upper one: the mortar segments cut across both meshes.
#
# What it teaches: a pair of two deformable bodies (slave and master face sets by body), why
# mortar methods pass the patch test that node-to-segment contact fails on non-matching meshes,
# and the contact_pressure output.
#
# Expected: the 1 m tall stack is strained uniformly by Delta / 1 = 0.01, so
# sigma_y = E / (1 - nu^2) x 0.01 = 1.0e4 everywhere (the exact solution; the tutorial's value):
# max_contact_pressure = 1.0e4 at every slave node and contact_force = 1.0e4 (per unit depth),
# to round-off (tests/coupling/contact/patch_scene_test.cpp asserts 1e-10 relative).
scene: contact-patch-2d
dimension: 2
time: {end: 1.0, steps: 1}
fields:
  structure:
    bodies:
      - name: upper
        mesh: {generator: rectangle, lower: [0, 0.5], upper: [1, 1], cells: [5, 3], element: quad4}
        material: {model: linear, youngs_modulus: 1.0e6, poisson_ratio: 0.0}
      - name: lower
        mesh: {generator: rectangle, lower: [0, 0], upper: [1, 0.5], cells: [7, 3], element: quad4}
        material: {model: linear, youngs_modulus: 1.0e6, poisson_ratio: 0.0}
    dirichlet:
      - {body: lower, boundary: ymin, value: [0, 0]}
      - {body: upper, boundary: ymax, value: [0, "-0.01*t"]}
    output: {fields: [displacement, von_mises]}
  contact:
    pairs:
      - {slave: upper/ymin, master: lower/ymax}
