// Topology tables of every cell type: names, Gmsh numbers, reference nodes (against Gmsh's own
// table), and faces (consistent cells of their face type, outward normals).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <set>
#include <vector>

#include "core/fem/CellType.hpp"
#include "core/fem/Geometry.hpp"
#include "core/fem/ShapeFunctions.hpp"

namespace fsci::core {
namespace {

// Reference node coordinates printed by Gmsh 4.8.4,
// gmsh::model::mesh::getElementProperties(type) -> localNodeCoord (hex27 holds all hex nodes,
// tet10 all tet nodes, quad9 all quad nodes; lower orders are prefixes).
const std::vector<std::array<double, 3>> kGmshHex27 = {
    {-1, -1, -1}, {1, -1, -1}, {1, 1, -1},  {-1, 1, -1}, {-1, -1, 1}, {1, -1, 1}, {1, 1, 1},
    {-1, 1, 1},   {0, -1, -1}, {-1, 0, -1}, {-1, -1, 0}, {1, 0, -1},  {1, -1, 0}, {0, 1, -1},
    {1, 1, 0},    {-1, 1, 0},  {0, -1, 1},  {-1, 0, 1},  {1, 0, 1},   {0, 1, 1},  {0, 0, -1},
    {0, -1, 0},   {-1, 0, 0},  {1, 0, 0},   {0, 1, 0},   {0, 0, 1},   {0, 0, 0}};
const std::vector<std::array<double, 3>> kGmshTet10 = {
    {0, 0, 0},     {1, 0, 0},   {0, 1, 0},   {0, 0, 1},     {0.5, 0, 0},
    {0.5, 0.5, 0}, {0, 0.5, 0}, {0, 0, 0.5}, {0, 0.5, 0.5}, {0.5, 0, 0.5}};
const std::vector<std::array<double, 3>> kGmshQuad9 = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0},
                                                       {-1, 1, 0},  {0, -1, 0}, {1, 0, 0},
                                                       {0, 1, 0},   {-1, 0, 0}, {0, 0, 0}};
const std::vector<std::array<double, 3>> kGmshTri6 = {{0, 0, 0},   {1, 0, 0},     {0, 1, 0},
                                                      {0.5, 0, 0}, {0.5, 0.5, 0}, {0, 0.5, 0}};
const std::vector<std::array<double, 3>> kGmshLine3 = {{-1, 0, 0}, {1, 0, 0}, {0, 0, 0}};

const std::vector<std::array<double, 3>>& gmsh_nodes(CellType t) {
  switch (cell_shape(t)) {
    case Shape::line:
      return kGmshLine3;
    case Shape::triangle:
      return kGmshTri6;
    case Shape::quadrilateral:
      return kGmshQuad9;
    case Shape::tetrahedron:
      return kGmshTet10;
    default:
      return kGmshHex27;
  }
}

TEST(CellType, NamesRoundTrip) {
  for (CellType t : all_cell_types) {
    CellType back = CellType::point1;
    ASSERT_TRUE(cell_type_from_name(cell_name(t), back)) << cell_name(t);
    EXPECT_EQ(back, t);
  }
  CellType t;
  EXPECT_TRUE(cell_type_from_name("HEX27", t));
  EXPECT_EQ(t, CellType::hex27);
  EXPECT_FALSE(cell_type_from_name("hex26", t));
  EXPECT_EQ(cell_name(CellType::tet10), "tet10");
}

TEST(CellType, GmshNumbers) {
  // Gmsh reference manual, "MSH file format": element types.
  const std::vector<std::pair<CellType, int>> expect = {
      {CellType::line2, 1},  {CellType::tri3, 2},   {CellType::quad4, 3},   {CellType::tet4, 4},
      {CellType::hex8, 5},   {CellType::line3, 8},  {CellType::tri6, 9},    {CellType::quad9, 10},
      {CellType::tet10, 11}, {CellType::hex27, 12}, {CellType::point1, 15}, {CellType::quad8, 16},
      {CellType::hex20, 17}};
  for (auto [t, g] : expect) {
    EXPECT_EQ(gmsh_element_type(t), g) << cell_name(t);
    CellType back;
    ASSERT_TRUE(cell_type_from_gmsh(g, back));
    EXPECT_EQ(back, t);
  }
  CellType back;
  EXPECT_FALSE(cell_type_from_gmsh(6, back));  // prism: not supported
}

