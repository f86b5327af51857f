#include "app/ui/representation_files.h"

#include <cstdio>

#include "core/error.h"
#include "pps/ini_format.h"
#include "pps/pps_file.h"

namespace periskin::app {

namespace {
void require_name(const std::filesystem::path& path) {
  if (path.empty()) throw Error("no file name given", {"", 0, 0, "file"});
}

std::string samples_text(const BodyRepresentation& body) {
  return std::to_string(body.total_samples()) + " samples in " +
         std::to_string(body.parts().size()) + " parts";
}

// Replaces the World's representation; errors from the skin check name the file.
void install(World& world, const BodyRepresentation& body, const std::filesystem::path& path) {
  try {
    world.set_representation(body);  // its parameters come with it, the threshold included
  } catch (const Error& e) {
    throw e.with_file(path.string());
  }
}
}  // namespace

std::string save_representation_file(const World& world, const std::filesystem::path& path) {
  require_name(path);
  save_representation(path, world.pps().representation());
  return "saved " + samples_text(world.pps().representation()) + " to " + path.string();
}

std::string load_representation_file(World& world, const std::filesystem::path& path) {
  require_name(path);
  const BodyRepresentation body = load_representation(path);
  install(world, body, path);
  return "loaded " + samples_text(body) + " from " + path.string();
}

std::string import_ini_representation(World& world, const std::filesystem::path& path) {
  require_name(path);
  const BodyRepresentation body = import_ini_file(path, world.pps().params());
  install(world, body, path);
  return "imported " + samples_text(body) + " from " + path.string();
}

std::string export_ini_representation(const World& world, const std::filesystem::path& path) {
  require_name(path);
  export_ini_file(path, world.pps().representation());
  return "exported " + samples_text(world.pps().representation()) + " to " + path.string() +
         " (.ini)";
}

}  // namespace periskin::app
