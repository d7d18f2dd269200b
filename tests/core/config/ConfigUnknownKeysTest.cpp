// check_unknown_keys(): the first key in file order that nobody read or asked for, with a
// suggestion among the keys asked for in the same section; list elements tracked one by one.
#include <gtest/gtest.h>

#include "core/config/Config.hpp"

namespace fsci::core {
namespace {

template <class F>
std::string input_error(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "<no InputError>";
}

const char* const kScene =
    "# comment line\n"           // 1
    "scene: demo\n"              // 2
    "time:\n"                    // 3
    "  end: 5.0\n"               // 4
    "  dt: 0.01\n"               // 5
    "coupling:\n"                // 6
    "  algorithm: monolithic\n"  // 7
    "  tolerence: 1e-6\n"        // 8
    "  max_iterations: 20\n"     // 9
    "  relaxtion: 0.5\n";        // 10

void read_scene(const Config& c) {
  const ConfigNode r = c.root();
  r.get_string("scene");
  const ConfigNode t = r.child("time");
  t.get_number("end");
  t.get_number("dt");
  const ConfigNode k = r.child("coupling");
  k.get_word("algorithm", {"dirichlet-neumann", "monolithic"});
  k.get_number("tolerance", 1e-8);
  k.get_int("max_iterations", 50);
  k.get_number("relaxation", 1.0);
}

TEST(ConfigUnknownKeys, FirstUnknownKeyInFileOrderWithSuggestion) {
  const Config c = Config::from_string(kScene, "scene.yaml");
  read_scene(c);
  EXPECT_EQ(input_error([&] { c.check_unknown_keys(); }),
            "scene.yaml:8:3: error: unknown key 'tolerence' in section 'coupling'; did you mean "
            "'tolerance'?");
}

TEST(ConfigUnknownKeys, AllKeysReadPasses) {
  const Config c = Config::from_string("scene: demo\ntime: {end: 1, dt: 0.1}\n", "s.yaml");
  c.root().get_string("scene");
  c.root().child("time").get_number("end");
  c.root().child("time").get_number("dt");
  EXPECT_NO_THROW(c.check_unknown_keys());
}

TEST(ConfigUnknownKeys, AskingCountsAsKnowing) {
  const Config c = Config::from_string("a: 1\nb: {x: 1}\nc: [1]\nd: 2\ne: {y: 1}\n", "s.yaml");
  const ConfigNode r = c.root();
  EXPECT_TRUE(r.has("a"));
  r.child("b").has("x");
  r.sequence("c");
  r.get_number("d", 0.0);
  EXPECT_TRUE(r.optional_child("e").has_value());
  EXPECT_FALSE(r.optional_child("f").has_value());
  // 'e' was asked for but nothing inside it was.
  EXPECT_EQ(input_error([&] { c.check_unknown_keys(); }),
            "s.yaml:5:5: error: unknown key 'y' in section 'e'");
  r.child("e").get_number("y");
  EXPECT_NO_THROW(c.check_unknown_keys());
}

TEST(ConfigUnknownKeys, TopLevelAndNoSuggestion) {
  const Config c = Config::from_string("scene: demo\ntme: {end: 1}\n", "s.yaml");
  c.root().get_string("scene");
  c.root().optional_child("time");
  EXPECT_EQ(input_error([&] { c.check_unknown_keys(); }),
            "s.yaml:2:1: error: unknown key 'tme' at the top level; did you mean 'time'?");

  const Config d = Config::from_string("time:\n  end: 1\n  dt: 1\n  foo: 2\n", "s.yaml");
  d.root().child("time").get_number("end");
  d.root().child("time").get_number("dt");
  d.root().child("time").get_number("start", 0.0);
  EXPECT_EQ(input_error([&] { d.check_unknown_keys(); }),
            "s.yaml:4:3: error: unknown key 'foo' in section 'time'");
}

TEST(ConfigUnknownKeys, KeysAlreadyWrittenAreNotSuggested) {
  // Both spellings present: suggesting 'tolerance' for 'tolerence' would point at itself.
  const Config c = Config::from_string("k:\n  tolerance: 1\n  tolerence: 2\n", "s.yaml");
  c.root().child("k").get_number("tolerance");
  EXPECT_EQ(input_error([&] { c.check_unknown_keys(); }),
            "s.yaml:3:3: error: unknown key 'tolerence' in section 'k'");
}

TEST(ConfigUnknownKeys, SequenceOfMapsTrackedPerElement) {
  const Config c = Config::from_string(
      "bodies:\n"          // 1
      "  - name: left\n"   // 2
      "    E: 1.0\n"       // 3
      "    nu: 0.3\n"      // 4
      "  - name: right\n"  // 5
      "    E: 2.0\n"       // 6
      "    nuu: 0.25\n"    // 7
      "  - name: top\n"    // 8
      "    E: 3.0\n",      // 9
      "bodies.yaml");
  for (const ConfigNode& b : c.root().sequence("bodies")) {
    b.get_string("name");
    b.get_number("E", Range::positive());
    b.get_number("nu", 0.0, Range::closed(0, 0.5));
  }
  EXPECT_EQ(input_error([&] { c.check_unknown_keys(); }),
            "bodies.yaml:7:5: error: unknown key 'nuu' in section 'bodies[1]'; did you mean "
            "'nu'?");
}

TEST(ConfigUnknownKeys, UnreadElementIsUnknown) {
  const Config c =
      Config::from_string("bodies:\n  - {name: a, E: 1}\n  - {name: b, E: 2}\n", "bodies.yaml");
  const auto bodies = c.root().sequence("bodies");
  bodies[0].get_string("name");
  bodies[0].get_number("E");
  EXPECT_EQ(input_error([&] { c.check_unknown_keys(); }),
            "bodies.yaml:3:6: error: unknown key 'name' in section 'bodies[1]'");
}

TEST(ConfigUnknownKeys, KeyAddedByOverrideIsReportedAtTheOverride) {
  const Config c = Config::from_string(kScene, "scene.yaml",
                                       {"coupling.tolerence=1e-7", "coupling.relaxtion=0.4"});
  read_scene(c);
  // The override replaced the file's value, so the key is reported where it was last written.
  EXPECT_EQ(input_error([&] { c.check_unknown_keys(); }),
            "--set coupling.tolerence=1e-7: error: unknown key 'tolerence' in section 'coupling'; "
            "did you mean 'tolerance'?");
}

}  // namespace
}  // namespace fsci::core
