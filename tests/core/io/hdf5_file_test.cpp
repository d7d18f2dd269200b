// Hdf5File: datasets and attributes read back bit for bit, shapes, overwrite, listing, removal,
// and errors that name the file and the HDF5 path without HDF5 printing its error stack.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>

#include "core/io/Hdf5File.hpp"

#include "support/TestFiles.hpp"

namespace fsci::core {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

std::string fresh_dir(const std::string& name) {
  return test::scratch_dir("io/" + name).string();
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no exception)";
}

TEST(Hdf5File, DatasetsRoundTripBitwiseWithShapes) {
  const std::string path = fresh_dir("h5_roundtrip") + "/a.h5";
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double> m = {
      0.1,           1.0 / 3.0, -0.0, 1e-310, inf, -inf, std::numeric_limits<double>::quiet_NaN(),
      6.02214076e23, -1.5,      2.0,  3.0,    4.0};
  const std::vector<double> v = {1.0, 2.5, -7.25};
  const std::vector<int> ints = {0, -1, 2147483647, -2147483647 - 1, 5, 6};
  {
    Hdf5File f(path, Hdf5File::Mode::write_truncate);
    f.write("/deep/nested/group/matrix", m.data(), 3, 4);
    f.write("/vec", v);
    f.write("/ints", ints.data(), 2, 3);
    f.write("/empty", static_cast<const double*>(nullptr), 0, 1);
  }
  Hdf5File f(path, Hdf5File::Mode::read);
  int64_t rows = -1, cols = -1;
  EXPECT_TRUE(same_bits(f.read_doubles("/deep/nested/group/matrix", &rows, &cols), m));
  EXPECT_EQ(rows, 3);
  EXPECT_EQ(cols, 4);
  EXPECT_TRUE(same_bits(f.read_doubles("/vec", &rows, &cols), v));
  EXPECT_EQ(rows, 3);
  EXPECT_EQ(cols, 1);
  EXPECT_EQ(f.read_ints("/ints", &rows, &cols), ints);
  EXPECT_EQ(rows, 2);
  EXPECT_EQ(cols, 3);
  EXPECT_TRUE(f.read_doubles("/empty", &rows, &cols).empty());
  EXPECT_EQ(rows, 0);
  // Integers read as doubles convert exactly.
  const std::vector<double> as_double = f.read_doubles("/ints");
  ASSERT_EQ(as_double.size(), ints.size());
  for (size_t i = 0; i < ints.size(); ++i) EXPECT_EQ(as_double[i], static_cast<double>(ints[i]));
}

TEST(Hdf5File, OverwriteWithSameAndDifferentShape) {
  const std::string path = fresh_dir("h5_overwrite") + "/a.h5";
  Hdf5File f(path, Hdf5File::Mode::write_truncate);
  f.write("/x", std::vector<double>{1, 2, 3});
  f.write("/x", std::vector<double>{4, 5, 6});  // same shape: in place
  EXPECT_EQ(f.read_doubles("/x"), (std::vector<double>{4, 5, 6}));
  const std::vector<double> m = {1, 2, 3, 4};
  f.write("/x", m.data(), 2, 2);  // new shape: replaced
  int64_t rows = 0, cols = 0;
  EXPECT_EQ(f.read_doubles("/x", &rows, &cols), m);
  EXPECT_EQ(rows, 2);
  EXPECT_EQ(cols, 2);
  const std::vector<int> i = {7, 8};
  f.write("/x", i.data(), 2);  // new type: replaced
  EXPECT_EQ(f.read_ints("/x"), i);
}

