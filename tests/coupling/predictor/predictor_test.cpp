// Predictors: Lagrange extrapolation of order 0, 1, 2 reproduces polynomials of that order
// exactly (also for varying steps), falls back to a lower order while the history is short, and
// survives a checkpoint.
#include <gtest/gtest.h>

#include "coupling/predictor/Predictor.hpp"

using namespace fsci::coupling;

namespace {
Eigen::VectorXd poly(double t, int order) {
  Eigen::VectorXd x(2);
  x << 1.0 + (order >= 1 ? 2.0 * t : 0.0) + (order >= 2 ? -0.5 * t * t : 0.0), -3.0;
  return x;
}
}  // namespace

TEST(Predictor, ReproducesPolynomialsOfItsOrder) {
  const double ts[] = {0.0, 0.1, 0.25, 0.3};  // uneven steps
  for (auto kind : {PredictorKind::constant, PredictorKind::linear, PredictorKind::quadratic}) {
    const int order = static_cast<int>(kind);
    Predictor p(kind);
    for (double t : ts) p.converged(t, poly(t, order));
    EXPECT_LT((p.predict(0.42) - poly(0.42, order)).norm(), 1e-13) << predictor_word(kind);
    if (order < 2) {  // one order higher is not exact
      EXPECT_GT((p.predict(0.42) - poly(0.42, order + 1)).norm(), 1e-3);
    }
  }
}

TEST(Predictor, ShortHistoryFallsBack) {
  Predictor p(PredictorKind::quadratic);
  p.converged(0.0, poly(0.0, 2));
  EXPECT_LT((p.predict(0.1) - poly(0.0, 2)).norm(), 1e-15);  // constant
  p.converged(0.1, poly(0.1, 1));
  EXPECT_LT((p.predict(0.2) - poly(0.2, 1)).norm(), 1e-13);  // linear through the two
  // Constant steps: 3 x_n - 3 x_n-1 + x_n-2.
  Predictor q(PredictorKind::quadratic);
  Eigen::VectorXd a(1), b(1), c(1);
  a << 1.0;
  b << 4.0;
  c << 2.0;
  q.converged(0.0, a);
  q.converged(1.0, b);
  q.converged(2.0, c);
  EXPECT_NEAR(q.predict(3.0)[0], 3 * 2.0 - 3 * 4.0 + 1.0, 1e-13);
}

TEST(Predictor, CheckpointRoundTrip) {
  Predictor p(PredictorKind::linear), q(PredictorKind::linear);
  for (double t : {0.0, 0.1, 0.2}) p.converged(t, poly(t, 2));
  fsci::core::Checkpoint cp;
  p.save(cp, "coupling/predictor/");
  q.load(cp, "coupling/predictor/");
  EXPECT_EQ((p.predict(0.3) - q.predict(0.3)).norm(), 0.0);
  Predictor r;
  EXPECT_THROW(r.load(fsci::core::Checkpoint{}, "coupling/predictor/"), std::runtime_error);
}
