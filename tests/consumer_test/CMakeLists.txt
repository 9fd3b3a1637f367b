# Installs libsph into a prefix inside the build tree, then configures, builds and runs external
# projects that do find_package(libsph) and link sph::sph: a tiny consumer that builds its scene
# from TOML text, and examples/ (scenes built in C++, without a scene file).
add_test(NAME "consumer: find_package(libsph) from an installed prefix"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.sh ${CMAKE_BINARY_DIR}
          ${CMAKE_CURRENT_SOURCE_DIR}/project ${CMAKE_CURRENT_BINARY_DIR}/work consumer)
set_tests_properties("consumer: find_package(libsph) from an installed prefix" PROPERTIES LABELS consumer)
add_test(NAME "examples: the C++ dam break of examples/ against the installed package, front between Martin & Moyce - 0.1 and Ritter"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.sh ${CMAKE_BINARY_DIR}
          ${CMAKE_SOURCE_DIR}/examples ${CMAKE_CURRENT_BINARY_DIR}/work_examples dam_break)
set_tests_properties("examples: the C++ dam break of examples/ against the installed package, front between Martin & Moyce - 0.1 and Ritter"
  PROPERTIES LABELS consumer)
if(SPH_BUILD_APPS)
  add_test(NAME "install: the installed bridge_scour runs from another folder on the prefix's configs and scripts, prefix moved"
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_installed_app.sh ${PROJECT_BINARY_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/work_installed_app)
  set_tests_properties("install: the installed bridge_scour runs from another folder on the prefix's configs and scripts, prefix moved"
    PROPERTIES LABELS consumer TIMEOUT 300)
endif()
# libsph as an add_subdirectory of another project: the library only, no tests or apps.
add_test(NAME "consumer: libsph as a subproject (add_subdirectory) builds sph::sph without its tests or apps"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_subproject.sh ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_SOURCE_DIR}/subproject ${CMAKE_CURRENT_BINARY_DIR}/work_subproject)
set_tests_properties("consumer: libsph as a subproject (add_subdirectory) builds sph::sph without its tests or apps"
  PROPERTIES LABELS consumer TIMEOUT 600)
