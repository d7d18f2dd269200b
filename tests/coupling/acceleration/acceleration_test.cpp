// The accelerations on a model fixed-point problem with a known spectrum: H(x) = A x + b with
// A = Q diag(lambda) Q^T. Negative eigenvalues below -1 are what added mass does to the
// Dirichlet-Neumann operator (Causin, Gerbeau & Nobile 2005): the plain iteration diverges,
// a constant omega converges at the rate max |1 - omega (1 - lambda)|, Aitken adapts omega, and
// the quasi-Newton schemes terminate like GMRES (at most one evaluation per distinct
// eigenvalue, plus one).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "coupling/acceleration/Acceleration.hpp"
#include "coupling/acceleration/IqnImvj.hpp"

using namespace fsci::coupling;

namespace {

struct Model {
  Eigen::MatrixXd A;
  Eigen::VectorXd b;
  Eigen::VectorXd H(const Eigen::VectorXd& x) const { return A * x + b; }
};

Eigen::MatrixXd random_orthogonal(int n, unsigned seed) {
  std::mt19937 gen(seed);
  std::normal_distribution<double> d;
  Eigen::MatrixXd M(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) M(i, j) = d(gen);
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(M);
  return qr.householderQ();
}

Model make_model(const Eigen::VectorXd& lambda, unsigned seed = 7) {
  const int n = static_cast<int>(lambda.size());
  const Eigen::MatrixXd Q = random_orthogonal(n, seed);
  Model m;
  m.A = Q * lambda.asDiagonal() * Q.transpose();
  m.b = Eigen::VectorXd::LinSpaced(n, 1.0, 2.0);
  return m;
}

// n eigenvalues spread evenly over [lo, hi].
Eigen::VectorXd spread(int n, double lo, double hi) {
  return Eigen::VectorXd::LinSpaced(n, lo, hi);
}

struct StepResult {
  bool converged = false;
  int evaluations = 0;
  double growth = 0;  // max |r_k| / |r_0|
  Eigen::VectorXd x;
};

// One "time step": iterate from x0 until |r| <= tol |x~| (evaluations of H counted).
StepResult solve_step(Acceleration& acc, const Model& m, Eigen::VectorXd x, int max_it = 200,
                      double tol = 1e-10, const Eigen::VectorXd* scale = nullptr) {
  acc.initialize(scale ? *scale : Eigen::VectorXd::Ones(x.size()));
  StepResult s;
  double r0 = -1;
  for (int k = 0; k < max_it; ++k) {
    const Eigen::VectorXd xt = m.H(x);
    const Eigen::VectorXd r = xt - x;
    ++s.evaluations;
    if (r0 < 0) r0 = r.norm();
    s.growth = std::max(s.growth, r.norm() / r0);
    if (!std::isfinite(r.norm()) || s.growth > 1e12) break;
    if (r.norm() <= tol * xt.norm()) {
      acc.converged();
      s.converged = true;
      s.x = xt;
      return s;
    }
    x = acc.accelerate(xt, r);
  }
  s.x = x;
  return s;
}

std::unique_ptr<Acceleration> make(AccelerationKind k, double omega = 0.5, int reuse = 0) {
  AccelerationParams p;
  p.kind = k;
  p.relaxation = omega;
  p.reuse_steps = reuse;
  return make_acceleration(p);
}

}  // namespace

TEST(Acceleration, WordsRoundTrip) {
  for (auto k : {AccelerationKind::none, AccelerationKind::constant, AccelerationKind::aitken,
                 AccelerationKind::iqn_ils, AccelerationKind::iqn_imvj}) {
    AccelerationKind back{};
    ASSERT_TRUE(acceleration_from_word(acceleration_word(k), back));
    EXPECT_EQ(back, k);
    EXPECT_EQ(make(k)->name(), acceleration_word(k));
  }
  AccelerationKind out{};
  EXPECT_FALSE(acceleration_from_word("iqn", out));
}

// |lambda| up to 1.5: the plain iteration diverges (the added-mass instability).
TEST(Acceleration, PlainIterationDivergesBeyondSpectralRadiusOne) {
  const Model m = make_model(spread(30, -1.5, -0.05));
  auto acc = make(AccelerationKind::none);
  const StepResult s = solve_step(*acc, m, Eigen::VectorXd::Zero(30), 200);
  EXPECT_FALSE(s.converged);
  EXPECT_GT(s.growth, 1e6);
}

