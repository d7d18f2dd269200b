// `fsci bench coupling`: every variant runs as a child process, a failing run becomes a row
// with its reason, the table goes to CSV and Markdown, the plots are drawn when matplotlib is
// there; bad options are bad input.
#include <gtest/gtest.h>

#include "core/io/CsvMonitor.hpp"
#include "support/RunApp.hpp"

namespace fs = std::filesystem;
using fsci::test::run_app;
using fsci::test::scratch_dir;

TEST(BenchCoupling, SweepTableWithAFailedRun) {
  const auto dir = scratch_dir("bench_coupling");
  const std::string scene = std::string(FSCI_SOURCE_DIR) + "/configs/added-mass.yaml";
  const auto r = run_app("bench coupling '" + scene +
                             "' --steps 1 --only dn-none,dn-iqn-ils --out results --runs runs"
                             " --sweep 'fields.structure.bodies[0].material.density=1000,1'",
                         dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string csv = fsci::test::read_text(dir / "results" / "coupling-added-mass.csv");
  const std::string md = fsci::test::read_text(dir / "results" / "coupling-added-mass.md");
  // Header + 2 variants x 2 densities.
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5) << csv;
  EXPECT_NE(csv.find("1000,dn-none,ok"), std::string::npos) << csv;
  EXPECT_NE(csv.find("1,dn-none,failed (2)"), std::string::npos) << csv;
  EXPECT_NE(csv.find("coupling diverged"), std::string::npos) << csv;
  EXPECT_NE(csv.find("1,dn-iqn-ils,ok"), std::string::npos) << csv;
  EXPECT_NE(md.find("| dn-iqn-ils |"), std::string::npos) << md;
  EXPECT_NE(r.out.find("iterations/step"), std::string::npos) << r.out;
  if (r.out.find("plots:") != std::string::npos) {
    EXPECT_TRUE(fs::exists(dir / "results" / "coupling-added-mass-residuals.png"));
    EXPECT_TRUE(fs::exists(dir / "results" / "coupling-added-mass-sweep.png"));
  }
}

TEST(BenchCoupling, BadOptions) {
  const auto dir = scratch_dir("bench_coupling_bad");
  const std::string scene = std::string(FSCI_SOURCE_DIR) + "/configs/added-mass.yaml";
  EXPECT_EQ(run_app("bench coupling '" + scene + "' --steps zero", dir).exit_code, 1);
  EXPECT_EQ(run_app("bench coupling '" + scene + "' --sweep novalue", dir).exit_code, 1);
  EXPECT_EQ(run_app("bench coupling '" + scene + "' --only nothing", dir).exit_code, 1);
  const std::string uncoupled = std::string(FSCI_SOURCE_DIR) + "/configs/cooks-membrane.yaml";
  const auto u = run_app("bench coupling '" + uncoupled + "'", dir);
  EXPECT_EQ(u.exit_code, 1);
  EXPECT_NE(u.err.find("no 'coupling' section"), std::string::npos) << u.err;
  EXPECT_EQ(run_app("bench nosuchstudy '" + scene + "'", dir).exit_code, 1);
}
