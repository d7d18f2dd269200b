// Parsing of an XFEM fluid section and its `embedded` key (docs/config/fluid-xfem.md); every input
// error is raised here, before anything is built.
#include "fluid/xfem/XfemConfig.hpp"

#include <cmath>
#include <map>
#include <set>
#include <string>

#include "core/fem/InputPoints.hpp"

namespace fsci::fluid::xfem {

bool is_xfem(const core::ConfigNode& n) {
  if (!n.has("discretization")) return n.has("embedded");
  const bool xfem = n.get_word("discretization", {"body-fitted", "xfem"}) == "xfem";
  if (!xfem && n.has("embedded"))
    n.error("embedded",
            "embedded bodies need the XFEM fluid (discretization: xfem); the body-fitted fluid "
            "meshes around its bodies");
  return xfem;
}

namespace {

// Points on (or, for velocity(t), at the centre of) a body where its velocity expressions are
// evaluated at the start time: the polygon's vertices, or the centre and points around the
// circle / sphere (x, y, z triples).
std::vector<double> body_points(const EmbeddedBodyConfig& b, int dim, bool surface) {
  std::vector<double> xyz;
  auto add = [&](double x, double y, double z) {
    xyz.push_back(x);
    xyz.push_back(y);
    xyz.push_back(z);
  };
  if (b.shape == BodyShape::polygon) {
    for (const auto& p : b.points) add(p[0], p[1], 0.0);
    return xyz;
  }
  const auto& c = b.center;
  if (!surface) {
    add(c[0], c[1], c[2]);
    return xyz;
  }
  constexpr double kPi = 3.14159265358979323846;
  const int n = 64;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * kPi * k / n;
    add(c[0] + b.radius * std::cos(a), c[1] + b.radius * std::sin(a), c[2]);
    if (dim == 3) {
      add(c[0] + b.radius * std::cos(a), c[1], c[2] + b.radius * std::sin(a));
      add(c[0], c[1] + b.radius * std::cos(a), c[2] + b.radius * std::sin(a));
    }
  }
  return xyz;
}

// Every velocity expression of body `b` is finite where it applies at the start time.
void require_finite_velocity(const core::ConfigNode& node, const EmbeddedBodyConfig& b, int dim,
                             double t_start) {
  for (const bool surface : {false, true}) {
    const auto& exprs = surface ? b.surface_velocity : b.velocity;
    const char* key = surface ? "surface_velocity" : "velocity";
    if (!node.has(key)) continue;
    const auto xyz = body_points(b, dim, surface);
    for (size_t i = 0; i < exprs.size(); ++i)
      if (auto msg = core::non_finite_at(exprs[i], xyz, t_start, dim))
        node.sequence(key)[i].error(
            *msg + std::string(surface ? " (on the surface" : " (at the centre") + " of body '" +
            b.name + "'); give an expression that is finite there at the start time");
  }
}

void parse_embedded(const core::ConfigNode& e, int dim, bool coupled,
                    const std::map<std::string, double>& consts, XfemConfig& c) {
  auto& p = c.params;
  const std::string m =
      e.get_word("method", {"lagrange-multiplier", "nitsche"}, "lagrange-multiplier");
  p.method = m == "nitsche" ? EmbeddedMethod::nitsche : EmbeddedMethod::lagrange_multiplier;
  p.nitsche_penalty = e.get_number("nitsche_penalty", p.nitsche_penalty, core::Range::positive());
  p.fictitious_weight =
      e.get_number("fictitious_weight", p.fictitious_weight, core::Range::closed(0, 1));
  if (auto g = e.optional_child("ghost_penalty")) {
    p.ghost.enabled = g->get_bool("enabled", true);
    p.ghost.velocity = g->get_number("velocity", p.ghost.velocity, core::Range::non_negative());
    p.ghost.pressure = g->get_number("pressure", p.ghost.pressure, core::Range::non_negative());
  }
  if (auto q = e.optional_child("quadrature")) {
    p.volume_degree = q->get_int("volume_degree", 0, core::Range::closed(0, 12));
    p.boundary_degree = q->get_int("boundary_degree", 0, core::Range::closed(0, 19));
  }
  e.get_word("history", {"extension"}, "extension");
  p.history = HistoryMethod::extension;
  if (auto o = e.optional_child("output")) c.write_cut_cells = o->get_bool("cut_cells", false);

  const auto bodies = e.sequence("bodies");
  if (bodies.empty() && !coupled)
    e.error("bodies", "an XFEM fluid alone (no coupling section) needs at least one embedded body");
  std::set<std::string> names, prefixes;
  for (const auto& b : bodies) {
    EmbeddedBodyConfig bc;
    bc.name = b.get_string("name");
    if (!names.insert(bc.name).second) b.error("name", "two bodies named '" + bc.name + "'");
    const std::string shape =
        b.get_word("shape", dim == 2 ? std::vector<std::string>{"circle", "polygon"}
                                     : std::vector<std::string>{"sphere"});
    bc.shape = shape == "circle"    ? BodyShape::circle
               : shape == "polygon" ? BodyShape::polygon
                                    : BodyShape::sphere;
    if (bc.shape == BodyShape::polygon) {
      for (const auto& pt : b.sequence("points")) {
        if (!pt.is_sequence() || pt.elements().size() != 2) pt.error("expected an [x, y] pair");
        bc.points.push_back({pt.elements()[0].as_number(), pt.elements()[1].as_number()});
      }
      if (bc.points.size() < 3) b.error("points", "a polygon needs at least 3 points");
    } else {
      const auto ctr = b.get_numbers("center", dim);
      for (int i = 0; i < dim; ++i) bc.center[i] = ctr[i];
      bc.radius = b.get_number("radius", core::Range::positive());
      bc.resolution = bc.shape == BodyShape::circle
                          ? b.get_int("segments", 256, core::Range::closed(3, 1e7))
                          : b.get_int("refinement", 4, core::Range::closed(0, 9));
    }
    if (b.has("velocity")) {
      for (const auto& el : b.sequence("velocity")) {
        try {
          bc.velocity.emplace_back(el.as_string(), consts);
        } catch (const core::ExpressionError& err) {
          el.error(std::string("expression does not parse: ") + err.what());
        }
      }
      if (static_cast<int>(bc.velocity.size()) != dim)
        b.error("velocity", "expected " + std::to_string(dim) + " components (expressions of t)");
    } else {
      for (int i = 0; i < dim; ++i) bc.velocity.emplace_back("0");
    }
    if (b.has("surface_velocity")) {
      for (const auto& el : b.sequence("surface_velocity")) {
        try {
          bc.surface_velocity.emplace_back(el.as_string(), consts);
        } catch (const core::ExpressionError& err) {
          el.error(std::string("expression does not parse: ") + err.what());
        }
      }
      if (static_cast<int>(bc.surface_velocity.size()) != dim)
        b.error("surface_velocity",
                "expected " + std::to_string(dim) + " components (expressions of x, y, z, t)");
    }
    if (auto f = b.optional_child("force")) {
      bc.monitor_force = true;
      bc.prefix = f->get_string("prefix", "");
      bc.reference_velocity = f->get_number("reference_velocity", 1.0, core::Range::positive());
      bc.reference_length = f->get_number("reference_length", 1.0, core::Range::positive());
      bc.depth = dim == 3 ? f->get_number("depth", 1.0, core::Range::positive()) : 1.0;
      if (!prefixes.insert(bc.prefix).second)
        f->error("prefix", "two force monitors with the same prefix '" + bc.prefix + "'");
    }
    require_finite_velocity(b, bc, dim, c.fluid.t_start);
    c.bodies.push_back(std::move(bc));
  }

  // The coupled interface (the structure's surface, handed over by the coupling).
  if (auto cp = e.optional_child("coupled")) {
    if (!coupled)
      e.error("coupled",
              "embedded.coupled describes the coupled structure's interface, but the scene has no "
              "coupling section");
    if (auto f = cp->optional_child("force")) {
      auto& m = c.coupled_force;
      m.enabled = true;
      m.prefix = f->get_string("prefix", "");
      m.reference_velocity = f->get_number("reference_velocity", 1.0, core::Range::positive());
      m.reference_length = f->get_number("reference_length", 1.0, core::Range::positive());
      m.depth = dim == 3 ? f->get_number("depth", 1.0, core::Range::positive()) : 1.0;
      if (!prefixes.insert(m.prefix).second)
        f->error("prefix", "two force monitors with the same prefix '" + m.prefix + "'");
      const auto names_with =
          f->has("with_bodies") ? f->get_strings("with_bodies") : std::vector<std::string>{};
      for (const auto& name : names_with) {
        int k = -1;
        for (size_t b = 0; b < c.bodies.size(); ++b)
          if (c.bodies[b].name == name) k = static_cast<int>(b);
        if (k < 0) f->error("with_bodies", "no embedded body named '" + name + "'");
        m.with_bodies.push_back(k);
      }
    }
  }
}

}  // namespace

