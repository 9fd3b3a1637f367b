# Installs libsph into a prefix inside the build tree, then configures, builds and runs a tiny
# external project that does find_package(libsph) and links sph::sph.
add_test(NAME "consumer: find_package(libsph) from an installed prefix"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.sh ${CMAKE_BINARY_DIR}
          ${CMAKE_CURRENT_SOURCE_DIR}/project ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties("consumer: find_package(libsph) from an installed prefix" PROPERTIES LABELS consumer)
