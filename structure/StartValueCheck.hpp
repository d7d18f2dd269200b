#pragma once
// Phase 1's last check (parse_structure_config): every expression of the structure's input is
// evaluated once at the start time where the field will evaluate it — prescribed displacements
// at their boundary nodes, tractions and pressures at the nodes and Gauss points of their faces,
// body forces, gravity and initial fields at every node and Gauss point of every body — and a
// NaN or Inf is an InputError at the expression's key, naming the point and the value.
#include "core/config/Config.hpp"
#include "structure/StructureConfig.hpp"

namespace fsci::structure {

void check_values_at_start(const core::ConfigNode& section, const StructureConfig& cfg);

}  // namespace fsci::structure
