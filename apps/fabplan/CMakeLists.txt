file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(fabplan ${sources})
target_link_libraries(fabplan PRIVATE fabplan_api fabplan_io fabplan_formats fabplan_view fabplan_sim fabplan_exec fabplan_studgrid CLI11::CLI11 nlohmann_json::nlohmann_json fabplan_warnings)
# The executable lands at the top of the build folder: build/release/fabplan.
set_target_properties(fabplan PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
# The viewer's page script (viewer/, built by scripts/setup.sh with npm) travels
# with the program when it has been built; CONFIGURE_DEPENDS re-runs CMake when it appears.
file(GLOB viewer_bundle CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/viewer/dist/viewer.js")
if(viewer_bundle)
  embed_text(fabplan viewer_bundle_js "${PROJECT_SOURCE_DIR}/viewer/dist/viewer.js")
  target_compile_definitions(fabplan PRIVATE FABPLAN_HAVE_VIEWER=1)
else()
  message(STATUS "viewer/dist/viewer.js not built: 'fabplan view' will say so (run scripts/setup.sh)")
  target_compile_definitions(fabplan PRIVATE FABPLAN_HAVE_VIEWER=0)
endif()
