// A mistake in a scene is found when the scene loads, by every command alike, and
// names the scene's line and field; the files a scene names are fitted to the skin,
// real files' quirks read as the original reads them, with a warning.
#include "sim/scene_check.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>

#include "core/file_io.h"
#include "pps/ini_format.h"
#include "pps/pps_file.h"
#include "skin/position_file.h"
#include "sim/world.h"
#include "skin/procedural_skin.h"
#include "support/test_support.h"

namespace periskin {
namespace {

const RobotModel& robot() {
  static const RobotModel r = RobotModel::icub_v2();
  return r;
}

const SkinModel& skin() {
  static const SkinModel s = make_procedural_skin(robot());
  return s;
}

using testing::error_of;

// Writes `text` as scene.toml in `dir` and loads it as the commands do.
SceneDescription load(const testing::TempDir& dir, const std::string& text) {
  write_file_atomic(dir / "scene.toml", text);
  return load_scene(dir / "scene.toml", robot());
}

Error load_error(const testing::TempDir& dir, const std::string& text) {
  return error_of([&] { load(dir, text); });
}

// An .ini group for a skin part: `slots` slots reporting to virtual taxel 3, `bins` D bins.
std::string ini_group(const std::string& name, int slots, int bins = 2) {
  std::string mapping = "Mapping (";
  for (int k = 0; k < slots; ++k) mapping += (k ? " " : "") + std::string(k < 12 ? "3" : "-1");
  std::string counts = "(";
  for (int k = 0; k < bins; ++k) counts += (k ? " " : "") + std::to_string(k + 1);
  counts += ")";
  return "[" + name + "]\nmodality 1D\nsize " + std::to_string(slots) +
         "\nnTaxels 1\next (-0.1 0.2)\nbinsNum (" + std::to_string(bins) + " 1)\n" + mapping +
         ")\n3 " + counts + " " + counts + "\n";
}

TEST(SceneCheck, ADirectoryIsNotAScene) {
  testing::TempDir dir;
  std::filesystem::create_directories(dir / "some_dir.toml");
  const Error e = error_of([&] { load_scene(dir / "some_dir.toml", robot()); });
  EXPECT_NE(e.message().find("is a directory"), std::string::npos) << e.what();
}

TEST(SceneCheck, ASelectedSlotWithoutATaxelIsRefusedAtItsPlace) {
  testing::TempDir dir;
  const Error e = load_error(dir, "[skin]\nselected = [\"l_forearm:3\", \"l_forearm:6\"]\n");
  EXPECT_EQ(e.where().field, "skin.selected[1]");
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().column, 28);
  EXPECT_NE(e.message().find("no taxel at l_forearm:6"), std::string::npos) << e.what();
}

TEST(SceneCheck, ALoggedSlotWithoutATaxelIsRefusedAtItsPlace) {
  testing::TempDir dir;
  const Error e = load_error(dir, "[run]\nlog = [\"r_forearm:10\"]\n");
  EXPECT_EQ(e.where().field, "run.log[0]");
  EXPECT_EQ(e.where().line, 2);
}

TEST(SceneCheck, AShowerAimedAtNoTaxelIsFoundWhenTheSceneLoads) {
  testing::TempDir dir;
  Error e = load_error(dir, "[[showers]]\npart = \"l_forearm\"\nslot = 10\n");
  EXPECT_EQ(e.where().field, "showers[0].slot");
  EXPECT_EQ(e.where().line, 3);
  e = load_error(dir, "[[showers]]\npart = \"l_forearm\"\nslots = [3, 15, 6]\n");
  EXPECT_EQ(e.where().field, "showers[0].slots[2]");
  EXPECT_NO_THROW(load(dir, "[[showers]]\npart = \"l_forearm\"\nslots = [3, 15]\n"));
}

TEST(SceneCheck, MissingFilesAreNamedWithTheScenesLineAndField) {
  testing::TempDir dir;
  Error e = load_error(dir, "[pps]\nload = \"nowhere/learned.pps\"\n");
  EXPECT_EQ(e.where().file, (dir / "scene.toml").string());
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().field, "pps.load");
  EXPECT_NE(e.message().find("nowhere/learned.pps: no such file"), std::string::npos) << e.what();
  e = load_error(dir, "[skin.calibration]\nr_hand = \"calib\"\n");
  std::filesystem::create_directories(dir / "calib");
  e = load_error(dir, "[skin.calibration]\nr_hand = \"calib\"\n");
  EXPECT_EQ(e.where().field, "skin.calibration.r_hand");
  EXPECT_NE(e.message().find("is a directory"), std::string::npos) << e.what();
}

