#include "sim/scene.h"

#include <gtest/gtest.h>

#include "core/resources.h"
#include "sim/world.h"
#include "support/test_support.h"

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
  EXPECT_EQ(parse_error("scene = 3\n").where().field, "scene");
}

TEST(Scene, ReceptiveFieldPresets) {
  EXPECT_EQ(parse_scene("[pps]\nrf = \"original\"\n", "s.toml", robot()).pps.rf.preset,
            RfPreset::Original);
  EXPECT_EQ(parse_scene("[pps]\nrf = \"later\"\n", "s.toml", robot()).pps.rf.preset,
            RfPreset::Later);
  // The parametric keys describe the custom field.
  const SceneDescription c = parse_scene("[pps]\nrf_angle = 30\n", "s.toml", robot());
  EXPECT_EQ(c.pps.rf.preset, RfPreset::Custom);
  EXPECT_NEAR(c.pps.rf.half_angle, deg2rad(30), 1e-12);
  Error e = parse_error("[pps]\nrf = \"original\"\nrf_angle = 30\n");
  EXPECT_EQ(e.where().line, 3);
  EXPECT_NE(std::string(e.what()).find("custom"), std::string::npos) << e.what();
  e = parse_error("[pps]\nrf = \"wide\"\n");
  EXPECT_EQ(e.where().line, 2);
  const SceneDescription wide = parse_scene(
      "[[showers]]\npart = \"l_forearm\"\nstart_spread = 0.3\nstart_distance = [0.3, 0.4]\n",
      "s.toml", robot());
  EXPECT_EQ(wide.showers.at(0).request.approach.start_spread, 0.3);
  EXPECT_EQ(wide.showers.at(0).request.approach.start_distance_max, 0.4);
  EXPECT_EQ(parse_error("[[showers]]\npart = \"l_forearm\"\nstart_distance = [0.4, 0.3]\n")
                .where()
                .line,
            3);
  EXPECT_EQ(parse_scene("[pps]\nfields = \"virtual\"\n", "s.toml", robot()).pps.fields,
            TaxelFields::Virtual);
  EXPECT_EQ(parse_error("[pps]\nfields = \"some\"\n").where().line, 2);
  const SceneDescription shape = parse_scene("[perception]\nshape_known = false\n", "s.toml", robot());
  EXPECT_FALSE(shape.perception.shape_known);
}

TEST(Scene, PpsPartsNameTheSkinPartsWithAPeripersonalSpace) {
  EXPECT_TRUE(parse_scene("", "s.toml", robot()).pps_parts.empty());  // every part
  const SceneDescription d =
      parse_scene("[pps]\nparts = [\"r_hand\", \"l_forearm\"]\n", "s.toml", robot());
  EXPECT_EQ(d.pps_parts, (std::vector<SkinPartId>{SkinPartId::RightHand, SkinPartId::LeftForearm}));
  Error e = parse_error("[pps]\nparts = [\"l_elbow\"]\n");
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().field, "pps.parts");
  EXPECT_NE(std::string(e.what()).find("l_elbow"), std::string::npos) << e.what();
  EXPECT_EQ(parse_error("[pps]\nparts = []\n").where().field, "pps.parts");
  // The World keeps the other parts quiet.
  const World w(parse_scene("[pps]\nparts = [\"l_forearm\"]\n", "s.toml", robot()));
  EXPECT_TRUE(w.pps().part_active(*w.part_index(SkinPartId::LeftForearm)));
  EXPECT_FALSE(w.pps().part_active(*w.part_index(SkinPartId::Torso)));
}

