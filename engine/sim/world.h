// World: one model and one state, and the fixed-step tick of ARCHITECTURE.md.
//
//   physics step (1 ms)   -> contacts -> tactile value per taxel (TRUE body)
//   perception (30 Hz)    -> perceived objects (believed)
//   pps (every tick)      -> activation of every virtual taxel (BELIEVED body)
//   learning              -> buffers sampled every 50 ms; a contact turns them into examples
//   control               -> avoid / reach the most activated part; gaze at the nearest object
//   robot                 -> joint velocities integrated within limits -> link poses
//
// [SECTION] Construction   from a scene file or from models
// [SECTION] Robot state    joint angles -> true and believed link poses
// [SECTION] Skin           taxels in the world frame, per-slot state
// [SECTION] Objects        add, throw, approach, shower, drag, clear
// [SECTION] Perception and peripersonal space
// [SECTION] Control        avoidance / reaching and gaze
// [SECTION] Time           fixed-step ticks, deterministic for a scene and seed
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <vector>

#include "control/avoid_reach_controller.h"
#include "control/gaze_controller.h"
#include "core/math.h"
#include "core/rng.h"
#include "perception/oracle_perception.h"
#include "physics/physics_world.h"
#include "pps/params.h"
#include "robot/robot_model.h"
#include "sim/object_movers.h"
#include "sim/probes.h"
#include "sim/scene.h"
#include "sim/skin_pps.h"
#include "skin/skin_model.h"

namespace periskin {

// One line of the world's event log (contacts, learning, refusals).
struct WorldEvent {
  double time = 0;
  std::string text;
};

class World {
 public:
  // ---- [SECTION] Construction ----------------------------------------------------------------
  // Everything the scene declares: procedural skin with the calibrated parts
  // replaced, posture, PPS/physics/perception parameters, a representation to
  // start from, the belief errors, objects and showers (at their start times).
  explicit World(const SceneDescription& scene);
  World(RobotModel robot, SkinModel skin, std::uint64_t seed = 1);
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;

  const RobotModel& robot() const { return robot_; }
  const SkinModel& skin() const { return skin_; }

  // ---- [SECTION] Robot state -----------------------------------------------------------------
  const JointVector& joints() const { return q_; }
  // Sets the joint angles (clamped into the limits) and updates the link poses.
  // Move: the physics bodies follow during the next tick and push what they meet
  // (sliders, controllers). Teleport: they jump there at rest (posture presets),
  // so a jump does not turn into a huge velocity that launches the objects.
  enum class Motion { Move, Teleport };
  void set_joints(const JointVector& q, Motion motion = Motion::Move);
  void set_posture(const std::string& name);  // a teleport
  const std::vector<Iso3>& link_poses() const { return link_poses_; }
  const Iso3& link_pose(int link) const { return link_poses_[static_cast<std::size_t>(link)]; }
  const BodyBelief& belief() const { return belief_; }
  void set_belief(const BodyBelief& b);
  const std::vector<Iso3>& believed_link_poses() const { return believed_link_poses_; }

  // ---- [SECTION] Skin ------------------------------------------------------------------------
  const Iso3& part_pose(const SkinPart& part) const;  // true link pose
  Iso3 believed_part_pose(const SkinPart& part) const;
  Vec3 taxel_position(const SkinPart& part, const Taxel& taxel) const;  // world frame, true
  Vec3 taxel_normal(const SkinPart& part, const Taxel& taxel) const;    // world frame, unit, true
  // nullptr when the part or slot does not exist.
  const Taxel* find_taxel(const TaxelRef& ref) const;
  std::optional<std::size_t> part_index(SkinPartId id) const;
  // Swaps one part's calibration (e.g. a real robot's position file); its state
  // is reset and its representation rebuilt on the new geometry.
  void replace_skin_part(SkinPart part);

  // Per-slot state of each skin part, indexed like skin().parts(): the tactile
  // value (0..255, 0 = no pressure, as on the iCub ports) and the
  // peripersonal-space activation (0..1) of the slot's virtual taxel.
  struct SkinPartState {
    std::vector<double> pressure;
    std::vector<double> activation;
  };
  const std::vector<SkinPartState>& skin_state() const { return skin_state_; }
  std::vector<SkinPartState>& skin_state() { return skin_state_; }

  // ---- [SECTION] Objects ---------------------------------------------------------------------
  // Refusals (the object cap) come back in the result and the event log.
  AddObjectResult add_object(const ObjectSpec& spec);
  AddObjectResult throw_object(const ThrowRequest& request);
  AddObjectResult start_approach(const ApproachRequest& request);
  void start_shower(const ShowerRequest& request);
  void stop_shower();  // the approach under way finishes; no new one starts
  const ShowerStatus& shower() const { return shower_status_; }
  // True while a shower runs or one the scene declared has yet to start.
  bool showers_pending() const { return shower_status_.active || !scheduled_showers_.empty(); }
  // Drag: the object follows `target` (a spring on its velocity, gravity off)
  // until released, when it keeps its velocity (so it can be flung).
  bool drag_object(int id, const Vec3& target);
  void release_drag();
  std::optional<int> dragged_object() const { return drag_id_; }
  bool remove_object(int id);
  void clear_objects();  // also ends approaches and the shower
  std::vector<ObjectState> objects() const;
  std::optional<ObjectState> object(int id) const;
  std::optional<ApproachPhase> approach_phase(int id) const;
  // Every approach that has ended, in order.
  const std::vector<ApproachOutcome>& approach_outcomes() const { return outcomes_; }
  // The object whose bounding sphere the ray enters first.
  std::optional<int> pick_object(const Vec3& origin, const Vec3& direction) const;
  const PhysicsWorld& physics() const { return *physics_; }
  const std::vector<SkinContact>& contacts() const;  // of the last tick

