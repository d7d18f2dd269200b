// The parse phase of fields.contact (ContactConfig.hpp): a valid pair resolves its face sets to
// the field mesh's names and takes the default c_n; every bad input is an InputError naming the
// config line: a missing or empty face set, the same set as slave and master, faces the mortar
// code does not support, a zero plane normal, and bodies interpenetrating at t = 0.
#include <gtest/gtest.h>

#include "contact/ContactConfig.hpp"
#include "core/mesh/generators/Structured.hpp"

namespace fsci::contact {
namespace {

struct Scene {
  core::Mesh block, base;
  std::vector<ContactBody> bodies;
  Scene(double block_bottom = 0.0, core::CellType type = core::CellType::quad4) {
    block = core::make_rectangle(0.2, block_bottom, 0.8, block_bottom + 0.5, 3, 2, type);
    base = core::make_rectangle(0.0, -0.5, 1.0, 0.0, 5, 2, type);
    block.face_sets["nothing"] =
        core::CellBlock{"nothing", block.face_sets["ymin"].type, {}, {}, {}, {}};
    bodies = {{"block", &block, 200.0}, {"base", &base, 100.0}};
  }
};

ContactParams parse(const std::string& yaml, const Scene& s, int dim = 2) {
  const core::Config cfg = core::Config::from_string(yaml, "scene.yaml");
  core::FieldContext ctx;
  ctx.dimension = dim;
  return parse_contact_config(cfg.root().child("contact"), s.bodies, ctx);
}

// The message of the InputError `yaml` raises (and that it names a line).
std::string error_of(const std::string& yaml, const Scene& s, int dim = 2) {
  try {
    parse(yaml, s, dim);
  } catch (const core::InputError& e) {
    EXPECT_GT(e.where().line, 0) << e.what();
    EXPECT_EQ(e.where().file, "scene.yaml");
    return e.what();
  }
  ADD_FAILURE() << "no InputError for:\n" << yaml;
  return "";
}

TEST(ContactConfig, ValidPairAndDefaults) {
  Scene s;
  const ContactParams p = parse(
      "contact:\n  pairs:\n    - {slave: block/ymin, master: base/ymax}\n"
      "    - {slave: {body: block, boundary: ymax}, master: {rigid_plane: {point: [0, 2], normal: "
      "[0, -3]}}, c_n: 5.0}\n",
      s);
  ASSERT_EQ(p.pairs.size(), 2u);
  EXPECT_EQ(p.pairs[0].slave, "block/ymin");
  EXPECT_EQ(p.pairs[0].master, "base/ymax");
  EXPECT_EQ(p.pairs[0].master_kind, MasterKind::surface);
  EXPECT_NEAR(p.pairs[0].c_n, 200.0 / 0.2, 1e-12);  // E of the slave body / its face size
  EXPECT_EQ(p.pairs[1].master_kind, MasterKind::rigid_plane);
  EXPECT_NEAR(p.pairs[1].plane.normal[1], -1.0, 1e-15);
  EXPECT_EQ(p.pairs[1].c_n, 5.0);
}

TEST(ContactConfig, MissingFaceSet) {
  Scene s;
  const std::string m =
      error_of("contact:\n  pairs:\n    - {slave: block/bottom, master: base/ymax}\n", s);
  EXPECT_NE(m.find("no face set named 'bottom'"), std::string::npos) << m;
  EXPECT_NE(m.find("scene.yaml:3"), std::string::npos) << m;
}

TEST(ContactConfig, EmptyFaceSet) {
  Scene s;
  const std::string m =
      error_of("contact:\n  pairs:\n    - {slave: block/nothing, master: base/ymax}\n", s);
  EXPECT_NE(m.find("is empty"), std::string::npos) << m;
}

TEST(ContactConfig, SameSetAsSlaveAndMaster) {
  Scene s;
  const std::string m =
      error_of("contact:\n  pairs:\n    - {slave: base/ymax, master: base/ymax}\n", s);
  EXPECT_NE(m.find("same face set"), std::string::npos) << m;
}

TEST(ContactConfig, UnsupportedFaces) {
  Scene s(0.0, core::CellType::quad8);
  // quad8 bodies have line3 faces in 2D: supported.
  EXPECT_NO_THROW(parse("contact:\n  pairs:\n    - {slave: block/ymin, master: base/ymax}\n", s));
  core::Mesh b3 = core::make_box({0, 0, 0}, {1, 1, 1}, {1, 1, 1}, core::CellType::hex27);
  core::Mesh c3 = core::make_box({0, 0, -1}, {1, 1, 0}, {1, 1, 1}, core::CellType::hex27);
  Scene t;
  t.bodies = {{"block", &b3, 1.0}, {"base", &c3, 1.0}};
  const std::string m =
      error_of("contact:\n  pairs:\n    - {slave: block/zmin, master: base/zmax}\n", t, 3);
  EXPECT_NE(m.find("quad9 faces"), std::string::npos) << m;
}

TEST(ContactConfig, ZeroPlaneNormal) {
  Scene s;
  const std::string m = error_of(
      "contact:\n  pairs:\n    - slave: block/ymin\n      master: {rigid_plane: {point: [0, 0], "
      "normal: [0, 0]}}\n",
      s);
  EXPECT_NE(m.find("normal must not be zero"), std::string::npos) << m;
}

TEST(ContactConfig, InterpenetrationAtTheStart) {
  Scene s(-0.05);  // the block's bottom 0.05 below the base's top
  const std::string m =
      error_of("contact:\n  pairs:\n    - {slave: block/ymin, master: base/ymax}\n", s);
  EXPECT_NE(m.find("interpenetrate"), std::string::npos) << m;
  // Touching, or within the stated tolerance, is fine.
  Scene touching(0.0), close(-1e-5);
  EXPECT_NO_THROW(
      parse("contact:\n  pairs:\n    - {slave: block/ymin, master: base/ymax}\n", touching));
  EXPECT_NO_THROW(parse(
      "contact:\n  pairs:\n    - {slave: block/ymin, master: base/ymax, penetration_tolerance: "
      "1.0e-4}\n",
      close));
  // Against a rigid plane too.
  const std::string p = error_of(
      "contact:\n  pairs:\n    - {slave: block/ymin, master: {rigid_plane: {point: [0, 0.1], "
      "normal: [0, 1]}}}\n",
      touching);
  EXPECT_NE(p.find("interpenetrate"), std::string::npos) << p;
}

}  // namespace
}  // namespace fsci::contact
