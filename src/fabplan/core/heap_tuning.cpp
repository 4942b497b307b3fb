#include "fabplan/core/heap_tuning.hpp"

#include <cstdlib>  // defines __GLIBC__ on glibc

#include <cstdint>

#if defined(__GLIBC__)
#include <malloc.h>
#endif
#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace fabplan {

void keep_freed_memory_for_reuse() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);   // blocks up to 32 MiB (glibc's largest) come from the heap ...
  mallopt(M_TRIM_THRESHOLD, 256 * 1024 * 1024);  // ... and the heap gives back only what is beyond 256 MiB free
#endif
}

void populate(void* data, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_POPULATE_WRITE)
  constexpr std::uintptr_t kPage = 4096;
  // Below this the call costs more than the faults it saves, and the memory is
  // most likely reused from the heap and backed already.
  constexpr std::size_t kWorthIt = 64 * 1024;
  if (bytes < kWorthIt) return;
  char* const first = static_cast<char*>(data);
  char* const begin = first + ((kPage - reinterpret_cast<std::uintptr_t>(first) % kPage) % kPage);
  char* const end = first + bytes - reinterpret_cast<std::uintptr_t>(first + bytes) % kPage;
  if (end > begin) madvise(begin, static_cast<std::size_t>(end - begin), MADV_POPULATE_WRITE);
#else
  (void)data;
  (void)bytes;
#endif
}

}  // namespace fabplan
