#include "app/ui/session_record.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <sstream>

#include "app/cli/run_summary.h"
#include "app/ui/app_state.h"
#include "app/ui/user_actions.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/limits.h"
#include "pps/pps_file.h"
#include "sim/lesson.h"
#include "sim/world.h"

namespace periskin::app {

// ---- [SECTION] Session -------------------------------------------------------------------------
std::string session_number(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

namespace {

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

struct Word {
  std::string text;
  int column = 0;
};

// Words separated by blanks; a "quoted string" (\" and \\ escaped) is one word.
std::vector<Word> split(std::string_view line, const std::string& file, int n) {
  std::vector<Word> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    if (i >= line.size() || line[i] == '#') break;
    Word w;
    w.column = static_cast<int>(i) + 1;
    if (line[i] == '"') {
      ++i;
      bool closed = false;
      while (i < line.size()) {
        if (line[i] == '\\' && i + 1 < line.size()) {
          w.text += line[i + 1];
          i += 2;
        } else if (line[i] == '"') {
          ++i;
          closed = true;
          break;
        } else {
          w.text += line[i++];
        }
      }
      if (!closed) throw Error("unterminated string", {file, n, w.column, "session"});
    } else {
      while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r')
        w.text += line[i++];
    }
    out.push_back(std::move(w));
  }
  return out;
}

std::uint64_t whole_number(const Word& w, const SourceLocation& where) {
  std::uint64_t v = 0;
  const auto [p, ec] = std::from_chars(w.text.data(), w.text.data() + w.text.size(), v);
  if (ec != std::errc() || p != w.text.data() + w.text.size())
    throw Error("'" + w.text + "' is not a whole number", where);
  return v;
}

}  // namespace

std::string format_session(const Session& s) {
  std::ostringstream out;
  out << "periskin_session " << Session::kVersion << "\n"
      << "scene " << quoted(s.scene_file) << (s.lesson ? " lesson" : "") << "\n"
      << "seed " << s.seed << "\n";
  // Events and unrecorded notes in tick order (a note goes after the events of its tick).
  std::size_t u = 0;
  for (const SessionEvent& e : s.events) {
    while (u < s.unrecorded.size() && s.unrecorded[u].first < e.tick) {
      out << "unrecorded " << s.unrecorded[u].first << " " << quoted(s.unrecorded[u].second)
          << "\n";
      ++u;
    }
    out << "at " << e.tick << " " << e.verb;
    for (const auto& [k, v] : e.fields) out << " " << k << " " << v;
    out << "\n";
  }
  for (; u < s.unrecorded.size(); ++u)
    out << "unrecorded " << s.unrecorded[u].first << " " << quoted(s.unrecorded[u].second) << "\n";
  out << "end " << s.end_tick << "\n";
  return out.str();
}

Session parse_session(std::string_view text, const std::string& file) {
  Session s;
  int n = 0;
  bool header = false, scene = false, seed = false, end = false;
  std::uint64_t last_tick = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t nl = std::min(text.find('\n', pos), text.size());
    const std::string_view line = text.substr(pos, nl - pos);
    pos = nl + 1;
    ++n;
    const std::vector<Word> w = split(line, file, n);
    if (w.empty()) {
      if (nl >= text.size()) break;
      continue;
    }
    auto at = [&](std::size_t i, const std::string& field) {
      return SourceLocation(file, n, i < w.size() ? w[i].column : static_cast<int>(line.size()) + 1,
                            field);
    };
    const std::string& key = w[0].text;
    if (end) throw Error("text after 'end'", at(0, "session"));
    if (!header) {
      if (key != "periskin_session" || w.size() != 2 || w[1].text != "1")
        throw Error("not a Periskin session (expected 'periskin_session 1')", at(0, "session"));
      header = true;
    } else if (key == "scene") {
      if (w.size() < 2 || w.size() > 3 || (w.size() == 3 && w[2].text != "lesson"))
        throw Error("expected scene \"FILE\" [lesson]", at(1, "scene"));
      s.scene_file = w[1].text;
      s.lesson = w.size() == 3;
      scene = true;
    } else if (key == "seed") {
      if (w.size() != 2) throw Error("expected seed N", at(1, "seed"));
      s.seed = whole_number(w[1], at(1, "seed"));
      seed = true;
    } else if (key == "at" || key == "unrecorded") {
      if (!scene || !seed) throw Error("events come after scene and seed", at(0, key));
      if (w.size() < 3) throw Error("expected " + key + " TICK ...", at(w.size(), key));
      const std::uint64_t tick = whole_number(w[1], at(1, key + ".tick"));
      if (tick < last_tick)
        throw Error("tick " + w[1].text + " is before the previous event's", at(1, key + ".tick"));
      last_tick = tick;
      if (key == "unrecorded") {
        if (w.size() != 3) throw Error("expected unrecorded TICK \"WHAT\"", at(3, key));
        s.unrecorded.emplace_back(tick, w[2].text);
        continue;
      }
      if (s.events.size() >= static_cast<std::size_t>(limits::kMaxSessionEvents))
        throw Error("more than " + std::to_string(limits::kMaxSessionEvents) + " events",
                    at(0, "at"));
      SessionEvent e;
      e.tick = tick;
      e.verb = w[2].text;
      e.line = n;
      if ((w.size() - 3) % 2 != 0)
        throw Error("'" + e.verb + "': a key without a value", at(w.size() - 1, e.verb));
      for (std::size_t i = 3; i + 1 < w.size(); i += 2) e.fields.emplace_back(w[i].text, w[i + 1].text);
      s.events.push_back(std::move(e));
    } else if (key == "end") {
      if (w.size() != 2) throw Error("expected end TICK", at(1, "end"));
      s.end_tick = whole_number(w[1], at(1, "end"));
      // A replay runs to the end: at most as long as any periskin run.
      const auto max_ticks = static_cast<std::uint64_t>(limits::kMaxRunDuration / World::kTimeStep);
      if (s.end_tick > max_ticks)
        throw Error("the end is past " + std::to_string(max_ticks) + " ticks (" +
                        std::to_string(static_cast<long long>(limits::kMaxRunDuration)) +
                        " s, the longest run)",
                    at(1, "end"));
      if (s.end_tick < last_tick)
        throw Error("the end is before the last event", at(1, "end"));
      end = true;
    } else {
      throw Error("unknown line '" + key + "' (known: scene, seed, at, unrecorded, end)",
                  at(0, "session"));
    }
  }
  if (!header) throw Error("empty session file", {file, 1, 1, "session"});
  if (!scene) throw Error("no scene line", {file, n, 1, "scene"});
  if (!seed) throw Error("no seed line", {file, n, 1, "seed"});
  if (!end) throw Error("no end line: the session is truncated", {file, n, 1, "end"});
  s.file = file;
  return s;
}

