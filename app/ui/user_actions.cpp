#include "app/ui/user_actions.h"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <sstream>

#include "app/ui/object_gestures.h"
#include "app/ui/session_record.h"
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

// ---- what a session records of each action (session_record.h) ------------------------------
// Each action that changes the World notes the request it makes before making it; the
// replay (replay_action, at the end) makes the same request from the note. Requests the
// World refuses are recorded too: a refusal is counted, so the replay must repeat it.
namespace {
using Fields = std::vector<std::pair<std::string, std::string>>;

void record(AppState& state, std::string verb, Fields fields = {}) {
  if (state.recorder) state.recorder->note(*state.world, std::move(verb), std::move(fields));
}

std::string num(double v) {
  return session_number(v);
}
std::string list(std::initializer_list<double> values) {
  std::string out;
  for (double v : values) out += (out.empty() ? "" : ",") + num(v);
  return out;
}

void put_object(Fields& f, const ObjectKind& k) {
  f.emplace_back("shape", std::string(object_shape_name(k.shape)));
  f.emplace_back("size", num(k.size));
  f.emplace_back("mass", num(k.mass));
  f.emplace_back("color", list({k.color[0], k.color[1], k.color[2], k.color[3]}));
}

Fields approach_fields(const ApproachRequest& r) {
  Fields f;
  f.emplace_back("part", std::string(skin_part_name(r.part)));
  f.emplace_back("slot", r.slot ? std::to_string(*r.slot) : "none");
  put_object(f, r.object);
  f.emplace_back("speed_min", num(r.speed_min));
  f.emplace_back("speed_max", num(r.speed_max));
  f.emplace_back("spread", num(r.landing_sigma));
  return f;
}

// The PPS parameters, every member (a key the session lacks keeps the World's value).
Fields pps_fields(const PpsParams& p) {
  return {{"modality", std::string(to_string(p.modality))},
          {"rf_preset", std::string(to_string(p.rf.preset))},
          {"fields", std::string(to_string(p.fields))},
          {"rf_shape", std::string(to_string(p.rf.shape))},
          {"rf_half_angle", num(p.rf.half_angle)},
          {"rf_apex_offset", num(p.rf.apex_offset)},
          {"rf_extent", num(p.rf.extent)},
          {"rf_depth", num(p.rf.depth)},
          {"rf_below_skin", std::string(to_string(p.rf.below_skin))},
          {"d_min", num(p.d_min)},
          {"d_max", num(p.d_max)},
          {"d_bins", std::to_string(p.d_bins)},
          {"ttc_min", num(p.ttc_min)},
          {"ttc_max", num(p.ttc_max)},
          {"ttc_bins", std::to_string(p.ttc_bins)},
          {"sigma_bins", num(p.sigma_bins)},
          {"normalisation", std::string(to_string(p.normalisation))},
          {"min_bin_samples", std::to_string(p.min_bin_samples)},
          {"buffer_length", num(p.buffer_length)},
          {"sample_step", num(p.sample_step)},
          {"idle_clear", num(p.idle_clear)},
          {"threshold", num(p.threshold)},
          {"use_object_radius", p.use_object_radius ? "1" : "0"}};
}

Fields belief_fields(const BodyErrors& b) {
  Fields f;
  std::string joints;
  for (int j = 0; j < b.joint_offsets.size(); ++j)
    joints += (j ? "," : "") + num(b.joint_offsets[j]);
  f.emplace_back("joints", joints);
  for (const auto& [part, e] : b.part_errors) {
    const Vec3 t = e.translation();
    const Mat3 r = e.rotation();
    f.emplace_back(std::string(skin_part_name(part)),
                   list({t.x(), t.y(), t.z(), r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2),
                         r(2, 0), r(2, 1), r(2, 2)}));
  }
  return f;
}

