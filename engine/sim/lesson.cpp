#include "sim/lesson.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <sstream>

#include "core/file_io.h"
#include "pps/event_learner.h"
#include "pps/params.h"
#include "sim/scene_check.h"
#include "sim/toml_reader.h"

namespace periskin {

// ---- [SECTION] LessonAction --------------------------------------------------------------------
const std::vector<std::string>& lesson_action_verbs() {
  static const std::vector<std::string> verbs = {
      "select", "clear_selection", "pin",    "clear_objects", "pause",
      "run",    "speed",           "posture", "mode",         "learning",
      "receptive_fields", "shower", "reset_counts", "reset_belief", "contacts", "fields"};
  return verbs;
}

namespace {

std::vector<std::string> words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  std::string w;
  while (in >> w) out.push_back(w);
  return out;
}

std::optional<double> number_of(const std::string& s) {
  double v = 0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

LessonAction parse_action(const std::string& text, const SourceLocation& where,
                          const RobotModel& robot) {
  auto fail = [&](const std::string& why) { return Error("action '" + text + "': " + why, where); };
  const auto w = words(text);
  if (w.empty()) throw fail("empty");
  LessonAction a;
  a.text = text;
  a.verb = w[0];
  a.args.assign(w.begin() + 1, w.end());
  const auto& verbs = lesson_action_verbs();
  if (std::find(verbs.begin(), verbs.end(), a.verb) == verbs.end()) {
    std::string known;
    for (const auto& v : verbs) known += (known.empty() ? "" : ", ") + v;
    throw fail("unknown action (known: " + known + ")");
  }
  auto need = [&](std::size_t n) {
    if (a.args.size() != n)
      throw fail("takes " + std::to_string(n) + " argument" + (n == 1 ? "" : "s"));
  };
  auto on_off = [&] {
    need(1);
    if (a.args[0] != "on" && a.args[0] != "off") throw fail("expected on or off");
  };
  if (a.verb == "select" || a.verb == "pin") {
    need(1);
    a.taxel = parse_taxel_ref(a.args[0]);
    if (!a.taxel) throw fail("'" + a.args[0] + "' is not a taxel (write PART:SLOT)");
  } else if (a.verb == "speed") {
    need(1);
    const auto v = number_of(a.args[0]);
    if (!v || *v < 0.1 || *v > 10) throw fail("a speed from 0.1 to 10");
    a.number = *v;
  } else if (a.verb == "posture") {
    need(1);
    if (!robot.postures().count(a.args[0])) throw fail("unknown posture '" + a.args[0] + "'");
  } else if (a.verb == "mode") {
    need(1);
    if (!control_mode_from(a.args[0])) throw fail("expected off, avoid or reach");
  } else if (a.verb == "learning" || a.verb == "receptive_fields") {
    on_off();
  } else if (a.verb == "contacts") {
    need(1);
    if (!contact_rule_from_string(a.args[0]))
      throw fail("expected represented or part, got '" + a.args[0] + "'");
  } else if (a.verb == "fields") {
    need(1);
    if (!taxel_fields_from_string(a.args[0]))
      throw fail("expected virtual or every_taxel, got '" + a.args[0] + "'");
  } else if (a.verb == "shower") {
    need(2);
    a.part = skin_part_from_name(a.args[0]);
    if (!a.part) throw fail("unknown skin part '" + a.args[0] + "'");
    const auto n = number_of(a.args[1]);
    // Lessons keep showers short: a class waits for them.
    if (!n || *n < 1 || *n > 200 || *n != std::floor(*n))
      throw fail("a whole number of approaches from 1 to 200");
    a.number = *n;
  } else {
    need(0);
  }
  return a;
}

void check_text(TomlTable& t, const std::string& key, const std::string& text) {
  if (text.size() > Lesson::kMaxTextLength)
    throw t.error(key, "longer than " + std::to_string(Lesson::kMaxTextLength) + " characters");
}

LessonStep read_step(TomlTable& t, const RobotModel& robot) {
  LessonStep s;
  const auto title = t.get_string("title");
  if (!title || title->empty()) throw t.error("", "a step needs a title");
  s.title = *title;
  const auto text = t.get_string("text");
  if (!text) throw t.error("", "a step needs a text (two to six sentences)");
  check_text(t, "text", *text);
  const int n = count_sentences(*text);
  if (n < Lesson::kMinSentences || n > Lesson::kMaxSentences)
    throw t.error("text", "has " + std::to_string(n) + " sentence" + (n == 1 ? "" : "s") +
                              "; a step explains in two to six");
  s.text = *text;
  const auto task = t.get_string("task");
  if (!task || task->empty()) throw t.error("", "a step needs a task for the student");
  check_text(t, "task", *task);
  s.task = *task;
  const std::vector<std::string> clauses = t.get_string_or_strings("check").value_or(
      std::vector<std::string>{});
  if (clauses.empty()) throw t.error("", "a step needs a check (what decides it is done)");
  s.check = LessonCheck::parse(clauses, t.location("check"));
  s.check_location = t.location("check");
  if (auto v = t.get_string("camera")) {
    s.camera = *v;
    s.camera_location = t.location("camera");
  }
  if (auto v = t.get_strings("panels")) {
    s.panels = *v;
    s.panels_location = t.location("panels");
  }
  if (auto v = t.get_strings("actions")) {
    if (v->size() > Lesson::kMaxActions)
      throw t.error("actions", "at most " + std::to_string(Lesson::kMaxActions) + " actions");
    for (std::size_t i = 0; i < v->size(); ++i)
      s.actions.push_back(parse_action((*v)[i], t.location("actions", i), robot));
  }
  t.finish();
  return s;
}

}  // namespace

// ---- [SECTION] Lesson --------------------------------------------------------------------------
int count_sentences(const std::string& text) {
  int n = 0;
  bool open = false;  // words since the last end
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '.' || c == '?' || c == '!') {
      std::size_t j = i + 1;
      while (j < text.size() && (text[j] == '"' || text[j] == ')' || text[j] == '\'')) ++j;
      if (j >= text.size()) {
        if (open) ++n;
        open = false;
        continue;
      }
      if (!std::isspace(static_cast<unsigned char>(text[j]))) continue;  // "0.4", "e.g."
      while (j < text.size() && std::isspace(static_cast<unsigned char>(text[j]))) ++j;
      if (j >= text.size() || std::isupper(static_cast<unsigned char>(text[j])) ||
          text[j] == '"' || text[j] == '(') {
        if (open) ++n;
        open = false;
      }
    } else if (std::isalnum(static_cast<unsigned char>(c))) {
      open = true;
    }
  }
  return n + (open ? 1 : 0);
}

