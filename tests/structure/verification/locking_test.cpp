// Near incompressibility (nu = 0.499, compressible Neo-Hooke) on Cook's membrane: the F-bar
// quad4 and hex8 elements agree with the converged higher-order value within 2%, while the
// standard quad4 and hex8 lock (tip displacement far too small).
//
// Reference: quad9 on a 32 x 32 mesh (plane strain), checked to be converged against 16 x 16.
// 3D: Cook's membrane extruded by one cell of thickness 1 with u_z = 0 on both faces, i.e.
// the same plane-strain problem solved with hex8.
#include <gtest/gtest.h>

#include <cmath>

#include "../support/TestSupport.hpp"
#include "core/mesh/generators/Shapes.hpp"
#include "core/mesh/generators/Structured.hpp"

namespace fsci::structure {
namespace {

using core::CellType;

core::Mesh cooks_3d(int n, CellType t) {
  core::StructuredParams sp;
  sp.n = {n, n, 1};
  sp.type = t;
  sp.block_name = "membrane";
  sp.side_names = {"left", "right", "bottom", "top", "front", "back"};
  return core::make_structured_3d(sp, [](double u, double v, double w) -> std::array<double, 3> {
    return {48.0 * u, 44.0 * u + 44.0 * v - 28.0 * u * v, w};
  });
}

// u_y at the midpoint of the loaded edge, (48, 52) (a node for even n).
double tip_uy(CellType t, int n, Technology tech, double nu) {
  const int dim = core::cell_dim(t);
  StructureConfig c = test::base_config(dim);
  c.newton.abs_residual = 1e-10;
  c.newton.rel_residual = 1e-12;
  c.bodies.push_back(test::make_body(dim == 2 ? core::make_cooks_membrane(n, t) : cooks_3d(n, t),
                                     MaterialModel::neo_hooke, 1.0985, nu, 0.0, tech));
  c.dirichlet.push_back(
      test::clamp("left", dim == 2 ? std::vector<int>{0, 1} : std::vector<int>{0, 1, 2}));
  if (dim == 3) {
    c.dirichlet.push_back(test::clamp("front", {2}));
    c.dirichlet.push_back(test::clamp("back", {2}));
  }
  NeumannConfig load;
  load.boundary = {0, "right", true};
  load.traction = VectorFunction(std::array<ScalarFunction, 3>{
      ScalarFunction(0.0), ScalarFunction(core::Expression("0.0625*t")), ScalarFunction(0.0)});
  c.neumann.push_back(load);
  MonitorConfig m;
  m.name = "uy_tip";
  m.component = 1;
  m.point = std::array<double, 3>{48, 52, 0};
  StructureField f(std::move(c));
  test::run_steps(f, 10, 1.0);
  return f.monitor_value(m);
}

TEST(Locking, FbarIsLockingFreeAtNu0499) {
  const double nu = 0.499;
  const double ref16 = tip_uy(CellType::quad9, 16, Technology::standard, nu);
  const double ref = tip_uy(CellType::quad9, 32, Technology::standard, nu);
  std::printf("nu = 0.499 reference quad9: 16x16 %.5f, 32x32 %.5f mm\n", ref16, ref);
  EXPECT_LT(std::abs(ref16 - ref) / ref, 0.01) << "reference converged to 1%";
  const double q4 = tip_uy(CellType::quad4, 16, Technology::standard, nu);
  const double q4f = tip_uy(CellType::quad4, 16, Technology::fbar, nu);
  const double h8 = tip_uy(CellType::hex8, 16, Technology::standard, nu);
  const double h8f = tip_uy(CellType::hex8, 16, Technology::fbar, nu);
  std::printf(
      "16x16: quad4 %.5f (%+.1f%%), quad4 F-bar %.5f (%+.2f%%), hex8 %.5f (%+.1f%%), "
      "hex8 F-bar %.5f (%+.2f%%)\n",
      q4, 100 * (q4 - ref) / ref, q4f, 100 * (q4f - ref) / ref, h8, 100 * (h8 - ref) / ref, h8f,
      100 * (h8f - ref) / ref);
  EXPECT_LT(std::abs(q4f - ref) / ref, 0.02);
  EXPECT_LT(std::abs(h8f - ref) / ref, 0.02);
  EXPECT_GT((ref - q4) / ref, 0.10) << "standard quad4 locks";
  EXPECT_GT((ref - h8) / ref, 0.10) << "standard hex8 locks";
}

}  // namespace
}  // namespace fsci::structure
