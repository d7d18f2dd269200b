#pragma once
// Checks shared by the generator tests: measures and normals of face sets (isoparametric, by
// quadrature), comparison of face sets with the extracted boundary, outwardness of normals
// against the parent cell, and the closed-form area of a circular arc replaced by chords or by
// quadratic (three-node) edges.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "core/fem/Geometry.hpp"
#include "core/fem/Quadrature.hpp"
#include "core/fem/ShapeFunctions.hpp"
#include "core/mesh/Mesh.hpp"

namespace fsci::core::testing {

// Reference centroid of a face's reference cell.
inline std::vector<double> face_center(CellType t) {
  switch (cell_shape(t)) {
    case Shape::triangle:
      return {1.0 / 3.0, 1.0 / 3.0};
    case Shape::quadrilateral:
      return {0.0, 0.0};
    default:
      return {0.0};
  }
}

// Position and unit normal of face f of `faces` at reference point xi.
template <int D>
void face_point_normal(const Mesh& mesh, const CellBlock& faces, int f, const double* xi,
                       Eigen::Matrix<double, D, 1>& x, Eigen::Matrix<double, D, 1>& normal,
                       double* measure = nullptr) {
  const int n = faces.nodes_per_cell();
  std::vector<double> X(static_cast<size_t>(n) * D), N(n), dN(static_cast<size_t>(n) * (D - 1));
  auto nodes = faces.cell(f);
  for (int a = 0; a < n; ++a)
    for (int i = 0; i < D; ++i) X[a * D + i] = mesh.node(nodes[a])[i];
  shape_values(faces.type, xi, N.data());
  shape_gradients(faces.type, xi, dN.data());
  x.setZero();
  for (int a = 0; a < n; ++a)
    for (int i = 0; i < D; ++i) x[i] += N[a] * X[a * D + i];
  const double m = surface_measure_and_normal<D>(n, X.data(), dN.data(), normal);
  if (measure) *measure = m;
}

// Total length (2D) or area (3D) of a face set.
template <int D>
double face_set_measure(const Mesh& mesh, const CellBlock& faces) {
  const Shape shape = cell_shape(faces.type);
  const QuadratureRule& rule = quadrature(shape, std::min(8, max_quadrature_degree(shape)));
  double total = 0.0;
  Eigen::Matrix<double, D, 1> x, nrm;
  for (int f = 0; f < faces.num_cells(); ++f)
    for (int q = 0; q < rule.size(); ++q) {
      double m = 0;
      face_point_normal<D>(mesh, faces, f, rule.point(q), x, nrm, &m);
      total += m * rule.weights[q];
    }
  return total;
}

// Sorted node lists of all faces, sorted: equal for two face collections covering the same
// facets, whatever their order and orientation.
inline std::vector<std::vector<int>> face_keys(const std::vector<const CellBlock*>& sets) {
  std::vector<std::vector<int>> keys;
  for (const CellBlock* s : sets)
    for (int f = 0; f < s->num_cells(); ++f) {
      auto c = s->cell(f);
      std::vector<int> k(c.begin(), c.end());
      std::sort(k.begin(), k.end());
      keys.push_back(std::move(k));
    }
  std::sort(keys.begin(), keys.end());
  return keys;
}

// The named face sets together are exactly the boundary of the mesh (each facet once) and
// have the boundary's total measure.
template <int D>
void expect_sets_cover_boundary(const Mesh& mesh, const std::vector<std::string>& names) {
  std::vector<const CellBlock*> sets;
  double measure = 0.0;
  for (const auto& n : names) {
    const CellBlock* s = mesh.find_face_set(n);
    ASSERT_NE(s, nullptr) << "missing face set " << n << " (have " << mesh.face_set_names() << ")";
    ASSERT_GT(s->num_cells(), 0) << n;
    sets.push_back(s);
    measure += face_set_measure<D>(mesh, *s);
  }
  const CellBlock boundary = extract_boundary(mesh);
  EXPECT_EQ(face_keys(sets), face_keys({&boundary}));
  const double b = face_set_measure<D>(mesh, boundary);
  EXPECT_NEAR(measure, b, 1e-12 * b);
}

// Every face's normal (at its centre) points away from its parent cell's vertex centroid.
template <int D>
void expect_normals_leave_parent(const Mesh& mesh, const CellBlock& faces) {
  ASSERT_TRUE(faces.has_parents()) << faces.name;
  const auto xi = face_center(faces.type);
  Eigen::Matrix<double, D, 1> x, nrm;
  int bad = 0;
  for (int f = 0; f < faces.num_cells(); ++f) {
    face_point_normal<D>(mesh, faces, f, xi.data(), x, nrm);
    const CellBlock& blk = mesh.blocks[faces.parent_block[f]];
    auto cell = blk.cell(faces.parent_cell[f]);
    const int nv = cell_num_vertices(blk.type);
    Eigen::Matrix<double, D, 1> c = Eigen::Matrix<double, D, 1>::Zero();
    for (int a = 0; a < nv; ++a)
      for (int i = 0; i < D; ++i) c[i] += mesh.node(cell[a])[i] / nv;
    if (nrm.dot(x - c) <= 0) ++bad;
  }
  EXPECT_EQ(bad, 0) << "inward normals in face set " << faces.name;
}

// Checks pred(x, normal) at every face centre of a face set; counts failures.
template <int D>
int count_faces_failing(const Mesh& mesh, const CellBlock& faces,
                        const std::function<bool(const Eigen::Matrix<double, D, 1>&,
                                                 const Eigen::Matrix<double, D, 1>&)>& pred) {
  const auto xi = face_center(faces.type);
  Eigen::Matrix<double, D, 1> x, nrm;
  int bad = 0;
  for (int f = 0; f < faces.num_cells(); ++f) {
    face_point_normal<D>(mesh, faces, f, xi.data(), x, nrm);
    if (!pred(x, nrm)) ++bad;
  }
  return bad;
}

// Area between a circular arc of radius r and angle alpha and its discrete replacement:
// the chord (linear cells) or the parabola through both ends and the arc's midpoint (quadratic
// cells; the area between a three-node edge and its chord is 2/3 chord x sagitta).
inline double arc_segment_deficit(double r, double alpha, int order) {
  const double segment = 0.5 * r * r * (alpha - std::sin(alpha));
  if (order == 1) return segment;
  const double chord = 2 * r * std::sin(0.5 * alpha), sagitta = r * (1 - std::cos(0.5 * alpha));
  return segment - 2.0 / 3.0 * chord * sagitta;
}

}  // namespace fsci::core::testing
