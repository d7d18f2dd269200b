// Phase 1 (parse_structure_config: every key of fields.structure checked, InputErrors with
// file:line:column) and phase 2 (make_structure_field) of the structure field.
#include "structure/StructureFieldFactory.hpp"

#include <algorithm>
#include <cstdlib>
#include <functional>

#include "core/config/SolverConfig.hpp"
#include "core/expr/Expression.hpp"
#include "core/log/Log.hpp"
#include "core/mesh/CellLength.hpp"
#include "core/mesh/MeshFromConfig.hpp"
#include "core/mesh/PointLocator.hpp"
#include "structure/StartValueCheck.hpp"

namespace fsci::structure {

namespace {

// From this Poisson ratio on, standard linear cells lock noticeably (Cook's membrane, quad4
// 16 x 16 at 0.499: -10 % and more, tests/structure/verification/locking_test.cpp).
constexpr double kLockingPoissonRatio = 0.49;
// From this cell aspect ratio on, linear cells that bend lock (shear locking): a hex8 cantilever
// with cells 100 times longer than thick deflects 76 % too little, with cubes 3 %
// (tests/structure/verification/extremes_test.cpp). Lower ratios lock too, less; the graded
// contact meshes (configs/hertz-2d.yaml: up to 37.5, under compression, not bending) stay quiet.
constexpr double kLockingAspectRatio = 50;

using core::ConfigNode;
using core::InputError;
using core::Range;

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s.empty() ? "(none)" : s;
}

// A number (plain YAML scalar) or an expression string in x, y, z, t.
ScalarFunction scalar_function(const YAML::Node& v, const core::SourceLocation& where,
                               const std::string& what) {
  if (!v.IsScalar())
    throw InputError(where, what + ": expected a number or an expression string in x, y, z, t");
  const std::string& s = v.Scalar();
  if (v.Tag() != "!") {
    char* end = nullptr;
    const double d = std::strtod(s.c_str(), &end);
    if (end != s.c_str() && *end == '\0') return ScalarFunction(d);
  }
  try {
    return ScalarFunction(core::Expression(s));
  } catch (const core::ExpressionError& e) {
    throw InputError(where, what + ": " + e.what());
  }
}

ScalarFunction scalar_at(const ConfigNode& n, const std::string& key, const std::string& what) {
  if (!n.has(key)) n.error("missing required key '" + key + "'");
  return scalar_function(n.yaml()[key], n.location(key), n.path() + "." + key + " (" + what + ")");
}

// `dim` entries, each a number or an expression; z is zero in 2D.
VectorFunction vector_at(const ConfigNode& n, const std::string& key, int dim,
                         const std::string& what) {
  const auto elems = n.sequence(key);
  if (static_cast<int>(elems.size()) != dim)
    n.error(key, "expected " + std::to_string(dim) + " components [" +
                     (dim == 2 ? "x, y" : "x, y, z") + "] (" + what + "), got " +
                     std::to_string(elems.size()));
  std::array<ScalarFunction, 3> c;
  for (int i = 0; i < dim; ++i)
    c[i] =
        scalar_function(elems[i].yaml(), elems[i].location(), elems[i].path() + " (" + what + ")");
  return VectorFunction(std::move(c));
}

int component_index(const std::string& word, int dim, const core::SourceLocation& where) {
  static const std::vector<std::string> names = {"x", "y", "z"};
  for (int i = 0; i < dim; ++i)
    if (word == names[i]) return i;
  throw InputError(where, "component '" + word + "' must be one of: " +
                              (dim == 2 ? std::string("x, y") : std::string("x, y, z")));
}

// The face set (or, if allowed, node set) `key` names, in the body `body:` names or in the only
// body that has it.
BoundaryRef boundary_at(const ConfigNode& n, const std::string& key,
                        const std::vector<BodyConfig>& bodies, bool allow_node_set) {
  const std::string name = n.get_string(key);
  std::vector<int> candidates;
  if (n.has("body")) {
    const std::string bn = n.get_string("body");
    std::vector<std::string> names;
    for (size_t i = 0; i < bodies.size(); ++i) {
      names.push_back(bodies[i].name);
      if (bodies[i].name == bn) candidates.push_back(static_cast<int>(i));
    }
    if (candidates.empty())
      n.error("body", "no body named '" + bn + "' (bodies: " + join(names) + ")");
  } else {
    for (size_t i = 0; i < bodies.size(); ++i) candidates.push_back(static_cast<int>(i));
  }
  std::vector<BoundaryRef> found;
  for (int b : candidates) {
    const core::Mesh& m = bodies[b].mesh;
    if (m.find_face_set(name)) {
      found.push_back({b, name, true});
    } else if (allow_node_set && m.find_node_set(name)) {
      found.push_back({b, name, false});
    }
  }
  if (found.size() == 1) return found[0];
  if (found.empty()) {
    std::string avail;
    for (int b : candidates) {
      const core::Mesh& m = bodies[b].mesh;
      avail += (avail.empty() ? "" : "; ") + std::string("body '") + bodies[b].name +
               "': face sets " + m.face_set_names();
      if (allow_node_set) avail += ", node sets " + m.node_set_names();
    }
    n.error(key, "no " + std::string(allow_node_set ? "face set or node set" : "face set") +
                     " named '" + name + "' (available: " + avail + ")");
  }
  n.error(key, "'" + name + "' exists in several bodies; add 'body: <name>' to choose one");
}

MaterialParams parse_material(const ConfigNode& m, bool dynamic) {
  MaterialParams p;
  const std::string model = m.get_word("model", {"linear", "stvk", "neo-hooke"});
  p.model = model == "linear" ? MaterialModel::linear
                              : (model == "stvk" ? MaterialModel::stvk : MaterialModel::neo_hooke);
  p.elastic.youngs_modulus = m.get_number("youngs_modulus", Range::positive());
  const double nu = m.get_number("poisson_ratio");
  if (!(nu > -1.0 && nu < 0.5))
    m.error("poisson_ratio",
            "poisson_ratio must lie in (-1, 0.5), got " + std::to_string(nu) +
                (nu >= 0.5 ? " (0.5 is exactly incompressible, which a displacement formulation "
                             "cannot represent; use e.g. 0.499 with technology: fbar)"
                           : ""));
  p.elastic.poisson_ratio = nu;
  const bool has_density = m.has("density");
  p.density = m.get_number("density", 0.0, Range::non_negative());
  if (dynamic && p.density <= 0) {
    const std::string msg = "a dynamic analysis needs 'density' > 0 for every body";
    if (has_density) m.error("density", msg);
    m.error(msg);
  }
  return p;
}

BodyConfig parse_body(const ConfigNode& n, int index, const core::FieldContext& ctx, bool dynamic) {
  BodyConfig b;
  b.where = n.location();
  b.name = n.get_string("name", index == 0 ? "body" : "body" + std::to_string(index));
  if (b.name.empty() || b.name.find('/') != std::string::npos)
    n.error("name", "a body name must be non-empty and contain no '/'");
  b.mesh = core::mesh_from_config(n.child("mesh"), ctx.dimension, ctx.config_dir);
  b.material = parse_material(n.child("material"), dynamic);
  const std::string tech = n.get_word("technology", {"standard", "fbar"}, "standard");
  b.technology = tech == "fbar" ? Technology::fbar : Technology::standard;
  for (const auto& blk : b.mesh.blocks)
    if (!technology_supported(blk.type, b.technology))
      n.error("technology", "fbar is implemented for quad4 and hex8 cells only; block '" +
                                blk.name + "' has " + std::string(core::cell_name(blk.type)) +
                                " (quadratic cells do not lock: use technology: standard)");
  if (n.has("quadrature_degree"))
    b.quadrature_degree = n.get_int("quadrature_degree", Range::closed(1, 20));
  // Nearly incompressible: linear cells without F-bar lock (the displacement comes out far too
  // small, silently), so say so before the run.
  const double nu = b.material.elastic.poisson_ratio;
  if (nu >= kLockingPoissonRatio && b.technology == Technology::standard)
    for (const auto& blk : b.mesh.blocks)
      if (core::cell_order(blk.type) == 1) {
        const bool fbar = technology_supported(blk.type, Technology::fbar);
        core::logger("structure")
            ->warn(
                "{}: poisson_ratio = {} with standard {} cells: linear cells lock near "
                "incompressibility (volumetric locking: displacements far too small); use {}",
                n.path(), nu, core::cell_name(blk.type),
                fbar ? "technology: fbar, or quadratic cells"
                     : "quadratic cells (tri6, tet10; or quad4/hex8 with technology: fbar)");
        break;
      }
  // Long, thin linear cells: bending makes them shear (parasitic shear), the same silent
  // stiffening, with or without F-bar (which cures volumetric locking only); say so before the run.
  bool linear = false;
  for (const auto& blk : b.mesh.blocks) linear = linear || core::cell_order(blk.type) == 1;
  const double aspect = linear ? core::largest_cell_aspect_ratio(b.mesh) : 0.0;
  if (aspect >= kLockingAspectRatio)
    core::logger("structure")
        ->warn(
            "{}: cells of aspect ratio up to {:.3g}: long, thin linear cells lock if the body "
            "bends (shear locking, with or without F-bar: bending deflections far too small); "
            "use quadratic cells (quad9, hex27, tri6, tet10), or more cells along the long side",
            n.path(), aspect);
  return b;
}

DirichletConfig parse_dirichlet(const ConfigNode& n, const std::vector<BodyConfig>& bodies,
                                int dim) {
  DirichletConfig d;
  d.where = n.location();
  d.boundary = boundary_at(n, "boundary", bodies, true);
  if (n.has("components")) {
    for (const auto& el : n.sequence("components")) {
      const int c = component_index(el.as_string(), dim, el.location());
      if (std::find(d.components.begin(), d.components.end(), c) != d.components.end())
        throw InputError(el.location(), "component '" + el.as_string() + "' is listed twice");
      d.components.push_back(c);
    }
    if (d.components.empty()) n.error("components", "list at least one component");
  } else {
    for (int i = 0; i < dim; ++i) d.components.push_back(i);
  }
  const int nc = static_cast<int>(d.components.size());
  if (!n.has("value")) {
    d.values.assign(nc, ScalarFunction(0.0));
  } else if (n.yaml()["value"].IsSequence()) {
    const auto elems = n.sequence("value");
    if (static_cast<int>(elems.size()) != nc)
      n.error("value", "give one value per component (" + std::to_string(nc) + "), got " +
                           std::to_string(elems.size()));
    for (const auto& el : elems)
      d.values.push_back(scalar_function(el.yaml(), el.location(), el.path() + " (displacement)"));
  } else {
    const ScalarFunction v = scalar_at(n, "value", "displacement");
    d.values.assign(nc, v);
  }
  return d;
}

NeumannConfig parse_neumann(const ConfigNode& n, const std::vector<BodyConfig>& bodies, int dim) {
  NeumannConfig c;
  c.where = n.location();
  c.boundary = boundary_at(n, "boundary", bodies, false);
  const std::string type = n.get_word("type", {"dead-traction", "follower-pressure"});
  if (type == "dead-traction") {
    c.type = NeumannType::dead_traction;
    c.traction = vector_at(n, "value", dim, "traction per reference area");
  } else {
    c.type = NeumannType::follower_pressure;
    c.pressure = scalar_at(n, "value", "pressure");
  }
  return c;
}

MonitorConfig parse_monitor(const ConfigNode& n, const std::vector<BodyConfig>& bodies, int dim) {
  static const std::vector<std::string> words = {
      "displacement",   "velocity",      "acceleration", "position",         "reaction",
      "kinetic_energy", "strain_energy", "total_energy", "newton_iterations"};
  MonitorConfig m;
  m.name = n.get_string("name");
  if (m.name.empty()) n.error("name", "a monitor column needs a name");
  const std::string q = n.get_word("quantity", words);
  m.quantity =
      static_cast<MonitorQuantity>(std::find(words.begin(), words.end(), q) - words.begin());
  const bool global = m.quantity == MonitorQuantity::kinetic_energy ||
                      m.quantity == MonitorQuantity::strain_energy ||
                      m.quantity == MonitorQuantity::total_energy ||
                      m.quantity == MonitorQuantity::newton_iterations;
  if (global) return m;
  m.component = component_index(n.get_string("component"), dim, n.location("component"));
  const bool has_point = n.has("point"), has_boundary = n.has("boundary");
  if (has_point == has_boundary)
    n.error("monitor '" + m.name + "' needs exactly one of 'point' or 'boundary'");
  if (has_boundary) {
    m.boundary = boundary_at(n, "boundary", bodies, true);
    return m;
  }
  if (m.quantity == MonitorQuantity::reaction)
    n.error("point", "a reaction is summed over a 'boundary' (the supported face or node set)");
  const auto p = n.get_numbers("point", dim);
  std::array<double, 3> x{0, 0, 0};
  for (int i = 0; i < dim; ++i) x[i] = p[i];
  bool inside = false;
  for (const auto& b : bodies)
    inside = inside || core::PointLocator(b.mesh, 1e-8).locate(x).has_value();
  if (!inside) n.error("point", "the point lies outside every body's mesh");
  m.point = x;
  return m;
}

// The user chose a linear solver (solver.structure.linear.type or solver.linear.type).
std::optional<core::SourceLocation> linear_type_location(const core::FieldContext& ctx) {
  if (!ctx.solver) return std::nullopt;
  const ConfigNode& s = *ctx.solver;
  if (!s.is_map()) return std::nullopt;
  if (auto own = s.optional_child("structure"))
    if (auto lin = own->optional_child("linear"))
      if (lin->has("type")) return lin->location("type");
  if (auto lin = s.optional_child("linear"))
    if (lin->has("type")) return lin->location("type");
  return std::nullopt;
}

}  // namespace

