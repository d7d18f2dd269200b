// The command line as a user meets it: exit codes and the messages for bad input.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/RunApp.hpp"

using fsci::test::run_app;
using fsci::test::scratch_dir;
using fsci::test::write_text;
using testing::HasSubstr;

TEST(Cli, VersionAndHelpExitZero) {
  auto d = scratch_dir("cli_version");
  auto v = run_app("version", d);
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_THAT(v.out, HasSubstr("fsci "));
  auto h = run_app("run --help", d);
  EXPECT_EQ(h.exit_code, 0);
  EXPECT_THAT(h.out, HasSubstr("--restart"));
  auto c = run_app("help check", d);
  EXPECT_EQ(c.exit_code, 0);
  EXPECT_THAT(c.out, HasSubstr("validate"));
}

TEST(Cli, BadOptionsExitOne) {
  auto d = scratch_dir("cli_badopt");
  auto r = run_app("frobnicate", d);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("unknown command 'frobnicate'"));
  r = run_app("run scene.yaml --bogus", d);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("unknown option '--bogus'"));
  r = run_app("run", d);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("no scene file given"));
  r = run_app("run scene.yaml --set", d);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("needs KEY=VALUE"));
}

TEST(Cli, MissingFileExitOne) {
  auto d = scratch_dir("cli_missing");
  auto r = run_app("check nothere.yaml", d);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("nothere.yaml"));
}

TEST(Cli, MalformedYamlNamesTheLine) {
  auto d = scratch_dir("cli_malformed");
  write_text(d / "bad.yaml", "scene: x\ndimension: 2\ntime: {end: 1, dt: 0.1\nfields: {}\n");
  auto r = run_app("check bad.yaml", d);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("bad.yaml:"));
  EXPECT_THAT(r.err, HasSubstr("error:"));
}

TEST(Cli, MissingKeyNamesTheSection) {
  auto d = scratch_dir("cli_missing_key");
  write_text(d / "s.yaml", "scene: x\ntime: {end: 1, dt: 0.1}\nfields: {}\n");
  auto r = run_app("check s.yaml", d);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("s.yaml:1:1"));
  EXPECT_THAT(r.err, HasSubstr("dimension"));
}

TEST(Cli, WrongTypeAndRangeNameTheLine) {
  auto d = scratch_dir("cli_type");
  write_text(d / "s.yaml", "scene: x\ndimension: two\ntime: {end: 1, dt: 0.1}\nfields: {}\n");
  auto r = run_app("check s.yaml", d);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("s.yaml:2:"));
  EXPECT_THAT(r.err, HasSubstr("two"));
  write_text(d / "r.yaml", "scene: x\ndimension: 2\ntime: {end: 1, dt: -0.1}\nfields: {}\n");
  r = run_app("check r.yaml", d);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("r.yaml:3:"));
  EXPECT_THAT(r.err, HasSubstr("> 0"));
}

TEST(Cli, OverrideErrorsPointAtTheOverride) {
  auto d = scratch_dir("cli_override");
  write_text(d / "s.yaml", "scene: x\ndimension: 2\ntime: {end: 1, dt: 0.1}\nfields: {}\n");
  auto r = run_app("check s.yaml --set time.dt=oops", d);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("--set time.dt=oops"));
  r = run_app("check s.yaml --set novalue", d);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("novalue"));
}

TEST(Cli, SceneWithoutFieldsIsRejected) {
  auto d = scratch_dir("cli_nofields");
  write_text(d / "s.yaml", "scene: x\ndimension: 2\ntime: {end: 1, dt: 0.1}\nfields: {}\n");
  auto r = run_app("check s.yaml", d);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("s.yaml:4:"));
  EXPECT_THAT(r.err, HasSubstr("names no field"));
}
