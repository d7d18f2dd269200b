// The field kinds a scene can name. Each kind's parse phase raises every input error; its build
// phase assembles nothing until the run starts. New kinds (contact, cut fluid) register here.
#include "coupling/Scene.hpp"

#include "fluid/FluidFieldFactory.hpp"
#include "structure/StructureFieldFactory.hpp"

namespace fsci::coupling {

const std::vector<FieldKind>& field_kinds() {
  static const std::vector<FieldKind> kinds = [] {
    std::vector<FieldKind> k;
    k.push_back({"structure",
                 [](const core::ConfigNode& n, const core::FieldContext& ctx) {
                   return std::static_pointer_cast<void>(
                       std::make_shared<structure::StructureConfig>(
                           structure::parse_structure_config(n, ctx)));
                 },
                 [](std::shared_ptr<void> p) -> std::unique_ptr<core::Field> {
                   return structure::make_structure_field(
                       std::move(*std::static_pointer_cast<structure::StructureConfig>(p)));
                 }});
    k.push_back({"fluid",
                 [](const core::ConfigNode& n, const core::FieldContext& ctx) {
                   return std::static_pointer_cast<void>(
                       std::make_shared<fluid::FluidConfig>(fluid::parse_fluid_config(n, ctx)));
                 },
                 [](std::shared_ptr<void> p) -> std::unique_ptr<core::Field> {
                   return fluid::make_fluid_field(
                       std::move(*std::static_pointer_cast<fluid::FluidConfig>(p)));
                 }});
    return k;
  }();
  return kinds;
}

}  // namespace fsci::coupling
