// Bad input of a coupled scene is reported before any field is built, with the location in the
// config, and exit code 1: an unknown algorithm or acceleration word, an interface named on one
// side only, an interface tag the mesh does not have, meshes whose interface nodes do not match
// when the mapping says they do, and a scene with two fields but no coupling section.
#include <gtest/gtest.h>

#include <regex>

#include "support/RunApp.hpp"

namespace fs = std::filesystem;
using fsci::test::run_app;
using fsci::test::scratch_dir;

namespace {

const std::string kScene = std::string(FSCI_SOURCE_DIR) + "/configs/turek-hron-fsi1.yaml";

// The scene with some text replaced, written to the scratch folder.
fs::path edited_scene(const fs::path& dir,
                      const std::vector<std::pair<std::string, std::string>>& edits) {
  std::string text = fsci::test::read_text(kScene);
  for (const auto& [find, replace] : edits) {
    const auto pos = text.find(find);
    EXPECT_NE(pos, std::string::npos) << find;
    if (pos != std::string::npos) text.replace(pos, find.size(), replace);
  }
  const fs::path p = dir / "scene.yaml";
  fsci::test::write_text(p, text);
  return p;
}

void expect_bad_input(const fsci::test::AppResult& r, const std::string& what) {
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
  // file:line:column, or the override that is wrong
  EXPECT_TRUE(std::regex_search(r.err, std::regex("(\\.yaml:[0-9]+:[0-9]+|--set [^:]+): error")))
      << r.err;
}

}  // namespace

TEST(CouplingInput, UnknownWords) {
  const auto dir = scratch_dir("coupling_words");
  expect_bad_input(run_app("check '" + kScene + "' --set coupling.algorithm=staggered", dir),
                   "must be one of: dirichlet-neumann, monolithic");
  expect_bad_input(run_app("check '" + kScene + "' --set coupling.acceleration=anderson", dir),
                   "must be one of: none, constant, aitken, iqn-ils, iqn-imvj");
  expect_bad_input(run_app("check '" + kScene + "' --set coupling.scheme=jacobi", dir),
                   "must be one of: serial, parallel");
  expect_bad_input(run_app("check '" + kScene + "' --set coupling.mapping=nearest", dir),
                   "must be one of: matching, nearest-projection, rbf");
  expect_bad_input(run_app("check '" + kScene + "' --set coupling.tolerance=-1", dir), "> 0");
  expect_bad_input(
      run_app("check '" + kScene + "' --set coupling.monolithic.linear_solver=gmres", dir),
      "must be one of: direct, block-gauss-seidel, block-jacobi");
  expect_bad_input(
      run_app("check '" + kScene + "' --set coupling.monolithic.linear_tolerance=1", dir),
      "in (0, 1)");
}

TEST(CouplingInput, InterfaceMissingOnOneSide) {
  const auto dir = scratch_dir("coupling_one_side");
  // Without the fluid's interface the flag's nodes carry no velocity: measure the cylinder.
  const fs::path s = edited_scene(dir, {{"    interface: flag ", "    # no interface "},
                                        {"{boundary: obstacle,", "{boundary: cylinder,"}});
  const auto r = run_app("check '" + s.string() + "'", dir);
  expect_bad_input(r, "fields.fluid names no 'interface'");
  // The run stops before it builds anything: no output folder.
  const auto run = run_app("run '" + s.string() + "' -o out", dir);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_FALSE(fs::exists(dir / "out"));
  const fs::path t = edited_scene(dir, {{"    interface: wet ", "    # none "}});
  expect_bad_input(run_app("check '" + t.string() + "'", dir),
                   "fields.structure names no 'interface'");
}

TEST(CouplingInput, InterfaceTagNotInTheMesh) {
  const auto dir = scratch_dir("coupling_tag");
  expect_bad_input(run_app("check '" + kScene + "' --set fields.fluid.interface=flagg", dir),
                   "did you mean 'flag'");
  expect_bad_input(run_app("check '" + kScene + "' --set fields.structure.interface=web", dir),
                   "no face set named 'web'");
}

TEST(CouplingInput, MappingWithoutPartner) {
  const auto dir = scratch_dir("coupling_partner");
  // A finer flag than channel: the interface nodes no longer match.
  const auto r =
      run_app("check '" + kScene + "' --set fields.structure.bodies[0].mesh.level=1", dir);
  expect_bad_input(r, "no partner node");
  EXPECT_NE(r.err.find("coupling.mapping"), std::string::npos) << r.err;
  // The projection maps between them.
  const auto ok = run_app("check '" + kScene +
                              "' --set fields.structure.bodies[0].mesh.level=1"
                              " --set coupling.mapping=nearest-projection",
                          dir);
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
}

TEST(CouplingInput, MonolithicNeedsTheAleFluid) {
  const auto dir = scratch_dir("coupling_monolithic_fixed");
  expect_bad_input(run_app("check '" + kScene +
                               "' --set coupling.algorithm=monolithic"
                               " --set fields.fluid.mesh_motion=fixed",
                           dir),
                   "needs the ALE fluid (fields.fluid.mesh_motion: ale)");
}

TEST(CouplingInput, TwoFieldsNeedACouplingSection) {
  const auto dir = scratch_dir("coupling_none");
  std::string text = fsci::test::read_text(kScene);
  text = text.substr(0, text.find("coupling:\n")) + "solver:\n  linear: {type: umfpack}\n";
  const fs::path p = dir / "scene.yaml";
  fsci::test::write_text(p, text);
  const auto r = run_app("check '" + p.string() + "'", dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no 'coupling' section"), std::string::npos) << r.err;
}
