// Quadrature rules (see Quadrature.hpp).
//
//   shape          degree -> rule (exactness degree)
//   point          any    -> the point itself, weight 1
//   line/quad/hex  d      -> tensor Gauss-Legendre with n = d/2 + 1 points per axis (2n - 1)
//   triangle       0-1    -> centroid, 1 point (1)
//                  2      -> 3 interior points (1/6, 1/6), ... (2)
//                  3-4    -> 6 points, two S21 orbits (Dunavant's degree-4 rule) (4)
//                  5      -> 7 points, Radon's rule, closed form (5)
//                  6      -> 12 points, two S21 + one S111 orbit (Dunavant's degree-6 rule) (6)
//                  >= 7   -> collapsed (Duffy) Gauss-Legendre x Gauss-Jacobi(1,0), n^2 points,
//                            n = d/2 + 1 (2n - 1)
//   tetrahedron    0-1    -> centroid (1)
//                  2      -> 4 points, S31 orbit a = (5 - sqrt 5)/20, closed form (2)
//                  3-5    -> 14 points, two S31 + one S22 orbit (Walkington / Keast) (5)
//                  >= 6   -> collapsed Gauss-Legendre x Gauss-Jacobi(1,0) x Gauss-Jacobi(2,0),
//                            n^3 points, n = d/2 + 1 (2n - 1)
// Symmetric rules whose parameters are known only to the published ~15 digits are polished to
// round-off by Gauss-Newton on their moment equations (all monomials up to the degree) when first
// built; the tests then verify exactness monomial by monomial. All weights are positive.
#include "core/fem/Quadrature.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <numbers>
#include <stdexcept>
#include <string>

