// Two fields assembled into one block matrix: a dynamic structure (Neo-Hooke, quad4, with its
// mass term) and a stabilized Navier-Stokes fluid (quad4), each writing its residual into its
// segment of a core::BlockVector and its Jacobian into its diagonal block of a core::BlockMatrix
// whose pattern also holds a coupling block. Every entry of the diagonal blocks equals the
// field's own matrix (bitwise: the same element contributions added in the same order), the
// coupling blocks stay zero, and the residual segments equal the fields' own residuals.
#include <gtest/gtest.h>

#include "core/la/BlockSystem.hpp"
#include "fluid/FluidTestUtil.hpp"
#include "structure/support/TestSupport.hpp"

namespace fsci::coupling {
namespace {

structure::StructureConfig structure_config() {
  structure::StructureConfig c = structure::test::base_config(2);
  c.dynamic = true;
  c.bodies.push_back(
      structure::test::make_body(core::make_rectangle(0, 0, 2, 0.5, 6, 3, core::CellType::quad4),
                                 structure::MaterialModel::neo_hooke, 50.0, 0.3, 2.0));
  c.dirichlet.push_back(structure::test::clamp("xmin", {0, 1}));
  return c;
}

const char* kFluid =
    "  mesh: {generator: rectangle, upper: [2, 1], cells: [5, 4], element: quad4}\n"
    "  viscosity: 0.1\n"
    "  dirichlet:\n"
    "    - {boundary: ymin, velocity: [0, 0]}\n"
    "    - {boundary: ymax, velocity: [0, 0]}\n"
    "    - {boundary: xmin, velocity: [\"y*(1 - y)\", 0]}\n";

TEST(FieldBlocks, TwoFieldsInOneMatrixEqualTheirOwnBlocks) {
  structure::StructureField s(structure_config());
  fluid::FluidField f(fluid::test::parse(kFluid, 2));
  // A non-trivial state of both fields.
  s.prepare_step(0.1, 0.1);
  s.apply_increment(Eigen::VectorXd::Random(s.num_equations()) * 1e-2, 1.0);
  f.prepare_step(0.0, 1.0);
  Eigen::VectorXd x = f.state();
  for (int d = 0; d < f.num_dofs(); ++d)
    if (f.dofs().equation(d) >= 0) x[d] += 0.1 * std::sin(1.0 + d);
  f.set_state(x);

  Eigen::VectorXd rs, rf;
  s.evaluate(rs, &s.tangent());
  f.evaluate(rf, &f.jacobian());

  core::BlockLayout L;
  L.add("structure", s.num_equations());
  L.add("fluid", f.num_equations());
  core::BlockMatrix A(L, "test monolithic system");
  A.add_pattern("structure", "structure", s.tangent());
  A.add_pattern("fluid", "fluid", f.jacobian());
  const std::vector<int> rows = {0, 3, 5}, cols = {1, 2};
  A.add_pattern(1, 0, rows, cols);  // a coupling block: fluid rows x structure columns
  EXPECT_TRUE(A.build_pattern());
  EXPECT_EQ(A.matrix().nonzeros(), s.tangent().nonzeros() + f.jacobian().nonzeros() + 6);
  core::BlockVector R(L);
  for (int pass = 0; pass < 2; ++pass) {  // the second pass reuses pattern and maps
    A.set_zero();
    s.evaluate(R.block("structure"), A.block("structure", "structure"));
    f.evaluate(R.block("fluid"), A.block("fluid", "fluid"));
    EXPECT_EQ((A.extract(0, 0) - s.tangent().eigen()).norm(), 0.0);
    EXPECT_EQ((A.extract(1, 1) - f.jacobian().eigen()).norm(), 0.0);
    EXPECT_EQ(A.extract(1, 0).norm(), 0.0);
    EXPECT_EQ(A.extract(0, 1).nonZeros(), 0);
    EXPECT_EQ((R.block("structure") - rs).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ((R.block("fluid") - rf).cwiseAbs().maxCoeff(), 0.0);
  }
  EXPECT_GT(s.tangent().eigen().norm(), 0.0);
  EXPECT_GT(f.jacobian().eigen().norm(), 0.0);
  // Rebuilding the same union keeps the global pattern's id.
  const auto id = A.matrix().pattern_id();
  A.add_pattern("structure", "structure", s.tangent());
  A.add_pattern("fluid", "fluid", f.jacobian());
  A.add_pattern(1, 0, rows, cols);
  EXPECT_FALSE(A.build_pattern());
  EXPECT_EQ(A.matrix().pattern_id(), id);
}

// The field-wise index sets the monolithic coupling splits by.
TEST(FieldBlocks, IndexSetsPartitionTheDofs) {
  structure::StructureField s(structure_config());
  const core::DofMap& d = s.dof_map();
  EXPECT_EQ(d.index_set("dirichlet").size() + d.index_set("interior").size() +
                d.index_set("interface").size(),
            static_cast<size_t>(d.num_dofs()));
  EXPECT_EQ(d.index_set_equations("interior").size(), static_cast<size_t>(s.num_equations()));
  fluid::FluidField f(fluid::test::parse(kFluid, 2));
  EXPECT_EQ(f.dofs().index_set("velocity").size() + f.dofs().index_set("pressure").size(),
            static_cast<size_t>(f.num_dofs()));
  EXPECT_EQ(f.velocity_equations().size() + f.pressure_equations().size(),
            static_cast<size_t>(f.num_equations()));
}

}  // namespace
}  // namespace fsci::coupling
