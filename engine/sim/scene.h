// Scene files (TOML): what a run starts from. Everything here is read by the
// engine or the app; unknown keys and bad values are errors that name
// file:line:col and the field. The README documents every key.
//
// [SECTION] Sections   one struct per TOML table
// [SECTION] Loading    parse_scene / load_scene
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "control/avoid_reach_controller.h"
#include "control/gaze_controller.h"
#include "core/error.h"
#include "core/math.h"
#include "perception/oracle_perception.h"
#include "physics/physics_object.h"
#include "physics/physics_params.h"
#include "pps/event_learner.h"
#include "pps/params.h"
#include "robot/robot_model.h"
#include "sim/believed_body.h"
#include "sim/object_movers.h"
#include "skin/skin_model.h"

namespace periskin {

// A taxel named by its skin part and port-vector slot ("l_forearm:3").
struct TaxelRef {
  SkinPartId part = SkinPartId::LeftForearm;
  int slot = 0;
  bool operator==(const TaxelRef&) const = default;
  auto operator<=>(const TaxelRef&) const = default;
};
std::string to_string(const TaxelRef& t);
std::optional<TaxelRef> parse_taxel_ref(const std::string& s);

// ---- [SECTION] Sections ------------------------------------------------------------------------

struct RobotSpec {               // [robot]
  std::string posture = "home";  // posture = "home"
  std::map<int, double> joints;  // [robot.joints] name = degrees (joint index -> rad)
};

struct SkinSpec {                                           // [skin]
  std::vector<SkinPartId> visible;                          // parts = [...]   (default: all)
  bool show_receptive_fields = false;                       // receptive_fields = false
  std::vector<TaxelRef> selected;                           // selected = ["l_forearm:3"]
  std::map<SkinPartId, std::filesystem::path> calibration;  // [skin.calibration] part = "file.txt"
};

struct CameraSpec {                          // [camera]
  std::string preset = "front";              // preset = "front"
  std::optional<double> azimuth, elevation;  // degrees in the file, rad here
  std::optional<double> distance;            // m
  std::optional<double> fovy;                // fov = degrees
  std::optional<Vec3> target;                // target = [x, y, z]
  // Where `preset` was written, so that the app (which owns the preset list)
  // can report an unknown preset at its line.
  SourceLocation preset_location;
};

struct ViewSpec {                   // [view]
  bool floor = true;                // floor = true
  int width = 1280, height = 720;   // size = [1280, 720] (headless default)
  bool ui = true;                   // ui = true (panels shown)
  // panels = ["robot", "skin", "view"] open at start. The names are the app's: the app
  // checks them (SceneDescription::location_of("view.panels[i]") says where each stands).
  std::vector<std::string> panels;
  // collapsed = ["skin.parts", "skin.taxel"]: sections of the panels that start closed
  // (names the app's too, checked there at "view.collapsed[i]"); a lesson closes what its
  // steps do not use, so that what they do fits on the screen.
  std::vector<std::string> collapsed;
};

struct ShowerSpec {       // [[showers]]
  double start = 0;       // start = s
  ShowerRequest request;  // part, count, slot, speed, spread, gap, shape...
};

struct RunSpec {                    // [run] (periskin run)
  double duration = 10;             // duration = s
  double log_period = 0.01;         // log_period = s between CSV rows
  std::vector<double> screenshots;  // screenshots = [s, ...]: distinct to 0.1 s, ascending
  bool screenshot_ui = false;       // screenshot_ui = false
  // figure = [from, to]: the time span (s) of control.png (the whole run also goes to
  // control-full.png); the whole run when absent.
  std::optional<std::pair<double, double>> figure_window;
  // stop = "showers" (default): the run also ends once the scene's showers are over
  // and no object is left; stop = "duration": it runs for the whole duration.
  bool stop_after_showers = true;
};

// What the robot perceives objects with: the simulation's truth through the oracle's
// error model, or its own eyes (the stereo pipeline on the rendered eye images).
enum class PerceptionMode { Oracle, Stereo };
const char* to_string(PerceptionMode mode);
std::optional<PerceptionMode> perception_mode_from(std::string_view name);  // "oracle", "stereo"

struct SceneDescription {
  std::filesystem::path file;     // where it was read from ("" when from text)
  std::string name = "Untitled";  // [scene] name
  std::string description;        // [scene] description
  std::uint64_t seed = 1;         // [scene] seed
  RobotSpec robot;
  SkinSpec skin;
  CameraSpec camera;
  ViewSpec view;
  PpsParams pps;                                // [pps]
  std::filesystem::path pps_file;               // [pps] load = "learned.pps" or ".ini"
  bool learning = true;                         // [pps] learning = true
  // [pps] parts: the skin parts with a peripersonal space (they learn and activate; the
  // others stay quiet). Empty: every part. The 2015 module ran on the hands and forearms,
  // and each of the paper's sessions trained one part.
  std::vector<SkinPartId> pps_parts;
  // [pps] contacts: which contacts teach ("represented", the original's; "part", the
  // paper's wording: every contact on the part's skin, pps/event_learner.h).
  ContactRule pps_contacts = ContactRule::Represented;
  OracleParams perception;                      // [perception]
  PerceptionMode perception_mode = PerceptionMode::Oracle;  // [perception] mode
  // [perception] calibration = "icubEyes.ini": the eye cameras' intrinsics (the
  // [CAMERA_CALIBRATION_LEFT/RIGHT] groups); none: the iCub's typical 320 x 240 ones.
  std::filesystem::path camera_calibration;
  PhysicsParams physics;                        // [physics]
  BodyErrors belief;                            // [belief] (believed_body.h)
  ControlMode control_mode = ControlMode::Off;  // [control] mode = "off" | "avoid" | "reach"
  AvoidReachParams control;                     // [control] (its threshold is [pps] threshold)
  GazeParams gaze;                              // [gaze]
  std::vector<ObjectSpec> objects;              // [[objects]]
  std::vector<ShowerSpec> showers;              // [[showers]]
  std::vector<TaxelRef> probes;                 // [run] log = ["l_forearm:3"]
  RunSpec run;                                  // [run]

