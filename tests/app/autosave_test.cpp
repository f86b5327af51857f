// The autosave: where it lives, when it writes (period, only on change, on
// flush), what it keeps of an earlier session, restoring it, and failures that
// never stop the app. Every file lives in a TempDir: the user's home is never read.
#include "app/ui/autosave.h"

#include <gtest/gtest.h>

#include <chrono>

#include "app_test_support.h"
#include "core/file_io.h"
#include "pps/pps_file.h"
#include "support/test_support.h"

namespace periskin::app {
namespace {

namespace fs = std::filesystem;

constexpr const char* kScene = "[scene]\nname = \"autosave\"\n";

void learn(World& w, double d) {
  BodyRepresentation body = w.pps().representation();
  body.parts().front().representation(0).add_sample(d, 0.0, true);
  w.set_representation(body);
}

TEST(AutosaveDirectoryTest, FollowsXdgDataHomeThenHome) {
  EXPECT_EQ(autosave_directory("/data", "/home/u"), fs::path("/data/periskin"));
  EXPECT_EQ(autosave_directory(nullptr, "/home/u"), fs::path("/home/u/.local/share/periskin"));
  EXPECT_EQ(autosave_directory("", "/home/u"), fs::path("/home/u/.local/share/periskin"));
  EXPECT_EQ(autosave_directory("relative/dir", "/home/u"),
            fs::path("/home/u/.local/share/periskin"));
  EXPECT_TRUE(autosave_directory(nullptr, nullptr).empty());
  EXPECT_TRUE(autosave_directory("", "not/absolute").empty());
}

TEST(AutosaveFileTest, IsNamedAfterTheScene) {
  SceneDescription s;
  s.file = "/somewhere/scenes/gui-learning.toml";
  EXPECT_EQ(autosave_file("/d", s), fs::path("/d/gui-learning.pps"));
  s.file.clear();
  s.name = "My scene: v2/3";
  EXPECT_EQ(autosave_file("/d", s), fs::path("/d/My_scene__v2_3.pps"));
  s.name.clear();
  EXPECT_EQ(autosave_file("/d", s), fs::path("/d/untitled.pps"));
}

TEST(AutosaveTest, SavesAfterThePeriodOnlyWhenSomethingChanged) {
  testing::TempDir dir;
  AppState s = testing::app_state(kScene);
  Autosave a(dir / "scene.pps", *s.world, 0.0, 10.0);
  EXPECT_FALSE(a.available());
  EXPECT_FALSE(a.tick(*s.world, 20.0));  // nothing learned: nothing to save
  EXPECT_FALSE(a.available());
  learn(*s.world, 0.05);
  EXPECT_FALSE(a.tick(*s.world, 25.0));  // within the period of the last attempt
  EXPECT_TRUE(a.tick(*s.world, 30.5));
  EXPECT_TRUE(a.available());
  EXPECT_EQ(a.saves(), 1u);
  ASSERT_TRUE(a.last_save().has_value());
  EXPECT_DOUBLE_EQ(*a.last_save(), 30.5);
  EXPECT_FALSE(a.tick(*s.world, 45.0));  // unchanged since
  // What was written is the learned representation, complete and valid.
  EXPECT_EQ(load_representation(a.file()).total_samples(), 1u);
}

TEST(AutosaveTest, FlushSavesAtOnceWhenChanged) {
  testing::TempDir dir;
  AppState s = testing::app_state(kScene);
  Autosave a(dir / "scene.pps", *s.world, 0.0);
  EXPECT_FALSE(a.flush(*s.world, 1.0));
  learn(*s.world, 0.02);
  EXPECT_TRUE(a.flush(*s.world, 1.5));
  EXPECT_EQ(load_representation(a.file()).total_samples(), 1u);
  EXPECT_FALSE(a.flush(*s.world, 2.0));
}

// One session: learns `samples` samples and saves them on quit.
void session(const fs::path& file, int samples) {
  AppState s = testing::app_state(kScene);
  Autosave a(file, *s.world, 0.0);
  for (int k = 0; k < samples; ++k) learn(*s.world, 0.01 * (k + 1));
  ASSERT_TRUE(a.flush(*s.world, 1.0));
}

// Gives the file the write time of `seconds_ago`: the history is named by that date.
void age(const fs::path& file, int seconds_ago) {
  fs::last_write_time(file, fs::file_time_type::clock::now() - std::chrono::seconds(seconds_ago));
}

TEST(AutosaveTest, AnEarlierSessionsFileJoinsTheHistoryNotOverwritten) {
  testing::TempDir dir;
  const fs::path file = dir / "scene.pps";
  session(file, 3);
  AppState s = testing::app_state(kScene);
  Autosave a(file, *s.world, 0.0);
  EXPECT_TRUE(a.available());
  EXPECT_TRUE(a.history().empty());  // nothing set aside before the first save
  learn(*s.world, 0.1);
  ASSERT_TRUE(a.flush(*s.world, 1.0));
  EXPECT_EQ(load_representation(file).total_samples(), 1u);
  ASSERT_EQ(a.history().size(), 1u);
  EXPECT_EQ(load_representation(a.history()[0].file).total_samples(), 3u);
  // Named and dated by its last save: "scene.2026-12-18_09-15-02.pps", "2026-12-18 09:15:02".
  const std::string name = a.history()[0].file.filename().string();
  EXPECT_EQ(name.size(), std::string("scene.2026-12-18_09-15-02.pps").size()) << name;
  EXPECT_EQ(a.history()[0].date.size(), 19u);
  EXPECT_EQ(a.history()[0].date[10], ' ');
}

TEST(AutosaveTest, TheHistoryKeepsTheLastFiveSessionsNewestFirst) {
  testing::TempDir dir;
  const fs::path file = dir / "scene.pps";
  // Eight sessions, one more sample each, a minute apart; none restores the last.
  for (int k = 1; k <= 8; ++k) {
    session(file, k);
    age(file, 60 * (10 - k));
  }
  AppState s = testing::app_state(kScene);
  Autosave a(file, *s.world, 0.0);
  ASSERT_EQ(a.history().size(), kAutosaveHistory);
  for (std::size_t i = 0; i < a.history().size(); ++i) {
    // The newest older session (the 7th) first, the 3rd last: the 1st and 2nd are gone.
    EXPECT_EQ(load_representation(a.history()[i].file).total_samples(), 7u - i) << i;
    if (i > 0) {
      EXPECT_GT(a.history()[i - 1].date, a.history()[i].date);
    }
  }
  EXPECT_EQ(load_representation(file).total_samples(), 8u);  // the last session's own file
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir.path())) files += e.is_regular_file();
  EXPECT_EQ(files, 1 + static_cast<int>(kAutosaveHistory));
}

