// libFuzzer target: a model in an outside format (APEX-MR, BrickGPT) through its reader and converter
// (fuzz_entries.hpp, docs/fuzzing.md).

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_entries.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static_cast<void>(fabplan::fuzz::run_model_formats(std::string_view(reinterpret_cast<const char*>(data), size)));
  return 0;
}
