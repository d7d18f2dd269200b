// XdmfWriter: the .xdmf is well-formed XDMF 3 whose every DataItem names an array of the .h5
// with the stated shape; field values round trip (2D vectors padded to 3, 2x2 tensors to 3x3);
// quadratic cells are written in VTK's node order (checked against VTK's reference
// coordinates); mixed blocks give a Mixed topology; resume keeps earlier steps only; a
// topology change writes a new grid.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numeric>
#include <sstream>

#include "core/io/Hdf5File.hpp"
#include "core/io/XdmfWriter.hpp"

#include "support/TestFiles.hpp"

namespace fsci::core {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

std::string fresh_dir(const std::string& name) {
  return test::scratch_dir("io/" + name).string();
}

// ---- a minimal XML reader for what XdmfWriter writes; throws on malformed input -------------
struct Xml {
  std::string name;
  std::map<std::string, std::string> attrs;
  std::string text;
  std::vector<Xml> children;
  std::vector<const Xml*> all(const std::string& n) const {
    std::vector<const Xml*> out;
    for (const auto& c : children)
      if (c.name == n) out.push_back(&c);
    return out;
  }
};

class XmlParser {
 public:
  explicit XmlParser(std::string s) : s_(std::move(s)) {}
  Xml parse() {
    skip_ws();
    if (s_.compare(p_, 5, "<?xml") == 0) {
      p_ = s_.find("?>", p_);
      if (p_ == std::string::npos) throw std::runtime_error("unterminated XML declaration");
      p_ += 2;
    }
    skip_ws();
    Xml root = element();
    skip_ws();
    if (p_ != s_.size()) throw std::runtime_error("content after the root element");
    return root;
  }

 private:
  std::string s_;
  size_t p_ = 0;
  void skip_ws() {
    while (p_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[p_]))) ++p_;
  }
  void expect(char c) {
    if (p_ >= s_.size() || s_[p_] != c)
      throw std::runtime_error(std::string("expected '") + c + "' at offset " + std::to_string(p_));
    ++p_;
  }
  std::string name() {
    const size_t b = p_;
    while (p_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[p_])) || s_[p_] == '_' ||
                              s_[p_] == ':' || s_[p_] == '-'))
      ++p_;
    if (p_ == b) throw std::runtime_error("expected a name at offset " + std::to_string(b));
    return s_.substr(b, p_ - b);
  }
  Xml element() {
    Xml e;
    expect('<');
    e.name = name();
    while (true) {
      skip_ws();
      if (s_.compare(p_, 2, "/>") == 0) {
        p_ += 2;
        return e;
      }
      if (p_ < s_.size() && s_[p_] == '>') {
        ++p_;
        break;
      }
      const std::string key = name();
      expect('=');
      expect('"');
      const size_t close = s_.find('"', p_);
      if (close == std::string::npos) throw std::runtime_error("unterminated attribute");
      if (!e.attrs.emplace(key, s_.substr(p_, close - p_)).second)
        throw std::runtime_error("duplicate attribute " + key);
      p_ = close + 1;
    }
    while (true) {
      const size_t lt = s_.find('<', p_);
      if (lt == std::string::npos) throw std::runtime_error("unclosed <" + e.name + ">");
      e.text += s_.substr(p_, lt - p_);
      p_ = lt;
      if (s_.compare(p_, 2, "</") == 0) {
        p_ += 2;
        if (name() != e.name) throw std::runtime_error("mismatched </...> for <" + e.name + ">");
        skip_ws();
        expect('>');
        return e;
      }
      e.children.push_back(element());
    }
  }
};

