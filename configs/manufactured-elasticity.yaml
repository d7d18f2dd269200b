# A manufactured solution of linear elasticity: the smallest scene whose exact answer is known,
# for convergence studies (`fsci bench accuracy`, README "Accuracy studies").
#
# Physics: the unit square, plane strain, small-strain Hooke (E = 1, nu = 0.3), no body force,
# every edge's displacement prescribed as
#   u = (exp(x) cos(y), -exp(x) sin(y)),
# the real and (negated) imaginary part of the analytic function exp(z), z = x + iy. Such a
# field is divergence-free and curl-free with harmonic components, so div sigma = mu Lap u +
# (lambda + mu) grad div u = 0: it is the exact solution for any lambda, mu, and the finite
# element solution converges to it.
#
# What it teaches: a verification scene. The strain energy W = 1/2 int sigma : eps = mu int
# eps : eps (div u = 0), with eps = grad u and eps : eps = 2 exp(2x), is exactly
#   W = mu (e^2 - 1) = 6.38905609893065 / 2.6 = 2.4573292688194805
# (mu = E / (2 (1 + nu)) = 1/2.6). The energy error of a conforming element of order p falls as
# h^(2p): quad4 (p = 1) order 2, quad9 (p = 2) order 4.
#
# Expected (this scene, measured): quad4 at refine 1, 2, 4, 8 (2 x 2 ... 16 x 16 cells):
# W = 2.414332, 2.446243, 2.454537, 2.456630 (relative errors -1.7e-2, -4.5e-3, -1.1e-3,
# -2.8e-4: order 1.96, 1.99, 2.00); quad9: 2.4573080, 2.4573280, 2.4573292, 2.45732926 (errors
# -8.7e-6, -5.1e-7, -3.1e-8, -1.9e-9: order 4.1, 4.0, 4.0). Try
#   fsci bench accuracy configs/manufactured-elasticity.yaml \
#     --vary fields.structure.bodies[0].mesh.element=quad4,quad9 \
#     --vary fields.structure.bodies[0].mesh.refine=1,2,4,8
scene: manufactured-elasticity
dimension: 2
time: {end: 1.0, steps: 1}           # one static solve (the problem is linear)
fields:
  structure:
    analysis: static
    bodies:
      - name: square
        mesh: {generator: rectangle, lower: [0, 0], upper: [1, 1], cells: [2, 2], refine: 4,
               element: quad4}
        material: {model: linear, youngs_modulus: 1.0, poisson_ratio: 0.3}
    dirichlet:
      - {boundary: xmin, value: ["exp(x)*cos(y)", "-exp(x)*sin(y)"]}
      - {boundary: xmax, value: ["exp(x)*cos(y)", "-exp(x)*sin(y)"]}
      - {boundary: ymin, value: ["exp(x)*cos(y)", "-exp(x)*sin(y)"]}
      - {boundary: ymax, value: ["exp(x)*cos(y)", "-exp(x)*sin(y)"]}
    monitor:
      - {name: energy, quantity: strain_energy}
      - {name: ux_center, quantity: displacement, component: x, point: [0.5, 0.5]}
    output: {fields: [displacement, von_mises]}
# The exact values (derived above; u_x(0.5, 0.5) = exp(0.5) cos(0.5)), measured against by
# `fsci run` (printed with the result) and `fsci bench accuracy`.
reference:
  source: "exact: the manufactured solution u = (exp(x) cos y, -exp(x) sin y)"
  values:
    energy: 2.4573292688194805
    ux_center: 1.4468890365841693
