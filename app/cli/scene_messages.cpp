#include "app/cli/scene_messages.h"

#include <cstdio>

namespace periskin::app {

void print_scene_messages(const std::string& command, const SceneDescription& scene) {
  for (const Warning& n : scene.notes)
    std::fprintf(stderr, "periskin %s: note: %s\n", command.c_str(), n.text().c_str());
  for (const Warning& w : scene.warnings)
    std::fprintf(stderr, "periskin %s: warning: %s\n", command.c_str(), w.text().c_str());
}

}  // namespace periskin::app
