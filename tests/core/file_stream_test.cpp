// Files written piece by piece appear only when complete (AtomicFileStream), and the
// checks every read makes: no directories, no files beyond the size cap.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.h"
#include "core/file_io.h"
#include "core/limits.h"
#include "support/test_support.h"

namespace periskin {
namespace {

namespace fs = std::filesystem;

int entries(const fs::path& dir) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    (void)e;
    ++n;
  }
  return n;
}

TEST(AtomicFileStream, TheFileAppearsOnlyOnCommit) {
  testing::TempDir dir;
  const fs::path p = dir / "log.csv";
  write_file_atomic(p, "old complete file\n");
  {
    AtomicFileStream f(p);
    f.stream() << "time,value\n0,1\n";
    EXPECT_EQ(read_text_file(p), "old complete file\n");  // not yet
    EXPECT_EQ(f.temporary().parent_path(), p.parent_path());
    f.commit();
  }
  EXPECT_EQ(read_text_file(p), "time,value\n0,1\n");
  EXPECT_EQ(entries(dir.path()), 1);  // no temporary file left
}

TEST(AtomicFileStream, AnAbandonedWriteLeavesTheOldFileAndNoLitter) {
  testing::TempDir dir;
  const fs::path p = dir / "log.csv";
  write_file_atomic(p, "old\n");
  {
    AtomicFileStream f(p);
    f.stream() << "half a log";
  }  // a failed run: never committed
  EXPECT_EQ(read_text_file(p), "old\n");
  EXPECT_EQ(entries(dir.path()), 1);
}

TEST(AtomicFileStream, TwoWritersOfOnePathNeverCollide) {
  testing::TempDir dir;
  const fs::path p = dir / "taxels.csv";
  AtomicFileStream a(p), b(p);
  EXPECT_NE(a.temporary(), b.temporary());
  a.stream() << "a\n";
  b.stream() << "b\n";
  a.commit();
  EXPECT_EQ(read_text_file(p), "a\n");
  b.commit();
  EXPECT_EQ(read_text_file(p), "b\n");  // the last complete one wins, whole
  EXPECT_EQ(entries(dir.path()), 1);
}

TEST(ReadTextFile, ADirectoryIsNotAFile) {
  testing::TempDir dir;
  try {
    read_text_file(dir.path());
    FAIL() << "a directory was read";
  } catch (const Error& e) {
    EXPECT_EQ(e.where().file, dir.path().string());
    EXPECT_NE(e.message().find("is a directory"), std::string::npos) << e.what();
  }
}

TEST(ReadTextFile, AFileBeyondTheCapIsRefusedBeforeItIsRead) {
  testing::TempDir dir;
  const fs::path big = dir / "big.pps";
  write_file_atomic(big, "");
  fs::resize_file(big, limits::kMaxFileBytes + 1);  // sparse: nothing is written
  try {
    read_text_file(big);
    FAIL() << "read";
  } catch (const Error& e) {
    EXPECT_NE(e.message().find("MiB"), std::string::npos) << e.what();
  }
  fs::resize_file(big, 10);
  EXPECT_EQ(read_text_file(big).size(), 10u);
}

}  // namespace
}  // namespace periskin
