# fsci_warnings(target): the project's warning set; errors when FSCI_WERROR (CI) is on.
function(fsci_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic
    # GCC 12 reports -Wrestrict false positives inside std::string (GCC PR105329).
    $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
  if(FSCI_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# fsci_library(name DEPS ...): one library per top-level folder, target fsci_<name>, alias
# fsci::<name>. Sources are globbed so adding a file needs no CMake edit; headers are included
# as "folder/sub/File.hpp" from the project root. A folder without sources yet is an INTERFACE
# library so the dependency graph stays the same.
function(fsci_library name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  if(srcs)
    add_library(fsci_${name} STATIC ${srcs})
    target_include_directories(fsci_${name} PUBLIC ${PROJECT_SOURCE_DIR})
    target_link_libraries(fsci_${name} PUBLIC ${ARG_DEPS})
    fsci_warnings(fsci_${name})
  else()
    add_library(fsci_${name} INTERFACE)
    target_include_directories(fsci_${name} INTERFACE ${PROJECT_SOURCE_DIR})
    target_link_libraries(fsci_${name} INTERFACE ${ARG_DEPS})
  endif()
  add_library(fsci::${name} ALIAS fsci_${name})
endfunction()