// Every DataItem: "<file>.h5:/path" exists with the shape of its Dimensions.
void check_data_items(const Xml& e, const std::string& dir, const std::string& h5_name,
                      int* count) {
  if (e.name == "DataItem") {
    ++*count;
    EXPECT_EQ(e.attrs.at("Format"), "HDF");
    const std::string& ref = e.text;
    ASSERT_EQ(ref.rfind(h5_name + ":", 0), 0u) << ref;
    const std::string path = ref.substr(h5_name.size() + 1);
    Hdf5File h5(dir + "/" + h5_name, Hdf5File::Mode::read);
    int64_t rows = 0, cols = 0;
    if (e.attrs.at("NumberType") == "Int") {
      EXPECT_EQ(e.attrs.at("Precision"), "4");
      h5.read_ints(path, &rows, &cols);
    } else {
      EXPECT_EQ(e.attrs.at("NumberType"), "Float");
      EXPECT_EQ(e.attrs.at("Precision"), "8");
      h5.read_doubles(path, &rows, &cols);
    }
    const std::string dims =
        cols == 1 ? std::to_string(rows) : std::to_string(rows) + " " + std::to_string(cols);
    EXPECT_EQ(e.attrs.at("Dimensions"), dims) << path;
  }
  for (const auto& c : e.children) check_data_items(c, dir, h5_name, count);
}

// ---- meshes ---------------------------------------------------------------------------------

// nx x ny squares of side 1, each split into two tri6 along its diagonal.
Mesh tri6_mesh(int nx, int ny) {
  Mesh m;
  m.dim = 2;
  const int lx = 2 * nx + 1, ly = 2 * ny + 1;
  for (int j = 0; j < ly; ++j)
    for (int i = 0; i < lx; ++i) m.add_node(0.5 * i, 0.5 * j);
  auto id = [&](int i, int j) { return j * lx + i; };
  CellBlock b;
  b.name = "fluid";
  b.type = CellType::tri6;
  const auto ref = cell_reference_nodes(CellType::tri6);
  for (int cj = 0; cj < ny; ++cj)
    for (int ci = 0; ci < nx; ++ci) {
      // Corners in lattice units: (0,0) (2,0) (2,2) and (0,0) (2,2) (0,2).
      const int tris[2][3][2] = {{{0, 0}, {2, 0}, {2, 2}}, {{0, 0}, {2, 2}, {0, 2}}};
      for (const auto& t : tris)
        for (int a = 0; a < 6; ++a) {
          const double xi = ref[3 * a], eta = ref[3 * a + 1];
          const double px = t[0][0] + xi * (t[1][0] - t[0][0]) + eta * (t[2][0] - t[0][0]);
          const double py = t[0][1] + xi * (t[1][1] - t[0][1]) + eta * (t[2][1] - t[0][1]);
          b.connectivity.push_back(
              id(2 * ci + static_cast<int>(px), 2 * cj + static_cast<int>(py)));
        }
    }
  m.blocks.push_back(std::move(b));
  return m;
}

// nx x ny x nz unit cubes of a hexahedral type on a lattice of spacing 1/2; hex8/hex20 cells
// use the first 8/20 reference nodes (fsci's ordering).
Mesh hex_mesh(CellType type, int nx, int ny, int nz) {
  Mesh m;
  m.dim = 3;
  const int lx = 2 * nx + 1, ly = 2 * ny + 1, lz = 2 * nz + 1;
  for (int k = 0; k < lz; ++k)
    for (int j = 0; j < ly; ++j)
      for (int i = 0; i < lx; ++i) m.add_node(0.5 * i, 0.5 * j, 0.5 * k);
  CellBlock b;
  b.name = "solid";
  b.type = type;
  const auto ref = cell_reference_nodes(type);
  for (int ck = 0; ck < nz; ++ck)
    for (int cj = 0; cj < ny; ++cj)
      for (int ci = 0; ci < nx; ++ci)
        for (int a = 0; a < cell_num_nodes(type); ++a) {
          const int i = 2 * ci + static_cast<int>(ref[3 * a] + 1);
          const int j = 2 * cj + static_cast<int>(ref[3 * a + 1] + 1);
          const int k = 2 * ck + static_cast<int>(ref[3 * a + 2] + 1);
          b.connectivity.push_back((k * ly + j) * lx + i);
        }
  m.blocks.push_back(std::move(b));
  return m;
}

