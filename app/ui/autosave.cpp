#include "app/ui/autosave.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <functional>

#include "app/ui/representation_files.h"
#include "core/error.h"
#include "core/file_io.h"
#include "pps/pps_file.h"

namespace periskin::app {

std::filesystem::path autosave_directory(const char* xdg_data_home, const char* home) {
  if (xdg_data_home && *xdg_data_home && std::filesystem::path(xdg_data_home).is_absolute())
    return std::filesystem::path(xdg_data_home) / "periskin";
  if (home && *home && std::filesystem::path(home).is_absolute())
    return std::filesystem::path(home) / ".local" / "share" / "periskin";
  return {};
}

std::filesystem::path autosave_file(const std::filesystem::path& directory,
                                    const SceneDescription& scene) {
  std::string stem = scene.file.empty() ? std::string() : scene.file.stem().string();
  if (stem.empty()) {
    for (char c : scene.name) {
      const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '-' || c == '_';
      stem += ok ? c : '_';
    }
  }
  if (stem.empty()) stem = "untitled";
  return directory / (stem + ".pps");
}

namespace {
namespace fs = std::filesystem;

// "2026-12-18_09-15-02": the local time of the file's last write, as it goes in a name.
std::string date_stamp(const fs::path& file) {
  std::error_code ec;
  const auto written = fs::last_write_time(file, ec);
  const std::time_t t =
      ec ? std::time(nullptr)
         : std::chrono::system_clock::to_time_t(std::chrono::file_clock::to_sys(written));
  std::tm tm{};
  localtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d_%H-%M-%S", &tm);
  return buf;
}

constexpr std::size_t kStampLength = 19;  // "2026-12-18_09-15-02"

// The stamp of a history file of `stem` ("<stem>.<stamp>.pps", maybe "-2" after the
// stamp when two sessions ended in the same second), or empty when it is not one.
std::string history_stamp(const std::string& name, const std::string& stem) {
  const std::string head = stem + ".", tail = ".pps";
  if (name.size() < head.size() + kStampLength + tail.size() || name.rfind(head, 0) != 0 ||
      name.compare(name.size() - tail.size(), tail.size(), tail) != 0)
    return {};
  const std::string stamp = name.substr(head.size(), name.size() - head.size() - tail.size());
  for (std::size_t i = 0; i < kStampLength; ++i) {
    const char c = stamp[i];
    const bool sep = i == 4 || i == 7 || i == 13 || i == 16 ? c == '-' : i == 10 ? c == '_' : false;
    if (!sep && !(c >= '0' && c <= '9')) return {};
  }
  return stamp;
}
}  // namespace

Autosave::Autosave(std::filesystem::path file, const World& world, double now, double period)
    : file_(std::move(file)), period_(period), last_attempt_(now) {
  saved_hash_ = std::hash<std::string>{}(format_representation(world.pps().representation()));
  std::error_code ec;
  keep_previous_ = std::filesystem::exists(file_, ec);
  read_history();
}

void Autosave::read_history() {
  history_.clear();
  std::error_code ec;
  const fs::path dir = file_.has_parent_path() ? file_.parent_path() : fs::path(".");
  const std::string stem = file_.stem().string();
  std::vector<std::pair<std::string, fs::path>> found;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string stamp = history_stamp(entry.path().filename().string(), stem);
    if (!stamp.empty()) found.emplace_back(stamp, entry.path());
  }
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a > b; });
  for (const auto& [stamp, path] : found) {
    std::string date = stamp.substr(0, kStampLength);
    date[10] = ' ';
    date[13] = date[16] = ':';
    history_.push_back({path, date});
  }
}

void Autosave::rotate() {
  std::error_code ec;
  const std::string stem = file_.stem().string();
  const std::string stamp = date_stamp(file_);
  fs::path target = file_.parent_path() / (stem + "." + stamp + ".pps");
  for (int k = 2; fs::exists(target, ec); ++k)
    target = file_.parent_path() / (stem + "." + stamp + "-" + std::to_string(k) + ".pps");
  fs::rename(file_, target, ec);  // gone already: nothing to keep
  read_history();
  while (history_.size() > kAutosaveHistory) {
    fs::remove(history_.back().file, ec);
    history_.pop_back();
  }
}

bool Autosave::available() const {
  std::error_code ec;
  return std::filesystem::exists(file_, ec);
}

bool Autosave::save_if_changed(const World& world, double now) {
  last_attempt_ = now;
  const std::string text = format_representation(world.pps().representation());
  const std::size_t hash = std::hash<std::string>{}(text);
  if (hash == saved_hash_) return false;
  try {
    if (keep_previous_) {
      rotate();
      keep_previous_ = false;
    }
    write_file_atomic(file_, text);
  } catch (const Error& e) {
    last_error_ = e.what();
    return false;
  }
  last_error_.clear();
  saved_hash_ = hash;
  last_save_ = now;
  ++saves_;
  return true;
}

bool Autosave::tick(const World& world, double now) {
  if (now - last_attempt_ < period_) return false;
  return save_if_changed(world, now);
}

bool Autosave::flush(const World& world, double now) {
  return save_if_changed(world, now);
}

std::string Autosave::restore(World& world) {
  std::string text = load_representation_file(world, file_);
  // What was restored is what the file holds: nothing to save, nothing to set aside.
  saved_hash_ = std::hash<std::string>{}(format_representation(world.pps().representation()));
  keep_previous_ = false;
  return "restored the autosave: " + text;
}

std::string Autosave::restore(World& world, const AutosaveGeneration& generation) {
  std::string text = load_representation_file(world, generation.file);
  // Nothing new to save: the next change saves over the current autosave (an earlier
  // session's file there is set aside first, as always).
  saved_hash_ = std::hash<std::string>{}(format_representation(world.pps().representation()));
  return "restored the autosave of " + generation.date + ": " + text;
}

}  // namespace periskin::app