// Reads the fields of one recorded event; errors name the event's line and the key.
class FieldReader {
 public:
  FieldReader(const SessionEvent& e, SourceLocation where) : e_(e), where_(std::move(where)) {}
  const std::string* find(const std::string& key) const {
    for (const auto& [k, v] : e_.fields)
      if (k == key) return &v;
    return nullptr;
  }
  const std::string& text(const std::string& key) const {
    if (const std::string* v = find(key)) return *v;
    throw fail(key, "missing");
  }
  double number(const std::string& key) const { return parse(key, text(key)); }
  int integer(const std::string& key) const {
    const double v = number(key);
    if (v != std::floor(v) || std::abs(v) > 1e9) throw fail(key, "not a whole number");
    return static_cast<int>(v);
  }
  std::vector<double> numbers(const std::string& key, std::size_t n) const {
    std::vector<double> out;
    std::stringstream ss(text(key));
    std::string item;
    while (std::getline(ss, item, ',')) out.push_back(parse(key, item));
    if (out.size() != n) throw fail(key, "expected " + std::to_string(n) + " numbers");
    return out;
  }
  Error fail(const std::string& key, const std::string& what) const {
    SourceLocation w = where_;
    w.field = e_.verb + "." + key;
    return Error(what, w);
  }

 private:
  double parse(const std::string& key, const std::string& s) const {
    double v = 0;
    const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || p != s.data() + s.size() || !std::isfinite(v))
      throw fail(key, "'" + s + "' is not a number");
    return v;
  }
  const SessionEvent& e_;
  SourceLocation where_;
};

template <typename T>
T named(const FieldReader& r, const std::string& key, std::optional<T> (*from)(std::string_view)) {
  const auto v = from(r.text(key));
  if (!v) throw r.fail(key, "unknown value '" + r.text(key) + "'");
  return *v;
}

ObjectKind read_object(const FieldReader& r) {
  ObjectKind k;
  k.shape = named<ObjectShape>(r, "shape", object_shape_from_name);
  k.size = r.number("size");
  k.mass = r.number("mass");
  const auto c = r.numbers("color", 4);
  k.color = Vec4f(static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2]),
                  static_cast<float>(c[3]));
  return k;
}

ApproachRequest read_approach(const FieldReader& r) {
  ApproachRequest a;
  a.object = read_object(r);
  a.part = named<SkinPartId>(r, "part", skin_part_from_name);
  if (r.text("slot") != "none") a.slot = r.integer("slot");
  a.speed_min = r.number("speed_min");
  a.speed_max = r.number("speed_max");
  a.landing_sigma = r.number("spread");
  return a;
}

PpsParams read_pps(const FieldReader& r, PpsParams p) {
  auto opt = [&](const char* key, auto& member) {
    if (!r.find(key)) return;
    using T = std::remove_reference_t<decltype(member)>;
    if constexpr (std::is_same_v<T, int>)
      member = r.integer(key);
    else if constexpr (std::is_same_v<T, bool>)
      member = r.integer(key) != 0;
    else
      member = r.number(key);
  };
  if (r.find("modality")) p.modality = named<Modality>(r, "modality", modality_from_string);
  // rf_preset and fields are optional: sessions recorded before they were live lack them.
  if (r.find("rf_preset")) p.rf.preset = named<RfPreset>(r, "rf_preset", rf_preset_from_string);
  if (r.find("fields")) p.fields = named<TaxelFields>(r, "fields", taxel_fields_from_string);
  if (r.find("rf_shape")) p.rf.shape = named<RfShape>(r, "rf_shape", rf_shape_from_string);
  if (r.find("rf_below_skin"))
    p.rf.below_skin = named<BelowSkin>(r, "rf_below_skin", below_skin_from_string);
  if (r.find("normalisation"))
    p.normalisation = named<Normalisation>(r, "normalisation", normalisation_from_string);
  opt("rf_half_angle", p.rf.half_angle);
  opt("rf_apex_offset", p.rf.apex_offset);
  opt("rf_extent", p.rf.extent);
  opt("rf_depth", p.rf.depth);
  opt("d_min", p.d_min);
  opt("d_max", p.d_max);
  opt("d_bins", p.d_bins);
  opt("ttc_min", p.ttc_min);
  opt("ttc_max", p.ttc_max);
  opt("ttc_bins", p.ttc_bins);
  opt("sigma_bins", p.sigma_bins);
  opt("min_bin_samples", p.min_bin_samples);
  opt("buffer_length", p.buffer_length);
  opt("sample_step", p.sample_step);
  opt("idle_clear", p.idle_clear);
  opt("threshold", p.threshold);
  opt("use_object_radius", p.use_object_radius);
  return p;
}

