#include "coupling/CouplingFactory.hpp"

#include <stdexcept>

#include "coupling/mapping/InterfaceMapping.hpp"
#include "coupling/monolithic/Monolithic.hpp"
#include "coupling/partitioned/DirichletNeumann.hpp"
#include "fluid/FluidField.hpp"
#include "structure/StructureField.hpp"

namespace fsci::coupling {

std::unique_ptr<CouplingAlgorithm> make_coupling(const CouplingParams& p, core::Field& structure,
                                                 core::Field& fluid, int dim) {
  const core::InterfaceSurface* ss = structure.interface_surface();
  const core::InterfaceSurface* fs = fluid.interface_surface();
  if (!ss || !fs) throw std::logic_error("make_coupling: a field has no interface surface");
  InterfaceMapping map = build_mapping(p.mapping, *ss, *fs);
  switch (p.algorithm) {
    case CouplingAlgorithmKind::dirichlet_neumann:
      return std::make_unique<DirichletNeumann>(structure, fluid, p, std::move(map), dim);
    case CouplingAlgorithmKind::monolithic: {
      // Newton on the fields' own blocks: it needs their typed access.
      auto* s = dynamic_cast<structure::StructureField*>(&structure);
      auto* f = dynamic_cast<fluid::FluidField*>(&fluid);
      if (!s || !f)
        throw std::invalid_argument(
            "the monolithic coupling couples the structure field with the body-fitted fluid");
      return std::make_unique<Monolithic>(*s, *f, p, std::move(map));
    }
  }
  throw std::logic_error("make_coupling: unknown algorithm");
}

}  // namespace fsci::coupling
