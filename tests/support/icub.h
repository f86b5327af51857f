// The procedural iCub and its skin, built once per test program (header only: the
// suites that use it link the robot and skin layers).
#pragma once

#include "robot/robot_model.h"
#include "skin/procedural_skin.h"
#include "skin/skin_model.h"

namespace periskin::testing {

inline const RobotModel& icub() {
  static const RobotModel m = RobotModel::icub_v2();
  return m;
}

inline const SkinModel& icub_skin() {
  static const SkinModel s = make_procedural_skin(icub());
  return s;
}

}  // namespace periskin::testing
