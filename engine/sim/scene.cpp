#include "sim/scene.h"

#include <algorithm>
#include <charconv>

#include "core/file_io.h"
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
  if (ec != std::errc() || p != e || slot < 0 || slot >= skin_part_slots(*part)) return std::nullopt;
  return TaxelRef{*part, slot};
}

std::filesystem::path SceneDescription::resolve(const std::filesystem::path& p) const {
  if (p.is_absolute() || file.empty()) return p;
  return file.parent_path() / p;
}

namespace {

std::string part_list() {
  std::string s;
  for (SkinPartId id : kAllSkinParts) s += (s.empty() ? "" : ", ") + std::string(skin_part_name(id));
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
      if (!id) throw t->error("parts", "unknown skin part '" + p + "' (known: " + part_list() + ")");
      d.skin.visible.push_back(*id);
    }
  }
  if (auto v = t->get_bool("receptive_fields")) d.skin.show_receptive_fields = *v;
  if (auto sel = t->get_strings("selected")) {
    for (const auto& s : *sel) {
      const auto ref = parse_taxel_ref(s);
      if (!ref)
        throw t->error("selected", "'" + s + "' is not a taxel: write \"<part>:<slot>\", e.g. \"l_forearm:3\"");
      d.skin.selected.push_back(*ref);
    }
  }
  if (auto c = t->get_table("calibration")) {
    for (const auto& name : c->keys()) {
      const auto id = skin_part_from_name(name);
      if (!id) throw c->error(name, "unknown skin part '" + name + "' (known: " + part_list() + ")");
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
  if (auto v = t->get_numbers("size", 16, 8192)) {
    if (v->size() != 2) throw t->error("size", "expected [width, height]");
    d.view.width = static_cast<int>((*v)[0]);
    d.view.height = static_cast<int>((*v)[1]);
  }
  if (auto v = t->get_strings("panels")) {
    static const char* known[] = {"robot", "skin", "view", "help"};
    for (const auto& p : *v)
      if (std::find(std::begin(known), std::end(known), p) == std::end(known))
        throw t->error("panels", "unknown panel '" + p + "' (known: robot, skin, view, help)");
    d.view.panels = *v;
  }
  t->finish();
}

}  // namespace

SceneDescription parse_scene(std::string_view text, const std::string& file_name, const RobotModel& robot) {
  TomlDocument doc(text, file_name);
  TomlTable root = doc.root();
  SceneDescription d;
  d.file = file_name;
  d.skin.visible.assign(std::begin(kAllSkinParts), std::end(kAllSkinParts));
  d.view.panels = {"robot", "skin", "view"};
  read_scene_info(root, d);
  read_robot(root, robot, d);
  read_skin(root, d);
  read_camera(root, d);
  read_view(root, d);
  root.finish();
  return d;
}

SceneDescription load_scene(const std::filesystem::path& path, const RobotModel& robot) {
  return parse_scene(read_text_file(path), path.string(), robot);
}

}  // namespace periskin
