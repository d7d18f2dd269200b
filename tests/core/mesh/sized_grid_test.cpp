// Sized grids (core/mesh/generators/SizedGrid.hpp): breakpoints that end exactly on the bounds,
// cell counts round(int dx / h), cell lengths that follow the size function, the tensor-product
// meshes in 2D and 3D with their face sets, and the config's errors.
#include <gtest/gtest.h>

#include <cmath>

#include "core/config/Config.hpp"
#include "core/config/InputError.hpp"
#include "core/mesh/Mesh.hpp"
#include "core/mesh/MeshFromConfig.hpp"
#include "core/mesh/generators/SizedGrid.hpp"

namespace fsci::core {
namespace {

TEST(SizedGrid, ConstantSizeGivesAUniformAxis) {
  const auto b = sized_breakpoints(0.0, 2.2, {{{1.0, 0.1}}});
  ASSERT_EQ(b.size(), 23u);
  EXPECT_EQ(b.front(), 0.0);
  EXPECT_EQ(b.back(), 2.2);
  for (size_t i = 1; i < b.size(); ++i) EXPECT_NEAR(b[i] - b[i - 1], 0.1, 1e-9);
}

TEST(SizedGrid, CellsFollowTheSizeFunction) {
  // h(x) = 0.005 on [0.13, 0.27], linear to 0.015 at 0 and 0.5, to 0.06 at 2.2 (the DFG
  // background of configs/dfg-2d-1-xfem.yaml): int dx / h = 14/0.005 + the graded parts.
  const SizeKnots k = {{0.0, 0.015}, {0.13, 0.005}, {0.27, 0.005}, {0.5, 0.015}, {2.2, 0.06}};
  const auto b = sized_breakpoints(0.0, 2.2, k);
  auto h = [&](double x) {
    for (size_t i = 1; i < k.size(); ++i)
      if (x <= k[i][0]) {
        const double t = (x - k[i - 1][0]) / (k[i][0] - k[i - 1][0]);
        return (1 - t) * k[i - 1][1] + t * k[i][1];
      }
    return k.back()[1];
  };
  // Exact int dx / h for piecewise-linear h: sum of L / (h1 - h0) ln(h1 / h0) (or L / h).
  double s = 0;
  for (size_t i = 1; i < k.size(); ++i) {
    const double L = k[i][0] - k[i - 1][0], h0 = k[i - 1][1], h1 = k[i][1];
    s += h0 == h1 ? L / h0 : L / (h1 - h0) * std::log(h1 / h0);
  }
  EXPECT_EQ(static_cast<long>(b.size()) - 1, std::lround(s));
  EXPECT_EQ(b.front(), 0.0);
  EXPECT_EQ(b.back(), 2.2);
  for (size_t i = 1; i < b.size(); ++i) {
    const double len = b[i] - b[i - 1], mid = 0.5 * (b[i] + b[i - 1]);
    ASSERT_GT(len, 0);
    EXPECT_NEAR(len / h(mid), 1.0, 0.01) << "cell " << i;
  }
}

TEST(SizedGrid, RejectsBadKnots) {
  EXPECT_THROW(sized_breakpoints(0, 1, {}), std::invalid_argument);
  EXPECT_THROW(sized_breakpoints(0, 1, {{{0.5, 0.0}}}), std::invalid_argument);
  EXPECT_THROW(sized_breakpoints(0, 1, {{{0.5, 0.1}, {0.5, 0.2}}}), std::invalid_argument);
}

TEST(SizedGrid, RectangleAndBoxFromConfig) {
  Config c = Config::from_string(
      "m2: {generator: graded-rectangle, upper: [2, 1], element: quad4, x: [[0, 0.25]],\n"
      "     y: [[0, 0.5], [1, 0.125]]}\n"
      "m3: {generator: graded-box, element: hex8, x: [[0, 0.5]], y: [[0, 0.25]], z: [[0, 1]]}\n",
      "sized.yaml");
  const Mesh m2 = mesh_from_config(c.root().child("m2"), 2, ".");
  // x: 2 / 0.25 = 8 cells; y: int dy / h = ln(4) / 0.375 = 3.70 -> 4 cells.
  EXPECT_EQ(m2.blocks[0].num_cells(), 8 * 4);
  for (const char* f : {"xmin", "xmax", "ymin", "ymax"}) EXPECT_NE(m2.find_face_set(f), nullptr);
  const Mesh m3 = mesh_from_config(c.root().child("m3"), 3, ".");
  EXPECT_EQ(m3.blocks[0].num_cells(), 2 * 4 * 1);
  EXPECT_EQ(m3.num_nodes(), 3 * 5 * 2);
  for (const char* f : {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"})
    EXPECT_NE(m3.find_face_set(f), nullptr);
}

TEST(SizedGrid, ConfigErrorsNameTheKnot) {
  Config c = Config::from_string(
      "m: {generator: graded-rectangle, element: quad4, x: [[0, 0.25], [0, 0.1]], y: [[0, 1]]}\n",
      "bad.yaml");
  try {
    mesh_from_config(c.root().child("m"), 2, ".");
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("bad.yaml:1:"), std::string::npos) << w;
    EXPECT_NE(w.find("knot positions must increase"), std::string::npos) << w;
  }
}

}  // namespace
}  // namespace fsci::core
