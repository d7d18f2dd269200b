// `fsci bench accuracy`: a convergence study on a manufactured solution recovers the elements'
// orders and the expected Pareto points; a run that fails (a load step too large for the
// Newton budget) is a row with its reason while the others complete; bad input (an unknown
// key, a value of the wrong type, a reference column the scene does not monitor) exits 1
// before anything runs.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "support/RunApp.hpp"

namespace fs = std::filesystem;
using fsci::test::run_app;
using fsci::test::scratch_dir;

namespace {

// The study's CSV as rows of named cells (quoted cells may hold commas).
std::vector<std::map<std::string, std::string>> read_table(const fs::path& p) {
  std::vector<std::vector<std::string>> lines;
  std::vector<std::string> cur;
  std::string cell;
  bool quoted = false;
  const std::string text = fsci::test::read_text(p);
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cell += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      cur.push_back(cell);
      cell.clear();
    } else if (c == '\n') {
      cur.push_back(cell);
      cell.clear();
      lines.push_back(cur);
      cur.clear();
    } else {
      cell += c;
    }
  }
  std::vector<std::map<std::string, std::string>> rows;
  for (size_t r = 1; r < lines.size(); ++r) {
    std::map<std::string, std::string> row;
    for (size_t c = 0; c < lines[0].size() && c < lines[r].size(); ++c)
      row[lines[0][c]] = lines[r][c];
    rows.push_back(row);
  }
  return rows;
}

const std::string kMms = std::string(FSCI_SOURCE_DIR) + "/configs/manufactured-elasticity.yaml";
const std::string kCooks = std::string(FSCI_SOURCE_DIR) + "/configs/cooks-membrane.yaml";
const std::string kElement = "fields.structure.bodies[0].mesh.element";
const std::string kRefine = "fields.structure.bodies[0].mesh.refine";

}  // namespace

