# What `cmake --install` puts under the prefix (docs/library.md):
#   bin/fabplan                          the program
#   lib/libfabplan_*.a                   the libraries
#   include/fabplan/...                  the public headers and the headers they include
#   lib/cmake/fabplan/                   the package: find_package(fabplan) gives fabplan::fabplan
#   share/fabplan/{data,examples}        the part tables, the example models and cells
#   lib/python3.N/dist-packages/         the Python module (python/CMakeLists.txt)
include(CMakePackageConfigHelpers)

# The headers a program built on fabplan includes: the core and its module interfaces, the
# search, the domain registry, the plan document, simulation and the one-call api. Every header
# they include (in the tree) is installed with them, so the installed tree compiles on its own.
set(fabplan_public_headers
    fabplan/core/attribute.hpp fabplan/core/input_error.hpp fabplan/core/manipulator.hpp fabplan/core/modules.hpp
    fabplan/core/planning_problem.hpp fabplan/core/process_action.hpp fabplan/core/registry.hpp
    fabplan/core/situation.hpp fabplan/search/best_first_search.hpp fabplan/search/search_config.hpp
    fabplan/cell/robot_gripper_module.hpp fabplan/cell/cell_file.hpp fabplan/studgrid/register_domain.hpp
    fabplan/plan/plan_document.hpp fabplan/plan/plan_reader.hpp fabplan/plan/plan_writer.hpp
    fabplan/plan/plan_checker.hpp fabplan/sim/simulation.hpp fabplan/api/inputs.hpp fabplan/api/planner.hpp
    fabplan/api/plan_files.hpp)

# The headers `headers` include, transitively, as "fabplan/..." paths under src/.
function(fabplan_header_closure out)
  set(todo ${ARGN})
  set(seen)
  while(todo)
    list(POP_FRONT todo header)
    if(header IN_LIST seen OR header STREQUAL "fabplan/core/version.hpp")
      continue()
    endif()
    if(NOT EXISTS "${PROJECT_SOURCE_DIR}/src/${header}")
      message(FATAL_ERROR "install: public header src/${header} does not exist")
    endif()
    list(APPEND seen ${header})
    file(STRINGS "${PROJECT_SOURCE_DIR}/src/${header}" lines REGEX "^#include \"fabplan/")
    foreach(line IN LISTS lines)
      string(REGEX REPLACE "^#include \"([^\"]+)\".*" "\\1" included "${line}")
      list(APPEND todo ${included})
    endforeach()
  endwhile()
  set(${out} ${seen} PARENT_SCOPE)
endfunction()

fabplan_header_closure(fabplan_installed_headers ${fabplan_public_headers})
foreach(header IN LISTS fabplan_installed_headers)
  get_filename_component(folder "${header}" DIRECTORY)
  install(FILES "${PROJECT_SOURCE_DIR}/src/${header}" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/${folder}")
endforeach()
install(FILES "${PROJECT_BINARY_DIR}/src/generated/fabplan/core/version.hpp"
        DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/fabplan/core")

get_property(fabplan_libraries GLOBAL PROPERTY FABPLAN_LIBRARIES)
install(TARGETS ${fabplan_libraries} fabplan_all EXPORT fabplanTargets
        ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}")
install(TARGETS fabplan RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

set(fabplan_package_dir "${CMAKE_INSTALL_LIBDIR}/cmake/fabplan")
install(EXPORT fabplanTargets NAMESPACE fabplan:: DESTINATION "${fabplan_package_dir}")
configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/fabplanConfig.cmake.in"
                              "${PROJECT_BINARY_DIR}/fabplanConfig.cmake" INSTALL_DESTINATION "${fabplan_package_dir}")
# 0.x: a minor version may change the interfaces, so only the same minor version is compatible.
write_basic_package_version_file("${PROJECT_BINARY_DIR}/fabplanConfigVersion.cmake"
                                 COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/fabplanConfig.cmake" "${PROJECT_BINARY_DIR}/fabplanConfigVersion.cmake"
        DESTINATION "${fabplan_package_dir}")

install(DIRECTORY "${PROJECT_SOURCE_DIR}/data/" DESTINATION "${CMAKE_INSTALL_DATADIR}/fabplan/data")
install(DIRECTORY "${PROJECT_SOURCE_DIR}/examples/duplo" "${PROJECT_SOURCE_DIR}/examples/system"
                  "${PROJECT_SOURCE_DIR}/examples/cells" "${PROJECT_SOURCE_DIR}/examples/plugin"
                  "${PROJECT_SOURCE_DIR}/examples/python"
        DESTINATION "${CMAKE_INSTALL_DATADIR}/fabplan/examples")
