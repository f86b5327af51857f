// What a scene's files brought and their quirks (SceneDescription::notes and
// warnings), printed on stderr by the commands that load a scene:
//   periskin run: note: scenes/a.toml:20:8: pps.load: read 2 parts: l_hand, l_forearm ...
//   periskin run: warning: taxels1D_empty.ini:1: l_hand.slots: has 191 of the 192 slots ...
#pragma once

#include <string>

#include "sim/scene.h"

namespace periskin::app {

void print_scene_messages(const std::string& command, const SceneDescription& scene);

}  // namespace periskin::app
