// The window layout kept per user: what it keeps (open panels, their rectangles,
// projector mode), what comes back on which scene and display, atomic writes, and
// malformed files reported at file:line:col with the defaults kept.
#include "app/ui/window_layout.h"

#include <gtest/gtest.h>
#include <imgui_internal.h>  // FindWindowByName: where a frame drew a panel

#include "app/ui/app_state.h"
#include "app/ui/panels.h"
#include "app_test_support.h"
#include "core/file_io.h"
#include "core/resources.h"
#include "support/test_support.h"

namespace periskin::app {
namespace {

void draw_frames(AppState& s, testing::ImGuiFrames& f, int n = 2) {
  for (int i = 0; i < n; ++i) f.frame([&] { draw_panels(s, 0.0); });
}

TEST(WindowLayout, FileFollowsXdgConfigHome) {
  EXPECT_EQ(window_layout_file("/x/cfg", "/home/u"), "/x/cfg/periskin/window-layout.txt");
  EXPECT_EQ(window_layout_file(nullptr, "/home/u"), "/home/u/.config/periskin/window-layout.txt");
  EXPECT_EQ(window_layout_file("relative", "/home/u"),
            "/home/u/.config/periskin/window-layout.txt");
  EXPECT_TRUE(window_layout_file(nullptr, nullptr).empty());
}

TEST(WindowLayout, RoundTripsThroughItsFile) {
  WindowLayout l;
  l.scene = "/some where/gui-learning.toml";
  l.display = ImVec2(1280, 720);
  l.projector = true;
  l.open[static_cast<std::size_t>(PanelId::Inspector)] = true;
  l.rects[static_cast<std::size_t>(PanelId::Inspector)] =
      PanelRect{ImVec2(500, -20), ImVec2(330, 300)};
  l.open[static_cast<std::size_t>(PanelId::Robot)] = true;  // open, no rectangle
  const WindowLayout r = parse_window_layout(format_window_layout(l), "layout.txt");
  EXPECT_EQ(r.scene, l.scene);
  EXPECT_EQ(r.display.x, 1280);
  EXPECT_EQ(r.display.y, 720);
  EXPECT_TRUE(r.projector);
  EXPECT_EQ(r.open, l.open);
  const auto& rect = r.rects[static_cast<std::size_t>(PanelId::Inspector)];
  ASSERT_TRUE(rect);
  EXPECT_EQ(rect->pos.x, 500);
  EXPECT_EQ(rect->pos.y, -20);
  EXPECT_EQ(rect->size.x, 330);
  EXPECT_FALSE(r.rects[static_cast<std::size_t>(PanelId::Robot)]);
}

TEST(WindowLayout, MalformedFilesAreLocatedAndKeepTheDefaults) {
  const std::string head = "periskin_window_layout 1\n";
  const struct {
    std::string text;
    std::string where;  // "line:col"
    std::string what;
  } cases[] = {
      {"", "", "empty"},
      {"display 1 2\n", ":1:1", "expected 'periskin_window_layout 1' first"},
      {"periskin_window_layout 7\n", ":1:", "7"},
      {head + "panel dock 1 2 3 4\n", ":2:7", "unknown panel 'dock'"},
      {head + "panel robot 1 2 3\n", ":2:1", "x y width height"},
      {head + "panel robot\npanel robot\n", ":3:7", "given twice"},
      {head + "panel skin 1 2 0 10\n", ":2:", "panel"},
      {head + "panel skin 1 2 99999999 10\n", ":2:", "panel"},
      {head + "display 1280\n", ":2:1", "display"},
      {head + "display 1280 720\ndisplay 1280 720\n", ":3:1", "twice"},
      {head + "projector maybe\n", ":2:11", "expected on or off"},
      {head + "scene unquoted\n", ":2:7", "quoted"},
      {head + "colour red\n", ":2:1", "unknown key"},
  };
  testing::TempDir dir;
  for (const auto& c : cases) {
    SCOPED_TRACE(c.text);
    const auto file = dir / "window-layout.txt";
    write_file_atomic(file, c.text);
    std::string warning;
    EXPECT_FALSE(read_window_layout(file, warning));
    EXPECT_NE(warning.find(file.string() + c.where), std::string::npos) << warning;
    EXPECT_NE(warning.find(c.what), std::string::npos) << warning;
    EXPECT_NE(warning.find("default layout"), std::string::npos) << warning;
  }
  std::string warning;
  EXPECT_FALSE(read_window_layout(dir / "none.txt", warning));
  EXPECT_EQ(warning, "") << "no file: no warning";
  write_file_atomic(dir / "binary.txt", std::string("\0\xff\x01(((", 6));
  EXPECT_FALSE(read_window_layout(dir / "binary.txt", warning));
  EXPECT_FALSE(warning.empty());
}

// The user moves a panel, opens another and turns projector mode on; the window closes
// (the layout saved) and opens again on the same scene: all of it is back. On another
// scene only projector mode is; on another display the panels take their places.
TEST(WindowLayout, WhatTheUserLeftComesBack) {
  testing::TempDir dir;
  const auto file = dir / "periskin" / "window-layout.txt";
  const auto scene = resource_file("scenes", "gui-learning.toml");
  testing::ImGuiFrames frames;  // 1280 x 720
  AppState a = AppState::load(scene);
  ASSERT_TRUE(a.ui.plots_panel && !a.ui.skin_panel);
  a.ui.plots_panel = false;  // closes one, opens another
  a.ui.skin_panel = true;
  a.ui.projector = true;
  draw_frames(a, frames);
  ImGuiWindow* skin = ImGui::FindWindowByName("Skin");
  ASSERT_TRUE(skin);
  ImGui::SetWindowPos(skin, ImVec2(400, 200));  // what a drag by the title bar does
  ImGui::SetWindowSize(skin, ImVec2(380, 260));
  draw_frames(a, frames);
  ASSERT_EQ(save_window_layout(file, current_window_layout(a)), "");
  EXPECT_EQ(read_text_file(file).find("periskin_window_layout 1\n"), 0u);
  for (const auto& e : std::filesystem::directory_iterator(file.parent_path()))
    EXPECT_EQ(e.path().filename(), "window-layout.txt") << "no temporary file left";

  std::string warning;
  const auto saved = read_window_layout(file, warning);
  ASSERT_TRUE(saved) << warning;
  AppState b = AppState::load(scene);
  restore_window_layout(b, *saved);
  EXPECT_TRUE(b.ui.projector);
  EXPECT_FALSE(b.ui.plots_panel);
  EXPECT_TRUE(b.ui.skin_panel);
  EXPECT_TRUE(b.ui.inspector_panel);
  testing::ImGuiFrames again;
  draw_frames(b, again);
  skin = ImGui::FindWindowByName("Skin");
  ASSERT_TRUE(skin);
  EXPECT_EQ(skin->Pos.x, 400);
  EXPECT_EQ(skin->Pos.y, 200);
  EXPECT_EQ(skin->Size.x, 380);
  EXPECT_EQ(skin->Size.y, 260);

  AppState other = AppState::load(resource_file("scenes", "gui-controls.toml"));
  ASSERT_FALSE(other.ui.skin_panel);
  restore_window_layout(other, *saved);
  EXPECT_TRUE(other.ui.projector) << "projector mode comes back on any scene";
  EXPECT_FALSE(other.ui.skin_panel) << "another scene opens its own panels";
  EXPECT_TRUE(other.ui.objects_panel);

  WindowLayout elsewhere = *saved;
  elsewhere.display = ImVec2(1920, 1080);
  AppState c = AppState::load(scene);
  restore_window_layout(c, elsewhere);
  testing::ImGuiFrames third;
  draw_frames(c, third);
  skin = ImGui::FindWindowByName("Skin");
  ASSERT_TRUE(skin);
  EXPECT_NE(skin->Pos.x, 400) << "a layout of another display size gives the default places";
}

}  // namespace
}  // namespace periskin::app
