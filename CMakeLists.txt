# fsci — fluid–structure–contact interaction (Mayer, Gerstenberger & Wall).
# One library per top-level folder; arrows point one way:
#   core  <-  structure, fluid, contact  <-  coupling  <-  app
cmake_minimum_required(VERSION 3.25)
project(fsci VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FSCI_WERROR "Treat warnings as errors" OFF)
option(FSCI_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FSCI_BUILD_TESTS "Build the tests" ON)
option(FSCI_BUILD_BENCH "Build the benchmarks" ON)
option(FSCI_FUZZ "Build the libFuzzer targets in fuzz/ (clang only: the fuzz preset)" OFF)

if(FSCI_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # Sanitizer builds also check every scatter into a sparse pattern (core/la/SparseMatrix.hpp;
  # Debug builds check it anyway).
  add_compile_definitions(FSCI_CHECKED_SCATTER)
endif()

if(FSCI_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "FSCI_FUZZ needs clang (libFuzzer): cmake --preset fuzz")
  endif()
  # Coverage feedback for libFuzzer in every library, and ASan + UBSan to turn memory errors
  # and undefined behaviour into findings.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(FsciDependencies)
include(FsciTarget)

# Version string baked into `fsci version`.
execute_process(COMMAND git rev-parse --short HEAD WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                OUTPUT_VARIABLE FSCI_GIT_HASH OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT FSCI_GIT_HASH)
  set(FSCI_GIT_HASH "unknown")
endif()

add_subdirectory(core)
add_subdirectory(structure)
add_subdirectory(contact)
add_subdirectory(fluid)
add_subdirectory(coupling)
add_subdirectory(app)

if(FSCI_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FSCI_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(FSCI_FUZZ)
  enable_testing()
  add_subdirectory(fuzz)
endif()
