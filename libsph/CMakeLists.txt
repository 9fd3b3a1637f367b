# libsph: header templates for the hot paths; a shared library for config (toml++), I/O (HDF5)
# and the run driver, so that those dependencies stay private.
add_library(sph SHARED
  src/scene/config.cpp
  src/scene/config_open_boundaries.cpp
  src/scene/config_json.cpp
  src/scene/config_override.cpp
  src/scene/schema.cpp
  src/scene/schema_keys.cpp
  src/scene/schema_phase_keys.cpp
  src/scene/schema_shape_keys.cpp
  src/scene/config_reference.cpp
  src/scene/builder.cpp
  src/scene/lattice.cpp
  src/scene/run.cpp
  src/scene/run_folder.cpp
  src/scene/probe_output.cpp
  src/scene/step_checks.cpp
  src/io/checkpoint.cpp
  src/io/hdf5_snapshot.cpp
  src/io/xdmf.cpp
  src/io/text_output.cpp
  src/io/provenance.cpp
  src/io/console_log.cpp
)
add_library(sph::sph ALIAS sph)
target_include_directories(sph PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(sph PUBLIC cxx_std_20)
target_link_libraries(sph
  PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX
  PRIVATE tomlplusplus::tomlplusplus fmt::fmt hdf5::hdf5 nlohmann_json::nlohmann_json)
# Version and git hash go into run.json of every run; the hash is read at every build
# (cmake/sph_git_hash.cmake), not once at configure time.
set(SPH_GIT_HASH_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/sph_git_hash.h)
add_custom_target(sph_git_hash
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${SPH_GIT_HASH_HEADER}
          -P ${PROJECT_SOURCE_DIR}/cmake/sph_git_hash.cmake
  BYPRODUCTS ${SPH_GIT_HASH_HEADER}
  COMMENT "libsph: git hash of the source tree")
add_dependencies(sph sph_git_hash)
target_include_directories(sph PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(sph PRIVATE SPH_VERSION="${PROJECT_VERSION}")
# -Wno-restrict: GCC 12 false positive on std::string concatenation (GCC bug 105329).
target_compile_options(sph PRIVATE -Wall -Wextra $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
# The pair loops are header templates compiled in the user's translation unit. Without errno
# from sqrt and with no floating-point traps, GCC can if-convert and vectorise them; neither flag
# changes a computed value (docs/performance.md).
target_compile_options(sph PUBLIC -fno-math-errno -fno-trapping-math)
# -march=native (SPH_NATIVE) is a directory option of the top-level CMakeLists.txt, not part of
# this target's interface: the exported sph::sph carries no machine-specific flag.
# The build as run.json records it (sph/io/provenance.hpp): compiler, build type, the flags the
# library is compiled with (the cache's and the target's own options; generator expressions
# dropped) and SPH_NATIVE. Rewritten at configure time when it changes.
string(TOUPPER "${CMAKE_BUILD_TYPE}" SPH_BUILD_TYPE_UPPER)
get_target_property(SPH_TARGET_OPTIONS sph COMPILE_OPTIONS)
string(GENEX_STRIP "${SPH_TARGET_OPTIONS}" SPH_TARGET_OPTIONS)
if(SPH_NATIVE)
  set(SPH_NATIVE_BOOL true)
  list(APPEND SPH_TARGET_OPTIONS -march=native)
else()
  set(SPH_NATIVE_BOOL false)
endif()
list(REMOVE_DUPLICATES SPH_TARGET_OPTIONS)
list(JOIN SPH_TARGET_OPTIONS " " SPH_TARGET_OPTIONS)
set(SPH_BUILD_FLAGS
  "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${SPH_BUILD_TYPE_UPPER}} ${SPH_TARGET_OPTIONS}")
string(REGEX REPLACE " +" " " SPH_BUILD_FLAGS "${SPH_BUILD_FLAGS}")
string(STRIP "${SPH_BUILD_FLAGS}" SPH_BUILD_FLAGS)
string(REPLACE "\\" "\\\\" SPH_BUILD_FLAGS "${SPH_BUILD_FLAGS}")
string(REPLACE "\"" "\\\"" SPH_BUILD_FLAGS "${SPH_BUILD_FLAGS}")
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/sph_build_info.h CONTENT
"#define SPH_BUILD_COMPILER \"${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}\"
#define SPH_BUILD_TYPE \"${CMAKE_BUILD_TYPE}\"
#define SPH_BUILD_FLAGS \"${SPH_BUILD_FLAGS}\"
#define SPH_BUILD_NATIVE ${SPH_NATIVE_BOOL}
" @ONLY)
set_target_properties(sph PROPERTIES EXPORT_NAME sph POSITION_INDEPENDENT_CODE ON)

# Installed CMake package: find_package(libsph) then target_link_libraries(x sph::sph).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS sph EXPORT libsphTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/sph DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT libsphTargets NAMESPACE sph:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/libsph)
configure_package_config_file(libsphConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/libsphConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/libsph)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/libsphConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/libsphConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/libsphConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/libsph)
# The licence and how to cite, with the installed library (share/doc/libsph).
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE ${PROJECT_SOURCE_DIR}/CITATION.cff
  DESTINATION ${CMAKE_INSTALL_DOCDIR})
