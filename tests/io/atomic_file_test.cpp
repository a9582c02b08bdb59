#include "erythro/io/atomic_file.hpp"

#include <algorithm>
#include <thread>

#include <fmt/format.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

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
    EXPECT_TRUE(contains(what, "is a directory")) << what;
  }
  // The temporary file was cleaned up; the directory is untouched.
  EXPECT_EQ(entries(dir), std::vector<std::string>{"target"});
  EXPECT_EQ(entries(dir / "target"), std::vector<std::string>{"inside"});
}

// A device node of the kernel's memory devices (1,3 = null, 1,7 = full) in the scratch directory
// when running as root (CI), so that a regression replaces a copy and not the machine's /dev/null;
// else the system's own node, which a non-root process cannot replace anyway.
fs::path device_node(const fs::path& dir, const char* name, unsigned minor) {
  if (::geteuid() != 0) return fs::path("/dev") / name;
  const fs::path node = dir / name;
  EXPECT_EQ(::mknod(node.c_str(), S_IFCHR | 0666, makedev(1, minor)), 0) << node;
  return node;
}

bool is_char_device(const fs::path& p) {
  struct stat st {};
  return ::lstat(p.c_str(), &st) == 0 && S_ISCHR(st.st_mode);
}

TEST(AtomicFile, FollowsASymbolicLinkAndKeepsIt) {
  const fs::path dir = test::scratch_dir();
  write_file_atomic(dir / "data.txt", "the user's file");
  fs::create_symlink("data.txt", dir / "link.txt");
  write_file_atomic(dir / "link.txt", "new content");
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir / "link.txt")));
  EXPECT_EQ(test::read_raw(dir / "data.txt"), "new content");
  EXPECT_EQ(entries(dir), (std::vector<std::string>{"data.txt", "link.txt"}));
}

TEST(AtomicFile, ADanglingLinkCreatesTheFileItNames) {
  const fs::path dir = test::scratch_dir();
  fs::create_symlink("made.txt", dir / "link.txt");
  write_file_atomic(dir / "link.txt", "content");
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir / "link.txt")));
  EXPECT_EQ(test::read_raw(dir / "made.txt"), "content");
}

TEST(AtomicFile, WritesAFifoInPlace) {
  const fs::path fifo = test::scratch_dir() / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // The read end first (non-blocking: no writer yet), so the write neither blocks nor hangs the
  // test when a regression renames a regular file over the FIFO.
  const int fd = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_GE(fd, 0);
  write_file_atomic(fifo, "through the pipe");
  char buf[64] = {};
  const ssize_t n = ::read(fd, buf, sizeof buf - 1);
  ::close(fd);
  EXPECT_EQ(std::string(buf, n > 0 ? static_cast<std::size_t>(n) : 0), "through the pipe");
  struct stat st {};
  ASSERT_EQ(::lstat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode)) << "the FIFO was replaced by a regular file";
}

TEST(AtomicFile, ADeviceStaysADevice) {
  const fs::path dir = test::scratch_dir();
  const fs::path null = device_node(dir, "null", 3);
  EXPECT_NO_THROW(write_file_atomic(null, "discarded"));
  EXPECT_TRUE(is_char_device(null)) << null << " was replaced by a regular file";
}

TEST(AtomicFile, AFullDeviceIsAnError) {
  const fs::path dir = test::scratch_dir();
  const fs::path full = device_node(dir, "full", 7);
  try {
    write_file_atomic(full, "no room");
    FAIL() << "expected erythro::Error: writing to a full device succeeded";
  } catch (const Error& e) {
    EXPECT_TRUE(contains(e.what(), "No space left on device")) << e.what();
  }
  EXPECT_TRUE(is_char_device(full)) << full << " was replaced by a regular file";
}

