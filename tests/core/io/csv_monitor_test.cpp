// CsvMonitor: header and 17-digit rows that read back exactly, empty cells for missing values,
// rows flushed as written, and resume: later rows dropped, a torn last row dropped, a changed
// column list refused.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/config/InputError.hpp"
#include "core/io/CsvMonitor.hpp"

#include "support/TestFiles.hpp"

namespace fsci::core {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

std::string fresh_dir(const std::string& name) {
  return test::scratch_dir("io/" + name).string();
}

TEST(CsvMonitor, HeaderRowsAndExactValues) {
  const std::string path = fresh_dir("csv_rows") + "/monitor.csv";
  const double third = 1.0 / 3.0, tiny = 4.9406564584124654e-324, big = -2.5e300;
  {
    CsvMonitor m(path, {"c_d", "c_l", "iterations"});
    EXPECT_EQ(m.columns(), (std::vector<std::string>{"c_d", "c_l", "iterations"}));
    m.write_row(0, 0.0, {{"c_d", third}, {"c_l", tiny}, {"iterations", 3}});
    m.write_row(1, 0.1, {{"c_l", big}});  // c_d and iterations left empty
    // Flushed per row: the file is complete while the monitor is still open.
    EXPECT_EQ(test::read_text(path),
              "step,time,c_d,c_l,iterations\n"
              "0,0,0.33333333333333331,4.9406564584124654e-324,3\n"
              "1,0.10000000000000001,,-2.5000000000000001e+300,\n");
    EXPECT_THROW(m.write_row(2, 0.2, {{"c_x", 1.0}}), std::invalid_argument);
  }
  const CsvTable t = read_csv(path);
  EXPECT_EQ(t.header, (std::vector<std::string>{"step", "time", "c_d", "c_l", "iterations"}));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.column("c_l"), 3);
  EXPECT_EQ(t.column("missing"), -1);
  EXPECT_EQ(t.rows[0][2], third);  // bitwise round trip through %.17g
  EXPECT_EQ(t.rows[0][3], tiny);
  EXPECT_EQ(t.rows[1][3], big);
  EXPECT_EQ(t.rows[1][1], 0.1);
  EXPECT_TRUE(std::isnan(t.rows[1][2]));
  EXPECT_TRUE(std::isnan(t.rows[1][4]));
  EXPECT_EQ(t.values("step"), (std::vector<double>{0, 1}));
  EXPECT_THROW(t.values("missing"), std::out_of_range);
}

TEST(CsvMonitor, InvalidColumnNamesAreRejected) {
  const std::string dir = fresh_dir("csv_columns");
  EXPECT_THROW(CsvMonitor(dir + "/a.csv", {"a,b"}), std::invalid_argument);
  EXPECT_THROW(CsvMonitor(dir + "/b.csv", {"time"}), std::invalid_argument);
  EXPECT_THROW(CsvMonitor(dir + "/c.csv", {"x", "x"}), std::invalid_argument);
  EXPECT_THROW(CsvMonitor(dir + "/d.csv", {""}), std::invalid_argument);
}

TEST(CsvMonitor, ResumeDropsLaterRowsAndAppends) {
  const std::string path = fresh_dir("csv_resume") + "/monitor.csv";
  {
    CsvMonitor m(path, {"u"});
    for (int s = 0; s <= 5; ++s) m.write_row(s, 0.1 * s, {{"u", 10.0 * s}});
  }
  {
    // A run killed while writing leaves a torn row without its newline.
    std::ofstream(path, std::ios::app) << "6,0.6000000";
  }
  {
    CsvMonitor m(path, {"u"}, /*resume_after_step=*/3);
    EXPECT_EQ(read_csv(path).rows.size(), 4u);  // steps 0..3 kept, already on disk
    m.write_row(4, 0.4, {{"u", -4.0}});
    m.write_row(5, 0.5, {{"u", -5.0}});
  }
  const CsvTable t = read_csv(path);
  EXPECT_EQ(t.values("step"), (std::vector<double>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(t.values("u"), (std::vector<double>{0, 10, 20, 30, -4, -5}));
  EXPECT_EQ(test::read_text(path).rfind("step,time,u\n", 0), 0u);
  EXPECT_FALSE(fs::exists(path + ".tmp"));
}

TEST(CsvMonitor, ResumeAfterTheLastRowKeepsEverything) {
  const std::string path = fresh_dir("csv_resume_all") + "/monitor.csv";
  {
    CsvMonitor m(path, {"u"});
    m.write_row(0, 0.0, {{"u", 1.0}});
    m.write_row(1, 0.5, {{"u", 2.0}});
  }
  {
    CsvMonitor m(path, {"u"}, 7);
    m.write_row(8, 0.9, {{"u", 3.0}});
  }
  EXPECT_EQ(read_csv(path).values("u"), (std::vector<double>{1, 2, 3}));
}

TEST(CsvMonitor, ResumeWithoutFileStartsFresh) {
  const std::string path = fresh_dir("csv_resume_fresh") + "/monitor.csv";
  {
    CsvMonitor m(path, {"u"}, 10);
    m.write_row(11, 1.1, {{"u", 1.0}});
  }
  EXPECT_EQ(test::read_text(path), "step,time,u\n11,1.1000000000000001,1\n");
}

TEST(CsvMonitor, ResumeWithChangedColumnsIsRefused) {
  const std::string path = fresh_dir("csv_resume_columns") + "/monitor.csv";
  {
    CsvMonitor m(path, {"c_d", "c_l"});
    m.write_row(0, 0.0, {{"c_d", 1.0}});
  }
  try {
    CsvMonitor m(path, {"c_d", "uy_tip"}, 0);
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("monitor.csv:1"));
    EXPECT_THAT(e.what(), HasSubstr("columns changed"));
    EXPECT_THAT(e.what(), HasSubstr("step,time,c_d,c_l"));
  }
  // The old file is untouched.
  EXPECT_EQ(read_csv(path).header, (std::vector<std::string>{"step", "time", "c_d", "c_l"}));
}

TEST(CsvMonitor, MoveKeepsTheFile) {
  const std::string path = fresh_dir("csv_move") + "/monitor.csv";
  {
    CsvMonitor a(path, {"u"});
    CsvMonitor b(std::move(a));
    CsvMonitor c;
    c = std::move(b);
    c.write_row(0, 0.0, {{"u", 2.0}});
    EXPECT_THROW(a.write_row(1, 0.1, {}), std::logic_error);  // NOLINT(bugprone-use-after-move)
  }
  EXPECT_EQ(read_csv(path).values("u"), std::vector<double>{2.0});
}

TEST(CsvMonitor, ReadCsvReportsBadCells) {
  const std::string path = fresh_dir("csv_bad") + "/bad.csv";
  std::ofstream(path) << "step,time,u\n0,0,1\n1,0.5,abc\n";
  try {
    read_csv(path);
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 3);
    EXPECT_EQ(e.where().column, 7);
    EXPECT_THAT(e.what(), HasSubstr("expected a number, got 'abc'"));
  }
}

}  // namespace
}  // namespace fsci::core
