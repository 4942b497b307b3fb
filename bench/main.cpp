#include <benchmark/benchmark.h>

#include "fabplan/core/heap_tuning.hpp"

// As the fabplan executable does: what a search frees stays in the process for the next.
int main(int argc, char** argv) {
  fabplan::keep_freed_memory_for_reuse();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
