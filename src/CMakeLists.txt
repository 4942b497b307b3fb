# One library per folder; dependencies point one way (each link below is one that includes use):
# core <- search <- studgrid; core <- cell <- studgrid <- plan <- sim <- apps; robot (kinematics, Eigen only) <- cell;
# core <- io (safe file reading and writing) <- cell, studgrid, plan, apps; core, io <- formats <- sim, apps; core, io <- ldraw <- studgrid;
# cell, robot <- exec (the execution engine) <- sim, apps; studgrid <- plan <- view <- apps (docs/architecture.md).
# plan holds the plan file's document, reader, writer and the checker, which replays plan-format.md's
# DUPLO rules on stud-grid layouts: so plan sits above studgrid.
# Each is installed and exported as fabplan::<folder> (cmake/install.cmake); headers are included
# as "fabplan/<folder>/<name>.hpp" in the tree and installed alike.
function(fabplan_library name dir)
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp")
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>"
                                            "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
  target_link_libraries(${name} PRIVATE $<BUILD_INTERFACE:fabplan_warnings>)
  string(REPLACE "fabplan_" "" export_name "${name}")
  set_target_properties(${name} PROPERTIES EXPORT_NAME ${export_name})
  set_property(GLOBAL APPEND PROPERTY FABPLAN_LIBRARIES ${name})
endfunction()

fabplan_library(fabplan_core fabplan/core)
# fabplan/core/version.hpp: the project's version, configured into the build folder.
configure_file("${CMAKE_CURRENT_SOURCE_DIR}/fabplan/core/version.hpp.in"
               "${CMAKE_CURRENT_BINARY_DIR}/generated/fabplan/core/version.hpp"
               @ONLY)
target_include_directories(fabplan_core PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>")

# io: reading and writing files safely (regular files only, size and depth caps, checked and whole writes).
fabplan_library(fabplan_io fabplan/io)
target_link_libraries(fabplan_io PUBLIC fabplan_core nlohmann_json::nlohmann_json)

# formats: outside model formats (APEX-MR task files, BrickGPT text) recognised by content and
# written as LDraw text; no domain (docs/formats.md).
fabplan_library(fabplan_formats fabplan/formats)
target_link_libraries(fabplan_formats PUBLIC fabplan_core PRIVATE fabplan_io nlohmann_json::nlohmann_json)

fabplan_library(fabplan_search fabplan/search)
target_link_libraries(fabplan_search PUBLIC fabplan_core)

fabplan_library(fabplan_robot fabplan/robot)
target_link_libraries(fabplan_robot PUBLIC Eigen3::Eigen)

fabplan_library(fabplan_cell fabplan/cell)
target_link_libraries(fabplan_cell PUBLIC fabplan_robot fabplan_core PRIVATE fabplan_io nlohmann_json::nlohmann_json)

fabplan_library(fabplan_exec fabplan/exec)
target_link_libraries(fabplan_exec PUBLIC fabplan_cell fabplan_robot PRIVATE Threads::Threads)

# ldraw: the LDraw parts library as files (finding parts, resolving subfiles, measuring boxes and studs).
fabplan_library(fabplan_ldraw fabplan/ldraw)
target_link_libraries(fabplan_ldraw PUBLIC fabplan_core Eigen3::Eigen PRIVATE fabplan_io)

fabplan_library(fabplan_studgrid fabplan/studgrid)
target_link_libraries(fabplan_studgrid PUBLIC fabplan_cell fabplan_search fabplan_ldraw fabplan_core PRIVATE fabplan_io Eigen3::Eigen)
embed_text(fabplan_studgrid duplo_parts_tsv "${PROJECT_SOURCE_DIR}/data/duplo/duplo_parts.tsv")
embed_text(fabplan_studgrid system_parts_tsv "${PROJECT_SOURCE_DIR}/data/system/system_parts.tsv")
embed_text(fabplan_studgrid ldraw_colours_tsv "${PROJECT_SOURCE_DIR}/data/duplo/ldraw_colours.tsv")
# The case-study models travel with the program: `fabplan plan` with no model plans @house.ldr.
embed_text(fabplan_studgrid example_house_ldr "${PROJECT_SOURCE_DIR}/examples/duplo/house.ldr")
embed_text(fabplan_studgrid example_house_scene_ldr "${PROJECT_SOURCE_DIR}/examples/duplo/house-scene.ldr")
embed_text(fabplan_studgrid example_diamond_ldr "${PROJECT_SOURCE_DIR}/examples/duplo/diamond.ldr")
embed_text(fabplan_studgrid example_diamond_scene_ldr "${PROJECT_SOURCE_DIR}/examples/duplo/diamond-scene.ldr")

fabplan_library(fabplan_plan fabplan/plan)
target_link_libraries(fabplan_plan PUBLIC fabplan_studgrid fabplan_core nlohmann_json::nlohmann_json PRIVATE fabplan_io)

fabplan_library(fabplan_sim fabplan/sim)
target_link_libraries(fabplan_sim PUBLIC fabplan_plan fabplan_exec fabplan_studgrid nlohmann_json::nlohmann_json
                      PRIVATE fabplan_formats)
# The APEX-MR tasks travel with the program for `fabplan bench --experiment apex-mr` (one copy of the
# data, tests/data/apex-mr, its MIT licence beside it and compiled in with it).
set(apex_mr_data "${PROJECT_SOURCE_DIR}/tests/data/apex-mr")
# The lists match src/fabplan/sim/apex_mr_experiment.cpp: a file missing here fails the build.
foreach(task R S big_chair bridge cliff faucet fish_high guitar rss stairs_rotated tower vessel)
  embed_text(fabplan_sim apex_mr_task_${task} "${apex_mr_data}/assembly_tasks/${task}.json")
endforeach()
foreach(task R S big_chair bridge cliff faucet fish_high guitar rss stairs_rotated vessel)  # tower has no set-up
  embed_text(fabplan_sim apex_mr_setup_${task} "${apex_mr_data}/env_setup/env_setup_${task}.json")
endforeach()
embed_text(fabplan_sim apex_mr_library "${apex_mr_data}/lego_library.json")
embed_text(fabplan_sim apex_mr_licence "${apex_mr_data}/LICENSE")
embed_text(fabplan_sim system_one_robot_cell "${PROJECT_SOURCE_DIR}/examples/cells/system-one-robot.json")
embed_text(fabplan_sim system_two_robots_cell "${PROJECT_SOURCE_DIR}/examples/cells/system-two-robots.json")

fabplan_library(fabplan_view fabplan/view)
target_link_libraries(fabplan_view PUBLIC fabplan_plan fabplan_studgrid nlohmann_json::nlohmann_json)

# api: planning, validating and simulating model files as one call each (the program's commands
# and the Python module share it).
fabplan_library(fabplan_api fabplan/api)
target_link_libraries(fabplan_api PUBLIC fabplan_sim fabplan_plan fabplan_studgrid fabplan_cell fabplan_core
                      PRIVATE fabplan_formats fabplan_io)

# fabplan::fabplan: every library, what a program built on fabplan links.
add_library(fabplan_all INTERFACE)
get_property(fabplan_libraries GLOBAL PROPERTY FABPLAN_LIBRARIES)
target_link_libraries(fabplan_all INTERFACE ${fabplan_libraries})
set_target_properties(fabplan_all PROPERTIES EXPORT_NAME fabplan)
add_library(fabplan::fabplan ALIAS fabplan_all)
