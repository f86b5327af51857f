#include "core/file_io.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include "core/error.h"
#include "support/test_support.h"

namespace periskin {
namespace fs = std::filesystem;

TEST(FileIo, AtomicWriteRoundTripAndCreatesParents) {
  testing::TempDir dir;
  const fs::path p = dir / "a/b/c.txt";
  write_file_atomic(p, "hello\nworld\n");
  EXPECT_EQ(read_text_file(p), "hello\nworld\n");
  write_file_atomic(p, "second");
  EXPECT_EQ(read_text_file(p), "second");
  // No temporary files are left behind.
  int n = 0;
  for (const auto& e : fs::directory_iterator(p.parent_path())) {
    (void)e;
    ++n;
  }
  EXPECT_EQ(n, 1);
}

TEST(FileIo, FailedWriteKeepsTheOldFile) {
  if (::geteuid() == 0) {
    // Root ignores directory permissions; use a path whose parent is a file instead.
    testing::TempDir dir;
    const fs::path blocker = dir / "blocker";
    write_file_atomic(blocker, "x");
    EXPECT_THROW(write_file_atomic(blocker / "child.txt", "y"), Error);
    EXPECT_EQ(read_text_file(blocker), "x");
    return;
  }
  testing::TempDir dir;
  const fs::path p = dir / "keep.txt";
  write_file_atomic(p, "precious");
  ::chmod(dir.path().c_str(), 0500);
  EXPECT_THROW(write_file_atomic(p, "overwrite"), Error);
  ::chmod(dir.path().c_str(), 0700);
  EXPECT_EQ(read_text_file(p), "precious");
}

TEST(FileIo, MissingFileErrorNamesTheFile) {
  try {
    read_text_file("/nonexistent/periskin.txt");
    FAIL() << "no exception";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/periskin.txt"), std::string::npos);
  }
}

}  // namespace periskin
