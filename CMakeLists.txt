cmake_minimum_required(VERSION 3.25)
project(fabplan VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The libraries are static and also linked into the Python module, a shared object. Nothing
# relies on a symbol being replaced at load time, so the compiler may still inline across
# functions as it does for the program (without this GCC does not, under -fPIC).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options(-fno-semantic-interposition)
include(GNUInstallDirs)

option(FABPLAN_WERROR "Treat warnings as errors" OFF)
option(FABPLAN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FABPLAN_TESTS "Build the tests" ON)
option(FABPLAN_BENCH "Build the benchmarks" ON)
option(FABPLAN_VIEWER_TESTS "Run the viewer's JavaScript and browser tests with the others" ON)
option(FABPLAN_PYTHON "Build the Python module (pybind11) and its tests" ON)
option(FABPLAN_FUZZ "Build the libFuzzer targets of fuzz/ (clang; everything built with ASan + UBSan)" OFF)

# A compiler cache where one is installed (scripts/setup.sh installs ccache): a clean clone, CI's
# or another work tree's, reuses what compiled before. Paths under the source folder are hashed
# relative to it, so two clones share entries.
find_program(FABPLAN_CCACHE ccache)
if(FABPLAN_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CMAKE_COMMAND}" -E env "CCACHE_BASEDIR=${PROJECT_SOURCE_DIR}" CCACHE_NOHASHDIR=1
                                  "${FABPLAN_CCACHE}")
endif()

add_library(fabplan_warnings INTERFACE)
target_compile_options(fabplan_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                                  $<$<BOOL:${FABPLAN_WERROR}>:-Werror>)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 reports a false -Wrestrict inside std::string concatenation at -O2/-O3
  # (GCC bug 105329).
  target_compile_options(fabplan_warnings INTERFACE -Wno-restrict)
endif()
if(FABPLAN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  # The sanitizers' instrumentation makes GCC 12 report -Wmaybe-uninitialized
  # inside the standard library (std::regex, std::function), not in our code.
  target_compile_options(fabplan_warnings INTERFACE -Wno-maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined)
endif()
if(FABPLAN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FABPLAN_FUZZ needs clang (libFuzzer): configure with the fuzz preset")
  endif()
  # Every library is instrumented for libFuzzer's coverage and the sanitizers; the targets in
  # fuzz/ link libFuzzer itself (-fsanitize=fuzzer). UB stops the run, so libFuzzer saves it.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(Threads REQUIRED)

include(cmake/embed_text.cmake)

add_subdirectory(src)
add_subdirectory(apps/fabplan)
if(FABPLAN_TESTS)
  enable_testing()  # before the folders that add tests (python/)
endif()
if(FABPLAN_PYTHON)
  add_subdirectory(python)
endif()
include(cmake/install.cmake)
if(FABPLAN_FUZZ OR FABPLAN_TESTS)
  add_subdirectory(fuzz)  # the fuzz entries; the fuzz targets with FABPLAN_FUZZ
endif()
if(FABPLAN_TESTS OR FABPLAN_BENCH)
  # Where tests and benchmarks find the sources, their data and the program (test_paths.hpp): one
  # generated file instead of compile definitions, so a clone in another folder compiles the same
  # test objects and the compiler cache serves them.
  file(GENERATE OUTPUT "${PROJECT_BINARY_DIR}/tests/test_paths.cpp" CONTENT
  "#include \"test_paths.hpp\"
  namespace fabplan::test_paths {
  const char* const kSourceDir = \"${PROJECT_SOURCE_DIR}\";
  const char* const kTestData = \"${PROJECT_SOURCE_DIR}/tests/data\";
  const char* const kFabplanExe = \"$<TARGET_FILE:fabplan>\";
  }  // namespace fabplan::test_paths
  ")
  add_library(fabplan_test_paths STATIC "${PROJECT_BINARY_DIR}/tests/test_paths.cpp")
  target_include_directories(fabplan_test_paths PUBLIC "${PROJECT_SOURCE_DIR}/tests")
endif()
if(FABPLAN_TESTS)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(FABPLAN_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