TEST(AutosaveTest, AnyGenerationOfTheHistoryCanBeRestored) {
  testing::TempDir dir;
  const fs::path file = dir / "scene.pps";
  for (int k = 1; k <= 3; ++k) {
    session(file, k);
    age(file, 60 * (5 - k));
  }
  AppState s = testing::app_state(kScene);
  Autosave a(file, *s.world, 0.0);
  ASSERT_EQ(a.history().size(), 2u);
  const std::string line = a.restore(*s.world, a.history()[1]);  // the first session
  EXPECT_NE(line.find(a.history()[1].date), std::string::npos) << line;
  EXPECT_EQ(s.world->pps().representation().total_samples(), 1u);
  EXPECT_FALSE(a.flush(*s.world, 2.0));  // nothing new: nothing written
  // Learning on from it sets the third session's file aside, as always.
  learn(*s.world, 0.15);
  ASSERT_TRUE(a.flush(*s.world, 3.0));
  EXPECT_EQ(load_representation(file).total_samples(), 2u);
  ASSERT_EQ(a.history().size(), 3u);
  EXPECT_EQ(load_representation(a.history()[0].file).total_samples(), 3u);
}

TEST(AutosaveTest, RestoreLoadsTheFileIntoTheWorld) {
  testing::TempDir dir;
  const fs::path file = dir / "scene.pps";
  {
    AppState old_session = testing::app_state(kScene);
    Autosave a(file, *old_session.world, 0.0);
    learn(*old_session.world, 0.01);
    learn(*old_session.world, 0.04);
    ASSERT_TRUE(a.flush(*old_session.world, 1.0));
  }
  AppState s = testing::app_state(kScene);
  Autosave a(file, *s.world, 0.0);
  const std::string line = a.restore(*s.world);
  EXPECT_NE(line.find("restored"), std::string::npos);
  EXPECT_EQ(s.world->pps().representation().total_samples(), 2u);
  EXPECT_FALSE(a.flush(*s.world, 2.0));                  // what was restored is saved already
  EXPECT_TRUE(a.history().empty());                      // and was adopted, not set aside
}

TEST(AutosaveTest, ABadAutosaveIsAnErrorAndTheWorldIsUntouched) {
  testing::TempDir dir;
  const fs::path file = dir / "scene.pps";
  write_file_atomic(file, "periskin_pps 1\npart l_forearm\nmodality 3D\n");
  AppState s = testing::app_state(kScene);
  learn(*s.world, 0.05);
  Autosave a(file, *s.world, 0.0);
  try {
    a.restore(*s.world);
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(file.string() + ":3"), std::string::npos) << e.what();
  }
  EXPECT_EQ(s.world->pps().representation().total_samples(), 1u);
}

TEST(AutosaveTest, AFailingWriteIsKeptAsAnErrorNotThrown) {
  testing::TempDir dir;
  write_file_atomic(dir / "blocker", "a file where a directory should be");
  AppState s = testing::app_state(kScene);
  Autosave a(dir / "blocker" / "scene.pps", *s.world, 0.0);
  learn(*s.world, 0.05);
  EXPECT_NO_THROW(EXPECT_FALSE(a.flush(*s.world, 1.0)));
  EXPECT_FALSE(a.last_error().empty());
  EXPECT_EQ(a.saves(), 0u);
}

}  // namespace
}  // namespace periskin::app
