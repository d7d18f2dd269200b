// Overrides against the file (issue 12): a --set of one of two mutually exclusive keys replaces
// the other, --set KEY=null removes a key, errors caused by an override name the override, and
// a required key that is missing beside a misspelling of it is reported as the typo.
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

const char* const kSteps =
    "time:\n"         // 1
    "  end: 1.0\n"    // 2
    "  steps: 10\n";  // 3

TEST(ConfigOneOf, FileGivesOne) {
  const Config c = Config::from_string(kSteps, "s.yaml");
  EXPECT_EQ(c.root().child("time").one_of({"dt", "steps"}, true), "steps");
  EXPECT_EQ(c.root().child("time").one_of({"a", "b"}, false), "");
  EXPECT_EQ(input_error([&] {
              c.root().child("time").one_of({"a", "b"}, true, " (x)");
            }),
            "s.yaml:1:1: error: time: give one of 'a' and 'b' (x)");
}

TEST(ConfigOneOf, OverrideReplacesTheFilesKey) {
  // `fsci help run` suggests --set time.dt=0.05; scenes that use steps must accept it.
  const Config c = Config::from_string(kSteps, "s.yaml", {"time.dt=0.05"});
  const ConfigNode t = c.root().child("time");
  EXPECT_EQ(t.one_of({"dt", "steps"}, true), "dt");
  EXPECT_EQ(t.get_number("dt"), 0.05);
  EXPECT_EQ(t.get_number("end"), 1.0);
  EXPECT_FALSE(t.has("steps"));  // removed from the tree: the resolved config shows what ran
  EXPECT_EQ(c.resolved().find("steps"), std::string::npos);
  EXPECT_NO_THROW(c.check_unknown_keys());
}

TEST(ConfigOneOf, LaterOverrideWinsAndBothInTheFileIsAnError) {
  const Config c = Config::from_string(kSteps, "s.yaml", {"time.dt=0.05", "time.steps=4"});
  EXPECT_EQ(c.root().child("time").one_of({"dt", "steps"}, true), "steps");
  EXPECT_EQ(c.root().child("time").get_int("steps"), 4);

  const Config d = Config::from_string("time:\n  end: 1\n  steps: 3\n  dt: 0.1\n", "s.yaml");
  EXPECT_EQ(input_error([&] {
              d.root().child("time").one_of({"dt", "steps"}, true);
            }),
            "s.yaml:4:3: error: time.dt: give only one of 'dt' and 'steps', not both");
  // One --set writing both is the same error, at the override.
  const Config e = Config::from_string(kSteps, "s.yaml", {"time={end: 1, dt: 0.1, steps: 3}"});
  EXPECT_EQ(input_error([&] {
              e.root().child("time").one_of({"dt", "steps"}, true);
            }),
            "--set time={end: 1, dt: 0.1, steps: 3}: error: time.dt: give only one of 'dt' and "
            "'steps', not both");
}

TEST(ConfigRemove, NullRemovesAKey) {
  for (const char* v : {"null", "~"}) {
    const Config c =
        Config::from_string(kSteps, "s.yaml", {std::string("time.steps=") + v, "time.dt=0.1"});
    EXPECT_FALSE(c.root().child("time").has("steps")) << v;
    EXPECT_EQ(c.root().child("time").get_number("dt"), 0.1);
  }
  // A required key removed and not replaced: the error names the removal.
  const Config c = Config::from_string(kSteps, "s.yaml", {"time.end=null"});
  EXPECT_EQ(input_error([&] { c.root().child("time").get_number("end"); }),
            "--set time.end=null: error: missing required key 'end' in section 'time' (this --set "
            "removed it)");
  // A later --set of the same key writes it again.
  const Config d = Config::from_string(kSteps, "s.yaml", {"time.end=null", "time.end=3"});
  EXPECT_EQ(d.root().child("time").get_number("end"), 3.0);
  // Removing what is not there is a mistake worth naming (a typo in the path).
  EXPECT_EQ(input_error([] { Config::from_string(kSteps, "s.yaml", {"time.stesp=null"}); }),
            "--set time.stesp=null: error: cannot remove 'time.stesp': there is no key 'stesp' in "
            "section 'time'; did you mean 'steps'?");
  EXPECT_EQ(input_error([] { Config::from_string(kSteps, "s.yaml", {"solver.linear=~"}); }),
            "--set solver.linear=~: error: cannot remove 'solver.linear': there is no key "
            "'solver' at the top level");
  // A null list element stays an element (Dirichlet components use null for "free").
  const Config e = Config::from_string("v: [1, 2]\n", "s.yaml", {"v[1]=null"});
  EXPECT_EQ(e.root().yaml()["v"].size(), 2u);
  EXPECT_TRUE(e.root().yaml()["v"][1].IsNull());
}

