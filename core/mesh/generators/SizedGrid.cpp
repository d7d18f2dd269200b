#include "core/mesh/generators/SizedGrid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/mesh/generators/Structured.hpp"

namespace fsci::core {

namespace {

double size_at(const SizeKnots& k, double x) {
  if (x <= k.front()[0]) return k.front()[1];
  if (x >= k.back()[0]) return k.back()[1];
  for (size_t i = 1; i < k.size(); ++i)
    if (x <= k[i][0]) {
      const double t = (x - k[i - 1][0]) / (k[i][0] - k[i - 1][0]);
      return (1 - t) * k[i - 1][1] + t * k[i][1];
    }
  return k.back()[1];
}

// Piecewise-linear interpolation of the breakpoints b at the parameter u in [0, 1].
double interpolate(const std::vector<double>& b, double u) {
  const int n = static_cast<int>(b.size()) - 1;
  const double s = std::clamp(u, 0.0, 1.0) * n;
  const int i = std::min(static_cast<int>(s), n - 1);
  return b[i] + (s - i) * (b[i + 1] - b[i]);
}

void check_knots(const SizeKnots& knots) {
  if (knots.empty()) throw std::invalid_argument("sized grid: no size knots");
  for (size_t i = 0; i < knots.size(); ++i) {
    if (!(knots[i][1] > 0)) throw std::invalid_argument("sized grid: cell sizes must be > 0");
    if (i > 0 && !(knots[i][0] > knots[i - 1][0]))
      throw std::invalid_argument("sized grid: knot positions must increase");
  }
}

// Cumulative s(x) = int_lo^x dxi / h(xi) on a fine uniform grid xs (trapezoidal rule).
constexpr int kSamples = 4000;

void cumulative_count(double lo, double hi, const SizeKnots& knots, std::vector<double>& xs,
                      std::vector<double>& s) {
  xs.assign(kSamples + 1, 0.0);
  s.assign(kSamples + 1, 0.0);
  for (int j = 0; j <= kSamples; ++j) xs[j] = lo + (hi - lo) * j / kSamples;
  for (int j = 1; j <= kSamples; ++j)
    s[j] = s[j - 1] +
           0.5 * (xs[j] - xs[j - 1]) * (1 / size_at(knots, xs[j - 1]) + 1 / size_at(knots, xs[j]));
}

}  // namespace

double sized_cell_count(double lo, double hi, const SizeKnots& knots) {
  check_knots(knots);
  std::vector<double> xs, s;
  cumulative_count(lo, hi, knots, xs, s);
  return std::max(1.0, std::round(s[kSamples]));
}

std::vector<double> sized_breakpoints(double lo, double hi, const SizeKnots& knots) {
  check_knots(knots);
  std::vector<double> xs, s;
  cumulative_count(lo, hi, knots, xs, s);
  const int m = kSamples;
  if (!(s[m] < 1e8)) throw std::invalid_argument("sized grid: more than 1e8 cells along one axis");
  const int n = std::max(1, static_cast<int>(std::lround(s[m])));
  std::vector<double> b(n + 1);
  b[0] = lo;
  b[n] = hi;
  int j = 0;
  for (int i = 1; i < n; ++i) {
    const double target = s[m] * i / n;
    while (j < m && s[j + 1] < target) ++j;
    const double t = (target - s[j]) / (s[j + 1] - s[j]);
    b[i] = xs[j] + t * (xs[j + 1] - xs[j]);
  }
  return b;
}

Mesh make_sized_rectangle(const std::array<double, 2>& lo, const std::array<double, 2>& hi,
                          const std::array<SizeKnots, 2>& sizes, CellType type) {
  const auto bx = sized_breakpoints(lo[0], hi[0], sizes[0]);
  const auto by = sized_breakpoints(lo[1], hi[1], sizes[1]);
  StructuredParams p;
  p.n = {static_cast<int>(bx.size()) - 1, static_cast<int>(by.size()) - 1, 1};
  p.type = type;
  return make_structured_2d(p, [&](double u, double v) {
    return std::array<double, 2>{interpolate(bx, u), interpolate(by, v)};
  });
}

Mesh make_sized_box(const std::array<double, 3>& lo, const std::array<double, 3>& hi,
                    const std::array<SizeKnots, 3>& sizes, CellType type) {
  std::array<std::vector<double>, 3> b;
  for (int i = 0; i < 3; ++i) b[i] = sized_breakpoints(lo[i], hi[i], sizes[i]);
  StructuredParams p;
  p.n = {static_cast<int>(b[0].size()) - 1, static_cast<int>(b[1].size()) - 1,
         static_cast<int>(b[2].size()) - 1};
  p.type = type;
  return make_structured_3d(p, [&](double u, double v, double w) {
    return std::array<double, 3>{interpolate(b[0], u), interpolate(b[1], v), interpolate(b[2], w)};
  });
}

}  // namespace fsci::core
