// Hollow square with rounded corners (the paper's 2D structure): nodes on the exact outer and
// inner curves, the discrete area equal to its closed form (exact ring area minus the arc
// segments cut off by chords or parabolas), the convergence rate of that area, node counts, face
// sets covering the boundary with normals out of the solid, rotation about the centre.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "GeneratorChecks.hpp"
#include "core/mesh/generators/Shapes.hpp"

namespace fsci::core {
namespace {

using Vec2 = Eigen::Vector2d;
constexpr double kPi = std::numbers::pi;

// Signed distance to a square of half side h with corners rounded by radius rho (rho = 0:
// sharp square).
double rounded_square_distance(double x, double y, double h, double rho) {
  const double qx = std::abs(x) - (h - rho), qy = std::abs(y) - (h - rho);
  return std::hypot(std::max(qx, 0.0), std::max(qy, 0.0)) + std::min(std::max(qx, qy), 0.0) - rho;
}

// Outer faces whose nodes all lie on a corner circle (the others lie on straight lines).
int count_arc_faces(const Mesh& mesh, const CellBlock& faces, double h, double rho) {
  if (rho <= 0) return 0;
  const double a = h - rho;
  int count = 0;
  for (int f = 0; f < faces.num_cells(); ++f) {
    bool on_arc = true;
    for (int node : faces.cell(f)) {
      const double x = std::abs(mesh.node(node)[0]), y = std::abs(mesh.node(node)[1]);
      on_arc = on_arc && x >= a - 1e-12 && y >= a - 1e-12 &&
               std::abs(std::hypot(x - a, y - a) - rho) < 1e-12;
    }
    if (on_arc) ++count;
  }
  return count;
}

struct SquareCase {
  const char* label;
  double corner_radius;
  CellType type;
};

HollowSquareParams params_of(const SquareCase& c) {
  HollowSquareParams p;  // side 1, thickness 0.1, 2 x 8 cells
  p.corner_radius = c.corner_radius;
  p.type = c.type;
  return p;
}

// The solid's area for the given number of arc faces on each boundary: rounded squares have
// area (2h)^2 - (4 - pi) rho^2; each arc face replaces an arc of angle alpha by a chord or
// parabola, removing (outer) or adding (inner) the deficit.
double discrete_area(const HollowSquareParams& p, int order, int outer_arcs, int inner_arcs) {
  const double H = 0.5 * p.side, R = p.corner_radius, t = p.thickness;
  const double ri = std::max(0.0, R - t);
  double area = 4 * H * H - (4 - kPi) * R * R - (4 * (H - t) * (H - t) - (4 - kPi) * ri * ri);
  if (outer_arcs > 0)
    area -= outer_arcs * testing::arc_segment_deficit(R, 2 * kPi / outer_arcs, order);
  if (inner_arcs > 0)
    area += inner_arcs * testing::arc_segment_deficit(ri, 2 * kPi / inner_arcs, order);
  return area;
}

double exact_area(const HollowSquareParams& p) {
  return discrete_area(p, 1, 0, 0);
}

class HollowSquare : public ::testing::TestWithParam<SquareCase> {};

TEST_P(HollowSquare, ExactCurvesAreaCountsAndFaceSets) {
  const HollowSquareParams p = params_of(GetParam());
  const Mesh mesh = make_hollow_square(p);
  const double H = 0.5 * p.side, R = p.corner_radius, ri = std::max(0.0, R - p.thickness);
  ASSERT_EQ(mesh.dim, 2);
  ASSERT_EQ(mesh.blocks.size(), 1u);
  EXPECT_EQ(mesh.blocks[0].type, p.type);
  EXPECT_TRUE(find_inverted_cells(mesh).empty());

  const CellBlock* outer = mesh.find_face_set("outer");
  const CellBlock* inner = mesh.find_face_set("inner");
  const CellBlock* all = mesh.find_face_set("all");
  ASSERT_TRUE(outer && inner && all);
  const int P = outer->num_cells(), Pi = inner->num_cells();
  EXPECT_EQ(all->num_cells(), P + Pi);
  EXPECT_EQ(P % 4, 0);
  // Rounded corners: one outer face per inner face. Square corners: m x m blocks whose two
  // outer sides have no inner counterpart.
  EXPECT_EQ(P - Pi, p.corner_radius > 0 ? 0 : 8 * p.cells_through_thickness);

  // Quadrilateral skeleton of an annulus (Euler characteristic 0): V - E + C = 0 and
  // 4 C = 2 E - E_boundary, so V = C + E_b / 2 and E = 2 C + E_b / 2.
  const int quads = mesh.num_cells() / (is_simplex(p.type) ? 2 : 1);
  EXPECT_EQ(mesh.num_cells() % (is_simplex(p.type) ? 2 : 1), 0);
  const int V = quads + (P + Pi) / 2, E = 2 * quads + (P + Pi) / 2;
  int nodes = V;
  if (cell_order(p.type) == 2) nodes = V + E + (p.type == CellType::quad8 ? 0 : quads);
  EXPECT_EQ(mesh.num_nodes(), nodes);

  // Every boundary node, mid-edge nodes included, lies on its exact curve.
  for (int node : mesh.face_set_nodes("outer"))
    EXPECT_NEAR(rounded_square_distance(mesh.node(node)[0], mesh.node(node)[1], H, R), 0.0, 1e-13);
  for (int node : mesh.face_set_nodes("inner"))
    EXPECT_NEAR(
        rounded_square_distance(mesh.node(node)[0], mesh.node(node)[1], H - p.thickness, ri), 0.0,
        1e-13);

  const int outer_arcs = count_arc_faces(mesh, *outer, H, R);
  const int inner_arcs = count_arc_faces(mesh, *inner, H - p.thickness, ri);
  if (R > 0) {
    EXPECT_GE(outer_arcs, 8);
  }
  if (ri > 0) {
    EXPECT_EQ(inner_arcs, outer_arcs);
  }
  const double area = discrete_area(p, cell_order(p.type), outer_arcs, inner_arcs);
  EXPECT_NEAR(mesh_volume(mesh), area, 1e-12 * area);

  testing::expect_sets_cover_boundary<2>(mesh, {"outer", "inner"});
  for (const CellBlock* f : {outer, inner, all}) testing::expect_normals_leave_parent<2>(mesh, *f);
  // About the centre: outer normals point away from it, inner ones towards it.
  EXPECT_EQ((testing::count_faces_failing<2>(
                mesh, *outer, [](const Vec2& x, const Vec2& n) { return n.dot(x) > 0; })),
            0);
  EXPECT_EQ((testing::count_faces_failing<2>(
                mesh, *inner, [](const Vec2& x, const Vec2& n) { return n.dot(x) < 0; })),
            0);
}

INSTANTIATE_TEST_SUITE_P(Corners, HollowSquare,
                         ::testing::Values(SquareCase{"rounded", 0.2, CellType::quad4},
                                           SquareCase{"rounded", 0.2, CellType::quad8},
                                           SquareCase{"rounded", 0.2, CellType::quad9},
                                           SquareCase{"rounded", 0.2, CellType::tri3},
                                           SquareCase{"rounded", 0.2, CellType::tri6},
                                           SquareCase{"circle", 0.5, CellType::quad9},
                                           SquareCase{"sharp_inner", 0.05, CellType::quad9},
                                           SquareCase{"sharp_inner", 0.05, CellType::tri3},
                                           SquareCase{"sharp_inner_r_eq_t", 0.1, CellType::quad8},
                                           SquareCase{"sharp", 0.0, CellType::quad4},
                                           SquareCase{"sharp", 0.0, CellType::tri6}),
                         [](const auto& info) {
                           return std::string(info.param.label) + "_" +
                                  std::string(cell_name(info.param.type));
                         });

// Defaults: straight sides of length 1 - 2 * 0.2 = 0.6 with 8 cells (h = 0.075); corner arcs at
// mid-wall radius 0.15 are 0.2356 long -> round(3.14) = 3 cells each: 4 * (8 + 3) = 44.
// Square corners (R = 0): sides of length 1 - 2 * 0.1 = 0.8 with 8 cells and a 2 x 2 block per
// corner: 4 * 8 * 2 + 4 * 4 = 80 cells, 4 * (8 + 2 * 2) = 48 outer faces.
TEST(HollowSquareLayout, CornerCellCounts) {
  const Mesh mesh = make_hollow_square(HollowSquareParams{});
  EXPECT_EQ(mesh.find_face_set("outer")->num_cells(), 44);
  EXPECT_EQ(mesh.num_cells(), 88);
  HollowSquareParams sq;
  sq.corner_radius = 0.0;
  const Mesh square = make_hollow_square(sq);
  EXPECT_EQ(square.num_cells(), 80);
  EXPECT_EQ(square.find_face_set("outer")->num_cells(), 48);
  EXPECT_EQ(square.find_face_set("inner")->num_cells(), 32);
}

// Area error vs cells per corner: O(nc^-2) for chords, O(nc^-4) for quadratic edges (each arc
// segment of angle alpha loses r^2 alpha^3 / 12 resp. r^2 alpha^5 / 960).
void expect_area_rate(CellType type, double corner_radius, double rate_lo, double rate_hi) {
  HollowSquareParams p;
  p.type = type;
  p.corner_radius = corner_radius;
  std::vector<double> err, ncorner;
  for (int k : {1, 2, 4, 8}) {
    p.cells_through_thickness = k;
    p.cells_along_side = 8 * k;
    const Mesh mesh = make_hollow_square(p);
    ASSERT_TRUE(find_inverted_cells(mesh).empty());
    err.push_back(std::abs(mesh_volume(mesh) - exact_area(p)));
    ncorner.push_back((mesh.find_face_set("outer")->num_cells() - 4 * p.cells_along_side) / 4.0);
  }
  for (size_t i = 0; i + 1 < err.size(); ++i) {
    const double rate = std::log(err[i] / err[i + 1]) / std::log(ncorner[i + 1] / ncorner[i]);
    EXPECT_GT(rate, rate_lo) << cell_name(type) << " step " << i;
    EXPECT_LT(rate, rate_hi) << cell_name(type) << " step " << i;
  }
}

TEST(HollowSquareConvergence, QuadraticCellsFourthOrder) {
  expect_area_rate(CellType::quad9, 0.2, 3.9, 4.1);
  expect_area_rate(CellType::tri6, 0.2, 3.9, 4.1);
  expect_area_rate(CellType::quad8, 0.2, 3.9, 4.1);
}

TEST(HollowSquareConvergence, LinearCellsSecondOrder) {
  expect_area_rate(CellType::quad4, 0.2, 1.9, 2.1);
}

TEST(HollowSquareTransform, RotationAndCentre) {
  HollowSquareParams p;
  p.type = CellType::quad9;
  p.rotation = 0.3;
  p.center = {1.0, -2.0};
  const Mesh mesh = make_hollow_square(p);
  HollowSquareParams p0 = p;
  p0.rotation = 0.0;
  p0.center = {0.0, 0.0};
  const Mesh ref = make_hollow_square(p0);
  ASSERT_EQ(mesh.num_nodes(), ref.num_nodes());
  EXPECT_NEAR(mesh_volume(mesh), mesh_volume(ref), 1e-13);
  const double c = std::cos(0.3), s = std::sin(0.3);
  for (int i = 0; i < mesh.num_nodes(); ++i) {
    const double x = ref.node(i)[0], y = ref.node(i)[1];
    EXPECT_NEAR(mesh.node(i)[0], 1.0 + c * x - s * y, 1e-14);
    EXPECT_NEAR(mesh.node(i)[1], -2.0 + s * x + c * y, 1e-14);
  }
  EXPECT_TRUE(find_inverted_cells(mesh).empty());
}

TEST(HollowSquareInput, RejectsBadParameters) {
  HollowSquareParams p;
  p.thickness = 0.5;
  EXPECT_THROW(make_hollow_square(p), std::invalid_argument);
  p = {};
  p.corner_radius = 0.6;
  EXPECT_THROW(make_hollow_square(p), std::invalid_argument);
  p = {};
  p.type = CellType::hex8;
  EXPECT_THROW(make_hollow_square(p), std::invalid_argument);
}

}  // namespace
}  // namespace fsci::core
