#pragma once
// Mean, amplitude and frequency of a periodic signal, as the Turek-Hron and DFG benchmarks
// define them: over the last full period, mean = (max + min) / 2 and amplitude =
// (max - min) / 2; the frequency is the number of periods between the first and the last
// upward crossing of the signal's average, divided by the time between them (crossings
// linearly interpolated between samples).
#include <algorithm>
#include <cstddef>
#include <vector>

namespace fsci::test {

struct PeriodicStats {
  double mean = 0, amplitude = 0, frequency = 0;
  int periods = 0;  // full periods seen in the window; < 2 means no periodic state
};

// `t` and `x` sampled together; only samples with t >= t_from count.
inline PeriodicStats periodic_stats(const std::vector<double>& t, const std::vector<double>& x,
                                    double t_from) {
  std::vector<double> ts, xs;
  for (std::size_t k = 0; k < t.size() && k < x.size(); ++k)
    if (t[k] >= t_from) {
      ts.push_back(t[k]);
      xs.push_back(x[k]);
    }
  PeriodicStats s;
  if (xs.size() < 3) return s;
  double avg = 0;
  for (double v : xs) avg += v / static_cast<double>(xs.size());
  std::vector<double> up;
  for (std::size_t k = 1; k < xs.size(); ++k)
    if (xs[k - 1] < avg && xs[k] >= avg)
      up.push_back(ts[k - 1] + (avg - xs[k - 1]) / (xs[k] - xs[k - 1]) * (ts[k] - ts[k - 1]));
  s.periods = static_cast<int>(up.size()) - 1;
  if (s.periods < 1) return s;
  double mx = -1e300, mn = 1e300;
  for (std::size_t k = 0; k < ts.size(); ++k)
    if (ts[k] >= up[up.size() - 2] && ts[k] <= up.back()) {
      mx = std::max(mx, xs[k]);
      mn = std::min(mn, xs[k]);
    }
  s.mean = 0.5 * (mx + mn);
  s.amplitude = 0.5 * (mx - mn);
  s.frequency = s.periods / (up.back() - up.front());
  return s;
}

}  // namespace fsci::test
