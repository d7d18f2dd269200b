// Typed reads through ConfigNode: values, defaults, and the exact error text (file:line:column,
// dotted path, what was expected) for every kind of bad value.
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

Config scene(const std::string& text) {
  return Config::from_string(text, "scene.yaml");
}

TEST(ConfigSchema, ReadsTypedValues) {
  const Config c = scene(
      "scene: demo\n"
      "dimension: 2\n"
      "time: {end: 5.0, dt: 1e-2}\n"
      "flags: {a: true, b: false, c: True}\n"
      "gravity: [0, -9.81]\n"
      "names: [inlet, 'wall']\n");
  const ConfigNode r = c.root();
  EXPECT_EQ(r.get_string("scene"), "demo");
  EXPECT_EQ(r.get_int("dimension", Range::closed(2, 3)), 2);
  EXPECT_EQ(r.child("time").get_number("end"), 5.0);
  EXPECT_EQ(r.child("time").get_number("dt", Range::positive()), 0.01);
  EXPECT_TRUE(r.child("flags").get_bool("a"));
  EXPECT_FALSE(r.child("flags").get_bool("b"));
  EXPECT_TRUE(r.child("flags").get_bool("c"));
  EXPECT_EQ(r.get_numbers("gravity", 2), (std::vector<double>{0.0, -9.81}));
  EXPECT_EQ(r.get_strings("names"), (std::vector<std::string>{"inlet", "wall"}));
  EXPECT_EQ(r.child("time").path(), "time");
  EXPECT_TRUE(r.child("time").is_map());
  EXPECT_EQ(r.keys(),
            (std::vector<std::string>{"scene", "dimension", "time", "flags", "gravity", "names"}));
}

TEST(ConfigSchema, MissingRequiredKeyNamesTheSection) {
  const Config c = scene("scene: demo\ntime:\n  end: 5.0\n");
  EXPECT_EQ(input_error([&] { c.root().child("time").get_number("dt"); }),
            "scene.yaml:2:1: error: missing required key 'dt' in section 'time'");
  EXPECT_EQ(input_error([&] { c.root().child("fields"); }),
            "scene.yaml:1:1: error: missing required key 'fields' at the top level");
}

TEST(ConfigSchema, WrongTypeShowsTheValue) {
  const Config c = scene(
      "fields:\n"
      "  structure:\n"
      "    material:\n"
      "      E: abc\n"
      "      nu: \"0.3\"\n"
      "      steps: 2.5\n"
      "      big: 1e3\n"
      "      huge: 99999999999\n"
      "      list: [1, 2]\n"
      "      empty:\n");
  const ConfigNode m = c.root().child("fields").child("structure").child("material");
  EXPECT_EQ(input_error([&] { m.get_number("E"); }),
            "scene.yaml:4:10: error: fields.structure.material.E: expected a number, got 'abc'");
  EXPECT_EQ(input_error([&] { m.get_number("nu"); }),
            "scene.yaml:5:11: error: fields.structure.material.nu: expected a number, got the "
            "quoted string '0.3' (remove the quotes)");
  EXPECT_EQ(input_error([&] { m.get_int("steps"); }),
            "scene.yaml:6:14: error: fields.structure.material.steps: expected an integer, got "
            "'2.5'");
  EXPECT_EQ(input_error([&] { m.get_int("big"); }),
            "scene.yaml:7:12: error: fields.structure.material.big: expected an integer, got "
            "'1e3'");
  EXPECT_EQ(input_error([&] { m.get_int("huge"); }),
            "scene.yaml:8:13: error: fields.structure.material.huge: expected an integer, got "
            "'99999999999' (too large for an int)");
  EXPECT_EQ(input_error([&] { m.get_number("list"); }),
            "scene.yaml:9:13: error: fields.structure.material.list: expected a number, got a "
            "list");
  // An empty value points at its key: the parser's mark for it is on the next line.
  EXPECT_EQ(input_error([&] { m.get_number("empty"); }),
            "scene.yaml:10:7: error: fields.structure.material.empty: expected a number, got an "
            "empty value");
  EXPECT_EQ(input_error([&] { m.get_string("empty"); }),
            "scene.yaml:10:7: error: fields.structure.material.empty: expected a string, got an "
            "empty value (write '' for an empty one)");
  EXPECT_EQ(input_error([&] { m.child("E"); }),
            "scene.yaml:4:10: error: fields.structure.material.E: expected a section (key: value "
            "lines), got 'abc'");
  EXPECT_EQ(input_error([&] { m.sequence("E"); }),
            "scene.yaml:4:10: error: fields.structure.material.E: expected a list ('- item' lines "
            "or [a, b]), got 'abc'");
}