namespace fsci::core {

namespace {

constexpr int kMaxLine = 63, kMaxQuad = 41, kMaxHex = 21, kMaxTri = 30, kMaxTet = 20;

// ---- Gauss-Jacobi on [-1, 1] with weight (1 - x)^alpha (1 + x)^beta
// ------------------------------ Evaluated in long double (64-bit mantissa on x86): the recurrence
// and the weight formula lose ~n ulps in double, which would show in the weight sums of the larger
// rules.
using Real = long double;

// P_n^{(alpha,beta)}(x) and P_{n-1} by the three-term recurrence.
void jacobi_eval(int n, Real alpha, Real beta, Real x, Real& pn, Real& pn1) {
  Real p0 = 1, p1 = (alpha - beta + (alpha + beta + 2) * x) / 2;
  if (n == 0) {
    pn = p0, pn1 = 0;
    return;
  }
  for (int k = 1; k < n; ++k) {
    const Real s = 2 * k + alpha + beta;
    const Real a1 = 2 * (k + 1) * (k + alpha + beta + 1) * s;
    const Real a2 = (s + 1) * (alpha * alpha - beta * beta);
    const Real a3 = s * (s + 1) * (s + 2);
    const Real a4 = 2 * (k + alpha) * (k + beta) * (s + 2);
    const Real p2 = ((a2 + a3 * x) * p1 - a4 * p0) / a1;
    p0 = p1, p1 = p2;
  }
  pn = p1, pn1 = p0;
}

// Derivative from (2n+a+b)(1-x^2) P_n' = n[(a-b) - (2n+a+b) x] P_n + 2(n+a)(n+b) P_{n-1}.
Real jacobi_derivative(int n, Real alpha, Real beta, Real x, Real pn, Real pn1) {
  const Real s = 2 * n + alpha + beta;
  return (n * ((alpha - beta) - s * x) * pn + 2 * (n + alpha) * (n + beta) * pn1) /
         (s * (1 - x * x));
}

// Newton on P_n from the initial guesses in x, then the weights
// w_i = 2^{a+b+1} Gamma(n+a+1) Gamma(n+b+1) / (Gamma(n+a+b+1) n!) / ((1 - x_i^2) P_n'(x_i)^2).
void jacobi_newton(int n, double alpha_d, double beta_d, std::vector<double>& x,
                   std::vector<double>& w) {
  const Real alpha = alpha_d, beta = beta_d;
  w.resize(n);
  const Real log_c = (alpha + beta + 1) * std::log(Real(2)) + std::lgamma(n + alpha + 1) +
                     std::lgamma(n + beta + 1) - std::lgamma(n + alpha + beta + 1) -
                     std::lgamma(Real(n + 1));
  const Real c = std::exp(log_c);
  for (int i = 0; i < n; ++i) {
    Real xi = x[i], pn = 0, pn1 = 0, dp = 0;
    for (int it = 0; it < 100; ++it) {
      jacobi_eval(n, alpha, beta, xi, pn, pn1);
      dp = jacobi_derivative(n, alpha, beta, xi, pn, pn1);
      const Real dx = pn / dp;
      xi -= dx;
      if (std::abs(dx) < 1e-18L) break;
    }
    jacobi_eval(n, alpha, beta, xi, pn, pn1);
    dp = jacobi_derivative(n, alpha, beta, xi, pn, pn1);
    x[i] = static_cast<double>(xi);
    w[i] = static_cast<double>(c / ((1 - xi * xi) * dp * dp));
  }
}

// Gauss-Jacobi nodes: initial guesses from the eigenvalues of the Jacobi matrix (Golub-Welsch),
// then polished by Newton (the eigen-solver alone loses a few digits in the weights).
void gauss_jacobi(int n, double alpha, double beta, std::vector<double>& x,
                  std::vector<double>& w) {
  Eigen::VectorXd diag(n), sub(std::max(n - 1, 1));
  for (int k = 0; k < n; ++k) {
    const double s = 2 * k + alpha + beta;
    diag[k] = k == 0 ? (beta - alpha) / (alpha + beta + 2)
                     : (beta * beta - alpha * alpha) / (s * (s + 2));
    if (k + 1 < n) {
      const double j = k + 1, t = 2 * j + alpha + beta;
      sub[k] = std::sqrt(4 * j * (j + alpha) * (j + beta) * (j + alpha + beta) /
                         (t * t * (t + 1) * (t - 1)));
    }
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es;
  es.computeFromTridiagonal(diag, sub.head(n - 1), Eigen::EigenvaluesOnly);
  x.assign(es.eigenvalues().data(), es.eigenvalues().data() + n);
  jacobi_newton(n, alpha, beta, x, w);
}

// ---- symmetric simplex rules ----------------------------------------------------------------
// Orbit kinds in barycentric coordinates: triangle S3 (centroid), S21 (a, a, 1-2a),
// S111 (a, b, 1-a-b); tetrahedron S4, S31 (a, a, a, 1-3a), S22 (a, a, 1/2-a, 1/2-a).
enum class Orbit { s3, s21, s111, s4, s31, s22 };

int orbit_params(Orbit o) {  // point parameters (the weight comes on top)
  switch (o) {
    case Orbit::s3:
    case Orbit::s4:
      return 0;
    case Orbit::s21:
    case Orbit::s31:
    case Orbit::s22:
      return 1;
    case Orbit::s111:
      return 2;
  }
  return 0;
}

// Appends the orbit's points (Cartesian = barycentric 1..dim) and weights.
void expand_orbit(Orbit o, const double* p, double w, std::vector<double>& pts,
                  std::vector<double>& wts) {
  auto add = [&](std::initializer_list<double> lam) {
    auto it = lam.begin();
    ++it;  // Cartesian coordinates are the barycentric coordinates 1..dim
    for (; it != lam.end(); ++it) pts.push_back(*it);
    wts.push_back(w);
  };
  switch (o) {
    case Orbit::s3:
      add({1.0 / 3, 1.0 / 3, 1.0 / 3});
      break;
    case Orbit::s21: {
      const double a = p[0], b = 1 - 2 * a;
      add({a, a, b}), add({a, b, a}), add({b, a, a});
      break;
    }
    case Orbit::s111: {
      const double a = p[0], b = p[1], c = 1 - a - b;
      add({a, b, c}), add({a, c, b}), add({b, a, c}), add({b, c, a}), add({c, a, b}),
          add({c, b, a});
      break;
    }
    case Orbit::s4:
      add({0.25, 0.25, 0.25, 0.25});
      break;
    case Orbit::s31: {
      const double a = p[0], b = 1 - 3 * a;
      add({a, a, a, b}), add({a, a, b, a}), add({a, b, a, a}), add({b, a, a, a});
      break;
    }
    case Orbit::s22: {
      const double a = p[0], b = 0.5 - a;
      add({a, a, b, b}), add({a, b, a, b}), add({a, b, b, a}), add({b, a, a, b}), add({b, a, b, a}),
          add({b, b, a, a});
      break;
    }
  }
}

double factorial(int k) {
  return std::tgamma(k + 1.0);
}

// Exact integral of x^a y^b (z^c) over the reference simplex.
double simplex_monomial(int dim, const int* e) {
  if (dim == 2) return factorial(e[0]) * factorial(e[1]) / factorial(e[0] + e[1] + 2);
  return factorial(e[0]) * factorial(e[1]) * factorial(e[2]) / factorial(e[0] + e[1] + e[2] + 3);
}

struct OrbitSpec {
  Orbit kind;
  std::vector<double> params;  // point parameters, then the weight
};

void build_symmetric(const std::vector<OrbitSpec>& spec, QuadratureRule& r) {
  r.points.clear(), r.weights.clear();
  for (const auto& o : spec)
    expand_orbit(o.kind, o.params.data(), o.params[orbit_params(o.kind)], r.points, r.weights);
}

// Gauss-Newton on sum_q w_q m(x_q) = int m for every monomial m of total degree <= degree.
// The published digits are close enough that a few iterations reach round-off.
void polish_symmetric(int dim, int degree, std::vector<OrbitSpec>& spec, QuadratureRule& r) {
  std::vector<std::array<int, 3>> monos;
  for (int a = 0; a <= degree; ++a)
    for (int b = 0; a + b <= degree; ++b)
      for (int c = 0; a + b + c <= degree; ++c) {
        if (dim == 2 && c > 0) break;
        monos.push_back({a, b, c});
      }
  std::vector<double*> unknowns;
  for (auto& o : spec)
    for (double& p : o.params) unknowns.push_back(&p);
  const int nm = static_cast<int>(monos.size()), nu = static_cast<int>(unknowns.size());
  auto residual = [&](Eigen::VectorXd& res) {
    build_symmetric(spec, r);
    res.resize(nm);
    for (int m = 0; m < nm; ++m) {
      double s = 0;
      for (int q = 0; q < r.size(); ++q) {
        double v = r.weights[q];
        for (int i = 0; i < dim; ++i) v *= std::pow(r.points[q * dim + i], monos[m][i]);
        s += v;
      }
      res[m] = s - simplex_monomial(dim, monos[m].data());
    }
  };
  Eigen::VectorXd res, res_h;
  Eigen::MatrixXd Jac(nm, nu);
  residual(res);
  for (int it = 0; it < 20 && res.lpNorm<Eigen::Infinity>() > 1e-17; ++it) {
    for (int j = 0; j < nu; ++j) {  // central differences: the residual is a smooth polynomial
      const double save = *unknowns[j], h = 1e-7;
      *unknowns[j] = save + h;
      residual(res_h);
      Jac.col(j) = res_h;
      *unknowns[j] = save - h;
      residual(res_h);
      Jac.col(j) = (Jac.col(j) - res_h) / (2 * h);
      *unknowns[j] = save;
    }
    residual(res);
    const Eigen::VectorXd step = Jac.colPivHouseholderQr().solve(-res);
    for (int j = 0; j < nu; ++j) *unknowns[j] += step[j];
    residual(res);
  }
  if (res.lpNorm<Eigen::Infinity>() > 1e-14)
    throw std::logic_error("quadrature: symmetric simplex rule of degree " +
                           std::to_string(degree) + " did not converge");
}

// ---- rule construction ------------------------------------------------------------------------
void tensor_rule(int dim, int degree, QuadratureRule& r) {
  const int n = degree / 2 + 1;
  std::vector<double> x, w;
  gauss_legendre(n, x, w);
  r.degree = 2 * n - 1;
  const int nz = dim == 3 ? n : 1, ny = dim >= 2 ? n : 1;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < n; ++i) {
        r.points.push_back(x[i]);
        if (dim >= 2) r.points.push_back(x[j]);
        if (dim == 3) r.points.push_back(x[k]);
        r.weights.push_back(w[i] * (dim >= 2 ? w[j] : 1.0) * (dim == 3 ? w[k] : 1.0));
      }
}

// Collapsed coordinates: triangle xi = (1+a)(1-b)/4, eta = (1+b)/2, Jacobian (1-b)/8;
// tetrahedron xi = (1+a)(1-b)(1-c)/8, eta = (1+b)(1-c)/4, zeta = (1+c)/2, Jacobian
// (1-b)(1-c)^2/64. The (1-b), (1-c)^2 factors are Gauss-Jacobi weights, so n points per axis
// integrate total degree 2n - 1 exactly.
void collapsed_rule(int dim, int degree, QuadratureRule& r) {
  const int n = degree / 2 + 1;
  std::vector<double> xa, wa, xb, wb, xc, wc;
  gauss_legendre(n, xa, wa);
  gauss_jacobi(n, 1.0, 0.0, xb, wb);
  if (dim == 3) gauss_jacobi(n, 2.0, 0.0, xc, wc);
  r.degree = 2 * n - 1;
  if (dim == 2) {
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        r.points.push_back(0.25 * (1 + xa[i]) * (1 - xb[j]));
        r.points.push_back(0.5 * (1 + xb[j]));
        r.weights.push_back(wa[i] * wb[j] / 8);
      }
  } else {
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          r.points.push_back(0.125 * (1 + xa[i]) * (1 - xb[j]) * (1 - xc[k]));
          r.points.push_back(0.25 * (1 + xb[j]) * (1 - xc[k]));
          r.points.push_back(0.5 * (1 + xc[k]));
          r.weights.push_back(wa[i] * wb[j] * wc[k] / 64);
        }
  }
}

