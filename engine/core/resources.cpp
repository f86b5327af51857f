#include "core/resources.h"

#include <unistd.h>

#include <cstdlib>
#include <vector>

#include "core/error.h"

#ifndef PERISKIN_SOURCE_DIR
#error "PERISKIN_SOURCE_DIR must be defined by the build"
#endif

namespace periskin {
namespace fs = std::filesystem;

namespace {
fs::path executable_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}
}  // namespace

fs::path source_dir() { return fs::path(PERISKIN_SOURCE_DIR); }

fs::path resource_dir(const std::string& sub) {
  std::vector<fs::path> candidates;
  if (const char* env = std::getenv("PERISKIN_DATA_DIR"); env && *env) candidates.emplace_back(env);
  if (const fs::path exe = executable_dir(); !exe.empty())
    candidates.push_back(exe.parent_path() / "share" / "periskin");
  candidates.push_back(source_dir());
  std::string searched;
  for (const auto& c : candidates) {
    std::error_code ec;
    if (fs::is_directory(c / sub, ec)) return c / sub;
    searched += "\n  " + (c / sub).string();
  }
  throw Error("cannot find the '" + sub + "' directory; searched:" + searched);
}

fs::path resource_file(const std::string& sub, const std::string& name) {
  const fs::path p = resource_dir(sub) / name;
  std::error_code ec;
  if (!fs::exists(p, ec)) throw Error("missing resource file", {p.string()});
  return p;
}

fs::path shared_dir() {
  if (const char* env = std::getenv("PERISKIN_SHARED_DIR"); env && *env) {
    std::error_code ec;
    return fs::is_directory(env, ec) ? fs::path(env) : fs::path();
  }
  const fs::path p = source_dir().parent_path() / "shared";
  std::error_code ec;
  return fs::is_directory(p / "data", ec) ? p : fs::path();
}

}  // namespace periskin
