#pragma once
// The memory this process holds, as the operating system counts it: what a whole-command memory
// limit is measured against (the search's own estimate misses allocator slack and capacity).

#include <cstddef>

namespace fabplan {

// Resident set size in bytes (0 where the system does not say).
[[nodiscard]] std::size_t resident_bytes();

// What a limit on this process's memory counts: its data (the writable memory it has asked for,
// which RLIMIT_DATA caps and which is at least what of it is resident); under the sanitizers,
// whose shadow memory makes that figure meaningless, the resident set.
[[nodiscard]] std::size_t memory_in_use_bytes();

}  // namespace fabplan
