# structure: finite-deformation elastodynamics (total Lagrangian), materials, generalized-alpha.
fsci_library(structure DEPS fsci::core)