// Strain energy of the manufactured solution (exact value in the config's reference: block,
// W = mu (e^2 - 1)): its error falls as h^(2p), order 2 for quad4 and 4 for quad9. With cost =
// DOFs the Pareto front is the cheapest run (quad4 2 x 2) and every quad9 run: quad9 on a mesh
// matches the DOFs of quad4 on the mesh twice as fine and is far more accurate.
TEST(BenchAccuracy, ManufacturedOrdersParetoAndTarget) {
  const auto dir = scratch_dir("bench_accuracy_mms");
  const auto r = run_app("bench accuracy '" + kMms + "' --vary " + kElement +
                             "=quad4,quad9 --vary " + kRefine +
                             "=1,2,4 --cost dofs --target energy=1e-4 --target energy=1e-12"
                             " --output results --runs runs",
                         dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = read_table(dir / "results" / "accuracy-manufactured-elasticity.csv");
  ASSERT_EQ(rows.size(), 6u);
  for (const auto& row : rows) EXPECT_EQ(row.at("status"), "ok") << row.at("reason");
  // Rows in product order: quad4 refine 1, 2, 4, then quad9.
  EXPECT_EQ(rows[0].at("element"), "quad4");
  EXPECT_EQ(rows[5].at("refine"), "4");
  EXPECT_EQ(rows[0].at("dofs"), "18");          // 3 x 3 nodes x 2
  EXPECT_EQ(rows[3].at("dofs"), "50");          // 5 x 5 nodes x 2
  EXPECT_EQ(rows[0].at("order(energy)"), "-");  // the coarsest has no predecessor
  const double p1 = std::stod(rows[2].at("order(energy)"));
  const double p2 = std::stod(rows[5].at("order(energy)"));
  EXPECT_NEAR(p1, 2.0, 0.2);
  EXPECT_NEAR(p2, 4.0, 0.2);
  // Richardson from quad9 at 4 x 4 and 8 x 8 cells lands closer to W than the finer run.
  const double w = 2.4573292688194805;  // mu (e^2 - 1), mu = 1/2.6
  EXPECT_LT(std::abs(std::stod(rows[5].at("richardson(energy)")) - w),
            std::abs(std::stod(rows[5].at("energy")) - w));
  const std::vector<bool> front = {true, false, false, true, true, true};
  for (size_t i = 0; i < rows.size(); ++i)
    EXPECT_EQ(rows[i].at("pareto").find("energy") != std::string::npos, front[i])
        << "run " << i + 1 << ": " << rows[i].at("pareto");
  // The reference was the config's block, and it is said.
  const std::string md =
      fsci::test::read_text(dir / "results" / "accuracy-manufactured-elasticity.md");
  EXPECT_NE(md.find("reference for energy: 2.45732926882 (the scene's reference: block"),
            std::string::npos)
      << md;
  // Targets: the cheapest run within 1e-4 is quad9 on 2 x 2 cells (error -8.7e-6); none is
  // within 1e-12.
  EXPECT_NE(r.out.find("target |err(energy)| <= 0.0001: run #4 (element=quad9,refine=1)"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("target |err(energy)| <= 1e-12: no run meets it"), std::string::npos)
      << r.out;
  if (r.out.find("plot:") != std::string::npos) {
    EXPECT_TRUE(fs::exists(dir / "results" / "accuracy-manufactured-elasticity.png"));
  }
}

// Cook's membrane (4 x 4 cells) in 4 or 10 load steps converges within a budget of 5 Newton
// iterations per step; all of the load in one step needs 7 (measured), so that run fails: a
// row with its reason, the others complete. Without a reference the finest run (most DOFs,
// then most steps) is the reference.
TEST(BenchAccuracy, FailingRunIsARow) {
  const auto dir = scratch_dir("bench_accuracy_fail");
  const auto r =
      run_app("bench accuracy '" + kCooks +
                  "' --vary time.dt=1,0.25,0.1 --set fields.structure.bodies[0].mesh.cells=4"
                  " --set solver.structure.newton.max_iterations=5 --columns ux_tip"
                  " --output results --runs runs",
              dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = read_table(dir / "results" / "accuracy-cooks-membrane.csv");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].at("status"), "failed (2)");
  EXPECT_NE(rows[0].at("reason").find("with dt = 1 failed: structure: no convergence in 5 iter"),
            std::string::npos)
      << rows[0].at("reason");
  EXPECT_EQ(rows[1].at("status"), "ok");
  EXPECT_EQ(rows[2].at("status"), "ok");
  EXPECT_EQ(rows[1].at("reason"), "");
  EXPECT_EQ(rows[2].at("err(ux_tip)"), "reference");
  EXPECT_EQ(rows[0].at("err(ux_tip)"), "-");
  EXPECT_NE(rows[2].at("memory [MB]"), "-");
}

TEST(BenchAccuracy, BadInputBeforeAnythingRuns) {
  const auto dir = scratch_dir("bench_accuracy_bad");
  auto bad = [&](const std::string& args, const std::string& expect) {
    const auto r = run_app("bench accuracy '" + kMms + "' " + args + " --runs runs", dir);
    EXPECT_EQ(r.exit_code, 1) << args;
    EXPECT_NE(r.err.find(expect), std::string::npos) << args << "\n" << r.err;
    EXPECT_FALSE(fs::exists(dir / "runs")) << args;
  };
  // An unknown key, a value of the wrong type, a word that is not allowed.
  bad("--vary fields.structure.bodies[0].mesh.refin=1,2", "unknown key 'refin'");
  bad("--vary " + kRefine + "=1,two", "run refine=two is not valid");
  bad("--vary " + kElement + "=quad4,quad99", "quad99");
  // A reference or target column the scene does not monitor.
  bad("--vary " + kRefine + "=1,2 --reference c_d=5.58", "monitors no quantity 'c_d'");
  bad("--vary " + kRefine + "=1,2 --target uy_tip=1e-3", "monitors no quantity 'uy_tip'");
  bad("--vary " + kRefine + "=1,2 --reference energy=abc", "--reference needs COLUMN=NUMBER");
  // Options: nothing varied, zipped lists of different lengths, a key twice, bad numbers.
  bad("", "nothing to vary");
  bad("--vary " + kRefine + "=1,2 --vary " + kElement + "=quad4 --zip", "--zip pairs");
  bad("--vary " + kRefine + "=1,2 --vary " + kRefine + "=4", "varied twice");
  bad("--vary " + kRefine + "=1,2 --repeat 0", "--repeat needs a positive whole number");
  bad("--vary " + kRefine + "=1,1", "listed twice");
  bad("--vary 'a+b=1,2'", "has 1 parts");
}

// The config's reference: block: `fsci run` prints the error against it; a column the scene
// does not monitor is bad input for the run and for a study, before any step.
TEST(BenchAccuracy, ConfigReferenceBlock) {
  const auto dir = scratch_dir("bench_accuracy_ref");
  const auto ok = run_app("run '" + kMms + "' -q -o run", dir);
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_NE(ok.out.find("error against the reference (exact: the manufactured solution"),
            std::string::npos)
      << ok.out;
  EXPECT_NE(ok.out.find("energy -1.14e-03 (of 2.45732926882)"), std::string::npos) << ok.out;
  const std::string typo = " --set reference.values.energie=2.4";
  const auto r = run_app("run '" + kMms + "' -q -o run2" + typo, dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("the scene monitors no column 'energie'; its columns: iterations, energy"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir / "run2" / "monitor.csv"));
  const auto b =
      run_app("bench accuracy '" + kMms + "' --vary " + kRefine + "=1,2 --runs runs" + typo, dir);
  EXPECT_EQ(b.exit_code, 1);
  EXPECT_NE(b.err.find("monitors no column 'energie'"), std::string::npos) << b.err;
  EXPECT_FALSE(fs::exists(dir / "runs"));
  const auto s = run_app("run '" + kMms + "' -q -o run3 --set reference.source=''", dir);
  EXPECT_EQ(s.exit_code, 1);
  EXPECT_NE(s.err.find("reference.source"), std::string::npos) << s.err;
}
