# Ironing: a stiff half cylinder pressed into a soft block and dragged along it, frictionless,
# both bodies deformable, large sliding over many master faces.
#
# Physics: the "iron" is the lower half of a cylinder (radius 0.5, length 0.5 along y,
# Neo-Hooke E = 1000, nu = 0.3) starting 0.001 above a block 3 x 0.5 x 0.5 (Neo-Hooke E = 100,
# nu = 0.3, 18 x 3 x 3 hex8) fixed at its bottom. The iron's top is moved down by 0.1 over
# t in [0, 1] and then 1.5 along x over t in [1, 2] (three times the contact zone's width, over
# nine of the block's faces). y is held on the block's faces y = 0 and y = 0.5 and on the
# iron's top (a nearly plane-strain 3D problem); quasi-static steps.
#
# What it teaches: two deformable bodies with non-matching meshes, a contact zone that moves
# across master element edges (search redone every iteration, segments re-clipped), time-
# dependent prescribed motions with min/max expressions, reaction monitors.
#
# Expected (tests/coupling/contact/ironing_test.cpp): every step converges in 3-5 Newton
# iterations; 9 active slave nodes after the indentation, 15 while sliding (no node lost at the
# block's element edges); penetration at active nodes below 3e-10 (round-off of the gap rows);
# the total contact force (6.0 while sliding) equals the support reaction under the block and
# the reaction at the iron's top to 3e-9 relative. Frictionless: the horizontal force is only
# the push of the bulge ahead of the iron (|fx| below 0.7 % of the normal force).
scene: ironing-3d
dimension: 3
time: {end: 2.0, dt: 0.1}
fields:
  structure:
    bodies:
      - name: iron
        mesh: {generator: half-cylinder, center: [0.5, 0.25, 0.501], radius: 0.5, length: 0.5, cells: 3, cells_length: 2, grading: 3}
        material: {model: neo-hooke, youngs_modulus: 1000, poisson_ratio: 0.3}
      - name: block
        mesh: {generator: box, lower: [0, 0, -0.5], upper: [3, 0.5, 0], cells: [18, 3, 3], element: hex8}
        material: {model: neo-hooke, youngs_modulus: 100, poisson_ratio: 0.3}
    dirichlet:
      - {body: iron, boundary: top, value: ["1.5*max(t - 1, 0)", 0, "-0.1*min(t, 1)"]}
      - {body: block, boundary: zmin, value: 0}
      - {body: block, boundary: ymin, components: [y], value: 0}
      - {body: block, boundary: ymax, components: [y], value: 0}
    monitor:
      - {name: fx_iron, quantity: reaction, component: x, body: iron, boundary: top}
      - {name: fz_iron, quantity: reaction, component: z, body: iron, boundary: top}
      - {name: fz_block, quantity: reaction, component: z, body: block, boundary: zmin}
    output: {fields: [displacement, von_mises]}
  contact:
    pairs:
      # slave: the iron's curved face (the finer, curved side); master: the block's top.
      - {slave: iron/surface, master: block/zmax}
solver:
  newton: {max_iterations: 30}
output: {every: 2}
