// Helpers shared by the test suites.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <string>

#include "core/error.h"

namespace periskin::testing {

// A fresh directory under the build tree, removed when the object dies.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

// Runs a shell command; returns its exit code (-1 when it died from a signal) and its
// stdout and stderr together. For the tests of the periskin binary's command line.
struct CommandResult {
  int exit_code = -1;
  std::string output;
};
CommandResult run_command(const std::string& command);

// The field (SourceLocation::field) of the periskin::Error that `f` throws, or
// `none` when it throws nothing.
std::string error_field(const std::function<void()>& f, const std::string& none = "(no error)");

// The Error `f` throws; a test failure (and an empty Error) when it throws none.
Error error_of(const std::function<void()>& f);

// Path of a file under ../shared/data (e.g. "icub-skin-positions/torso.txt"),
// or empty when the shared data is absent.
std::filesystem::path shared_data(const std::string& relative);

}  // namespace periskin::testing

// Skips the current test with a clear message when a ../shared/data file is absent.
#define PERISKIN_REQUIRE_SHARED(var, relative)                                  \
  const std::filesystem::path var = ::periskin::testing::shared_data(relative); \
  if (var.empty())                                                              \
  GTEST_SKIP() << "../shared/data/" << (relative)                               \
               << " is absent (fresh clone without ../shared): skipped"
