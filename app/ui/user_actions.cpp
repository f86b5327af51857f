#include "app/ui/user_actions.h"

#include <algorithm>
#include <cstdio>

#include "app/ui/object_gestures.h"
#include "core/error.h"
#include "net/name_client.h"

namespace periskin::app {

namespace {
std::string speed_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, s < 1 ? "%.1fx" : "%.0fx", s);
  return buf;
}
}  // namespace

void toggle_pause(AppState& state, double now) {
  state.stepper.toggle_pause();
  state.message(state.stepper.paused() ? "paused" : "running", now);
}

void step_ticks(AppState& state, int ticks) {
  state.stepper.request_step(ticks);
}

void speed_up(AppState& state, double now) {
  state.stepper.faster();
  state.message("speed " + speed_text(state.stepper.speed()), now);
}

void slow_down(AppState& state, double now) {
  state.stepper.slower();
  state.message("speed " + speed_text(state.stepper.speed()), now);
}

void toggle_learning(AppState& state, double now) {
  state.world->set_learning(!state.world->learning());
  state.message(state.world->learning() ? "learning on" : "learning off (activations only)", now);
}

SkinPartId target_part(const AppState& state) {
  const ObjectControls& c = state.ui.objects;
  if (c.at_selected_taxel) {
    if (const auto t = state.inspected()) return t->part;
  }
  const int i = std::clamp(c.part, 0, static_cast<int>(std::size(kAllSkinParts)) - 1);
  return kAllSkinParts[static_cast<std::size_t>(i)];
}

ApproachRequest approach_request(const AppState& state) {
  const ObjectControls& c = state.ui.objects;
  ApproachRequest r;
  r.object = c.kind;
  r.part = target_part(state);
  if (c.at_selected_taxel) {
    if (const auto t = state.inspected(); t && state.world->find_taxel(*t)) r.slot = t->slot;
  }
  r.speed_min = std::max(0.005, static_cast<double>(std::min(c.speed_min, c.speed_max)));
  r.speed_max = std::max(r.speed_min, static_cast<double>(std::max(c.speed_min, c.speed_max)));
  r.landing_sigma = std::max(0.0f, c.spread);
  return r;
}

void approach(AppState& state, double now) {
  try {
    const ApproachRequest r = approach_request(state);
    const AddObjectResult a = state.world->start_approach(r);
    if (a.added())
      state.message("approach to " + std::string(skin_part_name(r.part)) +
                        (r.slot ? ":" + std::to_string(*r.slot) : std::string()),
                    now);
    else
      state.message(a.refusal, now, 8.0);
  } catch (const Error& e) {
    state.message(e.what(), now, 8.0);
  }
}

void toggle_shower(AppState& state, double now) {
  World& world = *state.world;
  if (world.shower().active) {
    world.stop_shower();
    state.message("shower stopped", now);
    return;
  }
  try {
    ShowerRequest r;
    r.approach = approach_request(state);
    r.count = std::max(1, state.ui.objects.shower_count);
    r.gap = std::max(0.0f, state.ui.objects.shower_gap);
    world.start_shower(r);
    state.message("shower of " + std::to_string(r.count) + " approaches at " +
                      std::string(skin_part_name(r.approach.part)),
                  now);
  } catch (const Error& e) {
    state.message(e.what(), now, 8.0);
  }
}

void throw_along(AppState& state, const Ray& ray, double now) {
  try {
    const Vec3 target = throw_target(*state.world, state.view, ray);
    const ThrowRequest t = throw_from_camera(state.camera, state.ui.objects.kind,
                                             state.ui.objects.throw_speed, target);
    const AddObjectResult r = state.world->throw_object(t);
    state.message(r.added() ? "thrown (object " + std::to_string(r.id) + ")" : r.refusal, now,
                  r.added() ? 3.0 : 8.0);
  } catch (const Error& e) {
    state.message(e.what(), now, 8.0);
  }
}

void clear_objects(AppState& state, double now) {
  const std::size_t n = state.world->objects().size();
  state.world->clear_objects();
  state.ui.drag.reset();
  state.message("removed " + std::to_string(n) + " object" + (n == 1 ? "" : "s"), now);
}

namespace {
void apply_params(AppState& state, const PpsParams& p, double now) {
  try {
    state.world->set_pps_params(p);  // the threshold is the controller's too
  } catch (const Error& e) {
    state.message(e.what(), now, 8.0);
  }
  state.ui.parameters.edited = state.world->pps().params();
  state.ui.parameters.layout_pending = false;
}
}  // namespace

void apply_live_parameters(AppState& state, const PpsParams& edited, double now) {
  // Everything but the bins, which stay the World's until confirmed (propose_bins).
  apply_params(state, edited.with_layout_of(state.world->pps().params()), now);
}

BinChange propose_bins(AppState& state, double now) {
  ParameterControls& pc = state.ui.parameters;
  if (!SkinPps::changes_layout(state.world->pps().params(), pc.edited)) {
    pc.layout_pending = false;
    return BinChange::None;
  }
  if (state.world->pps().representation().total_samples() == 0) {
    apply_params(state, pc.edited, now);
    state.message("new bins", now);
    return BinChange::Applied;
  }
  pc.layout_pending = true;
  pc.ask_layout = true;
  return BinChange::NeedsConfirmation;
}

void confirm_bins(AppState& state, double now) {
  apply_params(state, state.ui.parameters.edited, now);
  state.message("new bins: the counts were reset", now);
}

void cancel_bins(AppState& state) {
  state.ui.parameters.edited = state.world->pps().params();
  state.ui.parameters.layout_pending = false;
  state.ui.parameters.ask_layout = false;
}