TEST(AtomicFile, WritesTheProcessesOpenFileBehindProcSelfFd) {
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  write_file_atomic(fs::path("/proc/self/fd") / std::to_string(fds[1]), "to the pipe");
  ::close(fds[1]);
  char buf[64] = {};
  const ssize_t n = ::read(fds[0], buf, sizeof buf - 1);
  ::close(fds[0]);
  EXPECT_EQ(std::string(buf, n > 0 ? static_cast<std::size_t>(n) : 0), "to the pipe");
}

TEST(AtomicFile, ThrowsOnEmptyPath) { EXPECT_THROW(write_file_atomic("", "x"), Error); }

TEST(AtomicFile, FlushesEachFileOnItsOwnOutsideADeferredFlush) {
  const fs::path dir = test::scratch_dir();
  const unsigned long long before = disk_flush_count();
  for (int i = 0; i < 3; ++i) write_file_atomic(dir / fmt::format("f{}.txt", i), "x");
  EXPECT_EQ(disk_flush_count() - before, 3u);
}

TEST(DeferredFlush, WholeFilesAtOnceWithOneFlush) {
  const fs::path dir = test::scratch_dir();
  const unsigned long long before = disk_flush_count();
  {
    DeferredFlush batch;
    for (int i = 0; i < 5; ++i) write_file_atomic(dir / "sub" / fmt::format("f{}.txt", i), fmt::format("content {}\n", i));
    EXPECT_EQ(disk_flush_count(), before);  // none of the five flushed on its own
    EXPECT_EQ(batch.pending(), 5u);
    // Each is already whole under its name: temporary file and rename as without the scope.
    for (int i = 0; i < 5; ++i) EXPECT_EQ(test::read_raw(dir / "sub" / fmt::format("f{}.txt", i)), fmt::format("content {}\n", i));
    EXPECT_EQ(entries(dir / "sub").size(), 5u);
    batch.flush();
    EXPECT_EQ(disk_flush_count() - before, 1u);  // one filesystem: one syncfs
    EXPECT_EQ(batch.pending(), 0u);
    batch.flush();  // nothing pending: nothing to do
    EXPECT_EQ(disk_flush_count() - before, 1u);
  }
  write_file_atomic(dir / "after.txt", "y");  // the scope has ended: flushed on its own
  EXPECT_EQ(disk_flush_count() - before, 2u);
}

TEST(DeferredFlush, AnInnerScopeEndingUnflushedPassesItsFilesOut) {
  const fs::path dir = test::scratch_dir();
  DeferredFlush outer;
  write_file_atomic(dir / "a.txt", "a");
  {
    DeferredFlush inner;
    write_file_atomic(dir / "b.txt", "b");
    write_file_atomic(dir / "c.txt", "c");
    EXPECT_EQ(inner.pending(), 2u);
    EXPECT_EQ(outer.pending(), 1u);
  }
  EXPECT_EQ(outer.pending(), 3u);
  {
    DeferredFlush flushed;
    write_file_atomic(dir / "d.txt", "d");
    flushed.flush();
  }
  EXPECT_EQ(outer.pending(), 3u);  // d.txt is on disk already
  const unsigned long long before = disk_flush_count();
  outer.flush();
  EXPECT_EQ(disk_flush_count() - before, 1u);
}

TEST(DeferredFlush, AFileWrittenOnAnotherThreadIsFlushedOnItsOwn) {
  const fs::path dir = test::scratch_dir();
  DeferredFlush batch;
  const unsigned long long before = disk_flush_count();
  std::thread([&] { write_file_atomic(dir / "other.txt", "z"); }).join();
  EXPECT_EQ(disk_flush_count() - before, 1u);
  EXPECT_EQ(batch.pending(), 0u);
}

TEST(DeferredFlush, ADirectoryRemovedSinceIsSkipped) {
  const fs::path dir = test::scratch_dir();
  DeferredFlush batch;
  write_file_atomic(dir / "gone" / "x.txt", "x");
  write_file_atomic(dir / "kept.txt", "k");
  fs::remove_all(dir / "gone");
  EXPECT_NO_THROW(batch.flush());
  EXPECT_EQ(batch.pending(), 0u);
}

}  // namespace
}  // namespace erythro
