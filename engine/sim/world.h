// World: the owner of one model (sim/world_model.h), one state (sim/world_state.h)
// and the sources (sim/body_source.h, perception/perception.h), and the entry points
// through which a user or a host acts on them. The tick itself is sim/tick.h:
//
//   1 movers (showers, drag, approaches)    4 contacts -> outcomes, learning
//   2 body: 1 ms (BodySource: Bullet)       5 peripersonal space (BELIEVED body)
//   3 perception (Perception: the oracle)   6 control and gaze -> joints
//                                           7 probes
//
// Every change a user makes (joints, objects, parameters, representations) goes
// through one of the calls below, between ticks.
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
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "core/image.h"
#include "core/math.h"
#include "core/rng.h"
#include "perception/oracle_perception.h"
#include "perception/perception.h"
#include "perception/stereo_perception.h"
#include "physics/physics_params.h"
#include "pps/params.h"
#include "robot/robot_model.h"
#include "sim/body_source.h"
#include "sim/scene.h"
#include "sim/eye_view.h"
#include "sim/world_model.h"
#include "sim/world_state.h"
#include "skin/skin_model.h"

namespace periskin {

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

  const WorldModel& model() const { return model_; }
  const WorldState& state() const { return state_; }
  const RobotModel& robot() const { return model_.robot; }
  const SkinModel& skin() const { return model_.skin; }
  const BodySource& body() const { return *body_; }
  // Plugs in another body (a robot, a replayed log): the simulated objects go with the old
  // one (the approaches and the shower end; the outcomes stay), and the new body is
  // commanded to the current joints.
  void set_body(std::unique_ptr<BodySource> body);

  // ---- [SECTION] Robot state -----------------------------------------------------------------
  const JointVector& joints() const { return state_.joints; }
  // Sets the joint angles (clamped into the limits) and updates the link poses.
  // Move: the body follows during the next tick and pushes what it meets (sliders,
  // controllers). Teleport: it jumps there at rest (posture presets).
  using Motion = BodyMotion;
  void set_joints(const JointVector& q, Motion motion = Motion::Move);
  void set_posture(const std::string& name);  // a teleport
  const std::vector<Iso3>& link_poses() const { return state_.link_poses; }
  const Iso3& link_pose(int link) const { return state_.link_poses[static_cast<std::size_t>(link)]; }
  const BodyErrors& belief() const { return model_.errors; }
  void set_belief(const BodyErrors& errors);  // throws Error when not finite
  const BelievedBody& believed() const { return state_.believed; }
  const std::vector<Iso3>& believed_link_poses() const { return state_.believed.link_poses(); }

  // ---- [SECTION] Skin ------------------------------------------------------------------------
  const Iso3& part_pose(const SkinPart& part) const;  // true link pose
  Iso3 believed_part_pose(const SkinPart& part) const;
  Vec3 taxel_position(const SkinPart& part, const Taxel& taxel) const;  // world frame, true
  Vec3 taxel_normal(const SkinPart& part, const Taxel& taxel) const;    // world frame, unit, true
  // nullptr when the part or slot does not exist.
  const Taxel* find_taxel(const TaxelRef& ref) const;
  std::optional<std::size_t> part_index(SkinPartId id) const { return model_.part_index(id); }
  // Swaps one part's calibration (e.g. a real robot's position file); its state
  // is reset and its representation rebuilt on the new geometry.
  void replace_skin_part(SkinPart part);

  // Indexed like skin().parts() (world_state.h).
  using SkinPartState = periskin::SkinPartState;
  const std::vector<SkinPartState>& skin_state() const { return state_.skin; }
  std::vector<SkinPartState>& skin_state() { return state_.skin; }

  // ---- [SECTION] Objects ---------------------------------------------------------------------
  // The simulated objects; with a body that has none (a real robot) these add nothing
  // and report no objects. Refusals (the object cap) come back in the result and the log.
  AddObjectResult add_object(const ObjectSpec& spec);
  AddObjectResult throw_object(const ThrowRequest& request);
  AddObjectResult start_approach(const ApproachRequest& request);
  void start_shower(const ShowerRequest& request);
  void stop_shower();  // the approach under way finishes; no new one starts
  const ShowerStatus& shower() const { return state_.movers.shower(); }
  // True while a shower runs or one the scene declared has yet to start.
  bool showers_pending() const { return state_.movers.showers_pending(); }
  // Drag: the object follows `target` (a spring on its velocity, gravity off)
  // until released, when it keeps its velocity (so it can be flung).
  bool drag_object(int id, const Vec3& target);
  void release_drag();
  std::optional<int> dragged_object() const { return state_.movers.dragged_object(); }
  bool remove_object(int id);
  void clear_objects();  // also ends approaches and the shower
  std::vector<ObjectState> objects() const;
  std::optional<ObjectState> object(int id) const;
  std::optional<ApproachPhase> approach_phase(int id) const {
    return state_.movers.approach_phase(id);
  }
  // Every approach that has ended, in order.
  const std::vector<ApproachOutcome>& approach_outcomes() const {
    return state_.movers.outcomes();
  }
  // The object whose bounding sphere the ray enters first.
  std::optional<int> pick_object(const Vec3& origin, const Vec3& direction) const;
  std::span<const SkinContact> contacts() const { return body_->contacts(); }  // of the last tick

