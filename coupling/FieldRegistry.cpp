// The field kinds a scene can name. Each kind's parse phase raises every input error; its build
// phase assembles nothing until the run starts. New kinds (contact, cut fluid) register here.
#include "coupling/Scene.hpp"

#if __has_include("structure/StructureFieldFactory.hpp")
#include "structure/StructureFieldFactory.hpp"
#define FSCI_HAS_STRUCTURE 1
#endif
#if __has_include("fluid/FluidFieldFactory.hpp")
#include "fluid/FluidFieldFactory.hpp"
#define FSCI_HAS_FLUID 1
#endif

namespace fsci::coupling {

const std::vector<FieldKind>& field_kinds() {
  static const std::vector<FieldKind> kinds = [] {
    std::vector<FieldKind> k;
#ifdef FSCI_HAS_STRUCTURE
    k.push_back({"structure",
                 [](const core::ConfigNode& n, const core::FieldContext& ctx) {
                   return std::static_pointer_cast<void>(std::make_shared<structure::StructureConfig>(
                       structure::parse_structure_config(n, ctx)));
                 },
                 [](std::shared_ptr<void> p) -> std::unique_ptr<core::Field> {
                   return structure::make_structure_field(
                       std::move(*std::static_pointer_cast<structure::StructureConfig>(p)));
                 }});
#endif
#ifdef FSCI_HAS_FLUID
    k.push_back({"fluid",
                 [](const core::ConfigNode& n, const core::FieldContext& ctx) {
                   return std::static_pointer_cast<void>(
                       std::make_shared<fluid::FluidConfig>(fluid::parse_fluid_config(n, ctx)));
                 },
                 [](std::shared_ptr<void> p) -> std::unique_ptr<core::Field> {
                   return fluid::make_fluid_field(
                       std::move(*std::static_pointer_cast<fluid::FluidConfig>(p)));
                 }});
#endif
    return k;
  }();
  return kinds;
}

}  // namespace fsci::coupling
