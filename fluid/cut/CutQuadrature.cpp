#include "fluid/cut/CutQuadrature.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/fem/Quadrature.hpp"
#include "core/fem/ShapeFunctions.hpp"

namespace fsci::fluid::cut {

using core::CellType;

namespace {

template <int D>
void vertex_map(CellType lin, const double* Xv, const double* xi, Eigen::Matrix<double, D, 1>& x,
                Eigen::Matrix<double, D, D>& J) {
  double N[8], dN[24];
  core::shape_values(lin, xi, N);
  core::shape_gradients(lin, xi, dN);
  const int n = core::cell_num_nodes(lin);
  x.setZero();
  J.setZero();
  for (int a = 0; a < n; ++a)
    for (int i = 0; i < D; ++i) {
      x[i] += N[a] * Xv[3 * a + i];
      for (int j = 0; j < D; ++j) J(i, j) += Xv[3 * a + i] * dN[a * D + j];
    }
}

template <int D>
bool invert(CellType lin, const double* Xv, const double* xp, double* xi) {
  using Vec = Eigen::Matrix<double, D, 1>;
  using Mat = Eigen::Matrix<double, D, D>;
  Vec target;
  for (int i = 0; i < D; ++i) target[i] = xp[i];
  // Start at the reference centroid.
  const bool simplex = core::is_simplex(lin);
  for (int i = 0; i < D; ++i) xi[i] = simplex ? 1.0 / (D + 1) : 0.0;
  Vec x;
  Mat J;
  // Converged when the update is at round-off level of the reference cell (1e-12: the
  // physical coordinates carry errors of eps |x|, which is ~1e-14 of the cell size on fine
  // meshes far from the origin, so a stricter test can cycle forever).
  for (int it = 0; it < 30; ++it) {
    vertex_map<D>(lin, Xv, xi, x, J);
    const Vec d = J.partialPivLu().solve(target - x);
    for (int i = 0; i < D; ++i) xi[i] += d[i];
    if (d.norm() < 1e-12) return true;
    if (simplex && it > 0) return true;  // affine: one step is exact
  }
  return false;
}

}  // namespace

bool reference_coordinates(CellType type, const double* Xv, const double* x, double* xi) {
  const CellType lin = core::linear_cell_type(type);
  return core::cell_dim(type) == 2 ? invert<2>(lin, Xv, x, xi) : invert<3>(lin, Xv, x, xi);
}

double vertex_jacobian_det(CellType type, const double* Xv, const double* xi) {
  const CellType lin = core::linear_cell_type(type);
  if (core::cell_dim(type) == 2) {
    Eigen::Vector2d x;
    Eigen::Matrix2d J;
    vertex_map<2>(lin, Xv, xi, x, J);
    return J.determinant();
  }
  Eigen::Vector3d x;
  Eigen::Matrix3d J;
  vertex_map<3>(lin, Xv, xi, x, J);
  return J.determinant();
}

int default_volume_degree(CellType type) {
  const int p = core::cell_order(type), d = core::cell_dim(type);
  const int deg = core::is_simplex(type) ? 2 * p : 2 * p * d;
  return d == 3 ? std::min(deg, 5) : deg;
}

void volume_rule(const ElementCut& cut, CellType type, const double* Xv, int degree,
                 CutVolumeRule& out) {
  const int D = core::cell_dim(type);
  out.dim = D;
  out.xi.clear();
  out.weights.clear();
  const auto& rule = core::quadrature(D == 2 ? core::Shape::triangle : core::Shape::tetrahedron,
                                      degree > 0 ? degree : default_volume_degree(type));
  double xi[3];
  for (int k = 0; k < cut.num_fluid_cells(); ++k) {
    const double* v = cut.fluid_cell(k);
    // Affine map of the sub-simplex: x = v0 + sum_j lambda_j (v_j - v0).
    double e[3][3];
    for (int j = 0; j < D; ++j)
      for (int i = 0; i < 3; ++i) e[j][i] = v[3 * (j + 1) + i] - v[i];
    double det;
    if (D == 2)
      det = e[0][0] * e[1][1] - e[0][1] * e[1][0];
    else
      det = e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
            e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
            e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
    for (int q = 0; q < rule.size(); ++q) {
      const double* r = rule.point(q);
      double x[3];
      for (int i = 0; i < 3; ++i) {
        x[i] = v[i];
        for (int j = 0; j < D; ++j) x[i] += r[j] * e[j][i];
      }
      if (!reference_coordinates(type, Xv, x, xi))
        throw std::runtime_error("cut: a quadrature point could not be mapped to its cell");
      const double w = rule.weights[q] * std::fabs(det) / vertex_jacobian_det(type, Xv, xi);
      out.xi.insert(out.xi.end(), xi, xi + D);
      out.weights.push_back(w);
    }
  }
}

void boundary_rule(const ElementCut& cut, CellType type, const double* Xv, int degree,
                   CutBoundaryRule& out) {
  const int D = core::cell_dim(type);
  out = CutBoundaryRule{};
  out.dim = D;
  const int deg = degree > 0 ? degree : 2 * core::cell_order(type) + 1;
  const auto& rule = core::quadrature(D == 2 ? core::Shape::line : core::Shape::triangle, deg);
  double xi[3];
  for (const BoundaryCell& bc : cut.boundary) {
    for (int q = 0; q < rule.size(); ++q) {
      const double* r = rule.point(q);
      // Barycentric coordinates of the point in the boundary cell.
      double lam[3];
      if (D == 2) {
        lam[0] = 0.5 * (1 - r[0]);
        lam[1] = 0.5 * (1 + r[0]);
      } else {
        lam[1] = r[0];
        lam[2] = r[1];
        lam[0] = 1 - r[0] - r[1];
      }
      double x[3] = {0, 0, 0}, eta[2] = {0, 0};
      for (int k = 0; k < D; ++k) {
        for (int i = 0; i < 3; ++i) x[i] += lam[k] * bc.x[3 * k + i];
        for (int j = 0; j < 2; ++j) eta[j] += lam[k] * bc.eta[2 * k + j];
      }
      if (!reference_coordinates(type, Xv, x, xi))
        throw std::runtime_error("cut: a boundary point could not be mapped to its cell");
      const double ref_measure = D == 2 ? 2.0 : 0.5;
      out.xi.insert(out.xi.end(), xi, xi + D);
      out.x.insert(out.x.end(), x, x + 3);
      out.weights.push_back(rule.weights[q] * bc.measure / ref_measure);
      out.normal.insert(out.normal.end(), bc.normal.begin(), bc.normal.end());
      out.eta.insert(out.eta.end(), eta, eta + 2);
      out.surface.push_back(bc.surface);
      out.face.push_back(bc.face);
    }
  }
}

}  // namespace fsci::fluid::cut
