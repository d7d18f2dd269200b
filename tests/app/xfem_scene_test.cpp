// The XFEM fluid through the CLI: a fluid section with `embedded` is built by the scene's field
// registry as the XFEM fluid (coupling/FieldRegistry.cpp), its monitors reach monitor.csv, and
// its input errors exit 1 naming the line. DFG 2D-1 (configs/dfg-2d-1-xfem.yaml) on a coarse
// background (h = 0.01 at the cylinder, 5,490 DOFs): c_D 5.657 against 5.5795 (John & Matthies
// 2001), within the 2 % this mesh allows (the scene's mesh gives 0.2 %:
// tests/fluid/xfem/xfem_dfg_test.cpp).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <vector>

#include "support/RunApp.hpp"

namespace fs = std::filesystem;
using fsci::test::read_text;
using fsci::test::run_app;
using fsci::test::scratch_dir;
using testing::HasSubstr;

namespace {

const std::string kScene = std::string(FSCI_SOURCE_DIR) + "/configs/dfg-2d-1-xfem.yaml";
const std::string kCoarse =
    " --set 'fields.fluid.mesh.x=[[0.0, 0.03], [0.13, 0.01], [0.27, 0.01], [0.5, 0.03], [2.2, "
    "0.12]]' --set 'fields.fluid.mesh.y=[[0.0, 0.03], [0.13, 0.01], [0.27, 0.01], [0.41, "
    "0.03]]' --set fields.fluid.embedded.output.cut_cells=false";

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) out.push_back(cell);
  return out;
}

}  // namespace

TEST(XfemScene, EmbeddedFluidRunsFromTheConfig) {
  const fs::path dir = scratch_dir("xfem_scene");
  auto r = run_app("run '" + kScene + "' -o out" + kCoarse, dir);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  std::istringstream csv(read_text(dir / "out" / "monitor.csv"));
  std::string header, row;
  std::getline(csv, header);
  std::getline(csv, row);
  const auto names = split(header), values = split(row);
  double cd = 0;
  for (size_t i = 0; i < names.size() && i < values.size(); ++i)
    if (names[i] == "c_d") cd = std::stod(values[i]);
  EXPECT_NEAR(cd, 5.57953523384, 0.02 * 5.57953523384);
  EXPECT_THAT(header, HasSubstr("fluid_volume"));
  EXPECT_THAT(header, HasSubstr("active_nodes"));
}

TEST(XfemScene, EmbeddedInputErrorsNameTheLine) {
  const fs::path dir = scratch_dir("xfem_scene_errors");
  auto r = run_app("check '" + kScene + "' --set fields.fluid.embedded.method=penalty", dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.out + r.err, HasSubstr("fields.fluid.embedded.method"));
  EXPECT_THAT(r.out + r.err, HasSubstr("lagrange-multiplier"));
  r = run_app("check '" + kScene + "' --set 'fields.fluid.forces=[{boundary: ymin}]'", dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.out + r.err, HasSubstr("embedded.bodies[].force"));
}
