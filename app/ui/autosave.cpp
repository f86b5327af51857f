#include "app/ui/autosave.h"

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

Autosave::Autosave(std::filesystem::path file, const World& world, double now, double period)
    : file_(std::move(file)), period_(period), last_attempt_(now) {
  saved_hash_ = std::hash<std::string>{}(format_representation(world.pps().representation()));
  std::error_code ec;
  keep_previous_ = std::filesystem::exists(file_, ec);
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
      std::error_code ec;
      auto previous = file_;
      previous.replace_extension(".previous.pps");
      std::filesystem::rename(file_, previous, ec);  // gone already: nothing to keep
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

}  // namespace periskin::app
