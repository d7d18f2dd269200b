#include "structure/StartValueCheck.hpp"

#include <cstdlib>
#include <optional>

#include "core/fem/InputPoints.hpp"

namespace fsci::structure {

namespace {

using core::ConfigNode;

// The expression written in a value (as parse_structure_config read it); nothing for a plain
// number, which was checked when it was read.
std::optional<core::Expression> written(const YAML::Node& v) {
  if (!v.IsScalar()) return std::nullopt;
  const std::string& s = v.Scalar();
  if (v.Tag() != "!") {
    char* end = nullptr;
    std::strtod(s.c_str(), &end);
    if (end != s.c_str() && *end == '\0') return std::nullopt;
  }
  try {
    return core::Expression(s);
  } catch (const core::ExpressionError&) {
    return std::nullopt;  // reported where it was parsed
  }
}

std::string remedy(const std::string& where) {
  return " (" + where +
         "); give an expression that is finite everywhere it applies at the start "
         "time";
}

// The value under `key` of `n`: one expression, or a list of them (`dim` components).
void check(const ConfigNode& n, const std::string& key, const std::vector<double>& xyz,
           const StructureConfig& c, const std::string& where) {
  if (!n.has(key)) return;
  if (n.yaml()[key].IsSequence()) {
    for (const auto& el : n.sequence(key))
      if (const auto e = written(el.yaml()))
        if (auto msg = core::non_finite_at(*e, xyz, c.t_start, c.dim))
          el.error(*msg + remedy(where));
    return;
  }
  if (const auto e = written(n.yaml()[key]))
    if (auto msg = core::non_finite_at(*e, xyz, c.t_start, c.dim))
      n.error(key, *msg + remedy(where));
}

std::string on_boundary(const StructureConfig& c, const BoundaryRef& b) {
  return std::string(b.is_face_set ? "face set '" : "node set '") + b.name + "' of body '" +
         c.bodies[b.body].name + "'";
}

}  // namespace

void check_values_at_start(const ConfigNode& s, const StructureConfig& c) {
  const auto dirichlet = s.sequence("dirichlet");
  for (size_t i = 0; i < c.dirichlet.size() && i < dirichlet.size(); ++i) {
    const BoundaryRef& b = c.dirichlet[i].boundary;
    const core::Mesh& m = c.bodies[b.body].mesh;
    const std::vector<int> nodes =
        b.is_face_set ? m.face_set_nodes(b.name) : m.node_sets.at(b.name);
    check(dirichlet[i], "value", core::node_points(m, nodes), c,
          "at a node of " + on_boundary(c, b));
  }
  const auto neumann = s.sequence("neumann");
  for (size_t i = 0; i < c.neumann.size() && i < neumann.size(); ++i) {
    const BoundaryRef& b = c.neumann[i].boundary;
    const core::Mesh& m = c.bodies[b.body].mesh;
    check(neumann[i], "value", core::face_points(m, *m.find_face_set(b.name)), c,
          "on " + on_boundary(c, b));
  }
  // Volume data act on every body: every node and Gauss point, computed only when needed.
  const bool volume_data =
      s.has("body_force") || s.has("gravity") || s.optional_child("initial").has_value();
  if (!volume_data) return;
  std::vector<double> xyz;
  for (const auto& b : c.bodies) {
    const auto p = core::cell_points(b.mesh);
    xyz.insert(xyz.end(), p.begin(), p.end());
  }
  check(s, "body_force", xyz, c, "inside a body");
  check(s, "gravity", xyz, c, "inside a body");
  if (auto ini = s.optional_child("initial")) {
    check(*ini, "displacement", xyz, c, "inside a body");
    check(*ini, "velocity", xyz, c, "inside a body");
  }
}

}  // namespace fsci::structure
