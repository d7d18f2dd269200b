#pragma once
// A nonlinear manufactured solution for the Neo-Hooke static problem at large strain:
// u(X) = t * u*(X) with smooth trigonometric u* (gradients up to ~0.4, i.e. ~30% strain), body
// force b = -Div P(I + t Grad u*) from 4th-order central differences of P (error ~h^4 with
// h = 1e-3, far below the discretization errors measured), u prescribed on the whole boundary.
// Errors ||u_h - u||_L2 and |u_h - u|_H1 are integrated with a rule two degrees above the
// element's default.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "../support/TestSupport.hpp"
#include "core/fem/CellDispatch.hpp"
#include "core/fem/Quadrature.hpp"
#include "structure/elements/QuadratureDegrees.hpp"

namespace fsci::structure::test {

constexpr double kPi = std::numbers::pi;

struct Manufactured {
  int dim = 2;
  double alpha = 0.1;

  Eigen::Vector3d u(const Eigen::Vector3d& X) const {
    const double x = X[0], y = X[1], z = X[2];
    if (dim == 2)
      return alpha * Eigen::Vector3d(std::sin(kPi * x) * std::cos(0.5 * kPi * y) + x * y,
                                     std::cos(0.5 * kPi * x) * std::sin(kPi * y) - 0.5 * x * x, 0);
    return alpha * Eigen::Vector3d(std::sin(kPi * x) * std::cos(0.5 * kPi * y) * (1 + z),
                                   std::cos(0.5 * kPi * x) * std::sin(kPi * y) * (1 - 0.5 * z),
                                   std::sin(kPi * z) * x * y + 0.5 * y * z);
  }
  // G(i, J) = du_i / dX_J.
  Eigen::Matrix3d grad(const Eigen::Vector3d& X) const {
    const double x = X[0], y = X[1], z = X[2];
    const double sx = std::sin(kPi * x), cx = std::cos(kPi * x), sy = std::sin(kPi * y),
                 cy = std::cos(kPi * y), chx = std::cos(0.5 * kPi * x),
                 shx = std::sin(0.5 * kPi * x), chy = std::cos(0.5 * kPi * y),
                 shy = std::sin(0.5 * kPi * y);
    Eigen::Matrix3d G = Eigen::Matrix3d::Zero();
    if (dim == 2) {
      G << kPi * cx * chy + y, -0.5 * kPi * sx * shy + x, 0, -0.5 * kPi * shx * sy - x,
          kPi * chx * cy, 0, 0, 0, 0;
    } else {
      const double sz = std::sin(kPi * z), cz = std::cos(kPi * z);
      G << kPi * cx * chy * (1 + z), -0.5 * kPi * sx * shy * (1 + z), sx * chy,
          -0.5 * kPi * shx * sy * (1 - 0.5 * z), kPi * chx * cy * (1 - 0.5 * z), -0.5 * chx * sy,
          sz * y, sz * x + 0.5 * z, kPi * cz * x * y + 0.5 * y;
    }
    return alpha * G;
  }
  // First Piola-Kirchhoff stress of u at load t.
  Eigen::Matrix3d P(const NeoHooke& m, const Eigen::Vector3d& X, double t) const {
    Eigen::Matrix3d out = Eigen::Matrix3d::Zero();
    if (dim == 2) {
      const Tensor2<2> F = Tensor2<2>::Identity() + t * grad(X).topLeftCorner<2, 2>();
      Tensor2<2> S;
      m.stress<2>(F, S);
      out.topLeftCorner<2, 2>() = F * S;
    } else {
      const Tensor2<3> F = Tensor2<3>::Identity() + t * grad(X);
      Tensor2<3> S;
      m.stress<3>(F, S);
      out = F * S;
    }
    return out;
  }
  Eigen::Vector3d body_force(const NeoHooke& m, const Eigen::Vector3d& X, double t) const {
    const double h = 1e-3;
    Eigen::Vector3d div = Eigen::Vector3d::Zero();
    for (int J = 0; J < dim; ++J) {
      Eigen::Vector3d e = Eigen::Vector3d::Zero();
      e[J] = h;
      const Eigen::Matrix3d d =
          (-P(m, X + 2 * e, t) + 8 * P(m, X + e, t) - 8 * P(m, X - e, t) + P(m, X - 2 * e, t)) /
          (12 * h);
      div += d.col(J);
    }
    return -div;
  }
};

struct ErrorNorms {
  double l2 = 0, h1 = 0;
};

template <core::CellType T>
void accumulate_errors(const StructureField& f, const core::CellBlock& cells,
                       const Eigen::MatrixXd& U, const Manufactured& ms, double t, ErrorNorms& e) {
  constexpr int D = core::cell_dim(T), NN = core::cell_num_nodes(T);
  using NodeMat = typename CellDims<T>::NodeMat;
  const auto tab = core::tabulate(T, core::quadrature(T, default_quadrature_degree(T) + 2));
  for (int c = 0; c < cells.num_cells(); ++c) {
    NodeMat X, Ue, G;
    auto nodes = cells.cell(c);
    for (int a = 0; a < NN; ++a)
      for (int i = 0; i < D; ++i) {
        X(a, i) = f.mesh().node(nodes[a])[i];
        Ue(a, i) = U(nodes[a], i);
      }
    for (int q = 0; q < tab.num_points; ++q) {
      const double w = tab.weights[q] * reference_gradients<T>(tab, q, X, G);
      const Eigen::Map<const Eigen::Matrix<double, NN, 1>> N(tab.values(q));
      const Eigen::Matrix<double, D, 1> Xq = X.transpose() * N;
      Eigen::Vector3d X3 = Eigen::Vector3d::Zero();
      X3.head<D>() = Xq;
      const Eigen::Matrix<double, D, 1> du = Ue.transpose() * N - t * ms.u(X3).head<D>();
      const Tensor2<D> dG = Ue.transpose() * G - t * ms.grad(X3).template topLeftCorner<D, D>();
      e.l2 += w * du.squaredNorm();
      e.h1 += w * dG.squaredNorm();
    }
  }
}

// Solves the manufactured problem on the unit square/cube with n cells per direction.
inline ErrorNorms solve_manufactured(core::CellType type, int n, int steps = 2) {
  const int dim = core::cell_dim(type);
  Manufactured ms;
  ms.dim = dim;
  const ElasticConstants ec{1.0, 0.3};
  const NeoHooke nh = NeoHooke::from(ec);
  StructureConfig c = base_config(dim);
  c.newton.abs_residual = 1e-11;
  c.newton.rel_residual = 1e-12;
  c.bodies.push_back(make_body(dim == 2 ? core::make_rectangle(0, 0, 1, 1, n, n, type)
                                        : core::make_box({0, 0, 0}, {1, 1, 1}, {n, n, n}, type),
                               MaterialModel::neo_hooke, ec.youngs_modulus, ec.poisson_ratio));
  for (const auto& s : side_names(dim))
    c.dirichlet.push_back(prescribe(s, dim, [ms](const Eigen::Vector3d& X) { return ms.u(X); }));
  c.body_force = VectorFunction(VectorFunction::Callable(
      [ms, nh](const Eigen::Vector3d& X, double t) { return ms.body_force(nh, X, t); }));
  StructureField f(std::move(c));
  run_steps(f, steps, 1.0);
  ErrorNorms e;
  const Eigen::MatrixXd U = f.nodal(f.displacement());
  for (const auto& cells : f.mesh().blocks)
    core::dispatch_cell(core::volume_cell_types, cells.type,
                        [&]<core::CellType T>() { accumulate_errors<T>(f, cells, U, ms, 1.0, e); });
  e.l2 = std::sqrt(e.l2);
  e.h1 = std::sqrt(e.h1);
  return e;
}

// Errors on each mesh, printed; returns the rates of the finest pair.
inline std::pair<double, double> convergence_rates(core::CellType type,
                                                   const std::vector<int>& ns) {
  std::vector<ErrorNorms> e;
  for (int n : ns) {
    e.push_back(solve_manufactured(type, n));
    std::printf("%s n=%d: L2 %.4e  H1 %.4e", std::string(core::cell_name(type)).c_str(), n,
                e.back().l2, e.back().h1);
    if (e.size() > 1) {
      const size_t k = e.size() - 1;
      const double r = std::log(static_cast<double>(ns[k]) / ns[k - 1]);
      std::printf("  rates %.3f %.3f", std::log(e[k - 1].l2 / e[k].l2) / r,
                  std::log(e[k - 1].h1 / e[k].h1) / r);
    }
    std::printf("\n");
  }
  const size_t k = e.size() - 1;
  const double r = std::log(static_cast<double>(ns[k]) / ns[k - 1]);
  return {std::log(e[k - 1].l2 / e[k].l2) / r, std::log(e[k - 1].h1 / e[k].h1) / r};
}

}  // namespace fsci::structure::test