TEST(SceneCheck, WhatTheFilesBroughtIsReported) {
  testing::TempDir dir;
  write_file_atomic(dir / "two.ini", ini_group("l_hand", 192) + ini_group("l_forearm", 384));
  const SceneDescription d = load(dir, "[pps]\nload = \"two.ini\"\n");
  ASSERT_EQ(d.notes.size(), 1u);
  EXPECT_NE(d.notes[0].text().find("scene.toml:2:8: pps.load: read 2 parts: l_hand, l_forearm"),
            std::string::npos)
      << d.notes[0].text();
  // An .ini has no end marker: a file cut at a group boundary reads as fewer groups, so
  // the parts the skin has and the file lacks are said.
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_NE(d.warnings[0].text().find("the skin has parts the file lacks (they start blank): "
                                      "l_upper_arm, r_hand"),
            std::string::npos)
      << d.warnings[0].text();
}

// icubEyes.ini's camera groups, as the stereoCalib module writes them (640 x 480 here).
const char* const kEyesIni = R"([CAMERA_CALIBRATION_LEFT]
projection pinhole
drawCenterCross 0
w 640
h 480
fx 438.8
fy 438.0
cx 348.6
cy 205.0
k1 -0.37
k2 0.17
p1 0.001
p2 -0.002

[CAMERA_CALIBRATION_RIGHT]
projection pinhole
drawCenterCross 0
w 640
h 480
fx 441.2
fy 440.6
cx 322.1
cy 231.9
k1 -0.36
k2 0.15
p1 0.0
p2 0.0

[STEREO_DISPARITY]
HN (0.99 0.01 0.0 0.0 -0.01 0.99 0.0 0.068 0.0 0.0 1.0 0.0 0.0 0.0 0.0 1.0)
)";

