# A 3D cantilever under a follower pressure: large deflection of a nearly incompressible
# beam whose load turns with the deforming surface.
#
# Physics: the beam [0, 10] x [0, 1] x [0, 1] is clamped at x = 0; a pressure p(t) = 0.5 t
# (force per current area, along the current inward normal) acts on its top face z = 1 and
# rises with the load parameter t from 0 to 1 over 10 load steps. Compressible Neo-Hooke,
# E = 1.0e3, nu = 0.45 (consistent units); hex8 with the F-bar technology, which keeps the
# nearly incompressible bending free of volumetric locking.
#
# What it teaches: a 3D static analysis, the follower-pressure load (its tangent is not
# symmetric, so the solver is chosen automatically as UMFPACK), F-bar for hex8, and monitors of
# the tip position. With a dead load (type: dead-traction, value: [0, 0, "-0.5*t"]) the tip
# would deflect slightly less, since the follower load keeps pushing normal to the rotating
# top face.
#
# Expected: the tip (10, 0.5, 0.5) swings down by 6.32 and towards the clamp by 2.71 (a
# large rotation; the linear estimate q L^4 / (8 E I) = 7.5 overshoots); Newton needs 6
# iterations per load step. For small loads (and nu = 0) the tip deflection follows Timoshenko
# beam theory, q L^4 / (8 E I) + q L^2 / (2 k G A) with q = p * 1, I = 1/12, k = 5/6 (checked in
# tests/structure/verification/scene_configs_test.cpp with the linear material on hex27).
scene: beam-3d
dimension: 3
time: {end: 1.0, steps: 10}
fields:
  structure:
    analysis: static
    bodies:
      - name: beam
        mesh: {generator: box, lower: [0, 0, 0], upper: [10, 1, 1], cells: [20, 2, 2], element: hex8}
        material: {model: neo-hooke, youngs_modulus: 1.0e3, poisson_ratio: 0.45}
        technology: fbar
    dirichlet:
      - {boundary: xmin, components: [x, y, z], value: 0}
    neumann:
      - {boundary: zmax, type: follower-pressure, value: "0.5*t"}
    monitor:
      - {name: uz_tip, quantity: displacement, component: z, point: [10, 0.5, 0.5]}
      - {name: ux_tip, quantity: displacement, component: x, point: [10, 0.5, 0.5]}
      - {name: reaction_z, quantity: reaction, component: z, boundary: xmin}
    output: {fields: [displacement, stress, von_mises]}
output: {every: 1}
