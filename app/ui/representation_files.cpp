#include "app/ui/representation_files.h"

#include <cstdio>

#include "core/error.h"
#include "pps/ini_format.h"
#include "pps/pps_file.h"
#include "sim/scene_check.h"

namespace periskin::app {

namespace {
void require_name(const std::filesystem::path& path) {
  if (path.empty()) throw Error("no file name given", {"", 0, 0, "file"});
}

std::string samples_text(const BodyRepresentation& body) {
  return std::to_string(body.total_samples()) + " samples in " +
         std::to_string(body.parts().size()) + " parts";
}

// Reads the file for the World's skin (errors name the file's line), then replaces the
// World's representation. Returns what the file brought and its quirks, for the status.
std::string install(World& world, const std::filesystem::path& path, RepresentationFormat format,
                    const char* verb) {
  const LoadedRepresentation loaded =
      read_representation_for(path, format, world.skin(), world.pps().params());
  try {
    world.set_representation(loaded.body);  // its parameters come with it, the threshold included
  } catch (const Error& e) {
    throw e.with_file(path.string());
  }
  std::string text = std::string(verb) + " " + std::to_string(loaded.body.total_samples()) +
                     " samples (" + loaded.summary + ") from " + path.string();
  for (const Warning& w : loaded.warnings) text += "; warning: " + w.text();
  return text;
}
}  // namespace

std::string save_representation_file(const World& world, const std::filesystem::path& path) {
  require_name(path);
  save_representation(path, world.pps().representation());
  return "saved " + samples_text(world.pps().representation()) + " to " + path.string();
}

std::string load_representation_file(World& world, const std::filesystem::path& path) {
  require_name(path);
  return install(world, path, RepresentationFormat::Pps, "loaded");
}

std::string import_ini_representation(World& world, const std::filesystem::path& path) {
  require_name(path);
  return install(world, path, RepresentationFormat::Ini, "imported");
}

std::string export_ini_representation(const World& world, const std::filesystem::path& path) {
  require_name(path);
  export_ini_file(path, world.pps().representation());
  return "exported " + samples_text(world.pps().representation()) + " to " + path.string() +
         " (.ini)";
}

}  // namespace periskin::app