// One cell whose nodes sit at fsci's reference coordinates.
Mesh reference_cell(CellType type) {
  Mesh m;
  m.dim = cell_dim(type);
  const auto ref = cell_reference_nodes(type);
  CellBlock b;
  b.name = "cell";
  b.type = type;
  for (int a = 0; a < cell_num_nodes(type); ++a) {
    m.add_node(ref[3 * a], ref[3 * a + 1], ref[3 * a + 2]);
    b.connectivity.push_back(a);
  }
  m.blocks.push_back(std::move(b));
  return m;
}

// VTK's parametric coordinates (all on [0,1]) of its quadratic cells, in VTK's node order.
// Source: VTK Common/DataModel, the pcoords tables and header comments of vtkQuadraticTriangle,
// vtkQuadraticQuad, vtkBiQuadraticQuad, vtkQuadraticTetra, vtkQuadraticHexahedron and
// vtkTriQuadraticHexahedron (face centres of the latter: x=0, x=1, y=0, y=1, z=0, z=1).
std::vector<std::array<double, 3>> vtk_pcoords(CellType t) {
  const std::vector<std::array<double, 3>> hex_corners = {
      {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const std::vector<std::array<double, 3>> hex_edges = {
      {.5, 0, 0}, {1, .5, 0}, {.5, 1, 0}, {0, .5, 0}, {.5, 0, 1}, {1, .5, 1},
      {.5, 1, 1}, {0, .5, 1}, {0, 0, .5}, {1, 0, .5}, {1, 1, .5}, {0, 1, .5}};
  const std::vector<std::array<double, 3>> hex_faces = {
      {0, .5, .5}, {1, .5, .5}, {.5, 0, .5}, {.5, 1, .5}, {.5, .5, 0}, {.5, .5, 1}, {.5, .5, .5}};
  std::vector<std::array<double, 3>> p;
  switch (t) {
    case CellType::tri6:
      return {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {.5, 0, 0}, {.5, .5, 0}, {0, .5, 0}};
    case CellType::quad8:
    case CellType::quad9:
      p = {{0, 0, 0},  {1, 0, 0},  {1, 1, 0},  {0, 1, 0},
           {.5, 0, 0}, {1, .5, 0}, {.5, 1, 0}, {0, .5, 0}};
      if (t == CellType::quad9) p.push_back({.5, .5, 0});
      return p;
    case CellType::tet10:
      return {{0, 0, 0},   {1, 0, 0},  {0, 1, 0},  {0, 0, 1},   {.5, 0, 0},
              {.5, .5, 0}, {0, .5, 0}, {0, 0, .5}, {.5, 0, .5}, {0, .5, .5}};
    case CellType::hex20:
    case CellType::hex27:
      p = hex_corners;
      p.insert(p.end(), hex_edges.begin(), hex_edges.end());
      if (t == CellType::hex27) p.insert(p.end(), hex_faces.begin(), hex_faces.end());
      return p;
    default:
      return {};
  }
}

class XdmfNodeOrder : public ::testing::TestWithParam<CellType> {};

TEST_P(XdmfNodeOrder, MatchesVtkReferenceCoordinates) {
  const CellType t = GetParam();
  const std::string dir = fresh_dir(std::string("xdmf_order_") + std::string(cell_name(t)));
  const Mesh m = reference_cell(t);
  { XdmfWriter w(dir, "cell", m); }
  Hdf5File h5(dir + "/cell.h5", Hdf5File::Mode::read);
  int64_t rows = 0, cols = 0;
  const std::vector<int> topo = h5.read_ints("/mesh/topology", &rows, &cols);
  ASSERT_EQ(rows, 1);
  ASSERT_EQ(cols, cell_num_nodes(t));
  std::vector<int> sorted = topo;
  std::sort(sorted.begin(), sorted.end());
  std::vector<int> iota(topo.size());
  std::iota(iota.begin(), iota.end(), 0);
  EXPECT_EQ(sorted, iota) << "not a permutation";
  const auto vtk = vtk_pcoords(t);
  ASSERT_EQ(vtk.size(), topo.size());
  const bool unit = is_simplex(t);  // fsci simplices live on [0,1], the others on [-1,1]
  for (size_t i = 0; i < vtk.size(); ++i)
    for (int d = 0; d < cell_dim(t); ++d) {
      const double expected = unit ? vtk[i][d] : 2 * vtk[i][d] - 1;
      EXPECT_EQ(m.node(topo[i])[d], expected) << cell_name(t) << " VTK node " << i << " axis " << d;
    }
}

INSTANTIATE_TEST_SUITE_P(QuadraticCells, XdmfNodeOrder,
                         ::testing::Values(CellType::tri6, CellType::quad8, CellType::quad9,
                                           CellType::tet10, CellType::hex20, CellType::hex27),
                         [](const auto& info) { return std::string(cell_name(info.param)); });

TEST(XdmfWriter, Tri6SeriesIsValidAndRoundTrips) {
  const std::string dir = fresh_dir("xdmf_tri6");
  const Mesh m = tri6_mesh(2, 1);
  const int nn = m.num_nodes(), nc = m.num_cells();
  ASSERT_EQ(nn, 15);
  ASSERT_EQ(nc, 4);
  auto disp = [&](double t) {
    OutputField f{"displacement", 2, {}};
    for (int i = 0; i < nn; ++i) {
      f.data.push_back(t * m.node(i)[0]);
      f.data.push_back(-t * m.node(i)[1] / 3.0);
    }
    return f;
  };
  auto pressure = [&](double t) {
    OutputField f{"pressure", 1, {}};
    for (int i = 0; i < nn; ++i) f.data.push_back(t + i);
    return f;
  };
  auto stress = [&](double t) {  // 2x2 per cell
    OutputField f{"stress", 4, {}};
    for (int c = 0; c < nc; ++c)
      for (int k = 0; k < 4; ++k) f.data.push_back(t * (10 * c + k + 1));
    return f;
  };
  const std::vector<double> times = {0.0, 0.1, 0.30000000000000004};
  {
    XdmfWriter w(dir, "fluid", m);
    for (double t : times) {
      w.write_step(t, {disp(t), pressure(t)}, {stress(t)});
      // Valid after every step: the XML already lists the step.
      EXPECT_EQ(XmlParser(test::read_text(w.xdmf_path()))
                    .parse()
                    .children.at(0)
                    .children.at(0)
                    .children.size(),
                static_cast<size_t>(w.num_steps()));
    }
    EXPECT_EQ(w.num_steps(), 3);
    EXPECT_EQ(w.xdmf_path(), dir + "/fluid.xdmf");
    EXPECT_EQ(w.h5_path(), dir + "/fluid.h5");
    EXPECT_THROW(w.write_step(0.2, {disp(0.2)}), std::invalid_argument);  // time goes back
    EXPECT_THROW(w.write_step(1.0, {OutputField{"p", 1, {1.0}}}), std::invalid_argument);
    EXPECT_THROW(w.write_step(1.0, {OutputField{"p", 5, std::vector<double>(5 * nn)}}),
                 std::invalid_argument);
  }
  ASSERT_TRUE(fs::exists(dir + "/fluid.xdmf"));
  ASSERT_TRUE(fs::exists(dir + "/fluid.h5"));
  EXPECT_FALSE(fs::exists(dir + "/fluid.xdmf.tmp"));

  const Xml root = XmlParser(test::read_text(dir + "/fluid.xdmf")).parse();
  EXPECT_EQ(root.name, "Xdmf");
  EXPECT_EQ(root.attrs.at("Version"), "3.0");
  const Xml& series = root.children.at(0).children.at(0);
  EXPECT_EQ(root.children.at(0).name, "Domain");
  EXPECT_EQ(series.attrs.at("GridType"), "Collection");
  EXPECT_EQ(series.attrs.at("CollectionType"), "Temporal");
  const auto grids = series.all("Grid");
  ASSERT_EQ(grids.size(), 3u);
  for (size_t k = 0; k < grids.size(); ++k) {
    const Xml& g = *grids[k];
    EXPECT_EQ(g.attrs.at("GridType"), "Uniform");
    EXPECT_EQ(std::stod(g.all("Time").at(0)->attrs.at("Value")), times[k]);  // 17 digits
    const Xml& topo = *g.all("Topology").at(0);
    EXPECT_EQ(topo.attrs.at("TopologyType"), "Triangle_6");
    EXPECT_EQ(topo.attrs.at("NumberOfElements"), "4");
    EXPECT_EQ(g.all("Geometry").at(0)->attrs.at("GeometryType"), "XYZ");
    const auto attrs = g.all("Attribute");
    ASSERT_EQ(attrs.size(), 3u);
    EXPECT_EQ(attrs[0]->attrs.at("Name"), "displacement");
    EXPECT_EQ(attrs[0]->attrs.at("AttributeType"), "Vector");
    EXPECT_EQ(attrs[0]->attrs.at("Center"), "Node");
    EXPECT_EQ(attrs[1]->attrs.at("AttributeType"), "Scalar");
    EXPECT_EQ(attrs[2]->attrs.at("Name"), "stress");
    EXPECT_EQ(attrs[2]->attrs.at("AttributeType"), "Tensor");
    EXPECT_EQ(attrs[2]->attrs.at("Center"), "Cell");
    char step[64];
    std::snprintf(step, sizeof step, "fluid.h5:/step_%06zu/displacement", k);
    EXPECT_EQ(attrs[0]->children.at(0).text, step);
  }
  int items = 0;
  check_data_items(root, dir, "fluid.h5", &items);
  EXPECT_EQ(items, 3 * 5);

  Hdf5File h5(dir + "/fluid.h5", Hdf5File::Mode::read);
  int64_t rows = 0, cols = 0;
  EXPECT_EQ(h5.read_doubles("/mesh/geometry", &rows, &cols), m.coords);
  EXPECT_EQ(rows, nn);
  EXPECT_EQ(cols, 3);
  EXPECT_EQ(h5.read_ints("/mesh/topology"), m.blocks[0].connectivity);  // tri6: same order
  for (size_t k = 0; k < times.size(); ++k) {
    char g[32];
    std::snprintf(g, sizeof g, "/step_%06zu", k);
    const std::string s = g;
    const double t = times[k];
    EXPECT_EQ(h5.read_attribute_double(s, "time"), t);
    const std::vector<double> u = h5.read_doubles(s + "/displacement", &rows, &cols);
    ASSERT_EQ(rows, nn);
    ASSERT_EQ(cols, 3);
    const OutputField d = disp(t);
    for (int i = 0; i < nn; ++i) {
      EXPECT_EQ(u[3 * i], d.data[2 * i]);
      EXPECT_EQ(u[3 * i + 1], d.data[2 * i + 1]);
      EXPECT_EQ(u[3 * i + 2], 0.0);
    }
    EXPECT_EQ(h5.read_doubles(s + "/pressure"), pressure(t).data);
    const std::vector<double> sig = h5.read_doubles(s + "/stress", &rows, &cols);
    ASSERT_EQ(rows, nc);
    ASSERT_EQ(cols, 9);
    const OutputField st = stress(t);
    for (int c = 0; c < nc; ++c) {
      const double* in = st.data.data() + 4 * c;
      const double expected[9] = {in[0], in[1], 0, in[2], in[3], 0, 0, 0, 0};
      for (int q = 0; q < 9; ++q) EXPECT_EQ(sig[9 * c + q], expected[q]);
    }
  }
}

TEST(XdmfWriter, Hex27MeshInVtkOrderAndTensorData) {
  const std::string dir = fresh_dir("xdmf_hex27");
  const Mesh m = hex_mesh(CellType::hex27, 2, 1, 1);
  const int nn = m.num_nodes(), nc = m.num_cells();
  ASSERT_EQ(nn, 5 * 3 * 3);
  OutputField u{"displacement", 3, {}}, sigma{"stress", 9, {}};
  for (int i = 0; i < nn; ++i)
    for (int d = 0; d < 3; ++d) u.data.push_back(m.node(i)[d] * (d + 1));
  for (int c = 0; c < nc; ++c)
    for (int q = 0; q < 9; ++q) sigma.data.push_back(c + 0.125 * q);
  {
    XdmfWriter w(dir, "solid", m);
    w.write_step(1.5, {u}, {sigma});
  }
  const Xml root = XmlParser(test::read_text(dir + "/solid.xdmf")).parse();
  const Xml& g = root.children.at(0).children.at(0).children.at(0);
  EXPECT_EQ(g.all("Topology").at(0)->attrs.at("TopologyType"), "Hexahedron_27");
  EXPECT_EQ(g.all("Topology").at(0)->attrs.at("NodesPerElement"), "27");
  int items = 0;
  check_data_items(root, dir, "solid.h5", &items);
  EXPECT_EQ(items, 4);

  Hdf5File h5(dir + "/solid.h5", Hdf5File::Mode::read);
  int64_t rows = 0, cols = 0;
  const std::vector<int> topo = h5.read_ints("/mesh/topology", &rows, &cols);
  ASSERT_EQ(rows, nc);
  ASSERT_EQ(cols, 27);
  const auto vtk = vtk_pcoords(CellType::hex27);
  for (int c = 0; c < nc; ++c) {
    // Cell c spans [c, c+1] x [0,1] x [0,1]; VTK node i sits at its origin + pcoords.
    std::vector<int> row(topo.begin() + 27 * c, topo.begin() + 27 * (c + 1));
    std::vector<int> cell(m.blocks[0].cell(c).begin(), m.blocks[0].cell(c).end());
    std::sort(row.begin(), row.end());
    std::sort(cell.begin(), cell.end());
    EXPECT_EQ(row, cell) << "cell " << c << " is not a permutation of its nodes";
    for (int i = 0; i < 27; ++i) {
      const double* x = m.node(topo[27 * c + i]);
      EXPECT_EQ(x[0], c + vtk[i][0]);
      EXPECT_EQ(x[1], vtk[i][1]);
      EXPECT_EQ(x[2], vtk[i][2]);
    }
  }
  EXPECT_EQ(h5.read_doubles("/step_000000/displacement"), u.data);
  EXPECT_EQ(h5.read_doubles("/step_000000/stress", &rows, &cols), sigma.data);
  EXPECT_EQ(cols, 9);
}

TEST(XdmfWriter, MixedBlocksGiveMixedTopology) {
  const std::string dir = fresh_dir("xdmf_mixed");
  Mesh m;
  m.dim = 2;
  for (double y : {0.0, 1.0})
    for (double x : {0.0, 1.0, 2.0}) m.add_node(x, y);
  m.blocks.push_back(CellBlock{"quads", CellType::quad4, {0, 1, 4, 3}, {}, {}, {}});
  m.blocks.push_back(CellBlock{"tris", CellType::tri3, {1, 2, 5, 1, 5, 4}, {}, {}, {}});
  {
    XdmfWriter w(dir, "mixed", m);
    w.write_step(0.0, {}, {OutputField{"block", 1, {0, 1, 1}}});
  }
  const Xml root = XmlParser(test::read_text(dir + "/mixed.xdmf")).parse();
  const Xml& topo = *root.children.at(0).children.at(0).children.at(0).all("Topology").at(0);
  EXPECT_EQ(topo.attrs.at("TopologyType"), "Mixed");
  EXPECT_EQ(topo.attrs.at("NumberOfElements"), "3");
  int items = 0;
  check_data_items(root, dir, "mixed.h5", &items);
  EXPECT_EQ(items, 3);
  Hdf5File h5(dir + "/mixed.h5", Hdf5File::Mode::read);
  // XDMF type ids: Quadrilateral 5, Triangle 4.
  EXPECT_EQ(h5.read_ints("/mesh/topology"),
            (std::vector<int>{5, 0, 1, 4, 3, 4, 1, 2, 5, 4, 1, 5, 4}));
  EXPECT_EQ(h5.read_doubles("/step_000000/block"), (std::vector<double>{0, 1, 1}));
}

TEST(XdmfWriter, ResumeKeepsEarlierStepsAndDropsLaterOnes) {
  const std::string dir = fresh_dir("xdmf_resume");
  const Mesh m = tri6_mesh(1, 1);
  const int nn = m.num_nodes();
  auto field = [&](double v) { return OutputField{"p", 1, std::vector<double>(nn, v)}; };
  {
    XdmfWriter w(dir, "fluid", m);
    for (int k = 1; k <= 4; ++k) w.write_step(0.1 * k, {field(k)}, {OutputField{"c", 1, {1, 2}}});
  }
  {
    XdmfWriter w(dir, "fluid", m, /*resume_until_time=*/0.2);
    EXPECT_EQ(w.num_steps(), 2);
    {
      const Xml root = XmlParser(test::read_text(w.xdmf_path())).parse();
      const auto grids = root.children.at(0).children.at(0).all("Grid");
      ASSERT_EQ(grids.size(), 2u);
      // The kept steps keep their fields, in their order.
      const auto attrs = grids[1]->all("Attribute");
      ASSERT_EQ(attrs.size(), 2u);
      EXPECT_EQ(attrs[0]->attrs.at("Name"), "p");
      EXPECT_EQ(attrs[1]->attrs.at("Name"), "c");
      EXPECT_EQ(attrs[1]->attrs.at("Center"), "Cell");
    }
    w.write_step(0.25, {field(-3)});
  }
  {
    Hdf5File h5(dir + "/fluid.h5", Hdf5File::Mode::read);
    EXPECT_EQ(h5.list("/"),
              (std::vector<std::string>{"mesh", "step_000000", "step_000001", "step_000002"}));
    EXPECT_EQ(h5.read_doubles("/step_000001/p"), std::vector<double>(nn, 2.0));
    EXPECT_EQ(h5.read_doubles("/step_000002/p"), std::vector<double>(nn, -3.0));
    EXPECT_EQ(h5.read_attribute_double("/step_000002", "time"), 0.25);
    EXPECT_FALSE(h5.exists("/step_000003"));
  }
  const Xml root = XmlParser(test::read_text(dir + "/fluid.xdmf")).parse();
  const auto grids = root.children.at(0).children.at(0).all("Grid");
  ASSERT_EQ(grids.size(), 3u);
  EXPECT_EQ(grids[2]->all("Time").at(0)->attrs.at("Value"), "0.25");
  int items = 0;
  check_data_items(root, dir, "fluid.h5", &items);
  EXPECT_EQ(items, 2 * 4 + 3);  // kept steps: topology, geometry, p, c; the new one: no c

  // Without resume the series starts over.
  {
    XdmfWriter w(dir, "fluid", m);
    EXPECT_EQ(w.num_steps(), 0);
  }
  Hdf5File again(dir + "/fluid.h5", Hdf5File::Mode::read);
  EXPECT_EQ(again.list("/"), std::vector<std::string>{"mesh"});
}

TEST(XdmfWriter, ResumeFromADamagedFileStartsANewSeries) {
  const std::string dir = fresh_dir("xdmf_resume_damaged");
  const Mesh m = tri6_mesh(1, 1);
  {
    XdmfWriter w(dir, "fluid", m);
    w.write_step(0.5, {});
  }
  const std::string good = test::read_text(dir + "/fluid.h5");
  std::ofstream(dir + "/fluid.h5", std::ios::binary) << good.substr(0, good.size() / 2);
  {
    XdmfWriter w(dir, "fluid", m, 1.0);
    EXPECT_EQ(w.num_steps(), 0);
    w.write_step(0.75, {});
  }
  EXPECT_TRUE(fs::exists(dir + "/fluid.h5.damaged"));
  Hdf5File h5(dir + "/fluid.h5", Hdf5File::Mode::read);
  EXPECT_EQ(h5.read_attribute_double("/step_000000", "time"), 0.75);
}

TEST(XdmfWriter, ResumeRefusesADifferentMesh) {
  const std::string dir = fresh_dir("xdmf_resume_mesh");
  {
    XdmfWriter w(dir, "fluid", tri6_mesh(1, 1));
    w.write_step(0.0, {});
  }
  try {
    XdmfWriter w(dir, "fluid", tri6_mesh(2, 1), 1.0);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("cannot resume"));
  }
}

// A topology change (set_mesh): the steps after it are on a new grid, earlier ones keep theirs;
// an unchanged mesh is no change; a resume drops the grids only dropped steps used, and
// resumes on the last kept step's grid only.
TEST(XdmfWriter, SetMeshStartsANewGrid) {
  const std::string dir = fresh_dir("xdmf_set_mesh");
  const Mesh small = tri6_mesh(1, 1), large = tri6_mesh(2, 1);
  auto field = [](const Mesh& m, double v) {
    return OutputField{"p", 1, std::vector<double>(m.num_nodes(), v)};
  };
  {
    XdmfWriter w(dir, "fluid", small);
    w.write_step(0.1, {field(small, 1)});
    w.set_mesh(small);  // unchanged
    EXPECT_EQ(w.num_meshes(), 1);
    w.write_step(0.2, {field(small, 2)});
    w.set_mesh(large);
    EXPECT_THROW(w.write_step(0.3, {field(small, 3)}), std::invalid_argument);
    w.write_step(0.3, {field(large, 3)});
    w.set_mesh(small);  // back: a third grid (grids are not searched for a match)
    w.write_step(0.4, {field(small, 4)});
    EXPECT_EQ(w.num_meshes(), 3);
  }
  {
    const Xml root = XmlParser(test::read_text(dir + "/fluid.xdmf")).parse();
    int items = 0;
    check_data_items(root, dir, "fluid.h5", &items);
    EXPECT_EQ(items, 4 * 3);
    const auto grids = root.children.at(0).children.at(0).all("Grid");
    ASSERT_EQ(grids.size(), 4u);
    std::vector<std::string> geometry;
    for (const Xml* g : grids)
      geometry.push_back(g->all("Geometry").at(0)->all("DataItem").at(0)->text);
    EXPECT_EQ(geometry, (std::vector<std::string>{
                            "fluid.h5:/mesh/geometry", "fluid.h5:/mesh/geometry",
                            "fluid.h5:/mesh_000001/geometry", "fluid.h5:/mesh_000002/geometry"}));
  }
  {
    // Resume at t = 0.3 (on the large grid): the third grid goes, the large mesh goes on.
    EXPECT_THROW(XdmfWriter(dir, "fluid", small, 0.3), std::runtime_error);
  }
  {
    XdmfWriter w(dir, "fluid", large, 0.3);
    EXPECT_EQ(w.num_steps(), 3);
    EXPECT_EQ(w.num_meshes(), 2);
    w.write_step(0.35, {field(large, 5)});
  }
  Hdf5File h5(dir + "/fluid.h5", Hdf5File::Mode::read);
  EXPECT_EQ(h5.list("/"), (std::vector<std::string>{"mesh", "mesh_000001", "step_000000",
                                                    "step_000001", "step_000002", "step_000003"}));
  EXPECT_EQ(h5.read_attribute_int("/step_000003", "mesh"), 1);
  int items = 0;
  check_data_items(XmlParser(test::read_text(dir + "/fluid.xdmf")).parse(), dir, "fluid.h5",
                   &items);
  EXPECT_EQ(items, 4 * 3);
}

}  // namespace
}  // namespace fsci::core
