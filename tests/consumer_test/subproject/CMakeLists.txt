# libsph as a subproject: add_subdirectory of its source tree (FetchContent with SOURCE_DIR or a
# download does the same), then link sph::sph. libsph must build its library only: its options
# default to off below the top level, so none of its tests, apps or benchmarks are defined here.
cmake_minimum_required(VERSION 3.25)
project(libsph_subproject LANGUAGES CXX)
set(LIBSPH_SOURCE "" CACHE PATH "libsph's source tree")
add_subdirectory(${LIBSPH_SOURCE} libsph)
foreach(t unit_tests validation_tests sph_catch_main sph_apps sph_run bridge_scour sph_bench)
  if(TARGET ${t})
    message(FATAL_ERROR "libsph as a subproject defines its target '${t}': it must build the library only")
  endif()
endforeach()
if(NOT TARGET sph::sph)
  message(FATAL_ERROR "libsph as a subproject has no sph::sph")
endif()
add_executable(subproject_consumer main.cpp)
target_link_libraries(subproject_consumer PRIVATE sph::sph)