TEST(ConfigSchema, BooleansAreTrueOrFalseOnly) {
  const Config c = scene("a: yes\nb: off\nc: 1\nd: 'true'\n");
  const ConfigNode r = c.root();
  EXPECT_EQ(input_error([&] { r.get_bool("a"); }),
            "scene.yaml:1:4: error: a: expected true or false, got 'yes' (write true)");
  EXPECT_EQ(input_error([&] { r.get_bool("b"); }),
            "scene.yaml:2:4: error: b: expected true or false, got 'off' (write false)");
  EXPECT_EQ(input_error([&] { r.get_bool("c"); }),
            "scene.yaml:3:4: error: c: expected true or false, got '1'");
  EXPECT_EQ(input_error([&] { r.get_bool("d"); }),
            "scene.yaml:4:4: error: d: expected true or false, got 'true'");
}

TEST(ConfigSchema, OutOfRangeStatesTheRange) {
  const Config c = scene("time:\n  dt: -1\n  theta: 1.5\n  n: 0\n  nan: .nan\n");
  const ConfigNode t = c.root().child("time");
  EXPECT_EQ(input_error([&] { t.get_number("dt", Range::positive()); }),
            "scene.yaml:2:7: error: time.dt: must be > 0, got -1");
  EXPECT_EQ(input_error([&] { t.get_number("theta", Range::closed(0, 1)); }),
            "scene.yaml:3:10: error: time.theta: must be in [0, 1], got 1.5");
  EXPECT_EQ(input_error([&] { t.get_int("n", 7, Range::closed(1, 1e9)); }),
            "scene.yaml:4:6: error: time.n: must be in [1, 1e+09], got 0");
  EXPECT_EQ(input_error([&] { t.get_number("nan"); }),
            "scene.yaml:5:8: error: time.nan: expected a number, got '.nan'");
}

TEST(ConfigSchema, RangeDescribesAndContains) {
  EXPECT_EQ(Range::positive().describe(), "> 0");
  EXPECT_EQ(Range::non_negative().describe(), ">= 0");
  EXPECT_EQ(Range::closed(0, 1).describe(), "in [0, 1]");
  EXPECT_EQ(Range::open_closed(0, 0.5).describe(), "in (0, 0.5]");
  EXPECT_EQ((Range{std::nullopt, 5.0, false, true}).describe(), "< 5");
  EXPECT_EQ(Range::any().describe(), "any number");
  EXPECT_FALSE(Range::positive().contains(0.0));
  EXPECT_TRUE(Range::positive().contains(1e-300));
  EXPECT_TRUE(Range::closed(0, 1).contains(1.0));
  EXPECT_FALSE(Range::open_closed(0, 1).contains(0.0));
  EXPECT_FALSE((Range{0.0, 1.0, false, true}).contains(1.0));
  EXPECT_TRUE(Range::any().contains(-1e300));
}

TEST(ConfigSchema, BadWordListsTheWordsAndSuggests) {
  const Config c = scene("coupling:\n  algorithm: monolitic\n  accel: xyz\n");
  const ConfigNode k = c.root().child("coupling");
  EXPECT_EQ(input_error([&] {
              k.get_word("algorithm", {"dirichlet-neumann", "monolithic"});
            }),
            "scene.yaml:2:14: error: coupling.algorithm: must be one of: dirichlet-neumann, "
            "monolithic (got 'monolitic'); did you mean 'monolithic'?");
  EXPECT_EQ(input_error([&] {
              k.get_word("accel", {"constant", "aitken", "iqn-ils"}, "aitken");
            }),
            "scene.yaml:3:10: error: coupling.accel: must be one of: constant, aitken, iqn-ils "
            "(got 'xyz')");
  EXPECT_EQ(k.get_word("scheme", {"a", "b"}, "b"), "b");
}

