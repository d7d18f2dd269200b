# Hertz point contact: an elastic sphere pressed onto a rigid plane, solved with frictionless
# dual mortar contact in 3D.
#
# Physics: a sphere of radius R = 1, linear elastic E = 200, nu = 0.3, modelled as the lower
# octant x, y >= 0, z <= 1 (the planes x = 0 and y = 0 are symmetry planes, held normal to
# themselves). Its top (the cut z = 1) is pushed down by 0.012 R in one static step onto the
# rigid plane z = 0. The slave surface is the octant's spherical face (quad4 faces); the
# multipliers are condensed with the dual basis and the active set is found by the semi-smooth
# Newton method together with the elasticity.
#
# What it teaches: 3D mortar contact against a rigid plane (segmentation on an auxiliary plane,
# polygon clipping), symmetry boundary conditions, the built-in graded sphere octant.
#
# Expected (K.L. Johnson, Contact Mechanics, 1985: contact radius a = (3 F R / (4 E*))^(1/3),
# p0 = 3 F / (2 pi a^2), E* = E / (1 - nu^2) on a rigid plane): the force on the whole sphere is
# F = 4 x contact_force = 0.378 on this mesh; Hertz for that load gives a = 0.109, p0 = 15.23;
# this mesh gives max_contact_pressure 15.59 (+2.4 %) with 4 active slave nodes, in 4 Newton
# iterations. Finer meshes (cells 8, 10) keep p0 within +1.0 / +3.0 %; the contact radius fitted
# to the nodal pressures is -16, -3.9, -5.1 % off: this octant mesh puts too few nodes into the
# contact zone for the radius (tests/coupling/contact/hertz_test.cpp, hertz_long.cpp).
scene: hertz-3d
dimension: 3
time: {end: 1.0, steps: 1}
fields:
  structure:
    bodies:
      - name: body
        mesh: {generator: sphere-octant, center: [0, 0, 1], radius: 1, cells: 6, grading: 6}
        material: {model: linear, youngs_modulus: 200, poisson_ratio: 0.3}
    dirichlet:
      - {boundary: symmetry_x, components: [x], value: 0}
      - {boundary: symmetry_y, components: [y], value: 0}
      - {boundary: top, components: [z], value: "-0.012*t"}
    output: {fields: [displacement, von_mises]}
  contact:
    pairs:
      - {slave: body/surface, master: {rigid_plane: {point: [0, 0, 0], normal: [0, 0, 1]}}}
