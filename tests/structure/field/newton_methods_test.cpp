// The Newton methods and line searches (solver.newton.method, line_search) on the structure in
// 2D and 3D: Cook's membrane (quad4, 10 load steps) and the FEniCSx peer's 3D cantilever (hex8,
// 5 load steps, bench/run_beam3d_vs_peer.py's problem on a coarse mesh). Each ends at full
// Newton's displacement to the Newton tolerance; modified and inexact Newton factorize less.
#include <gtest/gtest.h>

#include <string>

#include "core/mesh/generators/Shapes.hpp"
#include "core/mesh/generators/Structured.hpp"
#include "structure/StructureField.hpp"
#include "../support/TestSupport.hpp"

namespace fsci::structure {
namespace {

StructureConfig cooks_q1(int n) {
  StructureConfig c;
  c.dim = 2;
  c.newton.test = core::ConvergenceTest::residual;
  c.newton.abs_residual = 1e-10;
  c.newton.rel_residual = 0;
  c.newton.max_iterations = 60;
  BodyConfig b;
  b.mesh = core::make_cooks_membrane(n, core::CellType::quad4);
  b.material.model = MaterialModel::neo_hooke;
  b.material.elastic = {1.0985, 0.3};
  c.bodies.push_back(std::move(b));
  c.dirichlet.push_back(test::clamp("left", {0, 1}));
  NeumannConfig nc;
  nc.boundary = {0, "right", true};
  nc.traction = VectorFunction(std::array<ScalarFunction, 3>{
      ScalarFunction(0.0), ScalarFunction(core::Expression("0.0625*t")), ScalarFunction(0.0)});
  c.neumann.push_back(nc);
  return c;
}

// beam_3d.py's problem: [8n, n, n] hex8 on [0,10] x [0,1]^2, Neo-Hooke E = 1000, nu = 0.3,
// dead traction (0, 0, -2 t) on x = 10, ||R|| < 1e-9.
StructureConfig peer_cantilever(int n) {
  StructureConfig c;
  c.dim = 3;
  c.newton.test = core::ConvergenceTest::residual;
  c.newton.abs_residual = 1e-9;
  c.newton.rel_residual = 0;
  c.newton.max_iterations = 60;
  BodyConfig b;
  b.mesh = core::make_box({0, 0, 0}, {10, 1, 1}, {8 * n, n, n}, core::CellType::hex8);
  b.material.model = MaterialModel::neo_hooke;
  b.material.elastic = {1000.0, 0.3};
  c.bodies.push_back(std::move(b));
  c.dirichlet.push_back(test::clamp("xmin", {0, 1, 2}));
  NeumannConfig nc;
  nc.boundary = {0, "xmax", true};
  nc.traction = VectorFunction(std::array<ScalarFunction, 3>{
      ScalarFunction(0.0), ScalarFunction(0.0), ScalarFunction(core::Expression("-2*t"))});
  c.neumann.push_back(nc);
  return c;
}

struct RunResult {
  Eigen::VectorXd d;
  int iterations = 0, factorizations = 0;
};

RunResult run(StructureConfig c, int steps, core::NewtonMethod method, core::LineSearch ls) {
  c.newton.method = method;
  c.newton.line_search = ls;
  StructureField f(std::move(c));
  RunResult r;
  for (const auto& res : test::run_steps(f, steps, 1.0)) r.iterations += res.iterations;
  r.d = f.displacement();
  r.factorizations = f.linear_solver().stats().numeric_count;
  return r;
}

struct Case {
  const char* name;
  StructureConfig (*config)(int);
  int n, steps;
  double tolerance;  // |d - d_full|_inf: the residual floor times the compliance, with margin
};

class StructureNewtonMethods : public ::testing::TestWithParam<Case> {};

TEST_P(StructureNewtonMethods, SameDisplacementAsFullNewton) {
  const Case& k = GetParam();
  const RunResult full = run(k.config(k.n), k.steps, core::NewtonMethod::full, core::LineSearch::none);
  ASSERT_GT(full.d.norm(), 0.0);
  for (auto method :
       {core::NewtonMethod::modified, core::NewtonMethod::inexact, core::NewtonMethod::full})
    for (auto ls : {core::LineSearch::none, core::LineSearch::energy}) {
      if (method == core::NewtonMethod::full && ls == core::LineSearch::none) continue;
      const std::string what = std::string(k.name) + " method " +
                               std::to_string(static_cast<int>(method)) + " line search " +
                               std::to_string(static_cast<int>(ls));
      const RunResult r = run(k.config(k.n), k.steps, method, ls);
      ASSERT_EQ(r.d.size(), full.d.size());
      EXPECT_LE((r.d - full.d).lpNorm<Eigen::Infinity>(), k.tolerance) << what;
      if (method != core::NewtonMethod::full) {
        EXPECT_LT(r.factorizations, full.factorizations) << what;
      }
    }
}

INSTANTIATE_TEST_SUITE_P(Structure, StructureNewtonMethods,
                         ::testing::Values(Case{"cooks_2d", cooks_q1, 8, 10, 1e-8},
                                           Case{"cantilever_3d", peer_cantilever, 2, 5, 1e-7}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace fsci::structure
