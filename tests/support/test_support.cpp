#include "support/test_support.h"

#include <sys/wait.h>

#include <unistd.h>
#include <array>
#include <atomic>
#include <cstdio>

#include "core/error.h"
#include "core/resources.h"

namespace periskin::testing {
namespace fs = std::filesystem;

TempDir::TempDir() {
  static std::atomic<int> counter{0};
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "tmp";
  for (char& c : name)
    if (c == '/') c = '_';
  path_ = fs::current_path() / "tmp" /
          (name + "." + std::to_string(::getpid()) + "." + std::to_string(counter++));
  fs::remove_all(path_);
  fs::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

CommandResult run_command(const std::string& command) {
  CommandResult r;
  FILE* p = ::popen((command + " 2>&1").c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
  const int status = ::pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

fs::path shared_data(const std::string& relative) {
  const fs::path shared = periskin::shared_dir();
  if (shared.empty()) return {};
  const fs::path p = shared / "data" / relative;
  std::error_code ec;
  return fs::exists(p, ec) ? p : fs::path();
}

std::string error_field(const std::function<void()>& f, const std::string& none) {
  try {
    f();
  } catch (const Error& e) {
    return e.where().field;
  }
  return none;
}

Error error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "no Error was thrown";
  return Error("none");
}

}  // namespace periskin::testing
