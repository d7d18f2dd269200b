// Structured generators: node/cell/face counts for every cell type, exact areas and volumes,
// faces with parents and outward normals, curved (mapped) quadratic nodes, orientation repair
// under reflecting maps, merging.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

#include "core/fem/Geometry.hpp"
#include "core/fem/Quadrature.hpp"
#include "core/fem/ShapeFunctions.hpp"
#include "core/mesh/Mesh.hpp"
#include "core/mesh/generators/Structured.hpp"

namespace fsci::core {
namespace {

const std::vector<CellType> k2d = {CellType::tri3, CellType::tri6, CellType::quad4, CellType::quad8,
                                   CellType::quad9};
const std::vector<CellType> k3d = {CellType::tet4, CellType::tet10, CellType::hex8, CellType::hex20,
                                   CellType::hex27};

// Total measure of a face set by quadrature (exact for polynomial faces).
template <int D>
double face_measure(const Mesh& mesh, const CellBlock& faces) {
  if (faces.num_cells() == 0) return 0.0;
  const Tabulation tab = tabulate(faces.type, quadrature(faces.type, 6));
  const int n = tab.num_nodes;
  std::vector<double> X(n * D);
  double total = 0;
  for (int f = 0; f < faces.num_cells(); ++f) {
    for (int a = 0; a < n; ++a)
      for (int i = 0; i < D; ++i) X[a * D + i] = mesh.node(faces.cell(f)[a])[i];
    for (int q = 0; q < tab.num_points; ++q) {
      Eigen::Matrix<double, D, 1> nrm;
      total += surface_measure_and_normal<D>(n, X.data(), tab.gradients(q), nrm) * tab.weights[q];
    }
  }
  return total;
}

// Every face equals its parent's face (cell_face_nodes) and its normal points away from the parent
// cell's vertex centroid.
template <int D>
void check_faces(const Mesh& mesh, const CellBlock& faces) {
  ASSERT_TRUE(faces.has_parents()) << faces.name;
  const int n = faces.nodes_per_cell();
  std::vector<double> X(n * D), dN(n * (D - 1));
  double s[2] = {is_simplex(faces.type) ? 1.0 / 3 : 0.0, is_simplex(faces.type) ? 1.0 / 3 : 0.0};
  shape_gradients(faces.type, s, dN.data());
  for (int f = 0; f < faces.num_cells(); ++f) {
    const CellBlock& b = mesh.blocks[faces.parent_block[f]];
    const auto cell = b.cell(faces.parent_cell[f]);
    const auto local = cell_face_nodes(b.type, faces.parent_face[f]);
    ASSERT_EQ(static_cast<int>(local.size()), n);
    for (int a = 0; a < n; ++a) ASSERT_EQ(faces.cell(f)[a], cell[local[a]]) << faces.name;
    Eigen::Matrix<double, D, 1> cc = Eigen::Matrix<double, D, 1>::Zero(), fc = cc, nrm;
    const int nv = cell_num_vertices(b.type), nvf = cell_num_vertices(faces.type);
    for (int a = 0; a < nv; ++a)
      for (int i = 0; i < D; ++i) cc[i] += mesh.node(cell[a])[i] / nv;
    for (int a = 0; a < nvf; ++a)
      for (int i = 0; i < D; ++i) fc[i] += mesh.node(faces.cell(f)[a])[i] / nvf;
    for (int a = 0; a < n; ++a)
      for (int i = 0; i < D; ++i) X[a * D + i] = mesh.node(faces.cell(f)[a])[i];
    surface_measure_and_normal<D>(n, X.data(), dN.data(), nrm);
    EXPECT_GT(nrm.dot(fc - cc), 0.0) << faces.name << " face " << f;
  }
}

TEST(GradedBreakpoints, UniformAndGeometric) {
  const auto u = graded_breakpoints(4);
  ASSERT_EQ(u.size(), 5u);
  for (int i = 0; i <= 4; ++i) EXPECT_NEAR(u[i], 0.25 * i, 1e-16);
  const auto g = graded_breakpoints(3, 4.0);  // sizes 1, 2, 4 (/7)
  EXPECT_NEAR(g[1], 1.0 / 7, 1e-16);
  EXPECT_NEAR(g[2], 3.0 / 7, 1e-16);
  EXPECT_EQ(g[0], 0.0);
  EXPECT_EQ(g[3], 1.0);
  EXPECT_NEAR((g[3] - g[2]) / (g[1] - g[0]), 4.0, 1e-13);
  const auto r = graded_breakpoints(10, 0.1);
  EXPECT_NEAR((r[10] - r[9]) / (r[1] - r[0]), 0.1, 1e-13);
  EXPECT_EQ(graded_breakpoints(1).size(), 2u);
  EXPECT_THROW(graded_breakpoints(0), std::invalid_argument);
  EXPECT_THROW(graded_breakpoints(3, 0.0), std::invalid_argument);
}

int expected_nodes_2d(CellType t, int nx, int ny) {
  switch (t) {
    case CellType::tri3:
    case CellType::quad4:
      return (nx + 1) * (ny + 1);
    case CellType::quad8:
      return (2 * nx + 1) * (2 * ny + 1) - nx * ny;
    default:
      return (2 * nx + 1) * (2 * ny + 1);
  }
}

int expected_nodes_3d(CellType t, int nx, int ny, int nz) {
  switch (t) {
    case CellType::tet4:
    case CellType::hex8:
      return (nx + 1) * (ny + 1) * (nz + 1);
    case CellType::hex20:  // vertices and mid-edge lattice points (at most one odd index)
      return (nx + 1) * (ny + 1) * (nz + 1) + nx * (ny + 1) * (nz + 1) + (nx + 1) * ny * (nz + 1) +
             (nx + 1) * (ny + 1) * nz;
    default:
      return (2 * nx + 1) * (2 * ny + 1) * (2 * nz + 1);
  }
}

TEST(Structured, RectangleAllTypes) {
  const int nx = 3, ny = 2;
  for (CellType t : k2d) {
    const Mesh m = make_rectangle(-1.0, 0.5, 2.0, 2.5, nx, ny, t, 1.5, 0.7);
    EXPECT_EQ(m.dim, 2);
    EXPECT_EQ(m.num_nodes(), expected_nodes_2d(t, nx, ny)) << cell_name(t);
    ASSERT_EQ(m.blocks.size(), 1u);
    EXPECT_EQ(m.blocks[0].name, "domain");
    EXPECT_EQ(m.blocks[0].type, t);
    const int per_quad = is_simplex(t) ? 2 : 1;
    EXPECT_EQ(m.num_cells(), per_quad * nx * ny);
    EXPECT_NEAR(mesh_volume(m), 3.0 * 2.0, 1e-13) << cell_name(t);
    EXPECT_TRUE(find_inverted_cells(m).empty());
    // Side face sets: counts, lengths, outward.
    const std::map<std::string, std::pair<int, double>> sides = {
        {"xmin", {ny, 2.0}}, {"xmax", {ny, 2.0}}, {"ymin", {nx, 3.0}}, {"ymax", {nx, 3.0}}};
    ASSERT_EQ(m.face_sets.size(), 4u);
    for (const auto& [name, expect] : sides) {
      const CellBlock* fs = m.find_face_set(name);
      ASSERT_NE(fs, nullptr) << name;
      EXPECT_EQ(fs->type, cell_order(t) == 1 ? CellType::line2 : CellType::line3);
      EXPECT_EQ(fs->num_cells(), expect.first) << name;
      EXPECT_NEAR(face_measure<2>(m, *fs), expect.second, 1e-13);
      check_faces<2>(m, *fs);
    }
    for (int n : m.face_set_nodes("xmin")) EXPECT_EQ(m.node(n)[0], -1.0);
    for (int n : m.face_set_nodes("ymax")) EXPECT_EQ(m.node(n)[1], 2.5);
    // Boundary = the four sides.
    const CellBlock bnd = extract_boundary(m);
    EXPECT_EQ(bnd.num_cells(), 2 * (nx + ny));
    EXPECT_NEAR(face_measure<2>(m, bnd), 10.0, 1e-13);
    check_faces<2>(m, bnd);
  }
}

TEST(Structured, BoxAllTypes) {
  const int nx = 2, ny = 3, nz = 2;
  for (CellType t : k3d) {
    const Mesh m = make_box({0, 0, 0}, {1, 2, 3}, {nx, ny, nz}, t, {1.0, 2.0, 0.5});
    EXPECT_EQ(m.dim, 3);
    EXPECT_EQ(m.num_nodes(), expected_nodes_3d(t, nx, ny, nz)) << cell_name(t);
    const int per_hex = is_simplex(t) ? 6 : 1;
    EXPECT_EQ(m.num_cells(), per_hex * nx * ny * nz);
    EXPECT_NEAR(mesh_volume(m), 6.0, 1e-13) << cell_name(t);
    EXPECT_TRUE(find_inverted_cells(m).empty()) << cell_name(t);
    const int per_quad = is_simplex(t) ? 2 : 1;
    const std::map<std::string, std::pair<int, double>> sides = {
        {"xmin", {ny * nz, 6.0}}, {"xmax", {ny * nz, 6.0}}, {"ymin", {nx * nz, 3.0}},
        {"ymax", {nx * nz, 3.0}}, {"zmin", {nx * ny, 2.0}}, {"zmax", {nx * ny, 2.0}}};
    ASSERT_EQ(m.face_sets.size(), 6u);
    for (const auto& [name, expect] : sides) {
      const CellBlock* fs = m.find_face_set(name);
      ASSERT_NE(fs, nullptr);
      EXPECT_EQ(fs->num_cells(), per_quad * expect.first) << cell_name(t) << " " << name;
      EXPECT_NEAR(face_measure<3>(m, *fs), expect.second, 1e-13) << cell_name(t) << " " << name;
      check_faces<3>(m, *fs);
    }
    const CellBlock bnd = extract_boundary(m);
    EXPECT_EQ(bnd.num_cells(), per_quad * 2 * (nx * ny + ny * nz + nx * nz)) << cell_name(t);
    EXPECT_NEAR(face_measure<3>(m, bnd), 22.0, 1e-13);
    check_faces<3>(m, bnd);
  }
}

// A quarter annulus r in [1, 2], theta in [0, pi/2]: the quadratic nodes lie on the circles, and
// the area converges at the isoparametric rate.
TEST(Structured, CurvedQuadraticNodesOnTheMap) {
  auto annulus = [](double u, double v) {
    const double r = 1 + u, th = 0.5 * std::numbers::pi * v;
    return std::array<double, 2>{r * std::cos(th), r * std::sin(th)};
  };
  const double exact = 0.25 * std::numbers::pi * (4 - 1);
  for (CellType t : {CellType::quad9, CellType::quad8, CellType::tri6}) {
    double err[2];
    for (int level = 0; level < 2; ++level) {
      StructuredParams p;
      p.type = t;
      p.n = {2, 4 << level, 1};
      p.side_names = {"inner", "outer", "", "", "", ""};
      const Mesh m = make_structured_2d(p, annulus);
      EXPECT_NE(m.find_face_set("inner"), nullptr);
      EXPECT_EQ(m.find_face_set("xmin"), nullptr);
      for (int n : m.face_set_nodes("outer"))
        EXPECT_NEAR(std::hypot(m.node(n)[0], m.node(n)[1]), 2.0, 1e-15);
      for (int n : m.face_set_nodes("inner"))
        EXPECT_NEAR(std::hypot(m.node(n)[0], m.node(n)[1]), 1.0, 1e-15);
      check_faces<2>(m, *m.find_face_set("outer"));
      check_faces<2>(m, *m.find_face_set("inner"));
      err[level] = std::abs(mesh_volume(m) - exact);
    }
    // Quadratic boundary interpolation: area error O(h^4).
    EXPECT_GT(std::log2(err[0] / err[1]), 3.7) << cell_name(t);
  }
}

TEST(Structured, ReflectingMapStillGivesPositiveCellsAndOutwardFaces) {
  for (CellType t : k2d) {
    StructuredParams p;
    p.type = t;
    p.n = {3, 2, 1};
    const Mesh m = make_structured_2d(p, [](double u, double v) {
      return std::array<double, 2>{-2 * u, v};  // mirror: orientation reversing
    });
    EXPECT_TRUE(find_inverted_cells(m).empty()) << cell_name(t);
    EXPECT_NEAR(mesh_volume(m), 2.0, 1e-14);
    for (const auto& [name, fs] : m.face_sets) check_faces<2>(m, fs);
    for (int n : m.face_set_nodes("xmax")) EXPECT_EQ(m.node(n)[0], -2.0);  // u = 1 side
  }
  for (CellType t : k3d) {
    StructuredParams p;
    p.type = t;
    p.n = {2, 2, 2};
    const Mesh m = make_structured_3d(p, [](double u, double v, double w) {
      return std::array<double, 3>{u, w, v};
    });
    EXPECT_TRUE(find_inverted_cells(m).empty()) << cell_name(t);
    EXPECT_NEAR(mesh_volume(m), 1.0, 1e-14);
    for (const auto& [name, fs] : m.face_sets) check_faces<3>(m, fs);
  }
}

TEST(Structured, RenamedSidesCanShareAName) {
  StructuredParams p;
  p.type = CellType::quad4;
  p.n = {4, 3, 1};
  p.block_name = "fluid";
  p.side_names = {"", "", "walls", "walls", "", ""};
  const Mesh m = make_structured_2d(p, [](double u, double v) { return std::array{u, v}; });
  EXPECT_EQ(m.blocks[0].name, "fluid");
  ASSERT_NE(m.find_face_set("walls"), nullptr);
  EXPECT_EQ(m.find_face_set("walls")->num_cells(), 8);
  EXPECT_EQ(m.face_sets.size(), 3u);
}

TEST(Structured, WrongCellTypeThrows) {
  StructuredParams p;
  p.type = CellType::hex8;
  EXPECT_THROW(make_structured_2d(p,
                                  [](double u, double v) {
                                    return std::array{u, v};
                                  }),
               std::invalid_argument);
  p.type = CellType::quad4;
  p.n = {0, 1, 1};
  EXPECT_THROW(make_structured_2d(p,
                                  [](double u, double v) {
                                    return std::array{u, v};
                                  }),
               std::invalid_argument);
}

TEST(MergeMeshes, TwoAdjacentBoxes) {
  for (CellType t : k3d) {
    const int n = 2;
    Mesh a = make_box({0, 0, 0}, {1, 1, 1}, {n, n, n}, t);
    Mesh b = make_box({1, 0, 0}, {2, 1, 1}, {n, n, n}, t);
    a.face_sets["_skin"] = extract_boundary(a, "_skin");
    b.face_sets["_skin"] = extract_boundary(b, "_skin");
    const int shared = t == CellType::hex20 ? (n + 1) * (n + 1) + 2 * n * (n + 1)
                       : cell_order(t) == 1 ? (n + 1) * (n + 1)
                                            : (2 * n + 1) * (2 * n + 1);
    const Mesh m = merge_meshes({a, b}, 1e-10);
    EXPECT_EQ(m.num_nodes(), a.num_nodes() + b.num_nodes() - shared) << cell_name(t);
    ASSERT_EQ(m.blocks.size(), 1u);
    EXPECT_EQ(m.num_cells(), a.num_cells() + b.num_cells());
    EXPECT_NEAR(mesh_volume(m), 2.0, 1e-13);
    // Face sets of the same name unite: xmin has a's faces, xmax has b's faces, ymin both.
    EXPECT_EQ(m.find_face_set("ymin")->num_cells(), 2 * a.find_face_set("ymin")->num_cells());
    // The glued skin loses the internal faces: it is the boundary of the union.
    const CellBlock bnd = extract_boundary(m);
    const CellBlock* skin = m.find_face_set("_skin");
    ASSERT_NE(skin, nullptr);
    EXPECT_EQ(skin->num_cells(), bnd.num_cells()) << cell_name(t);
    EXPECT_NEAR(face_measure<3>(m, *skin), 10.0, 1e-13);
    check_faces<3>(m, *skin);
    check_faces<3>(m, *m.find_face_set("xmax"));
    EXPECT_TRUE(find_inverted_cells(m).empty());
  }
}

TEST(MergeMeshes, BlocksByNameAndErrors) {
  Mesh a = make_rectangle(0, 0, 1, 1, 2, 2, CellType::quad4);
  Mesh b = make_rectangle(1, 0, 2, 1, 2, 2, CellType::quad4);
  b.blocks[0].name = "other";
  const Mesh m = merge_meshes({a, b}, 1e-12);
  EXPECT_EQ(m.blocks.size(), 2u);
  EXPECT_EQ(m.num_nodes(), 2 * 9 - 3);
  check_faces<2>(m, *m.find_face_set("ymin"));
  Mesh c = make_rectangle(1, 0, 2, 1, 2, 2, CellType::tri3);
  EXPECT_THROW(merge_meshes({a, c}, 1e-12), std::invalid_argument);  // "domain": quad4 vs tri3
  Mesh d = make_box({0, 0, 0}, {1, 1, 1}, {1, 1, 1}, CellType::hex8);
  EXPECT_THROW(merge_meshes({a, d}, 1e-12), std::invalid_argument);
  // A tolerance below the node distance merges nothing.
  Mesh e = make_rectangle(1 + 1e-6, 0, 2, 1, 2, 2, CellType::quad4);
  EXPECT_EQ(merge_meshes({a, e}, 1e-9).num_nodes(), 18);
  EXPECT_EQ(merge_meshes({a, e}, 1e-5).num_nodes(), 15);
}

// A structured strip whose ends meet (u = 0 and u = 1 map to the same points) closes into a ring
// when merged with itself.
TEST(MergeMeshes, SelfMergeClosesASeam) {
  StructuredParams p;
  p.type = CellType::quad9;
  p.n = {8, 1, 1};
  Mesh ring = make_structured_2d(p, [](double u, double v) {
    const double r = 1 + v, th = 2 * std::numbers::pi * u;
    return std::array<double, 2>{r * std::cos(th), r * std::sin(th)};
  });
  const Mesh m = merge_meshes({ring}, 1e-9);
  EXPECT_EQ(m.num_nodes(), ring.num_nodes() - 3);
  EXPECT_EQ(extract_boundary(m).num_cells(), 16);  // inner and outer circles only
}

}  // namespace
}  // namespace fsci::core
