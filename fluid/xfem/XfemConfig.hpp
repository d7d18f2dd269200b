#pragma once
// The parsed `fields.fluid` section of an XFEM fluid (docs/config/fluid-xfem.md): the fluid
// keys as for the body-fitted fluid (fluid/FluidConfig.hpp) plus `embedded`, which names the
// method for the embedded Dirichlet condition, its stabilization and the embedded bodies.
// A fluid section is an XFEM fluid with `discretization: xfem`, or, without that word, when it
// has an `embedded` key (is_xfem; coupling/FieldRegistry.cpp).
//
// Coupled: when the scene couples the fluid with a structure, the coupling (the scene builder)
// hands the structure's interface surface to the parsed config (`coupled_surface`, in the
// structure's numbering) before the field is built; the field embeds it next to the config's
// bodies and returns it as its own interface_surface() (XfemFluidField.hpp).
#include <optional>
#include <vector>

#include "core/field/InterfaceSurface.hpp"

#include "core/config/Config.hpp"
#include "core/field/FieldContext.hpp"
#include "fluid/FluidConfig.hpp"
#include "fluid/xfem/EmbeddedBody.hpp"
#include "fluid/xfem/XfemParams.hpp"

namespace fsci::fluid::xfem {

// The force monitor of the coupled interface (`embedded.coupled.force`): columns <prefix>drag,
// <prefix>lift (3D: side), <prefix>c_d, c_l (c_s) of the force on the coupled surface plus the
// forces on the config bodies listed in `with_bodies` (indices into XfemConfig::bodies), e.g.
// the Turek-Hron drag and lift on cylinder and flag together.
struct CoupledForceMonitor {
  bool enabled = false;
  std::string prefix;
  double reference_velocity = 1, reference_length = 1, depth = 1;
  std::vector<int> with_bodies;
};

struct XfemConfig {
  FluidConfig fluid;
  EmbeddedParams params;
  std::vector<EmbeddedBodyConfig> bodies;
  bool write_cut_cells = false;  // integration cells as XDMF at every output
  CoupledForceMonitor coupled_force;
  // Set by the coupling before the field is built (see above); empty for a fluid alone.
  std::optional<core::InterfaceSurface> coupled_surface;
};

// The section's discretization: `discretization: body-fitted | xfem`; without that key, xfem
// when the section has `embedded`. An `embedded` key with body-fitted is an InputError.
bool is_xfem(const core::ConfigNode& fluid_section);
// `ctx.coupled`: the scene has a coupling section, so the structure's interface will be embedded
// (bodies may then be empty; `embedded.coupled` is allowed only then).
XfemConfig parse_xfem_config(const core::ConfigNode& node, const core::FieldContext& ctx);

}  // namespace fsci::fluid::xfem
