// WorldModel: what a scene declares and no tick changes (MuJoCo's mjModel): the
// robot, its skin, what the robot gets wrong about its body, and the switches and
// rates of the tick. The World's entry points may change it between ticks (a part
// recalibrated, learning switched off); a tick only reads it.
//
// The parameters of each stage's worker are kept by that worker, which validates
// and applies them as a whole: the peripersonal space's (SkinPps::params(), the
// threshold included: it is passed to the controller every tick), the controllers'
// (AvoidReachController / GazeController::params()), the perception's and the body
// source's. No tick changes them either.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "robot/robot_model.h"
#include "sim/believed_body.h"
#include "sim/scene.h"
#include "skin/skin_model.h"

namespace periskin {

struct WorldModel {
  static constexpr double kTimeStep = 0.001;  // s, one tick
  // Period of the per-taxel activations (the iCub skin streams at 50 Hz).
  static constexpr double kTaxelPeriod = 0.02;  // s
  // Period of the gaze controller (the head and eyes, as the iCub's gaze controller).
  static constexpr double kGazePeriod = 0.01;  // s

  // Throws Error when a skin part is mounted on a link the robot lacks.
  WorldModel(RobotModel robot, SkinModel skin);

  RobotModel robot;
  SkinModel skin;  // set it with set_skin (the part links follow)
  std::vector<int> part_links;  // per skin part: the index of its link in robot.links()
  BodyErrors errors;            // the believed body's ([belief])
  bool learning = true;         // contacts teach the representation ([pps] learning)

  // Replaces the skin model and indexes its part links (throws Error as the constructor).
  void set_skin(SkinModel next);
  std::optional<std::size_t> part_index(SkinPartId id) const;
};

// The procedural skin with the scene's calibrated parts, its errors and switches.
WorldModel model_from_scene(const RobotModel& robot, const SceneDescription& scene);

}  // namespace periskin
