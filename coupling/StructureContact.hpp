#pragma once
// `fields.contact` is not a field of its own: dual mortar contact joins the structure's Newton
// loop (contact::MortarContact, a core::NewtonContribution) and the scene sees one
// structure-with-contact field. The scene builder calls, in its two phases:
//   handle = parse_structure_contact(fields, structure_handle, ctx)   every input error, with
//                                                                     the structure's bodies
//   attach_structure_contact(structure_field, handle)                after the field is built
#include <memory>

#include "core/config/Config.hpp"
#include "core/field/Field.hpp"
#include "core/field/FieldContext.hpp"

namespace fsci::coupling {

// Null when `fields` has no `contact` section. `structure` is the structure field's parse
// handle (a structure::StructureConfig), or null if the scene has no structure (an error then).
std::shared_ptr<void> parse_structure_contact(const core::ConfigNode& fields,
                                              const std::shared_ptr<void>& structure,
                                              const core::FieldContext& ctx);
void attach_structure_contact(core::Field& structure, const std::shared_ptr<void>& contact);

}  // namespace fsci::coupling
