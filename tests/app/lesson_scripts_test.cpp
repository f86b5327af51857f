// The seven lessons of the path, played by a scripted student headless: every step's
// check passes, in order, once the student does what the task says, and stays false
// while the student does nothing. The student acts through the same entry points as
// the keys, buttons and clicks (app/ui/user_actions.h); the checks read the World and
// the UI only through the LessonContext. Learning lessons use short showers (6-8
// approaches) so that the suite stays fast.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <ostream>

#include "app/ui/app_state.h"
#include "app/ui/lesson_runner.h"
#include "app/ui/user_actions.h"
#include "core/file_io.h"
#include "core/resources.h"

namespace periskin::app {
namespace {

using Action = std::function<void(AppState&)>;

struct LessonScript {
  const char* file;
  std::vector<Action> steps;  // what the student does in each step
  double max_seconds;         // simulated time any one step may take
};

// The simulation as the window runs it, 20 ms a frame, with the lesson updated every
// frame, until the step's check holds or `seconds` have passed.
bool run_until_done(AppState& s, double seconds) {
  for (double t = 0; t < seconds; t += 0.02) {
    s.world->step_for(0.02);
    update_lesson(s);
    if (s.lesson->check_holds()) return true;
  }
  return false;
}

bool stays_false(AppState& s, double seconds) {
  for (double t = 0; t < seconds; t += 0.02) {
    s.world->step_for(0.02);
    update_lesson(s);
    if (s.lesson->check_holds()) return false;
  }
  return true;
}

// The check's clauses with the values they read, for a failure's message.
std::string clauses_now(const AppState& s) {
  std::string out;
  const auto& clauses = s.lesson->current().check.clauses();
  for (std::size_t i = 0; i < clauses.size(); ++i)
    out += clauses[i].text + " (now " + s.lesson->clause_results()[i].now + ")  ";
  return out;
}

// The World's last events, for a failure's message.
std::string recent_events(const AppState& s) {
  std::string out;
  const auto& e = s.world->events();
  for (std::size_t i = e.size() > 12 ? e.size() - 12 : 0; i < e.size(); ++i)
    out += "\n  " + std::to_string(e[i].time) + " " + e[i].text;
  return out;
}

const Taxel& inspected(const AppState& s) { return *s.world->find_taxel(*s.inspected()); }

// The taxel of `part` with the most negative examples and no positive one: the one a
// student looking through the inspector would find.
TaxelRef taxel_with_negatives_only(const AppState& s, SkinPartId part) {
  const World& w = *s.world;
  const std::size_t p = *w.part_index(part);
  const PartRepresentation& rep = w.pps().part(p);
  int best = -1;
  std::uint64_t most = 0;
  for (int i = 0; i < rep.size(); ++i) {
    std::uint64_t pos = 0, neg = 0;
    for (auto n : rep.representation(i).positive_counts()) pos += n;
    for (auto n : rep.representation(i).negative_counts()) neg += n;
    if (pos == 0 && neg > most) {
      most = neg;
      best = rep.ids()[static_cast<std::size_t>(i)];
    }
  }
  return {part, best};
}

// A student waits for the approach under way to end before the next one.
void wait_for_objects_gone(AppState& s) {
  for (int k = 0; k < 3000 && !s.world->objects().empty(); ++k) s.world->step_for(0.02);
}

// A is pressed again while the ball passes by without touching (at most `tries` times).
void approach_until_it_touches(AppState& s, int tries) {
  for (int i = 0; i < tries; ++i) {
    wait_for_objects_gone(s);
    const std::size_t before = s.world->approach_outcomes().size();
    approach(s, 0);  // A
    wait_for_objects_gone(s);
    const auto& outcomes = s.world->approach_outcomes();
    if (outcomes.size() > before && outcomes.back().touched) return;
  }
}

// S once the shower under way (if any) has ended: pressing S during one stops it.
void shower(AppState& s, int count) {
  for (int k = 0; k < 6000 && s.world->shower().active; ++k) s.world->step_for(0.02);
  wait_for_objects_gone(s);
  s.ui.objects.shower_count = count;  // typed in the Objects panel
  toggle_shower(s, 0);                // S
}

const LessonScript kScripts[] = {
    {"01-skin.toml",
     {[](AppState& s) { s.ui.skin_panel = true; },  // F8
      [](AppState& s) { select_taxel(s, {SkinPartId::LeftForearm, 290}, false, 0); },
      [](AppState& s) {
        select_taxel(s, {SkinPartId::LeftForearm, inspected(s).representative}, false, 0);
      },
      [](AppState& s) {
        select_taxel(s, {SkinPartId::LeftForearm, 207}, true, 0);  // Ctrl+click
        select_taxel(s, {SkinPartId::LeftForearm, 3}, true, 0);
      }},
     1.0},
    {"02-receptive-fields.toml",
     {[](AppState& s) { s.view.show_receptive_fields = true; },  // F
      [](AppState& s) {  // Ctrl+drag the ball 12 cm above the taxel, then let go
        const TaxelRef t = *s.inspected();
        const SkinPart& part = *s.world->skin().find(t.part);
        const Taxel& tx = *s.world->find_taxel(t);
        const Vec3 target = s.world->taxel_position(part, tx) + 0.12 * s.world->taxel_normal(part, tx);
        const int id = s.world->objects().front().id;
        for (int i = 0; i < 100; ++i) {
          drag_object(s, id, target);
          s.world->step_for(0.01);
        }
        release_drag(s);
      },
      [](AppState& s) {  // closer: 3 cm
        const TaxelRef t = *s.inspected();
        const SkinPart& part = *s.world->skin().find(t.part);
        const Taxel& tx = *s.world->find_taxel(t);
        const Vec3 target = s.world->taxel_position(part, tx) + 0.03 * s.world->taxel_normal(part, tx);
        const int id = s.world->objects().front().id;
        for (int i = 0; i < 100; ++i) {
          drag_object(s, id, target);
          s.world->step_for(0.01);
        }
      },
      [](AppState& s) {  // the Parameters panel's angle slider
        PpsParams p = s.ui.parameters.edited;
        p.rf.half_angle = deg2rad(60.0);
        apply_live_parameters(s, p, 0);
      }},
     2.0},
    {"03-learning-from-contact.toml",
     {[](AppState& s) { approach_until_it_touches(s, 3); },
      [](AppState& s) { approach_until_it_touches(s, 3); },
      [](AppState& s) {
        select_taxel(s, taxel_with_negatives_only(s, SkinPartId::LeftForearm), false, 0);
      },
      [](AppState& s) { shower(s, 6); }},
     60.0},
    {"04-bins-and-smoothing.toml",
     {[](AppState& s) { shower(s, 6); },
      [](AppState& s) {
        PpsParams p = s.ui.parameters.edited;
        p.sigma_bins = 0.25;
        apply_live_parameters(s, p, 0);
      },
      [](AppState& s) {
        PpsParams p = s.ui.parameters.edited;
        p.sigma_bins = 4.0f;  // the slider holds a float
        apply_live_parameters(s, p, 0);
      },
      [](AppState& s) {
        s.ui.parameters.edited.d_bins = 8;
        ASSERT_EQ(propose_bins(s, 0), BinChange::NeedsConfirmation);
        confirm_bins(s, 0);  // the modal's "reset the counts"
      },
      [](AppState& s) { shower(s, 6); },
      [](AppState& s) {
        s.ui.parameters.edited.d_bins = 20;
        ASSERT_EQ(propose_bins(s, 0), BinChange::NeedsConfirmation);
        confirm_bins(s, 0);
        PpsParams p = s.ui.parameters.edited;
        p.sigma_bins = 1.0;
        apply_live_parameters(s, p, 0);
      }},
     60.0},
    {"05-model-errors.toml",
     {[](AppState& s) { ASSERT_TRUE(set_skin_offset(s, 0.05, 0)); },  // the slider
      [](AppState& s) { shower(s, 9); },
      [](AppState&) {},  // the task is to look: the learning of step 2 did it
      [](AppState& s) { set_belief(s, BodyErrors{}, 0); }},  // the "true" button
     70.0},
    {"06-margin-of-safety.toml",
     {[](AppState& s) { approach_until_it_touches(s, 3); },
      [](AppState& s) { cycle_control_mode(s, 0); },  // M
      [](AppState& s) {
        for (int i = 0; i < 3; ++i) {
          approach(s, 0);
          for (int k = 0; k < 400 && !s.world->objects().empty(); ++k) s.world->step_for(0.02);
        }
      },
      [](AppState& s) { set_threshold(s, 0.7, 0); }},
     40.0},
    {"07-magnet-reaching.toml",
     {[](AppState& s) { cycle_control_mode(s, 0); },  // M: avoid -> reach
      [](AppState& s) { approach(s, 0); },
      [](AppState& s) {
        if (s.world->objects().empty()) approach(s, 0);
      }},
     20.0},
};

void PrintTo(const LessonScript& l, std::ostream* os) { *os << l.file; }

std::string name_of(const ::testing::TestParamInfo<LessonScript>& info) {
  std::string n = info.param.file;
  n = n.substr(3, n.size() - 8);
  for (char& c : n)
    if (c == '-') c = '_';
  return n;
}

AppState lesson_state(const char* file) {
  AppState s = AppState::from_scene(SceneDescription{});
  open_lesson(s, resource_file("scenes", "lessons") / file, 0);
  return s;
}

class LessonScriptTest : public ::testing::TestWithParam<LessonScript> {};

TEST_P(LessonScriptTest, EveryStepsCheckPassesInOrder) {
  const LessonScript& script = GetParam();
  AppState s = lesson_state(script.file);
  ASSERT_TRUE(s.lesson);
  ASSERT_EQ(s.lesson->steps(), script.steps.size());
  ASSERT_TRUE(s.ui.lesson_panel);
  for (std::size_t i = 0; i < script.steps.size(); ++i) {
    SCOPED_TRACE("step " + std::to_string(i + 1) + ": " + s.lesson->current().title);
    ASSERT_EQ(s.lesson->step(), i);
    script.steps[i](s);
    update_lesson(s);
    ASSERT_TRUE(s.lesson->check_holds() || run_until_done(s, script.max_seconds))
        << clauses_now(s) << recent_events(s);
    if (i + 1 < script.steps.size()) {
      ASSERT_TRUE(s.lesson->next(s, 0));
    }
  }
  EXPECT_TRUE(s.lesson->finished());
}

// The negative half: at every step, before the student acts, the check stays false for a
// while of simulation; then the action makes it pass, so the next step can be tried.
TEST_P(LessonScriptTest, ChecksStayFalseUntilTheStudentActs) {
  const LessonScript& script = GetParam();
  AppState s = lesson_state(script.file);
  for (std::size_t i = 0; i < script.steps.size(); ++i) {
    SCOPED_TRACE("step " + std::to_string(i + 1) + ": " + s.lesson->current().title);
    const bool looking_only = i == 2 && std::string(script.file) == "05-model-errors.toml";
    if (!looking_only) {
      EXPECT_TRUE(stays_false(s, 1.0)) << "the check passed with nothing done";
      EXPECT_FALSE(s.lesson->next(s, 0)) << "Next went on before the check held";
    }
    script.steps[i](s);
    update_lesson(s);
    ASSERT_TRUE(s.lesson->check_holds() || run_until_done(s, script.max_seconds));
    if (i + 1 < script.steps.size()) {
      ASSERT_TRUE(s.lesson->next(s, 0));
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Path, LessonScriptTest, ::testing::ValuesIn(kScripts), name_of);

// Lesson 5's third step only asks the student to look, so its negative half is the lesson
// without the error: a teacher who skips setting the offset (Shift+N) and runs the same
// shower sees the positive examples start above zero, and the check stays false.
TEST(LessonModelErrorsTest, CompensationNeedsTheError) {
  AppState s = lesson_state("05-model-errors.toml");
  ASSERT_TRUE(s.lesson->next(s, 0, /*skip=*/true));  // no offset set
  shower(s, 9);
  ASSERT_TRUE(run_until_done(s, 70.0)) << clauses_now(s);  // learned >= 8
  ASSERT_TRUE(s.lesson->next(s, 0));
  EXPECT_TRUE(stays_false(s, 30.0)) << clauses_now(s);
  EXPECT_GT(lesson_context(s).inspected_contact_d, 0.0) << "contacts happen at D >= 0 without the error";
}

// Back and Restart, and Shift+N for a teacher who skips.
TEST(LessonRunnerTest, BackRestartAndSkip) {
  AppState s = lesson_state("01-skin.toml");
  EXPECT_FALSE(s.lesson->back(s, 0));
  EXPECT_TRUE(s.lesson->next(s, 0, /*skip=*/true));
  EXPECT_EQ(s.lesson->step(), 1u);
  EXPECT_TRUE(s.lesson->back(s, 0));
  EXPECT_EQ(s.lesson->step(), 0u);
  s.ui.skin_panel = true;
  update_lesson(s);
  EXPECT_EQ(s.lesson->done_count(), 1u);
  s.world->step_for(0.1);
  s.lesson->restart(s, 0);
  EXPECT_EQ(s.lesson->done_count(), 0u);
  EXPECT_DOUBLE_EQ(s.world->time(), 0.0);
  EXPECT_FALSE(s.ui.skin_panel);  // the lesson's scene afresh
}

// A step's `contacts` and `fields` actions switch the World's [pps] contacts rule and fields
// live when the step starts (the scene's are the defaults, represented and virtual), as the
// checks `contact_rule` and `fields` read them; the next step's switch them back, and Back
// runs the first step's again.
TEST(LessonRunnerTest, ContactsAndFieldsActionsSwitchTheRulesLive) {
  const auto dir = std::filesystem::temp_directory_path() / "periskin-lesson-rules-test";
  std::filesystem::create_directories(dir);
  const std::string step = "[[steps]]\ntitle = \"S\"\ntext = \"One. Two.\"\ntask = \"t\"\n";
  write_file_atomic(dir / "rules.toml",
                    "[lesson]\ntitle = \"Rules\"\n" + step +
                        "check = \"contact_rule == part and fields == every_taxel\"\n"
                        "actions = [\"contacts part\", \"fields every_taxel\"]\n" +
                        step + "check = \"contact_rule == represented and fields == virtual\"\n"
                        "actions = [\"contacts represented\", \"fields virtual\"]\n");
  AppState s = AppState::from_scene(SceneDescription{});
  open_lesson(s, dir / "rules.toml", 0);
  std::filesystem::remove_all(dir);
  const auto rules = [&] {
    return std::make_pair(s.world->pps().contact_rule(), s.world->pps().params().fields);
  };
  ASSERT_EQ(s.lesson->step(), 0u);
  EXPECT_EQ(rules(), std::make_pair(ContactRule::AnyOnPart, TaxelFields::EveryTaxel));
  EXPECT_EQ(s.lesson->done_count(), 1u) << "the first step's check reads the rules it set";
  ASSERT_TRUE(s.lesson->next(s, 0));
  EXPECT_EQ(rules(), std::make_pair(ContactRule::Represented, TaxelFields::Virtual));
  EXPECT_EQ(s.lesson->done_count(), 2u);
  ASSERT_TRUE(s.lesson->back(s, 0));
  EXPECT_EQ(rules(), std::make_pair(ContactRule::AnyOnPart, TaxelFields::EveryTaxel));
  // Restart loads the lesson's scene afresh (its rules), then runs the first step's actions.
  s.lesson->restart(s, 0);
  EXPECT_EQ(rules(), std::make_pair(ContactRule::AnyOnPart, TaxelFields::EveryTaxel));
}

// The engine reads a lesson's panel names as words; the app, which has the panels, refuses
// an unknown one where it is written, in a step's panels or in a check's panel(NAME).
TEST(LessonRunnerTest, UnknownPanelsAreRefusedWhereTheyAreWritten) {
  const std::string lesson = read_text_file(resource_file("scenes", "lessons") / "01-skin.toml");
  const auto dir = std::filesystem::temp_directory_path() / "periskin-lesson-panels-test";
  std::filesystem::create_directories(dir);
  const auto error_of = [&](const std::string& from, const std::string& to) {
    std::string text = lesson;
    text.replace(text.find(from), from.size(), to);
    write_file_atomic(dir / "01-skin.toml", text);
    AppState s = AppState::from_scene(SceneDescription{});
    try {
      open_lesson(s, dir / "01-skin.toml", 0);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string step = error_of("camera = \"left_arm\"", "panels = [\"dock\"]");
  EXPECT_NE(step.find("01-skin.toml:37:10: steps[0].panels: unknown panel 'dock' (known: robot"),
            std::string::npos)
      << step;
  const std::string check = error_of("panel(skin) == 1", "panel(dock) == 1");
  EXPECT_NE(check.find("01-skin.toml:36:9: steps[0].check: check 'panel(dock) == 1': unknown "
                       "panel 'dock'"),
            std::string::npos)
      << check;
  std::filesystem::remove_all(dir);
}

TEST(LessonProgressTest, KeptPerUserAndDamagedFilesStartAfresh) {
  const auto dir = std::filesystem::temp_directory_path() / "periskin-lesson-progress-test";
  std::filesystem::remove_all(dir);
  const auto file = LessonProgress::default_file(dir.c_str(), nullptr);
  EXPECT_EQ(file, dir / "periskin" / "lessons-progress.txt");
  {
    LessonProgress p(file);
    EXPECT_EQ(p.load(), "");
    p.set_done("01-skin", 4, 4);
    p.set_done("03-learning-from-contact", 2, 4);
    EXPECT_EQ(p.save(), "");
  }
  LessonProgress q(file);
  EXPECT_EQ(q.load(), "");
  EXPECT_TRUE(q.complete("01-skin"));
  EXPECT_EQ(q.done("03-learning-from-contact"), 2u);
  // A lesson opened with progress starts at its first step not done.
  AppState s = AppState::from_scene(SceneDescription{});
  s.lesson_progress = std::make_shared<LessonProgress>(q);
  open_lesson(s, resource_file("scenes", "lessons") / "03-learning-from-contact.toml", 0);
  EXPECT_EQ(s.lesson->step(), 2u);
  EXPECT_EQ(s.lesson->path_done_before, 1u);
  write_file_atomic(file, "01-skin four 4\n");
  LessonProgress r(file);
  EXPECT_NE(r.load().find("lessons-progress.txt:1"), std::string::npos);
  EXPECT_EQ(r.done("01-skin"), 0u);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace periskin::app