TEST(SceneCheck, TheEyeCamerasComeFromAnIcubEyesFile) {
  testing::TempDir dir;
  write_file_atomic(dir / "icubEyes.ini", kEyesIni);
  const std::string scene = "[perception]\nmode = \"stereo\"\ncalibration = \"icubEyes.ini\"\n";
  const SceneDescription d = load(dir, scene);
  ASSERT_EQ(d.notes.size(), 1u);
  EXPECT_NE(d.notes[0].text().find("scene.toml:3:15: perception.calibration: eye cameras from"),
            std::string::npos)
      << d.notes[0].text();
  // The World's eyes render and triangulate through them, scaled to 320 x 240.
  const World w(d);
  const StereoIntrinsics& k = w.model().cameras;
  EXPECT_EQ(k.left.width, 320);
  EXPECT_EQ(k.left.height, 240);
  EXPECT_NEAR(k.left.fx, 219.4, 1e-9);
  EXPECT_NEAR(k.left.cx, (348.6 + 0.5) / 2 - 0.5, 1e-9);
  EXPECT_NEAR(k.left.k1, -0.37, 1e-12);
  EXPECT_NEAR(k.left.p2, -0.002, 1e-12);
  EXPECT_NEAR(k.right.fy, 220.3, 1e-9);
  EXPECT_NEAR(k.right.cy, (231.9 + 0.5) / 2 - 0.5, 1e-9);
  // Without the key: the iCub's typical intrinsics.
  EXPECT_EQ(World(load(dir, "[perception]\nmode = \"stereo\"\n")).model().cameras.left.fx,
            StereoIntrinsics().left.fx);

  // A missing file is the scene's mistake, a malformed one the file's, at its line and key.
  Error e = load_error(dir, "[perception]\ncalibration = \"nowhere.ini\"\n");
  EXPECT_EQ(e.where().file, (dir / "scene.toml").string());
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().field, "perception.calibration");
  std::string bad = kEyesIni;
  bad.replace(bad.find("fy 440.6"), 8, "fy -440");
  write_file_atomic(dir / "icubEyes.ini", bad);
  e = load_error(dir, scene);
  EXPECT_EQ(e.where().file, (dir / "icubEyes.ini").string());
  EXPECT_EQ(e.where().line, 21);
  EXPECT_EQ(e.where().field, "CAMERA_CALIBRATION_RIGHT.fy");
  bad = kEyesIni;
  bad.replace(bad.find("[CAMERA_CALIBRATION_RIGHT]"), 26, "[SOMETHING_ELSE]");
  write_file_atomic(dir / "icubEyes.ini", bad);
  e = load_error(dir, scene);
  EXPECT_NE(e.message().find("no [CAMERA_CALIBRATION_RIGHT] group"), std::string::npos) << e.what();
}

TEST(SceneCheck, APartShorterThanThePortLoadsWithAWarning) {
  // The original's blank template says size 191 for the hand's 192 slots.
  testing::TempDir dir;
  write_file_atomic(dir / "hand.ini", ini_group("l_hand", 191));
  const SceneDescription d = load(dir, "[pps]\nload = \"hand.ini\"\n");
  bool said = false;
  for (const Warning& w : d.warnings)
    if (w.where.field == "l_hand.slots") {
      said = true;
      EXPECT_EQ(w.where.line, 1);
      EXPECT_NE(w.message.find("has 191 of the 192 slots"), std::string::npos) << w.text();
    }
  EXPECT_TRUE(said);
  World world(d);
  const PartRepresentation* hand = world.pps().representation().find("l_hand");
  ASSERT_NE(hand, nullptr);
  EXPECT_EQ(hand->slot_count(), 192);
  EXPECT_EQ(hand->representation_of_slot(191), -1);  // the missing slot has none
  EXPECT_EQ(hand->by_id(3).positive_counts(), (std::vector<std::uint32_t>{1, 2}));
}

TEST(SceneCheck, LayoutMistakesOfARepresentationNameItsLine) {
  testing::TempDir dir;
  write_file_atomic(dir / "foot.ini", ini_group("l_hand", 192) + ini_group("l_foot", 12));
  Error e = load_error(dir, "[pps]\nload = \"foot.ini\"\n");
  EXPECT_EQ(e.where().file, (dir / "foot.ini").string());
  EXPECT_EQ(e.where().line, 9);
  EXPECT_EQ(e.where().field, "l_foot");
  write_file_atomic(dir / "long.ini", ini_group("r_hand", 200));
  e = load_error(dir, "[pps]\nload = \"long.ini\"\n");
  EXPECT_EQ(e.where().field, "r_hand.slots");
  EXPECT_NE(e.message().find("200 slots in the representation, 192 on the skin"), std::string::npos)
      << e.what();
  write_file_atomic(dir / "bins.ini", ini_group("l_hand", 192) + ini_group("r_hand", 192, 4));
  e = load_error(dir, "[pps]\nload = \"bins.ini\"\n");
  EXPECT_EQ(e.where().line, 9);
  EXPECT_NE(e.message().find("other bins"), std::string::npos) << e.what();
}