StructureConfig parse_structure_config(const ConfigNode& s, const core::FieldContext& ctx) {
  StructureConfig c;
  c.dim = ctx.dimension;
  if (c.dim != 2 && c.dim != 3)
    s.error("the structure field needs dimension 2 (plane strain) or 3");
  c.t_start = ctx.t_start;
  c.dynamic = s.get_word("analysis", {"static", "dynamic"}, "static") == "dynamic";

  const auto bodies = s.sequence("bodies");
  if (bodies.empty()) s.error("bodies", "list at least one body (name, mesh, material)");
  for (size_t i = 0; i < bodies.size(); ++i) {
    c.bodies.push_back(parse_body(bodies[i], static_cast<int>(i), ctx, c.dynamic));
    for (size_t j = 0; j < i; ++j)
      if (c.bodies[j].name == c.bodies[i].name)
        bodies[i].error("name", "two bodies are named '" + c.bodies[i].name + "'");
  }
  for (const auto& n : s.sequence("dirichlet"))
    c.dirichlet.push_back(parse_dirichlet(n, c.bodies, c.dim));
  for (const auto& n : s.sequence("neumann"))
    c.neumann.push_back(parse_neumann(n, c.bodies, c.dim));
  if (s.has("body_force"))
    c.body_force = vector_at(s, "body_force", c.dim, "force per reference volume");
  if (s.has("gravity")) c.gravity = vector_at(s, "gravity", c.dim, "acceleration");
  if (auto ini = s.optional_child("initial")) {
    if (ini->has("displacement"))
      c.initial_displacement = vector_at(*ini, "displacement", c.dim, "initial displacement");
    if (ini->has("velocity")) {
      if (!c.dynamic) ini->error("velocity", "an initial velocity needs analysis: dynamic");
      c.initial_velocity = vector_at(*ini, "velocity", c.dim, "initial velocity");
    }
  }
  if (auto in = s.optional_child("integrator")) {
    const std::string scheme =
        in->get_word("scheme", {"generalized-alpha", "newmark"}, "generalized-alpha");
    if (scheme == "generalized-alpha") {
      c.integrator.scheme = IntegratorScheme::generalized_alpha;
      c.integrator.rho_inf = in->get_number("rho_inf", 1.0, Range::closed(0.0, 1.0));
      for (const char* k : {"beta", "gamma"})
        if (in->has(k))
          in->error(k, std::string(k) +
                           " follows from rho_inf for generalized-alpha; "
                           "use scheme: newmark to set beta and gamma");
    } else {
      c.integrator.scheme = IntegratorScheme::newmark;
      c.integrator.beta = in->get_number("beta", 0.25, Range::open_closed(0.0, 0.5));
      c.integrator.gamma = in->get_number("gamma", 0.5, Range::closed(0.0, 1.5));
      if (in->has("rho_inf")) in->error("rho_inf", "rho_inf belongs to scheme: generalized-alpha");
    }
  }
  if (s.has("interface")) {
    // A face set name (`interface: right`), {body, boundary}, or a list of either.
    using Fail = std::function<void(const std::string&)>;
    auto by_name = [&](const std::string& name, const Fail& fail) {
      std::vector<BoundaryRef> found;
      for (size_t b = 0; b < c.bodies.size(); ++b)
        if (c.bodies[b].mesh.find_face_set(name))
          found.push_back({static_cast<int>(b), name, true});
      if (found.size() != 1) {
        std::string avail;
        for (const auto& b : c.bodies)
          avail += (avail.empty() ? "" : "; ") + b.name + ": " + b.mesh.face_set_names();
        fail(found.empty() ? "no face set named '" + name + "' (available: " + avail + ")"
                           : "'" + name +
                                 "' exists in several bodies; write "
                                 "{body: <name>, boundary: " +
                                 name + "}");
      }
      return found[0];
    };
    auto add = [&](const BoundaryRef& r, const Fail& fail) {
      const core::CellType type = c.bodies[r.body].mesh.find_face_set(r.name)->type;
      if (!c.interface.empty()) {
        const auto& first = c.interface.front();
        const core::CellType t0 = c.bodies[first.body].mesh.find_face_set(first.name)->type;
        if (type != t0)
          fail("the interface face sets must have one face type; '" + r.name + "' has " +
               std::string(core::cell_name(type)) + ", '" + first.name + "' " +
               std::string(core::cell_name(t0)));
      }
      for (const auto& o : c.interface)
        if (o.body == r.body && o.name == r.name) fail("face set '" + r.name + "' listed twice");
      c.interface.push_back(r);
    };
    const YAML::Node v = s.yaml()["interface"];
    if (v.IsScalar()) {
      const Fail fail = [&](const std::string& m) { s.error("interface", m); };
      add(by_name(v.Scalar(), fail), fail);
    } else if (v.IsMap()) {
      const ConfigNode in = s.child("interface");
      add(boundary_at(in, "boundary", c.bodies, false), [&](const std::string& m) { in.error(m); });
    } else {
      const auto items = s.sequence("interface");
      if (items.empty()) s.error("interface", "list at least one face set");
      for (const auto& el : items) {
        const Fail fail = [&](const std::string& m) { el.error(m); };
        add(el.is_scalar() ? by_name(el.as_string(), fail)
                           : boundary_at(el, "boundary", c.bodies, false),
            fail);
      }
    }
  }
  for (const auto& n : s.sequence("monitor")) {
    c.monitors.push_back(parse_monitor(n, c.bodies, c.dim));
    for (size_t j = 0; j + 1 < c.monitors.size(); ++j)
      if (c.monitors[j].name == c.monitors.back().name)
        n.error("name", "two monitor columns are named '" + c.monitors.back().name + "'");
  }
  if (auto out = s.optional_child("output")) {
    if (out->has("fields")) {
      static const std::vector<std::string> words = {"displacement", "velocity", "acceleration",
                                                     "stress", "von_mises"};
      auto& o = c.output;
      o.displacement = o.velocity = o.acceleration = o.stress = o.von_mises = false;
      for (const auto& el : out->sequence("fields")) {
        const std::string w = el.as_string();
        if (std::find(words.begin(), words.end(), w) == words.end())
          throw InputError(el.location(),
                           "output field '" + w + "' must be one of: " + join(words));
        o.displacement |= w == "displacement";
        o.velocity |= w == "velocity";
        o.acceleration |= w == "acceleration";
        o.stress |= w == "stress";
        o.von_mises |= w == "von_mises";
      }
    }
    const std::string r = out->get_word("stress_recovery", {"cell", "nodal", "both"}, "both");
    c.output.recovery = r == "cell" ? StressRecovery::cell
                                    : (r == "nodal" ? StressRecovery::nodal : StressRecovery::both);
  }

  // Solver settings (solver.structure.* over solver.*).
  // The defaults of core::NewtonParams: relative residual 1e-8, relative increment 1e-10, no
  // absolute floors (they would depend on the units), residual or increment.
  core::NewtonParams nd;
  nd.max_iterations = 25;
  c.newton = core::parse_newton(ctx, "structure", nd, {"displacement", "multipliers"});
  c.linear = core::parse_linear_solver(ctx, "structure", core::LinearSolverParams{});
  if (auto where = linear_type_location(ctx)) {
    c.linear_solver_given = true;
    bool unsymmetric = false;
    for (const auto& b : c.bodies) unsymmetric = unsymmetric || b.technology == Technology::fbar;
    for (const auto& nc : c.neumann)
      unsymmetric = unsymmetric || nc.type == NeumannType::follower_pressure;
    if (unsymmetric && (c.linear.kind == core::LinearSolverKind::cholmod ||
                        c.linear.kind == core::LinearSolverKind::cg))
      throw InputError(*where, std::string(core::linear_solver_name(c.linear.kind)) +
                                   " needs a symmetric tangent, but F-bar and follower pressure "
                                   "make the structure's tangent unsymmetric; use umfpack, klu, "
                                   "sparse-lu or gmres (or leave the type out to choose "
                                   "automatically)");
  }
  check_values_at_start(s, c);  // last: every other key is known to be valid
  return c;
}

std::unique_ptr<StructureField> make_structure_field(StructureConfig cfg) {
  return std::make_unique<StructureField>(std::move(cfg));
}

}  // namespace fsci::structure
