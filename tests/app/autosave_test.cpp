// The autosave: where it lives, when it writes (period, only on change, on
// flush), what it keeps of an earlier session, restoring it, and failures that
// never stop the app. Every file lives in a TempDir: the user's home is never read.
#include "app/ui/autosave.h"

#include <gtest/gtest.h>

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

TEST(AutosaveTest, AnEarlierSessionsFileIsKeptAsPreviousNotOverwritten) {
  testing::TempDir dir;
  const fs::path file = dir / "scene.pps";
  {
    AppState old_session = testing::app_state(kScene);
    Autosave a(file, *old_session.world, 0.0);
    for (double d : {0.01, 0.02, 0.03}) learn(*old_session.world, d);
    ASSERT_TRUE(a.flush(*old_session.world, 1.0));
  }
  AppState s = testing::app_state(kScene);
  Autosave a(file, *s.world, 0.0);
  EXPECT_TRUE(a.available());
  learn(*s.world, 0.1);
  ASSERT_TRUE(a.flush(*s.world, 1.0));
  EXPECT_EQ(load_representation(file).total_samples(), 1u);
  EXPECT_EQ(load_representation(dir / "scene.previous.pps").total_samples(), 3u);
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
  EXPECT_FALSE(fs::exists(dir / "scene.previous.pps"));  // and was adopted, not set aside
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
