// Sized grids (core/mesh/generators/SizedGrid.hpp): breakpoints that end exactly on the bounds,
// cell counts round(int dx / h), cell lengths that follow the size function, the tensor-product
// meshes in 2D and 3D with their face sets, `refine:` (every knot's size divided by it), and the
// config's errors.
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

TEST(SizedGrid, RefineDividesEveryKnotsCellSize) {
  // `refine: F` divides every knot's size by F: each axis gets round(F int dx / h) cells, each
  // about h(x) / F long (the DFG background of configs/dfg-2d-1-xfem.yaml along x).
  const char* base =
      "{generator: graded-rectangle, upper: [2.2, 0.41], element: quad4,\n"
      " x: [[0.0, 0.015], [0.13, 0.005], [0.27, 0.005], [0.5, 0.015], [2.2, 0.06]],\n"
      " y: [[0.0, 0.005], [0.41, 0.005]]";
  const SizeKnots kx = {{0.0, 0.015}, {0.13, 0.005}, {0.27, 0.005}, {0.5, 0.015}, {2.2, 0.06}};
  double sx = 0;  // exact int dx / h for piecewise-linear h
  for (size_t i = 1; i < kx.size(); ++i) {
    const double L = kx[i][0] - kx[i - 1][0], h0 = kx[i - 1][1], h1 = kx[i][1];
    sx += h0 == h1 ? L / h0 : L / (h1 - h0) * std::log(h1 / h0);
  }
  const double sy = 0.41 / 0.005;  // 82 cells across
  for (double f : {0.5, 1.0, 1.5, 2.0, 4.0}) {
    const std::string text = std::string("m: ") + base + (f == 1.0 ? "" : ", refine: ") +
                             (f == 1.0 ? "" : std::to_string(f)) + "}\n";
    Config c = Config::from_string(text, "refine.yaml");
    const Mesh m = mesh_from_config(c.root().child("m"), 2, ".");
    const long nx = std::lround(f * sx), ny = std::lround(f * sy);
    EXPECT_EQ(static_cast<long>(m.blocks[0].num_cells()), nx * ny) << "refine " << f;
    EXPECT_EQ(sized_cell_count(0.0, 2.2,
                               {{{0.0, 0.015 / f},
                                 {0.13, 0.005 / f},
                                 {0.27, 0.005 / f},
                                 {0.5, 0.015 / f},
                                 {2.2, 0.06 / f}}}),
              static_cast<double>(nx));
  }
  // Cell lengths follow h(x) / F (refine 2: half the shipped sizes, within 1 %).
  SizeKnots half = kx;
  for (auto& k : half) k[1] /= 2;
  const auto b = sized_breakpoints(0.0, 2.2, half);
  ASSERT_EQ(static_cast<long>(b.size()) - 1, std::lround(2 * sx));
  for (size_t i = 1; i < b.size(); ++i) {
    const double mid = 0.5 * (b[i] + b[i - 1]);
    double h = half.back()[1];
    for (size_t j = 1; j < half.size(); ++j)
      if (mid <= half[j][0]) {
        const double t = (mid - half[j - 1][0]) / (half[j][0] - half[j - 1][0]);
        h = (1 - t) * half[j - 1][1] + t * half[j][1];
        break;
      }
    EXPECT_NEAR((b[i] - b[i - 1]) / h, 1.0, 0.01) << "cell " << i;
  }
  // The box: every axis refined alike (2 x 4 x 1 cells at refine 1, 4 x 8 x 2 at refine 2).
  Config c3 = Config::from_string(
      "m: {generator: graded-box, element: hex8, x: [[0, 0.5]], y: [[0, 0.25]], z: [[0, 1]],\n"
      "    refine: 2}\n",
      "box.yaml");
  EXPECT_EQ(mesh_from_config(c3.root().child("m"), 3, ".").blocks[0].num_cells(), 4 * 8 * 2);
}

TEST(SizedGrid, RefineErrorsNameTheKey) {
  auto error_of = [](const std::string& refine) {
    Config c = Config::from_string(
        "m: {generator: graded-rectangle, element: quad4, x: [[0, 0.25]], y: [[0, 0.5]],\n"
        "    refine: " +
            refine + "}\n",
        "refine.yaml");
    try {
      mesh_from_config(c.root().child("m"), 2, ".");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  for (const char* bad : {"0", "-2", "1001"}) {
    const std::string w = error_of(bad);
    EXPECT_NE(w.find("refine.yaml:2:"), std::string::npos) << w;
    EXPECT_NE(w.find("refine"), std::string::npos) << w;
    EXPECT_NE(w.find("(0, 1000]"), std::string::npos) << w;
  }
  const std::string word = error_of("twice");
  EXPECT_NE(word.find("refine.yaml:2:"), std::string::npos) << word;
  EXPECT_NE(word.find("number"), std::string::npos) << word;
  // Sizes so small that an axis would get more than 1e8 cells: an error at `refine` before
  // anything is allocated.
  Config c = Config::from_string(
      "m: {generator: graded-rectangle, element: quad4, x: [[0, 1.0e-6]], y: [[0, 0.5]],\n"
      "    refine: 1000}\n",
      "tiny.yaml");
  try {
    mesh_from_config(c.root().child("m"), 2, ".");
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("tiny.yaml:2:"), std::string::npos) << w;
    EXPECT_NE(w.find("cells along x"), std::string::npos) << w;
  }
}

}  // namespace
}  // namespace fsci::core