void set_perception_mode(AppState& state, PerceptionMode mode, double now) {
  World& world = *state.world;
  if (world.perception_mode() == mode) return;
  try {
    world.set_perception_mode(mode);
    state.message(mode == PerceptionMode::Stereo
                      ? "perception: stereo, the robot's own eyes (the learned counts stay)"
                      : "perception: the oracle (the learned counts stay)",
                  now);
  } catch (const Error& e) {
    state.message(e.what(), now, 8.0);
  }
}

void toggle_perception_mode(AppState& state, double now) {
  const auto mode = state.world->perception_mode();
  set_perception_mode(
      state, mode == PerceptionMode::Stereo ? PerceptionMode::Oracle : PerceptionMode::Stereo, now);
}

void set_control_mode(AppState& state, ControlMode mode, double now) {
  state.world->set_control_mode(mode);
  state.message("controller " + std::string(to_string(mode)), now);
}

void cycle_control_mode(AppState& state, double now) {
  switch (state.world->controller().mode()) {
    case ControlMode::Off:
      return set_control_mode(state, ControlMode::Avoid, now);
    case ControlMode::Avoid:
      return set_control_mode(state, ControlMode::Reach, now);
    case ControlMode::Reach:
      return set_control_mode(state, ControlMode::Off, now);
  }
}

void set_threshold(AppState& state, double threshold, double now) {
  PpsParams next = state.world->pps().params();
  next.threshold = threshold;
  try {
    state.world->set_pps_params(next);
    state.ui.parameters.edited.threshold = state.world->pps().params().threshold;
  } catch (const Error& e) {
    state.message(e.what(), now, 8.0);
  }
}

void apply_control_params(AppState& state, const AvoidReachParams& params, double now) {
  try {
    state.world->set_control_params(params);
  } catch (const Error& e) {
    state.message(e.what(), now, 8.0);
  }
}

void apply_gaze_params(AppState& state, const GazeParams& params, double now) {
  try {
    state.world->set_gaze_params(params);
  } catch (const Error& e) {
    state.message(e.what(), now, 8.0);
  }
}

bool is_pinned(const AppState& state, const TaxelRef& taxel) {
  const auto& t = state.world->probes().taxels();
  return std::find(t.begin(), t.end(), taxel) != t.end();
}

void toggle_pin(AppState& state, const TaxelRef& taxel, double now) {
  TaxelProbes& probes = state.world->probes();
  if (probes.remove(taxel)) {
    state.message("unpinned " + to_string(taxel), now);
    return;
  }
  if (!state.world->find_taxel(taxel)) {
    state.message("no taxel " + to_string(taxel) + " to pin", now);
    return;
  }
  probes.add(taxel);
  state.message("pinned " + to_string(taxel) + " to the live plots", now);
}

// ---- The robot -----------------------------------------------------------------------------
RobotLinkOptions robot_link_options(AppState& state) {
  ConnectControls& c = state.ui.connect;
  net::NameServerSearch search;
  if (c.name_server[0]) search.flag = net::parse_host_port(c.name_server, "--name-server");
  const net::NameServerAddress found = net::find_name_server(search);
  c.name_server_found_in = found.found_in;
  std::string robot = c.robot;
  while (!robot.empty() && robot.front() == '/') robot.erase(robot.begin());
  while (!robot.empty() && robot.back() == '/') robot.pop_back();
  if (robot.empty() || robot.find_first_of(" \t/") != std::string::npos)
    throw Error("a robot prefix is one word, e.g. icub or icubSim: '" + std::string(c.robot) + "'",
                SourceLocation("Connect panel", 0, 0, "robot prefix"));
  RobotLinkOptions o;
  o.name_server = found.endpoint;
  o.robot = robot;
  // What a previous link read besides the robot's own ports (--events / --point) stays.
  if (state.robot && state.robot->feed().link_options()) {
    o.events_port = state.robot->feed().link_options()->events_port;
    o.point_port = state.robot->feed().link_options()->point_port;
  }
  return o;
}

void connect_robot(AppState& state, double now) {
  ConnectControls& c = state.ui.connect;
  try {
    RobotLinkOptions o = robot_link_options(state);
    const std::string where = o.name_server.to_string();
    if (state.robot && state.robot->feed().is_live()) {
      state.robot->connect(std::move(o));
    } else {
      state.robot.reset();
      RobotSessionOptions options;
      state.robot = RobotSession::connect(*state.world, std::move(o), options);
    }
    c.last_error.clear();
    state.message("connecting to /" + state.robot->feed().link_options()->robot + " at " + where,
                  now);
  } catch (const Error& e) {
    c.last_error = e.what();
    state.message(e.what(), now, 8.0);
  }
}

void disconnect_robot(AppState& state, double now) {
  if (!state.robot) return;
  state.robot->disconnect();
  state.message("disconnected from the robot (the World keeps its last state)", now);
}

void toggle_robot_recording(AppState& state, double now) {
  if (!state.robot || !state.robot->feed().connected()) return;
  ConnectControls& c = state.ui.connect;
  try {
    if (state.robot->recording()) {
      state.robot->stop_recording();
      state.message(std::string("recorded to ") + c.record_directory, now);
    } else {
      state.robot->start_recording(c.record_directory);
      state.message(std::string("recording every port to ") + c.record_directory, now);
    }
    c.last_error.clear();
  } catch (const Error& e) {
    c.last_error = e.what();
    state.message(e.what(), now, 8.0);
  }
}

void replay_log(AppState& state, const std::filesystem::path& log, double speed) {
  state.robot.reset();
  RobotSessionOptions options;
  state.robot = RobotSession::replay(*state.world, log, options);
  state.robot->feed().replay()->set_speed(speed);
}

}  // namespace periskin::app