  // Where each value read from the file stands, by dotted field ("showers[0].slot",
  // "skin.selected[2]"): checks made after parsing name the scene's line.
  std::map<std::string, SourceLocation> locations;
  // What load_scene found in the files the scene names, each located: what they brought
  // (notes), and the quirks of real files it reads the way the original code does
  // (warnings). The commands print both; the window's status bar shows the warnings.
  std::vector<Warning> notes;
  std::vector<Warning> warnings;

  // A path from the scene file resolved against the file's directory.
  std::filesystem::path resolve(const std::filesystem::path& p) const;
  // The location of `field` (the file with no line when the field was not read from it).
  SourceLocation location_of(const std::string& field) const;
};

// ---- [SECTION] Loading -------------------------------------------------------------------------
class TomlTable;

// Parses and validates a scene against the robot model (posture and joint names,
// joint limits, skin part names). Throws Error (file:line:col: field: what).
SceneDescription parse_scene(std::string_view text, const std::string& file_name,
                             const RobotModel& robot);
// parse_scene, then check_scene (sim/scene_check.h): the files the scene names and the
// taxels it names are checked against the skin it makes, so every command finds a
// mistake when the scene loads. `path` must be a file (a directory is an Error).
SceneDescription load_scene(const std::filesystem::path& path, const RobotModel& robot);
// The scene's tables of a document that holds more (a lesson file is a scene plus
// [lesson] and [[steps]]): reads and checks them and leaves the other keys of `root`
// to the caller, who calls root.finish().
SceneDescription read_scene(TomlTable& root, const std::string& file_name,
                            const RobotModel& robot);

}  // namespace periskin
