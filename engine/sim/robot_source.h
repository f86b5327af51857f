// The robot as the tick's sources: a live iCub over YARP (RobotLink) or a replayed dataDumper
// log (LogReplay) behind one RobotFeed, which a RobotBody (joints, tactile values, contacts)
// and a RobotPerception (visual events, or a plain point) read once per tick. Nothing is
// simulated then: the body has no physics(), so there are no simulated objects or movers.
//
//   tick stage 2 (advance_body)  RobotBody::advance  -> RobotFeed::advance: the newest frames
//   tick stage 3 (perceive)      RobotPerception::update reads the objects of that advance
//   tick stage 4 (sense_touch)   RobotBody::contacts: a part with at least min_contact_taxels
//                                taxels over the contact threshold, touched by the perceived
//                                object nearest the contact (-1 when none is seen)
//
// [SECTION] Parameters   contact threshold, contact size, how long objects are held
// [SECTION] Feed         RobotFeed: what the two sources share (and the Connect panel reads)
// [SECTION] Body         RobotBody (BodySource)
// [SECTION] Perception   RobotPerception (Perception)
// [SECTION] Plugging in  attach_robot(World&, feed)
#pragma once

#include <cstdint>
#include <deque>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "perception/perception.h"
#include "sim/body_source.h"
#include "sim/log_replay.h"
#include "sim/robot_link.h"
#include "sim/world_model.h"

namespace periskin {

class World;

// ---- [SECTION] Parameters ------------------------------------------------------------------

struct RobotTouchParams {
  // A compensated skin value (0..255) above this is a touch; at or below it the taxel shows
  // nothing (the *_comp ports carry a few units of noise around 0).
  double contact_threshold = 5;
  // Taxels over the threshold for a part's touch to be a contact that teaches (the original's
  // visuoTactileRF asked for at least 3 active taxels).
  int min_contact_taxels = 3;
  // s of feed time: the objects of the last visual message are kept this long without a new one.
  double object_hold = 1.0;
};

// ---- [SECTION] Feed ------------------------------------------------------------------------

class RobotFeed {
 public:
  // A live robot: the readers start connecting on their own threads at once.
  static std::shared_ptr<RobotFeed> live(RobotLinkOptions options, const SkinModel& skin);
  // A dataDumper log (or a folder of them); throws Error (file:line:col) as LogReplay does.
  static std::shared_ptr<RobotFeed> replay(const std::filesystem::path& directory,
                                           const SkinModel& skin);
  ~RobotFeed();

  // Takes what arrived (live) or moves the log on by dt (replay), and updates the held state:
  // joints over `commanded` (the joints no port reports keep their commanded value), the
  // newest skin frame of each part, the objects. Never blocks.
  void advance(double dt, const JointVector& commanded);

  // ---- the held state
  double time() const { return time_; }  // s: the sum of the advances
  bool has_joints() const { return has_joints_; }
  const JointVector& joints() const { return joints_; }
  // Per skin part (SkinModel::parts() order), num_slots values 0..255 as last received.
  const std::vector<std::vector<double>>& slot_values() const { return slots_; }
  // The objects of the last visual message (ids: the event's place in the message, from 1),
  // empty once held longer than params().object_hold.
  const std::vector<TrackedObject>& objects() const { return objects_; }
  // Bumped whenever objects() changes.
  std::uint64_t object_updates() const { return object_updates_; }

  RobotTouchParams& params() { return params_; }
  const RobotTouchParams& params() const { return params_; }

  // ---- what came, for the Connect panel and the status bar
  std::uint64_t joint_frames() const { return joint_frames_; }
  std::uint64_t skin_frames() const { return skin_frames_; }
  std::uint64_t object_messages() const { return object_messages_; }
  std::uint64_t errors_seen() const { return errors_seen_; }
  const std::deque<std::string>& recent_errors() const { return errors_; }  // the last 20

