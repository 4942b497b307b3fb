#pragma once
// Reading input files safely: only regular files are read (a directory, FIFO or device is bad
// input by name, never read forever), and never more than a cap of bytes, so no file can make
// fabplan spend memory or time before the first line is checked.

#include <cstddef>
#include <string>

namespace fabplan::io {

// The default cap on an input file's size; options raise it (--max-file-size).
inline constexpr std::size_t kDefaultMaxFileBytes = std::size_t{64} << 20;

// The cap read_input_file uses when it is given none (set once from the command line, before
// any file is read).
void set_max_file_bytes(std::size_t max_bytes);
[[nodiscard]] std::size_t max_file_bytes();

// The whole file. Throws InputError(path, 0, reason) when it is missing, not a regular file,
// unreadable or larger than `max_bytes`.
[[nodiscard]] std::string read_input_file(const std::string& path, std::size_t max_bytes = max_file_bytes());

}  // namespace fabplan::io