// Constant omega: the contraction factor is rho = max |1 - omega (1 - lambda)|; the iteration
// needs about log(tol) / log(rho) evaluations.
TEST(Acceleration, ConstantRelaxationConvergesAtTheTheoreticalRate) {
  const Eigen::VectorXd lambda = spread(30, -1.5, -0.05);
  const Model m = make_model(lambda);
  for (double omega : {0.3, 0.5}) {
    auto acc = make(AccelerationKind::constant, omega);
    const StepResult s = solve_step(*acc, m, Eigen::VectorXd::Zero(30), 500);
    ASSERT_TRUE(s.converged) << omega;
    const double rho = (1.0 - omega * (1.0 - lambda.array())).abs().maxCoeff();
    const double expected = std::log(1e-10) / std::log(rho);
    EXPECT_NEAR(s.evaluations, expected, 0.15 * expected + 3) << "omega " << omega;
  }
  // Beyond 2 / (1 - lambda_min) = 0.8 it diverges again.
  auto acc = make(AccelerationKind::constant, 0.9);
  EXPECT_FALSE(solve_step(*acc, m, Eigen::VectorXd::Zero(30), 300).converged);
}

// Aitken finds a good omega by itself: far fewer evaluations than the best fixed omega
// (omega_opt = 2 / (2 - lambda_min - lambda_max), rate 0.41 -> 26 evaluations).
TEST(Acceleration, AitkenBeatsTheBestConstantRelaxation) {
  const Eigen::VectorXd lambda = spread(30, -1.5, -0.05);
  const Model m = make_model(lambda);
  const double omega_opt = 2.0 / (2.0 - lambda.minCoeff() - lambda.maxCoeff());
  auto best = make(AccelerationKind::constant, omega_opt);
  const StepResult c = solve_step(*best, m, Eigen::VectorXd::Zero(30), 500);
  auto aitken = make(AccelerationKind::aitken, 0.5);
  const StepResult a = solve_step(*aitken, m, Eigen::VectorXd::Zero(30), 500);
  ASSERT_TRUE(c.converged);
  ASSERT_TRUE(a.converged);
  EXPECT_LT(a.evaluations, c.evaluations);
  // Aitken's omega for a single eigenvalue lambda is the exact secant 1 / (1 - lambda): two
  // iterations after the first relaxed one.
  const Model one = make_model(Eigen::VectorXd::Constant(30, -3.0));
  auto a1 = make(AccelerationKind::aitken, 0.2);
  const StepResult s1 = solve_step(*a1, one, Eigen::VectorXd::Zero(30));
  ASSERT_TRUE(s1.converged);
  EXPECT_LE(s1.evaluations, 3);
  EXPECT_NEAR(a1->relaxation(), 1.0 / (1.0 - (-3.0)), 1e-12);
}

// IQN-ILS terminates like GMRES: with d distinct eigenvalues after at most d + 1 secant
// iterations (one more evaluation for the first, relaxed step).
TEST(Acceleration, IqnIlsTerminatesAfterTheNumberOfDistinctEigenvalues) {
  Eigen::VectorXd lambda(40);
  for (int i = 0; i < 40; ++i) lambda[i] = -0.3 - 0.6 * (i % 5);  // 5 distinct values down to -2.7
  const Model m = make_model(lambda);
  auto acc = make(AccelerationKind::iqn_ils);
  const StepResult s = solve_step(*acc, m, Eigen::VectorXd::Zero(40));
  ASSERT_TRUE(s.converged);
  EXPECT_LE(s.evaluations, 5 + 2);
  const Eigen::VectorXd exact = (Eigen::MatrixXd::Identity(40, 40) - m.A).lu().solve(m.b);
  EXPECT_LT((s.x - exact).norm(), 1e-8 * exact.norm());
  // A full spread spectrum: at most n + 2 evaluations, far fewer in practice.
  const Model w = make_model(spread(30, -2.5, -0.05));
  auto acc2 = make(AccelerationKind::iqn_ils);
  const StepResult s2 = solve_step(*acc2, w, Eigen::VectorXd::Zero(30));
  ASSERT_TRUE(s2.converged);
  EXPECT_LE(s2.evaluations, 30 + 2);
}

// Time steps with the same operator and a changing right-hand side: IQN-ILS with reuse of the
// last steps' columns, and IMVJ with its Jacobian, start later steps with the secant
// information of the earlier ones and need far fewer evaluations.
TEST(Acceleration, ReuseAcrossStepsCutsTheIterations) {
  Model m = make_model(spread(30, -2.0, -0.05));
  const Eigen::VectorXd b0 = m.b;
  auto run = [&](Acceleration& acc) {
    std::vector<int> its;
    Eigen::VectorXd x = Eigen::VectorXd::Zero(30);
    for (int step = 0; step < 6; ++step) {
      m.b = b0 * (1.0 + 0.1 * step) + Eigen::VectorXd::LinSpaced(30, 0, 0.05 * step);
      const StepResult s = solve_step(acc, m, x);
      EXPECT_TRUE(s.converged) << acc.name() << " step " << step;
      its.push_back(s.evaluations);
      x = s.x;
    }
    return its;
  };
  auto ils0 = make(AccelerationKind::iqn_ils, 0.5, 0);
  auto ils8 = make(AccelerationKind::iqn_ils, 0.5, 8);
  auto imvj = make(AccelerationKind::iqn_imvj, 0.5);
  const auto a = run(*ils0), b = run(*ils8), c = run(*imvj);
  EXPECT_EQ(a[0], b[0]);
  EXPECT_EQ(a[0], c[0]);
  for (int step = 2; step < 6; ++step) {
    EXPECT_LT(b[step], a[step] / 2) << "IQN-ILS reuse, step " << step;
    EXPECT_LT(c[step], a[step] / 2) << "IQN-IMVJ, step " << step;
  }
}

