// A rigid surface mesh as the master (`master: {rigid_mesh: ...}`, the channel wall of the
// paper's examples): an elastic block (E = 1e6, nu = 0, 0.5 tall, its top held and pushed down
// by Delta = 0.01) pressed onto a rigid obstacle carries the uniform pressure
// sigma = E Delta / 0.5 = 2.0e4 (nu = 0: no lateral strain; the contact patch test's exact
// solution, solids4foam contactPatchTest). The obstacle is a rigid plane, a rigid mesh whose
// faces do not match the block's (2D: 7 faces under 5, 3D: 5 x 5 under 3 x 3), and the same
// mesh moved up by Delta with the block's top held still: every slave multiplier is 2.0e4 to
// 1e-10 relative in all three, and so is the total force (2.0e4 times the contact length or
// area, 1).
#include <gtest/gtest.h>

#include <string>

#include "ContactRun.hpp"

namespace fsci {
namespace {

enum class Obstacle { plane, mesh, moving_mesh };

std::string block_on(int dim, Obstacle o) {
  const bool d3 = dim == 3;
  const std::string block =
      d3 ? "{generator: box, lower: [0, 0, 0], upper: [1, 1, 0.5], cells: [3, 3, 2], element: "
           "hex8}"
         : "{generator: rectangle, lower: [0, 0], upper: [1, 0.5], cells: [5, 2], element: "
           "quad4}";
  const std::string obstacle_mesh =
      d3 ? "{generator: box, lower: [-0.5, -0.5, -0.5], upper: [1.5, 1.5, 0], cells: [5, 5, 1], "
           "element: hex8}"
         : "{generator: rectangle, lower: [-0.5, -0.5], upper: [1.5, 0], cells: [7, 1], "
           "element: quad4}";
  const std::string top = d3 ? "zmax" : "ymax", bottom = d3 ? "zmin" : "ymin";
  const std::string push = o == Obstacle::moving_mesh ? "0" : "\"-0.01*t\"";
  std::string master;
  if (o == Obstacle::plane)
    master = d3 ? "{rigid_plane: {point: [0, 0, 0], normal: [0, 0, 1]}}"
                : "{rigid_plane: {point: [0, 0], normal: [0, 1]}}";
  else
    master = "{rigid_mesh: {mesh: " + obstacle_mesh + ", boundary: " + top +
             (o == Obstacle::moving_mesh
                  ? std::string(", displacement: [0, ") + (d3 ? "0, " : "") + "\"0.01*t\"]"
                  : std::string()) +
             "}}";
  return "scene: rigid-mesh\ndimension: " + std::to_string(dim) +
         "\ntime: {end: 1.0, steps: 1}\nfields:\n  structure:\n    bodies:\n"
         "      - name: block\n        mesh: " +
         block +
         "\n        material: {model: linear, youngs_modulus: 1.0e6, poisson_ratio: 0.0}\n"
         "    dirichlet:\n      - {boundary: " +
         top + ", value: [0, " + (d3 ? "0, " : "") + push +
         "]}\n  contact:\n    pairs:\n      - {slave: block/" + bottom + ", master: " + master +
         "}\n";
}

TEST(RigidMeshMaster, SamePressureAsOnTheRigidPlane) {
  constexpr double p = 2.0e4;
  for (int dim : {2, 3})
    for (Obstacle o : {Obstacle::plane, Obstacle::mesh, Obstacle::moving_mesh}) {
      SCOPED_TRACE("dim " + std::to_string(dim) + ", obstacle " + std::to_string(int(o)));
      test::ContactRun run(block_on(dim, o));
      ASSERT_TRUE(run.run());
      const contact::ContactPair& cp = run.pair();
      EXPECT_EQ(cp.plane, o == Obstacle::plane);
      EXPECT_EQ(cp.slave.num_nodes(), dim == 2 ? 6 : 16);
      for (int j = 0; j < cp.slave.num_nodes(); ++j) {
        EXPECT_TRUE(cp.active[j]) << "slave node " << j;
        EXPECT_NEAR(cp.z[j], p, 1e-10 * p) << "slave node " << j;
      }
      EXPECT_NEAR(run.contact->contact_force().norm(), p, 1e-10 * p);
      EXPECT_LT(run.contact->max_penetration(), 1e-12);
      EXPECT_LE(run.newton.back().iterations, 3);
    }
}

}  // namespace
}  // namespace fsci
