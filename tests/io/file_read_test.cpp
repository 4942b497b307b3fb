#include "fabplan/io/file_read.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "fabplan/core/input_error.hpp"

namespace fabplan::io {
namespace {

std::string scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("fabplan-io-read-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

std::string error_of(const std::string& path, std::size_t max_bytes = kDefaultMaxFileBytes) {
  try {
    (void)read_input_file(path, max_bytes);
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    return e.reason();
  }
  ADD_FAILURE() << path << " was read";
  return "";
}

TEST(FileRead, ReadsARegularFileWhole) {
  const std::string path = scratch("text.ldr");
  std::ofstream(path, std::ios::binary) << "0 a\r\n1 2 3\n";
  EXPECT_EQ(read_input_file(path), "0 a\r\n1 2 3\n");
}

TEST(FileRead, RefusesWhatIsNotARegularFileByName) {
  EXPECT_EQ(error_of(std::filesystem::temp_directory_path().string()), "is a directory, not a file");
  EXPECT_EQ(error_of("/dev/zero"), "is a character device, not a file");  // would be read forever
  const std::string fifo = scratch("pipe");
  ::unlink(fifo.c_str());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(error_of(fifo), "is a FIFO (named pipe), not a file");  // and does not wait for a writer
}

TEST(FileRead, SaysWhyAMissingFileCannotBeRead) {
  EXPECT_EQ(error_of(scratch("missing.ldr")), "cannot read the file: No such file or directory");
}

TEST(FileRead, RefusesAFileOverTheCapBeforeReadingIt) {
  const std::string path = scratch("big.ldr");
  std::ofstream(path, std::ios::binary) << std::string(3u << 20, '0');
  EXPECT_EQ(error_of(path, std::size_t{2} << 20),
            "the file is 3 MiB, more than the cap of 2 MiB (raise it with --max-file-size MIB)");
  EXPECT_EQ(read_input_file(path, std::size_t{3} << 20).size(), 3u << 20);
}

}  // namespace
}  // namespace fabplan::io