// IMVJ's restart keeps the memory bounded: the svd restart keeps what matters (later steps stay
// cheap), the zero restart forgets it (the step after a restart costs as much as the first).
TEST(Acceleration, ImvjRestart) {
  Model m = make_model(spread(30, -2.0, -0.05));
  const Eigen::VectorXd b0 = m.b;
  auto run = [&](ImvjRestart mode, std::vector<int>& its, std::vector<int>& ranks) {
    AccelerationParams p;
    p.kind = AccelerationKind::iqn_imvj;
    p.restart_steps = 3;
    p.restart = mode;
    IqnImvj acc(p);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(30);
    for (int step = 0; step < 7; ++step) {
      m.b = b0 * (1.0 + 0.1 * step);
      const StepResult s = solve_step(acc, m, x);
      EXPECT_TRUE(s.converged);
      its.push_back(s.evaluations);
      ranks.push_back(acc.history_rank());
      x = s.x;
    }
  };
  std::vector<int> its_svd, rank_svd, its_zero, rank_zero;
  run(ImvjRestart::svd, its_svd, rank_svd);
  run(ImvjRestart::zero, its_zero, rank_zero);
  EXPECT_EQ(rank_zero[2], 0);  // restarted after the third step
  // Measured: svd 19 2 4 2 4 2 2, zero 19 2 4 17 4 4 17 (restarts after steps 3 and 6).
  EXPECT_GE(its_zero[3], its_zero[0] / 2);
  EXPECT_LE(rank_svd[2], 30);
  EXPECT_GT(rank_svd[2], 0);
  EXPECT_LT(its_svd[3], its_zero[3] / 2);
}

// Weighted inner products make the schemes invariant to the units of the blocks: the same
// problem with one block scaled by 1e6 takes the same iterations when the scale undoes it.
TEST(Acceleration, ScaleMakesTheSchemesUnitInvariant) {
  const int n = 20;
  const Model m = make_model(spread(n, -1.8, -0.1));
  Eigen::VectorXd D = Eigen::VectorXd::Ones(n);
  D.tail(n / 2).setConstant(1e6);
  Model md;
  md.A = D.asDiagonal() * m.A * D.cwiseInverse().asDiagonal();
  md.b = D.cwiseProduct(m.b);
  const Eigen::VectorXd scale = D.cwiseInverse();
  for (auto k : {AccelerationKind::aitken, AccelerationKind::iqn_ils, AccelerationKind::iqn_imvj}) {
    auto a = make(k), b = make(k), c = make(k);
    const StepResult plain = solve_step(*a, m, Eigen::VectorXd::Zero(n));
    const StepResult scaled = solve_step(*b, md, Eigen::VectorXd::Zero(n), 200, 1e-10, &scale);
    ASSERT_TRUE(plain.converged);
    ASSERT_TRUE(scaled.converged);
    EXPECT_EQ(plain.evaluations, scaled.evaluations) << acceleration_word(k);
    EXPECT_LT((D.cwiseInverse().cwiseProduct(scaled.x) - plain.x).norm(), 1e-8 * plain.x.norm());
  }
}

// A checkpoint of the state between steps continues exactly like the uninterrupted scheme.
TEST(Acceleration, SaveAndLoadContinueBitwise) {
  Model m = make_model(spread(25, -2.0, -0.05));
  const Eigen::VectorXd b0 = m.b;
  for (auto k : {AccelerationKind::aitken, AccelerationKind::iqn_ils, AccelerationKind::iqn_imvj}) {
    AccelerationParams p;
    p.kind = k;
    p.reuse_steps = 3;
    p.restart_steps = 2;
    auto ref = make_acceleration(p), first = make_acceleration(p), second = make_acceleration(p);
    Eigen::VectorXd x_ref = Eigen::VectorXd::Zero(25), x = x_ref;
    fsci::core::Checkpoint cp;
    for (int step = 0; step < 5; ++step) {
      m.b = b0 * (1.0 + 0.2 * step);
      x_ref = solve_step(*ref, m, x_ref).x;
      if (step < 3) {
        x = solve_step(*first, m, x).x;
        if (step == 2) first->save(cp, "coupling/acceleration/");
      } else {
        if (step == 3) second->load(cp, "coupling/acceleration/");
        x = solve_step(*second, m, x).x;
      }
    }
    EXPECT_EQ((x - x_ref).norm(), 0.0) << acceleration_word(k);
  }
}
