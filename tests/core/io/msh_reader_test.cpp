// read_msh: a hand-written ASCII MSH 4.1 file with physical groups (block, two boundary lines,
// points) read with its tags, compacted nodes and face parents; Gmsh-written binary and ASCII
// files of second-order meshes read identically, with Gmsh's node count, groups and the exact
// area; malformed files give InputError with the offending line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <set>

#include "core/config/InputError.hpp"
#include "core/io/MshReader.hpp"

#include "support/TestFiles.hpp"

#ifdef FSCI_HAVE_GMSH
#include <gmsh.h>
#endif

namespace fsci::core {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

std::string fresh_dir(const std::string& name) {
  return test::scratch_dir("io/" + name).string();
}

std::string write_file(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// 1-based line of the first occurrence of `needle`.
int line_of(const std::string& text, const std::string& needle) {
  const size_t at = text.find(needle);
  EXPECT_NE(at, std::string::npos) << needle;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
}

// Two unit quads on [0,2] x [0,1]. Node tags are sparse and not in coordinate order; the left
// edge is given against the quad's orientation; the top edge is in no physical group; an
// unknown section and a $NodeData section must be skipped.
const std::string kQuadMesh = R"($MeshFormat
4.1 0 8
$EndMeshFormat
$PhysicalNames
5
0 4 "corner"
1 2 "bottom"
1 3 "left"
2 1 "plate"
0 6 "also corner"
$EndPhysicalNames
$Comments
skipped unread, even a stray $EndComment without its s
$EndComments
$Entities
2 3 1 0
1 0 0 0 2 4 6
2 2 1 0 1 5
1 0 0 0 2 0 0 1 2 2 1 -2
2 0 0 0 0 1 0 1 3 2 3 -1
3 0 1 0 2 1 0 0 2 3 -2
1 0 0 0 2 1 0 1 1 3 1 2 3
$EndEntities
$Nodes
3 6 10 60
0 1 0 1
10
0 0 0
0 2 0 1
60
2 1 0
2 1 0 4
40
20
50
30
0 1 0
1 0 0
1 1 0
2 0 0
$EndNodes
$Elements
6 8 1 8
0 1 15 1
1 10
0 2 15 1
2 60
1 1 1 2
3 10 20
4 20 30
1 2 1 1
5 10 40
1 3 1 1
6 60 50
2 1 3 2
7 10 20 50 40
8 20 30 60 50
$EndElements
$NodeData
1
"u"
1
0.0
3
0
1
6
10 1
20 1
30 1
40 1
50 1
60 1
$EndNodeData
)";

TEST(MshReader, AsciiQuadMeshWithPhysicalGroups) {
  const std::string path = write_file(fresh_dir("msh_ascii") + "/plate.msh", kQuadMesh);
  const Mesh m = read_msh(path);
  EXPECT_EQ(m.dim, 2);
  // Nodes numbered by tag: 10 20 30 40 50 60.
  ASSERT_EQ(m.num_nodes(), 6);
  EXPECT_EQ(m.coords, (std::vector<double>{0, 0, 0, 1, 0, 0, 2, 0, 0, 0, 1, 0, 1, 1, 0, 2, 1, 0}));
  ASSERT_EQ(m.blocks.size(), 1u);
  EXPECT_EQ(m.blocks[0].name, "plate");
  EXPECT_EQ(m.blocks[0].type, CellType::quad4);
  EXPECT_EQ(m.blocks[0].connectivity, (std::vector<int>{0, 1, 4, 3, 1, 2, 5, 4}));

  ASSERT_EQ(m.face_sets.size(), 2u);  // "top" is in no group: dropped
  const CellBlock& bottom = m.face_sets.at("bottom");
  EXPECT_EQ(bottom.type, CellType::line2);
  EXPECT_EQ(bottom.connectivity, (std::vector<int>{0, 1, 1, 2}));
  ASSERT_TRUE(bottom.has_parents());
  EXPECT_EQ(bottom.parent_block, (std::vector<int>{0, 0}));
  EXPECT_EQ(bottom.parent_cell, (std::vector<int>{0, 1}));
  EXPECT_EQ(bottom.parent_face, (std::vector<int>{0, 0}));
  const CellBlock& left = m.face_sets.at("left");
  ASSERT_TRUE(left.has_parents());
  EXPECT_EQ(left.parent_cell, std::vector<int>{0});
  EXPECT_EQ(left.parent_face, std::vector<int>{3});
  // Rewritten as the quad's edge 3 -> 0: the outward normal (t_y, -t_x) points to -x.
  EXPECT_EQ(left.connectivity, (std::vector<int>{3, 0}));

  // Node 10 is in two point groups; the unnamed group 5 is called "nodes5".
  EXPECT_EQ(m.node_sets.size(), 3u);
  EXPECT_EQ(m.node_sets.at("corner"), std::vector<int>{0});
  EXPECT_EQ(m.node_sets.at("also corner"), std::vector<int>{0});
  EXPECT_EQ(m.node_sets.at("nodes5"), std::vector<int>{5});
}

TEST(MshReader, ElementsWithoutGroupGoToDefaultAndUnusedNodesAreDropped) {
  std::string text = kQuadMesh;
  // Remove the surface's physical group and add a node no element uses.
  text.replace(text.find("1 0 0 0 2 1 0 1 1 3 1 2 3"), 25, "1 0 0 0 2 1 0 0 3 1 2 3");
  text.replace(text.find("3 6 10 60\n0 1 0 1\n10\n"), 21, "3 7 10 70\n0 1 0 2\n10\n70\n");
  text.replace(text.find("0 0 0\n0 2 0 1"), 13, "0 0 0\n9 9 0\n0 2 0 1");
  const std::string path = write_file(fresh_dir("msh_default") + "/plate.msh", text);
  const Mesh m = read_msh(path);
  ASSERT_EQ(m.blocks.size(), 1u);
  EXPECT_EQ(m.blocks[0].name, "default");
  EXPECT_EQ(m.num_nodes(), 6);
}

struct Malformed {
  const char* name;
  std::string find, replace;  // edit applied to kQuadMesh
  std::string line_of;        // the error's line is the line holding this text (after the edit)
  std::string message;
};

class MshMalformed : public ::testing::TestWithParam<Malformed> {};

TEST_P(MshMalformed, ThrowsInputErrorAtTheLine) {
  const Malformed& c = GetParam();
  std::string text = kQuadMesh;
  const size_t at = text.find(c.find);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, c.find.size(), c.replace);
  if (c.line_of == "<truncate>" || std::string(c.name).rfind("truncated", 0) == 0)
    text = text.substr(0, at + c.replace.size());
  const std::string path =
      write_file(fresh_dir(std::string("msh_bad_") + c.name) + "/bad.msh", text);
  try {
    read_msh(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, path);
    const int line = c.line_of == "<truncate>"
                         ? 1 + static_cast<int>(std::count(text.begin(), text.end(), '\n'))
                         : line_of(text, c.line_of);
    EXPECT_EQ(e.where().line, line) << e.what();
    EXPECT_THAT(e.what(), HasSubstr(c.message));
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, MshMalformed,
    ::testing::Values(
        Malformed{"version22", "4.1 0 8", "2.2 0 8", "2.2 0 8",
                  "unsupported MSH format version 2.2"},
        Malformed{"version40", "4.1 0 8", "4 0 8", "4 0 8", "fsci reads version 4.1"},
        Malformed{"data_size", "4.1 0 8", "4.1 0 4", "4.1 0 4", "data size 4"},
        Malformed{"element_type", "2 1 3 2", "2 1 7 2", "2 1 7 2",
                  "element type 7 is not supported"},
        Malformed{"missing_node", "8 20 30 60 50", "8 20 30 99 50", "8 20 30 99 50",
                  "element 8 references node 99, which is not in $Nodes"},
        Malformed{"short_element", "7 10 20 50 40", "7 10 20 50", "7 10 20 50",
                  "the line ends before node 4 of 4 of element 7 (quad4)"},
        Malformed{"long_element", "7 10 20 50 40", "7 10 20 50 40 30", "7 10 20 50 40 30",
                  "unexpected '30' after the 4 nodes of element 7"},
        Malformed{"bad_number", "1 1 0\n2 0 0", "1 1 0\n2 x 0", "2 x 0",
                  "expected a node coordinate (a number), got 'x'"},
        Malformed{"truncated_elements", "7 10 20 50 40\n8 20 30", "7 10 20 50 40\n8 20 30",
                  "<truncate>", "the line ends before node 3 of 4 of element 8"},
        Malformed{"truncated_block", "7 10 20 50 40\n8 20", "7 10 20 50 40\n8 20", "2 1 3 2",
                  "the number of elements in a block = 2 is more than the rest of the file"},
        Malformed{"truncated_section", "8 20 30 60 50\n", "8 20 30 60 50\n", "<truncate>",
                  "missing $EndElements"},
        Malformed{"unclosed_end", "$EndNodes", "$EndNode", "$EndNode",
                  "expected $EndNodes, got '$EndNode'"},
        Malformed{"node_count", "3 6 10 60", "3 7 10 60", "$Nodes",
                  "announces 7 nodes but the blocks hold 6"},
        Malformed{"duplicate_node", "40\n20\n50\n30", "40\n20\n50\n10", "$Nodes",
                  "node tag 10 appears twice"},
        Malformed{"mixed_groups", "1 0 0 0 2 1 0 1 1 3", "1 0 0 0 2 1 0 2 1 7 3", "2 1 3 2",
                  "belong to several physical groups"},
        Malformed{"not_msh", "$MeshFormat", "hello", "hello", "not a Gmsh mesh file"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(MshReader, NonPlanar2DMeshAndMissingFile) {
  const std::string dir = fresh_dir("msh_z");
  std::string text = kQuadMesh;
  text.replace(text.find("1 1 0\n2 0 0"), 11, "1 1 0.5\n2 0 0");
  try {
    read_msh(write_file(dir + "/z.msh", text));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("node 50 has z = 0.5"));
  }
  try {
    read_msh(dir + "/missing.msh");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, dir + "/missing.msh");
    EXPECT_THAT(e.what(), HasSubstr("cannot open mesh file"));
  }
}

#ifdef FSCI_HAVE_GMSH

struct GmshSession {
  GmshSession() {
    gmsh::initialize();
    gmsh::option::setNumber("General.Terminal", 0);
  }
  ~GmshSession() { gmsh::finalize(); }
};

TEST(MshReader, FsciNodeOrderingIsGmsh) {
  GmshSession gmsh_session;
  for (CellType t : all_cell_types) {
    std::string name;
    int dim = 0, order = 0, num_nodes = 0, num_primary = 0;
    std::vector<double> local;
    gmsh::model::mesh::getElementProperties(gmsh_element_type(t), name, dim, order, num_nodes,
                                            local, num_primary);
    ASSERT_EQ(num_nodes, cell_num_nodes(t)) << cell_name(t);
    ASSERT_EQ(dim, cell_dim(t)) << cell_name(t);
    const auto ref = cell_reference_nodes(t);
    for (int a = 0; a < num_nodes; ++a)
      for (int d = 0; d < dim; ++d)
        EXPECT_EQ(ref[3 * a + d], local[static_cast<size_t>(a * dim + d)])
            << cell_name(t) << " node " << a;
  }
}

// Shape function gradients on the reference cell, for the area check below.
void tri6_gradients(double xi, double eta, double dxi[6], double deta[6]) {
  const double l1 = 1 - xi - eta, l2 = xi, l3 = eta;
  const double gx[6] = {-(4 * l1 - 1), 4 * l2 - 1, 0, 4 * (l1 - l2), 4 * l3, -4 * l3};
  const double gy[6] = {-(4 * l1 - 1), 0, 4 * l3 - 1, -4 * l2, 4 * l2, 4 * (l1 - l3)};
  std::copy(gx, gx + 6, dxi);
  std::copy(gy, gy + 6, deta);
}

double lagrange(double s, double node) {  // 1D quadratic on {-1, 0, 1}
  if (node < -0.5) return 0.5 * s * (s - 1);
  if (node > 0.5) return 0.5 * s * (s + 1);
  return 1 - s * s;
}
double lagrange_d(double s, double node) {
  if (node < -0.5) return s - 0.5;
  if (node > 0.5) return s + 0.5;
  return -2 * s;
}

// Area of a block by a quadrature exact for the cell's Jacobian determinant (degree 2 for tri6,
// (3,3) for quad9).
double block_area(const Mesh& m, const CellBlock& b) {
  double area = 0;
  for (int c = 0; c < b.num_cells(); ++c) {
    const auto nodes = b.cell(c);
    auto add = [&](const double* dxi, const double* deta, int n, double w) {
      double j[2][2] = {{0, 0}, {0, 0}};
      for (int a = 0; a < n; ++a) {
        const double* x = m.node(nodes[a]);
        j[0][0] += dxi[a] * x[0];
        j[0][1] += deta[a] * x[0];
        j[1][0] += dxi[a] * x[1];
        j[1][1] += deta[a] * x[1];
      }
      area += w * (j[0][0] * j[1][1] - j[0][1] * j[1][0]);
    };
    if (b.type == CellType::tri6) {
      const double pts[3][2] = {{0.5, 0}, {0.5, 0.5}, {0, 0.5}};
      for (const auto& p : pts) {
        double dxi[6], deta[6];
        tri6_gradients(p[0], p[1], dxi, deta);
        add(dxi, deta, 6, 1.0 / 6.0);
      }
    } else if (b.type == CellType::quad9) {
      const double g[3] = {-std::sqrt(0.6), 0, std::sqrt(0.6)}, w[3] = {5. / 9, 8. / 9, 5. / 9};
      const auto ref = cell_reference_nodes(CellType::quad9);
      for (int p = 0; p < 3; ++p)
        for (int q = 0; q < 3; ++q) {
          double dxi[9], deta[9];
          for (int a = 0; a < 9; ++a) {
            dxi[a] = lagrange_d(g[p], ref[3 * a]) * lagrange(g[q], ref[3 * a + 1]);
            deta[a] = lagrange(g[p], ref[3 * a]) * lagrange_d(g[q], ref[3 * a + 1]);
          }
          add(dxi, deta, 9, w[p] * w[q]);
        }
    } else {
      ADD_FAILURE() << "unexpected cell type " << cell_name(b.type);
    }
  }
  return area;
}

// Area of the straight-sided cells through the same corner nodes.
double block_corner_area(const Mesh& m, const CellBlock& b) {
  double area = 0;
  const int nv = cell_num_vertices(b.type);
  for (int c = 0; c < b.num_cells(); ++c) {
    const auto nodes = b.cell(c);
    for (int a = 0; a < nv; ++a) {
      const double* p = m.node(nodes[a]);
      const double* q = m.node(nodes[(a + 1) % nv]);
      area += 0.5 * (p[0] * q[1] - q[0] * p[1]);
    }
  }
  return area;
}

// The unit square [0,1]^2 with a hole of radius r (triangles) next to [1,2] x [0,1] (quads),
// both in physical surface "fluid"; curve groups "inlet" (x = 0) and "hole", point "origin".
void plate_with_hole(double r, double h) {
  namespace geo = gmsh::model::geo;
  gmsh::model::add("plate");
  const int p1 = geo::addPoint(0, 0, 0, h), p2 = geo::addPoint(1, 0, 0, h);
  const int p3 = geo::addPoint(1, 1, 0, h), p4 = geo::addPoint(0, 1, 0, h);
  const int p5 = geo::addPoint(2, 0, 0, h), p6 = geo::addPoint(2, 1, 0, h);
  const int pc = geo::addPoint(0.5, 0.5, 0, h);
  const int q[4] = {geo::addPoint(0.5 + r, 0.5, 0, h), geo::addPoint(0.5, 0.5 + r, 0, h),
                    geo::addPoint(0.5 - r, 0.5, 0, h), geo::addPoint(0.5, 0.5 - r, 0, h)};
  const int l1 = geo::addLine(p1, p2), l2 = geo::addLine(p2, p3), l3 = geo::addLine(p3, p4);
  const int l4 = geo::addLine(p4, p1), l5 = geo::addLine(p2, p5), l6 = geo::addLine(p5, p6);
  const int l7 = geo::addLine(p6, p3);
  std::vector<int> arcs;
  for (int k = 0; k < 4; ++k) arcs.push_back(geo::addCircleArc(q[k], pc, q[(k + 1) % 4]));
  const int outer = geo::addCurveLoop({l1, l2, l3, l4});
  const int hole = geo::addCurveLoop(arcs);
  const int s1 = geo::addPlaneSurface({outer, hole});
  const int right = geo::addCurveLoop({l5, l6, l7, -l2});
  const int s2 = geo::addPlaneSurface({right});
  geo::synchronize();
  const int n = static_cast<int>(std::lround(1 / h)) + 1;
  for (int l : {l2, l5, l6, l7}) gmsh::model::mesh::setTransfiniteCurve(l, n);
  gmsh::model::mesh::setTransfiniteSurface(s2);
  gmsh::model::mesh::setRecombine(2, s2);
  gmsh::model::setPhysicalName(2, gmsh::model::addPhysicalGroup(2, {s1, s2}, 1), "fluid");
  gmsh::model::setPhysicalName(1, gmsh::model::addPhysicalGroup(1, {l4}, 2), "inlet");
  gmsh::model::setPhysicalName(1, gmsh::model::addPhysicalGroup(1, arcs, 3), "hole");
  gmsh::model::setPhysicalName(0, gmsh::model::addPhysicalGroup(0, {p1}, 4), "origin");
  gmsh::model::addPhysicalGroup(1, {l6}, 7);  // unnamed
  gmsh::model::mesh::generate(2);
  gmsh::model::mesh::setOrder(2);
}

TEST(MshReader, GmshBinaryAndAsciiSecondOrder2D) {
  const std::string dir = fresh_dir("msh_gmsh_2d");
  const double r = 0.25, h = 0.05;
  size_t gmsh_nodes = 0, gmsh_tri6 = 0, gmsh_quad9 = 0, gmsh_hole = 0;
  std::vector<std::size_t> tags;
  std::vector<double> gmsh_xyz;
  {
    GmshSession gmsh_session;
    plate_with_hole(r, h);
    // Gmsh 4.8's C++ API does not shrink output vectors that are too long: fresh ones each call.
    auto elements = [](int type, int tag, std::vector<std::size_t>* nodes) {
      std::vector<std::size_t> e, en;
      gmsh::model::mesh::getElementsByType(type, e, en, tag);
      if (nodes) *nodes = en;
      return e.size();
    };
    // The nodes of the cells: Gmsh also has a node at the arc centre, which no element uses.
    std::vector<std::size_t> en;
    gmsh_tri6 = elements(9, -1, &en);
    std::set<std::size_t> used(en.begin(), en.end());
    gmsh_quad9 = elements(10, -1, &en);
    used.insert(en.begin(), en.end());
    gmsh_nodes = used.size();
    for (std::size_t t : used) {
      std::vector<double> xyz, param;
      gmsh::model::mesh::getNode(t, xyz, param);
      tags.push_back(t);
      gmsh_xyz.insert(gmsh_xyz.end(), xyz.begin(), xyz.end());
    }
    std::vector<int> hole_curves;
    gmsh::model::getEntitiesForPhysicalGroup(1, 3, hole_curves);
    for (int c : hole_curves) gmsh_hole += elements(8, c, nullptr);
    gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
    gmsh::option::setNumber("Mesh.Binary", 1);
    gmsh::write(dir + "/plate_bin.msh");
    gmsh::option::setNumber("Mesh.Binary", 0);
    gmsh::write(dir + "/plate_ascii.msh");
  }
  ASSERT_GT(gmsh_tri6, 0u);
  ASSERT_GT(gmsh_quad9, 0u);

  const Mesh m = read_msh(dir + "/plate_bin.msh");
  EXPECT_EQ(m.dim, 2);
  ASSERT_EQ(static_cast<size_t>(m.num_nodes()), gmsh_nodes);
  // Node k is the k-th smallest Gmsh tag.
  std::vector<size_t> order(tags.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return tags[a] < tags[b]; });
  for (size_t k = 0; k < order.size(); ++k)
    for (int d = 0; d < 3; ++d)
      ASSERT_EQ(m.coords[3 * k + d], gmsh_xyz[3 * order[k] + d]) << "node " << k;

  ASSERT_EQ(m.blocks.size(), 2u);
  EXPECT_EQ(m.blocks[0].name, "fluid");
  EXPECT_EQ(m.blocks[0].type, CellType::tri6);
  EXPECT_EQ(static_cast<size_t>(m.blocks[0].num_cells()), gmsh_tri6);
  EXPECT_EQ(m.blocks[1].name, "fluid_quad9");
  EXPECT_EQ(m.blocks[1].type, CellType::quad9);
  EXPECT_EQ(static_cast<size_t>(m.blocks[1].num_cells()), gmsh_quad9);
  EXPECT_EQ(m.face_set_names(), "faces7, hole, inlet");
  EXPECT_EQ(m.node_set_names(), "origin");
  ASSERT_EQ(m.node_sets.at("origin").size(), 1u);
  const double* o = m.node(m.node_sets.at("origin")[0]);
  EXPECT_EQ(o[0], 0.0);
  EXPECT_EQ(o[1], 0.0);

  // The hole: every node (mid-edge ones too) lies on the circle; normals point into the hole.
  const CellBlock& hole = m.face_sets.at("hole");
  EXPECT_EQ(hole.type, CellType::line3);
  EXPECT_EQ(static_cast<size_t>(hole.num_cells()), gmsh_hole);
  ASSERT_TRUE(hole.has_parents());
  for (int f = 0; f < hole.num_cells(); ++f) {
    const auto nodes = hole.cell(f);
    for (int n : nodes) EXPECT_NEAR(std::hypot(m.node(n)[0] - 0.5, m.node(n)[1] - 0.5), r, 1e-12);
    const double* a = m.node(nodes[0]);
    const double* b = m.node(nodes[1]);
    const double nx = b[1] - a[1], ny = -(b[0] - a[0]);
    EXPECT_GT(nx * (0.5 - a[0]) + ny * (0.5 - a[1]), 0.0) << "face " << f;
    EXPECT_EQ(hole.parent_block[f], 0);
  }
  const CellBlock& inlet = m.face_sets.at("inlet");
  ASSERT_TRUE(inlet.has_parents());
  for (int n : inlet.connectivity) EXPECT_EQ(m.node(n)[0], 0.0);

  // Area 2 - pi r^2. The quadratic cells follow the circle to O(h^4); straight cells through
  // the same corners miss it by ~ 2 pi^3 r^2 / (3 N^2) for N segments (1.26e-3 here). Measured
  // with Gmsh 4.8: quadratic error 6.1e-7, ratio 4.8e-4; misplaced mid-edge nodes would not
  // pass the bound of 2e-3.
  const double exact = 2.0 - std::numbers::pi * r * r;
  const double area = block_area(m, m.blocks[0]) + block_area(m, m.blocks[1]);
  const double straight = block_corner_area(m, m.blocks[0]) + block_corner_area(m, m.blocks[1]);
  EXPECT_GT(std::abs(straight - exact), 1e-4);
  EXPECT_LT(std::abs(area - exact), 2e-3 * std::abs(straight - exact))
      << "area " << area << " straight " << straight << " exact " << exact;
  // Straight-sided quads: exact up to the round-off of summing 400 cells.
  EXPECT_NEAR(block_area(m, m.blocks[1]), 1.0, 1e-12);

  // The ASCII file of the same mesh reads the same (coordinates written with 16 digits).
  const Mesh a = read_msh(dir + "/plate_ascii.msh");
  ASSERT_EQ(a.num_nodes(), m.num_nodes());
  for (size_t i = 0; i < m.coords.size(); ++i) EXPECT_NEAR(a.coords[i], m.coords[i], 1e-15);
  ASSERT_EQ(a.blocks.size(), m.blocks.size());
  for (size_t b = 0; b < m.blocks.size(); ++b)
    EXPECT_EQ(a.blocks[b].connectivity, m.blocks[b].connectivity);
  for (const auto& [name, fs_] : m.face_sets) {
    EXPECT_EQ(a.face_sets.at(name).connectivity, fs_.connectivity) << name;
    EXPECT_EQ(a.face_sets.at(name).parent_cell, fs_.parent_cell) << name;
  }
  EXPECT_EQ(a.node_sets, m.node_sets);
}

TEST(MshReader, GmshBinaryHex27WithFaceSet) {
  const std::string dir = fresh_dir("msh_gmsh_3d");
  {
    GmshSession gmsh_session;
    namespace geo = gmsh::model::geo;
    gmsh::model::add("box");
    const int p = geo::addPoint(0, 0, 0);
    std::vector<std::pair<int, int>> out;
    geo::extrude({{0, p}}, 1, 0, 0, out, {2}, {}, true);
    const int line = out[1].second;
    geo::extrude({{1, line}}, 0, 1, 0, out, {2}, {}, true);
    const int bottom = out[1].second;
    geo::extrude({{2, bottom}}, 0, 0, 1, out, {2}, {}, true);
    const int volume = out[1].second;
    geo::synchronize();
    gmsh::model::setPhysicalName(3, gmsh::model::addPhysicalGroup(3, {volume}, 1), "solid");
    gmsh::model::setPhysicalName(2, gmsh::model::addPhysicalGroup(2, {bottom}, 2), "bottom");
    gmsh::model::mesh::generate(3);
    gmsh::model::mesh::setOrder(2);
    gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
    gmsh::option::setNumber("Mesh.Binary", 1);
    gmsh::write(dir + "/box.msh");
  }
  const Mesh m = read_msh(dir + "/box.msh");
  EXPECT_EQ(m.dim, 3);
  EXPECT_EQ(m.num_nodes(), 125);
  ASSERT_EQ(m.blocks.size(), 1u);
  EXPECT_EQ(m.blocks[0].name, "solid");
  EXPECT_EQ(m.blocks[0].type, CellType::hex27);
  EXPECT_EQ(m.blocks[0].num_cells(), 8);
  const CellBlock& bottom = m.face_sets.at("bottom");
  EXPECT_EQ(bottom.type, CellType::quad9);
  EXPECT_EQ(bottom.num_cells(), 4);
  ASSERT_TRUE(bottom.has_parents());
  for (int f = 0; f < bottom.num_cells(); ++f) {
    const auto n = bottom.cell(f);
    for (int i : n) EXPECT_EQ(m.node(i)[2], 0.0);
    // Outward (right-hand) normal of the face as its parent sees it: -z.
    const double* a = m.node(n[0]);
    const double* b = m.node(n[1]);
    const double* d = m.node(n[3]);
    const double ux = b[0] - a[0], uy = b[1] - a[1], vx = d[0] - a[0], vy = d[1] - a[1];
    EXPECT_LT(ux * vy - uy * vx, 0.0) << "face " << f;
    // The face's nodes are its parent cell's face nodes, in the parent's order.
    const auto cell = m.blocks[0].cell(bottom.parent_cell[f]);
    const auto local = cell_face_nodes(CellType::hex27, bottom.parent_face[f]);
    for (size_t k = 0; k < local.size(); ++k) EXPECT_EQ(n[k], cell[local[k]]);
  }

  // The binary file cut anywhere gives InputError (with the byte offset), never a crash.
  std::ifstream in(dir + "/box.msh", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t end = bytes.rfind("$EndElements");
  ASSERT_NE(end, std::string::npos);
  for (int k = 1; k <= 20; ++k) {
    const std::string cut = dir + "/cut.msh";
    write_file(cut, bytes.substr(0, end * k / 21));
    try {
      read_msh(cut);
      ADD_FAILURE() << "no error for the file cut at " << end * k / 21;
    } catch (const InputError& e) {
      EXPECT_EQ(e.where().file, cut);
    }
  }
}

#endif  // FSCI_HAVE_GMSH

}  // namespace
}  // namespace fsci::core
