// Lessons (scenes/lessons/*.toml): a scene plus the steps a student follows.
// A lesson file is a scene file (every scene table) with a [lesson] table and
// [[steps]]:
//
//   [lesson]
//   title = "The skin"
//   summary = "parts, triangle modules, taxels and virtual taxels"
//   spread = 0.01          optional: the Objects panel's landing spread (m, 0 to 0.15), so
//                          that the approaches of a lesson land on the taxel it is about
//
//   [[steps]]
//   title = "A taxel"
//   text = """Two to six sentences that explain the paper's terms."""
//   task = "Click a taxel of the left forearm."
//   check = "selected(l_forearm) >= 1"         (see sim/lesson_check.h)
//   camera = "left_arm"                        optional: a camera preset at the start
//   panels = ["skin"]                          optional: panels opened at the start
//   actions = ["select l_forearm:291"]         optional: run when the step starts
//
// Errors name file:line:col and the field, like scenes; the lesson's scene gets the checks of
// load_scene (check_scene). The number of steps (limits::kMaxLessonSteps), of
// actions per step and the length of the texts are capped (kMax*): a lesson is
// read whole and drives the panel, so a file cannot make it grow without bound.
//
// [SECTION] LessonAction   what a step does when it starts
// [SECTION] Lesson         steps, parsing, the shipped path
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/limits.h"
#include "sim/lesson_check.h"
#include "sim/scene.h"

namespace periskin {

// ---- [SECTION] LessonAction --------------------------------------------------------------------
// Verbs and their arguments (checked when the file loads):
//   select PART:SLOT   select and inspect the taxel     clear_selection
//   pin PART:SLOT      pin it to the live plots         clear_objects
//   pause | run        the simulation                   speed X      (0.1 to 10)
//   posture NAME       a posture preset                 mode off|avoid|reach
//   learning on|off                                     receptive_fields on|off
//   shower PART N      N approaches at PART (at the inspected taxel when it is on PART)
//   reset_counts       forget what was learned          reset_belief   the true calibration
//   contacts represented|part   which contacts teach ([pps] contacts), live
//   fields virtual|every_taxel  which taxels have a field ([pps] fields), live
struct LessonAction {
  std::string verb;
  std::vector<std::string> args;
  std::string text;  // as written
  std::optional<TaxelRef> taxel;   // select, pin
  std::optional<SkinPartId> part;  // shower
  double number = 0;               // speed, shower count
};
const std::vector<std::string>& lesson_action_verbs();

// ---- [SECTION] Lesson --------------------------------------------------------------------------
struct LessonStep {
  std::string title;
  std::string text;  // two to six sentences
  std::string task;  // what the student does
  LessonCheck check;
  SourceLocation check_location;
  std::optional<std::string> camera;  // preset name (the app checks it exists)
  SourceLocation camera_location;
  std::vector<std::string> panels;  // the app's panel names (the app checks them)
  SourceLocation panels_location;
  std::vector<LessonAction> actions;
};

struct Lesson {
  static constexpr std::size_t kMaxSteps = limits::kMaxLessonSteps;
  static constexpr std::size_t kMaxActions = 8;
  static constexpr std::size_t kMaxTextLength = 1200;  // characters of a step's text
  static constexpr int kMinSentences = 2, kMaxSentences = 6;

  std::string id;  // the file's stem ("01-skin")
  std::string title;
  std::string summary;
  std::optional<double> approach_spread;  // m, [lesson] spread
  SceneDescription scene;
  std::vector<LessonStep> steps;
};

// Sentences in a text: ends of '.', '?' or '!' followed by a capital letter or the end
// ("Fig. 6" and "e.g. the" do not end one).
int count_sentences(const std::string& text);

Lesson parse_lesson(std::string_view text, const std::string& file_name, const RobotModel& robot);
Lesson load_lesson(const std::filesystem::path& path, const RobotModel& robot);

// The lesson files of a directory, in the order of their names (the path's order).
std::vector<std::filesystem::path> lesson_files(const std::filesystem::path& directory);
// "01-skin" or "skin" (the part after the number) or a path: the file; nullopt when none.
std::optional<std::filesystem::path> find_lesson(const std::filesystem::path& directory,
                                                 const std::string& name);

}  // namespace periskin
