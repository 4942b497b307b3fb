// Writing output files: whole or not at all, never through a link, an existing file replaced
// only when allowed, every failure of the system reported with the path and its reason.

#include "fabplan/io/file_write.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "fabplan/core/input_error.hpp"

namespace fabplan::io {
namespace {

namespace fs = std::filesystem;

std::string read_back(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class FileWrite : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("fabplan_io_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::permissions(dir_, fs::perms::owner_all, ec);
    fs::remove_all(dir_, ec);
  }
  [[nodiscard]] std::string path(const std::string& name) const { return (dir_ / name).string(); }
  // Nothing but `names` in the folder: no temporary file left behind.
  void expect_only(std::initializer_list<std::string> names) const {
    std::set<std::string> found;
    for (const auto& e : fs::directory_iterator(dir_)) found.insert(e.path().filename().string());
    EXPECT_EQ(found, std::set<std::string>(names));
  }

  fs::path dir_;
};

TEST_F(FileWrite, WritesANewFileAndReplacesAnOldOne) {
  write_file(path("a.txt"), "first\n");
  EXPECT_EQ(read_back(path("a.txt")), "first\n");
  write_file(path("a.txt"), "second\n");
  EXPECT_EQ(read_back(path("a.txt")), "second\n");
  expect_only({"a.txt"});
}

TEST_F(FileWrite, ANewFileGetsTheUmaskModeAReplacedOneKeepsItsMode) {
  const mode_t mask = ::umask(022);
  write_file(path("new.txt"), "x");
  EXPECT_EQ(fs::status(path("new.txt")).permissions(), fs::perms(0644));
  fs::permissions(path("new.txt"), fs::perms(0600));
  write_file(path("new.txt"), "y");
  EXPECT_EQ(fs::status(path("new.txt")).permissions(), fs::perms(0600));
  ::umask(mask);
}

TEST_F(FileWrite, WithoutOverwriteAnExistingFileIsRefusedAndUntouched) {
  write_file(path("a.txt"), "old");
  WriteOptions keep;
  keep.overwrite = false;
  keep.how_to_overwrite = "give --force to replace it";
  try {
    write_file(path("a.txt"), "new", keep);
    FAIL() << "an existing file was replaced";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path("a.txt"));
    EXPECT_EQ(e.reason(), "the file exists already; give --force to replace it");
  }
  EXPECT_THROW(check_target(path("a.txt"), keep), InputError);
  EXPECT_EQ(read_back(path("a.txt")), "old");
  write_file(path("b.txt"), "new", keep);  // a new file is fine
  EXPECT_EQ(read_back(path("b.txt")), "new");
  expect_only({"a.txt", "b.txt"});
}

// A file that appears between the check and the rename is not replaced either.
TEST_F(FileWrite, WithoutOverwriteAFileThatAppearsMeanwhileIsNotReplaced) {
  WriteOptions keep;
  keep.overwrite = false;
  OutputFile out(path("a.txt"), keep);
  out.append("mine");
  write_file(path("a.txt"), "theirs");
  EXPECT_THROW(out.commit(), InputError);
  EXPECT_EQ(read_back(path("a.txt")), "theirs");
}

TEST_F(FileWrite, ASymbolicLinkIsRefusedAndItsTargetUntouched) {
  write_file(path("target.txt"), "precious");
  fs::create_symlink(path("target.txt"), path("link.txt"));
  fs::create_symlink(path("nowhere.txt"), path("dangling.txt"));
  for (const std::string name : {"link.txt", "dangling.txt"}) {
    try {
      write_file(path(name), "overwritten");
      FAIL() << name << " was written through";
    } catch (const InputError& e) {
      EXPECT_NE(e.reason().find("symbolic link"), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(read_back(path("target.txt")), "precious");
  EXPECT_FALSE(fs::exists(path("nowhere.txt")));
}

TEST_F(FileWrite, ADirectoryAndAnEmptyNameAreRefused) {
  fs::create_directory(path("sub"));
  EXPECT_THROW(write_file(path("sub"), "x"), InputError);
  EXPECT_THROW(write_file("", "x"), InputError);
}

TEST_F(FileWrite, AFullDeviceFailsWithTheSystemsReason) {
  try {
    write_file("/dev/full", "x");
    FAIL() << "/dev/full took the write";
  } catch (const WriteError& e) {
    EXPECT_EQ(e.path(), "/dev/full");
    EXPECT_STREQ(e.what(), "cannot write /dev/full: No space left on device");
  }
  write_file("/dev/null", "x");  // a device that takes it
}

// A path that names no place is bad input, not a failed write.
TEST_F(FileWrite, AFolderThatIsNotOneIsBadInputAndLeavesNothing) {
  write_file(path("file"), "x");
  try {
    write_file(path("file") + "/out.txt", "y");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.reason(), "cannot write the file: Not a directory");
  }
  EXPECT_THROW(write_file(path("missing") + "/out.txt", "y"), InputError);
  EXPECT_THROW(make_folder(path("file") + "/sub"), InputError);
  try {
    make_folder(path("file"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.reason(), "is not a folder");
  }
  make_folder(path("a/b/c"));
  EXPECT_TRUE(fs::is_directory(path("a/b/c")));
  fs::remove_all(path("a"));
  expect_only({"file"});
}

TEST_F(FileWrite, AReadOnlyFolderFailsWithTheReason) {
  fs::permissions(dir_, fs::perms(0555));
  if (::access(dir_.c_str(), W_OK) == 0) {
    // Root writes into read-only folders, but not into /sys: the system refuses, as it would.
    EXPECT_THROW(write_file("/sys/fabplan-io-test.txt", "x"), WriteError);
    EXPECT_THROW(make_folder("/sys/fabplan-io-test"), WriteError);
    return;
  }
  try {
    write_file(path("a.txt"), "x");
    FAIL();
  } catch (const WriteError& e) {
    EXPECT_STREQ(e.what(), ("cannot write " + path("a.txt") + ": Permission denied").c_str());
  }
  EXPECT_THROW(make_folder(path("sub")), WriteError);
}

TEST_F(FileWrite, AnUncommittedFileLeavesTheTargetAsItWas) {
  write_file(path("a.txt"), "old");
  {
    OutputFile out(path("a.txt"));
    out.append("half of the new");
  }
  EXPECT_EQ(read_back(path("a.txt")), "old");
  {
    OutputFile out(path("b.txt"));
    out.append("never committed");
  }
  expect_only({"a.txt"});
}

TEST_F(FileWrite, AppendsInPiecesMakeOneFile) {
  OutputFile out(path("runs.jsonl"));
  for (int k = 0; k < 3; ++k) out.append("{\"run\": " + std::to_string(k) + "}\n");
  EXPECT_FALSE(fs::exists(path("runs.jsonl")));  // not before the commit
  out.commit();
  EXPECT_EQ(read_back(path("runs.jsonl")), "{\"run\": 0}\n{\"run\": 1}\n{\"run\": 2}\n");
  EXPECT_THROW(out.append("late"), std::logic_error);
}

}  // namespace
}  // namespace fabplan::io
