add_executable(sph_bench sph_bench.cpp)
target_link_libraries(sph_bench PRIVATE sph_apps sph::sph CLI11::CLI11 fmt::fmt)

add_test(NAME "cli: sph_bench --json prints its fields, water and sediment"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_sph_bench.sh $<TARGET_FILE:sph_bench>)
set_tests_properties("cli: sph_bench --json prints its fields, water and sediment"
  PROPERTIES LABELS cli ENVIRONMENT OMP_NUM_THREADS=1)

# Installed with the apps (apps/CMakeLists.txt): times the step on the user's machine.
set_target_properties(sph_bench PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS sph_bench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
