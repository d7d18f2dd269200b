// XdmfWriter: XDMF 3 time series for ParaView (see XdmfWriter.hpp).
//
// HDF5 layout of <name>.h5:
//   /mesh/geometry        num_nodes x 3 float64 (z = 0 in 2D: XDMF geometry is always XYZ)
//   /mesh/topology        num_cells x nodes_per_cell int32 when every volume block has the same
//                         cell type; else the flat XDMF "Mixed" list (type id, nodes, type id, ...)
//   /mesh                 group attributes num_nodes, num_cells, topology_xml, geometry_xml
//   /mesh_000001, ...     the same for each later topology (set_mesh())
//   /step_000012          group, attributes time and mesh (index of its grid, 0: /mesh); one
//                         dataset per field with attributes center ("Node" | "Cell"),
//                         components (as stored) and position (order of the XML attributes),
//                         all needed to rebuild the XML on resume
// Cells are numbered block after block, which is also the order of cell data.
//
// Node orderings. fsci numbers nodes like Gmsh (core/fem/CellType.hpp). ParaView's XDMF3 reader
// (VTK IO/Xdmf3/vtkXdmf3DataSet.cxx, CopyShape) copies connectivity unchanged into the VTK cell
// of the matching type, so XDMF's order is VTK's. Compared (VTK Common/DataModel:
// vtkQuadraticTriangle, vtkQuadraticQuad, vtkBiQuadraticQuad, vtkQuadraticTetra,
// vtkQuadraticHexahedron, vtkTriQuadraticHexahedron; Gmsh 4.8 getElementProperties):
//   tri6, quad8, quad9 and all linear cells: identical.
//   tet10: VTK's nodes 8, 9 sit on edges (1,3), (2,3); Gmsh's on (2,3), (1,3) -> swap 8 and 9.
//   hex20: VTK lists the mid-edge nodes bottom ring, top ring, verticals: (0,1) (1,2) (2,3) (3,0)
//          (4,5) (5,6) (6,7) (7,4) (0,4) (1,5) (2,6) (3,7); Gmsh orders them by first vertex:
//          (0,1) (0,3) (0,4) (1,2) (1,5) (2,3) (2,6) (3,7) (4,5) (4,7) (5,6) (6,7).
//   hex27: as hex20, then VTK's face centres x-, x+, y-, y+, z-, z+ against Gmsh's
//          z-, y-, x-, x+, y+, z+; the body centre is last in both.
// kToVtk[i] is the fsci node written at VTK position i.
//
// Resume: step groups are numbered 0, 1, ... in writing order; the steps kept are the leading
// run with time <= resume time (with a relative round-off allowance), everything from the
// first later (or incomplete) step on is unlinked from the file. An .h5 that HDF5 cannot open
// any more is moved to "<name>.h5.damaged" (with a warning) and a new series begins.
#include "core/io/XdmfWriter.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <tuple>

#include "core/io/Hdf5File.hpp"
#include "core/log/Log.hpp"

namespace fsci::core {

namespace {

constexpr int kTet10ToVtk[10] = {0, 1, 2, 3, 4, 5, 6, 7, 9, 8};
constexpr int kHex27ToVtk[27] = {0,  1,  2,  3,  4,  5,  6,  7,  8,  11, 13, 9,  16, 18,
                                 19, 17, 10, 12, 14, 15, 22, 23, 21, 24, 20, 25, 26};

// The fsci node at XDMF/VTK position i of a cell of type t.
int to_vtk(CellType t, int i) {
  switch (t) {
    case CellType::tet10:
      return kTet10ToVtk[i];
    case CellType::hex20:
    case CellType::hex27:
      return kHex27ToVtk[i];  // hex20 uses the first 20 entries
    default:
      return i;
  }
}

struct XdmfType {
  const char* name;
  int id;  // XDMF topology type id (used in Mixed lists)
};

XdmfType xdmf_type(CellType t) {
  // Ids from the XDMF 3 library (XdmfTopologyType.cpp), as listed in vtkXdmf3DataSet.cxx.
  switch (t) {
    case CellType::tri3:
      return {"Triangle", 0x4};
    case CellType::tri6:
      return {"Triangle_6", 0x24};
    case CellType::quad4:
      return {"Quadrilateral", 0x5};
    case CellType::quad8:
      return {"Quadrilateral_8", 0x25};
    case CellType::quad9:
      return {"Quadrilateral_9", 0x23};
    case CellType::tet4:
      return {"Tetrahedron", 0x6};
    case CellType::tet10:
      return {"Tetrahedron_10", 0x26};
    case CellType::hex8:
      return {"Hexahedron", 0x9};
    case CellType::hex20:
      return {"Hexahedron_20", 0x30};
    case CellType::hex27:
      return {"Hexahedron_27", 0x32};
    default:
      break;
  }
  throw std::invalid_argument("XdmfWriter: volume cells of type " + std::string(cell_name(t)) +
                              " cannot be written");
}

std::string step_group(int k) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "/step_%06d", k);
  return buf;
}