// A scene that says nothing runs the paper's setting: 1D, the 2015 field on the
// triangle centres, the curve divided by its peak and compared with 0.4, the original's
// contacts, the arm alone moving at 10 cm/s; the World takes it as it is.
TEST(Scene, AnEmptySceneRunsThePapersSetting) {
  const SceneDescription d = parse_scene("", "s.toml", robot());
  const World w(d);
  const PpsParams& p = w.pps().params();
  EXPECT_EQ(p.modality, Modality::D1);
  EXPECT_EQ(p.rf.preset, RfPreset::Original);
  EXPECT_EQ(p.fields, TaxelFields::Virtual);
  EXPECT_EQ(p.normalisation, Normalisation::PeakOne);
  EXPECT_DOUBLE_EQ(p.threshold, 0.4);
  EXPECT_EQ(p.d_bins, 20);
  EXPECT_EQ(w.pps().contact_rule(), ContactRule::Represented);
  EXPECT_FALSE(d.control.use_torso);
  EXPECT_DOUBLE_EQ(d.control.speed, 0.10);
  EXPECT_EQ(d.control.weighting, VoteWeighting::WeightedMean);  // README's table: a fix
  // The Cartesian controller's: the moving part keeps its orientation.
  EXPECT_EQ(d.control.orientation, ControlOrientation::Hold);
}

TEST(Scene, ControlOrientationHoldsOrFrees) {
  EXPECT_EQ(
      parse_scene("[control]\norientation = \"free\"\n", "s.toml", robot()).control.orientation,
      ControlOrientation::Free);
  EXPECT_EQ(
      parse_scene("[control]\norientation = \"hold\"\n", "s.toml", robot()).control.orientation,
      ControlOrientation::Hold);
  const Error e = parse_error("[control]\nmode = \"reach\"\norientation = \"fixed\"\n");
  EXPECT_EQ(e.where().line, 3);
  EXPECT_EQ(e.where().field, "control.orientation");
}

TEST(Scene, PpsContactsSayWhichContactsTeach) {
  EXPECT_EQ(parse_scene("", "s.toml", robot()).pps_contacts, ContactRule::Represented);
  const SceneDescription d = parse_scene("[pps]\ncontacts = \"part\"\n", "s.toml", robot());
  EXPECT_EQ(d.pps_contacts, ContactRule::AnyOnPart);
  const World w(d);
  EXPECT_EQ(w.pps().contact_rule(), ContactRule::AnyOnPart);
  const Error e = parse_error("[pps]\ncontacts = \"fingers\"\n");
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().field, "pps.contacts");
}

TEST(Scene, ReadsTheLearningAndControlSections) {
  const SceneDescription d = parse_scene(R"(
[pps]
modality = "2D"
threshold = 0.3
rf_angle = 35
load = "learned.pps"
learning = false
[perception]
rate = 60
position_noise = 0.02
offset = [0.0, 0.0, 0.08]
radius_known = false
[physics]
max_objects = 5
[belief.joints]
l_elbow = 5
[belief.parts]
l_forearm = [0.0, 0.01, 0.02]
[control]
mode = "reach"
speed = 0.15
torso = true
weighting = "paper"
max_distance = 0.25
[gaze]
enabled = false
reach = 0.9
[[objects]]
shape = "cube"
size = 0.04
position = [-0.5, 0.0, 0.3]
color = [1, 0, 0]
[[showers]]
part = "r_hand"
count = 7
slots = [101, 118]
speed = [0.05, 0.1]
start = 2.5
[run]
duration = 30
figure = [0, 10]
stop = "duration"
log = ["r_hand:101"]
)",
                                         "s.toml", robot());
  EXPECT_EQ(d.pps.modality, Modality::D2);
  EXPECT_EQ(d.pps.d_bins, 8);  // the 2D defaults
  EXPECT_DOUBLE_EQ(d.pps.threshold, 0.3);
  EXPECT_NEAR(d.pps.rf.half_angle, deg2rad(35), 1e-12);
  EXPECT_EQ(d.pps_file, std::filesystem::path("learned.pps"));
  EXPECT_FALSE(d.learning);
  EXPECT_DOUBLE_EQ(d.perception.rate, 60);
  EXPECT_FALSE(d.perception.radius_known);
  EXPECT_EQ(d.perception.offset, Vec3(0, 0, 0.08));
  EXPECT_EQ(d.physics.max_objects, 5);
  EXPECT_NEAR(d.belief.joint_offsets[kLeftElbow], deg2rad(5), 1e-12);
  EXPECT_TRUE(
      d.belief.part_errors.at(SkinPartId::LeftForearm).translation().isApprox(Vec3(0, 0.01, 0.02)));
  EXPECT_EQ(d.control_mode, ControlMode::Reach);
  EXPECT_DOUBLE_EQ(d.control.speed, 0.15);
  EXPECT_TRUE(d.control.use_torso);
  EXPECT_EQ(d.control.weighting, VoteWeighting::Paper);
  EXPECT_FALSE(d.gaze.enabled);
  EXPECT_DOUBLE_EQ(d.gaze.reach_radius, 0.9);
  ASSERT_EQ(d.objects.size(), 1u);
  EXPECT_EQ(d.objects[0].shape, ObjectShape::Cube);
  ASSERT_EQ(d.showers.size(), 1u);
  EXPECT_EQ(d.showers[0].request.approach.slots, (std::vector<int>{101, 118}));
  EXPECT_DOUBLE_EQ(d.showers[0].start, 2.5);
  EXPECT_EQ(d.run.figure_window, std::make_pair(0.0, 10.0));
  EXPECT_FALSE(d.run.stop_after_showers);
  EXPECT_EQ(d.probes.size(), 1u);
}

