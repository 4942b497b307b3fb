# The Python module: python/fabplan (the package) with its C++ side _fabplan, built into
# build/<preset>/python/fabplan so that PYTHONPATH=build/<preset>/python imports it; installed into
# lib/python3.N/dist-packages, where Debian's Python finds it under /usr/local and /usr.
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 REQUIRED CONFIG)

set(package_dir "${CMAKE_CURRENT_BINARY_DIR}/fabplan")
# NO_EXTRAS: no link-time optimisation (the libraries it links have none either) and no stripping.
pybind11_add_module(fabplan_python MODULE NO_EXTRAS fabplan_module.cpp)
target_link_libraries(fabplan_python PRIVATE fabplan_api nlohmann_json::nlohmann_json fabplan_warnings)
set_target_properties(fabplan_python PROPERTIES OUTPUT_NAME _fabplan LIBRARY_OUTPUT_DIRECTORY "${package_dir}")
configure_file("${CMAKE_CURRENT_SOURCE_DIR}/fabplan/__init__.py" "${package_dir}/__init__.py" COPYONLY)

set(FABPLAN_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where the Python package fabplan is installed, under the prefix")
install(TARGETS fabplan_python LIBRARY DESTINATION "${FABPLAN_PYTHON_INSTALL_DIR}/fabplan")
install(FILES "${CMAKE_CURRENT_SOURCE_DIR}/fabplan/__init__.py" DESTINATION "${FABPLAN_PYTHON_INSTALL_DIR}/fabplan")

if(FABPLAN_TESTS)
  add_test(NAME python_unittest COMMAND "${Python3_EXECUTABLE}" -m unittest discover -v -s
                                        "${CMAKE_CURRENT_SOURCE_DIR}/tests" -t "${CMAKE_CURRENT_SOURCE_DIR}/tests")
  set_tests_properties(python_unittest PROPERTIES TIMEOUT 300 ENVIRONMENT
                       "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};FABPLAN_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()
