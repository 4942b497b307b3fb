file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
if(sources)
  add_executable(fabplan_bench ${sources})
  target_link_libraries(fabplan_bench PRIVATE fabplan_sim fabplan_studgrid fabplan_robot fabplan_view fabplan_test_paths
                                              benchmark::benchmark fabplan_warnings)
  add_dependencies(fabplan_bench fabplan)
  set_target_properties(fabplan_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
endif()
