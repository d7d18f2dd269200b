#pragma once
// The one place that maps the coupling section's algorithm to its class, once the fields are
// built: the mapping between their interface surfaces, then Dirichlet-Neumann or monolithic.
#include <memory>

#include "core/field/Field.hpp"
#include "coupling/CouplingAlgorithm.hpp"
#include "coupling/CouplingParams.hpp"

namespace fsci::coupling {

std::unique_ptr<CouplingAlgorithm> make_coupling(const CouplingParams& params,
                                                 core::Field& structure, core::Field& fluid,
                                                 int dim);

}  // namespace fsci::coupling
