// Loading (malformed YAML, missing file, duplicates), --set overrides, and the resolved config.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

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

std::string load_error(const std::string& text, const std::vector<std::string>& overrides = {}) {
  return input_error([&] { Config::from_string(text, "bad.yaml", overrides); });
}

// --- malformed YAML --------------------------------------------------------------------------

TEST(ConfigLoad, OverIndentedKeyReportsItsLine) {
  EXPECT_EQ(load_error("time:\n  dt: 1\n   end: 2\n"),
            "bad.yaml:3:7: error: invalid YAML: unexpected ':'; expected this line to be indented "
            "like the keys above it (or quote a value that contains ': ') (parser: illegal map "
            "value)");
}

TEST(ConfigLoad, UnderIndentedKeyReportsItsLine) {
  EXPECT_EQ(load_error("time:\n  dt: 1\n end: 2\n"),
            "bad.yaml:3:2: error: invalid YAML: bad indentation; expected this key to line up "
            "with the keys of its section (parser: end of map not found)");
}

TEST(ConfigLoad, UnclosedBracketNamesWhereItOpened) {
  EXPECT_EQ(load_error("a: 1\nb: [1, 2\nc: 3\n"),
            "bad.yaml:3:2: error: invalid YAML: expected ']' to close the list '[' opened at "
            "line 2, column 4 (parser: end of sequence flow not found)");
  EXPECT_EQ(load_error("a: {x: 1, y: '[' \nb: 3\n"),
            "bad.yaml:2:1: error: invalid YAML: expected '}' to close the mapping '{' opened at "
            "line 1, column 4 (parser: end of map flow not found)");
}

TEST(ConfigLoad, TabInIndentationIsNamed) {
  EXPECT_EQ(load_error("a:\n\tb: 1\n"),
            "bad.yaml:2:1: error: invalid YAML: tab character in the indentation; YAML indents "
            "with spaces only (parser: illegal map value)");
  EXPECT_EQ(load_error("a:\n  b: 1\n \tc: 2\n"),
            "bad.yaml:3:2: error: invalid YAML: tab character in the indentation; YAML indents "
            "with spaces only (parser: illegal tab when looking for indentation)");
  // A tab after the colon is legal YAML.
  EXPECT_EQ(Config::from_string("a:\n  b:\t1\n").root().child("a").get_int("b"), 1);
}

TEST(ConfigLoad, MissingFileIsNamed) {
  EXPECT_EQ(input_error([] { Config::load("no/such/scene.yaml"); }),
            "no/such/scene.yaml: error: cannot read config file 'no/such/scene.yaml': it does "
            "not exist");
}

TEST(ConfigLoad, DuplicateKeysAndStructure) {
  EXPECT_EQ(load_error("time:\n  dt: 1\n  end: 2\n  dt: 3\n"),
            "bad.yaml:4:3: error: duplicate key 'dt' in section 'time' (first given at line 2)");
  EXPECT_EQ(load_error("a: 1\n---\nb: 2\n"),
            "bad.yaml:3:1: error: expected one YAML document, found a second one (remove the "
            "'---')");
  EXPECT_EQ(load_error("- a\n- b\n"),
            "bad.yaml:1:1: error: expected the top level to be 'key: value' lines (sections), "
            "got a list");
  // An empty file is an empty config.
  EXPECT_TRUE(Config::from_string("# only a comment\n").root().keys().empty());
}

TEST(ConfigLoad, LoadsAFileAndNamesItInErrors) {
  const std::filesystem::path dir = std::filesystem::path(FSCI_TEST_TMP) / "config_load";
  std::filesystem::create_directories(dir);
  const std::string file = (dir / "scene.yaml").string();
  std::ofstream(file) << "time:\n  dt: fast\n";
  const Config c = Config::load(file);
  EXPECT_EQ(c.file(), file);
  EXPECT_EQ(input_error([&] { c.root().child("time").get_number("dt"); }),
            file + ":2:7: error: time.dt: expected a number, got 'fast'");
}

// --- overrides -------------------------------------------------------------------------------

const char* const kBase =
    "time:\n"
    "  end: 5.0\n"
    "  dt: 0.01\n"
    "coupling:\n"
    "  algorithm: dirichlet-neumann\n"
    "bodies:\n"
    "  - {name: a, E: 1}\n"
    "  - {name: b, E: 2}\n";

