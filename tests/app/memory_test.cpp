// Memory and size guards: a mesh or a scene that cannot fit in the available memory stops before
// anything large is allocated, with exit 1, the estimate and a remedy; `fsci check` prints the
// estimate. (Issue 12: Cook's membrane with cells: 30000 aborted with std::bad_alloc after 80 s;
// `fsci check` with cells: 100000 or a rectangle of 1e6 x 1e6 cells aborted too.)
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>

#include "support/RunApp.hpp"

namespace fs = std::filesystem;
using fsci::test::read_text;
using fsci::test::run_app;
using fsci::test::scratch_dir;
using ::testing::HasSubstr;

namespace {

const std::string kCook = std::string(FSCI_SOURCE_DIR) + "/configs/cooks-membrane.yaml";
const std::string kCantilever = std::string(FSCI_SOURCE_DIR) + "/configs/cantilever-dynamics.yaml";

// fsci under an address-space limit (ulimit -v, in kB): the available memory it sees; `env`:
// VAR=value words before the command.
fsci::test::AppResult run_limited(const std::string& args, const fs::path& dir, long kb,
                                  const std::string& env = "") {
  const std::string cmd = "cd '" + dir.string() + "' && ulimit -v " + std::to_string(kb) + " && " +
                          env + " '" + FSCI_APP + "' " + args + " > app.stdout 2> app.stderr";
  const int status = std::system(cmd.c_str());
  fsci::test::AppResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_text(dir / "app.stdout");
  r.err = read_text(dir / "app.stderr");
  return r;
}

}  // namespace

TEST(Memory, CheckRejectsAHugeMeshAtOnceWithTheEstimate) {
  const fs::path dir = scratch_dir("memory_huge");
  const auto t0 = std::chrono::steady_clock::now();
  auto r = run_app("check '" + kCook + "' --set fields.structure.bodies[0].mesh.cells=100000", dir);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("fields.structure.bodies[0].mesh.cells"));
  EXPECT_THAT(r.err, HasSubstr("about 1e+10 quad9 cells"));
  EXPECT_THAT(r.err, HasSubstr(" TB"));
  EXPECT_THAT(r.err, HasSubstr("give fewer cells"));
  EXPECT_LT(seconds, 10.0) << "the mesh was generated before it was rejected";

  // The same for the run (issue 12: cells 30000 aborted after 80 s).
  r = run_app("run '" + kCook + "' -o out --set fields.structure.bodies[0].mesh.cells=30000", dir);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("are available; give fewer cells"));
  EXPECT_FALSE(fs::exists(dir / "out")) << "nothing is written for bad input";

  r = run_app("check '" + kCantilever +
                  "' --set 'fields.structure.bodies[0].mesh.cells=[1000000, 1000000]'",
              dir);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("about 1e+12 quad9 cells"));
}

TEST(Memory, CheckPrintsTheEstimate) {
  const fs::path dir = scratch_dir("memory_check");
  auto r = run_app("check '" + kCook + "'", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("memory estimate "));
  EXPECT_THAT(r.out, HasSubstr(" available"));
  EXPECT_THAT(r.out, HasSubstr("nonzeros"));
}

TEST(Memory, RunOverTheAvailableMemoryStopsWithTheEstimateAndARemedy) {
  const fs::path dir = scratch_dir("memory_limit");
  // 300 x 300 quad9 cells: about 2 GB with a direct solver; allow 2 GB of address space.
  const std::string args =
      "run '" + kCook + "' -o out --set fields.structure.bodies[0].mesh.cells=300";
  auto r = run_limited(args, dir, 2000000);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("cooks-membrane.yaml:"));
  EXPECT_THAT(r.err, HasSubstr("this scene needs about 2.1 GB"));
  EXPECT_THAT(r.err, HasSubstr("factor"));
  EXPECT_THAT(r.err, HasSubstr("give a coarser mesh"));
  EXPECT_THAT(r.err, HasSubstr("type: cg"));
  EXPECT_FALSE(fs::exists(dir / "out"));
  // The remedy works: CG's incomplete Cholesky fits where the direct factor did not.
  r = run_limited("check '" + kCook +
                      "' --set fields.structure.bodies[0].mesh.cells=300 --set "
                      "solver.linear.type=cg",
                  dir, 2000000);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("memory estimate "));
}

// An allocation that fails although the estimate let the run start (here: the estimate is told
// there is a terabyte, FSCI_MEMORY_AVAILABLE, while ulimit -v allows 600 MB) is a real
// std::bad_alloc: exit 2 with a message that names the cause and the remedy, never an abort.
TEST(Memory, AnAllocationThatFailsAnywayExits2WithAMessage) {
  const fs::path dir = scratch_dir("memory_bad_alloc");
  // 2000 x 2000 quad9 cells: 16 million nodes, about 0.6 GB for the mesh alone.
  auto r =
      run_limited("run '" + kCook + "' -o out --set fields.structure.bodies[0].mesh.cells=2000",
                  dir, 600000, "FSCI_MEMORY_AVAILABLE=1T");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("out of memory while setting up the scene"));
  EXPECT_THAT(r.err, HasSubstr("give a coarser mesh"));
  // Without the override the guard stops it first, with exit 1.
  r = run_limited("run '" + kCook + "' -o out --set fields.structure.bodies[0].mesh.cells=2000",
                  dir, 600000);
  EXPECT_EQ(r.exit_code, 1) << r.err;
}
