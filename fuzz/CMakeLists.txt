# The fuzz entries (fuzz_entries.hpp): one function per target, shared by the libFuzzer targets
# (FABPLAN_FUZZ, built with clang) and the regression test of the normal build (tests/fuzz/).
add_library(fabplan_fuzz_entries STATIC fuzz_entries.cpp)
target_include_directories(fabplan_fuzz_entries PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(fabplan_fuzz_entries PUBLIC fabplan_sim fabplan_view fabplan_plan fabplan_studgrid fabplan_cell fabplan_formats fabplan_io
                                           nlohmann_json::nlohmann_json PRIVATE fabplan_warnings)

if(FABPLAN_FUZZ)
  set(fabplan_fuzz_targets ldraw_reader plan_reader cell_reader timeline_reader plan_pipeline model_formats)
  foreach(target IN LISTS fabplan_fuzz_targets)
    add_executable(fuzz_${target} ${target}.cpp)
    target_link_libraries(fuzz_${target} PRIVATE fabplan_fuzz_entries fabplan_warnings)
    # The libraries are instrumented with fuzzer-no-link (top-level CMakeLists.txt); the targets
    # link libFuzzer's main.
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    set_target_properties(fuzz_${target} PROPERTIES OUTPUT_NAME ${target} RUNTIME_OUTPUT_DIRECTORY
                                                                          "${PROJECT_BINARY_DIR}/fuzz")
  endforeach()
  list(TRANSFORM fabplan_fuzz_targets PREPEND fuzz_)
  add_custom_target(fabplan_fuzzers DEPENDS ${fabplan_fuzz_targets})
endif()