void triangle_rule(int degree, QuadratureRule& r) {
  if (degree >= 7) return collapsed_rule(2, degree, r);
  std::vector<OrbitSpec> spec;
  bool polish = true;
  if (degree <= 1) {
    r.degree = 1, polish = false;
    spec = {{Orbit::s3, {0.5}}};
  } else if (degree == 2) {
    r.degree = 2, polish = false;
    spec = {{Orbit::s21, {1.0 / 6, 1.0 / 6}}};
  } else if (degree <= 4) {
    // Dunavant (1985), degree 4 (weights for area 1, halved here).
    r.degree = 4;
    spec = {{Orbit::s21, {0.445948490915965, 0.5 * 0.223381589678011}},
            {Orbit::s21, {0.091576213509771, 0.5 * 0.109951743655322}}};
  } else if (degree == 5) {
    // Radon's 7-point rule in closed form.
    r.degree = 5, polish = false;
    const double s = std::sqrt(15.0);
    spec = {{Orbit::s3, {0.5 * 9.0 / 40}},
            {Orbit::s21, {(6 - s) / 21, 0.5 * (155 - s) / 1200}},
            {Orbit::s21, {(6 + s) / 21, 0.5 * (155 + s) / 1200}}};
  } else {
    // Dunavant (1985), degree 6.
    r.degree = 6;
    spec = {{Orbit::s21, {0.249286745170910, 0.5 * 0.116786275726379}},
            {Orbit::s21, {0.063089014491502, 0.5 * 0.050844906370207}},
            {Orbit::s111, {0.053145049844817, 0.310352451033784, 0.5 * 0.082851075618374}}};
  }
  if (polish) polish_symmetric(2, r.degree, spec, r);
  build_symmetric(spec, r);
}

