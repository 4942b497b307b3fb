include(GoogleTest)

# One test program per module folder, so a module's tests build and run on their own.
function(fabplan_test_suite name dir)
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp")
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARGN} fabplan_test_paths GTest::gtest GTest::gtest_main GTest::gmock
                                        fabplan_warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

fabplan_test_suite(core_tests core fabplan_core)
fabplan_test_suite(io_tests io fabplan_io)
fabplan_test_suite(formats_tests formats fabplan_formats fabplan_io)
fabplan_test_suite(search_tests search fabplan_cell fabplan_search)
fabplan_test_suite(cell_tests cell fabplan_cell)
fabplan_test_suite(exec_tests exec fabplan_exec)
# The kinematics are cross-checked against orocos-KDL (tests only; the library needs Eigen alone).
find_package(orocos_kdl REQUIRED)
fabplan_test_suite(robot_tests robot fabplan_robot ${orocos_kdl_LIBRARIES})
target_include_directories(robot_tests PRIVATE ${orocos_kdl_INCLUDE_DIRS})
fabplan_test_suite(studgrid_tests studgrid fabplan_studgrid fabplan_sim fabplan_formats fabplan_io)  # sim: its checker validates every plan
fabplan_test_suite(plan_tests plan fabplan_plan fabplan_sim)  # sim: plans made by the planner to read back
fabplan_test_suite(sim_tests sim fabplan_sim)
fabplan_test_suite(view_tests view fabplan_view fabplan_sim)  # sim: the tests read plan files
# The fuzz targets' entry functions (fuzz/fuzz_entries.hpp, built without libFuzzer here) on every
# saved finding and corpus seed of fuzz/.
fabplan_test_suite(fuzz_tests fuzz fabplan_fuzz_entries)
fabplan_test_suite(e2e_tests e2e fabplan_sim nlohmann_json::nlohmann_json)
if(TARGET e2e_tests)
  add_dependencies(e2e_tests fabplan)
endif()

# The viewer (viewer/): its JavaScript unit tests (node's test runner) and the
# page in headless Chromium. scripts/setup.sh installs node, npm's packages and
# Chromium; the browser test is skipped (exit 77) only when there is no Chromium.
# The sanitizer build leaves them out (FABPLAN_VIEWER_TESTS=OFF): they test JavaScript and a page,
# which the release build's run has tested already.
find_program(FABPLAN_NODE node)
if(NOT FABPLAN_VIEWER_TESTS)
  message(STATUS "the viewer's tests are left out of this build (FABPLAN_VIEWER_TESTS=OFF)")
elseif(FABPLAN_NODE AND EXISTS "${PROJECT_SOURCE_DIR}/viewer/node_modules")
  add_test(NAME viewer_unit_tests COMMAND "${FABPLAN_NODE}" --test test/unit/
           WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}/viewer")
  add_test(NAME viewer_browser_test
           COMMAND "${FABPLAN_NODE}" test/browser/viewer_browser_test.mjs "$<TARGET_FILE:fabplan>"
                   "${CMAKE_CURRENT_BINARY_DIR}/viewer-pages"
           WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}/viewer")
  set_tests_properties(viewer_browser_test PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
else()
  add_test(NAME viewer_unit_tests COMMAND "${CMAKE_COMMAND}" -E echo
           "node or viewer/node_modules is missing: run scripts/setup.sh")
  set_tests_properties(viewer_unit_tests PROPERTIES WILL_FAIL TRUE)
endif()
