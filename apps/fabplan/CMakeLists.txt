file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(fabplan ${sources})
target_link_libraries(fabplan PRIVATE fabplan_sim fabplan_duplo CLI11::CLI11 nlohmann_json::nlohmann_json fabplan_warnings)
# The executable lands at the top of the build folder: build/release/fabplan.
set_target_properties(fabplan PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
# The case-study models travel with the program: `fabplan plan` with no model plans @house.ldr.
embed_text(fabplan example_house_ldr "${PROJECT_SOURCE_DIR}/examples/duplo/house.ldr")
embed_text(fabplan example_house_scene_ldr "${PROJECT_SOURCE_DIR}/examples/duplo/house-scene.ldr")
embed_text(fabplan example_diamond_ldr "${PROJECT_SOURCE_DIR}/examples/duplo/diamond.ldr")
embed_text(fabplan example_diamond_scene_ldr "${PROJECT_SOURCE_DIR}/examples/duplo/diamond-scene.ldr")
