// Mesh motion of the ALE fluid: pseudo-elasticity reproduces rigid motions exactly (with
// stiffening) and linear motions exactly (without: the patch test). On the Turek-Hron channel
// with the flag bent like a cantilever: the default stiffening by distance keeps every cell
// healthy at FSI2's tip amplitude (8 cm), where Jacobian-based stiffening (Stein et al. 2003)
// and plain elasticity invert the cells above the tip; the quality check sees the inversion.
#include <gtest/gtest.h>

#include <cmath>

#include "core/mesh/generators/Structured.hpp"
#include "core/mesh/generators/TurekHron.hpp"
#include "fluid/ale/MeshMotion.hpp"

using namespace fsci;

namespace {

std::vector<int> all_boundary_nodes(const core::Mesh& m) {
  const core::CellBlock b = core::extract_boundary(m);
  std::vector<int> n(b.connectivity.begin(), b.connectivity.end());
  std::sort(n.begin(), n.end());
  n.erase(std::unique(n.begin(), n.end()), n.end());
  return n;
}

Eigen::Matrix3Xd displacement_at(const core::Mesh& m, const std::vector<int>& nodes,
                                 const std::function<Eigen::Vector3d(const double*)>& f) {
  Eigen::Matrix3Xd d(3, nodes.size());
  for (size_t k = 0; k < nodes.size(); ++k) d.col(k) = f(m.node(nodes[k]));
  return d;
}

double max_error(const core::Mesh& m, const Eigen::VectorXd& d,
                 const std::function<Eigen::Vector3d(const double*)>& f) {
  double e = 0;
  for (int n = 0; n < m.num_nodes(); ++n) {
    const Eigen::Vector3d ex = f(m.node(n));
    for (int i = 0; i < m.dim; ++i) e = std::max(e, std::abs(d[n * m.dim + i] - ex[i]));
  }
  return e;
}

}  // namespace

TEST(MeshMotion, ReproducesRigidAndLinearMotions) {
  const core::Mesh m = core::make_rectangle(0, 0, 2, 1, 8, 5, core::CellType::quad9, 1.5, 1.0);
  const auto bnd = all_boundary_nodes(m);
  // A small rigid rotation plus translation (linearized: zero strain) with stiffening.
  auto rigid = [](const double* x) {
    return Eigen::Vector3d(0.1 - 0.02 * x[1], 0.05 + 0.02 * x[0], 0);
  };
  fluid::MeshMotion mm(m, bnd, {0.2, 1.0, 1.0});
  Eigen::VectorXd d;
  mm.solve(displacement_at(m, bnd, rigid), d);
  EXPECT_LT(max_error(m, d, rigid), 1e-13);
  // A general linear motion needs a homogeneous pseudo-solid (chi = 0).
  auto linear = [](const double* x) {
    return Eigen::Vector3d(0.1 * x[0] + 0.03 * x[1], -0.05 * x[0] + 0.02 * x[1] + 0.01, 0);
  };
  fluid::MeshMotion plain(m, bnd, {0.3, 0.0, 0.0});
  plain.solve(displacement_at(m, bnd, linear), d);
  EXPECT_LT(max_error(m, d, linear), 1e-13);
  EXPECT_NEAR(fluid::min_jacobian_ratio(m, d), (1.1 * 1.02 + 0.03 * 0.05), 1e-12);
}

// The flag bent like a cantilever (Euler-Bernoulli kinematics: tip deflection w, the sections
// rotate with the slope), as the Turek-Hron channel's interface motion.
Eigen::Matrix3Xd bent_flag(const core::Mesh& m, const std::vector<int>& nodes, double tip) {
  const double x0 = 0.2 + std::sqrt(0.05 * 0.05 - 0.01 * 0.01), L = 0.6 - x0;
  Eigen::Matrix3Xd d(3, nodes.size());
  for (size_t k = 0; k < nodes.size(); ++k) {
    const double* x = m.node(nodes[k]);
    const double s = std::max(0.0, (x[0] - x0) / L);
    const double w = tip * s * s * (3 - s) / 2, th = tip * (6 * s - 3 * s * s) / (2 * L);
    d.col(k) << -(x[1] - 0.2) * std::sin(th), w + (x[1] - 0.2) * (std::cos(th) - 1), 0;
  }
  return d;
}

TEST(MeshMotion, DistanceStiffeningKeepsTheCellsAroundABentFlag) {
  for (int level : {0, 1}) {
    core::TurekHronParams p;
    p.level = level;
    const core::Mesh m = core::make_turek_hron_channel(p);
    const auto iface = m.face_set_nodes("flag");
    auto quality = [&](const fluid::MeshMotionParams& mp, double tip) {
      fluid::MeshMotion mm(m, iface, mp);
      Eigen::VectorXd d;
      mm.solve(bent_flag(m, iface, tip), d);
      // Interface nodes follow exactly; the walls stay.
      for (size_t k = 0; k < iface.size(); ++k)
        EXPECT_EQ(d[iface[k] * 2 + 1], bent_flag(m, iface, tip)(1, k));
      for (int n : m.face_set_nodes("walls")) EXPECT_EQ(d[n * 2 + 1], 0.0);
      return fluid::min_jacobian_ratio(m, d);
    };
    const fluid::MeshMotionParams by_distance;  // the default: beta = 1, chi = 0
    EXPECT_GT(quality(by_distance, 0.08), 0.4) << level;
    EXPECT_GT(quality(by_distance, 0.10), 0.3) << level;
    EXPECT_LE(quality({0.2, 0.0, 1.0}, 0.06), 0.0) << level;  // Jacobian-based only
    EXPECT_LE(quality({0.2, 0.0, 0.0}, 0.06), 0.0) << level;  // plain elasticity
  }
}

TEST(MeshMotion, QualityCheckFindsTheInvertedCell) {
  core::TurekHronParams p;
  const core::Mesh m = core::make_turek_hron_channel(p);
  const auto iface = m.face_set_nodes("flag");
  fluid::MeshMotion mm(m, iface, fluid::MeshMotionParams{});
  Eigen::VectorXd d;
  mm.solve(bent_flag(m, iface, 0.25), d);  // through the upper wall
  std::pair<int, int> worst{-1, -1};
  EXPECT_LE(fluid::min_jacobian_ratio(m, d, &worst), 0.0);
  EXPECT_EQ(worst.first, 0);
  EXPECT_GE(worst.second, 0);
}