TEST(ConfigOverride, SetsExistingValues) {
  const Config c =
      Config::from_string(kBase, "scene.yaml",
                          {"time.dt=0.005", " coupling.algorithm = monolithic", "bodies[1].E=7.5"});
  EXPECT_EQ(c.root().child("time").get_number("dt"), 0.005);
  EXPECT_EQ(c.root().child("time").get_number("end"), 5.0);
  EXPECT_EQ(c.root().child("coupling").get_word("algorithm", {"dirichlet-neumann", "monolithic"}),
            "monolithic");
  EXPECT_EQ(c.root().sequence("bodies")[1].get_number("E"), 7.5);
  // Untouched keys keep their file location.
  EXPECT_EQ(c.root().child("time").location("end").str(), "scene.yaml:2:3");
  EXPECT_EQ(c.root().child("time").location("dt").str(), "--set time.dt=0.005");
}

TEST(ConfigOverride, CreatesNewKeysAndSections) {
  const Config c = Config::from_string(
      kBase, "scene.yaml",
      {"solver.linear.type=klu", "fields.gravity=[0, -9.81]", "time.start=1", "output={every: 2}"});
  EXPECT_EQ(c.root().child("solver").child("linear").get_word("type", {"umfpack", "klu"}), "klu");
  EXPECT_EQ(c.root().child("fields").get_numbers("gravity", 2), (std::vector<double>{0, -9.81}));
  EXPECT_EQ(c.root().child("time").get_number("start"), 1.0);
  EXPECT_EQ(c.root().child("output").get_int("every"), 2);
  // A section the override created reports the override for anything missing in it.
  EXPECT_EQ(input_error([&] { c.root().child("solver").child("linear").get_int("restart"); }),
            "--set solver.linear.type=klu: error: missing required key 'restart' in section "
            "'solver.linear'");
}

TEST(ConfigOverride, MalformedOverridesNameThemselves) {
  EXPECT_EQ(load_error(kBase, {"time.dt"}),
            "--set time.dt: error: expected key.path=value (no '=' found)");
  EXPECT_EQ(load_error(kBase, {"=3"}),
            "--set =3: error: empty key path before '='; expected key.path=value");
  EXPECT_EQ(load_error(kBase, {"time..dt=3"}),
            "--set time..dt=3: error: empty key name in the path 'time..dt'");
  EXPECT_EQ(load_error(kBase, {"time.dt="}),
            "--set time.dt=: error: empty value after '='; expected key.path=value (write '' for "
            "an empty string)");
  EXPECT_EQ(load_error(kBase, {"time.dt.x=1"}),
            "--set time.dt.x=1: error: cannot set 'time.dt.x': 'time.dt' is a value ('0.01'), "
            "not a section");
  EXPECT_EQ(load_error(kBase, {"bodies.E=1"}),
            "--set bodies.E=1: error: cannot set 'bodies.E': 'bodies' is a list; name an element "
            "as bodies[0]");
  EXPECT_EQ(load_error(kBase, {"bodies[2].E=1"}),
            "--set bodies[2].E=1: error: cannot set 'bodies[2].E': the list 'bodies' has 2 "
            "elements (indices start at 0)");
  EXPECT_EQ(load_error(kBase, {"time.dt=[1, 2"}),
            "--set time.dt=[1, 2: error: the value '[1, 2' is not valid YAML: end of sequence "
            "flow not found");
}

TEST(ConfigOverride, TypedErrorsPointAtTheOverride) {
  const Config c =
      Config::from_string(kBase, "scene.yaml", {"time.dt=abc", "time.end=-2", "bodies[0].E=[1]"});
  const ConfigNode t = c.root().child("time");
  EXPECT_EQ(input_error([&] { t.get_number("dt", Range::positive()); }),
            "--set time.dt=abc: error: time.dt: expected a number, got 'abc'");
  EXPECT_EQ(input_error([&] { t.get_number("end", Range::positive()); }),
            "--set time.end=-2: error: time.end: must be > 0, got -2");
  EXPECT_EQ(input_error([&] { c.root().sequence("bodies")[0].get_number("E"); }),
            "--set bodies[0].E=[1]: error: bodies[0].E: expected a number, got a list");
  // Values inside an overridden list point at the override too.
  const Config d = Config::from_string(kBase, "scene.yaml", {"g=[0, x]"});
  EXPECT_EQ(input_error([&] { d.root().get_numbers("g", 2); }),
            "--set g=[0, x]: error: g[1]: expected a number, got 'x'");
}

