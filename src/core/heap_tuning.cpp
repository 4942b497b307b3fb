#include "core/heap_tuning.hpp"

#include <cstdlib>  // defines __GLIBC__ on glibc

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace fabplan {

void keep_freed_memory_for_reuse() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);   // blocks up to 32 MiB (glibc's largest) come from the heap ...
  mallopt(M_TRIM_THRESHOLD, 256 * 1024 * 1024);  // ... and the heap gives back only what is beyond 256 MiB free
#endif
}

}  // namespace fabplan
