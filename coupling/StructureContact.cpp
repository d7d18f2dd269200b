#include "coupling/StructureContact.hpp"

#include <optional>
#include <string>
#include <vector>

#include "contact/ContactConfig.hpp"
#include "contact/MortarContact.hpp"
#include "structure/StructureConfig.hpp"

namespace fsci::coupling {

namespace {

// Where the user chose the structure's linear solver (solver.structure.linear.type, else
// solver.linear.type), for the error when it needs a symmetric tangent.
std::optional<core::SourceLocation> linear_type_location(const core::FieldContext& ctx) {
  if (!ctx.solver || !ctx.solver->is_map()) return std::nullopt;
  if (auto own = ctx.solver->optional_child("structure"))
    if (auto lin = own->optional_child("linear"))
      if (lin->has("type")) return lin->location("type");
  if (auto lin = ctx.solver->optional_child("linear"))
    if (lin->has("type")) return lin->location("type");
  return std::nullopt;
}

}  // namespace

std::shared_ptr<void> parse_structure_contact(const core::ConfigNode& fields,
                                              const std::shared_ptr<void>& structure,
                                              const core::FieldContext& ctx) {
  if (!fields.has("contact")) return nullptr;
  const core::ConfigNode section = fields.child("contact");
  if (!structure)
    fields.error("contact",
                 "contact acts between the bodies of fields.structure, but the scene "
                 "has no structure field");
  const auto& s = *std::static_pointer_cast<structure::StructureConfig>(structure);
  std::vector<contact::ContactBody> bodies;
  for (const auto& b : s.bodies)
    bodies.push_back({b.name, &b.mesh, b.material.elastic.youngs_modulus});
  auto params =
      std::make_shared<contact::ContactParams>(contact::parse_contact_config(section, bodies, ctx));
  if (s.linear_solver_given && (s.linear.kind == core::LinearSolverKind::cholmod ||
                                s.linear.kind == core::LinearSolverKind::cg)) {
    const auto where = linear_type_location(ctx);
    const std::string msg = std::string(core::linear_solver_name(s.linear.kind)) +
                            " needs a symmetric tangent, but the condensed dual mortar contact "
                            "makes the structure's tangent unsymmetric; use umfpack, klu, "
                            "sparse-lu or gmres (or leave the type out: umfpack)";
    if (where) throw core::InputError(*where, msg);
    section.error(msg);
  }
  return params;
}

void attach_structure_contact(core::Field& structure, const std::shared_ptr<void>& contact) {
  if (!contact) return;
  structure.add_contribution(std::make_shared<contact::MortarContact>(
      *std::static_pointer_cast<contact::ContactParams>(contact)));
}

}  // namespace fsci::coupling