std::string mesh_group(int k) {
  if (k == 0) return "/mesh";
  char buf[32];
  std::snprintf(buf, sizeof buf, "/mesh_%06d", k);
  return buf;
}

std::string fmt(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string xml_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      case '\'':
        o += "&apos;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

// Components as stored: 2D vectors and 2x2 tensors are padded to 3 and 3x3 for ParaView.
int stored_components(int c) {
  switch (c) {
    case 1:
      return 1;
    case 2:
    case 3:
      return 3;
    case 4:
    case 9:
      return 9;
    case 6:
      return 6;
    default:
      return -1;
  }
}

const char* attribute_type(int stored) {
  switch (stored) {
    case 1:
      return "Scalar";
    case 3:
      return "Vector";
    case 6:
      return "Tensor6";
    default:
      return "Tensor";
  }
}

std::vector<double> padded(const OutputField& f, int count) {
  const int c = f.components, s = stored_components(c);
  if (s == c) return f.data;
  std::vector<double> out(static_cast<size_t>(count) * s, 0.0);
  for (int i = 0; i < count; ++i) {
    const double* in = f.data.data() + static_cast<size_t>(i) * c;
    double* o = out.data() + static_cast<size_t>(i) * s;
    if (c == 2) {
      o[0] = in[0];
      o[1] = in[1];
    } else {  // 2x2 row-major into 3x3 row-major
      o[0] = in[0];
      o[1] = in[1];
      o[3] = in[2];
      o[4] = in[3];
    }
  }
  return out;
}

std::string data_item(const std::string& h5_name, const std::string& path, int64_t rows, int cols,
                      bool is_int) {
  std::string dims = std::to_string(rows);
  if (cols > 1) dims += " " + std::to_string(cols);
  return std::string("<DataItem Dimensions=\"") + dims + "\" NumberType=\"" +
         (is_int ? "Int\" Precision=\"4\"" : "Float\" Precision=\"8\"") + " Format=\"HDF\">" +
         xml_escape(h5_name) + ":" + path + "</DataItem>";
}

// The cells as stored (in VTK node order): num_cells rows of nodes when every block has one
// cell type (`uniform`), else XDMF's Mixed list (type id, nodes, type id, ...).
std::vector<int> topology_array(const Mesh& mesh, bool& uniform) {
  uniform = true;
  for (const auto& b : mesh.blocks) {
    uniform = uniform && b.type == mesh.blocks[0].type;
    if (cell_dim(b.type) < 2)
      throw std::invalid_argument("XdmfWriter: block '" + b.name + "' has cells of dimension " +
                                  std::to_string(cell_dim(b.type)));
    xdmf_type(b.type);  // throws on types XDMF cannot show
  }
  std::vector<int> topo;
  size_t size = 0;
  for (const auto& b : mesh.blocks)
    size += static_cast<size_t>(b.num_cells()) * (b.nodes_per_cell() + (uniform ? 0 : 1));
  topo.reserve(size);
  for (const auto& b : mesh.blocks) {
    const int npc = b.nodes_per_cell();
    const int id = xdmf_type(b.type).id;
    for (int c = 0; c < b.num_cells(); ++c) {
      const auto nodes = b.cell(c);
      if (!uniform) topo.push_back(id);
      for (int i = 0; i < npc; ++i) topo.push_back(nodes[to_vtk(b.type, i)]);
    }
  }
  return topo;
}

}  // namespace

