# libFuzzer targets for the readers of user input: the YAML config reader (with the typed getters,
# the solver sections and the mesh generators), the --set override parser, the expression compiler
# and the Gmsh .msh reader; all in fsci_core. Built only by the `fuzz` preset (clang,
# -DFSCI_FUZZ=ON; instrumented with ASan + UBSan; `cmake --build --preset fuzz` builds the four
# targets and what they link); never by the default or ci build. `ctest --preset fuzz` runs each
# target for FSCI_FUZZ_SECONDS (label `fuzz`); longer runs and findings: fuzz/README.md.
set(_seeds_config ${PROJECT_SOURCE_DIR}/configs)
set(_seeds_set ${CMAKE_CURRENT_SOURCE_DIR}/corpus/set)
set(_seeds_expression ${CMAKE_CURRENT_SOURCE_DIR}/corpus/expression)
set(_seeds_msh ${CMAKE_CURRENT_SOURCE_DIR}/corpus/msh)
set(FSCI_FUZZ_SECONDS 60 CACHE STRING "Seconds each fuzz target runs under ctest -L fuzz")

# The readers and what they call, compiled once more for the fuzzers (not all of fsci_core: its
# linear algebra and assembly are neither fuzzed nor cheap to build with the sanitizers).
file(GLOB _reader_sources CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/core/config/Config.cpp ${PROJECT_SOURCE_DIR}/core/config/ConfigLoad.cpp
     ${PROJECT_SOURCE_DIR}/core/config/InputError.cpp ${PROJECT_SOURCE_DIR}/core/expr/*.cpp
     ${PROJECT_SOURCE_DIR}/core/io/MshReader.cpp ${PROJECT_SOURCE_DIR}/core/mesh/*.cpp
     ${PROJECT_SOURCE_DIR}/core/mesh/generators/*.cpp ${PROJECT_SOURCE_DIR}/core/fem/CellType.cpp
     ${PROJECT_SOURCE_DIR}/core/fem/Quadrature.cpp ${PROJECT_SOURCE_DIR}/core/fem/ShapeFunctions.cpp
     ${PROJECT_SOURCE_DIR}/core/util/MemoryEstimate.cpp ${PROJECT_SOURCE_DIR}/core/log/Log.cpp)
add_library(fsci_fuzz_readers STATIC ${_reader_sources})
target_include_directories(fsci_fuzz_readers PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fsci_fuzz_readers PUBLIC Eigen3::Eigen spdlog::spdlog yaml-cpp::yaml-cpp)
if(FSCI_HAVE_GMSH)
  target_link_libraries(fsci_fuzz_readers PUBLIC Gmsh::gmsh)
  target_compile_definitions(fsci_fuzz_readers PUBLIC FSCI_HAVE_GMSH=1)
endif()

foreach(t config set expression msh)
  add_executable(fuzz_${t} fuzz_${t}.cpp)
  target_link_libraries(fuzz_${t} PRIVATE fsci_fuzz_readers)
  target_compile_definitions(fuzz_${t} PRIVATE FSCI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  fsci_warnings(fuzz_${t})
  # The corpus the fuzzer grows lives in the build tree; the seeds in the repository stay as
  # they are (libFuzzer writes new inputs to the first directory only).
  set(_work ${CMAKE_CURRENT_BINARY_DIR}/corpus/${t})
  file(MAKE_DIRECTORY ${_work} ${CMAKE_CURRENT_BINARY_DIR}/findings)
  set(_dict "")
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${t}.dict)
    set(_dict -dict=${CMAKE_CURRENT_SOURCE_DIR}/${t}.dict)
  endif()
  add_test(NAME fuzz_${t}
           COMMAND fuzz_${t} -max_total_time=${FSCI_FUZZ_SECONDS} -timeout=25 -rss_limit_mb=2560
                   -print_final_stats=1 ${_dict}
                   -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/findings/${t}-
                   ${_work} ${_seeds_${t}})
  set_tests_properties(fuzz_${t} PROPERTIES LABELS fuzz TIMEOUT 900)
endforeach()
