include(Catch)
# Catch2 v2 or v3 (the top-level CMakeLists.txt finds either). The tests are written against v2's
# single header; with v3 a shim of that header (catch2_v3/catch2/catch.hpp) maps v2's names and
# v3's own main() is linked.
if(Catch2_VERSION VERSION_GREATER_EQUAL 3)
  set(SPH_CATCH_MAIN "")
  set(SPH_CATCH_LIBS Catch2::Catch2WithMain)
  set(SPH_CATCH_SHIM ${CMAKE_CURRENT_SOURCE_DIR}/catch2_v3)
else()
  add_library(sph_catch_main OBJECT catch_main.cpp)
  target_link_libraries(sph_catch_main PUBLIC Catch2::Catch2)
  set(SPH_CATCH_MAIN $<TARGET_OBJECTS:sph_catch_main>)
  set(SPH_CATCH_LIBS Catch2::Catch2)
  set(SPH_CATCH_SHIM "")
endif()
message(STATUS "libsph tests: Catch2 ${Catch2_VERSION}")

# Unit tests: fast, one concept each. Validation tests: physics against analytic/experimental data.
file(GLOB SPH_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
file(GLOB SPH_VALIDATION_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/validation/*.cpp)
# The apps' shared parts (the [bridge] template, the sweep file) are tested with the apps only.
if(NOT TARGET sph_apps)
  list(FILTER SPH_UNIT_TESTS EXCLUDE REGEX "test_(bridge|sweep)_config\\.cpp$")
endif()
foreach(kind unit validation)
  if(kind STREQUAL unit)
    set(srcs ${SPH_UNIT_TESTS})
  else()
    set(srcs ${SPH_VALIDATION_TESTS})
  endif()
  add_executable(${kind}_tests ${srcs} ${SPH_CATCH_MAIN})
  if(SPH_CATCH_SHIM)
    target_include_directories(${kind}_tests BEFORE PRIVATE ${SPH_CATCH_SHIM})
  endif()
  target_link_libraries(${kind}_tests PRIVATE sph::sph ${SPH_CATCH_LIBS} fmt::fmt hdf5::hdf5)
  if(TARGET sph_apps)
    target_link_libraries(${kind}_tests PRIVATE sph_apps)
  endif()
  target_compile_definitions(${kind}_tests PRIVATE
    SPH_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    SPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SPH_BIN_DIR="${PROJECT_BINARY_DIR}/bin")
  # ctest runs two tests at once on two cores: one OpenMP thread each (the thread-independence
  # test sets its own counts): two 2-thread tests on two cores stall every OpenMP barrier.
  catch_discover_tests(${kind}_tests TEST_PREFIX "${kind}: "
    PROPERTIES LABELS ${kind} ENVIRONMENT OMP_NUM_THREADS=1)
endforeach()

if(SPH_BUILD_APPS)
  add_subdirectory(cli)
  # ParaView's XDMF readers on a run folder (needs pvpython: python3-paraview, scripts/install_deps.sh).
  add_test(NAME "io: ParaView's XDMF readers (legacy, XDMF3 S and T) see every snapshot, N vertex cells, each field, ids as global ids"
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/visual/test_xdmf_paraview.sh $<TARGET_FILE:sph_run>
      ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/xdmf_paraview)
  set_tests_properties("io: ParaView's XDMF readers (legacy, XDMF3 S and T) see every snapshot, N vertex cells, each field, ids as global ids"
    PROPERTIES LABELS cli ENVIRONMENT OMP_NUM_THREADS=1 TIMEOUT 120)
  # Bit-identity: the reference cases' outputs against stored checksums (tests/regression/).
  foreach(case dam_break zech bridge)
    set(name "regression: ${case} outputs byte-identical to tests/regression/checksums.sha256")
    add_test(NAME "${name}" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/regression/bit_identical.sh
      $<TARGET_FILE_DIR:sph_run> ${case} ${CMAKE_CURRENT_BINARY_DIR}/regression_${case})
    set_tests_properties("${name}" PROPERTIES LABELS regression TIMEOUT 400)
  endforeach()
endif()
add_subdirectory(consumer_test)

add_test(NAME "structure: core free of physics, no apps/ in libsph, files within 600 lines, one driver, table printer, front detector"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/structure/check_structure.sh ${CMAKE_SOURCE_DIR})
set_tests_properties("structure: core free of physics, no apps/ in libsph, files within 600 lines, one driver, table printer, front detector"
  PROPERTIES LABELS format)
add_test(NAME "format: every C++ file follows .clang-format"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/format/check_format.sh ${CMAKE_SOURCE_DIR})
set_tests_properties("format: every C++ file follows .clang-format" PROPERTIES LABELS format)


# Documentation tables render as written (every row as wide as its header).
add_test(NAME "docs: every Markdown table in README.md and docs/ has rows as wide as its header"
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_tables.py ${CMAKE_SOURCE_DIR})
set_tests_properties("docs: every Markdown table in README.md and docs/ has rows as wide as its header"
  PROPERTIES LABELS docs)
