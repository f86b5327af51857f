// Save, load, import and export of the learned representation from the GUI.
// Each returns the line the status bar shows, or throws Error naming the file
// (and line, column and field for malformed files). A failed load or import
// leaves the World's representation untouched: the file is parsed completely and
// checked against the skin before anything is replaced.
#pragma once

#include <filesystem>
#include <string>

#include "sim/world.h"

namespace periskin::app {

// Periskin's own format (pps/pps_file.h); the write is atomic.
std::string save_representation_file(const World& world, const std::filesystem::path& path);
std::string load_representation_file(World& world, const std::filesystem::path& path);
// The original code's .ini format (pps/ini_format.h): ranges and bins come from the
// file, the other parameters (RF, sigma, buffers, threshold) stay the World's.
std::string import_ini_representation(World& world, const std::filesystem::path& path);
std::string export_ini_representation(const World& world, const std::filesystem::path& path);

}  // namespace periskin::app
