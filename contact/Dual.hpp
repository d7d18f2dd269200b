#pragma once
// Forward-mode automatic differentiation with a fixed number of independent variables: a value
// and its gradient, propagated exactly through +, -, *, / and sqrt (no truncation error: the
// derivative is the one of the computed function, to round-off).
//
// The mortar integrals (D, M, weighted gaps) of one slave/master element pair are evaluated
// once in Dual<N> arithmetic, N = the pair's nodal coordinates and slave nodal normals; the
// gradients are their consistent linearization (Popp et al. 2009/2010 derive the same terms by
// hand). In 3D that is the reference pass (MortarOptions::dual_linearization); the default one
// keeps only the per-element and per-pair quantities in Dual<N> (MortarPair3DLinearization.hpp). Generic code is written for a scalar type S (double or Dual<N>) and reads values with
// value(s); comparisons and branches always use values, so the derivative is the one of the
// branch taken (the generalized derivative at kinks).
#include <Eigen/Core>
#include <cmath>

namespace fsci::contact {

template <int N>
struct Dual {
  using Grad = Eigen::Matrix<double, N, 1>;
  static constexpr int size = N;
  double v = 0.0;
  Grad d = Grad::Zero();

  Dual() = default;
  Dual(double value) : v(value), d(Grad::Zero()) {}  // NOLINT: constants enter expressions
  Dual(double value, const Grad& grad) : v(value), d(grad) {}
  // The i-th independent variable with value `value`.
  static Dual variable(double value, int i) {
    Dual r(value);
    r.d[i] = 1.0;
    return r;
  }

  Dual& operator+=(const Dual& o) {
    v += o.v;
    d += o.d;
    return *this;
  }
  Dual& operator-=(const Dual& o) {
    v -= o.v;
    d -= o.d;
    return *this;
  }
  Dual& operator*=(const Dual& o) {
    d = o.v * d + v * o.d;
    v *= o.v;
    return *this;
  }
  Dual& operator*=(double s) {
    v *= s;
    d *= s;
    return *this;
  }
  Dual& operator/=(const Dual& o) {
    const double inv = 1.0 / o.v;
    v *= inv;
    d = (d - v * o.d) * inv;
    return *this;
  }
  Dual& operator/=(double s) { return *this *= (1.0 / s); }
  // this += a * b without temporaries (the integrands' inner loops).
  void add_product(const Dual& a, const Dual& b) {
    v += a.v * b.v;
    d += a.v * b.d + b.v * a.d;
  }
  void add_product(const Dual& a, double b) {
    v += a.v * b;
    d += b * a.d;
  }
};

template <int N>
inline Dual<N> operator-(const Dual<N>& a) {
  return Dual<N>(-a.v, -a.d);
}
template <int N>
inline Dual<N> operator+(Dual<N> a, const Dual<N>& b) {
  return a += b;
}
template <int N>
inline Dual<N> operator-(Dual<N> a, const Dual<N>& b) {
  return a -= b;
}
template <int N>
inline Dual<N> operator*(const Dual<N>& a, const Dual<N>& b) {
  return Dual<N>(a.v * b.v, b.v * a.d + a.v * b.d);
}
template <int N>
inline Dual<N> operator/(Dual<N> a, const Dual<N>& b) {
  return a /= b;
}
template <int N>
inline Dual<N> operator+(Dual<N> a, double b) {
  a.v += b;
  return a;
}
template <int N>
inline Dual<N> operator+(double b, Dual<N> a) {
  a.v += b;
  return a;
}
template <int N>
inline Dual<N> operator-(Dual<N> a, double b) {
  a.v -= b;
  return a;
}
template <int N>
inline Dual<N> operator-(double b, const Dual<N>& a) {
  return Dual<N>(b - a.v, -a.d);
}
template <int N>
inline Dual<N> operator*(Dual<N> a, double b) {
  return a *= b;
}
template <int N>
inline Dual<N> operator*(double b, Dual<N> a) {
  return a *= b;
}
template <int N>
inline Dual<N> operator/(Dual<N> a, double b) {
  return a *= (1.0 / b);
}
template <int N>
inline Dual<N> operator/(double b, const Dual<N>& a) {
  const double inv = 1.0 / a.v;
  return Dual<N>(b * inv, (-b * inv * inv) * a.d);
}
template <int N>
inline Dual<N> sqrt(const Dual<N>& a) {
  const double s = std::sqrt(a.v);
  return Dual<N>(s, (0.5 / s) * a.d);
}

inline double value(double x) {
  return x;
}
template <int N>
inline double value(const Dual<N>& x) {
  return x.v;
}

// Scalar traits for generic code: the number of derivative slots (0 for double).
template <class S>
struct ScalarSize {
  static constexpr int value = 0;
};
template <int N>
struct ScalarSize<Dual<N>> {
  static constexpr int value = N;
};

}  // namespace fsci::contact
