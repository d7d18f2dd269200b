# app: the `fsci` command line (main.cpp) and its benchmark drivers (bench/).
file(GLOB_RECURSE fsci_app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(fsci ${fsci_app_sources})
target_link_libraries(fsci PRIVATE fsci::coupling)
target_include_directories(fsci PRIVATE ${PROJECT_SOURCE_DIR})
fsci_warnings(fsci)
# The bench drivers call the plot scripts of the source tree (scripts/).
target_compile_definitions(fsci PRIVATE FSCI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The version and commit reach `fsci version` through main.cpp alone: a new commit (every
# reconfigure) then recompiles one file instead of every target that links fsci_core.
set_source_files_properties(main.cpp PROPERTIES COMPILE_DEFINITIONS
                            "FSCI_VERSION=\"${PROJECT_VERSION}\";FSCI_GIT_HASH=\"${FSCI_GIT_HASH}\"")
