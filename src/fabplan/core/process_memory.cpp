#include "fabplan/core/process_memory.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cstdlib>

namespace fabplan {

namespace {

// Field `index` (0-based) of /proc/self/statm, "size resident shared text lib data dt", in
// bytes. A raw read: no allocation, so it is safe to call near a memory limit.
std::size_t statm_field(int index) {
#if defined(__linux__)
  const int fd = ::open("/proc/self/statm", O_RDONLY | O_CLOEXEC);
  if (fd < 0) return 0;
  char buffer[128];
  const ssize_t n = ::read(fd, buffer, sizeof buffer - 1);
  ::close(fd);
  if (n <= 0) return 0;
  buffer[n] = '\0';
  char* at = buffer;
  unsigned long long pages = 0;
  for (int k = 0; k <= index; ++k) pages = std::strtoull(at, &at, 10);
  return static_cast<std::size_t>(pages) * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
#else
  (void)index;
  return 0;
#endif
}

}  // namespace

std::size_t resident_bytes() { return statm_field(1); }

std::size_t memory_in_use_bytes() {
#if defined(__SANITIZE_ADDRESS__)
  return resident_bytes();
#else
  return statm_field(5);
#endif
}

}  // namespace fabplan
