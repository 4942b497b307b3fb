# shelf_planner: a planning domain of its own (a shelf filled with boxes) planned with fabplan's
# search, built against an installed fabplan only:
#   cmake -S examples/plugin -B build/plugin -DCMAKE_PREFIX_PATH=<prefix> && cmake --build build/plugin
cmake_minimum_required(VERSION 3.25)
project(fabplan_plugin_example LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# The search is the point of the example: optimise unless asked otherwise.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# fabplan::fabplan: every fabplan library, its headers as "fabplan/<folder>/<name>.hpp".
find_package(fabplan 0.1 REQUIRED)

add_executable(shelf_planner
  main.cpp
  shelf_arguments.cpp
  shelf_attributes.cpp
  shelf_model.cpp
  shelf_skills.cpp
  free_gripper_module.cpp
  back_first_filter.cpp
  shelf_domain.cpp
  shelf_registry.cpp
  plan_report.cpp)
target_compile_options(shelf_planner PRIVATE -Wall -Wextra -Wpedantic -Werror)
target_link_libraries(shelf_planner PRIVATE fabplan::fabplan)
