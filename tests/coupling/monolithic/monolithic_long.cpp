// The monolithic coupling without shape derivatives (coupling.monolithic.shape_derivatives:
// false) on Turek-Hron FSI1: the inexact Newton converges linearly (measured contraction about
// 0.78 per iteration, some 100 iterations to 1e-8) to the state of the exact one. A study, not
// a unit test: about 30 s.
#include <gtest/gtest.h>

#include <cmath>

#include "core/io/CsvMonitor.hpp"
#include "support/RunApp.hpp"

using fsci::test::run_app;
using fsci::test::scratch_dir;

namespace {

// Turek & Hron (2006), FSI1, finest level (their table; tip displacement in m, forces in N/m).
constexpr double kUxA = 0.0227e-3, kUyA = 0.8209e-3, kDrag = 14.295, kLift = 0.7638;

struct Outcome {
  int exit_code = -1;
  std::string err;
  fsci::core::CsvTable monitor, residuals;
};

Outcome run(const std::string& scene, const std::string& name, const std::string& args) {
  const auto dir = scratch_dir("monolithic_" + name);
  const auto r = run_app("run '" + std::string(FSCI_SOURCE_DIR) + "/configs/" + scene +
                             "' -q -o out --set output.fields=false " + args,
                         dir);
  Outcome out;
  out.exit_code = r.exit_code;
  out.err = r.err;
  if (r.exit_code == 0) {
    out.monitor = fsci::core::read_csv((dir / "out" / "monitor.csv").string());
    out.residuals = fsci::core::read_csv((dir / "out" / "coupling.csv").string());
  }
  return out;
}

double last(const fsci::core::CsvTable& t, const std::string& column) {
  return t.rows.back()[t.column(column)];
}

// The relative residuals of step 1, iteration by iteration.
std::vector<double> first_step_residuals(const fsci::core::CsvTable& t) {
  std::vector<double> r;
  for (const auto& row : t.rows)
    if (row[t.column("step")] == 1) r.push_back(row[t.column("residual")]);
  return r;
}

}  // namespace

TEST(Monolithic, WithoutShapeDerivativesLinearToTheSameState) {
  const Outcome exact =
      run("turek-hron-fsi1.yaml", "fsi1_sd", "--set coupling.algorithm=monolithic");
  ASSERT_EQ(exact.exit_code, 0) << exact.err;
  const Outcome inexact = run("turek-hron-fsi1.yaml", "fsi1_nosd",
                              "--set coupling.algorithm=monolithic"
                              " --set coupling.monolithic.shape_derivatives=false"
                              " --set coupling.monolithic.max_iterations=200");
  ASSERT_EQ(inexact.exit_code, 0) << inexact.err;
  EXPECT_GT(last(inexact.monitor, "coupling_iterations"),
            last(exact.monitor, "coupling_iterations") + 2);
  // Linear: the late contraction factors stay roughly constant and well above quadratic.
  const auto r = first_step_residuals(inexact.residuals);
  ASSERT_GE(r.size(), 6u);
  const size_t n = r.size();
  const double q1 = r[n - 2] / r[n - 3], q2 = r[n - 3] / r[n - 4];
  EXPECT_GT(q1, 1e-3);
  EXPECT_LT(q1, 1.0);
  EXPECT_NEAR(std::log(q1), std::log(q2), std::log(10.0));
  EXPECT_NEAR(last(inexact.monitor, "uy_A"), last(exact.monitor, "uy_A"), 1e-6 * kUyA);
  EXPECT_NEAR(last(inexact.monitor, "drag"), last(exact.monitor, "drag"), 1e-6 * kDrag);
}
