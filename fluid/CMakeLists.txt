# fluid: incompressible Navier-Stokes on fixed meshes (stabilized equal-order, Taylor-Hood).
fsci_library(fluid DEPS fsci::core)