  // ---- [SECTION] Perception and peripersonal space -----------------------------------------
  const OracleParams& perception_params() const { return perception_->params(); }
  void set_perception_params(const OracleParams& p);
  const std::vector<TrackedObject>& perceived_objects() const { return perception_->objects(); }
  const SkinPps& pps() const { return *pps_; }
  SkinPps& pps() { return *pps_; }
  bool learning() const { return learning_; }
  void set_learning(bool on) { learning_ = on; }
  // Observations of the taxel's virtual taxel by every perceived object (believed body).
  struct TaxelView {
    int object = -1;
    TaxelObservation observation;
    double activation = 0;
  };
  std::vector<TaxelView> observe_taxel(const TaxelRef& ref) const;
  TaxelProbes& probes() { return probes_; }
  const TaxelProbes& probes() const { return probes_; }

  // ---- [SECTION] Control ---------------------------------------------------------------------
  // The controller reads the believed body and the activations of the virtual
  // taxels; its threshold is the peripersonal space's (PpsParams::threshold).
  const AvoidReachController& controller() const { return controller_; }
  void set_control_mode(ControlMode mode) { controller_.set_mode(mode); }
  // Throws Error naming the field; the threshold is taken from the PPS parameters.
  void set_control_params(const AvoidReachParams& params);
  const GazeController& gaze() const { return gaze_; }
  void set_gaze_params(const GazeParams& params) { gaze_.set_params(params); }
  // Sets the PPS parameters (SkinPps::set_params) and the controller's threshold with them.
  void set_pps_params(const PpsParams& params);
  // The control parts as the controller sees them: every taxel of each part with its
  // believed pose and activation (ControlTaxel::id = slot), refreshed every kTaxelPeriod.
  const std::vector<ControlPart>& control_parts() const { return control_parts_; }

  // ---- [SECTION] Time ------------------------------------------------------------------------
  static constexpr double kTimeStep = 0.001;  // s
  // Period of the per-taxel activations (the iCub skin streams at 50 Hz).
  static constexpr double kTaxelPeriod = 0.02;  // s
  // Period of the gaze controller (the head and eyes).
  static constexpr double kGazePeriod = 0.01;  // s
  double time() const { return time_; }
  std::uint64_t ticks() const { return ticks_; }
  // One fixed tick (kTimeStep): physics, perception, pps, learning, movers.
  void step();
  void step_for(double seconds);  // whole ticks
  Rng& rng() { return rng_; }

  // The most recent events (at most 200) and how many were ever logged, so that a
  // reader polling now and then can tell which ones are new.
  const std::deque<WorldEvent>& events() const { return events_; }
  std::uint64_t events_logged() const { return events_logged_; }
  struct Counters {
    std::uint64_t contacts = 0;                         // contact onsets (object x part)
    std::map<SkinPartId, std::uint64_t> part_contacts;  // contact onsets per part
    std::uint64_t learned_events = 0;                   // contacts that produced examples
    std::uint64_t approaches = 0, approach_touches = 0, approach_misses = 0;
    std::uint64_t throws = 0;
    std::uint64_t refusals = 0;
  };
  const Counters& counters() const { return counters_; }

 private:
  World(const RobotModel& robot, const SceneDescription& scene);
  // Builds the models (physics, perception, peripersonal space) once, with these parameters.
  World(RobotModel robot, SkinModel skin, std::uint64_t seed, const PhysicsParams& physics,
        const OracleParams& perception, const PpsParams& pps);
  struct Approach;
  void update_link_poses();
  void index_skin();  // part links and per-slot state, after the skin model changed
  void log(std::string text);
  void tick_movers();
  void update_min_distance(Approach& a, const ObjectState& o) const;
  void tick_shower();
  void handle_contacts();
  void update_pps();
  void record_probes();
  void update_control();
  std::vector<PerceivedObject> perceived_for_pps() const;

  RobotModel robot_;
  SkinModel skin_;
  std::vector<int> part_links_;  // per skin part index: link index

  JointVector q_ = JointVector::Zero();
  bool teleport_pending_ = false;
  std::vector<Iso3> link_poses_, believed_link_poses_;
  BodyBelief belief_;
  std::vector<SkinPartState> skin_state_;

  std::unique_ptr<PhysicsWorld> physics_;
  std::unique_ptr<OraclePerception> perception_;
  std::unique_ptr<SkinPps> pps_;
  bool learning_ = true;
  TaxelProbes probes_;
  AvoidReachController controller_;
  GazeController gaze_;
  std::vector<ControlPart> control_parts_;

  std::vector<std::unique_ptr<Approach>> approaches_;
  std::vector<ApproachOutcome> outcomes_;
  std::optional<ShowerRequest> shower_;
  ShowerStatus shower_status_;
  double shower_next_start_ = 0;
  std::optional<int> drag_id_;
  Vec3 drag_target_ = Vec3::Zero();
  std::set<std::pair<int, std::size_t>> touching_;  // (object, part) in contact at the last tick
  std::vector<std::pair<double, ShowerRequest>> scheduled_showers_;

  double time_ = 0;
  double next_taxel_update_ = 0;
  double next_gaze_update_ = 0;
  JointVector gaze_qdot_ = JointVector::Zero();
  std::uint64_t ticks_ = 0;
  Rng rng_;
  std::deque<WorldEvent> events_;
  std::uint64_t events_logged_ = 0;
  Counters counters_;
};

}  // namespace periskin
