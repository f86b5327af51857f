// A lesson under way in the app: which step the student is on, what the step's
// check reads (a LessonContext filled from the World and the UI once a frame),
// and what each step does when it starts (camera, panels, actions). The Lesson
// panel (lesson_panel.cpp) and the keys (Ctrl+Right / Ctrl+Left, Ctrl+R) drive it.
//
// The checks only see the LessonContext: this file is the one place that reads the
// World for them.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sim/lesson.h"

namespace periskin::app {

struct AppState;

// What the checks see, from the World and the UI of `state` now.
LessonContext lesson_context(const AppState& state);

class LessonRunner {
 public:
  explicit LessonRunner(Lesson lesson) : lesson_(std::move(lesson)) {}

  const Lesson& lesson() const { return lesson_; }
  std::size_t step() const { return step_; }
  std::size_t steps() const { return lesson_.steps.size(); }
  const LessonStep& current() const { return lesson_.steps[step_]; }
  // Steps whose check has held at least once (the path's progress).
  const std::vector<bool>& done() const { return done_; }
  std::size_t done_count() const;
  bool finished() const { return done_count() == steps(); }

  // Starts step i (clamped): camera, panels and actions, and the counts from now.
  void start(AppState& state, std::size_t i, double now);
  // Once a frame: evaluates the check of the current step (and remembers it held).
  void update(const AppState& state);
  bool check_holds() const { return holds_; }
  const std::vector<ClauseResult>& clause_results() const { return results_; }

  // Next: only once the check held (a teacher can still skip with Shift); Back: always.
  bool next(AppState& state, double now, bool skip = false);
  bool back(AppState& state, double now);
  // The lesson's scene afresh (a new World), with the lesson's own settings ([lesson] spread).
  void load_scene(AppState& state, double now) const;
  // The lesson's scene afresh, from the first step.
  void restart(AppState& state, double now);

  // Progress kept between sessions (LessonProgress): steps already done.
  void restore_done(std::size_t count);
  // Where the lesson stands in the path (set by open_lesson).
  std::size_t path_index = 0, path_count = 1, path_done_before = 0;

 private:
  void run_action(AppState& state, const LessonAction& a, double now);

  Lesson lesson_;
  std::size_t step_ = 0;
  std::vector<bool> done_ = std::vector<bool>(lesson_.steps.size(), false);
  LessonContext at_start_;
  std::vector<ClauseResult> results_;
  bool holds_ = false;
};

// The lessons of the path (scenes/lessons/), read once for the menu.
struct LessonEntry {
  std::filesystem::path file;
  std::string id, title;
  std::size_t steps = 0;
  std::string error;  // when the file does not load (the menu shows it)
};
std::vector<LessonEntry> lesson_catalog(const std::filesystem::path& directory);
std::filesystem::path lessons_directory();  // scenes/lessons of the source or install tree

// Opens a lesson: its scene afresh, the Lesson panel, the first step not yet done (the
// first when all are). Throws Error (file:line:col) when the file is malformed.
void open_lesson(AppState& state, const std::filesystem::path& file, double now);
// After the last step: the next lesson of the path, when there is one.
bool open_next_lesson(AppState& state, double now);

// Progress per user: for each lesson id, how many of its steps were done, in
// $XDG_DATA_HOME/periskin/lessons-progress.txt (one "id steps_done steps" line each).
// A damaged file is ignored (with a message), never a reason not to start.
class LessonProgress {
 public:
  static constexpr std::size_t kMaxLessons = 256;
  explicit LessonProgress(std::filesystem::path file) : file_(std::move(file)) {}
  static std::filesystem::path default_file(const char* xdg_data_home, const char* home);

  // Reads the file; returns an error text ("" when fine or absent).
  std::string load();
  // Writes atomically; returns an error text ("" when fine).
  std::string save() const;
  std::size_t done(const std::string& lesson) const;
  bool complete(const std::string& lesson) const;  // every step done
  void set_done(const std::string& lesson, std::size_t done, std::size_t steps);
  const std::filesystem::path& file() const { return file_; }

 private:
  struct Entry {
    std::string id;
    std::size_t done = 0, steps = 0;
  };
  std::filesystem::path file_;
  std::vector<Entry> entries_;
};

// Once a frame: the current step's check, and the progress file when a step got done.
void update_lesson(AppState& state);

}  // namespace periskin::app
