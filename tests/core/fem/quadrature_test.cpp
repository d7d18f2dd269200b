// Quadrature: every rule integrates every monomial up to its stated degree exactly (closed-form
// reference integrals), its weights are positive and sum to the reference volume, its points lie
// inside the cell, and the stated degree is tight (some monomial of degree + 1 is not exact).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/fem/CellType.hpp"
#include "core/fem/Quadrature.hpp"

namespace fsci::core {
namespace {

double fact(int k) {
  return std::tgamma(k + 1.0);
}

// Closed-form integrals over the reference domains of CellType.hpp.
double exact_integral(Shape s, const std::array<int, 3>& e) {
  auto line = [](int k) { return k % 2 ? 0.0 : 2.0 / (k + 1); };
  switch (s) {
    case Shape::point:
      return 1.0;
    case Shape::line:
      return line(e[0]);
    case Shape::quadrilateral:
      return line(e[0]) * line(e[1]);
    case Shape::hexahedron:
      return line(e[0]) * line(e[1]) * line(e[2]);
    case Shape::triangle:
      return fact(e[0]) * fact(e[1]) / fact(e[0] + e[1] + 2);
    case Shape::tetrahedron:
      return fact(e[0]) * fact(e[1]) * fact(e[2]) / fact(e[0] + e[1] + e[2] + 3);
  }
  return 0;
}

int shape_dim(Shape s) {
  switch (s) {
    case Shape::point:
      return 0;
    case Shape::line:
      return 1;
    case Shape::triangle:
    case Shape::quadrilateral:
      return 2;
    default:
      return 3;
  }
}
bool tensor(Shape s) {
  return s == Shape::line || s == Shape::quadrilateral || s == Shape::hexahedron;
}

double reference_volume(Shape s) {
  switch (s) {
    case Shape::point:
      return 1.0;
    case Shape::line:
      return 2.0;
    case Shape::triangle:
      return 0.5;
    case Shape::quadrilateral:
      return 4.0;
    case Shape::tetrahedron:
      return 1.0 / 6;
    case Shape::hexahedron:
      return 8.0;
  }
  return 0;
}

// Quadrature of x^e[0] y^e[1] z^e[2], with the powers tabulated per point and axis.
struct PowerTable {
  int dim, maxp;
  std::vector<double> p;  // [(q*dim + i)*(maxp+1) + k]
  PowerTable(const QuadratureRule& r, int maxp_) : dim(r.dim), maxp(maxp_) {
    p.resize(static_cast<size_t>(r.size()) * dim * (maxp + 1));
    for (int q = 0; q < r.size(); ++q)
      for (int i = 0; i < dim; ++i) {
        double v = 1;
        for (int k = 0; k <= maxp; ++k) p[(q * dim + i) * (maxp + 1) + k] = v, v *= r.point(q)[i];
      }
  }
  double integrate(const QuadratureRule& r, const std::array<int, 3>& e) const {
    double s = 0;
    for (int q = 0; q < r.size(); ++q) {
      double v = r.weights[q];
      for (int i = 0; i < dim; ++i) v *= p[(q * dim + i) * (maxp + 1) + e[i]];
      s += v;
    }
    return s;
  }
};

// All exponent vectors of "degree d" for the shape: per variable <= d (tensor) or total <= d.
std::vector<std::array<int, 3>> monomials(Shape s, int d) {
  std::vector<std::array<int, 3>> out;
  const int dim = shape_dim(s);
  for (int a = 0; a <= d; ++a)
    for (int b = 0; b <= (dim >= 2 ? d : 0); ++b)
      for (int c = 0; c <= (dim == 3 ? d : 0); ++c) {
        if (!tensor(s) && a + b + c > d) continue;
        out.push_back({a, b, c});
      }
  return out;
}

// Error relative to the size of the integral (or, for integrals that vanish by symmetry, to the
// integral of |monomial|, which is bounded below by the even-power integral).
double relative_error(Shape s, const std::array<int, 3>& e, double got) {
  const double exact = exact_integral(s, e);
  std::array<int, 3> even = e;
  for (int& k : even) k += k % 2;
  const double scale = std::max(std::abs(exact), exact_integral(s, even));
  return std::abs(got - exact) / scale;
}

class QuadratureShapes : public ::testing::TestWithParam<Shape> {};

TEST_P(QuadratureShapes, ExactToStatedDegreeAndTight) {
  const Shape s = GetParam();
  const int dim = shape_dim(s);
  for (int deg = 0; deg <= max_quadrature_degree(s); ++deg) {
    const QuadratureRule& r = quadrature(s, deg);
    ASSERT_GE(r.degree, deg);
    ASSERT_EQ(r.dim, dim);
    ASSERT_EQ(r.shape, s);
    ASSERT_EQ(static_cast<int>(r.points.size()), r.size() * dim);
    double wsum = 0;
    for (int q = 0; q < r.size(); ++q) {
      EXPECT_GT(r.weights[q], 0.0) << "deg " << deg;
      wsum += r.weights[q];
      double sum = 0;
      for (int i = 0; i < dim; ++i) {
        const double x = r.point(q)[i];
        sum += x;
        if (tensor(s)) {
          EXPECT_LT(std::abs(x), 1.0);
        } else {
          EXPECT_GT(x, 0.0);
        }
      }
      if (!tensor(s)) {
        EXPECT_LT(sum, 1.0);
      }
    }
    EXPECT_NEAR(wsum, reference_volume(s), 1e-14 * reference_volume(s)) << "deg " << deg;
    if (s == Shape::point) continue;

    const PowerTable pw(r, r.degree + 1);
    double worst = 0;
    for (const auto& e : monomials(s, r.degree))
      worst = std::max(worst, relative_error(s, e, pw.integrate(r, e)));
    EXPECT_LT(worst, 1e-13) << "shape " << static_cast<int>(s) << " degree " << r.degree;

    // Tightness. Tensor rules: n-point Gauss-Legendre misses x^(2n) by exactly the Gauss
    // remainder int p_n^2 (p_n the monic Legendre polynomial); check that value where it is above
    // round-off, and always check that P_n(x)^2 (degree 2n) integrates to ~0 instead of
    // 2/(2n+1). Simplex rules: some monomial of total degree + 1 is missed, measurably so for the
    // low degrees (the miss of a collapsed rule shrinks like 4^-n below round-off).
    if (tensor(s)) {
      const int n = r.degree / 2 + 1;
      const double other = std::pow(2.0, dim - 1);  // integral of 1 over the other axes
      const double remainder = std::exp((2 * n + 1) * std::log(2.0) + 4 * std::lgamma(n + 1.0) -
                                        std::log(2 * n + 1.0) - 2 * std::lgamma(2 * n + 1.0));
      const std::array<int, 3> xp{r.degree + 1, 0, 0};
      const double miss = pw.integrate(r, xp) - exact_integral(s, xp);
      if (remainder > 1e-8 * exact_integral(s, xp) / other) {
        EXPECT_NEAR(miss, -remainder * other, 1e-6 * remainder * other) << "n " << n;
      }
      double pn2 = 0;
      for (int q = 0; q < r.size(); ++q) {
        double p0 = 1, p1 = r.point(q)[0];
        for (int k = 1; k < n; ++k) {
          const double p2 = ((2 * k + 1) * r.point(q)[0] * p1 - k * p0) / (k + 1);
          p0 = p1, p1 = p2;
        }
        pn2 += r.weights[q] * p1 * p1;
      }
      EXPECT_NEAR(pn2, 0.0, 1e-12) << "n " << n;  // exact: other * 2/(2n+1)
    } else if (r.degree <= 13) {
      double miss = 0;
      for (const auto& e : monomials(s, r.degree + 1))
        if (e[0] + e[1] + e[2] == r.degree + 1)
          miss = std::max(miss, relative_error(s, e, pw.integrate(r, e)));
      EXPECT_GT(miss, 1e-9) << "degree " << r.degree << " is not tight";
    }
  }
  EXPECT_THROW(quadrature(s, max_quadrature_degree(s) + 1), std::invalid_argument);
  EXPECT_THROW(quadrature(s, -1), std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(All, QuadratureShapes,
                         ::testing::Values(Shape::point, Shape::line, Shape::quadrilateral,
                                           Shape::hexahedron, Shape::triangle, Shape::tetrahedron));

TEST(Quadrature, MaximumDegreesMeetTheRequirements) {
  EXPECT_GE(max_quadrature_degree(Shape::line), 19);
  EXPECT_GE(max_quadrature_degree(Shape::quadrilateral), 19);
  EXPECT_GE(max_quadrature_degree(Shape::hexahedron), 19);
  EXPECT_GE(max_quadrature_degree(Shape::triangle), 12);
  EXPECT_GE(max_quadrature_degree(Shape::tetrahedron), 10);
}

TEST(Quadrature, LowDegreeSimplexRulesAreTheCheapSymmetricOnes) {
  EXPECT_EQ(quadrature(Shape::triangle, 1).size(), 1);
  EXPECT_EQ(quadrature(Shape::triangle, 2).size(), 3);
  EXPECT_EQ(quadrature(Shape::triangle, 3).size(), 6);
  EXPECT_EQ(quadrature(Shape::triangle, 4).size(), 6);
  EXPECT_EQ(quadrature(Shape::triangle, 5).size(), 7);
  EXPECT_EQ(quadrature(Shape::triangle, 6).size(), 12);
  EXPECT_EQ(quadrature(Shape::tetrahedron, 1).size(), 1);
  EXPECT_EQ(quadrature(Shape::tetrahedron, 2).size(), 4);
  EXPECT_EQ(quadrature(Shape::tetrahedron, 5).size(), 14);
  EXPECT_EQ(quadrature(CellType::hex27, 5).size(), 27);
}

TEST(Quadrature, CachedReferenceIsStable) {
  const QuadratureRule* a = &quadrature(Shape::hexahedron, 3);
  quadrature(Shape::hexahedron, 4);
  quadrature(Shape::triangle, 17);
  EXPECT_EQ(a, &quadrature(Shape::hexahedron, 3));
}

TEST(GaussLegendre, ClosedFormSmallRules) {
  std::vector<double> x, w;
  gauss_legendre(2, x, w);
  EXPECT_NEAR(x[1], 1 / std::sqrt(3.0), 2e-16);
  EXPECT_EQ(x[0], -x[1]);
  EXPECT_NEAR(w[0], 1.0, 1e-15);
  gauss_legendre(3, x, w);
  EXPECT_NEAR(x[2], std::sqrt(0.6), 2e-16);
  EXPECT_EQ(x[1], 0.0);
  EXPECT_NEAR(w[1], 8.0 / 9, 1e-15);
  EXPECT_NEAR(w[0], 5.0 / 9, 1e-15);
  EXPECT_THROW(gauss_legendre(0, x, w), std::invalid_argument);
}

TEST(GaussLegendre, LargeRulesExact) {
  for (int n : {10, 25, 40, 64}) {
    std::vector<double> x, w;
    gauss_legendre(n, x, w);
    ASSERT_EQ(static_cast<int>(x.size()), n);
    for (int i = 1; i < n; ++i) EXPECT_LT(x[i - 1], x[i]);
    for (int k = 0; k <= 2 * n - 1; k += 2) {
      double s = 0;
      for (int i = 0; i < n; ++i) s += w[i] * std::pow(x[i], k);
      EXPECT_NEAR(s, 2.0 / (k + 1), 1e-13 * 2.0 / (k + 1)) << "n " << n << " k " << k;
    }
    // x^(2n) is missed by the Gauss remainder 2^(2n+1) (n!)^4 / ((2n+1) ((2n)!)^2) (it is below
    // round-off for the larger n, so the P_n^2 check in ExactToStatedDegreeAndTight covers those).
    if (n <= 10) {
      double s = 0;
      for (int i = 0; i < n; ++i) s += w[i] * std::pow(x[i], 2 * n);
      const double rem = std::exp((2 * n + 1) * std::log(2.0) + 4 * std::lgamma(n + 1.0) -
                                  std::log(2 * n + 1.0) - 2 * std::lgamma(2 * n + 1.0));
      EXPECT_NEAR(2.0 / (2 * n + 1) - s, rem, 1e-6 * rem) << "x^2n is not exact";
    }
  }
}

}  // namespace
}  // namespace fsci::core
