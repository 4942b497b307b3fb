#pragma once
// Writing output files safely: a file is written whole or not at all (into a temporary file
// beside it, every write and the close checked, then renamed over the target), never through a
// symbolic link, and an existing file is replaced only when the caller allows it. Character
// devices and FIFOs (/dev/null, a pipe) are written directly, every write still checked: on
// /dev/full the write fails.
//
// Two kinds of failure: the target is one fabplan refuses (a link, a directory, an existing file
// it may not replace) or names no place (a missing folder, a file where a folder should be):
// InputError(path, 0, reason), bad input; the system fails the write (a full disk, no
// permission, a read-only file system): WriteError, with the path and strerror.

#include <stdexcept>
#include <string>
#include <string_view>

namespace fabplan::io {

// "cannot write PATH: REASON", REASON from strerror.
class WriteError : public std::runtime_error {
 public:
  WriteError(std::string path, std::string reason)
      : std::runtime_error("cannot write " + path + ": " + reason),
        path_(std::move(path)),
        reason_(std::move(reason)) {}
  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] const std::string& reason() const { return reason_; }

 private:
  std::string path_;
  std::string reason_;
};

struct WriteOptions {
  bool overwrite = true;         // false: an existing file is refused
  std::string how_to_overwrite;  // said when an existing file is refused, e.g. "give --force to replace it"
  bool sync = false;             // fsync the file before it replaces the target (slower, survives a crash)
};

// The name standard output goes by where a command takes "-" for it.
inline constexpr std::string_view kStandardOutput = "-";

// Throws InputError when `path` is a target fabplan refuses (a symbolic link, a directory, a
// socket or block device, or an existing file that `options` do not allow to replace), and
// WriteError when its state cannot be looked up. Lets a command check all its targets before
// it writes the first.
void check_target(const std::string& path, const WriteOptions& options = {});

// One output file being written: appends go to a temporary file beside the target (or straight
// to a device), commit() puts it in place. Destroyed uncommitted, it leaves the target untouched.
class OutputFile {
 public:
  explicit OutputFile(std::string path, const WriteOptions& options = {});
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  ~OutputFile();

  void append(std::string_view text);
  void commit();
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::string temporary_;  // empty when writing a device directly
  WriteOptions options_;
  int fd_ = -1;
  bool committed_ = false;
};

// Removes the temporary file of an OutputFile still being written. Async-signal-safe: for a
// program that a limit stops mid-write, so no temporary file is left beside the target.
void remove_unfinished_file();

// The folder and the ones above it, made when missing (a file on the way is bad input).
void make_folder(const std::string& path);

// The whole file at once (check_target, then an OutputFile).
void write_file(const std::string& path, std::string_view text, const WriteOptions& options = {});

// Text to standard output, flushed and checked (a closed pipe or /dev/full fails); std::cout's
// buffer is flushed first so the order stays.
void write_standard_output(std::string_view text);

}  // namespace fabplan::io
