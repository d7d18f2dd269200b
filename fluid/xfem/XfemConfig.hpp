#pragma once
// The parsed `fields.fluid` section of an XFEM fluid (docs/config/fluid-xfem.md): the fluid
// keys as for the body-fitted fluid (fluid/FluidConfig.hpp) plus `embedded`, which names the
// method for the embedded Dirichlet condition, its stabilization and the embedded bodies.
// A fluid section with an `embedded` key is an XFEM fluid (coupling/FieldRegistry.cpp).
#include <vector>

#include "core/config/Config.hpp"
#include "core/field/FieldContext.hpp"
#include "fluid/FluidConfig.hpp"
#include "fluid/xfem/EmbeddedBody.hpp"
#include "fluid/xfem/XfemParams.hpp"

namespace fsci::fluid::xfem {

struct XfemConfig {
  FluidConfig fluid;
  EmbeddedParams params;
  std::vector<EmbeddedBodyConfig> bodies;
  bool write_cut_cells = false;  // integration cells as XDMF at every output
};

bool has_embedded(const core::ConfigNode& fluid_section);
XfemConfig parse_xfem_config(const core::ConfigNode& node, const core::FieldContext& ctx);

}  // namespace fsci::fluid::xfem
