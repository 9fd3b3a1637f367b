# sph_apps: what the apps share and the library does not carry: the [bridge] scene template, the
# sweep file, exit codes and command-line helpers, JSON reading (nlohmann-json), where the configs
# and scripts are (common/resources.hpp). It reads TOML with the library's private text
# helpers (libsph/src/scene/config_text.hpp: suggestions, type names, file reading).
add_library(sph_apps STATIC common/bridge_template.cpp common/resources.cpp sweep/sweep_config.cpp)
# An app not installed finds configs/ and scripts/ in the source tree by this path from bin/.
file(RELATIVE_PATH SPH_SOURCE_FROM_BIN ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} ${PROJECT_SOURCE_DIR})
configure_file(common/resources_build.hpp.in generated/sph_resources_build.hpp @ONLY)
target_include_directories(sph_apps PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  PRIVATE ${PROJECT_SOURCE_DIR}/libsph/src/scene ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(sph_apps PUBLIC sph::sph nlohmann_json::nlohmann_json PRIVATE tomlplusplus::tomlplusplus fmt::fmt)
# -Wno-restrict: GCC 12 false positive on std::string concatenation (GCC bug 105329).
target_compile_options(sph_apps PRIVATE -Wall -Wextra $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)

foreach(app sph_run)
  add_executable(${app} ${app}.cpp)
  target_link_libraries(${app} PRIVATE sph_apps sph::sph CLI11::CLI11 fmt::fmt)
endforeach()

# validate: the validation cases (docs/validation.md).
add_executable(validate validate.cpp validate/common.cpp validate/mobile_bed.cpp
  validate/granular_collapse.cpp validate/zech_dambreak.cpp validate/flume_case2.cpp
  validate/pipeline_scour.cpp validate/pipeline_scour_data.cpp validate/rough_channel.cpp)
target_link_libraries(validate PRIVATE sph_apps sph::sph CLI11::CLI11 fmt::fmt)
target_compile_options(validate PRIVATE -Wall -Wextra)

# bridge_scour: the seed's section 4-5 application (docs/bridge.md).
add_executable(bridge_scour bridge_scour.cpp)
target_link_libraries(bridge_scour PRIVATE sph_apps sph::sph CLI11::CLI11 fmt::fmt OpenMP::OpenMP_CXX)

# scour_sweep: bridge_scour over opening heights x sediment densities (docs/bridge.md, "Sweeps").
add_executable(scour_sweep scour_sweep.cpp sweep/merge.cpp sweep/plan.cpp)
target_link_libraries(scour_sweep PRIVATE sph_apps sph::sph CLI11::CLI11 fmt::fmt)
add_dependencies(scour_sweep bridge_scour)  # it runs the bridge_scour next to it

# convergence: a case over a ladder of particle spacings, cost against error, observed order and
# GCI (docs/performance.md, "Cost and accuracy"); runs sph_run or bridge_scour next to it.
add_executable(convergence convergence.cpp convergence/plan.cpp convergence/report.cpp)
target_link_libraries(convergence PRIVATE sph_apps sph::sph CLI11::CLI11 fmt::fmt)
target_compile_options(convergence PRIVATE -Wall -Wextra $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
add_dependencies(convergence sph_run bridge_scour)

# cmake --install: the apps in bin/, finding libsph.so in ../lib (a moved prefix still works), and
# what they read in share/libsph/ (common/resources.hpp): the configs, the plotting and helper
# scripts (and the Slurm script), the reference data of the validation and convergence cases.
set(SPH_INSTALLED_APPS sph_run validate bridge_scour scour_sweep convergence)
set_target_properties(${SPH_INSTALLED_APPS} PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS ${SPH_INSTALLED_APPS} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
set(SPH_SHARE ${CMAKE_INSTALL_DATADIR}/libsph)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/configs/ DESTINATION ${SPH_SHARE}/configs)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/ DESTINATION ${SPH_SHARE}/data)
file(GLOB SPH_APP_SCRIPTS ${PROJECT_SOURCE_DIR}/scripts/*.py ${PROJECT_SOURCE_DIR}/scripts/*.slurm
     ${PROJECT_SOURCE_DIR}/scripts/scour_sweep_submit.sh)
install(PROGRAMS ${SPH_APP_SCRIPTS} DESTINATION ${SPH_SHARE}/scripts)
file(GLOB SPH_REFERENCE_DATA ${PROJECT_SOURCE_DIR}/tests/data/*.txt)
install(FILES ${SPH_REFERENCE_DATA} DESTINATION ${SPH_SHARE}/tests/data)
