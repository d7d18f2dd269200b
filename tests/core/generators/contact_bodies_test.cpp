// Round bodies of the contact scenes: the named face sets are exactly the boundary, normals
// point out, surface nodes lie on the exact circle / sphere, no cell is inverted, the measure
// converges to the exact one (pi R^2 / 4, pi R^2 / 2, pi R^3 / 6, pi R^2 L / 2) as `cells` grows,
// and `grading` makes the surface cells at the lowest point smaller than the far ones.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "GeneratorChecks.hpp"
#include "core/mesh/generators/ContactBodies.hpp"

namespace fsci::core {
namespace {

constexpr double kPi = std::numbers::pi;

template <int D>
void check_round_body(const Mesh& m, const std::vector<std::string>& sets,
                      const std::array<double, 3>& c, double R) {
  EXPECT_TRUE(find_inverted_cells(m).empty());
  testing::expect_sets_cover_boundary<D>(m, sets);
  for (const auto& s : sets) testing::expect_normals_leave_parent<D>(m, *m.find_face_set(s));
  for (int n : m.face_set_nodes("surface")) {
    const double* x = m.node(n);
    double r2 = 0;
    for (int i = 0; i < D; ++i) r2 += (x[i] - c[i]) * (x[i] - c[i]);
    EXPECT_NEAR(std::sqrt(r2), R, 1e-12 * R);
  }
}

TEST(ContactBodies, QuarterDisk) {
  for (CellType t : {CellType::quad4, CellType::quad9, CellType::tri3, CellType::tri6}) {
    RoundBodyParams p;
    p.center = {0.5, 2.0, 0.0};
    p.radius = 2.0;
    p.cells = 4;
    p.grading = 3.0;
    p.type = t;
    check_round_body<2>(make_disk_segment(p), {"surface", "top", "symmetry"}, p.center, p.radius);
  }
}

TEST(ContactBodies, DiskAreaConverges) {
  double prev = 1e300;
  for (int n : {2, 4, 8}) {
    RoundBodyParams p;
    p.radius = 1.0;
    p.cells = n;
    p.type = CellType::quad4;
    const double err = std::abs(mesh_volume(make_disk_segment(p)) - kPi / 4);
    EXPECT_LT(err, 0.3 * prev);  // second order: the chords' deficit
    prev = err;
    p.half = true;
    const Mesh h = make_disk_segment(p);
    EXPECT_NEAR(mesh_volume(h), kPi / 2, 2.1 * err + 1e-15);
    testing::expect_sets_cover_boundary<2>(h, {"surface", "top"});
  }
}

TEST(ContactBodies, GradingRefinesTheLowestPoint) {
  RoundBodyParams p;
  p.radius = 1.0;
  p.cells = 8;
  p.grading = 10.0;
  const Mesh m = make_disk_segment(p);
  const CellBlock& s = *m.find_face_set("surface");
  double lo = 1e300, hi = 0;
  for (int f = 0; f < s.num_cells(); ++f) {
    const double* a = m.node(s.cell(f)[0]);
    const double* b = m.node(s.cell(f)[1]);
    const double len = std::hypot(a[0] - b[0], a[1] - b[1]);
    if (std::min(a[0], b[0]) < 1e-12) lo = len;  // the face at x = 0 (the lowest point)
    hi = std::max(hi, len);
  }
  EXPECT_LT(lo, hi / 5);
}

TEST(ContactBodies, SphereOctant) {
  double prev = 1e300;
  for (int n : {2, 4}) {
    for (CellType t : {CellType::hex8, CellType::hex27}) {
      RoundBodyParams p;
      p.center = {0.0, 0.0, 1.0};
      p.radius = 1.0;
      p.cells = n;
      p.grading = 2.0;
      p.type = t;
      const Mesh m = make_sphere_octant(p);
      check_round_body<3>(m, {"surface", "top", "symmetry_x", "symmetry_y"}, p.center, p.radius);
      if (t == CellType::hex8) {
        const double err = std::abs(mesh_volume(m) - kPi / 6);
        EXPECT_LT(err, 0.5 * prev);
        prev = err;
      }
    }
  }
}

// pole_zone: the surface faces at the lowest point are uniform, z R / cells wide (to the
// sphere's curvature), the mesh is valid, and round_body_cells counts its cells.
TEST(ContactBodies, PoleZoneIsUniformAndFine) {
  for (int n : {2, 4, 8}) {
    RoundBodyParams p;
    p.center = {0.0, 0.0, 1.0};
    p.radius = 1.0;
    p.cells = n;
    p.pole_zone = 0.12;
    p.growth = 1.5;
    p.type = CellType::hex8;
    const Mesh m = make_sphere_octant(p);
    check_round_body<3>(m, {"surface", "top", "symmetry_x", "symmetry_y"}, p.center, p.radius);
    EXPECT_EQ(m.num_cells(), round_body_cells(p, true));
    EXPECT_LT(std::abs(mesh_volume(m) - kPi / 6), 0.01);
    // Surface nodes on the line y = 0 inside the zone: x = R sin(atan(u)), u = k z / n.
    int found = 0;
    for (int node : m.face_set_nodes("surface")) {
      const double* x = m.node(node);
      if (std::abs(x[1]) > 1e-12 || x[0] > 0.12) continue;
      const double u = std::tan(std::asin(x[0]));
      EXPECT_NEAR(u * n / 0.12, std::round(u * n / 0.12), 1e-9);
      ++found;
    }
    EXPECT_EQ(found, n + 1);
    RoundBodyParams d = p;
    d.center = {0.0, 0.0, 0.0};
    d.type = CellType::quad4;
    const Mesh disk = make_disk_segment(d);
    check_round_body<2>(disk, {"surface", "top", "symmetry"}, d.center, d.radius);
    EXPECT_EQ(disk.num_cells(), round_body_cells(d, false));
  }
  RoundBodyParams bad;
  bad.pole_zone = 0.1;
  bad.growth = 1.0;
  bad.type = CellType::hex8;
  EXPECT_THROW(make_sphere_octant(bad), std::invalid_argument);
}

TEST(ContactBodies, HalfCylinder) {
  RoundBodyParams p;
  p.center = {0.0, 0.0, 0.5};
  p.radius = 0.5;
  p.cells = 4;
  p.type = CellType::hex8;
  const Mesh m = make_half_cylinder(p, 2.0, 3);
  EXPECT_TRUE(find_inverted_cells(m).empty());
  testing::expect_sets_cover_boundary<3>(m, {"surface", "top", "ymin", "ymax"});
  for (const char* s : {"surface", "top", "ymin", "ymax"})
    testing::expect_normals_leave_parent<3>(m, *m.find_face_set(s));
  EXPECT_NEAR(mesh_volume(m), kPi * 0.25 / 2 * 2.0, 0.02);
  p.type = CellType::tet4;
  EXPECT_THROW(make_half_cylinder(p, 2.0, 3), std::invalid_argument);
}

}  // namespace
}  // namespace fsci::core
