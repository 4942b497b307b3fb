#include "fabplan/io/file_read.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>

#include "fabplan/core/input_error.hpp"

namespace fabplan::io {
namespace {

std::atomic<std::size_t> g_max_file_bytes{kDefaultMaxFileBytes};

std::string kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

std::string megabytes(std::size_t bytes) { return std::to_string((bytes + (std::size_t{1} << 20) - 1) >> 20) + " MiB"; }

// Closes the descriptor however the read ends.
class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  [[nodiscard]] int get() const { return fd_; }

 private:
  int fd_;
};

}  // namespace

std::string read_input_file(const std::string& path, std::size_t max_bytes) {
  // O_NONBLOCK: opening a FIFO must not wait for a writer; fstat then refuses it.
  const Descriptor fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC));
  if (fd.get() < 0) throw InputError(path, 0, std::string("cannot read the file: ") + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0)
    throw InputError(path, 0, std::string("cannot read the file: ") + std::strerror(errno));
  if (!S_ISREG(st.st_mode)) throw InputError(path, 0, "is " + kind_of(st.st_mode) + ", not a file");
  if (static_cast<std::size_t>(st.st_size) > max_bytes) {
    throw InputError(path, 0,
                     "the file is " + megabytes(static_cast<std::size_t>(st.st_size)) + ", more than the cap of " +
                         megabytes(max_bytes) + " (raise it with --max-file-size MIB)");
  }
  std::string text;
  text.resize(static_cast<std::size_t>(st.st_size));
  std::size_t got = 0;
  // A file that grows while it is read is read up to the cap, and one byte more to notice.
  while (true) {
    if (got == text.size()) {
      if (text.size() > max_bytes) {
        throw InputError(
            path, 0,
            "the file is larger than the cap of " + megabytes(max_bytes) + " (raise it with --max-file-size MIB)");
      }
      text.resize(std::min(max_bytes + 1, std::max<std::size_t>(text.size() * 2, 4096)));
    }
    const ssize_t n = ::read(fd.get(), text.data() + got, text.size() - got);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw InputError(path, 0, std::string("cannot read the file: ") + std::strerror(errno));
    }
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  text.resize(got);
  return text;
}

void set_max_file_bytes(std::size_t max_bytes) { g_max_file_bytes = max_bytes; }
std::size_t max_file_bytes() { return g_max_file_bytes; }

}  // namespace fabplan::io