TEST(CellType, ReferenceNodesMatchGmsh) {
  for (CellType t : all_cell_types) {
    const auto ref = cell_reference_nodes(t);
    ASSERT_EQ(ref.size(), 3u * cell_num_nodes(t)) << cell_name(t);
    if (t == CellType::point1) continue;
    const auto& g = gmsh_nodes(t);
    for (int a = 0; a < cell_num_nodes(t); ++a)
      for (int i = 0; i < 3; ++i)
        EXPECT_EQ(ref[3 * a + i], g[a][i]) << cell_name(t) << " node " << a;
  }
}

TEST(CellType, ReferenceVolume) {
  EXPECT_EQ(cell_reference_volume(CellType::line3), 2.0);
  EXPECT_EQ(cell_reference_volume(CellType::tri6), 0.5);
  EXPECT_EQ(cell_reference_volume(CellType::quad8), 4.0);
  EXPECT_DOUBLE_EQ(cell_reference_volume(CellType::tet4), 1.0 / 6.0);
  EXPECT_EQ(cell_reference_volume(CellType::hex20), 8.0);
}

TEST(CellType, FaceCountsAndTypes) {
  const std::vector<std::tuple<CellType, int, CellType>> expect = {
      {CellType::line2, 2, CellType::point1}, {CellType::line3, 2, CellType::point1},
      {CellType::tri3, 3, CellType::line2},   {CellType::tri6, 3, CellType::line3},
      {CellType::quad4, 4, CellType::line2},  {CellType::quad8, 4, CellType::line3},
      {CellType::quad9, 4, CellType::line3},  {CellType::tet4, 4, CellType::tri3},
      {CellType::tet10, 4, CellType::tri6},   {CellType::hex8, 6, CellType::quad4},
      {CellType::hex20, 6, CellType::quad8},  {CellType::hex27, 6, CellType::quad9}};
  EXPECT_EQ(cell_num_faces(CellType::point1), 0);
  for (auto [t, nf, ft] : expect) {
    ASSERT_EQ(cell_num_faces(t), nf) << cell_name(t);
    for (int f = 0; f < nf; ++f) {
      EXPECT_EQ(cell_face_type(t, f), ft);
      EXPECT_EQ(static_cast<int>(cell_face_nodes(t, f).size()), cell_num_nodes(ft));
    }
  }
}

// Every face node is where the face type's reference node lands under the face's vertex map
// (faces are flat in the reference cell, so the linear map is exact): the face is a valid cell
// of its face type, in Gmsh order.
TEST(CellType, FacesAreConsistentCellsOfTheirType) {
  for (CellType t : all_cell_types) {
    if (cell_dim(t) < 2) continue;
    const auto ref = cell_reference_nodes(t);
    std::set<int> seen;  // every non-interior node of a quadratic cell lies on some face
    for (int f = 0; f < cell_num_faces(t); ++f) {
      const CellType ft = cell_face_type(t, f);
      const auto fn = cell_face_nodes(t, f);
      const auto fref = cell_reference_nodes(ft);
      const int nvf = cell_num_vertices(ft);
      for (int v = 0; v < nvf; ++v) EXPECT_LT(fn[v], cell_num_vertices(t)) << "vertices first";
      std::vector<double> Nl(nvf);
      for (int b = 0; b < cell_num_nodes(ft); ++b) {
        shape_values(linear_cell_type(ft), fref.data() + 3 * b, Nl.data());
        for (int i = 0; i < 3; ++i) {
          double x = 0;
          for (int v = 0; v < nvf; ++v) x += Nl[v] * ref[3 * fn[v] + i];
          EXPECT_NEAR(ref[3 * fn[b] + i], x, 1e-15)
              << cell_name(t) << " face " << f << " node " << b << " coord " << i;
        }
        seen.insert(fn[b]);
      }
    }
    const int interior = (t == CellType::quad9 || t == CellType::hex27) ? 1 : 0;
    EXPECT_EQ(static_cast<int>(seen.size()), cell_num_nodes(t) - interior) << cell_name(t);
  }
}

