cmake_minimum_required(VERSION 3.20)
project(oobleck VERSION 0.1.0 LANGUAGES C CXX)  # C: FindHDF5 probes with a C compiler

# Resolved suspensions of shear-thickening particles: lattice Boltzmann fluid,
# rigid bodies, and short-range contact physics, composed from YAML scenarios.

option(OOBLECK_OPENMP "Parallelise hot loops with OpenMP" ON)
option(OOBLECK_MPI "Distributed runs with MPI (not yet available)" OFF)
option(OOBLECK_NATIVE "Optimise for this machine's CPU (-march=native); turn off for portable binaries" ON)
option(OOBLECK_TESTS "Build the Catch2 test suite" ON)
set(OOBLECK_SANITIZE "" CACHE STRING
    "Build with these sanitizers (-fsanitize=...): address,undefined or thread; empty for none")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
if(OOBLECK_MPI)
  message(FATAL_ERROR "OOBLECK_MPI: distributed runs are not implemented yet; configure with -DOOBLECK_MPI=OFF")
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
if(OOBLECK_OPENMP)
  find_package(OpenMP REQUIRED COMPONENTS CXX)
endif()

include(GNUInstallDirs)
# The installed executable and libraries find the libraries beside them.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

# Flags of oobleck's own build; an installed oobleck passes on only OpenMP.
add_library(oobleck_options INTERFACE)
target_compile_options(oobleck_options INTERFACE $<BUILD_INTERFACE:-Wall -Wextra -Wpedantic>)
if(OOBLECK_NATIVE)
  target_compile_options(oobleck_options INTERFACE $<BUILD_INTERFACE:-march=native>)
endif()
if(OOBLECK_SANITIZE)
  # Every report is an error: a sanitized test fails at its first finding.
  # -O1 and line tables only (-g1) keep the instrumented build within minutes.
  add_compile_options(-fsanitize=${OOBLECK_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer -O1 -g1)
  add_compile_definitions(OOBLECK_SANITIZED)
  add_link_options(-fsanitize=${OOBLECK_SANITIZE})
endif()
if(OOBLECK_OPENMP)
  target_link_libraries(oobleck_options INTERFACE OpenMP::OpenMP_CXX)
else()
  target_compile_options(oobleck_options INTERFACE -Wno-unknown-pragmas)
endif()

add_subdirectory(framework)
add_subdirectory(modules)
add_subdirectory(boundaries)
add_subdirectory(plugins)
add_subdirectory(bench)
add_subdirectory(framework/app)

include(cmake/Install.cmake)

if(OOBLECK_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
