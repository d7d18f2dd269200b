// Output side of the field: a checkpoint taken mid-run and loaded into a fresh field continues
// bitwise identically; XDMF/HDF5 output is written per step with the named fields; the cell
// Cauchy stress and von Mises of a homogeneous state equal the closed form; monitors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "../support/TestSupport.hpp"
#include "core/io/Checkpoint.hpp"

namespace fsci::structure {
namespace {

using core::CellType;

StructureConfig dynamic_beam() {
  StructureConfig c = test::base_config(2);
  c.dynamic = true;
  c.integrator.rho_inf = 0.9;
  c.bodies.push_back(test::make_body(core::make_rectangle(0, 0, 5, 1, 10, 2, CellType::quad9),
                                     MaterialModel::neo_hooke, 100.0, 0.3, 1.0));
  c.dirichlet.push_back(test::clamp("xmin", {0, 1}));
  NeumannConfig n;
  n.boundary = {0, "xmax", true};
  n.traction = VectorFunction(std::array<ScalarFunction, 3>{
      ScalarFunction(0.0), ScalarFunction(core::Expression("-2*sin(3*t)")), ScalarFunction(0.0)});
  c.neumann.push_back(n);
  MonitorConfig m;
  m.name = "uy_tip";
  m.component = 1;
  m.point = std::array<double, 3>{5, 0.5, 0};
  c.monitors.push_back(m);
  return c;
}

TEST(StructureOutput, RestartIsBitwiseIdentical) {
  const double dt = 0.05;
  StructureField a(dynamic_beam());
  for (int s = 1; s <= 3; ++s) {
    a.prepare_step(s * dt, dt);
    ASSERT_TRUE(a.solve().converged);
    a.commit_step();
  }
  core::Checkpoint cp;
  cp.step = 3;
  cp.time = a.time();
  a.save(cp);
  std::filesystem::create_directories(FSCI_TEST_TMP);
  const std::string path = std::string(FSCI_TEST_TMP) + "/structure_checkpoint.h5";
  cp.write(path);
  for (int s = 4; s <= 6; ++s) {
    a.prepare_step(s * dt, dt);
    ASSERT_TRUE(a.solve().converged);
    a.commit_step();
  }
  StructureField b(dynamic_beam());
  b.load(core::Checkpoint::read(path));
  EXPECT_EQ(b.time(), 3 * dt);
  for (int s = 4; s <= 6; ++s) {
    b.prepare_step(s * dt, dt);
    ASSERT_TRUE(b.solve().converged);
    b.commit_step();
  }
  EXPECT_GT(a.displacement().cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_EQ((a.displacement() - b.displacement()).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((a.velocity() - b.velocity()).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((a.acceleration() - b.acceleration()).cwiseAbs().maxCoeff(), 0.0);
  std::map<std::string, double> ra, rb;
  a.monitor(ra);
  b.monitor(rb);
  EXPECT_EQ(ra.at("uy_tip"), rb.at("uy_tip"));
  EXPECT_EQ(ra.at("kinetic_energy"), rb.at("kinetic_energy"));
  EXPECT_LT(ra.at("uy_tip"), 0.0);
}

TEST(StructureOutput, WritesXdmfAndHdf5) {
  const std::string dir = std::string(FSCI_TEST_TMP) + "/structure_output";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  StructureField f(dynamic_beam());
  f.open_output(dir, false, 0.0);
  for (int s = 1; s <= 2; ++s) {
    f.prepare_step(s * 0.05, 0.05);
    ASSERT_TRUE(f.solve().converged);
    f.commit_step();
    f.write_output(f.time());
  }
  ASSERT_TRUE(std::filesystem::exists(dir + "/structure.xdmf"));
  ASSERT_TRUE(std::filesystem::exists(dir + "/structure.h5"));
  std::ifstream in(dir + "/structure.xdmf");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string xml = ss.str();
  for (const char* name :
       {"displacement", "velocity", "stress", "von_mises", "stress_nodal", "von_mises_nodal"})
    EXPECT_NE(xml.find(std::string("\"") + name + "\""), std::string::npos) << name;
}

// Uniaxial stretch with rollers: the cell Cauchy stress is sigma = P F^T / J (F_33 = 1 in
// plane strain, sigma_33 from S_33) in every cell; von Mises from it.
TEST(StructureOutput, CellStressOfHomogeneousState) {
  StructureConfig c = test::base_config(2);
  c.bodies.push_back(test::make_body(core::make_rectangle(0, 0, 1, 1, 3, 3, CellType::quad4),
                                     MaterialModel::neo_hooke, 2.0, 0.3));
  c.dirichlet.push_back(test::clamp("xmin", {0}));
  c.dirichlet.push_back(test::clamp("ymin", {1}));
  const double lam = 1.2;  // prescribed stretch in x, free contraction in y
  DirichletConfig dx;
  dx.boundary = {0, "xmax", true};
  dx.components = {0};
  dx.values.emplace_back(core::Expression(std::to_string(lam - 1) + "*t"));
  c.dirichlet.push_back(dx);
  StructureField f(std::move(c));
  test::run_steps(f, 2, 1.0);
  const Eigen::MatrixXd U = f.nodal(f.displacement());
  // The homogeneous contraction: u_y = (mu_y - 1) y at the top.
  const double stretch_y = 1.0 + U(f.boundary_nodes({0, "ymax", true}).back(), 1);
  Tensor2<2> F = Tensor2<2>::Identity(), S;
  F(0, 0) = lam;
  F(1, 1) = stretch_y;
  const NeoHooke nh = NeoHooke::from({2.0, 0.3});
  nh.stress<2>(F, S);
  const double J = F.determinant();
  Eigen::Matrix3d sig = Eigen::Matrix3d::Zero();
  sig.topLeftCorner<2, 2>() = F * S * F.transpose() / J;
  sig(2, 2) = nh.out_of_plane_stress<2>(F) / J;
  EXPECT_NEAR(sig(1, 1), 0.0, 1e-10);  // free contraction: no lateral stress
  std::vector<double> sigma, vm;
  f.cell_stress(sigma, vm);
  ASSERT_EQ(sigma.size(), 9u * 9u);
  const Eigen::Matrix3d dev = sig - sig.trace() / 3 * Eigen::Matrix3d::Identity();
  const double vm_exact = std::sqrt(1.5 * dev.squaredNorm());
  for (int cell = 0; cell < 9; ++cell) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) EXPECT_NEAR(sigma[cell * 9 + i * 3 + j], sig(i, j), 1e-10);
    EXPECT_NEAR(vm[cell], vm_exact, 1e-10);
  }
  // Reaction on xmin balances sigma_11 * J / F_22... i.e. the first Piola traction P_11 * H.
  MonitorConfig r;
  r.quantity = MonitorQuantity::reaction;
  r.component = 0;
  r.boundary = BoundaryRef{0, "xmin", true};
  EXPECT_NEAR(f.monitor_value(r), -(F * S)(0, 0), 1e-10);
}

}  // namespace
}  // namespace fsci::structure
