// Parsing of `fields.fluid` (docs/config/fluid.md). Every check that can fail on user input
// happens here, before any assembly: the mesh, the names of its boundaries, numbers and ranges,
// expressions, monitor points.
#include "fluid/FluidConfig.hpp"

#include <algorithm>
#include <set>

#include "core/config/SolverConfig.hpp"
#include "core/fem/InputPoints.hpp"
#include "core/mesh/MeshFromConfig.hpp"
#include "core/mesh/PointLocator.hpp"
#include "fluid/FluidAssembler.hpp"

namespace fsci::fluid {

namespace {

using core::ConfigNode;
using core::Expression;
using Constants = std::map<std::string, double>;

Expression compile(const ConfigNode& el, const std::string& text, const Constants& consts) {
  try {
    return Expression(text, consts);
  } catch (const core::ExpressionError& e) {
    el.error("expression '" + text + "' does not parse: " + e.what());
  }
}

// A scalar expression: a number or a string of x, y, z, t and the section's constants.
Expression scalar_expression(const ConfigNode& el, const Constants& consts) {
  if (!el.is_scalar()) el.error("expected a number or an expression string");
  return compile(el, el.as_string(), consts);
}

// A scalar expression under a key.
Expression keyed_expression(const ConfigNode& n, const std::string& key, const Constants& consts) {
  const std::string text = n.get_string(key);
  try {
    return Expression(text, consts);
  } catch (const core::ExpressionError& e) {
    n.error(key, "expression '" + text + "' does not parse: " + e.what());
  }
}

// A list of `dim` expressions; with allow_free, `free` (or null) leaves a component unset.
std::vector<std::optional<Expression>> vector_expression(const ConfigNode& n,
                                                         const std::string& key, int dim,
                                                         bool allow_free, const Constants& consts) {
  if (!n.has(key)) n.error("missing required key '" + key + "'");
  auto els = n.sequence(key);
  if (static_cast<int>(els.size()) != dim)
    n.error(key, "expected a list of " + std::to_string(dim) + " components (one per dimension)" +
                     ", got " + std::to_string(els.size()));
  std::vector<std::optional<Expression>> out;
  for (const auto& el : els) {
    const bool null = el.yaml().IsNull();
    if (null || (el.is_scalar() && el.as_string() == "free")) {
      if (!allow_free) el.error("a value is required here ('free' is only allowed for Dirichlet)");
      out.emplace_back(std::nullopt);
    } else {
      out.emplace_back(scalar_expression(el, consts));
    }
  }
  return out;
}

std::vector<Expression> full_vector(const ConfigNode& n, const std::string& key, int dim,
                                    const Constants& consts) {
  std::vector<Expression> out;
  for (auto& e : vector_expression(n, key, dim, false, consts)) out.push_back(*e);
  return out;
}

// Nodes of a named face set or node set; an InputError naming what exists otherwise.
std::vector<int> boundary_nodes(const core::Mesh& mesh, const ConfigNode& n, const std::string& key,
                                bool faces_only) {
  const std::string name = n.get_string(key);
  if (mesh.find_face_set(name)) return mesh.face_set_nodes(name);
  if (!faces_only)
    if (const auto* ns = mesh.find_node_set(name)) return *ns;
  std::vector<std::string> all;
  for (const auto& [k, v] : mesh.face_sets) all.push_back(k);
  if (!faces_only)
    for (const auto& [k, v] : mesh.node_sets) all.push_back(k);
  const std::string hint = core::closest_match(name, all);
  std::string msg = "boundary '" + name + "' does not exist in the fluid mesh; face sets: " +
                    (mesh.face_set_names().empty() ? "(none)" : mesh.face_set_names());
  if (!faces_only)
    msg += "; node sets: " + (mesh.node_set_names().empty() ? "(none)" : mesh.node_set_names());
  if (!hint.empty()) msg += "; did you mean '" + hint + "'?";
  n.error(key, msg);
}

// The expression at `key` of `n` (or the list element `index` of it) must be finite at the points
// where the fluid evaluates it, at the start time.
void require_finite(const Expression& e, const std::vector<double>& xyz, const FluidConfig& c,
                    const ConfigNode& n, const std::string& key, int index,
                    const std::string& where) {
  const auto msg = core::non_finite_at(e, xyz, c.t_start, c.dim);
  if (!msg) return;
  const std::string text = *msg + " (" + where +
                           "); give an expression that is finite everywhere it applies at the "
                           "start time";
  if (index < 0) n.error(key, text);
  n.sequence(key)[index].error(text);
}

void require_finite(const std::vector<Expression>& v, const std::vector<double>& xyz,
                    const FluidConfig& c, const ConfigNode& n, const std::string& key,
                    const std::string& where) {
  for (size_t i = 0; i < v.size(); ++i)
    require_finite(v[i], xyz, c, n, key, static_cast<int>(i), where);
}

std::array<double, 3> position3(const ConfigNode& n, const std::string& key, int dim) {
  auto v = n.get_numbers(key, dim);
  std::array<double, 3> x{0, 0, 0};
  for (int i = 0; i < dim; ++i) x[i] = v[i];
  return x;
}

}  // namespace

FluidConfig parse_fluid_config(const ConfigNode& node, const core::FieldContext& ctx) {
  FluidConfig c;
  c.dim = ctx.dimension;
  c.t_start = ctx.t_start;
  const int dim = c.dim;
  if (dim != 2 && dim != 3) node.error("the fluid field needs dimension 2 or 3");

  // Named constants usable in every expression of the section.
  Constants consts;
  if (auto k = node.optional_child("constants"))
    for (const auto& name : k->keys()) consts[name] = k->get_number(name);

  c.mesh = core::mesh_from_config(node.child("mesh"), dim, ctx.config_dir);

  c.density = node.get_number("density", 1.0, core::Range::positive());
  const bool has_nu = node.one_of({"viscosity", "dynamic_viscosity"}, true,
                                  " (kinematic nu or dynamic mu)") == "viscosity";
  c.viscosity = has_nu ? c.density * node.get_number("viscosity", core::Range::positive())
                       : node.get_number("dynamic_viscosity", core::Range::positive());

  // Element technology.
  {
    auto e = node.optional_child("element");
    const std::string tech =
        e ? e->get_word("technology", {"stabilized", "taylor-hood"}, "stabilized") : "stabilized";
    c.technology =
        tech == "stabilized" ? ElementTechnology::stabilized : ElementTechnology::taylor_hood;
    const std::string form =
        e ? e->get_word("viscous_form", {"laplacian", "symmetric"}, "laplacian") : "laplacian";
    c.viscous_form = form == "laplacian" ? ViscousForm::laplacian : ViscousForm::symmetric;
    if (e) c.quadrature_degree = e->get_int("quadrature_degree", 0, core::Range::closed(0, 19));
    if (e) c.static_condensation = e->get_bool("static_condensation", false);
    for (const auto& b : c.mesh.blocks) {
      std::string why;
      if (!supports_cell_type(c.technology, b.type, &why))
        node.error("mesh", "cell type " + std::string(core::cell_name(b.type)) + " of block '" +
                               b.name + "' cannot be used with element technology '" + tech +
                               "': " + why);
    }
  }
  // Stabilization: on by default for equal order, off for Taylor-Hood.
  {
    const bool def = c.technology == ElementTechnology::stabilized;
    auto s = node.optional_child("stabilization");
    auto& p = c.stabilization;
    p.supg = s ? s->get_bool("supg", def) : def;
    p.pspg = s ? s->get_bool("pspg", def) : def;
    p.grad_div = s ? s->get_bool("grad_div", def) : def;
    if (s) {
      p.c_i = s->get_number("c_i", p.c_i, core::Range::positive());
      p.include_dt = s->get_bool("include_dt", p.include_dt);
    }
    if (c.technology == ElementTechnology::stabilized && !p.pspg)
      node.error("stabilization",
                 "equal-order elements need pspg: true (they are not inf-sup "
                 "stable); use element.technology: taylor-hood otherwise");
  }
  // Time integration.
  if (auto t = node.optional_child("time_integration")) {
    const std::string s = t->get_word("scheme", {"stationary", "theta", "bdf2"}, "stationary");
    c.scheme = s == "stationary" ? TimeScheme::stationary
               : s == "theta"    ? TimeScheme::theta
                                 : TimeScheme::bdf2;
    if (c.scheme == TimeScheme::theta)
      c.theta = t->get_number("theta", 0.5, core::Range::open_closed(0.0, 1.0));
    if (c.scheme != TimeScheme::stationary)
      c.start_with_backward_euler =
          t->get_word("start", {"backward-euler", "direct"}, "backward-euler") == "backward-euler";
  }
  // Nonlinear iteration.
  {
    auto n = node.optional_child("nonlinear");
    const std::string lin =
        n ? n->get_word("linearization", {"newton", "picard"}, "newton") : "newton";
    c.linearization = lin == "newton" ? Linearization::newton : Linearization::picard;
    if (n) {
      c.picard_iterations = n->get_int("picard_iterations", 0, core::Range::closed(0, 1000));
      c.stokes_initial_guess = n->get_bool("stokes_initial_guess", false);
    }
  }
  core::NewtonParams nd;
  nd.max_iterations = 20;
  nd.abs_residual = 1e-11;
  nd.rel_residual = 1e-10;
  c.newton = core::parse_newton(ctx, "fluid", nd, {"velocity", "pressure", "multipliers"});
  c.linear = core::parse_linear_solver(ctx, "fluid", core::LinearSolverParams{});

  std::vector<std::array<char, 3>> fixed(c.mesh.num_nodes(), {0, 0, 0});
  // Mesh motion (the interface is parsed below, after the Dirichlet conditions).
  c.mesh_motion = node.get_word("mesh_motion", {"fixed", "ale"}, "fixed") == "ale"
                      ? MeshMotionKind::ale
                      : MeshMotionKind::fixed;
  if (auto a = node.optional_child("ale")) {
    if (c.mesh_motion != MeshMotionKind::ale)
      node.error("ale", "an 'ale' section needs mesh_motion: ale");
    c.ale.poisson = a->get_number("poisson", c.ale.poisson, core::Range{-1.0, 0.5, true, true});
    c.ale.distance_stiffening =
        a->get_number("distance_stiffening", c.ale.distance_stiffening, core::Range::closed(0, 4));
    c.ale.jacobian_stiffening =
        a->get_number("jacobian_stiffening", c.ale.jacobian_stiffening, core::Range::closed(0, 4));
    c.interface_velocity = a->get_word("interface_velocity", {"mesh", "given"}, "mesh") == "mesh"
                               ? InterfaceVelocity::mesh
                               : InterfaceVelocity::given;
  }

  // Boundary conditions.
  for (const auto& d : node.sequence("dirichlet")) {
    DirichletCondition bc;
    bc.boundary = d.get_string("boundary");
    bc.nodes = boundary_nodes(c.mesh, d, "boundary", false);
    bc.value = vector_expression(d, "velocity", dim, true, consts);
    const auto xyz = core::node_points(c.mesh, bc.nodes);
    for (int i = 0; i < dim; ++i)
      if (bc.value[i])
        require_finite(*bc.value[i], xyz, c, d, "velocity", i,
                       "at a node of boundary '" + bc.boundary + "'");
    for (int n : bc.nodes)
      for (int i = 0; i < dim; ++i)
        if (bc.value[i]) fixed[n][i] = 1;
    c.dirichlet.push_back(std::move(bc));
  }
  // The coupling interface: face sets by name (one or a list), all of one face type.
  if (node.has("interface")) {
    const YAML::Node v = node.yaml()["interface"];
    std::vector<std::pair<std::string, core::SourceLocation>> names;
    if (v.IsScalar()) {
      names.emplace_back(node.get_string("interface"), node.location("interface"));
    } else {
      const auto items = node.sequence("interface");
      if (items.empty()) node.error("interface", "list at least one face set");
      for (const auto& el : items) names.emplace_back(el.as_string(), el.location());
    }
    for (const auto& [name, where] : names) {
      const core::CellBlock* fs = c.mesh.find_face_set(name);
      if (!fs) {
        std::vector<std::string> all;
        for (const auto& [k, b] : c.mesh.face_sets) all.push_back(k);
        const std::string hint = core::closest_match(name, all);
        throw core::InputError(where, "interface '" + name +
                                          "' is not a face set of the fluid mesh; face sets: " +
                                          c.mesh.face_set_names() +
                                          (hint.empty() ? "" : "; did you mean '" + hint + "'?"));
      }
      if (std::find(c.interface.begin(), c.interface.end(), name) != c.interface.end())
        throw core::InputError(where, "face set '" + name + "' listed twice");
      if (!c.interface.empty() && fs->type != c.mesh.find_face_set(c.interface[0])->type)
        throw core::InputError(
            where, "the interface face sets must have one face type; '" + name + "' has " +
                       std::string(core::cell_name(fs->type)) + ", '" + c.interface[0] + "' " +
                       std::string(core::cell_name(c.mesh.find_face_set(c.interface[0])->type)));
      c.interface.push_back(name);
      const auto nodes = c.mesh.face_set_nodes(name);
      c.interface_nodes.insert(c.interface_nodes.end(), nodes.begin(), nodes.end());
    }
    std::sort(c.interface_nodes.begin(), c.interface_nodes.end());
    c.interface_nodes.erase(std::unique(c.interface_nodes.begin(), c.interface_nodes.end()),
                            c.interface_nodes.end());
    for (int n : c.interface_nodes)
      for (int i = 0; i < dim; ++i) fixed[n][i] = 1;
  }
  for (const auto& d : node.sequence("traction")) {
    TractionCondition bc;
    bc.boundary = d.get_string("boundary");
    boundary_nodes(c.mesh, d, "boundary", true);
    bc.value = full_vector(d, "value", dim, consts);
    require_finite(bc.value, core::face_points(c.mesh, *c.mesh.find_face_set(bc.boundary)), c, d,
                   "value", "on face set '" + bc.boundary + "'");
    c.traction.push_back(std::move(bc));
  }
  std::vector<double> volume;  // every node and Gauss point, computed when first needed
  auto volume_points = [&]() -> const std::vector<double>& {
    if (volume.empty()) volume = core::cell_points(c.mesh);
    return volume;
  };
  const std::string inside = "inside the fluid";
  if (node.has("body_force")) {
    c.body_force = full_vector(node, "body_force", dim, consts);
    require_finite(c.body_force, volume_points(), c, node, "body_force", inside);
  }
  if (auto ini = node.optional_child("initial")) {
    if (ini->has("velocity")) {
      c.initial_velocity = full_vector(*ini, "velocity", dim, consts);
      require_finite(c.initial_velocity, volume_points(), c, *ini, "velocity", inside);
    }
    if (ini->has("pressure")) {
      c.initial_pressure = keyed_expression(*ini, "pressure", consts);
      require_finite(*c.initial_pressure, volume_points(), c, *ini, "pressure", -1, inside);
    }
  }
  if (auto pf = node.optional_child("pressure_fix")) {
    c.pressure_fix_position = position3(*pf, "position", dim);
    // The nearest pressure node of a point outside the fluid is some boundary node: say so.
    if (!core::PointLocator(c.mesh, 1e-8).locate(*c.pressure_fix_position))
      pf->error("position",
                "the point lies outside the fluid mesh; give a point inside the fluid (the "
                "pressure is fixed at the pressure node nearest to it)");
    if (pf->has("value")) {
      c.pressure_fix_value = keyed_expression(*pf, "value", consts);
      const auto& x = *c.pressure_fix_position;
      require_finite(c.pressure_fix_value, {x[0], x[1], x[2]}, c, *pf, "value", -1,
                     "at the pressure_fix position");
    }
  }

  // Monitors.
  std::set<std::string> names;
  for (const auto& f : node.sequence("forces")) {
    ForceMonitor m;
    m.boundary = f.get_string("boundary");
    m.nodes = boundary_nodes(c.mesh, f, "boundary", false);
    m.prefix = f.get_string("prefix", "");
    m.reference_velocity = f.get_number("reference_velocity", 1.0, core::Range::positive());
    m.reference_length = f.get_number("reference_length", 1.0, core::Range::positive());
    m.depth = dim == 3 ? f.get_number("depth", 1.0, core::Range::positive()) : 1.0;
    for (int n : m.nodes)
      for (int i = 0; i < dim; ++i)
        if (!fixed[n][i])
          f.error("boundary",
                  "forces are the reaction forces of a Dirichlet boundary, but "
                  "boundary '" +
                      m.boundary +
                      "' has velocity components that neither a "
                      "dirichlet entry nor the interface prescribes");
    if (!names.insert(m.prefix).second)
      f.error("prefix", "two force monitors with the same prefix '" + m.prefix + "'");
    c.forces.push_back(std::move(m));
  }
  const auto pts = node.sequence("points");
  if (!pts.empty()) {
    core::PointLocator loc(c.mesh, 1e-8);
    for (const auto& p : pts) {
      PointMonitor m;
      m.name = p.get_string("name");
      m.position = position3(p, "position", dim);
      const std::string q = p.get_word(
          "quantity", {"pressure", "velocity_x", "velocity_y", "velocity_z"}, "pressure");
      m.quantity = q == "pressure"     ? PointQuantity::pressure
                   : q == "velocity_x" ? PointQuantity::velocity_x
                   : q == "velocity_y" ? PointQuantity::velocity_y
                                       : PointQuantity::velocity_z;
      if (m.quantity == PointQuantity::velocity_z && dim == 2)
        p.error("quantity", "velocity_z needs a 3D scene");
      if (!loc.locate(m.position)) p.error("position", "the point lies outside the fluid mesh");
      if (!names.insert("point:" + m.name).second)
        p.error("name", "two points named '" + m.name + "'");
      c.points.push_back(m);
    }
  }
  if (auto o = node.optional_child("output")) {
    if (o->has("fields")) {
      c.output_fields = o->get_strings("fields");
      for (const auto& f : c.output_fields)
        if (f != "velocity" && f != "pressure")
          o->error("fields", "unknown output field '" + f + "' (available: velocity, pressure)");
    }
  }
  return c;
}

}  // namespace fsci::fluid