// A forearm representation with virtual taxels 3 (a module centre) and 6 (a thermal pad:
// nothing there, and no taxel reports to it); `learned` samples on taxel 6.
std::string with_a_pad(int learned) {
  BodyRepresentation b;
  std::vector<int> mapping(384, -1);
  mapping[3] = 3;
  mapping[6] = 6;
  PartRepresentation part("l_forearm", PpsParams{}, mapping, {3, 6});
  part.representation(0).add_sample(0.05, 0, true);
  for (int k = 0; k < learned; ++k) part.representation(1).add_sample(0.05, 0, false);
  b.add(part);
  return format_representation(b);
}

TEST(SceneCheck, AVirtualTaxelThatLearnedButHasNoTaxelNamesItsLine) {
  testing::TempDir dir;
  write_file_atomic(dir / "pad.pps", with_a_pad(2));
  const Error e = load_error(dir, "[pps]\nload = \"pad.pps\"\n");
  EXPECT_EQ(e.where().file, (dir / "pad.pps").string());
  EXPECT_EQ(e.where().field, "l_forearm.taxel 6");
  EXPECT_EQ(e.where().line, 4);
  EXPECT_NE(e.message().find("learned 2 samples"), std::string::npos) << e.what();
}

TEST(SceneCheck, AnEmptyVirtualTaxelWithNoTaxelIsLeftOutWithAWarning) {
  // The original's blank templates list modules that another version of the skin has.
  testing::TempDir dir;
  write_file_atomic(dir / "pad.pps", with_a_pad(0));
  const SceneDescription d = load(dir, "[pps]\nload = \"pad.pps\"\n");
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_EQ(d.warnings[0].where.field, "l_forearm.taxels");
  EXPECT_NE(d.warnings[0].message.find("left out: 6"), std::string::npos) << d.warnings[0].text();
  World world(d);
  const PartRepresentation* forearm = world.pps().representation().find("l_forearm");
  EXPECT_EQ(forearm->ids(), (std::vector<int>{3}));
  EXPECT_EQ(forearm->total_samples(), 1u);  // taxel 3's sample kept
}

TEST(SceneCheck, FitToSkinPadsShortPartsAndKeepsTheCounts) {
  BodyRepresentation body;
  PartRepresentation hand("l_hand", PpsParams{}, std::vector<int>(191, 3), {3});
  hand.representation(0).add_sample(0.01, 0, true);
  body.add(hand);
  std::vector<Warning> warnings;
  const BodyRepresentation fitted = fit_to_skin(body, skin(), warnings, false);
  EXPECT_EQ(fitted.find("l_hand")->slot_count(), 192);
  EXPECT_EQ(fitted.find("l_hand")->total_samples(), 1u);
  EXPECT_EQ(warnings.size(), 1u);  // the short part; the lacking parts are not asked for
}

TEST(SceneCheck, TheRealBlankTemplateLoads) {
  PERISKIN_REQUIRE_SHARED(path, "pps-learned/taxels1D_empty.ini");
  const LoadedRepresentation r =
      read_representation_for(path, RepresentationFormat::Ini, skin(), {});
  for (const PartRepresentation& p : r.body.parts())
    EXPECT_EQ(p.slot_count(), skin().find(*skin_part_from_name(p.name()))->num_slots) << p.name();
  EXPECT_FALSE(r.warnings.empty());
}


TEST(SceneCheck, ACalibrationWhoseRepresentativeHasNowhereToBeLoadsWithAWarning) {
  testing::TempDir dir;
  // The first module's taxels gone: its slots (not the thermal pads 6 and 10) still report
  // to 3, and nothing is there (the real palm files' fingertips are like this).
  SkinPart part = make_procedural_part(robot(), SkinPartId::LeftForearm);
  part.taxels.erase(std::remove_if(part.taxels.begin(), part.taxels.end(),
                                   [](const Taxel& t) { return t.slot < 12; }),
                    part.taxels.end());
  write_skin_position_file(dir / "lf.txt", part);
  const SceneDescription d = load(dir, "[skin.calibration]\nl_forearm = \"lf.txt\"\n");
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_EQ(d.warnings[0].where.field, "skin.calibration.l_forearm");
  EXPECT_EQ(d.warnings[0].where.line, 2);
  EXPECT_NE(d.warnings[0].message.find("slots 0-5, 7-9, 11 report to representatives without a taxel (3)"),
            std::string::npos)
      << d.warnings[0].text();
  World world(d);  // the skin gets its representation
  const PartRepresentation* forearm = world.pps().representation().find("l_forearm");
  EXPECT_EQ(forearm->representation_of_slot(0), -1);
  EXPECT_EQ(forearm->index_of(3), -1);
}

