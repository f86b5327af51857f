// The AppState a scene opens: its panels (the app owns their names and reports an
// unknown one at its place in the scene), the quirks of the files it read.
#include "app/ui/app_state.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "app_test_support.h"
#include "core/error.h"

namespace periskin::app {
namespace {

TEST(AppStateTest, TheScenesPanelsAreOpenAndTheOthersClosed) {
  const AppState s = testing::app_state("[view]\npanels = [\"inspector\", \"controller\"]\n");
  EXPECT_TRUE(s.ui.inspector_panel);
  EXPECT_TRUE(s.ui.controller_panel);
  EXPECT_FALSE(s.ui.robot_panel);
  EXPECT_FALSE(s.ui.skin_panel);
  EXPECT_FALSE(s.ui.help);
  const AppState d = testing::app_state("");
  EXPECT_TRUE(d.ui.robot_panel && d.ui.skin_panel && d.ui.view_panel);  // the default three
}

TEST(AppStateTest, AnUnknownPanelIsAnErrorAtItsPlaceInTheScene) {
  try {
    testing::app_state("[view]\npanels = [\"skin\", \"robots\"]\n");
    FAIL() << "accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.where().file, "test-scene.toml");
    EXPECT_EQ(e.where().line, 2);
    EXPECT_EQ(e.where().column, 19);
    EXPECT_EQ(e.where().field, "view.panels[1]");
    EXPECT_NE(e.message().find("unknown panel 'robots'"), std::string::npos) << e.what();
    EXPECT_NE(e.message().find("parameters"), std::string::npos);  // lists the known ones
  }
}

TEST(AppStateTest, AnUnknownSectionIsAnErrorAtItsPlaceInTheScene) {
  const AppState s = testing::app_state("[view]\ncollapsed = [\"skin.taxel\"]\n");
  EXPECT_EQ(s.ui.collapsed_sections, std::set<std::string>{"skin.taxel"});
  try {
    testing::app_state("[view]\ncollapsed = [\"skin.parts\", \"skin.files\"]\n");
    FAIL() << "accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.where().line, 2);
    EXPECT_EQ(e.where().column, 28);
    EXPECT_EQ(e.where().field, "view.collapsed[1]");
    EXPECT_NE(e.message().find("unknown section 'skin.files'"), std::string::npos) << e.what();
    EXPECT_NE(e.message().find("parameters.files"), std::string::npos);  // lists the known ones
  }
}

TEST(AppStateTest, TheFirstWarningOfTheScenesFilesIsShown) {
  SceneDescription scene = parse_scene("", "w.toml", RobotModel::icub_v2());
  scene.warnings.push_back({"has 191 of the 192 slots", {"t.ini", 1, 0, "l_hand.slots"}});
  const AppState s = AppState::from_scene(scene);
  EXPECT_EQ(s.ui.status, "t.ini:1: l_hand.slots: has 191 of the 192 slots");
}

}  // namespace
}  // namespace periskin::app
