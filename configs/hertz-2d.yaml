# Hertz line contact: an elastic cylinder pressed onto a rigid plane (plane strain), solved with
# frictionless dual mortar contact.
#
# Physics: a cylinder of radius R = 1 (unit length out of plane), linear elastic E = 200,
# nu = 0.3, modelled as a quarter disk (the half x >= 0 of its lower half, the symmetry plane
# x = 0 held in x). Its top (the cut y = 1) is pushed down by 0.006 R in one static step onto
# the rigid plane y = 0. The contact pressure is the Lagrange multiplier on the slave surface
# (the disk's arc), condensed out of the system with the dual basis; the active set is found by
# the semi-smooth Newton method in the same iterations as the elasticity.
#
# What it teaches: a contact pair against a rigid plane (fields.contact), the built-in graded
# quarter disk (cells refine everything, grading concentrates cells at the lowest point), the
# contact monitor columns and output fields (contact_pressure, active, gap).
#
# Expected (K.L. Johnson, Contact Mechanics, 1985: half-width a = sqrt(4 P R / (pi E*)),
# p0 = sqrt(P E* / (pi R)), E* = E / (1 - nu^2) on a rigid plane): the load per unit length of
# the whole cylinder is P = 2 x contact_force = 0.553; Hertz for that load gives a = 0.0566,
# p0 = 6.22; this mesh gives max_contact_pressure 6.29 (+1.2 %) with 5 active nodes, in
# 4 Newton iterations. On refinement (cells 32, 64) the half-width fitted to the nodal pressures
# approaches Hertz (-4.5, -3.4, -1.9 %) and p0 settles 1.5 % above it, the half-space theory's
# own error at a / R = 0.057 (tests/coupling/contact/hertz_test.cpp).
scene: hertz-2d
dimension: 2
time: {end: 1.0, steps: 1}           # one static load step: contact is found in the iterations
fields:
  structure:
    bodies:
      - name: body
        mesh: {generator: quarter-disk, center: [0, 1], radius: 1, cells: 16, grading: 20}
        material: {model: linear, youngs_modulus: 200, poisson_ratio: 0.3}
    dirichlet:
      - {boundary: symmetry, components: [x], value: 0}
      - {boundary: top, components: [y], value: "-0.006*t"}
    output: {fields: [displacement, von_mises]}
  contact:
    pairs:
      # slave: the body's arc (face set "surface" of the quarter disk); master: a rigid
      # half-space below y = 0 whose normal points up, towards the body. c_n is left at its
      # default (E / mean slave face size): it steers the active-set guess only.
      - {slave: body/surface, master: {rigid_plane: {point: [0, 0], normal: [0, 1]}}}