Lesson parse_lesson(std::string_view text, const std::string& file_name, const RobotModel& robot) {
  TomlDocument doc(text, file_name);
  TomlTable root = doc.root();
  Lesson lesson;
  lesson.id = std::filesystem::path(file_name).stem().string();
  auto info = root.get_table("lesson");
  if (!info) throw Error("a lesson file needs a [lesson] table", {file_name, 1, 1, "lesson"});
  const auto title = info->get_string("title");
  if (!title || title->empty()) throw info->error("", "the lesson needs a title");
  lesson.title = *title;
  if (auto v = info->get_string("summary")) lesson.summary = *v;
  lesson.approach_spread = info->get_number("spread", 0, 0.15);
  info->finish();
  auto steps = root.get_tables("steps");
  if (steps.empty()) throw Error("a lesson needs at least one [[steps]]", {file_name, 1, 1, "steps"});
  if (steps.size() > Lesson::kMaxSteps)
    throw steps[Lesson::kMaxSteps].error(
        "", "a lesson has at most " + std::to_string(Lesson::kMaxSteps) + " steps");
  for (TomlTable& t : steps) lesson.steps.push_back(read_step(t, robot));
  lesson.scene = read_scene(root, file_name, robot);
  if (lesson.scene.name == "Untitled") lesson.scene.name = lesson.title;
  root.finish();
  lesson.scene.locations = doc.locations();
  return lesson;
}

Lesson load_lesson(const std::filesystem::path& path, const RobotModel& robot) {
  Lesson lesson = parse_lesson(read_text_file(path), path.string(), robot);
  check_scene(lesson.scene, robot);
  return lesson;
}

std::vector<std::filesystem::path> lesson_files(const std::filesystem::path& directory) {
  std::vector<std::filesystem::path> out;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(directory, ec))
    if (e.is_regular_file() && e.path().extension() == ".toml") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::optional<std::filesystem::path> find_lesson(const std::filesystem::path& directory,
                                                 const std::string& name) {
  std::error_code ec;
  if (std::filesystem::path(name).extension() == ".toml" &&
      std::filesystem::is_regular_file(name, ec))
    return std::filesystem::path(name);
  for (const auto& f : lesson_files(directory)) {
    const std::string stem = f.stem().string();
    const auto dash = stem.find('-');
    if (stem == name || (dash != std::string::npos && stem.substr(dash + 1) == name) ||
        (dash != std::string::npos && stem.substr(0, dash) == name))
      return f;
  }
  return std::nullopt;
}

}  // namespace periskin
