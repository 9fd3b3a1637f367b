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