XdmfWriter::XdmfWriter(const std::string& directory, const std::string& name, const Mesh& mesh,
                       std::optional<double> resume_until_time)
    : dir_(directory.empty() ? std::string(".") : directory), name_(name) {
  if (name_.empty() || name_.find('/') != std::string::npos)
    throw std::invalid_argument("XdmfWriter: invalid output name '" + name_ + "'");
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec)
    throw std::runtime_error("cannot create output directory '" + dir_ + "': " + ec.message());

  const std::string h5 = h5_path();

  if (resume_until_time && std::filesystem::exists(h5)) {
    try {
      h5_ = std::make_unique<Hdf5File>(h5, Hdf5File::Mode::read_write);
    } catch (const std::runtime_error& e) {
      // A crash during a write can leave the file unreadable; keep it for inspection and let
      // the resumed run start a new series rather than refuse to run.
      const std::string aside = h5 + ".damaged";
      std::filesystem::rename(h5, aside, ec);
      logger("io.xdmf")->warn(
          "cannot reopen '{}' to resume ({}); moved it to '{}' and starting "
          "a new output series",
          h5, e.what(), aside);
    }
  }
  if (h5_) {
    // The stored grids (a file written before grids carried their description holds one).
    for (int k = 0; h5_->exists(mesh_group(k) + "/topology"); ++k) {
      const std::string mg = mesh_group(k);
      MeshInfo mi;
      try {
        mi.num_nodes = static_cast<int>(h5_->read_attribute_int(mg, "num_nodes"));
        mi.num_cells = static_cast<int>(h5_->read_attribute_int(mg, "num_cells"));
        mi.topology_xml = h5_->read_attribute_string(mg, "topology_xml");
        mi.geometry_xml = h5_->read_attribute_string(mg, "geometry_xml");
      } catch (const std::runtime_error&) {
        break;  // without its description (or cut short by a crash): rewritten below
      }
      meshes_.push_back(std::move(mi));
    }
    if (meshes_.empty() && h5_->exists("/mesh/geometry")) {
      int64_t rows = 0, cols = 0;
      h5_->read_doubles("/mesh/geometry", &rows, &cols);
      if (rows != mesh.num_nodes())
        throw std::runtime_error("cannot resume output '" + h5 + "': it holds a mesh of " +
                                 std::to_string(rows) + " nodes, this run's mesh has " +
                                 std::to_string(mesh.num_nodes()));
    }
    const double t_end = *resume_until_time;
    const double allowance = 1e-12 * std::max(1.0, std::abs(t_end));
    bool dropping = false;
    std::vector<std::string> drop;  // removed only once the resume is known to be possible
    for (int k = 0;; ++k) {
      const std::string g = step_group(k);
      if (!h5_->exists(g)) break;
      double t = 0;
      bool readable = true;
      try {
        t = h5_->read_attribute_double(g, "time");
      } catch (const std::runtime_error&) {
        readable = false;  // a step cut short by a crash
      }
      int grid = 0;
      try {
        grid = static_cast<int>(h5_->read_attribute_int(g, "mesh"));
      } catch (const std::runtime_error&) {
        grid = meshes_.empty() ? 0 : -1;  // written before steps named their grid: the first
      }
      dropping = dropping || !readable || t > t_end + allowance ||
                 (!times_.empty() && !(t > times_.back())) || grid < 0 ||
                 grid >= std::max(1, num_meshes()) ||
                 (!step_mesh_.empty() && grid < step_mesh_.back());
      if (dropping) {
        drop.push_back(g);
        continue;
      }
      // Rebuild the field lists of a kept step from the datasets' attributes.
      std::vector<std::tuple<int64_t, std::string, int, bool>> fields;
      for (const std::string& f : h5_->list(g)) {
        const std::string p = g + "/" + f;
        const bool cell = h5_->read_attribute_string(p, "center") == "Cell";
        fields.emplace_back(h5_->read_attribute_int(p, "position"), f,
                            static_cast<int>(h5_->read_attribute_int(p, "components")), cell);
      }
      std::sort(fields.begin(), fields.end());
      times_.push_back(t);
      step_mesh_.push_back(grid);
      point_fields_.emplace_back();
      cell_fields_.emplace_back();
      for (const auto& [pos, fname, comps, cell] : fields)
        (cell ? cell_fields_ : point_fields_).back().emplace_back(fname, comps);
    }
    // Grids no kept step uses are dropped; the run resumes on the grid of its last kept step
    // (the restored state's topology).
    const int keep = step_mesh_.empty() || meshes_.empty() ? 0 : step_mesh_.back() + 1;
    meshes_.resize(keep);
    if (keep > 0) {
      const std::string mg = mesh_group(keep - 1);
      geometry_ = h5_->read_doubles(mg + "/geometry");
      topology_ = h5_->read_ints(mg + "/topology");
      bool uniform = true;
      if (mesh.coords != geometry_ || topology_array(mesh, uniform) != topology_)
        throw std::runtime_error(
            "cannot resume output '" + h5 + "': its last kept step is on a grid of " +
            std::to_string(meshes_.back().num_nodes) + " nodes and " +
            std::to_string(meshes_.back().num_cells) + " cells, this run's mesh has " +
            std::to_string(mesh.num_nodes()) + " nodes and " + std::to_string(mesh.num_cells()) +
            " cells (or other coordinates or cells)");
    }
    for (const std::string& g : drop) h5_->remove(g);
    // Steps beyond a gap are unreachable by the numbering: drop them as well.
    for (const std::string& m : h5_->list("/"))
      if (m.rfind("step_", 0) == 0 && std::atoi(m.c_str() + 5) >= num_steps()) h5_->remove("/" + m);
    for (const std::string& m : h5_->list("/"))
      if (m.rfind("mesh_", 0) == 0 && std::atoi(m.c_str() + 5) >= keep) h5_->remove("/" + m);
    if (keep == 0) {
      write_mesh(mesh);  // the first grid (of a new series, or of a file without descriptions)
    }
  } else {
    h5_ = std::make_unique<Hdf5File>(h5, Hdf5File::Mode::write_truncate);
    write_mesh(mesh);
  }
  h5_->flush();
  write_xml();
}

