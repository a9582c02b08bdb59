#include "erythro/io/atomic_file.hpp"

#include <algorithm>

#include <gtest/gtest.h>

#include "erythro/core/error.hpp"
#include "io_test_util.hpp"

namespace erythro {
namespace {

namespace fs = std::filesystem;
using test::contains;

std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(AtomicFile, WritesExactContent) {
  const fs::path file = test::scratch_dir() / "out.txt";
  const std::string content("line 1\nline 2\0binary\n", 21);
  write_file_atomic(file, content);
  EXPECT_EQ(test::read_raw(file), content);
}

TEST(AtomicFile, ReplacesExistingContentAndLeavesNoTempFile) {
  const fs::path dir = test::scratch_dir();
  const fs::path file = dir / "table.csv";
  write_file_atomic(file, "a much longer first version of the file\n");
  write_file_atomic(file, "v2\n");
  EXPECT_EQ(test::read_raw(file), "v2\n");  // replaced, not overwritten in place
  EXPECT_EQ(entries(dir), std::vector<std::string>{"table.csv"});
}

TEST(AtomicFile, WritesEmptyContent) {
  const fs::path file = test::scratch_dir() / "empty.txt";
  write_file_atomic(file, "");
  EXPECT_TRUE(fs::exists(file));
  EXPECT_EQ(fs::file_size(file), 0u);
}

TEST(AtomicFile, CreatesParentDirectories) {
  const fs::path dir = test::scratch_dir();
  const fs::path file = dir / "a" / "b" / "c.txt";
  write_file_atomic(file, "deep");
  EXPECT_EQ(test::read_raw(file), "deep");
  EXPECT_EQ(entries(dir / "a" / "b"), std::vector<std::string>{"c.txt"});
}

TEST(AtomicFile, ThrowsWhenParentCannotBeCreated) {
  // A regular file where a directory is needed: fails even when the tests run as root.
  const fs::path dir = test::scratch_dir();
  test::write_raw(dir / "plain_file", "x");
  const fs::path file = dir / "plain_file" / "sub" / "out.txt";
  try {
    write_file_atomic(file, "content");
    FAIL() << "expected erythro::Error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_TRUE(contains(what, file.string())) << what;
    EXPECT_TRUE(contains(what, "Not a directory")) << what;
  }
  EXPECT_EQ(entries(dir), std::vector<std::string>{"plain_file"});
}

TEST(AtomicFile, ThrowsWhenTargetIsADirectoryAndRemovesTempFile) {
  const fs::path dir = test::scratch_dir();
  fs::create_directories(dir / "target" / "inside");
  try {
    write_file_atomic(dir / "target", "content");
    FAIL() << "expected erythro::Error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_TRUE(contains(what, (dir / "target").string())) << what;
    EXPECT_TRUE(contains(what, "renaming")) << what;
  }
  // The temporary file was cleaned up; the directory is untouched.
  EXPECT_EQ(entries(dir), std::vector<std::string>{"target"});
  EXPECT_EQ(entries(dir / "target"), std::vector<std::string>{"inside"});
}

TEST(AtomicFile, ThrowsOnEmptyPath) { EXPECT_THROW(write_file_atomic("", "x"), Error); }

}  // namespace
}  // namespace erythro