TEST(ConfigSchema, ListsCheckSizeAndElements) {
  const Config c = scene("g: [0, x, 1]\nh: [1, 2]\nk: 3\nnames: [a, [b]]\n");
  const ConfigNode r = c.root();
  EXPECT_EQ(input_error([&] { r.get_numbers("g", 3); }),
            "scene.yaml:1:8: error: g[1]: expected a number, got 'x'");
  EXPECT_EQ(input_error([&] { r.get_numbers("h", 3); }),
            "scene.yaml:2:4: error: h: expected a list of 3 numbers, got 2 numbers");
  EXPECT_EQ(input_error([&] { r.get_numbers("k", 2); }),
            "scene.yaml:3:4: error: k: expected a list of 2 numbers like [0, 1], got '3'");
  EXPECT_EQ(input_error([&] { r.get_numbers("h", -1, Range::closed(0, 1)); }),
            "scene.yaml:2:8: error: h[1]: must be in [0, 1], got 2");
  EXPECT_EQ(input_error([&] { r.get_strings("names"); }),
            "scene.yaml:4:12: error: names[1]: expected a string, got a list");
  EXPECT_EQ(r.get_numbers("lower", {0.5, 1.5}, 2), (std::vector<double>{0.5, 1.5}));
}

TEST(ConfigSchema, DefaultsAreReturnedAndWritten) {
  const Config c = scene("time:\n  end: 1\noutput:\n");
  const ConfigNode t = c.root().child("time");
  EXPECT_EQ(t.get_number("start", 0.25), 0.25);
  EXPECT_EQ(t.get_int("max_cutbacks", 3), 3);
  EXPECT_EQ(t.get_bool("adaptive", false), false);
  EXPECT_EQ(t.get_string("label", "run 1"), "run 1");
  // Read again: the value now comes from the tree, through the same checks.
  EXPECT_EQ(t.get_number("start", Range::non_negative()), 0.25);
  EXPECT_EQ(t.get_int("max_cutbacks"), 3);
  EXPECT_EQ(t.get_bool("adaptive"), false);
  // An empty section is an empty mapping that takes defaults.
  const ConfigNode out = c.root().child("output");
  EXPECT_TRUE(out.is_map());
  EXPECT_EQ(out.get_int("every", 5), 5);
  EXPECT_EQ(c.root().child("output").get_int("every"), 5);
}

TEST(ConfigSchema, CallerErrorsCarryPathAndLocation) {
  const Config c = scene("mesh:\n  file: box.msh\n  generator: box\n");
  const ConfigNode m = c.root().child("mesh");
  EXPECT_EQ(input_error([&] { m.error("file", "give either 'file' or 'generator', not both"); }),
            "scene.yaml:2:3: error: mesh.file: give either 'file' or 'generator', not both");
  EXPECT_EQ(input_error([&] { m.error("mesh.generator is not allowed here"); }),
            "scene.yaml:1:1: error: mesh: mesh.generator is not allowed here");
  EXPECT_EQ(m.location("generator").str(), "scene.yaml:3:3");
  EXPECT_EQ(m.location().str(), "scene.yaml:1:1");
}

TEST(ConfigSchema, SequencesOfMapsAndScalars) {
  const Config c = scene(
      "bodies:\n"
      "  - name: a\n"
      "    E: 1\n"
      "  - name: b\n"
      "    E: -2\n"
      "points: [1, 2, q]\n");
  const auto bodies = c.root().sequence("bodies");
  ASSERT_EQ(bodies.size(), 2u);
  EXPECT_EQ(bodies[0].path(), "bodies[0]");
  EXPECT_EQ(bodies[1].get_string("name"), "b");
  EXPECT_EQ(input_error([&] { bodies[1].get_number("E", Range::positive()); }),
            "scene.yaml:5:8: error: bodies[1].E: must be > 0, got -2");
  EXPECT_EQ(input_error([&] { bodies[1].get_number("nu"); }),
            "scene.yaml:4:5: error: missing required key 'nu' in section 'bodies[1]'");
  const auto points = c.root().sequence("points");
  ASSERT_EQ(points.size(), 3u);
  EXPECT_EQ(points[1].as_number(), 2.0);
  EXPECT_EQ(input_error([&] { points[2].as_number(); }),
            "scene.yaml:6:16: error: points[2]: expected a number, got 'q'");
  EXPECT_TRUE(c.root().sequence("absent").empty());
  EXPECT_EQ(input_error([&] { points[0].get_number("x"); }),
            "scene.yaml:6:10: error: points[0]: expected a section with keys, got '1'");
}

TEST(ConfigSchema, ReassigningANodeDoesNotEditTheTree) {
  const Config c = scene("a: {x: 1}\nb: {x: 2}\n");
  ConfigNode n = c.root().child("a");
  n = c.root().child("b");
  std::optional<ConfigNode> o = c.root().child("a");
  o = c.root().child("b");
  EXPECT_EQ(n.get_number("x"), 2.0);
  EXPECT_EQ(c.root().child("a").get_number("x"), 1.0);
  EXPECT_EQ(c.root().child("b").get_number("x"), 2.0);
}

}  // namespace
}  // namespace fsci::core