  // ---- [SECTION] Perception and peripersonal space -----------------------------------------
  const Perception& perception() const { return *perception_; }
  // Plugs in another perception (the oracle with other parameters, the stereo
  // pipeline...); it starts with no objects.
  void set_perception(std::unique_ptr<Perception> perception);
  void set_perception_params(const OracleParams& p);  // a new oracle
  // The oracle or the eyes, switched live between ticks: a new perception of that mode
  // with the parameters the World keeps for it (the scene's; the oracle's last
  // set_perception_params) and the scene's seed, so the same switch at the same tick
  // gives the same run. It starts with no objects (the eyes with no track); the learned
  // counts stay, the trajectories buffered for the next contact are dropped (the old
  // perception saw them). The same mode again changes nothing. Throws Error when the
  // perception is neither (a robot's own visual events).
  void set_perception_mode(PerceptionMode mode);
  // Oracle or stereo; none for another perception (a robot's).
  std::optional<PerceptionMode> perception_mode() const;
  const std::vector<TrackedObject>& perceived_objects() const { return perception_->objects(); }
  // Eye images: when the perception needs the next pair (simulated time; none for the
  // oracle), and the pair rendered at `stamp` from the true eye poses (true_eye_poses),
  // handed on with the believed eye poses and the intrinsics (eye_images in tick.h).
  std::optional<double> eye_images_due() const { return perception_->images_due(); }
  void take_eye_images(double stamp, const Image& left, const Image& right);
  EyePoses true_eye_poses() const { return eye_poses(model_.robot, state_.link_poses); }
  // The host's renderer of the eye images (it must outlive the World or be unset with
  // nullptr): every tick at which the perception needs a pair, the tick renders it
  // through the source and hands it over (sim/eye_view.h). None by default.
  void set_eye_image_source(EyeImageSource* source) { eyes_ = source; }
  EyeImageSource* eye_image_source() const { return eyes_; }

  const SkinPps& pps() const { return state_.pps; }
  // Replaces the learned representation (SkinPps::set_representation; a file's
  // parameters come with it: the controller's threshold follows).
  void set_representation(const BodyRepresentation& body);
  void reset_counts() { state_.pps.reset_counts(); }
  bool learning() const { return model_.learning; }
  void set_learning(bool on) { model_.learning = on; }
  // Observations of the taxel's virtual taxel by every perceived object (believed body).
  using TaxelView = SkinPps::TaxelView;
  std::vector<TaxelView> observe_taxel(const TaxelRef& ref) const;
  TaxelProbes& probes() { return state_.probes; }
  const TaxelProbes& probes() const { return state_.probes; }

  // ---- [SECTION] Control ---------------------------------------------------------------------
  // The controller reads the believed body and the activations of every taxel; its
  // threshold is the peripersonal space's (PpsParams::threshold).
  const AvoidReachController& controller() const { return state_.controller; }
  void set_control_mode(ControlMode mode) { state_.controller.set_mode(mode); }
  void set_control_params(const AvoidReachParams& params);  // throws Error naming the field
  const GazeController& gaze() const { return state_.gaze; }
  void set_gaze_params(const GazeParams& params) { state_.gaze.set_params(params); }
  // Sets the PPS parameters (SkinPps::set_params) once the controller accepts the
  // threshold (validate_vote_threshold); on error nothing changes.
  void set_pps_params(const PpsParams& params);
  // Which contacts teach (EventLearner::learn_contact): the scene's [pps] contacts at first.
  void set_contact_rule(ContactRule rule) { state_.pps.set_contact_rule(rule); }
  // The control parts as the controller sees them: every taxel of each part with its
  // believed pose and activation (ControlTaxel::id = slot), refreshed every kTaxelPeriod.
  const std::vector<ControlPart>& control_parts() const { return state_.control_parts; }

  // ---- [SECTION] Time ------------------------------------------------------------------------
  static constexpr double kTimeStep = WorldModel::kTimeStep;        // s
  static constexpr double kTaxelPeriod = WorldModel::kTaxelPeriod;  // s
  static constexpr double kGazePeriod = WorldModel::kGazePeriod;    // s
  double time() const { return state_.time; }
  std::uint64_t ticks() const { return state_.ticks; }
  // One fixed tick (kTimeStep), sim/tick.h.
  void step();
  void step_for(double seconds);  // whole ticks
  Rng& rng() { return state_.rng; }

  // The most recent events (at most EventLog::kCapacity) and how many were ever logged.
  const std::deque<WorldEvent>& events() const { return state_.log.events(); }
  std::uint64_t events_logged() const { return state_.log.logged(); }
  using Counters = WorldCounters;
  const Counters& counters() const { return state_.counters; }

 private:
  World(WorldModel model, std::uint64_t seed, const PhysicsParams& physics,
        const OracleParams& perception, const PpsParams& pps);
  // What the movers act on; null when the body has no simulated objects.
  std::optional<MoverContext> movers();

  WorldModel model_;
  WorldState state_;
  std::unique_ptr<BodySource> body_;
  std::unique_ptr<Perception> perception_;
  // What set_perception_mode builds each mode from.
  OracleParams oracle_params_;
  StereoPerceptionParams stereo_params_;
  std::uint64_t seed_ = 1;
  EyeImageSource* eyes_ = nullptr;  // the host's
};

}  // namespace periskin