BodyErrors read_belief(const FieldReader& r, const SessionEvent& e) {
  BodyErrors b;
  const auto j = r.numbers("joints", static_cast<std::size_t>(b.joint_offsets.size()));
  for (std::size_t i = 0; i < j.size(); ++i) b.joint_offsets[static_cast<int>(i)] = j[i];
  for (const auto& [key, value] : e.fields) {
    if (key == "joints") continue;
    const auto part = skin_part_from_name(key);
    if (!part) throw r.fail(key, "unknown skin part");
    const auto v = r.numbers(key, 12);
    Iso3 iso = Iso3::Identity();
    iso.translation() = Vec3(v[0], v[1], v[2]);
    Mat3 rot;
    rot << v[3], v[4], v[5], v[6], v[7], v[8], v[9], v[10], v[11];
    iso.linear() = rot;
    b.part_errors[*part] = iso;
  }
  return b;
}

// A request the UI makes inside try/catch (an Error is a message there): the replay
// catches it the same way, so that both go on alike.
template <typename F>
void as_the_ui_does(F&& call) {
  try {
    call();
  } catch (const Error&) {
  }
}
}  // namespace

void toggle_pause(AppState& state, double now) {
  state.stepper.toggle_pause();
  // The status bar shows "paused" already: the message says what to do next.
  char text[64];
  std::snprintf(text, sizeof text, "running at %.2gx", state.stepper.speed());
  state.message(state.stepper.paused() ? "Space runs, Right arrow steps 1 ms" : text, now);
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
  record(state, "learning", {{"on", state.world->learning() ? "0" : "1"}});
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
    record(state, "approach", approach_fields(r));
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
    record(state, "stop_shower");
    world.stop_shower();
    state.message("shower stopped", now);
    return;
  }
  try {
    ShowerRequest r;
    r.approach = approach_request(state);
    r.count = std::max(1, state.ui.objects.shower_count);
    r.gap = std::max(0.0f, state.ui.objects.shower_gap);
    Fields f = approach_fields(r.approach);
    f.emplace_back("count", std::to_string(r.count));
    f.emplace_back("gap", num(r.gap));
    record(state, "shower", std::move(f));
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
    Fields f;
    put_object(f, t.object);
    f.emplace_back("from", list({t.from.x(), t.from.y(), t.from.z()}));
    f.emplace_back("target", list({t.target.x(), t.target.y(), t.target.z()}));
    f.emplace_back("speed", num(t.speed));
    record(state, "throw", std::move(f));
    const AddObjectResult r = state.world->throw_object(t);
    state.message(r.added() ? "thrown (object " + std::to_string(r.id) + ")" : r.refusal, now,
                  r.added() ? 3.0 : 8.0);
  } catch (const Error& e) {
    state.message(e.what(), now, 8.0);
  }
}

void clear_objects(AppState& state, double now) {
  const std::size_t n = state.world->objects().size();
  record(state, "clear_objects");
  state.world->clear_objects();
  state.ui.drag.reset();
  state.message("removed " + std::to_string(n) + " object" + (n == 1 ? "" : "s"), now);
}

