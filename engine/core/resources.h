// Where run-time data lives: shaders/, assets/, scenes/.
//
// Search order: $PERISKIN_DATA_DIR, <exe>/../share/periskin (installed),
// then the source tree the binary was built from (running from a build dir).
#pragma once

#include <filesystem>
#include <string>

namespace periskin {

// The directory that holds `sub` (e.g. "shaders"). Throws Error listing the
// places that were searched when none has it.
std::filesystem::path resource_dir(const std::string& sub);

// resource_dir(sub) / name, checked to exist.
std::filesystem::path resource_file(const std::string& sub, const std::string& name);

// The project source directory recorded at build time (for tests and tools).
std::filesystem::path source_dir();

// `../shared` relative to the source tree: real iCub data for tests. Empty
// path when absent (tests then skip with a message).
std::filesystem::path shared_dir();

}  // namespace periskin
