# Hertz point contact: an elastic sphere pressed onto a rigid plane, solved with frictionless
# dual mortar contact in 3D.
#
# Physics: a sphere of radius R = 1, linear elastic E = 200, nu = 0.3, modelled as the lower
# octant x, y >= 0, z <= 1 (the planes x = 0 and y = 0 are symmetry planes, held normal to
# themselves). Its top (the cut z = 1) is pushed down by 0.006 R in one static step onto the
# rigid plane z = 0. The slave surface is the octant's spherical face (quad4 faces); the
# multipliers are condensed with the dual basis and the active set is found by the semi-smooth
# Newton method together with the elasticity.
#
# The mesh is graded for the contact: `pole_zone: 0.11` is a zone of about 0.11 R around the
# lowest point meshed with `cells` uniform cells per direction (the contact radius is about
# 0.078 R), the cells growing by at most `growth` per cell away from it and into the depth.
# `cells` is the one refinement number (2, 4, 8: 0.7, 2.8, 5.5 cells across the radius).
#
# What it teaches: 3D mortar contact against a rigid plane (segmentation on an auxiliary plane,
# polygon clipping), symmetry boundary conditions, a mesh graded towards the contact, and that
# mortar contact is geometrically exact: it works on the current surface, which under the
# contact shrinks in area by about (1 - 2 nu)(1 + nu) p / E (2.9 % at the pole here), so the
# pressure per current area exceeds the small-strain theory's by that much.
#
# Expected (K.L. Johnson, Contact Mechanics, 1985: contact radius a = (3 F R / (4 E*))^(1/3),
# p0 = 3 F / (2 pi a^2), E* = E / (1 - nu^2) on a rigid plane): the force on the whole sphere is
# F = 4 x contact_force = 0.1408 on this mesh; Hertz for that load gives a = 0.0783,
# p0 = 10.96; this mesh gives max_contact_pressure 11.27 (+2.9 %, per current area; +0.41 % per
# reference area) with 11 active slave nodes in 4 Newton iterations. The contact radius from the
# nodal forces' second moment is +0.59 % off; cells 8 gives p0 +0.27 % and a +0.09 % (reference
# surface; tests/coupling/contact/hertz_test.cpp, hertz_long.cpp).
scene: hertz-3d
dimension: 3
time: {end: 1.0, steps: 1}
fields:
  structure:
    bodies:
      - name: body
        mesh: {generator: sphere-octant, center: [0, 0, 1], radius: 1, cells: 4, pole_zone: 0.11, growth: 1.5}
        material: {model: linear, youngs_modulus: 200, poisson_ratio: 0.3}
    dirichlet:
      - {boundary: symmetry_x, components: [x], value: 0}
      - {boundary: symmetry_y, components: [y], value: 0}
      - {boundary: top, components: [z], value: "-0.006*t"}
    output: {fields: [displacement, von_mises]}
  contact:
    pairs:
      - {slave: body/surface, master: {rigid_plane: {point: [0, 0, 0], normal: [0, 0, 1]}}}
