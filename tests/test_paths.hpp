#pragma once
// Where the tests and benchmarks find the sources, their data and the program. The values live in
// one file that CMake generates (build/.../tests/test_paths.cpp) rather than in compile
// definitions, so a clean clone in another folder compiles the same test objects (the compiler
// cache serves them) and only that file anew. Pointers to literals: constant-initialised, safe
// to use in other files' static initialisers.

namespace fabplan::test_paths {

extern const char* const kSourceDir;   // the project's source folder
extern const char* const kTestData;    // tests/data
extern const char* const kFabplanExe;  // the fabplan program built with the tests

}  // namespace fabplan::test_paths
