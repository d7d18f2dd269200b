#include "core/mesh/MeshFromConfig.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <stdexcept>

#include "core/io/MshReader.hpp"
#include "core/mesh/generators/ContactBodies.hpp"
#include "core/mesh/generators/Shapes.hpp"
#include "core/mesh/generators/SizedGrid.hpp"
#include "core/mesh/generators/Structured.hpp"
#include "core/mesh/generators/TurekHron.hpp"
#include "core/util/MemoryEstimate.hpp"

namespace fsci::core {

namespace {

std::vector<std::string> element_words(int dimension) {
  std::vector<std::string> w;
  for (CellType t : all_cell_types)
    if (cell_dim(t) == dimension) w.emplace_back(cell_name(t));
  return w;
}

std::array<double, 3> vec3(const std::vector<double>& v) {
  std::array<double, 3> a{0, 0, 0};
  for (size_t i = 0; i < v.size() && i < 3; ++i) a[i] = v[i];
  return a;
}

// Before a generator allocates: a mesh whose smallest run (its mesh, vectors and matrix with
// `dim` unknowns per node, before any factorization) cannot fit in the available memory is an
// input error at `key`, not a std::bad_alloc later. `grid_cells` may be approximate (low).
void check_mesh_fits(const ConfigNode& n, const std::string& key, double grid_cells, int dim,
                     CellType type) {
  const MeshSize m = predicted_mesh_size(grid_cells, dim, cell_num_nodes(type));
  MemoryEstimate e = estimate_field_memory(m, dim, SolverMemory::iterative, 0, 0);
  e.factor = 0;
  e.factor_nonzeros = 0;
  const double available = available_memory_bytes();
  if (available <= 0 || e.total() <= available) return;
  char cells[32];
  std::snprintf(cells, sizeof cells, "%.3g", m.cells);
  n.error(key, std::string("this mesh has about ") + cells + " " + std::string(cell_name(type)) +
                   " cells; a run on it needs at least " + e.describe() +
                   " before any factorization, and " + format_bytes(available) +
                   " are available; give fewer cells (or a coarser element)");
}

}  // namespace

CellType parse_cell_type(const ConfigNode& node, const std::string& key, int dimension) {
  const std::string w = node.get_word(key, element_words(dimension));
  CellType t{};
  cell_type_from_name(w, t);
  return t;
}

CellType parse_cell_type(const ConfigNode& node, const std::string& key, int dimension,
                         CellType def) {
  const std::string w = node.get_word(key, element_words(dimension), std::string(cell_name(def)));
  CellType t{};
  cell_type_from_name(w, t);
  return t;
}

MeshSize mesh_size(const Mesh& mesh) {
  MeshSize m;
  m.dim = mesh.dim;
  m.nodes = mesh.num_nodes();
  m.cells = mesh.num_cells();
  m.nodes_per_cell = mesh.blocks.empty() ? 0 : mesh.blocks.front().nodes_per_cell();
  return m;
}

Mesh mesh_from_config(const ConfigNode& n, int dim, const std::string& config_dir) {
  Mesh mesh;
  if (n.one_of({"file", "generator"}, true, " (a built-in mesh)") == "file") {
    std::filesystem::path p = n.get_string("file");
    if (p.is_relative() && !config_dir.empty()) p = std::filesystem::path(config_dir) / p;
    std::error_code ec;
    if (!std::filesystem::exists(p, ec))
      n.error("file", "mesh file '" + p.string() + "' does not exist");
    if (std::filesystem::is_directory(p, ec))
      n.error("file", "mesh file '" + p.string() + "' is a directory; expected a Gmsh .msh file");
    mesh = read_msh(p.string());
    if (mesh.dim != dim)
      n.error("file", "mesh file '" + p.string() + "' is " + std::to_string(mesh.dim) +
                          "D but the scene has dimension " + std::to_string(dim));
  } else {
    const std::vector<std::string> gens2 = {
        "rectangle", "cooks-membrane",   "hollow-square",      "dfg-channel",    "quarter-disk",
        "half-disk", "graded-rectangle", "turek-hron-channel", "turek-hron-flag"};
    const std::vector<std::string> gens3 = {"box", "torus", "sphere-octant", "half-cylinder",
                                            "graded-box"};
    const std::string g = n.get_word("generator", dim == 2 ? gens2 : gens3);
    if (g == "rectangle") {
      auto lo = n.get_numbers("lower", {0.0, 0.0}, 2);
      auto hi = n.get_numbers("upper", {1.0, 1.0}, 2);
      auto c = n.get_numbers("cells", 2, Range::closed(1, 1e6));
      auto gr = n.get_numbers("grading", {1.0, 1.0}, 2, Range::positive());
      const int k = n.get_int("refine", 1, Range::closed(1, 1000));
      if (hi[0] <= lo[0] || hi[1] <= lo[1]) n.error("upper", "upper corner must exceed lower");
      const CellType type = parse_cell_type(n, "element", 2);
      check_mesh_fits(n, "cells", double(k) * k * c[0] * c[1], 2, type);
      mesh = make_rectangle(lo[0], lo[1], hi[0], hi[1], k * static_cast<int>(c[0]),
                            k * static_cast<int>(c[1]), type, gr[0], gr[1]);
    } else if (g == "box") {
      auto lo = n.get_numbers("lower", {0.0, 0.0, 0.0}, 3);
      auto hi = n.get_numbers("upper", {1.0, 1.0, 1.0}, 3);
      auto c = n.get_numbers("cells", 3, Range::closed(1, 1e6));
      auto gr = n.get_numbers("grading", {1.0, 1.0, 1.0}, 3, Range::positive());
      const int k = n.get_int("refine", 1, Range::closed(1, 1000));
      for (int i = 0; i < 3; ++i)
        if (hi[i] <= lo[i]) n.error("upper", "upper corner must exceed lower");
      const CellType type = parse_cell_type(n, "element", 3);
      check_mesh_fits(n, "cells", double(k) * k * k * c[0] * c[1] * c[2], 3, type);
      mesh = make_box(
          vec3(lo), vec3(hi),
          {k * static_cast<int>(c[0]), k * static_cast<int>(c[1]), k * static_cast<int>(c[2])},
          type, vec3(gr));
    } else if (g == "quarter-disk" || g == "half-disk" || g == "sphere-octant" ||
               g == "half-cylinder") {
      RoundBodyParams p;
      p.center = vec3(n.get_numbers("center", std::vector<double>(dim, 0.0), dim));
      p.radius = n.get_number("radius", Range::positive());
      p.cells = n.get_int("cells", Range::closed(1, 10000));
      p.grading = n.get_number("grading", 1.0, Range::closed(1.0, 1e6));
      p.core = n.get_number("core", 0.5, Range{0.0, 1.0, true, true});
      p.type = parse_cell_type(n, "element", dim, dim == 2 ? CellType::quad4 : CellType::hex8);
      p.half = g == "half-disk";
      p.pole_zone = n.get_number("pole_zone", 0.0, Range{0.0, 1.0, false, true});
      p.growth = n.get_number("growth", p.growth, Range{1.0, 10.0, true, false});
      try {
        // The cells of one quarter section (or the octant); the cylinder adds its length.
        const double per_section = static_cast<double>(round_body_cells(p, g == "sphere-octant")) *
                                   (g == "half-disk" || g == "half-cylinder" ? 2 : 1);
        if (g != "half-cylinder") check_mesh_fits(n, "cells", per_section, dim, p.type);
        if (g == "sphere-octant") {
          mesh = make_sphere_octant(p);
        } else if (g == "half-cylinder") {
          const double length = n.get_number("length", Range::positive());
          const int cl = n.get_int("cells_length", Range::closed(1, 10000));
          check_mesh_fits(n, "cells_length", per_section * cl, dim, p.type);
          mesh = make_half_cylinder(p, length, cl);
        } else {
          mesh = make_disk_segment(p);
        }
      } catch (const std::invalid_argument& e) {
        n.error("element", e.what());
      }
    } else if (g == "graded-rectangle" || g == "graded-box") {
      // Cell sizes per axis from (position, size) knots (core/mesh/generators/SizedGrid.hpp).
      // `refine: F` divides every knot's cell size by F (2 halves them: about 2^dim times the
      // cells), so one number refines or coarsens the whole grid, e.g. for `fsci bench accuracy`.
      const std::vector<double> dl(dim, 0.0), du(dim, 1.0);
      auto lo = n.get_numbers("lower", dl, dim);
      auto hi = n.get_numbers("upper", du, dim);
      const double refine = n.get_number("refine", 1.0, Range{0.0, 1000.0, true, false});
      std::array<SizeKnots, 3> knots;
      const char* axes[3] = {"x", "y", "z"};
      for (int i = 0; i < dim; ++i) {
        if (hi[i] <= lo[i]) n.error("upper", "upper corner must exceed lower");
        if (!n.has(axes[i]))
          n.error("missing required key '" + std::string(axes[i]) +
                  "': a list of [position, cell size] knots");
        double prev = -1e300;
        for (const auto& k : n.sequence(axes[i])) {
          if (!k.is_sequence() || k.elements().size() != 2)
            k.error("expected a [position, cell size] pair");
          const double x = k.elements()[0].as_number();
          const double h = k.elements()[1].as_number(Range::positive());
          if (!(x > prev)) k.error("knot positions must increase");
          prev = x;
          knots[i].push_back({x, h / refine});
        }
        if (knots[i].empty()) n.error(axes[i], "needs at least one [position, cell size] knot");
      }
      const CellType t = parse_cell_type(n, "element", dim);
      double cells = 1;
      for (int i = 0; i < dim; ++i) {
        const double along = sized_cell_count(lo[i], hi[i], knots[i]);
        if (!(along < 1e8)) {
          char count[32];
          std::snprintf(count, sizeof count, "%.3g", along);
          n.error(n.has("refine") ? "refine" : axes[i],
                  std::string("these cell sizes give ") + count + " cells along " + axes[i] +
                      " (at most 1e8); give larger cell sizes or a smaller refine");
        }
        cells *= along;
      }
      check_mesh_fits(n, n.has("refine") ? "refine" : "x", cells, dim, t);
      if (dim == 2)
        mesh = make_sized_rectangle({lo[0], lo[1]}, {hi[0], hi[1]}, {knots[0], knots[1]}, t);
      else
        mesh = make_sized_box(vec3(lo), vec3(hi), knots, t);
    } else if (g == "cooks-membrane") {
      const int cells = n.get_int("cells", Range::closed(1, 100000));
      const CellType type = parse_cell_type(n, "element", 2);
      check_mesh_fits(n, "cells", double(cells) * cells, 2, type);
      mesh = make_cooks_membrane(cells, type);
    } else if (g == "hollow-square") {
      HollowSquareParams p;
      auto c = n.get_numbers("center", {0.0, 0.0}, 2);
      p.center = {c[0], c[1]};
      p.side = n.get_number("side", p.side, Range::positive());
      p.thickness = n.get_number("thickness", p.thickness, Range::positive());
      p.corner_radius = n.get_number("corner_radius", p.corner_radius, Range::non_negative());
      p.cells_through_thickness =
          n.get_int("cells_through_thickness", p.cells_through_thickness, Range::closed(1, 1e5));
      p.cells_along_side = n.get_int("cells_along_side", p.cells_along_side, Range::closed(1, 1e5));
      p.rotation = n.get_number("rotation_degrees", 0.0) * std::numbers::pi / 180.0;
      p.type = parse_cell_type(n, "element", 2, p.type);
      if (2 * p.thickness >= p.side) n.error("thickness", "wall thickness must be < side / 2");
      if (2 * p.corner_radius > p.side)
        n.error("corner_radius", "corner radius must be <= side / 2");
      check_mesh_fits(n, "cells_along_side", 4.0 * p.cells_along_side * p.cells_through_thickness,
                      2, p.type);
      mesh = make_hollow_square(p);
    } else if (g == "torus") {
      TorusParams p;
      p.center = vec3(n.get_numbers("center", {0.0, 0.0, 0.0}, 3));
      p.major_radius = n.get_number("major_radius", p.major_radius, Range::positive());
      p.minor_radius = n.get_number("minor_radius", p.minor_radius, Range::positive());
      if (p.minor_radius >= p.major_radius)
        n.error("minor_radius", "tube radius must be smaller than the major radius");
      p.cells_around = n.get_int("cells_around", p.cells_around, Range::closed(3, 1e5));
      p.cells_around_tube =
          n.get_int("cells_around_tube", p.cells_around_tube, Range::closed(4, 1e5));
      if (p.cells_around_tube % 4 != 0)
        n.error("cells_around_tube", "must be a multiple of 4 (the tube section is an O-grid)");
      p.cells_radial = n.get_int("cells_radial", p.cells_radial, Range::closed(1, 1e5));
      p.rotation_axis = vec3(n.get_numbers("rotation_axis", {0.0, 1.0, 0.0}, 3));
      p.rotation_angle = n.get_number("rotation_degrees", 0.0) * std::numbers::pi / 180.0;
      p.type = parse_cell_type(n, "element", 3, p.type);
      check_mesh_fits(n, "cells_around",
                      double(p.cells_around) * p.cells_around_tube * p.cells_radial, 3, p.type);
      mesh = make_torus(p);
    } else if (g == "turek-hron-channel" || g == "turek-hron-flag") {
      TurekHronParams p;
      p.level = n.get_int("level", p.level, Range::closed(0, 6));
      p.type = parse_cell_type(n, "element", 2, p.type);
      if (p.type != CellType::quad4 && p.type != CellType::quad9)
        n.error("element", "the Turek-Hron meshes are made of quad4 or quad9 cells");
      p.radial_grading = n.get_number("radial_grading", p.radial_grading, Range::positive());
      if (g == "turek-hron-channel") {
        p.outflow_coarsening =
            n.get_number("outflow_coarsening", p.outflow_coarsening, Range::closed(1, 1000));
        mesh = make_turek_hron_channel(p);
      } else {
        mesh = make_turek_hron_flag(p);
      }
    } else {  // dfg-channel
      DfgChannelParams p;
      p.level = n.get_int("level", p.level, Range::closed(0, 8));
      p.cells_per_quarter = n.get_int("cells_per_quarter", 0, Range::closed(0, 2560));
      p.radial_cells = n.get_int("radial_cells", 0, Range::closed(0, 1536));
      p.radial_grading = n.get_number("radial_grading", p.radial_grading, Range::positive());
      p.outflow_coarsening =
          n.get_number("outflow_coarsening", p.outflow_coarsening, Range::closed(1, 1000));
      p.type = parse_cell_type(n, "element", 2, p.type);
      // About 1250 cells at level 0, times 4 a level (s^2 with s = cells_per_quarter / 10).
      const double s = p.cells_per_quarter > 0 ? p.cells_per_quarter / 10.0 : double(1 << p.level);
      check_mesh_fits(n, p.cells_per_quarter > 0 ? "cells_per_quarter" : "level", 1250 * s * s, 2,
                      p.type);
      mesh = make_dfg_channel(p);
    }
  }
  if (n.has("translate")) {
    auto t = n.get_numbers("translate", dim);
    for (int i = 0; i < mesh.num_nodes(); ++i)
      for (int d = 0; d < dim; ++d) mesh.node(i)[d] += t[d];
  }
  auto bad = find_inverted_cells(mesh, 5);
  if (!bad.empty()) {
    std::string s = "mesh has " + std::to_string(bad.size()) + (bad.size() >= 5 ? "+" : "") +
                    " inverted or degenerate cell(s): ";
    for (const auto& b : bad)
      s += "block '" + mesh.blocks[b.block].name + "' cell " + std::to_string(b.cell) +
           " (min det J = " + std::to_string(b.min_detJ) + ") ";
    n.error(s);
  }
  return mesh;
}

}  // namespace fsci::core
