#include "fluid/FluidFieldFactory.hpp"

namespace fsci::fluid {

std::unique_ptr<FluidField> make_fluid_field(FluidConfig config) {
  return std::make_unique<FluidField>(std::move(config));
}

}  // namespace fsci::fluid