// The robot's eyes: the perception mode and what the robot gets wrong about its cameras.
TEST(Scene, PerceptionModeAndCameraErrors) {
  const SceneDescription oracle = parse_scene("", "s.toml", robot());
  EXPECT_EQ(oracle.perception_mode, PerceptionMode::Oracle);
  EXPECT_TRUE(oracle.belief.left_camera_error.isApprox(Iso3::Identity()));
  const SceneDescription d = parse_scene(R"(
[perception]
mode = "stereo"
rate = 30
[belief.joints]
eyes_vergence = 1.5
[belief.cameras]
left = [0.03, 0.0, 0.0]
right_rotation = [0.0, 2.0, 0.0]
)",
                                         "s.toml", robot());
  EXPECT_EQ(d.perception_mode, PerceptionMode::Stereo);
  EXPECT_STREQ(to_string(d.perception_mode), "stereo");
  EXPECT_NEAR(d.belief.joint_offsets[*robot().joint_index("eyes_vergence")], deg2rad(1.5), 1e-12);
  EXPECT_TRUE(d.belief.left_camera_error.translation().isApprox(Vec3(0.03, 0, 0)));
  EXPECT_TRUE(d.belief.left_camera_error.linear().isApprox(Mat3::Identity()));
  EXPECT_TRUE(d.belief.right_camera_error.translation().isZero());
  EXPECT_NEAR(Eigen::AngleAxisd(d.belief.right_camera_error.linear()).angle(), deg2rad(2), 1e-12);
  EXPECT_TRUE(Eigen::AngleAxisd(d.belief.right_camera_error.linear()).axis().isApprox(Vec3::UnitY()));

  EXPECT_EQ(parse_error("[perception]\nmode = \"sonar\"\n").where().field, "perception.mode");
  EXPECT_EQ(parse_error("[perception]\nmode = \"stereo\"\nrate = 500\n").where().field,
            "perception.rate");
  EXPECT_EQ(parse_error("[belief.cameras]\nleft = [0, 0, 0.5]\n").where().field,
            "belief.cameras.left");
  EXPECT_EQ(parse_error("[belief.cameras]\nright_rotation = [0, 20, 0]\n").where().field,
            "belief.cameras.right_rotation");
  EXPECT_EQ(parse_error("[belief.cameras]\ncentre = [0, 0, 0]\n").where().field,
            "belief.cameras.centre");
}