TEST(ConfigBlame, CrossKeyErrorsNameTheOverride) {
  const Config c = Config::from_string("time:\n  start: 0\n  end: 1\n", "s.yaml", {"time.start=5"});
  const ConfigNode t = c.root().child("time");
  EXPECT_EQ(input_error([&] {
              t.error_for({"end", "start"}, "time.end must be greater than time.start");
            }),
            "--set time.start=5: error: time.end must be greater than time.start");
  // Without an override among the keys: the first key's place in the file.
  const Config d = Config::from_string("time:\n  start: 5\n  end: 1\n", "s.yaml", {"time.dt=1"});
  EXPECT_EQ(input_error([&] {
              d.root().child("time").error_for({"end", "start"},
                                               "time.end must be greater than time.start");
            }),
            "s.yaml:3:3: error: time.end must be greater than time.start");
}

TEST(ConfigTypo, MisspelledRequiredKeyIsReportedAsTheTypo) {
  const Config c = Config::from_string(
      "material:\n"              // 1
      "  model: neo-hooke\n"     // 2
      "  youngs_modulos: 1.0\n"  // 3
      "  poisson_ratio: 0.3\n",  // 4
      "s.yaml");
  const ConfigNode m = c.root().child("material");
  m.get_string("model");
  EXPECT_EQ(input_error([&] { m.get_number("youngs_modulus"); }),
            "s.yaml:3:3: error: unknown key 'youngs_modulos' in section 'material'; did you mean "
            "'youngs_modulus'? ('youngs_modulus' is required and missing)");
  const Config top = Config::from_string("scene: x\nfeilds: {}\n", "s.yaml");
  EXPECT_EQ(input_error([&] { top.root().child("fields"); }),
            "s.yaml:2:1: error: unknown key 'feilds' at the top level; did you mean 'fields'? "
            "('fields' is required and missing)");
  const Config steps = Config::from_string("time: {end: 1, stesp: 10}\n", "s.yaml");
  EXPECT_EQ(input_error([&] {
              const ConfigNode t = steps.root().child("time");
              t.get_number("end");
              t.one_of({"dt", "steps"}, true);
            }),
            "s.yaml:1:16: error: unknown key 'stesp' in section 'time'; did you mean 'steps'? (one "
            "of 'dt' and 'steps' is required)");
  // A key already read is no typo: the plain message.
  const Config ok = Config::from_string("a: {dx: 1}\n", "s.yaml");
  ok.root().child("a").get_number("dx");
  EXPECT_EQ(input_error([&] { ok.root().child("a").get_number("dt"); }),
            "s.yaml:1:1: error: missing required key 'dt' in section 'a'");
}

TEST(ConfigTypo, UnknownKeyHintsOnlyCloseKeys) {
  const Config c = Config::from_string("material:\n  E: 1\n  colour: red\n", "s.yaml");
  const ConfigNode m = c.root().child("material");
  m.get_number("E");
  m.get_number("density", 0.0);
  EXPECT_EQ(input_error([&] { c.check_unknown_keys(); }),
            "s.yaml:3:3: error: unknown key 'colour' in section 'material'");
}

}  // namespace
}  // namespace fsci::core