void tetrahedron_rule(int degree, QuadratureRule& r) {
  if (degree >= 6) return collapsed_rule(3, degree, r);
  std::vector<OrbitSpec> spec;
  bool polish = true;
  if (degree <= 1) {
    r.degree = 1, polish = false;
    spec = {{Orbit::s4, {1.0 / 6}}};
  } else if (degree == 2) {
    r.degree = 2, polish = false;
    spec = {{Orbit::s31, {(5 - std::sqrt(5.0)) / 20, 1.0 / 24}}};
  } else {
    // 14-point degree-5 rule (Walkington 2000; Keast 1986), weights for volume 1 scaled by 1/6.
    r.degree = 5;
    spec = {{Orbit::s31, {0.0927352503108912, 0.0734930431163619 / 6}},
            {Orbit::s31, {0.3108859192633006, 0.1126879257180159 / 6}},
            {Orbit::s22, {0.0455037041256496, 0.0425460207770815 / 6}}};
  }
  if (polish) polish_symmetric(3, r.degree, spec, r);
  build_symmetric(spec, r);
}

std::unique_ptr<QuadratureRule> make_rule(Shape shape, int degree) {
  auto r = std::make_unique<QuadratureRule>();
  r->shape = shape;
  switch (shape) {
    case Shape::point:
      r->dim = 0, r->degree = kMaxLine;
      r->weights = {1.0};
      break;
    case Shape::line:
      r->dim = 1, tensor_rule(1, degree, *r);
      break;
    case Shape::quadrilateral:
      r->dim = 2, tensor_rule(2, degree, *r);
      break;
    case Shape::hexahedron:
      r->dim = 3, tensor_rule(3, degree, *r);
      break;
    case Shape::triangle:
      r->dim = 2, triangle_rule(degree, *r);
      break;
    case Shape::tetrahedron:
      r->dim = 3, tetrahedron_rule(degree, *r);
      break;
  }
  return r;
}

