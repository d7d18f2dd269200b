// Bad contact input stops `fsci check` (and `fsci run`) before any work with exit code 1 and a
// message naming the file, line and column and what is wrong: a slave face set that does not
// exist, the same face set as slave and master, bodies interpenetrating at t = 0 beyond the
// tolerance, contact without a structure, and a symmetric-only linear solver with contact. (Empty
// face sets and unsupported faces: tests/contact/contact_config_test.cpp.)
#include <gtest/gtest.h>

#include "support/RunApp.hpp"

namespace fsci {
namespace {

std::string scene(const std::string& slave, const std::string& master, double block_bottom,
                  const std::string& extra = "") {
  return "scene: bad\ndimension: 2\ntime: {end: 1, steps: 1}\nfields:\n  structure:\n"
         "    bodies:\n"
         "      - name: block\n"
         "        mesh: {generator: rectangle, lower: [0.2, " +
         std::to_string(block_bottom) +
         "], upper: [0.8, 0.5], cells: [3, 2], element: quad4}\n"
         "        material: {model: linear, youngs_modulus: 100, poisson_ratio: 0.3}\n"
         "      - name: base\n"
         "        mesh: {generator: rectangle, lower: [0, -0.5], upper: [1, 0], cells: [5, 2], "
         "element: quad4}\n"
         "        material: {model: linear, youngs_modulus: 100, poisson_ratio: 0.3}\n"
         "    dirichlet:\n"
         "      - {body: base, boundary: ymin, value: 0}\n"
         "      - {body: block, boundary: ymax, value: [0, \"-0.01*t\"]}\n"
         "  contact:\n"
         "    pairs:\n"
         "      - {slave: " +
         slave + ", master: " + master + "}\n" + extra;
}

test::AppResult check(const std::string& name, const std::string& text) {
  const auto dir = test::scratch_dir("contact_bad_" + name);
  test::write_text(dir / "scene.yaml", text);
  return test::run_app("check scene.yaml", dir);
}

void expect_input_error(const test::AppResult& r, const std::string& location,
                        const std::string& what) {
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.err.find(location), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
}

TEST(ContactBadInput, GoodSceneChecks) {
  const auto r = check("good", scene("block/ymin", "base/ymax", 0.0));
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
}

TEST(ContactBadInput, MissingSlaveSet) {
  expect_input_error(check("missing", scene("block/bottom", "base/ymax", 0.0)),
                     "scene.yaml:18:", "no face set named 'bottom'");
}

TEST(ContactBadInput, SameSetAsSlaveAndMaster) {
  expect_input_error(check("same", scene("base/ymax", "base/ymax", 0.0)),
                     "scene.yaml:18:", "slave and master are the same face set");
}

TEST(ContactBadInput, InterpenetratingAtStart) {
  expect_input_error(check("overlap", scene("block/ymin", "base/ymax", -0.05)),
                     "scene.yaml:18:", "interpenetrate");
}

TEST(ContactBadInput, ContactWithoutStructure) {
  const std::string text =
      "scene: bad\ndimension: 2\ntime: {end: 1, steps: 1}\nfields:\n  contact:\n    pairs: []\n";
  expect_input_error(check("nostructure", text), "scene.yaml:5:", "no structure field");
}

TEST(ContactBadInput, SymmetricSolverWithContact) {
  expect_input_error(check("cholmod", scene("block/ymin", "base/ymax", 0.0,
                                            "solver: {linear: {type: cholmod}}\n")),
                     "scene.yaml:19:", "unsymmetric");
}

}  // namespace
}  // namespace fsci
