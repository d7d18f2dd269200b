// Torus generator (the paper's 3D structure): surface nodes on the exact torus, the face set
// "surface" equal to the extracted boundary (which also proves the tetrahedral splits conform
// across blocks), outward normals, node counts, volume converging to 2 pi^2 R r^2 at the rate
// of the cell order, rotation about an axis through the centre.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "GeneratorChecks.hpp"
#include "core/mesh/generators/Shapes.hpp"

namespace fsci::core {
namespace {

using Vec3 = Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;

// Distance of x from the tube's centre line, for a torus about `axis` through `c`.
double tube_distance(const Vec3& x, const Vec3& c, const Vec3& axis, double R) {
  const Vec3 d = x - c;
  const double z = d.dot(axis);
  const double rho = (d - z * axis).norm();
  return std::hypot(rho - R, z);
}

// Outward direction of the tube at x: from the nearest point of the centre line to x.
Vec3 tube_outward(const Vec3& x, const Vec3& c, const Vec3& axis, double R) {
  const Vec3 d = x - c;
  const Vec3 planar = d - d.dot(axis) * axis;
  return d - R * planar.normalized();
}

// Counts of the O-grid cross-section: q x q core and 4 blocks of q x m, periodic around.
struct SectionCounts {
  long vertices, edges, cells;
};
SectionCounts section_counts(int q, int m) {
  const long V = static_cast<long>(q + 1) * (q + 1) + 4L * q * m;
  const long C = static_cast<long>(q) * q + 4L * q * m;
  return {V, V + C - 1, C};  // Euler characteristic of a disk: V - E + C = 1
}

long expected_nodes(const TorusParams& p) {
  const auto s = section_counts(p.cells_around_tube / 4, p.cells_radial);
  const long n = p.cells_around;
  // Hex mesh, periodic in the sweep: n layers of the section's vertices, edges and cells.
  const long V = n * s.vertices, E = n * (s.edges + s.vertices), F = n * (s.cells + s.edges),
             C = n * s.cells;
  switch (p.type) {
    case CellType::hex8:
    case CellType::tet4:
      return V;
    case CellType::hex20:
      return V + E;
    default:
      return V + E + F + C;  // hex27; tet10: face and body diagonals' midpoints
  }
}

class Torus : public ::testing::TestWithParam<CellType> {};

TEST_P(Torus, SurfaceCountsAndNormals) {
  TorusParams p;
  p.type = GetParam();
  p.cells_around = 16;
  p.cells_around_tube = 8;
  p.cells_radial = 2;
  const Mesh mesh = make_torus(p);
  ASSERT_EQ(mesh.dim, 3);
  ASSERT_EQ(mesh.blocks.size(), 1u);
  EXPECT_EQ(mesh.blocks[0].name, "torus");
  EXPECT_EQ(mesh.blocks[0].type, p.type);
  EXPECT_TRUE(find_inverted_cells(mesh).empty());
  const auto s = section_counts(2, 2);
  EXPECT_EQ(mesh.num_cells(), (is_simplex(p.type) ? 6 : 1) * 16 * s.cells);
  EXPECT_EQ(mesh.num_nodes(), expected_nodes(p));

  const CellBlock* surface = mesh.find_face_set("surface");
  ASSERT_NE(surface, nullptr);
  EXPECT_EQ(surface->num_cells(), (is_simplex(p.type) ? 2 : 1) * 16 * 8);
  testing::expect_sets_cover_boundary<3>(mesh, {"surface"});
  testing::expect_normals_leave_parent<3>(mesh, *surface);

  const Vec3 c(0, 0, 0), axis(0, 0, 1);
  for (int node : mesh.face_set_nodes("surface"))
    EXPECT_NEAR(tube_distance(Vec3(mesh.node(node)), c, axis, 1.0), 0.25, 1e-14);
  EXPECT_EQ((testing::count_faces_failing<3>(mesh, *surface,
                                             [&](const Vec3& x, const Vec3& n) {
                                               return n.dot(tube_outward(x, c, axis, 1.0)) >
                                                      0.9 * tube_outward(x, c, axis, 1.0).norm();
                                             })),
            0);
}

INSTANTIATE_TEST_SUITE_P(AllTypes, Torus,
                         ::testing::Values(CellType::hex8, CellType::hex20, CellType::hex27,
                                           CellType::tet4, CellType::tet10),
                         [](const auto& info) { return std::string(cell_name(info.param)); });

// Volume by Pappus: 2 pi R * pi r^2. Error O(h^2) for linear, O(h^4) for quadratic cells
// (nodes on the exact surface; the discrete volume misses segments of order h^3 resp. h^5
// per unit surface); observed rates over three halvings of every count.
void expect_volume_rate(CellType type, double rate_lo, double rate_hi) {
  TorusParams p;
  p.type = type;
  const double R = p.major_radius, r = p.minor_radius;
  const double exact = 2 * kPi * kPi * R * r * r;
  std::vector<double> err;
  for (int k : {1, 2, 4}) {
    p.cells_around = 12 * k;
    p.cells_around_tube = 8 * k;
    p.cells_radial = k;
    const Mesh mesh = make_torus(p);
    err.push_back(std::abs(mesh_volume(mesh) - exact) / exact);
  }
  for (size_t i = 0; i + 1 < err.size(); ++i) {
    const double rate = std::log2(err[i] / err[i + 1]);
    EXPECT_GT(rate, rate_lo) << cell_name(type) << " step " << i << " errors " << err[i] << " "
                             << err[i + 1];
    EXPECT_LT(rate, rate_hi) << cell_name(type) << " step " << i;
  }
}

TEST(TorusVolume, LinearCellsSecondOrder) {
  expect_volume_rate(CellType::hex8, 1.9, 2.1);
  expect_volume_rate(CellType::tet4, 1.9, 2.1);
}

TEST(TorusVolume, QuadraticCellsFourthOrder) {
  expect_volume_rate(CellType::hex27, 3.8, 4.2);
  expect_volume_rate(CellType::hex20, 3.8, 4.2);
  expect_volume_rate(CellType::tet10, 3.8, 4.2);
}

// The paper's set-up: turned about the y-axis by 65 degrees, here about a shifted centre.
TEST(TorusTransform, RodriguesRotationAboutTheCentre) {
  TorusParams p;
  p.type = CellType::hex27;
  p.center = {0.5, -1.0, 2.0};
  p.rotation_axis = {0.0, 2.0, 0.0};  // not normalized on purpose
  p.rotation_angle = 65.0 * kPi / 180.0;
  const Mesh mesh = make_torus(p);
  TorusParams p0 = p;
  p0.center = {0, 0, 0};
  p0.rotation_angle = 0;
  const Mesh ref = make_torus(p0);
  EXPECT_NEAR(mesh_volume(mesh), mesh_volume(ref), 1e-13 * mesh_volume(ref));
  EXPECT_TRUE(find_inverted_cells(mesh).empty());
  // The symmetry axis e_z turns into (sin 65, 0, cos 65).
  const double a = p.rotation_angle;
  const Vec3 c(0.5, -1.0, 2.0), axis(std::sin(a), 0.0, std::cos(a));
  for (int node : mesh.face_set_nodes("surface"))
    EXPECT_NEAR(tube_distance(Vec3(mesh.node(node)), c, axis, p.major_radius), p.minor_radius,
                1e-14);
  // Node by node: x = c + R_y(a) x_ref.
  for (int i = 0; i < mesh.num_nodes(); ++i) {
    const double* x0 = ref.node(i);
    EXPECT_NEAR(mesh.node(i)[0], 0.5 + std::cos(a) * x0[0] + std::sin(a) * x0[2], 1e-14);
    EXPECT_NEAR(mesh.node(i)[1], -1.0 + x0[1], 1e-14);
    EXPECT_NEAR(mesh.node(i)[2], 2.0 - std::sin(a) * x0[0] + std::cos(a) * x0[2], 1e-14);
  }
}

TEST(TorusInput, RejectsBadParameters) {
  TorusParams p;
  p.cells_around_tube = 10;
  EXPECT_THROW(make_torus(p), std::invalid_argument);
  p = {};
  p.minor_radius = 1.5;
  EXPECT_THROW(make_torus(p), std::invalid_argument);
  p = {};
  p.type = CellType::quad4;
  EXPECT_THROW(make_torus(p), std::invalid_argument);
  p = {};
  p.rotation_axis = {0, 0, 0};
  p.rotation_angle = 1.0;
  EXPECT_THROW(make_torus(p), std::invalid_argument);
}

}  // namespace
}  // namespace fsci::core
