#include "coupling/CouplingFactory.hpp"

#include <stdexcept>

#include "coupling/mapping/InterfaceMapping.hpp"
#include "coupling/partitioned/DirichletNeumann.hpp"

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
    case CouplingAlgorithmKind::monolithic:
      break;
  }
  throw std::invalid_argument("the monolithic coupling is not available in this build");
}

}  // namespace fsci::coupling