namespace {
void apply_params(AppState& state, const PpsParams& p, double now) {
  record(state, "pps", pps_fields(p));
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
    record(state, "perception", {{"mode", std::string(to_string(mode))}});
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
  record(state, "mode", {{"mode", std::string(to_string(mode))}});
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
  record(state, "pps", pps_fields(next));
  try {
    state.world->set_pps_params(next);
    state.ui.parameters.edited.threshold = state.world->pps().params().threshold;
  } catch (const Error& e) {
    state.message(e.what(), now, 8.0);
  }
}

void apply_control_params(AppState& state, const AvoidReachParams& params, double now) {
  if (state.recorder) state.recorder->note_unrecorded(*state.world, "controller parameters");
  try {
    state.world->set_control_params(params);
  } catch (const Error& e) {
    state.message(e.what(), now, 8.0);
  }
}

void apply_gaze_params(AppState& state, const GazeParams& params, double now) {
  if (state.recorder) state.recorder->note_unrecorded(*state.world, "gaze parameters");
  try {
    state.world->set_gaze_params(params);
  } catch (const Error& e) {
    state.message(e.what(), now, 8.0);
  }
}

void drag_object(AppState& state, int object, const Vec3& target) {
  record(
      state, "drag",
      {{"object", std::to_string(object)}, {"target", list({target.x(), target.y(), target.z()})}});
  state.world->drag_object(object, target);
}

void release_drag(AppState& state) {
  record(state, "release_drag");
  state.world->release_drag();
  state.ui.drag.reset();
}

void select_taxel(AppState& state, const TaxelRef& taxel, bool add, double now) {
  auto& sel = state.view.selected;
  if (!add) sel.clear();
  // The inspected taxel is the last one: a taxel clicked again becomes it.
  sel.erase(std::remove(sel.begin(), sel.end(), taxel), sel.end());
  sel.push_back(taxel);
  state.message("selected " + to_string(taxel), now);
}

void toggle_projector(AppState& state, double now) {
  state.ui.projector = !state.ui.projector;
  state.message(state.ui.projector ? "projector mode" : "projector mode off", now);
}

void set_posture(AppState& state, const std::string& name, double now) {
  record(state, "posture", {{"name", name}});
  state.world->set_posture(name);
  state.message("posture " + name, now);
}

void set_belief(AppState& state, const BodyErrors& belief, double now) {
  record(state, "belief", belief_fields(belief));
  try {
    state.world->set_belief(belief);
  } catch (const Error& e) {
    state.message(e.what(), now, 8.0);
  }
}

void set_contact_rule(AppState& state, ContactRule rule, double now) {
  record(state, "contacts", {{"rule", std::string(to_string(rule))}});
  state.world->set_contact_rule(rule);
  state.message(rule == ContactRule::Represented ? "contacts: the represented taxels teach"
                                                 : "contacts: any taxel of the part teaches",
                now);
}

void reset_counts(AppState& state, double now) {
  record(state, "reset_counts");
  state.world->reset_counts();
  state.message("the learned counts were reset", now);
}

bool set_skin_offset(AppState& state, double offset, double now) {
  const auto ref = state.inspected();
  const Taxel* t = ref ? state.world->find_taxel(*ref) : nullptr;
  if (!t) {
    state.message("select a taxel first: the skin moves along its normal", now);
    return false;
  }
  BodyErrors b = state.world->belief();
  if (offset == 0)
    b.part_errors.erase(ref->part);
  else
    b.part_errors[ref->part] = Iso3(Eigen::Translation3d(t->normal * offset));
  set_belief(state, b, now);
  char buf[96];
  std::snprintf(buf, sizeof buf, "the robot believes its %s skin %+.1f cm along the normal",
                std::string(skin_part_name(ref->part)).c_str(), offset * 100);
  state.message(buf, now);
  return true;
}

double skin_offset(const AppState& state) {
  const auto ref = state.inspected();
  const Taxel* t = ref ? state.world->find_taxel(*ref) : nullptr;
  if (!t) return 0;
  const auto& errors = state.world->belief().part_errors;
  const auto it = errors.find(ref->part);
  return it == errors.end() ? 0.0 : it->second.translation().dot(t->normal);
}

void set_joints(AppState& state, const JointVector& q) {
  std::string joints;
  for (int j = 0; j < q.size(); ++j) joints += (j ? "," : "") + num(q[j]);
  record(state, "joints", {{"q", joints}});
  state.world->set_joints(q);
}

void note_unrecorded(AppState& state, const std::string& what) {
  if (state.recorder) state.recorder->note_unrecorded(*state.world, what);
}

void replay_action(AppState& state, const SessionEvent& e, const SourceLocation& where) {
  World& world = *state.world;
  const FieldReader r(e, where);
  const std::string& v = e.verb;
  if (v == "approach") {
    const ApproachRequest a = read_approach(r);
    as_the_ui_does([&] { world.start_approach(a); });
  } else if (v == "shower") {
    ShowerRequest sr;
    sr.approach = read_approach(r);
    sr.count = r.integer("count");
    sr.gap = r.number("gap");
    as_the_ui_does([&] { world.start_shower(sr); });
  } else if (v == "stop_shower") {
    world.stop_shower();
  } else if (v == "throw") {
    ThrowRequest t;
    t.object = read_object(r);
    const auto from = r.numbers("from", 3), target = r.numbers("target", 3);
    t.from = Vec3(from[0], from[1], from[2]);
    t.target = Vec3(target[0], target[1], target[2]);
    t.speed = r.number("speed");
    as_the_ui_does([&] { world.throw_object(t); });
  } else if (v == "clear_objects") {
    world.clear_objects();
    state.ui.drag.reset();
  } else if (v == "drag") {
    const auto t = r.numbers("target", 3);
    world.drag_object(r.integer("object"), Vec3(t[0], t[1], t[2]));
  } else if (v == "release_drag") {
    world.release_drag();
  } else if (v == "learning") {
    world.set_learning(r.integer("on") != 0);
  } else if (v == "mode") {
    world.set_control_mode(named<ControlMode>(r, "mode", control_mode_from));
  } else if (v == "perception") {
    world.set_perception_mode(named<PerceptionMode>(r, "mode", perception_mode_from));
  } else if (v == "pps") {
    const PpsParams p = read_pps(r, world.pps().params());
    as_the_ui_does([&] { world.set_pps_params(p); });
  } else if (v == "posture") {
    const std::string& name = r.text("name");
    if (!world.robot().postures().count(name)) throw r.fail("name", "unknown posture");
    world.set_posture(name);
  } else if (v == "belief") {
    const BodyErrors b = read_belief(r, e);
    as_the_ui_does([&] { world.set_belief(b); });
  } else if (v == "joints") {
    const auto q = r.numbers("q", kNumJoints);
    JointVector j;
    for (int i = 0; i < kNumJoints; ++i) j[i] = q[static_cast<std::size_t>(i)];
    world.set_joints(j);
  } else if (v == "contacts") {
    world.set_contact_rule(named<ContactRule>(r, "rule", contact_rule_from_string));
  } else if (v == "reset_counts") {
    world.reset_counts();
  } else {
    SourceLocation w = where;
    w.field = v;
    throw Error("unknown action '" + v + "'", w);
  }
}

void reload_scene(AppState& state, const SceneDescription& scene, double now) {
  // A robot or log feeds the World it was plugged into: the new scene runs the simulation.
  const bool was_on_robot = state.robot != nullptr;
  state.robot.reset();
  AppState fresh = AppState::from_scene(scene);
  fresh.ui.renderer = state.ui.renderer;
  fresh.ui.headless = state.ui.headless;
  fresh.ui.fps = state.ui.fps;
  fresh.ui.projector = state.ui.projector;
  fresh.ui.lesson_panel = state.ui.lesson_panel;
  // The Connect panel's fields stay, and the panel too after a robot (to connect again).
  if (was_on_robot) fresh.ui.connect_panel = state.ui.connect_panel;
  fresh.ui.connect = state.ui.connect;
  fresh.lesson = state.lesson;
  fresh.lesson_progress = state.lesson_progress;
  fresh.stepper.set_speed(state.stepper.speed());
  // A recording follows the World it began with; a new World ends it.
  if (state.recorder) state.recorder->note_unrecorded(*state.world, "a new scene");
  fresh.recorder = state.recorder;
  fresh.recent = state.recent;
  fresh.recent_files = state.recent_files;
  state = std::move(fresh);
  state.message("scene " + scene.name + (was_on_robot ? " (the robot is disconnected)" : ""), now);
}

bool open_panel(UiState& ui, const std::string& name) {
  const auto open = panel_switch(name);
  if (!open) return false;
  ui.*open = true;
  if (name != "help") ui.panels_visible = true;
  return true;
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
      state.robot = RobotSession::connect(*state.world, std::move(o), c.session);
    }
    c.last_error.clear();
    // A robot's frames are not the simulation's: a session replay cannot repeat them.
    note_unrecorded(state, "a robot connection");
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
  note_unrecorded(state, "a robot log replay");
}

}  // namespace periskin::app
