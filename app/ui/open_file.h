// Files a user opens by dropping them on the window or from File > Recent: a scene or
// a lesson (.toml), a learned representation (.pps) or the original code's (.ini). The
// recent files are kept per user in $XDG_CONFIG_HOME/periskin/recent-files.txt
// (default ~/.config/periskin/), newest first, at most RecentFiles::kMax.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace periskin::app {

struct AppState;

class RecentFiles {
 public:
  static constexpr std::size_t kMax = 10;
  // The list's file for XDG_CONFIG_HOME / HOME (empty when neither is an absolute path).
  static std::filesystem::path default_file(const char* xdg_config_home, const char* home);

  explicit RecentFiles(std::filesystem::path file = {}) : file_(std::move(file)) {}
  // Reads the list (a missing file is an empty list; lines that are no file are dropped).
  void load();
  // `path` first (absolute), once; the list is saved when it has a file. "" or the error.
  std::string add(const std::filesystem::path& path);
  const std::vector<std::string>& files() const { return files_; }

 private:
  std::filesystem::path file_;
  std::vector<std::string> files_;
};

// Whether a .toml file is a lesson (a scene file with a [lesson] table).
bool is_lesson_file(const std::filesystem::path& path);

// Opens `path` by its kind (above); reports in the status bar what it did or why not.
// A scene replaces the World (the UI's projector mode stays); a lesson opens in the
// Lesson panel. True when it opened; the file then joins state.recent (when set).
bool open_file(AppState& state, const std::filesystem::path& path, double now);

}  // namespace periskin::app