Session load_session(const std::filesystem::path& path) {
  return parse_session(read_text_file(path), path.string());
}

void save_session(const std::filesystem::path& path, const Session& session) {
  write_file_atomic(path, format_session(session));
}

// ---- [SECTION] SessionRecorder -----------------------------------------------------------------
SessionRecorder::SessionRecorder(std::string scene_file, bool lesson, std::uint64_t seed) {
  session_.scene_file = std::move(scene_file);
  session_.lesson = lesson;
  session_.seed = seed;
}

bool SessionRecorder::full() const {
  return session_.events.size() >= static_cast<std::size_t>(limits::kMaxSessionEvents);
}

void SessionRecorder::note(const World& world, std::string verb,
                           std::vector<std::pair<std::string, std::string>> fields) {
  if (full()) {
    note_unrecorded(world, verb + " (the session is full)");
    return;
  }
  session_.events.push_back({world.ticks(), std::move(verb), std::move(fields), 0});
}

void SessionRecorder::note_unrecorded(const World& world, std::string what) {
  // One note per kind of action is enough to tell that a replay will differ.
  for (const auto& [t, w] : session_.unrecorded)
    if (w == what) return;
  session_.unrecorded.emplace_back(world.ticks(), std::move(what));
}

Session SessionRecorder::session(const World& world) const {
  Session s = session_;
  s.end_tick = world.ticks();
  return s;
}

void write_recorded_session(const AppState& state, const std::filesystem::path& dir,
                            double wall) {
  std::filesystem::create_directories(dir);
  const World& world = *state.world;
  save_session(dir / "session.txt", state.recorder->session(world));
  save_representation(dir / "representation.pps", world.pps().representation());
  const Session s = state.recorder->session(world);
  write_file_atomic(dir / "summary.md",
                    run_summary(world, {state.scene.name, s.scene_file, s.seed, wall,
                                        state.scene.control_mode != ControlMode::Off,
                                        state.recorder->eyes().section(world)}));
}

// ---- [SECTION] Replay --------------------------------------------------------------------------
SceneDescription session_scene(const Session& session) {
  const RobotModel robot = RobotModel::icub_v2();
  SceneDescription scene = session.lesson ? load_lesson(session.scene_file, robot).scene
                                          : load_scene(session.scene_file, robot);
  scene.seed = session.seed;
  return scene;
}

void SessionPlayer::apply_due(AppState& state) {
  const std::uint64_t now = state.world->ticks();
  while (next_ < session_->events.size() && session_->events[next_].tick <= now) {
    const SessionEvent& e = session_->events[next_++];
    if (e.tick < now)
      throw Error("event at tick " + std::to_string(e.tick) + " is behind the replay (tick " +
                      std::to_string(now) + ")",
                  {session_->file, e.line, 1, e.verb});
    replay_action(state, e, {session_->file, e.line, 1, e.verb});
  }
}

}  // namespace periskin::app
