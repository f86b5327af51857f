// Where run-time data is found: $PERISKIN_DATA_DIR first, then the installed share
// directory, then the source tree; errors list the places searched.
#include "core/resources.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include "core/error.h"
#include "core/file_io.h"
#include "support/test_support.h"

namespace periskin {
namespace {

namespace fs = std::filesystem;

// Sets an environment variable for the scope of one test.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    ::setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (old_)
      ::setenv(name_, old_->c_str(), 1);
    else
      ::unsetenv(name_);
  }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

TEST(Resources, TheSourceTreeHoldsTheShippedData) {
  EXPECT_TRUE(fs::is_directory(source_dir() / "engine"));
  EXPECT_EQ(resource_dir("scenes"), source_dir() / "scenes");
  const fs::path scene = resource_file("scenes", "default.toml");
  EXPECT_TRUE(fs::is_regular_file(scene));
}

TEST(Resources, TheDataDirectoryVariableComesFirst) {
  testing::TempDir dir;
  write_file_atomic(dir / "shaders" / "x.glsl", "// test\n");
  const ScopedEnv env("PERISKIN_DATA_DIR", dir.path().string());
  EXPECT_EQ(resource_dir("shaders"), dir / "shaders");
  EXPECT_EQ(resource_file("shaders", "x.glsl"), dir / "shaders" / "x.glsl");
  // What the variable's directory lacks is still found further down the list.
  EXPECT_EQ(resource_dir("scenes"), source_dir() / "scenes");
}

TEST(Resources, AMissingDirectoryListsThePlacesSearched) {
  try {
    resource_dir("no-such-resource-directory");
    FAIL() << "found";
  } catch (const Error& e) {
    EXPECT_NE(e.message().find("searched"), std::string::npos) << e.what();
    EXPECT_NE(e.message().find((source_dir() / "no-such-resource-directory").string()),
              std::string::npos)
        << e.what();
  }
}

TEST(Resources, AMissingFileIsNamed) {
  try {
    resource_file("scenes", "no-such-scene.toml");
    FAIL() << "found";
  } catch (const Error& e) {
    EXPECT_NE(e.where().file.find("no-such-scene.toml"), std::string::npos) << e.what();
  }
}

TEST(Resources, TheSharedDataDirectoryFollowsItsVariable) {
  testing::TempDir dir;
  {
    const ScopedEnv env("PERISKIN_SHARED_DIR", dir.path().string());
    EXPECT_EQ(shared_dir(), dir.path());
  }
  {
    const ScopedEnv env("PERISKIN_SHARED_DIR", (dir / "absent").string());
    EXPECT_TRUE(shared_dir().empty());  // tests that need it then skip
  }
}

}  // namespace
}  // namespace periskin
