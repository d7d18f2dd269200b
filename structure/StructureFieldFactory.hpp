#pragma once
// The two phases of building the structure field from a config:
//   StructureConfig cfg = parse_structure_config(config.root().child("fields").child("structure"),
//   ctx);
//     phase 1: reads and checks every key of `fields.structure` (and the structure's solver
//     settings), builds the meshes, resolves face and node sets, compiles expressions; every
//     user error is a core::InputError naming file:line:column, raised before any assembly;
//   auto field = make_structure_field(std::move(cfg));
//     phase 2: DOFs, patterns, mass, solvers, initial state.
// Keys: docs/config/structure.md.
#include <memory>

#include "core/config/Config.hpp"
#include "core/field/FieldContext.hpp"
#include "structure/StructureConfig.hpp"
#include "structure/StructureField.hpp"

namespace fsci::structure {

StructureConfig parse_structure_config(const core::ConfigNode& section,
                                       const core::FieldContext& ctx);

std::unique_ptr<StructureField> make_structure_field(StructureConfig cfg);

}  // namespace fsci::structure
