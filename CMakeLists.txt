cmake_minimum_required(VERSION 3.25)
project(libsph VERSION 0.1.0 LANGUAGES C CXX)  # C: FindHDF5 probes with a C compiler

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# As a subproject (add_subdirectory, FetchContent) libsph leaves the build type to its parent and
# builds the library only: no apps, no tests (README, "Installing").
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

option(SPH_NATIVE "Compile for this machine's CPU (-march=native); off gives a portable build" OFF)
option(SPH_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(SPH_BUILD_APPS "Build the apps and benchmarks" ${PROJECT_IS_TOP_LEVEL})
# -march=native for libsph's own targets only (the library, apps, tests, benchmarks: this folder
# and below): never in sph::sph's interface, so neither an installed package's users nor a parent
# project inherit it.
if(SPH_NATIVE)
  add_compile_options(-march=native)
endif()

include(GNUInstallDirs)  # install folders: libsph/, apps/ and benchmarks/ use them
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(tomlplusplus REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)  # run.json and the apps' JSON files

add_subdirectory(libsph)
if(SPH_BUILD_APPS)
  find_package(CLI11 REQUIRED)
  add_subdirectory(apps)
  add_subdirectory(benchmarks)
endif()
if(SPH_BUILD_TESTS)
  enable_testing()
  # Catch2 v3 if there is one, else v2 (Debian 12 has v2): tests/CMakeLists.txt adapts.
  find_package(Catch2 3 QUIET)
  if(NOT Catch2_FOUND)
    find_package(Catch2 2 REQUIRED)
  endif()
  add_subdirectory(tests)
endif()
