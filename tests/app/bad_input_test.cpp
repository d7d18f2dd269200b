// Issue 12's bad inputs, each as the user meets it: `fsci check` (or run) on a shipped scene with
// one change, the exit code, and the message. Nothing here builds a large system.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <regex>

#include "support/RunApp.hpp"

namespace fs = std::filesystem;
using fsci::test::read_text;
using fsci::test::run_app;
using fsci::test::scratch_dir;
using fsci::test::write_text;
using testing::HasSubstr;
using testing::Not;

namespace {

const std::string kCook = std::string(FSCI_SOURCE_DIR) + "/configs/cooks-membrane.yaml";

// The shipped Cook's membrane with `from` replaced by `to` (the first occurrence).
fs::path edited_cook(const fs::path& dir, const std::string& from, const std::string& to) {
  std::string text = read_text(kCook);
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  const fs::path p = dir / "scene.yaml";
  write_text(p, text);
  return p;
}

}  // namespace

TEST(BadInput, DtOverrideReplacesSteps) {
  // The example of `fsci help run` on a scene that gives `steps`.
  auto d = scratch_dir("bad_dt_override");
  auto r = run_app("check '" + kCook + "' --set time.dt=0.05", d);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("dt = 0.05"));
  // And steps can be dropped explicitly.
  r = run_app("check '" + kCook + "' --set time.steps=null --set time.dt=0.25", d);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("dt = 0.25"));
}

TEST(BadInput, OverrideErrorNamesTheOverride) {
  auto d = scratch_dir("bad_override_blame");
  auto r = run_app("check '" + kCook + "' --set time.start=3", d);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err,
              HasSubstr("--set time.start=3: error: time.end must be greater than time.start"));
  r = run_app("check '" + kCook + "' --set time.end=null", d);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("--set time.end=null: error: missing required key 'end'"));
}

TEST(BadInput, MisspelledRequiredKeysAreTypos) {
  auto d = scratch_dir("bad_typos");
  struct Case {
    std::string from, to, message;
  };
  const Case cases[] = {
      {"youngs_modulus:", "youngs_modulos:",
       "unknown key 'youngs_modulos' in section 'fields.structure.bodies[0].material'; did you "
       "mean 'youngs_modulus'?"},
      {"poisson_ratio:", "poisson_ration:", "did you mean 'poisson_ratio'?"},
      {"\nfields:", "\nfeilds:", "unknown key 'feilds' at the top level; did you mean 'fields'?"},
      {"steps: 10", "stesp: 10", "unknown key 'stesp' in section 'time'; did you mean 'steps'?"},
  };
  for (const auto& c : cases) {
    const fs::path p = edited_cook(d, c.from, c.to);
    auto r = run_app("check '" + p.string() + "'", d);
    EXPECT_EQ(r.exit_code, 1) << c.to;
    EXPECT_THAT(r.err, HasSubstr(c.message)) << c.to;
    EXPECT_THAT(r.err, Not(HasSubstr("missing required key"))) << c.to;
  }
  // An unknown key with no close match gets no list of unrelated keys.
  const fs::path p =
      edited_cook(d, "poisson_ratio: 0.3", "poisson_ratio: 0.3\n          colour: red");
  auto r = run_app("check '" + p.string() + "'", d);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("unknown key 'colour'"));
  EXPECT_THAT(r.err, Not(HasSubstr("other keys")));
}

TEST(BadInput, TimeGridGuards) {
  auto d = scratch_dir("bad_time_grid");
  // Accepted before and then ran forever.
  auto r = run_app("check '" + kCook + "' --set 'time={end: 1e308, dt: 1e-300}'", d);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("values beyond 1e100 in magnitude are not accepted"));
  r = run_app("check '" + kCook + "' --set 'time={end: 1e90, dt: 1e-90}'", d);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("at most 1e9 steps are allowed"));
  r = run_app("check '" + kCook + "' --set time.dt=1e-10", d);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err,
              HasSubstr("--set time.dt=1e-10: error: time.dt: dt = 1e-10 gives 1e+10 steps"));
  r = run_app("check '" + kCook + "' --set 'time={start: 1e6, end: 1000001, dt: 1e-7}'", d);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("below the resolution of time values"));
  // Times are printed with significant digits, not %f.
  r = run_app("check '" + kCook + "' --set time.end=2.5e-7 --set time.dt=1e-8", d);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("t in [0, 2.5e-07], dt = 1e-08"));
}

TEST(BadInput, MeshFileThatIsADirectory) {
  auto d = scratch_dir("bad_mesh_dir");
  fs::create_directories(d / "meshes");
  const fs::path p = edited_cook(d, "mesh: {generator: cooks-membrane, cells: 16, element: quad9}",
                                 "mesh: {file: meshes}");
  auto r = run_app("check '" + p.string() + "'", d);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("scene.yaml:"));
  EXPECT_THAT(r.err, HasSubstr("is a directory; expected a Gmsh .msh file"));
}

TEST(BadInput, ExpressionsThePhysicsCannotUse) {
  auto d = scratch_dir("bad_expressions");
  auto r =
      run_app("check '" + kCook + "' --set 'fields.structure.neumann[0].value=[0, \"1/0\"]'", d);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("fields.structure.neumann[0].value[1]"));
  EXPECT_THAT(r.err, HasSubstr("evaluates to inf"));
  // A non-ASCII character is named whole, with its code point and the ASCII to write.
  r = run_app(
      "check '" + kCook + "' --set 'fields.structure.neumann[0].value=[0, \"0.0625*t\xC2\xB2\"]'",
      d);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("unexpected character '\xC2\xB2' (U+00B2) at position 8"));
  EXPECT_THAT(r.err, HasSubstr("write '^2' instead"));
}
