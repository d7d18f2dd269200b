// The field kinds a scene can name. Each kind's parse phase raises every input error; its build
// phase assembles nothing until the run starts. New kinds (contact) register here.
#include <optional>

#include "coupling/Scene.hpp"
#include "fluid/FluidFieldFactory.hpp"
#include "fluid/xfem/XfemConfig.hpp"
#include "fluid/xfem/XfemFluidField.hpp"
#include "structure/StructureFieldFactory.hpp"

namespace fsci::coupling {
namespace {

// The fluid section is one of two field codes: with an `embedded` key the XFEM fluid on a fixed
// background mesh cut by the embedded bodies (docs/config/fluid-xfem.md), else the body-fitted
// fluid (docs/config/fluid.md).
struct FluidChoice {
  std::optional<fluid::FluidConfig> body_fitted;
  std::optional<fluid::xfem::XfemConfig> xfem;
};

}  // namespace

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
                   auto c = std::make_shared<FluidChoice>();
                   if (fluid::xfem::has_embedded(n))
                     c->xfem.emplace(fluid::xfem::parse_xfem_config(n, ctx));
                   else
                     c->body_fitted.emplace(fluid::parse_fluid_config(n, ctx));
                   return std::static_pointer_cast<void>(c);
                 },
                 [](std::shared_ptr<void> p) -> std::unique_ptr<core::Field> {
                   auto& c = *std::static_pointer_cast<FluidChoice>(p);
                   if (c.xfem)
                     return std::make_unique<fluid::xfem::XfemFluidField>(std::move(*c.xfem));
                   return fluid::make_fluid_field(std::move(*c.body_fitted));
                 }});
    return k;
  }();
  return kinds;
}

}  // namespace fsci::coupling