void XdmfWriter::set_mesh(const Mesh& mesh) {
  if (!meshes_.empty() && mesh.coords == geometry_) {
    bool uniform = true;
    if (topology_array(mesh, uniform) == topology_) return;
  }
  write_mesh(mesh);
  h5_->flush();
}

XdmfWriter::~XdmfWriter() = default;

std::string XdmfWriter::xdmf_path() const {
  return dir_ + "/" + name_ + ".xdmf";
}
std::string XdmfWriter::h5_path() const {
  return dir_ + "/" + name_ + ".h5";
}

void XdmfWriter::write_mesh(const Mesh& mesh) {
  if (mesh.blocks.empty() || mesh.num_cells() == 0)
    throw std::invalid_argument("XdmfWriter: the mesh has no volume cells");
  bool uniform = true;
  std::vector<int> topo = topology_array(mesh, uniform);
  const std::string h5_name = name_ + ".h5", mg = mesh_group(num_meshes());
  MeshInfo mi;
  mi.num_nodes = mesh.num_nodes();
  mi.num_cells = mesh.num_cells();
  h5_->write(mg + "/geometry", mesh.coords.data(), mi.num_nodes, 3);
  mi.geometry_xml = "<Geometry GeometryType=\"XYZ\">" +
                    data_item(h5_name, mg + "/geometry", mi.num_nodes, 3, false) + "</Geometry>";
  const std::string n_cells = std::to_string(mi.num_cells);
  if (uniform) {
    const CellType t = mesh.blocks[0].type;
    const int npc = cell_num_nodes(t);
    h5_->write(mg + "/topology", topo.data(), mi.num_cells, npc);
    mi.topology_xml = std::string("<Topology TopologyType=\"") + xdmf_type(t).name +
                      "\" NumberOfElements=\"" + n_cells + "\" NodesPerElement=\"" +
                      std::to_string(npc) + "\">" +
                      data_item(h5_name, mg + "/topology", mi.num_cells, npc, true) + "</Topology>";
  } else {
    h5_->write(mg + "/topology", topo.data(), static_cast<int64_t>(topo.size()), 1);
    mi.topology_xml =
        "<Topology TopologyType=\"Mixed\" NumberOfElements=\"" + n_cells + "\">" +
        data_item(h5_name, mg + "/topology", static_cast<int64_t>(topo.size()), 1, true) +
        "</Topology>";
  }
  // The description goes last: a grid without it is recognised as incomplete on resume.
  h5_->write_attribute(mg, "num_nodes", static_cast<int64_t>(mi.num_nodes));
  h5_->write_attribute(mg, "num_cells", static_cast<int64_t>(mi.num_cells));
  h5_->write_attribute(mg, "geometry_xml", mi.geometry_xml);
  h5_->write_attribute(mg, "topology_xml", mi.topology_xml);
  meshes_.push_back(std::move(mi));
  geometry_ = mesh.coords;
  topology_ = std::move(topo);
}

