#pragma once
// The two phases of the fluid field, as the scene builder calls them:
//   FluidConfig c = parse_fluid_config(node, ctx);   // every InputError is raised here
//   std::unique_ptr<FluidField> f = make_fluid_field(std::move(c));   // builds, assembles nothing
#include <memory>

#include "fluid/FluidConfig.hpp"
#include "fluid/FluidField.hpp"

namespace fsci::fluid {

std::unique_ptr<FluidField> make_fluid_field(FluidConfig config);

}  // namespace fsci::fluid
