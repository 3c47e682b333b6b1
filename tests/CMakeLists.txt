# Catch2 test suite. The default run (ctest -LE slow) covers everything but
# the long validations tagged [slow], which run with: ctest -L slow. Tests
# tagged [heavy] (label heavy) are in the default run but not under the
# sanitizers (tools/sanitize): physics validations that take minutes there
# and step code that shorter tests also step.
find_package(Catch2 2 REQUIRED)
include(Catch)

add_subdirectory(plugin)

add_executable(oobleck_tests
  support/main.cpp
  support/TestSupport.cpp
  unit/test_block_average.cpp
  unit/test_bodies.cpp
  unit/test_boundaries.cpp
  unit/test_body_file.cpp
  unit/test_config.cpp
  unit/test_contact_store.cpp
  unit/test_simd.cpp
  unit/test_config_errors.cpp
  unit/test_output.cpp
  unit/test_packing.cpp
  unit/test_plugins.cpp
  unit/test_quantity.cpp
  unit/test_scheduler.cpp
  unit/test_solid_coverage.cpp
  unit/test_store_choice.cpp
  unit/test_timeseries.cpp
  unit/test_units.cpp
  unit/test_variants.cpp
  physics/test_clumps.cpp
  physics/test_coupling.cpp
  physics/test_contacts.cpp
  physics/test_implicit_contacts.cpp
  physics/test_couette.cpp
  physics/test_forcing.cpp
  physics/test_free_bodies.cpp
  physics/test_shear_thickening.cpp
  physics/test_suspension_stress.cpp
  physics/test_friction_plugins.cpp
  physics/test_jamming.cpp
  physics/test_lubrication.cpp
  physics/test_poiseuille.cpp
  physics/test_pressure_control.cpp
  physics/test_shear_control.cpp
  physics/test_stokes_drag.cpp
  physics/test_taylor_green.cpp
  regression/test_scenarios.cpp
  regression/test_restart.cpp
  regression/test_hostile_input.cpp
)
target_link_libraries(oobleck_tests PRIVATE oobleck_framework oobleck_modules oobleck_boundaries Catch2::Catch2 ${HDF5_C_LIBRARIES})
target_include_directories(oobleck_tests PRIVATE ${HDF5_INCLUDE_DIRS})
target_compile_definitions(oobleck_tests PRIVATE
  OOBLECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  OOBLECK_BINARY_DIR="${PROJECT_BINARY_DIR}"
  OOBLECK_PROBE_PLUGIN="$<TARGET_FILE:probe_plugin>"
  OOBLECK_CLASH_PLUGIN="$<TARGET_FILE:clash_plugin>"
  OOBLECK_ABI_MISMATCH_PLUGIN="$<TARGET_FILE:abi_mismatch_plugin>"
  OOBLECK_NO_ENTRY_PLUGIN="$<TARGET_FILE:no_entry_plugin>"
  OOBLECK_CUNDALL_STRACK_PLUGIN="$<TARGET_FILE:cundall_strack>"
  OOBLECK_ROLLING_FRICTION_PLUGIN="$<TARGET_FILE:rolling_friction>")
set_target_properties(oobleck_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
add_dependencies(oobleck_tests oobleck probe_plugin clash_plugin abi_mismatch_plugin no_entry_plugin cundall_strack
                 rolling_friction)

# ctest -j runs tests side by side: one OpenMP thread each, so that they do
# not oversubscribe the cores (the threaded paths are run by the CLI tests and
# by the tests that set their own thread count). The ThreadSanitizer build
# (tools/sanitize thread) runs every test on 2.
set(OOBLECK_TEST_THREADS 1 CACHE STRING "OpenMP threads of each test")
catch_discover_tests(oobleck_tests TEST_SPEC "~[slow]~[heavy]" PROPERTIES ENVIRONMENT
                     "OMP_NUM_THREADS=${OOBLECK_TEST_THREADS}")
catch_discover_tests(oobleck_tests TEST_SPEC "[heavy]~[slow]" PROPERTIES LABELS heavy ENVIRONMENT
                     "OMP_NUM_THREADS=${OOBLECK_TEST_THREADS}")
catch_discover_tests(oobleck_tests TEST_SPEC "[slow]" TEST_PREFIX "slow: " PROPERTIES LABELS slow ENVIRONMENT
                     "OMP_NUM_THREADS=${OOBLECK_TEST_THREADS}")

# The Python tools end to end, each a script given the source and build
# folders; its runs take one OpenMP thread each.
# A label after the script (heavy) goes to the test's LABELS.
function(tool_test name script)
  add_test(NAME "tools: ${name}" COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/${script} ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
  set_tests_properties("tools: ${name}" PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=${OOBLECK_TEST_THREADS}"
                       LABELS "${ARGN}")
endfunction()
tool_test("a sweep collects its runs and tools/rheology draws the paper's figures" test_sweep.sh)
tool_test("compare gives each observable's verdict between variants" test_compare.sh heavy)
tool_test("a campaign records its runs' summaries and resumes from them without rerunning" test_campaign.sh)
tool_test("rheology recovers the paper's mu(Iv) and phi(Iv) parameters from a noisy synthetic table"
          test_rheology_fit.sh)
tool_test("speed_accuracy charts error against wall time" test_speed_accuracy.sh)
add_test(NAME "tools: bench_ab alternates builds and reports each phase's median and range"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_bench_ab.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties("tools: bench_ab alternates builds and reports each phase's median and range" PROPERTIES
                     LABELS heavy)
add_test(NAME "install: the installed tree runs, builds a plugin out of tree with find_package(oobleck), and packs as a DEB"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_install.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