void XdmfWriter::write_step(double time, const std::vector<OutputField>& point_data,
                            const std::vector<OutputField>& cell_data) {
  if (!std::isfinite(time)) throw std::invalid_argument("XdmfWriter: time is not finite");
  if (!times_.empty() && !(time > times_.back()))
    throw std::invalid_argument("XdmfWriter: step time " + fmt(time) +
                                " does not exceed the previous step's " + fmt(times_.back()));
  // Validate everything before touching the file.
  std::vector<std::string> seen;
  auto check = [&](const OutputField& f, int count, const char* where) {
    if (f.name.empty() || f.name.find('/') != std::string::npos)
      throw std::invalid_argument("XdmfWriter: invalid field name '" + f.name + "'");
    if (std::find(seen.begin(), seen.end(), f.name) != seen.end())
      throw std::invalid_argument("XdmfWriter: field '" + f.name + "' given twice");
    seen.push_back(f.name);
    if (stored_components(f.components) < 0)
      throw std::invalid_argument("XdmfWriter: field '" + f.name + "' has " +
                                  std::to_string(f.components) +
                                  " components (expected 1, 2, 3, 4, 6 or 9)");
    const size_t expected = static_cast<size_t>(count) * f.components;
    if (f.data.size() != expected)
      throw std::invalid_argument("XdmfWriter: " + std::string(where) + " field '" + f.name +
                                  "' has " + std::to_string(f.data.size()) + " values, expected " +
                                  std::to_string(expected) + " (" + std::to_string(count) + " x " +
                                  std::to_string(f.components) + ")");
  };
  const MeshInfo& grid = meshes_.back();
  for (const auto& f : point_data) check(f, grid.num_nodes, "point");
  for (const auto& f : cell_data) check(f, grid.num_cells, "cell");

  const int k = num_steps();
  const std::string g = step_group(k);
  h5_->remove(g);  // leftovers of a crashed attempt at this step
  int64_t position = 0;
  std::vector<std::pair<std::string, int>> pf, cf;
  auto write_field = [&](const OutputField& f, int count, bool cell) {
    const int s = stored_components(f.components);
    const std::vector<double> data = padded(f, count);
    const std::string p = g + "/" + f.name;
    h5_->write(p, data.data(), count, s);
    h5_->write_attribute(p, "center", std::string(cell ? "Cell" : "Node"));
    h5_->write_attribute(p, "position", position++);
    h5_->write_attribute(p, "components", static_cast<int64_t>(s));
    (cell ? cf : pf).emplace_back(f.name, s);
  };
  for (const auto& f : point_data) write_field(f, grid.num_nodes, false);
  for (const auto& f : cell_data) write_field(f, grid.num_cells, true);
  h5_->write_attribute(g, "mesh", static_cast<int64_t>(num_meshes() - 1));
  // The time goes last: a step without it is recognised as incomplete on resume.
  h5_->write_attribute(g, "time", time);
  h5_->flush();

  times_.push_back(time);
  step_mesh_.push_back(num_meshes() - 1);
  point_fields_.push_back(std::move(pf));
  cell_fields_.push_back(std::move(cf));
  write_xml();
}

void XdmfWriter::write_xml() const {
  const std::string h5_name = name_ + ".h5";
  std::string x;
  x += "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n";
  x += "<Xdmf Version=\"3.0\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n";
  x += "  <Domain>\n";
  x += "    <Grid Name=\"" + xml_escape(name_) +
       "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (int k = 0; k < num_steps(); ++k) {
    const std::string g = step_group(k);
    x += "      <Grid Name=\"" + g.substr(1) + "\" GridType=\"Uniform\">\n";
    x += "        <Time Value=\"" + fmt(times_[k]) + "\"/>\n";
    const MeshInfo& grid = meshes_[step_mesh_[k]];
    x += "        " + grid.topology_xml + "\n";
    x += "        " + grid.geometry_xml + "\n";
    auto attrs = [&](const std::vector<std::pair<std::string, int>>& fields, bool cell) {
      const int count = cell ? grid.num_cells : grid.num_nodes;
      for (const auto& [fname, comps] : fields) {
        x += "        <Attribute Name=\"" + xml_escape(fname) + "\" AttributeType=\"" +
             attribute_type(comps) + "\" Center=\"" + (cell ? "Cell" : "Node") + "\">";
        x += data_item(h5_name, g + "/" + xml_escape(fname), count, comps, false);
        x += "</Attribute>\n";
      }
    };
    attrs(point_fields_[k], false);
    attrs(cell_fields_[k], true);
    x += "      </Grid>\n";
  }
  x += "    </Grid>\n  </Domain>\n</Xdmf>\n";

  // Replace the XML atomically so a viewer polling the file never reads half of it.
  const std::string path = xdmf_path(), tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw std::runtime_error("cannot create '" + tmp + "': " + std::strerror(errno));
  const bool ok = std::fwrite(x.data(), 1, x.size(), f) == x.size();
  if (std::fclose(f) != 0 || !ok)
    throw std::runtime_error("cannot write '" + tmp + "': " + std::strerror(errno));
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error("cannot rename '" + tmp + "' to '" + path +
                             "': " + std::strerror(errno));
}

}  // namespace fsci::core