template <int D>
void check_outward(CellType t) {
  const auto ref = cell_reference_nodes(t);
  Eigen::Matrix<double, D, 1> centroid = Eigen::Matrix<double, D, 1>::Zero();
  for (int a = 0; a < cell_num_vertices(t); ++a)
    for (int i = 0; i < D; ++i) centroid[i] += ref[3 * a + i] / cell_num_vertices(t);
  for (int f = 0; f < cell_num_faces(t); ++f) {
    const CellType ft = cell_face_type(t, f);
    const auto fn = cell_face_nodes(t, f);
    const int n = cell_num_nodes(ft);
    std::vector<double> X(n * D), dN(n * (D - 1)), N(n);
    for (int b = 0; b < n; ++b)
      for (int i = 0; i < D; ++i) X[b * D + i] = ref[3 * fn[b] + i];
    // Check at every face node (the normal must not flip across the face) and the centre.
    const auto fref = cell_reference_nodes(ft);
    for (int b = 0; b <= n; ++b) {
      double s[2] = {0, 0};
      if (b < n) {
        s[0] = fref[3 * b], s[1] = fref[3 * b + 1];
      } else if (is_simplex(ft)) {
        s[0] = s[1] = 1.0 / 3;
      }
      shape_gradients(ft, s, dN.data());
      shape_values(ft, s, N.data());
      Eigen::Matrix<double, D, 1> normal, x = Eigen::Matrix<double, D, 1>::Zero();
      const double m = surface_measure_and_normal<D>(n, X.data(), dN.data(), normal);
      for (int a = 0; a < n; ++a)
        for (int i = 0; i < D; ++i) x[i] += N[a] * X[a * D + i];
      EXPECT_GT(m, 0.0);
      EXPECT_GT(normal.dot(x - centroid), 0.1) << cell_name(t) << " face " << f << " at " << b;
    }
  }
}

TEST(CellType, FaceNormalsPointOut) {
  for (CellType t : all_cell_types) {
    if (cell_dim(t) == 2) check_outward<2>(t);
    if (cell_dim(t) == 3) check_outward<3>(t);
  }
}

TEST(CellType, LineFacesAreEndPoints) {
  for (CellType t : {CellType::line2, CellType::line3}) {
    EXPECT_EQ(cell_face_nodes(t, 0)[0], 0);
    EXPECT_EQ(cell_face_nodes(t, 1)[0], 1);
  }
}

// Every facet (as a vertex set) appears exactly once and the faces of each 3D cell close: the sum
// of outward area vectors is zero (checked with the reference geometry).
TEST(CellType, FacesCloseTheCell) {
  for (CellType t : all_cell_types) {
    if (cell_dim(t) != 3) continue;
    const auto ref = cell_reference_nodes(t);
    Eigen::Vector3d total = Eigen::Vector3d::Zero();
    std::set<std::set<int>> sets;
    for (int f = 0; f < cell_num_faces(t); ++f) {
      const CellType ft = cell_face_type(t, f);
      const auto fn = cell_face_nodes(t, f);
      const int n = cell_num_nodes(ft);
      sets.insert(std::set<int>(fn.begin(), fn.end()));
      std::vector<double> X(n * 3), dN(n * 2);
      for (int b = 0; b < n; ++b)
        for (int i = 0; i < 3; ++i) X[b * 3 + i] = ref[3 * fn[b] + i];
      double s[2] = {is_simplex(ft) ? 1.0 / 3 : 0.0, is_simplex(ft) ? 1.0 / 3 : 0.0};
      shape_gradients(ft, s, dN.data());
      Eigen::Vector3d normal;
      const double m = surface_measure_and_normal<3>(n, X.data(), dN.data(), normal);
      total += normal * m * cell_reference_volume(ft);  // flat faces: constant measure
    }
    EXPECT_EQ(static_cast<int>(sets.size()), cell_num_faces(t));
    EXPECT_LT(total.norm(), 1e-14) << cell_name(t);
  }
}

}  // namespace
}  // namespace fsci::core
