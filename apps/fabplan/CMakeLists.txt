file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(fabplan ${sources})
target_link_libraries(fabplan PRIVATE fabplan_sim fabplan_duplo CLI11::CLI11 nlohmann_json::nlohmann_json fabplan_warnings)
# The executable lands at the top of the build folder: build/release/fabplan.
set_target_properties(fabplan PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
