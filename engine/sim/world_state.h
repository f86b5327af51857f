// WorldState: what a tick changes (MuJoCo's mjData). The stages of the tick
// (sim/tick.h) read a WorldModel and read and write this; the World owns one of
// each, and the sources (sim/body_source.h, perception/perception.h).
//
// [SECTION] Time and the body    the true joints and poses, the believed body
// [SECTION] Skin                 tactile values and activations per slot, contacts
// [SECTION] Perception and PPS   the perceived objects, the learned representation
// [SECTION] Control              avoidance / reaching, gaze, their taxels
// [SECTION] Objects and records  movers, probes, the event log, the counters, the RNG
#pragma once

#include <cstdint>
#include <set>
#include <utility>
#include <vector>

#include "control/avoid_reach_controller.h"
#include "control/gaze_controller.h"
#include "core/math.h"
#include "core/rng.h"
#include "pps/params.h"
#include "pps/receptive_field.h"
#include "sim/believed_body.h"
#include "sim/object_movers.h"
#include "sim/probes.h"
#include "sim/skin_pps.h"
#include "sim/world_events.h"
#include "sim/world_model.h"

namespace periskin {

// Per-slot state of one skin part: the tactile value (0..255, 0 = no pressure, as on
// the iCub ports) and the peripersonal-space activation (0..1) of the slot's taxel.
struct SkinPartState {
  std::vector<double> pressure;
  std::vector<double> activation;
};

struct WorldState {
  // A state at time 0 for `model`: the robot at home, blank representations with
  // `pps` (throws Error naming the field for bad parameters).
  WorldState(const WorldModel& model, const PpsParams& pps, std::uint64_t seed);

  // ---- [SECTION] Time and the body -------------------------------------------------------------
  double time = 0;  // s
  std::uint64_t ticks = 0;
  JointVector joints = JointVector::Zero();  // the true joint angles (rad)
  // What the last tick's controllers commanded (rad/s; zero when nothing moved): with
  // the joints, the velocity of every link, true or believed.
  JointVector joint_velocities = JointVector::Zero();
  bool teleport_pending = false;  // the body jumps to `joints` at the next tick
  std::vector<Iso3> link_poses;   // true, indexed like RobotModel::links()
  BelievedBody believed;

  // ---- [SECTION] Skin --------------------------------------------------------------------------
  std::vector<SkinPartState> skin;                  // indexed like SkinModel::parts()
  std::set<std::pair<int, std::size_t>> touching;  // (object, part) in contact at the last tick

  // ---- [SECTION] Perception and PPS ------------------------------------------------------------
  std::vector<PerceivedObject> perceived;  // the perception's latest objects, as the PPS reads them
  SkinPps pps;
  double next_taxel_update = 0;  // s

  // ---- [SECTION] Control -----------------------------------------------------------------------
  AvoidReachController controller;
  GazeController gaze;
  // Per skin part: every taxel with its believed pose and activation (ControlTaxel::id =
  // slot), refreshed with the per-taxel activations.
  std::vector<ControlPart> control_parts;
  JointVector gaze_command = JointVector::Zero();  // held for a gaze period
  double next_gaze_update = 0;                     // s

  // ---- [SECTION] Objects and records -----------------------------------------------------------
  ObjectMovers movers;
  TaxelProbes probes;
  EventLog log;
  WorldCounters counters;
  Rng rng;

  // The per-part state (slots, control parts, believed part poses) for model.skin, after
  // it changed; the tactile values and activations start at 0.
  void index_skin(const WorldModel& model);
  void log_event(std::string text) { log.add(time, std::move(text)); }
};

}  // namespace periskin
