#include "app/ui/open_file.h"

#include <algorithm>
#include <fstream>

#include "app/ui/app_state.h"
#include "app/ui/lesson_runner.h"
#include "app/ui/representation_files.h"
#include "app/ui/user_actions.h"
#include "core/error.h"
#include "core/file_io.h"

namespace periskin::app {

std::filesystem::path RecentFiles::default_file(const char* xdg_config_home, const char* home) {
  std::filesystem::path dir;
  if (xdg_config_home && *xdg_config_home && std::filesystem::path(xdg_config_home).is_absolute())
    dir = std::filesystem::path(xdg_config_home) / "periskin";
  else if (home && *home && std::filesystem::path(home).is_absolute())
    dir = std::filesystem::path(home) / ".config" / "periskin";
  return dir.empty() ? dir : dir / "recent-files.txt";
}

void RecentFiles::load() {
  files_.clear();
  std::ifstream in(file_);
  std::string line;
  std::error_code ec;
  while (files_.size() < kMax && std::getline(in, line))
    if (!line.empty() && std::filesystem::is_regular_file(line, ec)) files_.push_back(line);
}

std::string RecentFiles::add(const std::filesystem::path& path) {
  std::error_code ec;
  const std::string p = std::filesystem::absolute(path, ec).lexically_normal().string();
  files_.erase(std::remove(files_.begin(), files_.end(), p), files_.end());
  files_.insert(files_.begin(), p);
  if (files_.size() > kMax) files_.resize(kMax);
  if (file_.empty()) return {};
  try {
    std::filesystem::create_directories(file_.parent_path());
    std::string text;
    for (const auto& f : files_) text += f + "\n";
    write_file_atomic(file_, text);
  } catch (const std::exception& e) {
    return e.what();
  }
  return {};
}

bool is_lesson_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    const auto b = line.find_first_not_of(" \t");
    if (b != std::string::npos && line.compare(b, 8, "[lesson]") == 0) return true;
  }
  return false;
}

bool open_file(AppState& state, const std::filesystem::path& path, double now) {
  const std::string ext = path.extension().string();
  try {
    if (ext == ".toml") {
      check_readable_file(path);
      if (is_lesson_file(path)) {
        open_lesson(state, path, now);
      } else {
        const RobotModel robot = RobotModel::icub_v2();
        reload_scene(state, load_scene(path, robot), now);
      }
    } else if (ext == ".pps" || ext == ".ini") {
      note_unrecorded(state, "a representation file");
      const std::string what = ext == ".pps" ? load_representation_file(*state.world, path)
                                             : import_ini_representation(*state.world, path);
      state.ui.parameters.edited = state.world->pps().params();
      state.message(what, now, 6.0);
    } else {
      state.message("cannot open " + path.filename().string() +
                        ": drop a scene or lesson (.toml), a representation (.pps) or an .ini",
                    now, 8.0);
      return false;
    }
  } catch (const Error& e) {
    state.message(e.what(), now, 10.0);
    return false;
  }
  if (state.recent) {
    if (const std::string e = state.recent->add(path); !e.empty()) state.message(e, now, 8.0);
    state.recent_files = state.recent->files();
  }
  return true;
}

}  // namespace periskin::app
