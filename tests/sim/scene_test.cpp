#include "sim/scene.h"

#include <gtest/gtest.h>

#include "core/resources.h"

namespace periskin {
namespace {

const RobotModel& robot() {
  static const RobotModel r = RobotModel::icub_v2();
  return r;
}

// Parses `text` and returns the error; fails the test when it parses.
Error parse_error(const std::string& text) {
  try {
    parse_scene(text, "bad.toml", robot());
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "parsed without error:\n" << text;
  return Error("no error");
}

TEST(Scene, DefaultsWhenEmpty) {
  const SceneDescription d = parse_scene("", "empty.toml", robot());
  EXPECT_EQ(d.robot.posture, "home");
  EXPECT_EQ(d.skin.visible.size(), std::size(kAllSkinParts));
  EXPECT_EQ(d.camera.preset, "front");
  EXPECT_TRUE(d.view.floor);
  EXPECT_EQ(d.view.width, 1280);
}

TEST(Scene, ReadsEverySection) {
  const SceneDescription d = parse_scene(R"(
[scene]
name = "test"
seed = 42
[robot]
posture = "zero"
[robot.joints]
l_elbow = 60
torso_yaw = -10.5
[skin]
parts = ["l_forearm", "torso"]
receptive_fields = true
selected = ["l_forearm:3", "r_hand:101"]
[skin.calibration]
l_forearm = "calib/left_forearm.txt"
[camera]
preset = "left_arm"
azimuth = 30
distance = 1.2
target = [0, -0.1, 0.1]
[view]
floor = false
size = [640, 480]
panels = ["skin"]
)",
                                         "/tmp/scenes/t.toml", robot());
  EXPECT_EQ(d.name, "test");
  EXPECT_EQ(d.seed, 42u);
  EXPECT_EQ(d.robot.posture, "zero");
  ASSERT_EQ(d.robot.joints.size(), 2u);
  EXPECT_NEAR(d.robot.joints.at(kLeftElbow), deg2rad(60), 1e-12);
  EXPECT_NEAR(d.robot.joints.at(kTorsoYaw), deg2rad(-10.5), 1e-12);
  ASSERT_EQ(d.skin.visible.size(), 2u);
  EXPECT_EQ(d.skin.visible[1], SkinPartId::Torso);
  EXPECT_TRUE(d.skin.show_receptive_fields);
  ASSERT_EQ(d.skin.selected.size(), 2u);
  EXPECT_EQ(d.skin.selected[1], (TaxelRef{SkinPartId::RightHand, 101}));
  EXPECT_EQ(d.resolve(d.skin.calibration.at(SkinPartId::LeftForearm)),
            std::filesystem::path("/tmp/scenes/calib/left_forearm.txt"));
  EXPECT_EQ(d.camera.preset, "left_arm");
  EXPECT_EQ(d.camera.preset_location.line, 17);  // line 1 is the empty first line
  EXPECT_NEAR(*d.camera.azimuth, deg2rad(30), 1e-12);
  EXPECT_EQ(*d.camera.target, Vec3(0, -0.1, 0.1));
  EXPECT_FALSE(d.view.floor);
  EXPECT_EQ(d.view.width, 640);
  EXPECT_EQ(d.view.panels, std::vector<std::string>{"skin"});
}

TEST(Scene, SyntaxErrorNamesLineAndColumn) {
  const Error e = parse_error("[robot]\nposture = \"home\n");
  EXPECT_EQ(e.where().file, "bad.toml");
  EXPECT_EQ(e.where().line, 2);
  EXPECT_GT(e.where().column, 0);
}

TEST(Scene, UnknownKeyIsAnError) {
  const Error e = parse_error("[robot]\nposture = \"home\"\npostur = \"zero\"\n");
  EXPECT_EQ(e.where().line, 3);
  EXPECT_EQ(e.where().field, "robot.postur");
  EXPECT_NE(std::string(e.what()).find("bad.toml:3:"), std::string::npos) << e.what();
  EXPECT_EQ(parse_error("[robt]\n").where().field, "robt");
}

TEST(Scene, WrongTypesAndRangesAreErrors) {
  EXPECT_EQ(parse_error("[robot]\nposture = 3\n").where().field, "robot.posture");
  EXPECT_EQ(parse_error("[robot.joints]\nl_elbow = 170\n").where().field, "robot.joints.l_elbow");
  EXPECT_NE(std::string(parse_error("[robot.joints]\nl_elbow = 170\n").what()).find("out of range"),
            std::string::npos);
  EXPECT_EQ(parse_error("[robot.joints]\nl_elbo = 10\n").where().line, 2);
  EXPECT_EQ(parse_error("[robot]\nposture = \"dance\"\n").where().field, "robot.posture");
  EXPECT_EQ(parse_error("[skin]\nparts = [\"l_foot\"]\n").where().field, "skin.parts");
  EXPECT_EQ(parse_error("[skin]\nselected = [\"l_forearm:999\"]\n").where().field, "skin.selected");
  EXPECT_EQ(parse_error("[skin]\nselected = [\"l_forearm\"]\n").where().field, "skin.selected");
  EXPECT_EQ(parse_error("[view]\nsize = [640]\n").where().field, "view.size");
  EXPECT_EQ(parse_error("[view]\nsize = [640, 1e9]\n").where().field, "view.size");
  EXPECT_EQ(parse_error("[camera]\nelevation = nan\n").where().field, "camera.elevation");
  EXPECT_EQ(parse_error("[camera]\ntarget = [1, 2]\n").where().field, "camera.target");
  EXPECT_EQ(parse_error("[view]\npanels = [\"robots\"]\n").where().field, "view.panels");
  EXPECT_EQ(parse_error("scene = 3\n").where().field, "scene");
}

TEST(Scene, ShippedScenesParse) {
  const auto dir = resource_dir("scenes");
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() != ".toml") continue;
    SCOPED_TRACE(e.path().string());
    EXPECT_NO_THROW(load_scene(e.path(), robot()));
    ++n;
  }
  EXPECT_GE(n, 1);
}

TEST(TaxelRef, ParsesAndPrints) {
  const auto r = parse_taxel_ref("torso:15");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->part, SkinPartId::Torso);
  EXPECT_EQ(to_string(*r), "torso:15");
  EXPECT_FALSE(parse_taxel_ref("torso:-1"));
  EXPECT_FALSE(parse_taxel_ref("torso:1x"));
  EXPECT_FALSE(parse_taxel_ref("l_hand:192"));
}

}  // namespace
}  // namespace periskin