XfemConfig parse_xfem_config(const core::ConfigNode& node, const core::FieldContext& ctx) {
  XfemConfig c;
  // Keys of the body-fitted fluid that have no meaning on a fixed cut mesh (before the fluid
  // keys are read, which would check them as for the body-fitted fluid).
  if (node.has("interface"))
    node.error("interface",
               "the XFEM fluid has no coupling face set: its coupling surface is the structure's "
               "interface (fields.structure.interface), embedded in the fluid mesh; remove "
               "fields.fluid.interface");
  if (node.has("mesh_motion") && node.get_word("mesh_motion", {"fixed", "ale"}) == "ale")
    node.error("mesh_motion",
               "the XFEM fluid's mesh is fixed (the structure cuts it); mesh_motion: ale is for "
               "the body-fitted fluid (discretization: body-fitted)");
  if (node.has("ale"))
    node.error("ale", "the XFEM fluid's mesh does not move: remove the 'ale' section");
  c.fluid = parse_fluid_config(node, ctx);
  const int dim = c.fluid.dim;
  if (!c.fluid.forces.empty())
    node.error("forces",
               "the XFEM fluid reports forces on its embedded bodies (embedded.bodies[].force), "
               "not reaction forces on mesh boundaries");
  if (c.fluid.pressure_fix_position)
    node.error("pressure_fix", "enclosed flows (pressure_fix) are not supported by the XFEM fluid");
  if (c.fluid.static_condensation)
    node.error("element", "static_condensation is not supported by the XFEM fluid");
  for (const auto& b : c.fluid.mesh.blocks) {
    const auto t = b.type;
    const bool ok = t == core::CellType::tri3 || t == core::CellType::quad4 ||
                    t == core::CellType::tet4 || t == core::CellType::hex8 ||
                    t == core::CellType::tri6 || t == core::CellType::quad9 ||
                    t == core::CellType::tet10 || t == core::CellType::hex27;
    if (!ok)
      node.error("mesh", "the XFEM fluid cuts tri3/6, quad4/9, tet4/10 and hex8/27 cells, not " +
                             std::string(core::cell_name(t)));
  }
  if (c.fluid.mesh.blocks.size() != 1)
    node.error("mesh", "the XFEM fluid needs a background mesh of one cell block");

  std::map<std::string, double> consts;
  if (auto k = node.optional_child("constants"))
    for (const auto& name : k->keys()) consts[name] = k->get_number(name);
  if (auto e = node.optional_child("embedded"))
    parse_embedded(*e, dim, ctx.coupled, consts, c);
  else if (!ctx.coupled)
    node.error("discretization",
               "an XFEM fluid alone (no coupling section) needs embedded bodies "
               "(embedded.bodies)");
  return c;
}

}  // namespace fsci::fluid::xfem
