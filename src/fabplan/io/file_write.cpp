#include "fabplan/io/file_write.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <optional>
#include <vector>

#include "fabplan/core/input_error.hpp"

namespace fabplan::io {
namespace {

std::string system_reason() { return std::strerror(errno); }

// A failure of the system call just made: a path that names no place (a missing folder, a file
// where a folder should be) is bad input; anything else (no space, no permission, a read-only
// file system, an I/O error) is a write that failed.
[[noreturn]] void fail(const std::string& path) {
  const int error = errno;
  if (error == ENOENT || error == ENOTDIR || error == ENAMETOOLONG || error == ELOOP) {
    throw InputError(path, 0, std::string("cannot write the file: ") + std::strerror(error));
  }
  throw WriteError(path, std::strerror(error));
}

// What lstat says of `path`: its mode, or nothing when there is no such file.
std::optional<mode_t> target_mode(const std::string& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) == 0) return st.st_mode;
  if (errno == ENOENT) return std::nullopt;
  fail(path);
}

bool written_directly(mode_t mode) { return S_ISCHR(mode) || S_ISFIFO(mode); }

[[noreturn]] void refuse_existing(const std::string& path, const WriteOptions& options) {
  throw InputError(
      path, 0, "the file exists already" + (options.how_to_overwrite.empty() ? "" : "; " + options.how_to_overwrite));
}

// The mode a new file gets from open(..., 0666): what the umask leaves. umask can only be read by
// setting it; it is put back at once (fabplan writes its files from one thread).
mode_t new_file_mode() {
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return 0666 & ~mask;
}

std::string temporary_pattern(const std::string& path) {
  const std::filesystem::path target(path);
  std::filesystem::path dir = target.parent_path();
  if (dir.empty()) dir = ".";
  return (dir / ("." + target.filename().string() + ".fabplan-XXXXXX")).string();
}

void write_all(int fd, std::string_view text, const std::string& path) {
  while (!text.empty()) {
    const ssize_t n = ::write(fd, text.data(), text.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      throw WriteError(path, system_reason());
    }
    text.remove_prefix(static_cast<std::size_t>(n));
  }
}

// Puts the finished temporary file in place; without overwrite, never over a file that has
// appeared since the target was checked (RENAME_NOREPLACE where the file system has it).
void move_into_place(const std::string& temporary, const std::string& path, const WriteOptions& options) {
  if (!options.overwrite) {
    if (::renameat2(AT_FDCWD, temporary.c_str(), AT_FDCWD, path.c_str(), RENAME_NOREPLACE) == 0) return;
    if (errno == EEXIST) refuse_existing(path, options);
    if (errno != EINVAL && errno != ENOSYS) throw WriteError(path, system_reason());
    if (target_mode(path)) refuse_existing(path, options);
  }
  // rename replaces a link that appeared meanwhile, never the file it points to.
  if (::rename(temporary.c_str(), path.c_str()) != 0) throw WriteError(path, system_reason());
}

}  // namespace

void check_target(const std::string& path, const WriteOptions& options) {
  if (path.empty()) throw InputError("(an empty file name)", 0, "cannot write a file without a name");
  const std::optional<mode_t> mode = target_mode(path);
  if (!mode || written_directly(*mode)) return;
  if (S_ISLNK(*mode)) {
    throw InputError(path, 0, "is a symbolic link: fabplan does not write through links (name the file itself)");
  }
  if (S_ISDIR(*mode)) throw InputError(path, 0, "is a directory, not a file");
  if (!S_ISREG(*mode)) throw InputError(path, 0, "is neither a file nor a character device");
  if (!options.overwrite) refuse_existing(path, options);
}

namespace {

// The temporary file being written, for a program stopped by a limit to remove (one at a time:
// fabplan writes its files one after the other). Plain storage: read from a signal handler.
char g_unfinished[4096];
std::atomic<bool> g_has_unfinished{false};

void note_unfinished(const std::string& temporary) {
  if (temporary.size() >= sizeof g_unfinished) return;
  std::memcpy(g_unfinished, temporary.c_str(), temporary.size() + 1);
  g_has_unfinished = true;
}

}  // namespace

void remove_unfinished_file() {
  if (g_has_unfinished.exchange(false)) ::unlink(g_unfinished);
}

OutputFile::OutputFile(std::string path, const WriteOptions& options) : path_(std::move(path)), options_(options) {
  check_target(path_, options_);
  struct stat st {};
  const bool exists = ::lstat(path_.c_str(), &st) == 0;
  if (exists && written_directly(st.st_mode)) {
    fd_ = ::open(path_.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
    if (fd_ < 0) fail(path_);
    return;
  }
  std::string pattern = temporary_pattern(path_);
  fd_ = ::mkostemp(pattern.data(), O_CLOEXEC);
  if (fd_ < 0) fail(path_);
  temporary_ = pattern;
  note_unfinished(temporary_);
  // The file keeps the mode of the one it replaces; a new one gets what open() would give it.
  const mode_t mode = exists && S_ISREG(st.st_mode) ? (st.st_mode & 07777) : new_file_mode();
  if (::fchmod(fd_, mode) != 0) {
    const std::string reason = system_reason();
    ::close(fd_);  // the destructor does not run for a constructor that throws
    ::unlink(temporary_.c_str());
    throw WriteError(path_, reason);
  }
}

OutputFile::~OutputFile() {
  if (!temporary_.empty()) g_has_unfinished = false;
  if (fd_ >= 0) ::close(fd_);
  if (!committed_ && !temporary_.empty()) ::unlink(temporary_.c_str());
}

void OutputFile::append(std::string_view text) {
  if (committed_ || fd_ < 0) throw std::logic_error("OutputFile::append after commit: " + path_);
  write_all(fd_, text, path_);
}

void OutputFile::commit() {
  if (committed_ || fd_ < 0) throw std::logic_error("OutputFile::commit twice: " + path_);
  if (options_.sync && !temporary_.empty() && ::fsync(fd_) != 0) throw WriteError(path_, system_reason());
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) throw WriteError(path_, system_reason());
  if (!temporary_.empty()) move_into_place(temporary_, path_, options_);
  committed_ = true;
}

void make_folder(const std::string& path) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (std::filesystem::exists(status) && !std::filesystem::is_directory(status)) {
    throw InputError(path, 0, "is not a folder");
  }
  std::filesystem::create_directories(path, ec);
  if (!ec) return;
  errno = ec.value();
  fail(path);
}

void write_file(const std::string& path, std::string_view text, const WriteOptions& options) {
  OutputFile file(path, options);
  file.append(text);
  file.commit();
}

void write_standard_output(std::string_view text) {
  const std::string name = "standard output";
  std::cout.flush();
  if (!std::cout) throw WriteError(name, "the output stream failed");
  write_all(STDOUT_FILENO, text, name);
}

}  // namespace fabplan::io
