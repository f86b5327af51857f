#include "sim/scene.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "core/file_io.h"
#include "core/limits.h"
#include "core/validation.h"
#include "sim/scene_check.h"
#include "sim/toml_reader.h"

namespace periskin {

std::string to_string(const TaxelRef& t) {
  return std::string(skin_part_name(t.part)) + ":" + std::to_string(t.slot);
}

std::optional<TaxelRef> parse_taxel_ref(const std::string& s) {
  const auto colon = s.find(':');
  if (colon == std::string::npos) return std::nullopt;
  const auto part = skin_part_from_name(s.substr(0, colon));
  if (!part) return std::nullopt;
  int slot = -1;
  const char* b = s.data() + colon + 1;
  const char* e = s.data() + s.size();
  auto [p, ec] = std::from_chars(b, e, slot);
  if (ec != std::errc() || p != e || slot < 0 || slot >= skin_part_slots(*part))
    return std::nullopt;
  return TaxelRef{*part, slot};
}

std::filesystem::path SceneDescription::resolve(const std::filesystem::path& p) const {
  if (p.is_absolute() || file.empty()) return p;
  return file.parent_path() / p;
}

SourceLocation SceneDescription::location_of(const std::string& field) const {
  const auto it = locations.find(field);
  if (it != locations.end()) return it->second;
  return {file.string(), 0, 0, field};
}

namespace {

std::string part_list() {
  std::string s;
  for (SkinPartId id : kAllSkinParts)
    s += (s.empty() ? "" : ", ") + std::string(skin_part_name(id));
  return s;
}

void read_scene_info(TomlTable& root, SceneDescription& d) {
  auto t = root.get_table("scene");
  if (!t) return;
  if (auto v = t->get_string("name")) d.name = *v;
  if (auto v = t->get_string("description")) d.description = *v;
  if (auto v = t->get_int("seed", 0, (1LL << 62))) d.seed = static_cast<std::uint64_t>(*v);
  t->finish();
}

void read_robot(TomlTable& root, const RobotModel& robot, SceneDescription& d) {
  auto t = root.get_table("robot");
  if (!t) return;
  if (auto v = t->get_string("posture")) {
    if (!robot.postures().count(*v)) {
      std::string names;
      for (const auto& [n, q] : robot.postures()) names += (names.empty() ? "" : ", ") + n;
      throw t->error("posture", "unknown posture '" + *v + "' (known: " + names + ")");
    }
    d.robot.posture = *v;
  }
  if (auto j = t->get_table("joints")) {
    for (const auto& name : j->keys()) {
      const auto idx = robot.joint_index(name);
      if (!idx) throw j->error(name, "unknown joint '" + name + "'");
      const JointInfo& info = robot.joints()[static_cast<std::size_t>(*idx)];
      const double deg = *j->get_number(name, rad2deg(info.min) - 1e-9, rad2deg(info.max) + 1e-9);
      d.robot.joints[*idx] = deg2rad(deg);
    }
    j->finish();
  }
  t->finish();
}

void read_skin(TomlTable& root, SceneDescription& d) {
  auto t = root.get_table("skin");
  if (!t) return;
  if (auto parts = t->get_strings("parts")) {
    d.skin.visible.clear();
    for (const auto& p : *parts) {
      const auto id = skin_part_from_name(p);
      if (!id)
        throw t->error("parts", "unknown skin part '" + p + "' (known: " + part_list() + ")");
      d.skin.visible.push_back(*id);
    }
  }
  if (auto v = t->get_bool("receptive_fields")) d.skin.show_receptive_fields = *v;
  if (auto sel = t->get_strings("selected")) {
    if (sel->size() > static_cast<std::size_t>(limits::kMaxSelectedTaxels))
      throw t->error("selected", "more than " + std::to_string(limits::kMaxSelectedTaxels) +
                                     " selected taxels");
    for (const auto& s : *sel) {
      const auto ref = parse_taxel_ref(s);
      if (!ref)
        throw t->error("selected",
                       "'" + s + "' is not a taxel: write \"<part>:<slot>\", e.g. \"l_forearm:3\"");
      d.skin.selected.push_back(*ref);
    }
  }
  if (auto c = t->get_table("calibration")) {
    for (const auto& name : c->keys()) {
      const auto id = skin_part_from_name(name);
      if (!id)
        throw c->error(name, "unknown skin part '" + name + "' (known: " + part_list() + ")");
      d.skin.calibration[*id] = *c->get_string(name);
    }
    c->finish();
  }
  t->finish();
}

void read_camera(TomlTable& root, SceneDescription& d) {
  auto t = root.get_table("camera");
  if (!t) return;
  if (auto v = t->get_string("preset")) {
    d.camera.preset = *v;
    d.camera.preset_location = t->location("preset");
  }
  if (auto v = t->get_number("azimuth", -360, 360)) d.camera.azimuth = deg2rad(*v);
  if (auto v = t->get_number("elevation", -89, 89)) d.camera.elevation = deg2rad(*v);
  if (auto v = t->get_number("distance", 0.05, 20)) d.camera.distance = *v;
  if (auto v = t->get_number("fov", 5, 150)) d.camera.fovy = deg2rad(*v);
  if (auto v = t->get_vec3("target")) d.camera.target = *v;
  t->finish();
}

void read_view(TomlTable& root, SceneDescription& d) {
  auto t = root.get_table("view");
  if (!t) return;
  if (auto v = t->get_bool("floor")) d.view.floor = *v;
  if (auto v = t->get_bool("ui")) d.view.ui = *v;
  if (auto v = t->get_numbers("size", limits::kMinImageSide, limits::kMaxImageSide)) {
    if (v->size() != 2) throw t->error("size", "expected [width, height]");
    if ((*v)[0] != std::floor((*v)[0]) || (*v)[1] != std::floor((*v)[1]))
      throw t->error("size", "expected whole numbers of pixels");
    d.view.width = static_cast<int>((*v)[0]);
    d.view.height = static_cast<int>((*v)[1]);
  }
  if (auto v = t->get_strings("panels")) d.view.panels = *v;
  if (auto v = t->get_strings("collapsed")) d.view.collapsed = *v;
  t->finish();
}

std::optional<SkinPartId> read_part(TomlTable& t, const std::string& key) {
  auto v = t.get_string(key);
  if (!v) return std::nullopt;
  const auto id = skin_part_from_name(*v);
  if (!id) throw t.error(key, "unknown skin part '" + *v + "' (known: " + part_list() + ")");
  return id;
}

std::optional<std::pair<double, double>> read_range(TomlTable& t, const std::string& key, double lo,
                                                    double hi) {
  auto v = t.get_numbers(key, lo, hi);
  if (!v) return std::nullopt;
  if (v->size() != 2 || (*v)[0] >= (*v)[1])
    throw t.error(key, "expected [min, max] with min < max");
  return std::make_pair((*v)[0], (*v)[1]);
}

Vec4f read_color(TomlTable& t, const std::string& key, const Vec4f& fallback) {
  auto v = t.get_numbers(key, 0, 1);
  if (!v) return fallback;
  if (v->size() != 3 && v->size() != 4)
    throw t.error(key, "expected [r, g, b] or [r, g, b, a] in 0..1");
  return Vec4f(static_cast<float>((*v)[0]), static_cast<float>((*v)[1]),
               static_cast<float>((*v)[2]), v->size() == 4 ? static_cast<float>((*v)[3]) : 1.0f);
}

// shape, size, mass, color of an object (in [[objects]] and [[showers]]).
void read_object_kind(TomlTable& t, ObjectShape& shape, double& size, double& mass, Vec4f& color) {
  if (auto v = t.get_string("shape")) {
    const auto s = object_shape_from_name(*v);
    if (!s) throw t.error("shape", "unknown shape '" + *v + "' (known: sphere, cube, toy)");
    shape = *s;
  }
  if (auto v = t.get_number("size", kMinObjectSize, kMaxObjectSize)) size = *v;
  if (auto v = t.get_number("mass", kMinObjectMass, kMaxObjectMass)) mass = *v;
  color = read_color(t, "color", color);
}

void read_pps(TomlTable& root, SceneDescription& d) {
  auto t = root.get_table("pps");
  if (!t) return;
  PpsParams p;
  if (auto v = t->get_string("modality")) {
    const auto m = modality_from_string(*v);
    if (!m) throw t->error("modality", "expected \"1D\" or \"2D\"");
    if (*m == Modality::D2) p = PpsParams::two_dimensional();
  }
  if (auto v = t->get_number("threshold", 0, 1)) p.threshold = *v;
  if (auto v = t->get_number("sigma", 0.05, 20)) p.sigma_bins = *v;
  if (auto v = t->get_string("normalisation")) {
    const auto n = normalisation_from_string(*v);
    if (!n) throw t->error("normalisation", "expected \"probability\" or \"peak_one\"");
    p.normalisation = *n;
  }
  if (auto v = t->get_string("fields")) {
    const auto f = taxel_fields_from_string(*v);
    if (!f) throw t->error("fields", "expected \"virtual\" or \"every_taxel\"");
    p.fields = *f;
  }
  std::optional<RfPreset> preset;
  if (auto v = t->get_string("rf")) {
    preset = rf_preset_from_string(*v);
    if (!preset) throw t->error("rf", "expected \"original\", \"later\" or \"custom\"");
  }
  // The parametric keys describe the custom field: they imply rf = "custom" and
  // contradict a preset.
  bool custom_key = false;
  const auto custom_only = [&](const char* key) {
    custom_key = true;
    if (preset && *preset != RfPreset::Custom)
      throw t->error(key, std::string("applies to rf = \"custom\" only (rf = \"") +
                              std::string(to_string(*preset)) + "\")");
  };
  if (auto v = t->get_string("rf_shape")) {
    custom_only("rf_shape");
    const auto r = rf_shape_from_string(*v);
    if (!r) throw t->error("rf_shape", "expected \"cone\" or \"spherical_sector\"");
    p.rf.shape = *r;
  }
  if (auto v = t->get_number("rf_angle", 1, 89)) {
    custom_only("rf_angle");
    p.rf.half_angle = deg2rad(*v);
  }
  if (auto v = t->get_number("rf_extent", 0.01, 1.0)) {
    custom_only("rf_extent");
    p.rf.extent = *v;
  }
  if (auto v = t->get_number("rf_apex_offset", 0, 0.2)) {
    custom_only("rf_apex_offset");
    p.rf.apex_offset = *v;
  }
  if (preset)
    p.rf.preset = *preset;
  else if (custom_key)
    p.rf.preset = RfPreset::Custom;
  if (auto v = read_range(*t, "d_range", -1, 2)) std::tie(p.d_min, p.d_max) = *v;
  if (auto v = t->get_int("d_bins", 1, limits::kMaxDBins1D)) p.d_bins = static_cast<int>(*v);
  if (auto v = read_range(*t, "ttc_range", 0, 60)) std::tie(p.ttc_min, p.ttc_max) = *v;
  if (auto v = t->get_int("ttc_bins", 1, limits::kMaxBinsPerAxis2D))
    p.ttc_bins = static_cast<int>(*v);
  if (auto v = t->get_number("buffer_length", 0.1, 60)) p.buffer_length = *v;
  if (auto v = t->get_number("sample_step", 0.001, 1)) p.sample_step = *v;
  if (auto v = t->get_bool("use_object_radius")) p.use_object_radius = *v;
  if (auto v = t->get_string("load")) d.pps_file = *v;
  if (auto parts = t->get_strings("parts")) {
    if (parts->empty()) throw t->error("parts", "name at least one skin part (or leave the key out)");
    for (const auto& name : *parts) {
      const auto id = skin_part_from_name(name);
      if (!id)
        throw t->error("parts", "unknown skin part '" + name + "' (known: " + part_list() + ")");
      d.pps_parts.push_back(*id);
    }
  }
  if (auto v = t->get_bool("learning")) d.learning = *v;
  if (auto v = t->get_string("contacts")) {
    const auto r = contact_rule_from_string(*v);
    if (!r) throw t->error("contacts", "expected \"represented\" or \"part\"");
    d.pps_contacts = *r;
  }
  try {
    p.validate();
  } catch (const Error& e) {
    // The scene's key for the parameter (the first of them the file gives): the bins of
    // a range are too narrow because of d_bins or of d_range.
    static const std::pair<const char*, std::vector<const char*>> keys[] = {
        {"pps.d_bins", {"d_bins", "d_range"}},
        {"pps.ttc_bins", {"ttc_bins", "ttc_range"}},
        {"pps.d_min", {"d_range"}},
        {"pps.d_max", {"d_range"}},
        {"pps.ttc_min", {"ttc_range"}},
        {"pps.ttc_max", {"ttc_range"}},
        {"pps.sigma_bins", {"sigma"}},
        {"pps.buffer_length", {"buffer_length"}},
        {"pps.sample_step", {"sample_step", "buffer_length"}},
        {"pps.threshold", {"threshold"}},
        {"pps.rf.half_angle", {"rf_angle"}},
        {"pps.rf.extent", {"rf_extent"}},
        {"pps.rf.apex_offset", {"rf_apex_offset"}}};
    for (const auto& [field, candidates] : keys)
      if (e.where().field == field)
        for (const char* key : candidates)
          if (t->has(key)) throw t->error(key, e.message() + " (" + field + ")");
    throw t->error("", e.message() + " (" + e.where().field + ")");
  }
  d.pps = p;
  t->finish();
}

void read_perception(TomlTable& root, SceneDescription& d) {
  auto t = root.get_table("perception");
  if (!t) return;
  OracleParams& p = d.perception;
  if (auto v = t->get_string("mode")) {
    const auto mode = perception_mode_from(*v);
    if (!mode) throw t->error("mode", "expected \"oracle\" or \"stereo\", got \"" + *v + "\"");
    d.perception_mode = *mode;
  }
  // The eyes' cameras stream at most 120 Hz (StereoPerceptionParams).
  const double max_rate = d.perception_mode == PerceptionMode::Stereo ? 120 : 1000;
  if (auto v = t->get_number("rate", 1, max_rate)) p.rate = *v;
  if (auto v = t->get_number("position_noise", 0, 1)) p.position_noise = *v;
  if (auto v = t->get_number("velocity_noise", 0, 10)) p.velocity_noise = *v;
  if (auto v = t->get_vec3("offset")) {
    if (v->norm() > 1) throw t->error("offset", "must be at most 1 m long");
    p.offset = *v;
  }
  if (auto v = t->get_bool("radius_known")) p.radius_known = *v;
  if (auto v = t->get_bool("shape_known")) p.shape_known = *v;
  if (auto v = t->get_string("calibration")) d.camera_calibration = *v;
  t->finish();
}

void read_physics(TomlTable& root, SceneDescription& d) {
  auto t = root.get_table("physics");
  if (!t) return;
  PhysicsParams& p = d.physics;
  if (auto v = t->get_vec3("gravity")) {
    if (v->norm() > 100) throw t->error("gravity", "must be at most 100 m/s^2");
    p.gravity = *v;
  }
  if (auto v = t->get_bool("floor")) p.floor = *v;
  if (auto v = t->get_int("max_objects", 1, limits::kMaxObjects))
    p.max_objects = static_cast<int>(*v);
  t->finish();
}

void read_belief(TomlTable& root, const RobotModel& robot, SceneDescription& d) {
  auto t = root.get_table("belief");
  if (!t) return;
  if (auto j = t->get_table("joints")) {
    for (const auto& name : j->keys()) {
      const auto idx = robot.joint_index(name);
      if (!idx) throw j->error(name, "unknown joint '" + name + "'");
      d.belief.joint_offsets[*idx] = deg2rad(*j->get_number(name, -45, 45));
    }
    j->finish();
  }
  if (auto parts = t->get_table("parts")) {
    for (const auto& name : parts->keys()) {
      const auto id = skin_part_from_name(name);
      if (!id)
        throw parts->error(name, "unknown skin part '" + name + "' (known: " + part_list() + ")");
      const Vec3 offset = *parts->get_vec3(name);
      if (offset.norm() > 0.5)
        throw parts->error(name, "an offset of more than 0.5 m is not a calibration error");
      d.belief.part_errors[*id] = Iso3(Eigen::Translation3d(offset));
    }
    parts->finish();
  }
  if (auto cameras = t->get_table("cameras")) {
    auto read_camera = [&](const std::string& eye, Iso3& error) {
      if (auto v = cameras->get_vec3(eye + "_rotation")) {
        if (v->norm() > 10)
          throw cameras->error(eye + "_rotation",
                               "a rotation of more than 10 degrees is not a calibration error");
        if (v->norm() > 0)
          error.linear() = Eigen::AngleAxisd(deg2rad(v->norm()), v->normalized()).matrix();
      }
      if (auto v = cameras->get_vec3(eye)) {
        if (v->norm() > 0.2)
          throw cameras->error(eye, "an offset of more than 0.2 m is not a calibration error");
        error.translation() = *v;
      }
    };
    read_camera("left", d.belief.left_camera_error);
    read_camera("right", d.belief.right_camera_error);
    cameras->finish();
  }
  t->finish();
}

void read_objects(TomlTable& root, SceneDescription& d) {
  for (TomlTable& t : root.get_tables("objects")) {
    if (static_cast<int>(d.objects.size()) >= d.physics.max_objects)
      throw t.error(
          "", "more objects than [physics] max_objects = " + std::to_string(d.physics.max_objects));
    ObjectSpec o;
    read_object_kind(t, o.shape, o.size, o.mass, o.color);
    if (auto v = t.get_vec3("position")) {
      if (v->norm() > d.physics.world_radius)
        throw t.error("position", "is " + format_number(v->norm()) +
                                      " m from the robot, beyond the world's " +
                                      format_number(d.physics.world_radius) + " m");
      o.pose = Iso3(Eigen::Translation3d(*v));
    }
    if (auto v = t.get_vec3("velocity")) {
      if (v->norm() > kMaxObjectSpeed)
        throw t.error("velocity", "faster than the simulation allows");
      o.linear_velocity = *v;
    }
    if (auto v = t.get_bool("gravity")) o.gravity = *v;
    t.finish();
    d.objects.push_back(o);
  }
}

void read_showers(TomlTable& root, SceneDescription& d) {
  for (TomlTable& t : root.get_tables("showers")) {
    if (d.showers.size() >= static_cast<std::size_t>(limits::kMaxShowers))
      throw t.error("", "more than " + std::to_string(limits::kMaxShowers) + " showers");
    ShowerSpec s;
    ApproachRequest& a = s.request.approach;
    const auto part = read_part(t, "part");
    if (!part) throw t.error("", "a shower needs part = \"<skin part>\"");
    a.part = *part;
    if (auto v = t.get_int("slot", 0, skin_part_slots(a.part) - 1)) a.slot = static_cast<int>(*v);
    if (auto v = t.get_numbers("slots", 0, skin_part_slots(a.part) - 1)) {
      for (double x : *v) {
        if (x != std::floor(x)) throw t.error("slots", "slot numbers are whole numbers");
        a.slots.push_back(static_cast<int>(x));
      }
      if (a.slots.empty()) throw t.error("slots", "give at least one slot, or leave slots out");
    }
    if (auto v = t.get_int("count", 1, limits::kMaxShowerCount))
      s.request.count = static_cast<int>(*v);
    if (auto v = t.get_number("start", 0, 1e6)) s.start = *v;
    if (auto v = read_range(t, "speed", 0.001, 2)) std::tie(a.speed_min, a.speed_max) = *v;
    if (auto v = t.get_number("spread", 0, 0.5)) a.landing_sigma = *v;
    if (auto v = t.get_number("start_spread", 0, 1.0)) a.start_spread = *v;
    if (auto v = read_range(t, "start_distance", 0.05, 2))
      std::tie(a.start_distance_min, a.start_distance_max) = *v;
    if (auto v = t.get_number("gap", 0, 60)) s.request.gap = *v;
    if (auto v = t.get_number("hold", 0, 10)) a.hold = *v;
    read_object_kind(t, a.object.shape, a.object.size, a.object.mass, a.object.color);
    t.finish();
    d.showers.push_back(s);
  }
}

void read_control(TomlTable& root, SceneDescription& d) {
  if (auto t = root.get_table("control")) {
    if (auto v = t->get_string("mode")) {
      const auto m = control_mode_from(*v);
      if (!m) throw t->error("mode", "expected \"off\", \"avoid\" or \"reach\"");
      d.control_mode = *m;
    }
    AvoidReachParams& c = d.control;
    if (auto v = t->get_number("speed", 0.001, 1.0)) c.speed = *v;
    if (auto v = t->get_string("weighting")) {
      const auto w = vote_weighting_from(*v);
      if (!w) throw t->error("weighting", "expected \"weighted_mean\" or \"paper\"");
      c.weighting = *w;
    }
    if (auto v = t->get_bool("torso")) c.use_torso = *v;
    if (auto v = t->get_string("orientation")) {
      const auto o = control_orientation_from(*v);
      if (!o) throw t->error("orientation", "expected \"hold\" or \"free\"");
      c.orientation = *o;
    }
    if (auto v = t->get_number("hold", 0, 10)) c.hold_time = *v;
    if (auto v = t->get_number("return_delay", 0, 30)) c.return_delay = *v;
    if (auto v = t->get_number("return_time", 0.05, 30)) c.return_time = *v;
    if (auto v = t->get_number("max_distance", 0.01, 1.0)) c.max_distance = *v;
    t->finish();
  }
  if (auto t = root.get_table("gaze")) {
    if (auto v = t->get_bool("enabled")) d.gaze.enabled = *v;
    if (auto v = t->get_number("reach", 0.1, 3.0)) d.gaze.reach_radius = *v;
    t->finish();
  }
}

// Screenshot times, ascending, one per 0.1 s (the resolution of their file names).
std::vector<double> distinct_shot_times(std::vector<double> times) {
  std::sort(times.begin(), times.end());
  std::vector<double> out;
  for (double t : times)
    if (out.empty() || std::llround(t * 10) != std::llround(out.back() * 10)) out.push_back(t);
  return out;
}

void read_run(TomlTable& root, SceneDescription& d) {
  auto t = root.get_table("run");
  if (!t) return;
  if (auto v = t->get_number("duration", 0, limits::kMaxRunDuration)) d.run.duration = *v;
  if (auto v = t->get_number("log_period", 0.001, 10)) d.run.log_period = *v;
  if (auto v = t->get_numbers("screenshots", 0, limits::kMaxRunDuration)) {
    d.run.screenshots = distinct_shot_times(*v);
    if (d.run.screenshots.size() > static_cast<std::size_t>(limits::kMaxScreenshots))
      throw t->error("screenshots", std::to_string(d.run.screenshots.size()) +
                                        " distinct times, more than " +
                                        std::to_string(limits::kMaxScreenshots));
  }
  if (auto v = t->get_bool("screenshot_ui")) d.run.screenshot_ui = *v;
  if (auto v = read_range(*t, "figure", 0, 1e6)) d.run.figure_window = *v;
  if (auto v = t->get_string("stop")) {
    if (*v != "duration" && *v != "showers")
      throw t->error("stop", "expected \"duration\" or \"showers\"");
    d.run.stop_after_showers = *v == "showers";
  }
  if (auto sel = t->get_strings("log")) {
    if (sel->size() > static_cast<std::size_t>(limits::kMaxLoggedTaxels))
      throw t->error("log",
                     "more than " + std::to_string(limits::kMaxLoggedTaxels) + " logged taxels");
    for (const auto& s : *sel) {
      const auto ref = parse_taxel_ref(s);
      if (!ref)
        throw t->error("log",
                       "'" + s + "' is not a taxel: write \"<part>:<slot>\", e.g. \"l_forearm:3\"");
      d.probes.push_back(*ref);
    }
  }
  t->finish();
}

}  // namespace

SceneDescription read_scene(TomlTable& root, const std::string& file_name,
                            const RobotModel& robot) {
  SceneDescription d;
  d.file = file_name;
  d.skin.visible.assign(std::begin(kAllSkinParts), std::end(kAllSkinParts));
  d.view.panels = {"robot", "skin", "view"};
  read_scene_info(root, d);
  read_robot(root, robot, d);
  read_skin(root, d);
  read_camera(root, d);
  read_view(root, d);
  read_pps(root, d);
  read_perception(root, d);
  read_physics(root, d);
  read_belief(root, robot, d);
  read_objects(root, d);
  read_showers(root, d);
  read_control(root, d);
  read_run(root, d);
  return d;
}

SceneDescription parse_scene(std::string_view text, const std::string& file_name,
                             const RobotModel& robot) {
  TomlDocument doc(text, file_name);
  TomlTable root = doc.root();
  SceneDescription d = read_scene(root, file_name, robot);
  root.finish();
  d.locations = doc.locations();
  return d;
}

SceneDescription load_scene(const std::filesystem::path& path, const RobotModel& robot) {
  SceneDescription d = parse_scene(read_text_file(path), path.string(), robot);
  check_scene(d, robot);
  return d;
}

std::optional<PerceptionMode> perception_mode_from(std::string_view name) {
  if (name == "oracle") return PerceptionMode::Oracle;
  if (name == "stereo") return PerceptionMode::Stereo;
  return std::nullopt;
}

const char* to_string(PerceptionMode mode) {
  return mode == PerceptionMode::Stereo ? "stereo" : "oracle";
}

}  // namespace periskin
