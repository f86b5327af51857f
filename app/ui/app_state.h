// Everything the GUI shows and edits, shared by the window and headless runs:
// the World, how it is stepped against the wall clock (RealtimeStepper), what is
// drawn (ViewOptions), the camera and the UI's own state.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>

#include "app/ui/panel_layout.h"
#include "app/ui/render_quality.h"
#include "pps/params.h"
#include "render/camera.h"
#include "sim/object_movers.h"
#include "sim/realtime.h"
#include "sim/robot_session.h"
#include "sim/scene.h"
#include "sim/view_builder.h"
#include "sim/world.h"

namespace periskin::app {

class Autosave;
class LessonRunner;
class LessonProgress;
struct LessonEntry;

// An object held by the mouse (Ctrl+left drag): it follows the point where the
// pointer's ray meets the plane through the object facing the camera.
struct ObjectDrag {
  int object = -1;
  Vec3 plane_point = Vec3::Zero();
  Vec3 plane_normal = Vec3::UnitX();
};

// The Objects panel's choices: what is thrown, approached or showered, and how.
struct ObjectControls {
  ObjectKind kind{ObjectShape::Sphere, 0.025, 0.05, Vec4f(0.95f, 0.55f, 0.10f, 1.0f)};
  float throw_speed = 3.0f;                    // m/s at the target
  int part = 1;                                // index into kAllSkinParts (l_forearm)
  bool at_selected_taxel = true;               // approach the inspected taxel when there is one
  float speed_min = 0.05f, speed_max = 0.15f;  // m/s (the paper's 5-15 cm/s)
  float spread = 0.05f;                        // m, sigma of the landing point
  int shower_count = 100;
  float shower_gap = 0.2f;  // s
};

// The Parameters panel: an edited copy of the PPS parameters. Changes that keep
// the bins apply at once; a change of bins, ranges or modality waits for the
// user's confirmation (a modal) when there are learned counts to lose.
struct ParameterControls {
  PpsParams edited;
  bool layout_pending = false;  // edited has other bins than the world's, awaiting confirmation
  bool ask_layout = false;      // open the confirmation modal this frame
  bool ask_reset = false;       // open the "reset the counts" modal this frame
  char representation_file[512] = "learned.pps";
  char ini_file[512] = "taxels1D_learned.ini";
};

// The live plots: a time window that scrolls with the simulation, or stays put
// while frozen (the simulation goes on).
struct PlotControls {
  bool frozen = false;
  double frozen_at = 0;  // simulated time at the right edge while frozen
  float window = 10.0f;  // s shown
  // Where the Plots panel's and the inspector's Export buttons were drawn last frame
  // (screen px, min and max corners), so that a test clicks them as a user would.
  ImVec4 plots_export_button{0, 0, 0, 0}, inspector_export_button{0, 0, 0, 0};
  // The inspector's plot areas last frame (the activation or heat map, the counts), so that
  // a test measures what a user would read.
  ImVec4 inspector_areas[2] = {};
  bool inspector_export_pressed = false;  // the inspector exports its plots next frame
};

// The Controller panel's own state: which approach outcomes its counters start from
// (the user can start counting afresh, e.g. after switching the mode).
struct ControllerControls {
  std::size_t outcomes_from = 0;  // index into World::approach_outcomes()
};

// The Connect panel's fields: what the next Connect uses, where Record writes.
struct ConnectControls {
  char name_server[128] = "";  // HOST:PORT; empty: yarp.conf
  char robot[64] = "icub";
  char record_directory[512] = "robot-log";
  std::string name_server_found_in;  // "--name-server", the conf file, ...
  std::string last_error;            // of the last connect / record
  RobotSessionOptions session;       // what a new session serves, and its name-server timeout
};

struct UiState {
  bool panels_visible = true;  // Tab
  bool robot_panel = true;
  bool skin_panel = true;
  bool view_panel = true;
  bool simulation_panel = false;
  bool objects_panel = false;
  bool inspector_panel = false;
  bool plots_panel = false;
  bool parameters_panel = false;
  bool controller_panel = false;
  bool lesson_panel = false;
  bool connect_panel = false;  // opened by periskin connect / replay
  bool eyes_panel = false;     // Ctrl+E
  bool help = false;        // F1
  // Projector mode (F11, --projector): a larger UI, thicker lines, larger taxels and a
  // palette readable by red-green colour-blind students.
  bool projector = false;
  // Video recording (F12, View panel): the window loop owns the recorder and reports here.
  bool record_request = false;    // start or stop at the next frame
  bool record_view_only = false;  // the 3D view without the panels
  bool recording = false;
  double recording_seconds = 0;
  std::string recording_file;
  std::string status;       // last message for the status bar
  double status_until = 0;  // wall time (s) until which the status message shows
  std::string renderer;     // GL context description, for the status bar
  bool headless = false;    // no window: the status bar shows no fps
  // Display size the panels were last laid out for; a new size lays them out again.
  float layout_width = 0, layout_height = 0;
  double fps = 0;
  // The process's CPU time per frame over the same frames as fps (every thread: the
  // rasteriser's too). On a busy machine fps is mostly the wait for a core; this is
  // what a frame costs, whatever the load.
  double frame_cpu_ms = 0;
  // How the 3D view is drawn (View panel, --quality): headless renders are high unless
  // asked (the goldens are), the window starts in auto.
  AutoQuality quality;
  bool software_gl = false;  // the GL context is a software rasteriser (llvmpipe)
  // Render options a projector wants larger (taxels) or thicker (lines); 1 = as designed.
  float taxel_scale = 1.0f;
  float line_width = 1.0f;
  // Skin panel: position-file import/export fields.
  char position_file[512] = "";
  int position_file_part = 1;  // index into kAllSkinParts
  // The open panels (bit i = PanelId i) at the last layout: when the set changes, the
  // panels go back to their places.
  unsigned open_panels_mask = ~0u;
  // Where each open panel was drawn last frame (what window-layout.txt keeps), and the
  // rectangles a restored layout gives the panels once, on a display of `restore_display`.
  PanelRects drawn_rects;
  // In a lesson the panels take the height of their content (panel_layout.h): what each
  // asked for when last drawn, and the layout last frame made and the heights it used.
  PanelHeights content_heights{};
  PanelHeights laid_heights{};
  PanelRects laid_rects;
  PanelRects restore_rects;
  ImVec2 restore_display{0, 0};
  ObjectControls objects;
  ParameterControls parameters;
  PlotControls plots;
  ControllerControls controller;
  ConnectControls connect;
  std::optional<ObjectDrag> drag;
  // The scene's [view] collapsed sections, and those whose first state was given since the
  // scene opened (next_section_open: later the user opens and closes them).
  std::set<std::string> collapsed_sections, sections_placed;
};

// The switch of the panel called `name` in a scene's [view] panels, a lesson step's panels
// and a check's panel(NAME); null when there is none. panel_names(): "robot, skin, ...".
bool UiState::*panel_switch(std::string_view name);
std::string panel_names();
// A placed panel's name in scenes, lessons and the window layout file ("inspector"), and the
// switch that opens it.
const char* panel_name(PanelId id);
bool UiState::*panel_open_flag(PanelId id);
// The collapsible sections a scene's [view] collapsed may name: "skin.parts, skin.taxel, ...".
std::string section_names();
// Opens the panels a scene's [view] panels names (and closes the others), and keeps the
// sections its [view] collapsed names closed. An unknown name is an Error at its place in
// the scene file.
void open_scene_panels(const SceneDescription& scene, UiState& ui);

class SessionRecorder;
class RecentFiles;

struct AppState {
  SceneDescription scene;
  std::unique_ptr<World> world;
  ViewOptions view;
  Camera camera;
  std::string camera_preset = "front";
  UiState ui;
  // Pause, single step, speed: the window loop advances the World with it.
  RealtimeStepper stepper;
  // Periodic saves of the learned representation (window runs only: headless runs and
  // tests leave it empty and never read or write autosaves).
  std::shared_ptr<Autosave> autosave;
  // The lesson under way (periskin lesson NAME, the Lessons menu); null outside lessons.
  std::shared_ptr<LessonRunner> lesson;
  // Where lesson progress is kept (window runs only; headless runs and tests keep none).
  std::shared_ptr<LessonProgress> lesson_progress;
  // Set while a session is recorded (--record): the actions of user_actions.h note
  // what they ask of the World (session_record.h).
  std::shared_ptr<SessionRecorder> recorder;
  // The user's recent files (open_file.h); null in scripted and headless runs.
  std::shared_ptr<RecentFiles> recent;
  // The lessons for the menu, read when it first opens.
  std::shared_ptr<std::vector<LessonEntry>> lesson_catalog;
  // Recent files (scenes, lessons, representations), newest first, for File > Recent.
  std::vector<std::string> recent_files;
  // A file to open (File > Recent, a file dropped on the window), taken by the frame loop.
  std::optional<std::string> open_request;
  bool quit_request = false;  // File > Quit
  // The robot or log the World runs on (periskin connect / replay, the Connect panel); none:
  // the simulation. The frame loop publishes Periskin's outputs through it after stepping.
  std::unique_ptr<RobotSession> robot;
  // Set by Ctrl+P, taken by the frame loop.
  std::optional<std::filesystem::path> screenshot_request;

  // Loads a scene file; throws Error (file:line:col) when it is malformed.
  static AppState load(const std::filesystem::path& scene_file);
  static AppState from_scene(SceneDescription scene);

  // The camera the scene asks for (preset, then its overrides).
  Camera scene_camera() const;
  void reset_camera();
  void set_camera_preset(const std::string& name);  // unknown names are ignored
  void message(const std::string& text, double now, double seconds = 4.0);

  // The taxel the inspector shows: the last selected one.
  std::optional<TaxelRef> inspected() const;

  // The options of the next frame: the quality's level and resolution, taxel size, line width.
  RenderOptions render_options() const;
  // Keeps the camera out of the body of `view` (render/camera_clamp.h), for an image of
  // this aspect ratio; objects do not count. Called every frame, before drawing.
  void keep_camera_clear(const SceneView& scene_view, double aspect);
};

}  // namespace periskin::app
