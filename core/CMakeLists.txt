# core: meshes, reference elements, DOF maps, sparse assembly, linear and nonlinear solvers,
# time loop, configuration, I/O and logging. It knows no physics.
fsci_library(core DEPS Eigen3::Eigen SuiteSparse::all spdlog::spdlog yaml-cpp::yaml-cpp hdf5::hdf5 Threads::Threads)
if(FSCI_HAVE_GMSH)
  target_link_libraries(fsci_core PUBLIC Gmsh::gmsh)
  target_compile_definitions(fsci_core PUBLIC FSCI_HAVE_GMSH=1)
endif()
