// Checkpoint: bit-exact round trip of vectors, scalars and strings; the write is atomic (a stale
// or unwritable "<path>.tmp" never damages the good file); unreadable files give a clear error.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>

#include "core/io/Checkpoint.hpp"
#include "core/io/Hdf5File.hpp"

#include "support/TestFiles.hpp"

namespace fsci::core {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

std::string fresh_dir(const std::string& name) {
  return test::scratch_dir("io/" + name).string();
}

bool same_bits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() &&
         (a.size() == 0 ||
          std::memcmp(a.data(), b.data(), static_cast<size_t>(a.size()) * sizeof(double)) == 0);
}

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

Checkpoint sample() {
  Checkpoint c;
  c.step = 1234;
  c.time = 0.1 + 0.2;  // 0.30000000000000004
  c.dt = 1.0 / 3.0;
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1e3, 1e3);
  Eigen::VectorXd big(5000);
  for (auto& x : big) x = u(rng);
  c.vectors["structure/displacement"] = big;
  Eigen::VectorXd odd(6);
  odd << -0.0, std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::infinity(),
      -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN(),
      std::numeric_limits<double>::max();
  c.vectors["fluid/velocity"] = odd;
  c.vectors["empty"] = Eigen::VectorXd();
  c.scalars["aitken/omega"] = -0.123456789012345678;
  c.scalars["nan"] = std::numeric_limits<double>::quiet_NaN();
  c.strings["config"] = "scene: demo\n" + std::string(100000, '#') + "\n";  // > 64 KiB
  c.strings["empty"] = "";
  return c;
}

TEST(Checkpoint, RoundTripIsBitExact) {
  const std::string path = fresh_dir("ckpt_roundtrip") + "/checkpoint.h5";
  const Checkpoint a = sample();
  a.write(path);
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  const Checkpoint b = Checkpoint::read(path);
  EXPECT_EQ(b.step, a.step);
  EXPECT_TRUE(same_bits(b.time, a.time));
  EXPECT_TRUE(same_bits(b.dt, a.dt));
  ASSERT_EQ(b.vectors.size(), a.vectors.size());
  for (const auto& [name, v] : a.vectors) EXPECT_TRUE(same_bits(b.vector(name), v)) << name;
  ASSERT_EQ(b.scalars.size(), a.scalars.size());
  for (const auto& [name, v] : a.scalars) EXPECT_TRUE(same_bits(b.scalars.at(name), v)) << name;
  EXPECT_EQ(b.strings, a.strings);
  EXPECT_THROW(b.vector("structure/velocity"), std::out_of_range);
}

TEST(Checkpoint, EmptyCheckpointRoundTrips) {
  const std::string path = fresh_dir("ckpt_empty") + "/checkpoint.h5";
  Checkpoint().write(path);
  const Checkpoint b = Checkpoint::read(path);
  EXPECT_EQ(b.step, 0);
  EXPECT_EQ(b.time, 0.0);
  EXPECT_TRUE(b.vectors.empty() && b.scalars.empty() && b.strings.empty());
}

TEST(Checkpoint, StaleTemporaryDoesNotBreakReadingOrWriting) {
  const std::string path = fresh_dir("ckpt_stale_tmp") + "/checkpoint.h5";
  Checkpoint a = sample();
  a.write(path);
  // A run killed half-way through the next write leaves a partial temporary behind.
  const std::string good = test::read_text(path);
  std::ofstream(path + ".tmp", std::ios::binary) << good.substr(0, good.size() / 3);
  EXPECT_EQ(Checkpoint::read(path).step, 1234);
  // The next write goes through the stale temporary.
  a.step = 1300;
  a.write(path);
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  EXPECT_EQ(Checkpoint::read(path).step, 1300);
}

TEST(Checkpoint, FailedWriteLeavesThePreviousCheckpoint) {
  const std::string path = fresh_dir("ckpt_failed_write") + "/checkpoint.h5";
  Checkpoint a = sample();
  a.write(path);
  fs::create_directory(path + ".tmp");  // the temporary cannot be created
  a.step = 99;
  try {
    a.write(path);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("cannot write checkpoint"));
    EXPECT_THAT(e.what(), HasSubstr("checkpoint.h5"));
  }
  EXPECT_EQ(Checkpoint::read(path).step, 1234);
}

std::string read_error(const std::string& path) {
  try {
    Checkpoint::read(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no exception)";
}

TEST(Checkpoint, UnreadableFilesGiveAClearError) {
  const std::string dir = fresh_dir("ckpt_garbage");
  const std::string good = dir + "/good.h5";
  sample().write(good);
  const std::string bytes = test::read_text(good);

  std::ofstream(dir + "/truncated.h5", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  std::string garbage(4096, '\0');
  std::mt19937 rng(7);
  for (char& ch : garbage) ch = static_cast<char>(rng());
  std::ofstream(dir + "/garbage.h5", std::ios::binary) << garbage;
  std::ofstream(dir + "/empty.h5", std::ios::binary);
  {
    Hdf5File other(dir + "/other.h5", Hdf5File::Mode::write_truncate);
    other.write("/x", std::vector<double>{1.0});
  }

  for (const char* name : {"truncated.h5", "garbage.h5", "empty.h5", "missing.h5", "other.h5"}) {
    const std::string msg = read_error(dir + "/" + name);
    EXPECT_THAT(msg, HasSubstr(std::string("checkpoint '") + dir + "/" + name + "'")) << name;
    EXPECT_THAT(msg, HasSubstr("unreadable")) << name;
  }
  EXPECT_THAT(read_error(dir + "/other.h5"), HasSubstr("not an fsci checkpoint"));
  EXPECT_THAT(read_error(dir + "/garbage.h5"), HasSubstr("not an HDF5 file"));
}

}  // namespace
}  // namespace fsci::core
