#include "core/process_memory.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cstdlib>

namespace fabplan {

std::size_t resident_bytes() {
#if defined(__linux__)
  // /proc/self/statm: "size resident shared text lib data dt", in pages. A raw read: no
  // allocation, so it is safe to call near a memory limit.
  const int fd = ::open("/proc/self/statm", O_RDONLY | O_CLOEXEC);
  if (fd < 0) return 0;
  char buffer[128];
  const ssize_t n = ::read(fd, buffer, sizeof buffer - 1);
  ::close(fd);
  if (n <= 0) return 0;
  buffer[n] = '\0';
  char* rest = nullptr;
  (void)std::strtoull(buffer, &rest, 10);              // size
  const unsigned long long pages = std::strtoull(rest, nullptr, 10);  // resident
  return static_cast<std::size_t>(pages) * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
#else
  return 0;
#endif
}

}  // namespace fabplan