  // ---- live only (null / no-ops on a replay)
  bool is_live() const { return live_options_.has_value(); }
  RobotLink* link() { return link_.get(); }
  const RobotLink* link() const { return link_.get(); }
  const RobotLinkOptions* link_options() const {
    return live_options_ ? &*live_options_ : nullptr;
  }
  // Closes every reader (the held state stays); connect() opens them again, with `options`
  // when given (another name server or robot prefix).
  void disconnect();
  void connect(std::optional<RobotLinkOptions> options = std::nullopt);
  bool connected() const { return link_ != nullptr; }
  // True while connected and every port is connected (a replay: always).
  bool all_connected() const;

  // ---- replay only (null on a live robot)
  LogReplay* replay() { return replay_.get(); }
  const LogReplay* replay() const { return replay_.get(); }

  // One line for the status bar: "robot /icub: 11/11 ports", "robot /icub: 0/11 ports, 11
  // lost or not found (retrying)", "replay skin-events-log  12.3 / 70.0 s".
  std::string summary() const;

 private:
  explicit RobotFeed(const SkinModel& skin);
  void take(const RobotSample& sample);
  void error(const std::string& text);

  std::vector<SkinPart> skin_;
  std::optional<RobotLinkOptions> live_options_;
  std::unique_ptr<RobotLink> link_;
  std::unique_ptr<LogReplay> replay_;
  std::filesystem::path replay_directory_;
  RobotTouchParams params_;
  double time_ = 0;
  bool has_joints_ = false;
  JointVector joints_ = JointVector::Zero();
  std::vector<std::vector<double>> slots_;
  std::vector<TrackedObject> objects_;
  double objects_time_ = 0;
  std::uint64_t object_updates_ = 0;
  std::uint64_t joint_frames_ = 0, skin_frames_ = 0, object_messages_ = 0, errors_seen_ = 0;
  std::deque<std::string> errors_;
};

// ---- [SECTION] Body ------------------------------------------------------------------------

class RobotBody final : public BodySource {
 public:
  // `model` gives the skin and the link of each part (for where a contact is).
  RobotBody(std::shared_ptr<RobotFeed> feed, const WorldModel& model);

  std::string name() const override;
  void command(const JointVector& q, std::span<const Iso3> link_poses, BodyMotion motion) override;
  void advance(double dt) override;
  // The encoders once a joint frame came; until then the body stays where it is commanded.
  std::optional<JointVector> measured_joints() const override;
  const std::vector<std::vector<double>>& tactile() const override { return tactile_; }
  std::span<const SkinContact> contacts() const override { return contacts_; }
  void set_skin(const SkinModel& skin) override;

 private:
  std::shared_ptr<RobotFeed> feed_;
  SkinModel skin_;
  std::vector<int> part_links_;
  JointVector commanded_ = JointVector::Zero();
  std::vector<Iso3> link_poses_;
  std::vector<std::vector<double>> tactile_;
  std::vector<SkinContact> contacts_;
  std::uint64_t ticks_ = 0;
};

// ---- [SECTION] Perception ------------------------------------------------------------------

class RobotPerception final : public Perception {
 public:
  explicit RobotPerception(std::shared_ptr<RobotFeed> feed);
  // Takes the feed's objects (stamped with the tick's time when they changed); ignores the
  // truth (there is none with a real body).
  void update(double time, std::span<const TrueObject> truth, Rng& rng) override;
  const std::vector<TrackedObject>& objects() const override { return objects_; }
  std::string name() const override;

 private:
  std::shared_ptr<RobotFeed> feed_;
  std::vector<TrackedObject> objects_;
  std::uint64_t seen_updates_ = 0;
};

// ---- [SECTION] Plugging in -----------------------------------------------------------------

// Puts the robot's body and perception into `world` (its simulated objects go) and switches
// the controller and the gaze off: Periskin does not move a real robot.
void attach_robot(World& world, std::shared_ptr<RobotFeed> feed);

}  // namespace periskin
