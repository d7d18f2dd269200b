// Shape functions of every cell type: partition of unity, Kronecker property at the nodes,
// derivatives against central differences, and completeness (each element reproduces exactly the
// polynomial space it claims, and not a monomial outside it).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "core/fem/ShapeFunctions.hpp"

namespace fsci::core {
namespace {

std::vector<CellType> volume_types() {
  std::vector<CellType> v;
  for (CellType t : all_cell_types)
    if (t != CellType::point1) v.push_back(t);
  return v;
}

// Random points inside the reference cell.
std::vector<std::array<double, 3>> random_points(CellType t, int count, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), s(0.0, 1.0);
  std::vector<std::array<double, 3>> pts;
  const int d = cell_dim(t);
  while (static_cast<int>(pts.size()) < count) {
    std::array<double, 3> x{0, 0, 0};
    double sum = 0;
    for (int i = 0; i < d; ++i) {
      x[i] = is_simplex(t) ? s(gen) : u(gen);
      sum += x[i];
    }
    if (is_simplex(t) && sum >= 1.0) continue;
    pts.push_back(x);
  }
  return pts;
}

TEST(ShapeFunctions, Point1) {
  double N = 0, xi = 0;
  shape_values(CellType::point1, &xi, &N);
  EXPECT_EQ(N, 1.0);
  EXPECT_EQ(ShapeFunctions<CellType::point1>::num_nodes, 1);
}

TEST(ShapeFunctions, PartitionOfUnity) {
  for (CellType t : volume_types()) {
    const int n = cell_num_nodes(t), d = cell_dim(t);
    std::vector<double> N(n), dN(n * d), d2N(n * d * d);
    for (const auto& x : random_points(t, 20, 1)) {
      shape_values(t, x.data(), N.data());
      shape_gradients(t, x.data(), dN.data());
      shape_hessians(t, x.data(), d2N.data());
      double s = 0;
      for (double v : N) s += v;
      EXPECT_NEAR(s, 1.0, 1e-14) << cell_name(t);
      for (int i = 0; i < d; ++i) {
        double g = 0;
        for (int a = 0; a < n; ++a) g += dN[a * d + i];
        EXPECT_NEAR(g, 0.0, 1e-13) << cell_name(t);
        for (int j = 0; j < d; ++j) {
          double h = 0;
          for (int a = 0; a < n; ++a) h += d2N[(a * d + i) * d + j];
          EXPECT_NEAR(h, 0.0, 1e-13) << cell_name(t);
        }
      }
    }
  }
}

TEST(ShapeFunctions, KroneckerAtNodes) {
  for (CellType t : volume_types()) {
    const int n = cell_num_nodes(t);
    const auto ref = cell_reference_nodes(t);
    std::vector<double> N(n);
    for (int b = 0; b < n; ++b) {
      shape_values(t, ref.data() + 3 * b, N.data());
      for (int a = 0; a < n; ++a)
        EXPECT_NEAR(N[a], a == b ? 1.0 : 0.0, 1e-15) << cell_name(t) << " N" << a << " at " << b;
    }
  }
}

TEST(ShapeFunctions, DerivativesMatchCentralDifferences) {
  const double h = 1e-5;
  for (CellType t : volume_types()) {
    const int n = cell_num_nodes(t), d = cell_dim(t);
    std::vector<double> N(n), Np(n), Nm(n), dN(n * d), dNp(n * d), dNm(n * d), d2N(n * d * d);
    for (const auto& x0 : random_points(t, 10, 2)) {
      shape_gradients(t, x0.data(), dN.data());
      shape_hessians(t, x0.data(), d2N.data());
      for (int j = 0; j < d; ++j) {
        auto xp = x0, xm = x0;
        xp[j] += h, xm[j] -= h;
        shape_values(t, xp.data(), Np.data());
        shape_values(t, xm.data(), Nm.data());
        shape_gradients(t, xp.data(), dNp.data());
        shape_gradients(t, xm.data(), dNm.data());
        for (int a = 0; a < n; ++a) {
          // Shape functions are polynomials of degree <= 3 per variable on these cells, so the
          // central-difference error is O(h^2) ~ 1e-10 and round-off ~ 1e-11.
          EXPECT_NEAR(dN[a * d + j], (Np[a] - Nm[a]) / (2 * h), 1e-9) << cell_name(t);
          for (int i = 0; i < d; ++i)
            EXPECT_NEAR(d2N[(a * d + i) * d + j], (dNp[a * d + i] - dNm[a * d + i]) / (2 * h), 1e-9)
                << cell_name(t) << " a=" << a << " i=" << i << " j=" << j;
        }
      }
    }
  }
}

TEST(ShapeFunctions, HessiansAreSymmetric) {
  for (CellType t : volume_types()) {
    const int n = cell_num_nodes(t), d = cell_dim(t);
    std::vector<double> d2N(n * d * d);
    for (const auto& x : random_points(t, 5, 3)) {
      shape_hessians(t, x.data(), d2N.data());
      for (int a = 0; a < n; ++a)
        for (int i = 0; i < d; ++i)
          for (int j = 0; j < d; ++j)
            EXPECT_EQ(d2N[(a * d + i) * d + j], d2N[(a * d + j) * d + i]) << cell_name(t);
    }
  }
}

// Exponent vectors of the element's polynomial space.
bool in_space(CellType t, const std::array<int, 3>& e) {
  const int d = cell_dim(t), p = cell_order(t);
  int total = 0, maxe = 0, twos = 0;
  for (int i = 0; i < d; ++i) total += e[i], maxe = std::max(maxe, e[i]), twos += e[i] == 2;
  for (int i = d; i < 3; ++i)
    if (e[i] != 0) return false;
  if (is_simplex(t)) return total <= p;
  if (t == CellType::quad8 || t == CellType::hex20) return maxe <= 2 && twos <= 1;
  return maxe <= p;
}

double monomial(const std::array<int, 3>& e, const double* x, int d) {
  double v = 1;
  for (int i = 0; i < d; ++i) v *= std::pow(x[i], e[i]);
  return v;
}

TEST(ShapeFunctions, ReproduceExactlyTheirPolynomialSpace) {
  for (CellType t : volume_types()) {
    const int n = cell_num_nodes(t), d = cell_dim(t);
    const auto ref = cell_reference_nodes(t);
    std::vector<double> N(n), dN(n * d);
    int dim_space = 0;
    for (int a = 0; a <= 3; ++a)
      for (int b = 0; b <= (d >= 2 ? 3 : 0); ++b)
        for (int c = 0; c <= (d == 3 ? 3 : 0); ++c) {
          const std::array<int, 3> e{a, b, c};
          const bool inside = in_space(t, e);
          dim_space += inside;
          double worst = 0;
          for (const auto& x : random_points(t, 8, 4)) {
            shape_values(t, x.data(), N.data());
            shape_gradients(t, x.data(), dN.data());
            double v = 0;
            std::vector<double> g(d, 0.0);
            for (int k = 0; k < n; ++k) {
              const double pk = monomial(e, ref.data() + 3 * k, d);
              v += pk * N[k];
              for (int i = 0; i < d; ++i) g[i] += pk * dN[k * d + i];
            }
            worst = std::max(worst, std::abs(v - monomial(e, x.data(), d)));
            for (int i = 0; i < d; ++i) {
              auto em = e;
              const double exact = e[i] == 0 ? 0.0 : (em[i] -= 1, e[i] * monomial(em, x.data(), d));
              if (inside) {
                EXPECT_NEAR(g[i], exact, 1e-13) << cell_name(t);
              }
            }
          }
          if (inside)
            EXPECT_LT(worst, 1e-14) << cell_name(t) << " x^" << a << " y^" << b << " z^" << c;
          else
            EXPECT_GT(worst, 1e-8)
                << cell_name(t) << " should not reproduce x^" << a << " y^" << b << " z^" << c;
        }
    EXPECT_EQ(dim_space, n) << cell_name(t) << ": space dimension equals node count";
  }
}

TEST(ShapeFunctions, CompileTimeMatchesRunTime) {
  const double xi[3] = {0.2, -0.3, 0.1};
  double a[27], b[27];
  ShapeFunctions<CellType::hex20>::values(xi, a);
  shape_values(CellType::hex20, xi, b);
  for (int i = 0; i < 20; ++i) EXPECT_EQ(a[i], b[i]);
  static_assert(ShapeFunctions<CellType::tet10>::num_nodes == 10);
  static_assert(ShapeFunctions<CellType::quad8>::dim == 2);
}

TEST(ShapeFunctions, TabulateMatchesPointwise) {
  for (CellType t : volume_types()) {
    const auto& rule = quadrature(t, 3);
    const Tabulation tab = tabulate(t, rule, true);
    const int n = cell_num_nodes(t), d = cell_dim(t);
    ASSERT_EQ(tab.num_points, rule.size());
    std::vector<double> N(n), dN(n * d), d2N(n * d * d);
    for (int q = 0; q < rule.size(); ++q) {
      shape_values(t, rule.point(q), N.data());
      shape_gradients(t, rule.point(q), dN.data());
      shape_hessians(t, rule.point(q), d2N.data());
      for (int a = 0; a < n; ++a) EXPECT_EQ(tab.values(q)[a], N[a]);
      for (int k = 0; k < n * d; ++k) EXPECT_EQ(tab.gradients(q)[k], dN[k]);
      for (int k = 0; k < n * d * d; ++k) EXPECT_EQ(tab.hessians(q)[k], d2N[k]);
    }
  }
  EXPECT_THROW(tabulate(CellType::hex8, quadrature(Shape::tetrahedron, 2)), std::invalid_argument);
}

}  // namespace
}  // namespace fsci::core