TEST(Hdf5File, AttributesOfEveryKind) {
  const std::string path = fresh_dir("h5_attributes") + "/a.h5";
  const std::string long_text(200000, 'x');  // beyond the 64 KiB limit of the original format
  const std::string utf8 = "Verschiebung \xc3\xbc \xe2\x88\x87u";
  {
    Hdf5File f(path, Hdf5File::Mode::write_truncate);
    f.write("/data", std::vector<double>{1, 2});
    f.write_attribute("/", "time", 0.1);
    f.write_attribute("/", "step", int64_t{-9007199254740993});  // not representable as double
    f.write_attribute("/data", "unit", std::string("m"));
    f.write_attribute("/data", "empty", std::string());
    f.write_attribute("/data", "utf8", utf8);
    f.write_attribute("/new/group", "text", long_text);  // creates the group
    f.write_attribute("/", "time", 0.25);                // replaces
  }
  Hdf5File f(path, Hdf5File::Mode::read);
  EXPECT_EQ(f.read_attribute_double("/", "time"), 0.25);
  EXPECT_EQ(f.read_attribute_int("/", "step"), int64_t{-9007199254740993});
  EXPECT_EQ(f.read_attribute_string("/data", "unit"), "m");
  EXPECT_EQ(f.read_attribute_string("/data", "empty"), "");
  EXPECT_EQ(f.read_attribute_string("/data", "utf8"), utf8);
  EXPECT_EQ(f.read_attribute_string("/new/group", "text"), long_text);
  EXPECT_THAT(error_of([&] { f.read_attribute_int("/data", "unit"); }),
              HasSubstr("'unit' of '/data' is not an integer"));
  EXPECT_THAT(error_of([&] { f.read_attribute_double("/data", "nope"); }),
              HasSubstr("no attribute 'nope' on '/data'"));
}

TEST(Hdf5File, ExistsListRemoveAndReadWriteMode) {
  const std::string path = fresh_dir("h5_list") + "/a.h5";
  {
    Hdf5File f(path, Hdf5File::Mode::write_truncate);
    f.write("/g/b", std::vector<double>{1});
    f.write("/g/a", std::vector<double>{2});
    f.write("/g/c/d", std::vector<double>{3});
    EXPECT_TRUE(f.exists("/"));
    EXPECT_TRUE(f.exists("/g/c/d"));
    EXPECT_FALSE(f.exists("/g/c/e"));
    EXPECT_FALSE(f.exists("/nothing/below/here"));
    EXPECT_EQ(f.list("/g"), (std::vector<std::string>{"a", "b", "c"}));
  }
  {
    Hdf5File f(path, Hdf5File::Mode::read_write);
    f.remove("/g/c");
    f.remove("/g/not_there");  // no-op
    f.write("/h", std::vector<double>{4});
    f.flush();
  }
  Hdf5File f(path, Hdf5File::Mode::read);
  EXPECT_EQ(f.list("/"), (std::vector<std::string>{"g", "h"}));
  EXPECT_EQ(f.list("/g"), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(f.read_doubles("/g/a"), std::vector<double>{2});
  EXPECT_EQ(f.read_doubles("/h"), std::vector<double>{4});
}

TEST(Hdf5File, ErrorsNameFileAndPathAndStaySilent) {
  const std::string dir = fresh_dir("h5_errors");
  const std::string path = dir + "/a.h5";
  {
    Hdf5File f(path, Hdf5File::Mode::write_truncate);
    f.write("/x", std::vector<double>{1.5});
  }
  std::ofstream(dir + "/garbage.h5") << "this is not HDF5 at all\n";

  testing::internal::CaptureStderr();
  const std::string missing_file =
      error_of([&] { Hdf5File f(dir + "/missing.h5", Hdf5File::Mode::read); });
  const std::string garbage =
      error_of([&] { Hdf5File f(dir + "/garbage.h5", Hdf5File::Mode::read); });
  Hdf5File f(path, Hdf5File::Mode::read);
  const std::string missing_ds = error_of([&] { f.read_doubles("/grp/y"); });
  const std::string wrong_type = error_of([&] { f.read_ints("/x"); });
  const std::string not_group = error_of([&] { f.list("/x"); });
  const std::string hdf5_noise = testing::internal::GetCapturedStderr();

  EXPECT_THAT(missing_file, HasSubstr("missing.h5"));
  EXPECT_THAT(garbage, HasSubstr("garbage.h5': not an HDF5 file"));
  EXPECT_THAT(missing_ds, HasSubstr("a.h5"));
  EXPECT_THAT(missing_ds, HasSubstr("no dataset '/grp/y'"));
  EXPECT_THAT(wrong_type, HasSubstr("dataset '/x' cannot be read as int"));
  EXPECT_THAT(not_group, HasSubstr("'/x' is not a group"));
  EXPECT_EQ(hdf5_noise, "") << "HDF5 printed its error stack";
}

}  // namespace
}  // namespace fsci::core
