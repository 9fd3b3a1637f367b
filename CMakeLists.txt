cmake_minimum_required(VERSION 3.25)
project(libsph VERSION 0.1.0 LANGUAGES C CXX)  # C: FindHDF5 probes with a C compiler

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(SPH_NATIVE "Compile for this machine's CPU (-march=native); off gives a portable build" OFF)
option(SPH_BUILD_TESTS "Build the test suite" ON)
option(SPH_BUILD_APPS "Build the apps and benchmarks" ON)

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
  find_package(Catch2 2 REQUIRED)
  add_subdirectory(tests)
endif()