TEST(SceneCheck, TheRealPalmFilesLoadAsCalibrations) {
  PERISKIN_REQUIRE_SHARED(left, "icub-skin-positions/left_hand_V2_1.txt");
  PERISKIN_REQUIRE_SHARED(right, "icub-skin-positions/right_hand_V2_1.txt");
  testing::TempDir dir;
  const SceneDescription d = load(dir, "[skin.calibration]\nl_hand = \"" + left.string() +
                                           "\"\nr_hand = \"" + right.string() + "\"\n");
  ASSERT_EQ(d.warnings.size(), 2u);  // the fingertips, located at each line
  // Each at its own calibration key, naming its file (an error once stopped here, naming none).
  for (const Warning& w : d.warnings) {
    const bool is_left = w.where.field == "skin.calibration.l_hand";
    EXPECT_TRUE(is_left || w.where.field == "skin.calibration.r_hand") << w.text();
    EXPECT_EQ(w.where.line, is_left ? 2 : 3) << w.text();
    const std::string file = (is_left ? left : right).filename().string();
    EXPECT_NE(w.text().find(file), std::string::npos) << w.text();
    EXPECT_NE(w.text().find("report to representatives without a taxel"), std::string::npos)
        << w.text();
  }
  EXPECT_NE(d.warnings[0].where.field, d.warnings[1].where.field);
  EXPECT_NO_THROW(World{d});
}

// A real 45 cm file (the later demos' range) loaded by a scene: the World's field reaches
// 45 cm. An object 35 cm out along a learned virtual taxel's normal is in its field and
// activates it; at 46 cm it is out.
TEST(SceneCheck, TheReal45cmFileGivesA45cmField) {
  PERISKIN_REQUIRE_SHARED(path, "pps-learned/taxels1D_45cmRF_skinV2_perfect_all.ini");
  testing::TempDir dir;
  const World w(load(dir, "[pps]\nload = \"" + path.string() + "\"\n"));
  EXPECT_DOUBLE_EQ(w.pps().params().d_max, 0.45);
  int checked = 0;
  for (std::size_t p = 0; p < w.pps().part_count(); ++p) {
    const PartRepresentation& part = w.pps().part(p);
    for (int k = 0; k < part.size() && checked < 8; ++k) {
      if (part.representation(k).total_samples() == 0) continue;
      EXPECT_DOUBLE_EQ(part.params().d_max, 0.45) << part.name();
      const TaxelPose& t = w.pps().virtual_poses(p)[static_cast<std::size_t>(k)];
      PerceivedObject o{1, t.position + 0.35 * t.normal, Vec3::Zero(), -1};
      const TaxelObservation in = w.pps().observe_virtual(p, static_cast<std::size_t>(k), o);
      EXPECT_TRUE(in.inside) << part.name() << ":" << part.ids()[static_cast<std::size_t>(k)];
      EXPECT_NEAR(in.distance, 0.35, 1e-9);
      EXPECT_GT(part.representation(k).activation(in.distance), 0.0) << part.name();
      o.position = t.position + 0.46 * t.normal;
      EXPECT_FALSE(w.pps().observe_virtual(p, static_cast<std::size_t>(k), o).inside);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 8);
}

}  // namespace
}  // namespace periskin