const char* shape_name(Shape s) {
  switch (s) {
    case Shape::point:
      return "point";
    case Shape::line:
      return "line";
    case Shape::triangle:
      return "triangle";
    case Shape::quadrilateral:
      return "quadrilateral";
    case Shape::tetrahedron:
      return "tetrahedron";
    case Shape::hexahedron:
      return "hexahedron";
  }
  return "?";
}

}  // namespace

int max_quadrature_degree(Shape shape) {
  switch (shape) {
    case Shape::point:
      return kMaxLine;
    case Shape::line:
      return kMaxLine;
    case Shape::quadrilateral:
      return kMaxQuad;
    case Shape::hexahedron:
      return kMaxHex;
    case Shape::triangle:
      return kMaxTri;
    case Shape::tetrahedron:
      return kMaxTet;
  }
  return 0;
}

const QuadratureRule& quadrature(Shape shape, int degree) {
  if (degree < 0 || degree > max_quadrature_degree(shape))
    throw std::invalid_argument(std::string("quadrature: no ") + shape_name(shape) +
                                " rule of degree " + std::to_string(degree) + " (available 0.." +
                                std::to_string(max_quadrature_degree(shape)) + ")");
  static std::mutex mutex;
  static std::map<std::pair<Shape, int>, std::unique_ptr<QuadratureRule>> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto& slot = cache[{shape, degree}];
  if (!slot) slot = make_rule(shape, degree);
  return *slot;
}

void gauss_legendre(int n, std::vector<double>& x, std::vector<double>& w) {
  if (n < 1) throw std::invalid_argument("gauss_legendre: need n >= 1 points");
  static std::mutex mutex;
  static std::map<int, std::pair<std::vector<double>, std::vector<double>>> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(n);
  if (it == cache.end()) {
    // Initial guesses cos(pi (i + 3/4) / (n + 1/2)) lie within the basin of each root; the
    // roots come out in increasing order after the sign flip.
    std::vector<double> xs(n), ws;
    for (int i = 0; i < n; ++i) xs[i] = -std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
    jacobi_newton(n, 0.0, 0.0, xs, ws);
    // Exact symmetry (x_i = -x_{n-1-i}) so odd monomials integrate to exactly zero.
    for (int i = 0; i < n / 2; ++i) {
      const double xm = 0.5 * (xs[n - 1 - i] - xs[i]), wm = 0.5 * (ws[i] + ws[n - 1 - i]);
      xs[i] = -xm, xs[n - 1 - i] = xm, ws[i] = ws[n - 1 - i] = wm;
    }
    if (n % 2 == 1) xs[n / 2] = 0.0;
    it = cache.emplace(n, std::make_pair(std::move(xs), std::move(ws))).first;
  }
  x = it->second.first;
  w = it->second.second;
}

}  // namespace fsci::core
