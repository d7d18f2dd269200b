# Every dependency comes from Debian 12's packages (scripts/install-deps.sh installs them).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(spdlog REQUIRED)
find_package(yaml-cpp REQUIRED)
if(NOT TARGET yaml-cpp::yaml-cpp)
  add_library(yaml-cpp::yaml-cpp ALIAS yaml-cpp)
endif()
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(Threads REQUIRED)

# SuiteSparse 5.12 ships neither a CMake config nor a pkg-config file.
find_path(SUITESPARSE_INCLUDE_DIR umfpack.h PATH_SUFFIXES suitesparse REQUIRED)
set(_ss_libs umfpack cholmod klu amd colamd camd ccolamd btf suitesparseconfig)
set(SUITESPARSE_LIBRARIES "")
foreach(lib IN LISTS _ss_libs)
  find_library(SUITESPARSE_${lib}_LIBRARY ${lib} REQUIRED)
  list(APPEND SUITESPARSE_LIBRARIES ${SUITESPARSE_${lib}_LIBRARY})
endforeach()
add_library(fsci_suitesparse INTERFACE IMPORTED)
target_include_directories(fsci_suitesparse SYSTEM INTERFACE ${SUITESPARSE_INCLUDE_DIR})
target_link_libraries(fsci_suitesparse INTERFACE ${SUITESPARSE_LIBRARIES})
add_library(SuiteSparse::all ALIAS fsci_suitesparse)

# Gmsh (for the body-fitted generators that need a mesher, and binary .msh in tests).
find_path(GMSH_INCLUDE_DIR gmsh.h)
find_library(GMSH_LIBRARY gmsh)
if(GMSH_INCLUDE_DIR AND GMSH_LIBRARY)
  add_library(fsci_gmsh INTERFACE IMPORTED)
  target_include_directories(fsci_gmsh SYSTEM INTERFACE ${GMSH_INCLUDE_DIR})
  target_link_libraries(fsci_gmsh INTERFACE ${GMSH_LIBRARY})
  add_library(Gmsh::gmsh ALIAS fsci_gmsh)
  set(FSCI_HAVE_GMSH ON)
else()
  set(FSCI_HAVE_GMSH OFF)
  message(STATUS "Gmsh API not found: gmsh-based tests are skipped")
endif()

# CGAL is header-only and slow to compile: only a few translation units include it (the exact
# predicates of contact/ and fluid/cut/, contact's box-search baseline); their folders' CMake
# files give those units CGAL's flags.
find_package(CGAL 5.5 QUIET)

if(FSCI_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(FSCI_BUILD_BENCH)
  find_package(benchmark QUIET)
endif()
