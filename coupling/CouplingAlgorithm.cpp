#include "coupling/CouplingAlgorithm.hpp"

namespace fsci::coupling {

std::vector<std::string> CouplingAlgorithm::monitor_columns() const {
  return {"coupling_iterations", "coupling_residual", "field_solves"};
}

void CouplingAlgorithm::monitor(std::map<std::string, double>& row) const {
  row["coupling_iterations"] = last_.iterations;
  row["coupling_residual"] = last_.residual;
  row["field_solves"] = last_.fluid_solves + last_.structure_solves;
}

}  // namespace fsci::coupling