TEST(ConfigOverride, LaterOverrideOfASectionWins) {
  const Config c =
      Config::from_string(kBase, "scene.yaml", {"time.dt=abc", "time={end: 1, dt: 0.5}"});
  EXPECT_EQ(c.root().child("time").get_number("dt"), 0.5);
  EXPECT_EQ(c.root().child("time").location("dt").str(), "--set time={end: 1, dt: 0.5}");
}

// --- resolved config -------------------------------------------------------------------------

// The resolved text without its leading comment lines (they name the file and overrides).
std::string body(const std::string& text) {
  size_t b = 0;
  while (text.compare(b, 1, "#") == 0) b = text.find('\n', b) + 1;
  return text.substr(b);
}

struct Values {
  double dt, end, start, relax, sum;
  int every;
  bool fields;
  std::string algorithm, label, null_word, colon;
  std::vector<double> gravity;
  std::vector<std::string> names;
  bool operator==(const Values&) const = default;
};

Values read_values(const Config& c) {
  const ConfigNode r = c.root();
  Values v;
  const ConfigNode t = r.child("time");
  v.dt = t.get_number("dt", Range::positive());
  v.end = t.get_number("end");
  v.start = t.get_number("start", 0.0);
  const ConfigNode k = r.child("coupling");
  v.algorithm = k.get_word("algorithm", {"dirichlet-neumann", "monolithic"});
  v.relax = k.get_number("relaxation", 0.75);
  v.sum = k.get_number("tolerance", 0.1 + 0.2);  // 0.30000000000000004: needs all 17 digits
  const ConfigNode o = r.child("output");
  v.every = o.get_int("every", 10);
  v.fields = o.get_bool("fields", true);
  v.label = o.get_string("label", "123");      // a string that looks like a number
  v.null_word = o.get_string("word", "null");  // a string that looks like YAML null
  v.colon = o.get_string("colon", "a: b # c");
  v.gravity = r.get_numbers("gravity", {0.0, -9.81}, 2);
  v.names = r.get_strings("names");
  for (const ConfigNode& b : r.sequence("bodies")) {
    b.get_string("name");
    b.get_number("E", 1.0);
  }
  return v;
}

TEST(ConfigResolved, RoundTripGivesTheSameValues) {
  const Config c = Config::from_string(
      "time: {end: 5.0, dt: 1e-2}\n"
      "coupling:\n  algorithm: dirichlet-neumann\n"
      "output:\n"
      "names: ['yes', \"2\", plain]\n"
      "bodies:\n  - name: a\n  - name: b\n    E: 3\n",
      "scene.yaml", {"coupling.algorithm=monolithic", "time.dt=0.004"});
  const Values first = read_values(c);
  EXPECT_EQ(first.algorithm, "monolithic");
  EXPECT_EQ(first.dt, 0.004);
  EXPECT_EQ(first.sum, 0.1 + 0.2);
  EXPECT_EQ(first.names, (std::vector<std::string>{"yes", "2", "plain"}));
  c.check_unknown_keys();

  const std::string text = c.resolved();
  // Every used value is written, defaults included.
  for (const char* s : {"start: 0", "relaxation: 0.75", "every: 10", "fields: true", "E: 1"})
    EXPECT_NE(text.find(s), std::string::npos) << s << "\n" << text;

  const Config again = Config::from_string(text, "resolved.yaml");
  EXPECT_EQ(read_values(again), first);
  EXPECT_NO_THROW(again.check_unknown_keys());
  EXPECT_EQ(body(again.resolved()), body(text)) << "resolving twice changes only the header";

  const std::string file = std::string(FSCI_TEST_TMP) + "/config_resolved/out/config.yaml";
  c.write_resolved(file);
  EXPECT_EQ(read_values(Config::load(file)), first);
}

// Found by fuzz/fuzz_config: yaml-cpp 0.7's LoadAll never returns on a ',' at the top level, so
// `fsci check` on such a file hung. It is an error at the comma now, at once.
TEST(ConfigLoad, StrayCommaAtTheTopLevelIsAnErrorNotAHang) {
  EXPECT_EQ(load_error(", a"),
            "bad.yaml:1:1: error: invalid YAML: text outside any 'key: value' "
            "line (a ',' outside [...] or {...}?)");
  EXPECT_NE(load_error("   , c_l").find("invalid YAML"), std::string::npos);
  EXPECT_NE(load_error("a: 1\nb: 2\n, c\n").find("bad.yaml:"), std::string::npos);
}

}  // namespace
}  // namespace fsci::core

