#pragma once
// A search allocates its node and index arrays, frees them, and the next
// search allocates them again. By default glibc hands arrays over 128 KiB
// straight back to the kernel, so every search pays a page fault per 4 KiB
// page it touches (on a virtual machine, a large part of a search's time).
// Called once at start-up, this keeps freed memory in the process for reuse.

namespace fabplan {

void keep_freed_memory_for_reuse();

}  // namespace fabplan
