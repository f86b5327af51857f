// Session record and replay: the scene, the seed and what the user's actions asked of
// the World, each at the tick it was asked, so that a replay makes the same calls at the
// same ticks and the World learns the same representation, bit for bit (the World is
// deterministic for a scene and seed, sim/tick.h).
//
// The actions are recorded where they reach the World, in app/ui/user_actions.cpp (the
// keys, buttons, clicks and lesson actions all go through there), as the request they
// made: an approach is recorded with its target taxel, object, speeds and spread, not as
// "A was pressed", so that a replay needs none of the UI state behind it.
//
//   periskin_session 1
//   scene "scenes/lessons/03-learning-from-contact.toml" lesson   (or without "lesson")
//   seed 3
//   at 2730 approach part l_forearm slot 207 shape sphere size 0.025 ...
//   at 9120 pps sigma_bins 4 d_bins 20 ...
//   unrecorded 12000 "load a representation"     an action a replay cannot repeat
//   end 60000                                    the tick the recording stopped at
//
// Numbers are written in the shortest form that reads back to the same double. Errors
// name file:line:col and the field. At most limits::kMaxSessionEvents events.
//
// [SECTION] Session          the record, its text form
// [SECTION] SessionRecorder  what user_actions.cpp notes
// [SECTION] Replay           the scene, and each event applied at its tick
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "app/cli/eyes_summary.h"
#include "sim/scene.h"

namespace periskin {
class World;
}

namespace periskin::app {

struct AppState;

// ---- [SECTION] Session -------------------------------------------------------------------------
struct SessionEvent {
  std::uint64_t tick = 0;  // World::ticks() when the action was made (before that tick ran)
  std::string verb;        // approach, shower, stop_shower, throw, clear_objects, drag, ...
  std::vector<std::pair<std::string, std::string>> fields;  // key, value (as written)
  int line = 0;  // in the file it was read from (0 when recorded)
};

struct Session {
  static constexpr int kVersion = 1;
  std::string scene_file;  // as the recording loaded it
  bool lesson = false;     // the scene is a lesson file's
  std::uint64_t seed = 1;
  std::vector<SessionEvent> events;  // in tick order
  // Actions the recording could not write down (a representation loaded from a file...):
  // a replay of such a session differs from the session after the first of them.
  std::vector<std::pair<std::uint64_t, std::string>> unrecorded;
  std::uint64_t end_tick = 0;
  std::string file;  // the session file it was read from ("" when recorded)
};

std::string format_session(const Session& session);
Session parse_session(std::string_view text, const std::string& file_name);
Session load_session(const std::filesystem::path& path);
void save_session(const std::filesystem::path& path, const Session& session);  // atomic

// ---- [SECTION] SessionRecorder -----------------------------------------------------------------
class SessionRecorder {
 public:
  SessionRecorder(std::string scene_file, bool lesson, std::uint64_t seed);

  // An action at the World's current tick.
  void note(const World& world, std::string verb,
            std::vector<std::pair<std::string, std::string>> fields);
  void note_unrecorded(const World& world, std::string what);
  // The session so far, ending at the World's current tick.
  Session session(const World& world) const;
  std::size_t events() const { return session_.events.size(); }
  bool full() const;  // limits::kMaxSessionEvents reached: later actions are unrecorded
  // What the robot's eyes saw, tick by tick (the window loop's after_tick), for the eyes'
  // section of summary.md as `periskin run` writes it.
  EyesTally& eyes() { return eyes_; }
  const EyesTally& eyes() const { return eyes_; }

 private:
  EyesTally eyes_;
  Session session_;
};

// A recording's end: DIR/session.txt, and what `periskin run --replay DIR/session.txt`
// writes too, for comparison: DIR/representation.pps and DIR/summary.md (`wall`: s).
void write_recorded_session(const AppState& state, const std::filesystem::path& dir,
                            double wall);

// A number as the session writes it (shortest round trip).
std::string session_number(double v);

// ---- [SECTION] Replay --------------------------------------------------------------------------
// The scene of the session (a lesson file's scene when it is one) with its seed.
SceneDescription session_scene(const Session& session);

// Applies the events of `session` in order as the World reaches their ticks: call
// apply_due() before every World::step().
class SessionPlayer {
 public:
  explicit SessionPlayer(const Session& session) : session_(&session) {}
  // The events due at the World's current tick. Throws Error (at the event's line) for
  // an event the World refuses or that names what does not exist.
  void apply_due(AppState& state);
  bool done() const { return next_ >= session_->events.size(); }

 private:
  const Session* session_;
  std::size_t next_ = 0;
};

}  // namespace periskin::app
