cmake_minimum_required(VERSION 3.25)
project(tptdg VERSION 0.1.0 DESCRIPTION "Two-player target-defense game: solver, figures, animations"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TPTDG_WERROR "Treat compiler warnings as errors (CI)" OFF)
option(TPTDG_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TPTDG_BUILD_TESTS "Build the doctest suites and register them with CTest" ON)
option(TPTDG_PYTHON "Build the Python package tptdg (python/; pybind11 and NumPy); not with TPTDG_SANITIZE" ON)
option(TPTDG_FUZZ "Also build the libFuzzer targets (tests/fuzz; clang only); implies TPTDG_SANITIZE" OFF)

include(GNUInstallDirs)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
if(TPTDG_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TPTDG_FUZZ needs clang (libFuzzer): configure with CXX=clang++ in a fresh build directory")
  endif()
  # One instrumented build serves both the fuzzers and the test suites under the sanitizers. The
  # coverage is libFuzzer's counters without its comparison tracing (trace-cmp), which calls out on
  # every comparison and made the numeric tests ten times slower; the dictionaries give the
  # fuzzers the keywords that tracing would find.
  set(TPTDG_SANITIZE ON)
  add_compile_options(-fsanitize-coverage=inline-8bit-counters,pc-table)
endif()
if(TPTDG_SANITIZE)
  # float-cast-overflow is not part of GCC's `undefined`: a double too large for its int (a frame
  # count from --duration 1e9) would otherwise pass unseen.
  add_compile_options(-fsanitize=address,undefined,float-cast-overflow -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined,float-cast-overflow)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
endif()

include(TptdgWarnings)
include(TptdgDependencies)

add_subdirectory(src/base)
add_subdirectory(src)
add_subdirectory(src/grid)
add_subdirectory(src/team)
add_subdirectory(renderer)
add_subdirectory(src/figures)
add_subdirectory(src/cli)
add_subdirectory(bench)
# A Python extension built with the sanitizers would need an instrumented interpreter to load.
if(TPTDG_PYTHON AND NOT TPTDG_SANITIZE)
  add_subdirectory(python)
endif()

if(TPTDG_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TPTDG_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

include(TptdgInstall)
