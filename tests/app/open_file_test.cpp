// Files dropped on the window or picked from File > Recent: a scene replaces the World,
// a lesson opens, a .pps or an .ini replaces the representation, anything else is
// refused with a message; the recent files are kept per user, newest first.
#include "app/ui/open_file.h"

#include <gtest/gtest.h>

#include "app/ui/app_state.h"
#include "app/ui/lesson_runner.h"
#include "app/ui/representation_files.h"
#include "core/file_io.h"
#include "core/resources.h"
#include "support/test_support.h"

namespace periskin::app {
namespace {

TEST(OpenFile, ScenesLessonsRepresentationsAndTheRecentList) {
  testing::TempDir dir;
  AppState s = AppState::from_scene(SceneDescription{});
  s.recent = std::make_shared<RecentFiles>(dir / "config" / "recent-files.txt");
  s.ui.projector = true;

  const auto scene = resource_file("scenes", "gui-learning.toml");
  ASSERT_TRUE(open_file(s, scene, 0)) << s.ui.status;
  EXPECT_EQ(s.scene.file, scene);
  EXPECT_TRUE(s.ui.projector) << "the UI's own choices stay";

  const auto lesson = resource_file("scenes", "lessons") / "02-receptive-fields.toml";
  ASSERT_TRUE(open_file(s, lesson, 0)) << s.ui.status;
  ASSERT_TRUE(s.lesson);
  EXPECT_EQ(s.lesson->lesson().id, "02-receptive-fields");

  // A representation with counts, saved and dropped back on a fresh World.
  s.world->step_for(0.01);
  ASSERT_EQ(save_representation_file(*s.world, dir / "r.pps").find("saved"), 0u);
  ASSERT_TRUE(open_file(s, dir / "r.pps", 0)) << s.ui.status;
  EXPECT_NE(s.ui.status.find("loaded"), std::string::npos) << s.ui.status;
  ASSERT_EQ(export_ini_representation(*s.world, dir / "r.ini").find("exported"), 0u);
  ASSERT_TRUE(open_file(s, dir / "r.ini", 0)) << s.ui.status;

  EXPECT_FALSE(open_file(s, dir / "notes.txt", 0));
  EXPECT_NE(s.ui.status.find("cannot open notes.txt"), std::string::npos);
  write_file_atomic(dir / "bad.toml", "[scene]\nseed = \"x\"\n");
  EXPECT_FALSE(open_file(s, dir / "bad.toml", 0));
  EXPECT_NE(s.ui.status.find("bad.toml:2"), std::string::npos) << s.ui.status;

  // Newest first, each once, kept in the user's file.
  auto n = [](const std::filesystem::path& p) {
    return std::filesystem::absolute(p).lexically_normal().string();
  };
  const std::vector<std::string> expected = {n(dir / "r.ini"), n(dir / "r.pps"), n(lesson),
                                             n(scene)};
  EXPECT_EQ(s.recent_files, expected);
  RecentFiles again(dir / "config" / "recent-files.txt");
  again.load();
  EXPECT_EQ(again.files(), expected);
  for (int i = 0; i < 12; ++i) again.add(scene);
  EXPECT_EQ(again.files().front(), n(scene));
  EXPECT_EQ(again.files().size(), expected.size());
}

TEST(OpenFile, TheRecentListLivesInTheUsersConfig) {
  EXPECT_EQ(RecentFiles::default_file("/x/config", "/home/u"),
            std::filesystem::path("/x/config/periskin/recent-files.txt"));
  EXPECT_EQ(RecentFiles::default_file(nullptr, "/home/u"),
            std::filesystem::path("/home/u/.config/periskin/recent-files.txt"));
  EXPECT_TRUE(RecentFiles::default_file("relative", nullptr).empty());
}

}  // namespace
}  // namespace periskin::app
