// World: one robot model, one skin model and the state a tick changes
// (MuJoCo's mjModel/mjData split, kept in one object that owns both).
//
// [SECTION] Construction   from a scene file or from models
// [SECTION] Robot state    joint angles -> link poses
// [SECTION] Skin queries   taxels in the world frame
// [SECTION] Time           fixed-step ticks
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/math.h"
#include "core/rng.h"
#include "robot/robot_model.h"
#include "sim/scene.h"
#include "skin/skin_model.h"

namespace periskin {

class World {
 public:
  // ---- [SECTION] Construction ----------------------------------------------------------------
  // Builds the procedural skin, replaces the parts the scene calibrates from
  // position files, and sets the scene's posture and joints.
  explicit World(const SceneDescription& scene);
  World(RobotModel robot, SkinModel skin, std::uint64_t seed = 1);

  const RobotModel& robot() const { return robot_; }
  const SkinModel& skin() const { return skin_; }

  // ---- [SECTION] Robot state -----------------------------------------------------------------
  const JointVector& joints() const { return q_; }
  // Sets the joint angles (clamped into the limits) and updates the link poses.
  void set_joints(const JointVector& q);
  void set_posture(const std::string& name);
  const std::vector<Iso3>& link_poses() const { return link_poses_; }
  const Iso3& link_pose(int link) const { return link_poses_[static_cast<std::size_t>(link)]; }

  // ---- [SECTION] Skin queries ----------------------------------------------------------------
  const Iso3& part_pose(const SkinPart& part) const;
  Vec3 taxel_position(const SkinPart& part, const Taxel& taxel) const;  // world frame
  Vec3 taxel_normal(const SkinPart& part, const Taxel& taxel) const;    // world frame, unit
  // nullptr when the part or slot does not exist.
  const Taxel* find_taxel(const TaxelRef& ref) const;
  // Swaps one part's calibration (e.g. a real robot's position file); its state is reset.
  void replace_skin_part(SkinPart part);

  // Per-slot state of each skin part, indexed like skin().parts(): the tactile
  // value (0..255, 0 = no pressure, as on the iCub ports) and the
  // peripersonal-space activation (0..1).
  struct SkinPartState {
    std::vector<double> pressure;
    std::vector<double> activation;
  };
  const std::vector<SkinPartState>& skin_state() const { return skin_state_; }
  std::vector<SkinPartState>& skin_state() { return skin_state_; }

  // ---- [SECTION] Time ------------------------------------------------------------------------
  static constexpr double kTimeStep = 0.001;  // s
  double time() const { return time_; }
  std::uint64_t ticks() const { return ticks_; }
  // One fixed tick (kTimeStep).
  void step();
  Rng& rng() { return rng_; }

 private:
  World(const RobotModel& robot, const SceneDescription& scene);
  void update_link_poses();
  void index_skin();  // part links and per-slot state, after the skin model changed
  std::vector<int> part_links_;  // per skin part index: link index

  RobotModel robot_;
  SkinModel skin_;
  JointVector q_ = JointVector::Zero();
  std::vector<Iso3> link_poses_;
  std::vector<SkinPartState> skin_state_;
  double time_ = 0;
  std::uint64_t ticks_ = 0;
  Rng rng_;
};

}  // namespace periskin
