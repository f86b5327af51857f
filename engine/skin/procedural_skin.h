// The procedural skin: taxels laid out in triangular modules on the body
// surface of RobotModel, with the iCub slot indexing of each part.
#pragma once

#include "robot/robot_model.h"
#include "skin/skin_model.h"

namespace periskin {

// All seven parts (both hands with fingertips, forearms, upper arms, torso).
SkinModel make_procedural_skin(const RobotModel& robot);
// One part.
SkinPart make_procedural_part(const RobotModel& robot, SkinPartId id);

}  // namespace periskin
