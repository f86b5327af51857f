// Session record and replay: a scripted user acts through app/ui/user_actions.h while
// the World advances by uneven frames, as the window advances it; `periskin run
// --replay` of the recorded session writes the same representation bytes and the same
// summary.md but for its wall-clock figures (a stereo session's eyes included). And the
// session format refuses bad files at their line and column.
#include <gtest/gtest.h>

#include <regex>
#include <string>

#include "app/ui/app_state.h"
#include "app/ui/eye_cameras.h"
#include "app/ui/headless.h"
#include "app/ui/session_record.h"
#include "app/ui/user_actions.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/resources.h"
#include "support/test_support.h"

namespace periskin::app {
namespace {

int run(const std::string& args, std::string* output = nullptr) {
  const testing::CommandResult r =
      testing::run_command(std::string("env -u DISPLAY ") + PERISKIN_BIN + " run " + args);
  if (output) *output = r.output;
  return r.exit_code;
}

// The figures of the run that depend on the machine: "in 1.23 s wall: 8.1x real time".
std::string without_wall_clock(std::string summary) {
  return std::regex_replace(summary, std::regex(" in [0-9.e+-]+ s wall: [0-9.e+-]+x real time"),
                            " in (wall)");
}

// A window frame: the ticks the stepper runs, uneven as a real frame rate makes them.
void frames(AppState& s, int count, int& k) {
  for (int i = 0; i < count; ++i, ++k) s.world->step_for((13 + (k * 7) % 11) * 0.001);
}

// What a student does in fifteen simulated seconds: clicks a taxel, throws approaches and a
// shower at it, changes sigma and the threshold while learning, drags a ball, and
// switches the controller on.
AppState recorded_session(const std::filesystem::path& scene_file) {
  AppState s = AppState::from_scene(load_scene(scene_file, RobotModel::icub_v2()));
  s.recorder = std::make_shared<SessionRecorder>(scene_file.string(), false, s.scene.seed);
  int k = 0;
  frames(s, 10, k);
  select_taxel(s, {SkinPartId::LeftForearm, 207}, false, 0);
  s.ui.objects.spread = 0.01f;
  approach(s, 0);
  frames(s, 150, k);
  PpsParams p = s.ui.parameters.edited;
  p.sigma_bins = 2.0;
  apply_live_parameters(s, p, 0);
  if (s.world->shower().active) toggle_shower(s, 0);  // S stops the scene's shower
  s.ui.objects.shower_count = 3;
  toggle_shower(s, 0);  // and S again starts the panel's
  frames(s, 500, k);
  set_threshold(s, 0.5, 0);
  toggle_learning(s, 0);
  frames(s, 20, k);
  toggle_learning(s, 0);
  select_taxel(s, {SkinPartId::LeftForearm, 3}, false, 0);
  approach(s, 0);
  frames(s, 60, k);
  set_control_mode(s, ControlMode::Avoid, 0);
  frames(s, 100, k);
  return s;
}

TEST(SessionReplay, GivesTheSameRepresentationBytesAndSummary) {
  testing::TempDir dir;
  const auto scene = resource_file("scenes", "learn-left-forearm.toml");
  AppState s = recorded_session(scene);
  ASSERT_GT(s.world->counters().learned_events, 1u) << "the session should learn something";
  const Session recorded = s.recorder->session(*s.world);
  EXPECT_GE(recorded.events.size(), 8u);
  EXPECT_TRUE(recorded.unrecorded.empty());
  write_recorded_session(s, dir / "rec", 1.25);

  std::string out;
  ASSERT_EQ(run("--replay " + (dir / "rec" / "session.txt").string() + " --out " +
                    (dir / "replay").string(),
                &out),
            0)
      << out;
  EXPECT_EQ(read_text_file(dir / "replay" / "representation.pps"),
            read_text_file(dir / "rec" / "representation.pps"));
  const std::string summary = read_text_file(dir / "replay" / "summary.md");
  EXPECT_NE(summary.find("s wall"), std::string::npos);
  EXPECT_EQ(without_wall_clock(summary),
            without_wall_clock(read_text_file(dir / "rec" / "summary.md")));

  // The events matter: without the sigma change the replay's representation differs.
  Session edited = load_session(dir / "rec" / "session.txt");
  std::erase_if(edited.events, [](const SessionEvent& e) { return e.verb == "pps"; });
  save_session(dir / "edited.txt", edited);
  ASSERT_EQ(run("--replay " + (dir / "edited.txt").string() + " --out " + (dir / "e").string(),
                &out),
            0)
      << out;
  EXPECT_NE(read_text_file(dir / "e" / "representation.pps"),
            read_text_file(dir / "rec" / "representation.pps"));
}

// A stereo session: the window tallies what the eyes saw after every tick (window_loop.cpp
// hands the stepper an after_tick), so that its summary.md has the eyes' section that
// `periskin run --replay` writes, figure for figure.
TEST(SessionReplay, AStereoSessionWritesTheEyesSectionOfItsReplay) {
  testing::TempDir dir;
  const auto scene = resource_file("scenes", "stereo-learn-left-forearm.toml");
  AppState s = AppState::from_scene(load_scene(scene, RobotModel::icub_v2()));
  HeadlessRenderer gl(false);
  RenderedEyes eyes(gl.renderer());
  s.world->set_eye_image_source(&eyes);
  s.recorder = std::make_shared<SessionRecorder>(scene.string(), false, s.scene.seed);
  const auto tally = [&] { s.recorder->eyes().after_tick(*s.world); };
  for (int k = 0; k < 200; ++k) {  // uneven frames, as a window's
    s.stepper.request_step(13 + (k * 7) % 11);
    s.stepper.advance(*s.world, 0.0, 0.03, tally);
  }
  ASSERT_GT(eyes.pairs(), 60u);
  EXPECT_GT(s.recorder->eyes().samples(), 0u) << "the eyes should have seen the shower's ball";
  write_recorded_session(s, dir / "rec", 1.25);
  const std::string recorded = read_text_file(dir / "rec" / "summary.md");
  EXPECT_NE(recorded.find("## Perception: the robot's eyes"), std::string::npos) << recorded;
  EXPECT_NE(recorded.find("- eye pairs: " + std::to_string(eyes.pairs()) + " rendered"),
            std::string::npos)
      << recorded;

  std::string out;
  ASSERT_EQ(run("--replay " + (dir / "rec" / "session.txt").string() + " --out " +
                    (dir / "replay").string(),
                &out),
            0)
      << out;
  EXPECT_EQ(without_wall_clock(read_text_file(dir / "replay" / "summary.md")),
            without_wall_clock(recorded));
}

TEST(SessionReplay, AnUnrecordedActionIsNamedByTheReplay) {
  testing::TempDir dir;
  AppState s = AppState::from_scene(SceneDescription{});
  s.recorder = std::make_shared<SessionRecorder>("", false, 1);
  s.world->step_for(0.1);
  note_unrecorded(s, "a representation file");
  Session session = s.recorder->session(*s.world);
  session.scene_file = resource_file("scenes", "default.toml").string();
  save_session(dir / "s.txt", session);
  std::string out;
  ASSERT_EQ(run("--replay " + (dir / "s.txt").string() + " --out " + (dir / "o").string(), &out),
            0)
      << out;
  EXPECT_NE(out.find("changed a representation file at 0.100 s"), std::string::npos) << out;
}

TEST(SessionFormat, ReadsBackWhatItWrites) {
  Session s;
  s.scene_file = "dir with space/a \"b\".toml";
  s.lesson = true;
  s.seed = 42;
  s.events.push_back({3, "approach", {{"part", "l_forearm"}, {"speed_min", session_number(0.1)}}, 0});
  s.events.push_back({3, "clear_objects", {}, 0});
  s.unrecorded.emplace_back(5, "the autosave");
  s.end_tick = 9;
  const Session r = parse_session(format_session(s), "s.txt");
  EXPECT_EQ(r.scene_file, s.scene_file);
  EXPECT_TRUE(r.lesson);
  EXPECT_EQ(r.seed, 42u);
  ASSERT_EQ(r.events.size(), 2u);
  EXPECT_EQ(r.events[0].fields, s.events[0].fields);
  EXPECT_EQ(r.events[1].line, 5);
  EXPECT_EQ(r.unrecorded, s.unrecorded);
  EXPECT_EQ(r.end_tick, 9u);
  EXPECT_EQ(format_session(r), format_session(s));
  // Every double reads back to itself.
  for (double v : {0.1, 1.0 / 3.0, -2.5e-7, 0.025f * 1.0})
    EXPECT_EQ(std::stod(session_number(v)), v);
}

std::string error_of(const std::string& text) {
  try {
    parse_session(text, "s.txt");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(SessionFormat, BadFilesAreRefusedAtTheirLineAndColumn) {
  const std::string head = "periskin_session 1\nscene \"a.toml\"\nseed 3\n";
  EXPECT_NE(error_of("").find("s.txt:1:1"), std::string::npos);
  EXPECT_NE(error_of("periskin_session 2\n").find("not a Periskin session"), std::string::npos);
  EXPECT_NE(error_of(head).find("truncated"), std::string::npos);
  // The end drives how long a replay runs: at most the longest periskin run (1e6 s).
  EXPECT_EQ(error_of(head + "end 1000000000\n"), "");
  EXPECT_NE(error_of(head + "end 1000000001\n").find("s.txt:4:5: end: the end is past"),
            std::string::npos)
      << error_of(head + "end 1000000001\n");
  EXPECT_NE(error_of(head + "at 5 approach\nat 4 approach\nend 9\n").find("s.txt:5:4"),
            std::string::npos);
  EXPECT_NE(error_of(head + "at x approach\nend 9\n").find("s.txt:4:4: at.tick"),
            std::string::npos);
  EXPECT_NE(error_of(head + "at 1 drag object\nend 9\n").find("a key without a value"),
            std::string::npos);
  EXPECT_NE(error_of(head + "at 10 approach\nend 9\n").find("before the last event"),
            std::string::npos);
  EXPECT_NE(error_of(head + "frobnicate\nend 9\n").find("s.txt:4:1"), std::string::npos);
  EXPECT_NE(error_of("periskin_session 1\nscene \"a.toml\nseed 3\nend 1\n").find("unterminated"),
            std::string::npos);
  EXPECT_NE(error_of(head + "end 9\nat 10 approach\n").find("after 'end'"), std::string::npos);
}

// A recorded event the World cannot take is an error at the event's line, naming the key.
TEST(SessionFormat, BadEventsAreErrorsAtTheirLine) {
  testing::TempDir dir;
  const auto file = dir / "s.txt";
  write_file_atomic(file, "periskin_session 1\nscene \"" +
                              resource_file("scenes", "default.toml").string() +
                              "\"\nseed 1\nat 0 approach part l_forearm slot none shape blob\nend 5\n");
  const Session s = load_session(file);
  AppState state = AppState::from_scene(session_scene(s));
  SessionPlayer player(s);
  try {
    player.apply_due(state);
    FAIL() << "an unknown shape was replayed";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("s.txt:4:1: approach.shape"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace periskin::app
