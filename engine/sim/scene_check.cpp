#include "sim/scene_check.h"

#include <algorithm>
#include <set>
#include <sstream>

#include "core/file_io.h"
#include "core/validation.h"
#include "pps/ini_format.h"
#include "perception/eye_calibration.h"
#include "pps/pps_file.h"
#include "skin/position_file.h"
#include "skin/procedural_skin.h"

namespace periskin {

namespace {

// A file the scene names, checked before it is read: an Error at the scene's line
// (the file's own mistakes are errors at the file's lines).
std::filesystem::path named_file(const SceneDescription& scene, const std::filesystem::path& file,
                                 const std::string& field) {
  const std::filesystem::path path = scene.resolve(file);
  try {
    check_readable_file(path);
  } catch (const Error& e) {
    throw Error(path.string() + ": " + e.message(), scene.location_of(field));
  }
  return path;
}

}  // namespace

namespace {
// "0-59, 96, 98-99"
std::string slot_ranges(const std::vector<int>& slots) {
  std::string out;
  for (std::size_t i = 0; i < slots.size();) {
    std::size_t j = i;
    while (j + 1 < slots.size() && slots[j + 1] == slots[j] + 1) ++j;
    out += (out.empty() ? "" : ", ") + std::to_string(slots[i]) +
           (j > i ? "-" + std::to_string(slots[j]) : "");
    i = j + 1;
  }
  return out;
}

}  // namespace

// ---- [SECTION] Files ---------------------------------------------------------------------------
// The peripersonal space gives every representative of taxel2Repr a virtual taxel, placed
// on its own taxel or at the centre of the taxels that report to it. The real palm files
// name fingertip representatives whose rows are all zeros; the original makes
// representatives only of the taxels it finds, and so does this: the slots that report to
// a representative with nowhere to be report to none, with a Warning.
void drop_unplaceable_representatives(SkinPart& part, const SourceLocation& where,
                                      std::vector<Warning>* warnings) {
  std::set<int> unplaceable;
  for (int v : std::set<int>(part.taxel2repr.begin(), part.taxel2repr.end())) {
    if (v < 0 || part.taxel_at_slot(v)) continue;
    const bool reported = std::any_of(part.taxels.begin(), part.taxels.end(), [&](const Taxel& t) {
      return part.taxel2repr[static_cast<std::size_t>(t.slot)] == v;
    });
    if (!reported) unplaceable.insert(v);
  }
  if (unplaceable.empty()) return;
  std::vector<int> slots;
  for (std::size_t k = 0; k < part.taxel2repr.size(); ++k)
    if (unplaceable.count(part.taxel2repr[k])) {
      slots.push_back(static_cast<int>(k));
      part.taxel2repr[k] = -1;
    }
  part.reindex();
  if (warnings)
    warnings->push_back(
        {part.source + ": slots " + slot_ranges(slots) + " report to representatives without a " +
             "taxel (" + slot_ranges({unplaceable.begin(), unplaceable.end()}) +
             "): ignored, as the original code does",
         where});
}

SkinModel scene_skin(const RobotModel& robot, const SceneDescription& scene,
                     std::vector<Warning>* warnings) {
  SkinModel skin = make_procedural_skin(robot);
  for (const auto& [id, file] : scene.skin.calibration) {
    const std::string field = "skin.calibration." + std::string(skin_part_name(id));
    SkinPart part = read_skin_position_file(named_file(scene, file, field), id);
    drop_unplaceable_representatives(part, scene.location_of(field), warnings);
    skin.replace(std::move(part));
  }
  return skin;
}

RepresentationFormat representation_format(const std::filesystem::path& path) {
  return path.extension() == ".ini" ? RepresentationFormat::Ini : RepresentationFormat::Pps;
}

LoadedRepresentation read_representation_for(const std::filesystem::path& path,
                                             RepresentationFormat format, const SkinModel& skin,
                                             const PpsParams& base) {
  LoadedRepresentation out;
  const bool ini = format == RepresentationFormat::Ini;
  const BodyRepresentation read =
      ini ? import_ini_file(path, base, &out.warnings) : load_representation(path);
  out.summary = read.part_list();
  // The .ini format has no end marker: a file cut at a group boundary reads as fewer
  // groups, so the parts it lacks are said. A .pps states its parts (version 2 counts them).
  out.body = fit_to_skin(read, skin, out.warnings, ini);
  return out;
}

LoadedRepresentation scene_representation(const SceneDescription& scene, const SkinModel& skin) {
  if (scene.pps_file.empty()) return {};
  const std::filesystem::path path = named_file(scene, scene.pps_file, "pps.load");
  return read_representation_for(path, representation_format(path), skin, scene.pps);
}

// ---- [SECTION] Representation ------------------------------------------------------------------
BodyRepresentation fit_to_skin(const BodyRepresentation& body, const SkinModel& skin,
                               std::vector<Warning>& warnings, bool warn_missing_parts) {
  BodyRepresentation out;
  const PartRepresentation* first = body.parts().empty() ? nullptr : &body.parts().front();
  for (const PartRepresentation& part : body.parts()) {
    const auto at = [&](const std::string& field) {
      SourceLocation w = part.origin();
      w.field = part.name() + (field.empty() ? "" : "." + field);
      return w;
    };
    const auto id = skin_part_from_name(part.name());
    const SkinPart* skin_part = id ? skin.find(*id) : nullptr;
    if (!skin_part)
      throw Error("the representation has a part '" + part.name() + "' that this skin lacks",
                  at(""));
    if (!part.params().same_layout(first->params()))
      throw Error(
          "uses other bins than the first part of the representation (" + first->name() + ")",
          at("bins"));
    const int slots = skin_part->num_slots;
    if (part.slot_count() > slots)
      throw Error("has " + std::to_string(part.slot_count()) + " slots in the representation, " +
                      std::to_string(slots) + " on the skin",
                  at("slots"));
    PartRepresentation fitted = part;
    if (part.slot_count() < slots) {
      warnings.push_back({"has " + std::to_string(part.slot_count()) + " of the " +
                              std::to_string(slots) + " slots of the skin's port; slots " +
                              std::to_string(part.slot_count()) + " to " +
                              std::to_string(slots - 1) + " get no representation",
                          at("slots")});
      fitted = part.with_slot_count(slots);
    }
    // Every virtual taxel sits on the skin: at its own slot, or at the centre of the
    // taxels that report to it. One with no taxel at all (a module another version of the
    // skin has) cannot be evaluated: it is dropped when it learned nothing, with a Warning
    // (the original's blank templates list the modules of older skins); with counts it is
    // an Error, as learning must not be lost.
    std::vector<int> absent;
    for (int k = 0; k < fitted.size(); ++k) {
      const int vid = fitted.ids()[static_cast<std::size_t>(k)];
      if (skin_part->taxel_at_slot(vid)) continue;
      const bool reported =
          std::any_of(skin_part->taxels.begin(), skin_part->taxels.end(),
                      [&](const Taxel& t) { return fitted.representation_of_slot(t.slot) == k; });
      if (reported) continue;
      if (fitted.representation(k).total_samples() > 0)
        throw Error("virtual taxel " + std::to_string(vid) +
                        " has no taxel on this skin, and it learned " +
                        std::to_string(fitted.representation(k).total_samples()) + " samples",
                    at("taxel " + std::to_string(vid)));
      absent.push_back(vid);
    }
    if (!absent.empty()) {
      std::string list;
      for (int vid : absent) list += (list.empty() ? "" : ", ") + std::to_string(vid);
      warnings.push_back(
          {"virtual taxels without a taxel on this skin, and nothing learned, are "
           "left out: " +
               list,
           at("taxels")});
      fitted = fitted.without_ids(absent);
    }
    out.add(std::move(fitted));
  }
  std::string lacking;
  for (const SkinPart& sp : skin.parts())
    if (!body.find(sp.name)) lacking += (lacking.empty() ? "" : ", ") + sp.name;
  if (warn_missing_parts && !lacking.empty()) {
    SourceLocation w = first ? first->origin() : SourceLocation();
    w.line = 0;  // the file as a whole
    w.column = 0;
    w.field.clear();
    warnings.push_back({"the skin has parts the file lacks (they start blank): " + lacking, w});
  }
  return out;
}

StereoIntrinsics scene_cameras(const SceneDescription& scene) {
  if (scene.camera_calibration.empty()) return {};
  const StereoIntrinsics defaults;
  return read_eye_calibration(
      named_file(scene, scene.camera_calibration, "perception.calibration"), defaults.left.width,
      defaults.left.height);
}

// ---- [SECTION] Scene ---------------------------------------------------------------------------
namespace {

// The taxel a scene names ("l_forearm:207" in [skin] selected or [run] log).
void require_taxel(const SkinModel& skin, const TaxelRef& ref, const SourceLocation& where) {
  const SkinPart* part = skin.find(ref.part);
  if (!part || !part->taxel_at_slot(ref.slot))
    throw Error(
        "no taxel at " + to_string(ref) + " on this skin (the slot is empty or a thermal pad)",
        where);
}

}  // namespace

void check_scene(SceneDescription& scene, const RobotModel& robot) {
  const SkinModel skin = scene_skin(robot, scene, &scene.warnings);
  for (const auto& [id, file] : scene.skin.calibration) {
    const SkinPart* part = skin.find(id);
    scene.notes.push_back(
        {std::to_string(part->taxels.size()) + " taxels read from " + scene.resolve(file).string(),
         scene.location_of("skin.calibration." + std::string(skin_part_name(id)))});
  }

  if (!scene.camera_calibration.empty()) {
    const StereoIntrinsics k = scene_cameras(scene);
    std::ostringstream text;
    text << "eye cameras from " << scene.resolve(scene.camera_calibration).string() << ": left fx "
         << k.left.fx << " fy " << k.left.fy << " cx " << k.left.cx << " cy " << k.left.cy
         << ", right fx " << k.right.fx << " fy " << k.right.fy << " cx " << k.right.cx << " cy "
         << k.right.cy;
    scene.notes.push_back({text.str(), scene.location_of("perception.calibration")});
  }

  // The representation the run starts from; its virtual taxels are what showers aim at.
  std::vector<std::vector<int>> virtual_ids;
  if (!scene.pps_file.empty()) {
    LoadedRepresentation loaded = scene_representation(scene, skin);
    scene.notes.push_back(
        {"read " + loaded.summary + " from " + scene.resolve(scene.pps_file).string(),
         scene.location_of("pps.load")});
    for (Warning& w : loaded.warnings) scene.warnings.push_back(std::move(w));
    for (const SkinPart& sp : skin.parts()) {
      const PartRepresentation* p = loaded.body.find(sp.name);
      virtual_ids.push_back(
          p ? p->ids() : PartRepresentation::from_mapping(sp.name, scene.pps, sp.taxel2repr).ids());
    }
  } else {
    for (const SkinPart& sp : skin.parts()) {
      std::set<int> ids;
      for (int v : sp.taxel2repr)
        if (v >= 0) ids.insert(v);
      virtual_ids.emplace_back(ids.begin(), ids.end());
    }
  }

  for (std::size_t i = 0; i < scene.skin.selected.size(); ++i)
    require_taxel(skin, scene.skin.selected[i],
                  scene.location_of("skin.selected[" + std::to_string(i) + "]"));
  for (std::size_t i = 0; i < scene.probes.size(); ++i)
    require_taxel(skin, scene.probes[i], scene.location_of("run.log[" + std::to_string(i) + "]"));

  for (std::size_t s = 0; s < scene.showers.size(); ++s) {
    const ApproachRequest& a = scene.showers[s].request.approach;
    const std::string table = "showers[" + std::to_string(s) + "]";
    const SkinPart* part = skin.find(a.part);
    if (a.slot) {
      require_taxel(skin, {a.part, *a.slot}, scene.location_of(table + ".slot"));
      continue;
    }
    for (std::size_t k = 0; k < a.slots.size(); ++k)
      require_taxel(skin, {a.part, a.slots[k]},
                    scene.location_of(table + ".slots[" + std::to_string(k) + "]"));
    if (!a.slots.empty()) continue;
    // No slot given: the targets are the part's virtual taxels.
    const auto p = static_cast<std::size_t>(part - skin.parts().data());
    if (virtual_ids[p].empty())
      throw Error(part->name + " has no virtual taxels to aim at: give slot or slots",
                  scene.location_of(table + ".part"));
    for (int vid : virtual_ids[p])
      if (!part->taxel_at_slot(vid))
        throw Error("virtual taxel " + std::to_string(vid) + " of " + part->name +
                        " has no taxel to aim at: give slot or slots",
                    scene.location_of(table + ".part"));
  }
}

}  // namespace periskin