TEST(Scene, LearningAndControlErrorsNameTheField) {
  EXPECT_EQ(parse_error("[pps]\nmodality = \"3D\"\n").where().field, "pps.modality");
  EXPECT_EQ(parse_error("[pps]\nd_range = [0.2, -0.1]\n").where().field, "pps.d_range");
  EXPECT_EQ(parse_error("[pps]\nthreshold = 1.5\n").where().field, "pps.threshold");
  EXPECT_EQ(parse_error("[perception]\nrate = 0\n").where().field, "perception.rate");
  EXPECT_EQ(parse_error("[control]\nmode = \"flee\"\n").where().field, "control.mode");
  EXPECT_EQ(parse_error("[control]\nspeed = -1\n").where().field, "control.speed");
  EXPECT_EQ(parse_error("[gaze]\nreach = 100\n").where().field, "gaze.reach");
  EXPECT_EQ(parse_error("[belief.parts]\nl_forearm = [0, 0, 2]\n").where().field,
            "belief.parts.l_forearm");
  EXPECT_EQ(parse_error("[[objects]]\nshape = \"pyramid\"\n").where().field, "objects[0].shape");
  EXPECT_EQ(parse_error("[[objects]]\nsize = 9\n").where().field, "objects[0].size");
  EXPECT_EQ(parse_error("[[showers]]\ncount = 3\n").where().field, "showers[0]");
  EXPECT_EQ(parse_error("[[showers]]\npart = \"r_hand\"\nslots = [1.5]\n").where().field,
            "showers[0].slots");
  EXPECT_EQ(parse_error("[[showers]]\npart = \"r_hand\"\nslots = [999]\n").where().field,
            "showers[0].slots");
  EXPECT_EQ(parse_error("[run]\nstop = \"never\"\n").where().field, "run.stop");
  EXPECT_EQ(parse_error("[run]\nfigure = [5, 1]\n").where().field, "run.figure");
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

TEST(Scene, PanelNamesAreTheAppsToCheck) {
  // The engine knows no GUI: it keeps the names and where they stand.
  const SceneDescription d =
      parse_scene("[view]\npanels = [\"skin\", \"robots\"]\n", "p.toml", robot());
  EXPECT_EQ(d.view.panels, (std::vector<std::string>{"skin", "robots"}));
  const SourceLocation at = d.location_of("view.panels[1]");
  EXPECT_EQ(at.line, 2);
  EXPECT_EQ(at.column, 19);
}

TEST(Scene, CountsThatDriveMemoryOrTimeAreCappedAtTheirLine) {
  EXPECT_EQ(parse_error("[pps]\nd_bins = 1000\n").where().field, "pps.d_bins");
  const Error two_d = parse_error("[pps]\nmodality = \"2D\"\nd_bins = 100\n");
  EXPECT_EQ(two_d.where().field, "pps.d_bins");  // 64 per axis in 2D
  EXPECT_EQ(two_d.where().line, 3);
  EXPECT_EQ(parse_error("[pps]\nbuffer_length = 60\nsample_step = 0.001\n").where().field,
            "pps.sample_step");
  EXPECT_EQ(parse_error("[view]\nsize = [8192, 720]\n").where().field, "view.size");
  EXPECT_EQ(parse_error("[physics]\nmax_objects = 5000\n").where().field, "physics.max_objects");
  std::string objects = "[physics]\nmax_objects = 2\n";
  for (int i = 0; i < 3; ++i) objects += "[[objects]]\nposition = [0.5, 0, 0]\n";
  EXPECT_EQ(parse_error(objects).where().field, "objects[2]");
  std::string showers;
  for (int i = 0; i < 101; ++i) showers += "[[showers]]\npart = \"l_forearm\"\n";
  EXPECT_EQ(parse_error(showers).where().field, "showers[100]");
  std::string many = "[run]\nscreenshots = [";
  for (int i = 0; i < 101; ++i) many += (i ? ", " : "") + std::to_string(i);
  EXPECT_EQ(parse_error(many + "]\n").where().field, "run.screenshots");
}

TEST(Scene, ScreenshotTimesAreDistinctAndInOrder) {
  std::string text = "[run]\nscreenshots = [";
  for (int i = 0; i < 1000; ++i) text += (i ? ", " : "") + std::string("1.0");
  text += ", 0.5, 1.02, 2]\n";  // 1.02 s makes the same file as 1.0 s (shot-1.0.png)
  const SceneDescription d = parse_scene(text, "s.toml", robot());
  EXPECT_EQ(d.run.screenshots, (std::vector<double>{0.5, 1.0, 2.0}));
}

TEST(Scene, AnObjectAbsurdlyFarAwayIsRefusedAtItsLine) {
  const Error e = parse_error("[[objects]]\nposition = [1e5, 0, 0]\n");
  EXPECT_EQ(e.where().field, "objects[0].position");
  EXPECT_EQ(e.where().line, 2);
  EXPECT_NE(e.message().find("beyond the world"), std::string::npos) << e.what();
}
// Every real skinGui position file works as a scene's calibration of its part, as the
// original loads them: the hand files' fingertip slots carry no positions, so nothing
// reports to their representatives and the palm keeps its five virtual taxels.
TEST(SceneRealFiles, EveryRealPositionFileIsASceneCalibration) {
  const std::pair<const char*, const char*> files[] = {
      {"l_hand", "left_hand_V2_1.txt"},        {"r_hand", "right_hand_V2_1.txt"},
      {"l_forearm", "left_forearm_V2.txt"},    {"r_forearm", "right_forearm_V2.txt"},
      {"l_forearm", "left_forearm_mesh.txt"},  {"r_forearm", "right_forearm_mesh.txt"},
      {"l_forearm", "left_forearm_nomesh.txt"}, {"r_forearm", "right_forearm_nomesh.txt"},
      {"l_upper_arm", "left_arm_mesh.txt"},    {"torso", "torso.txt"}};
  for (const auto& [part, file] : files) {
    PERISKIN_REQUIRE_SHARED(path, std::string("icub-skin-positions/") + file);
    const std::string text =
        std::string("[skin.calibration]\n") + part + " = \"" + path.string() + "\"\n";
    const SceneDescription d = parse_scene(text, "calibrated.toml", robot());
    try {
      const World w(d);
      const SkinPart* sp = w.skin().find(*skin_part_from_name(part));
      ASSERT_NE(sp, nullptr) << file;
      EXPECT_EQ(sp->source, path.string()) << file;
      const PartRepresentation* rep = w.pps().representation().find(part);
      ASSERT_NE(rep, nullptr) << file;
      EXPECT_GT(rep->size(), 0) << file;
      for (int id : rep->ids()) {
        bool reported = false;
        for (const Taxel& t : sp->taxels) reported |= rep->representation_of_slot(t.slot) >= 0 &&
                                                      rep->ids()[rep->representation_of_slot(t.slot)] == id;
        EXPECT_TRUE(reported) << file << ": virtual taxel " << id << " has no taxel";
      }
    } catch (const Error& e) {
      ADD_FAILURE() << file << ": " << e.what();
    }
  }
}

TEST(SceneRealFiles, ThePalmsKeepTheirFiveVirtualTaxels) {
  PERISKIN_REQUIRE_SHARED(left, "icub-skin-positions/left_hand_V2_1.txt");
  PERISKIN_REQUIRE_SHARED(right, "icub-skin-positions/right_hand_V2_1.txt");
  const SceneDescription d = parse_scene("[skin.calibration]\nl_hand = \"" + left.string() +
                                             "\"\nr_hand = \"" + right.string() + "\"\n",
                                         "palms.toml", robot());
  const World w(d);
  EXPECT_EQ(w.pps().representation().find("l_hand")->ids(), (std::vector<int>{99, 101, 109, 122, 134}));
  EXPECT_EQ(w.pps().representation().find("r_hand")->ids(), (std::vector<int>{101, 103, 118, 124, 137}));
}

}  // namespace
}  // namespace periskin
