// The XFEM fluid in a coupled scene (configs/turek-hron-fsi1-xfem.yaml): the scene checks, and
// the combinations that have no meaning for it are input errors at the key, with the file's
// line and column, exit 1, before any field is built: a fluid `interface` face set,
// `mesh_motion: ale`, a mapping other than matching, the monolithic algorithm (whose XFEM blocks
// are not built), `embedded` with `discretization: body-fitted`, `embedded.coupled` in a scene
// without coupling, and a structure without `interface`.
#include <gtest/gtest.h>

#include <regex>

#include "support/RunApp.hpp"

namespace fs = std::filesystem;
using fsci::test::run_app;
using fsci::test::scratch_dir;

namespace {

const std::string kScene = std::string(FSCI_SOURCE_DIR) + "/configs/turek-hron-fsi1-xfem.yaml";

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

// Exit 1 with `what` in the message, located at scene.yaml:line:column.
void expect_error_at(const fs::path& dir, const std::vector<std::pair<std::string, std::string>>& e,
                     const std::string& what) {
  const auto r = run_app("check '" + edited_scene(dir, e).string() + "'", dir);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
  EXPECT_TRUE(std::regex_search(r.err, std::regex("scene\\.yaml:[0-9]+:[0-9]+: error"))) << r.err;
}

}  // namespace

TEST(XfemCouplingInput, SceneChecks) {
  const auto dir = scratch_dir("xfem_coupling_ok");
  const auto r = run_app("check '" + kScene + "'", dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST(XfemCouplingInput, KeysWithoutMeaningAreErrors) {
  const auto dir = scratch_dir("xfem_coupling_bad");
  expect_error_at(dir,
                  {{"    discretization: xfem", "    discretization: xfem\n    interface: flag"}},
                  "the XFEM fluid has no coupling face set");
  expect_error_at(dir,
                  {{"    discretization: xfem", "    discretization: xfem\n    mesh_motion: ale"}},
                  "mesh_motion: ale is for the body-fitted fluid");
  expect_error_at(dir, {{"  mapping: matching", "  mapping: nearest-projection"}},
                  "use mapping: matching");
  expect_error_at(dir, {{"  algorithm: dirichlet-neumann", "  algorithm: monolithic"}},
                  "needs the body-fitted ALE fluid, not the XFEM fluid");
  expect_error_at(dir, {{"    discretization: xfem", "    discretization: body-fitted"}},
                  "embedded bodies need the XFEM fluid (discretization: xfem)");
  expect_error_at(dir, {{"    interface: wet ", "    # interface: wet "}},
                  "fields.structure names no 'interface'");
}

TEST(XfemCouplingInput, CoupledSectionNeedsACoupling) {
  const auto dir = scratch_dir("xfem_coupling_alone");
  std::string text = fsci::test::read_text(kScene);
  // The fluid alone: drop the structure and the coupling.
  const auto s0 = text.find("  structure:\n"), s1 = text.find("  fluid:\n");
  text = text.substr(0, s0) + text.substr(s1);
  text = text.substr(0, text.find("coupling:\n")) + "solver:\n  linear: {type: umfpack}\n";
  const fs::path p = dir / "scene.yaml";
  fsci::test::write_text(p, text);
  const auto r = run_app("check '" + p.string() + "'", dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("the scene has no coupling section"), std::string::npos) << r.err;
  EXPECT_TRUE(std::regex_search(r.err, std::regex("scene\\.yaml:[0-9]+:[0-9]+: error"))) << r.err;
}
