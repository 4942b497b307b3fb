#pragma once
// A search allocates its node and index arrays, frees them, and the next
// search allocates them again. By default glibc hands arrays over 128 KiB
// straight back to the kernel, so every search pays a page fault per 4 KiB
// page it touches (on a virtual machine, a large part of a search's time).
// Called once at start-up, this keeps freed memory in the process for reuse.
// What a search touches first can be backed in one call (populate).

#include <cstddef>

namespace fabplan {

void keep_freed_memory_for_reuse();

// Asks the kernel to back the whole pages within [data, data + bytes) at once,
// writable (Linux MADV_POPULATE_WRITE): one call instead of a page fault per
// page when the memory is first written. For blocks of 64 KiB and more; best
// effort: does nothing where not supported.
void populate(void* data, std::size_t bytes);

}  // namespace fabplan
