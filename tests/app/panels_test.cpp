// Every panel drawn in ImGui frames without GL, as a user would see them after a
// scripted run: in 1D and 2D, with objects, a shower, pinned taxels, no selection,
// a frozen plot; the bins confirmation opens as a modal and its answer is obeyed.
#include "app/ui/panels.h"

#include <gtest/gtest.h>
#include <imgui_internal.h>  // FindWindowByName: which windows a frame drew

#include <algorithm>
#include <chrono>
#include <filesystem>

#include "app/ui/autosave.h"
#include "app/ui/user_actions.h"
#include "app_test_support.h"
#include "core/file_io.h"
#include "core/resources.h"
#include "support/test_support.h"

namespace periskin::app {
namespace {

constexpr const char* kScene = R"(
[scene]
name = "panels"
seed = 3
[skin]
selected = ["l_forearm:291"]
receptive_fields = true
[view]
panels = ["simulation", "objects", "inspector", "plots", "parameters", "robot", "skin", "view", "help"]
[[showers]]
part = "l_forearm"
slot = 291
count = 5
[run]
log = ["l_forearm:291", "l_forearm:207"]
)";

void draw_some_frames(AppState& s, testing::ImGuiFrames& f, int n = 3) {
  for (int i = 0; i < n; ++i) f.frame([&] { draw_panels(s, 0.0); });
}

TEST(PanelsTest, EveryPanelDrawsDuringAShowerIn1DAnd2D) {
  testing::ImGuiFrames frames;
  AppState s = testing::app_state(kScene);
  s.world->step_for(3.0);
  ASSERT_FALSE(s.world->objects().empty());
  ASSERT_GT(s.world->probes().samples(0).size(), 10u);
  EXPECT_NO_FATAL_FAILURE(draw_some_frames(s, frames));
  // The layout of this frame put every panel somewhere: they all drew a window.
  for (const char* name : {"Simulation", "Objects", "Taxel inspector", "Live plots", "Parameters",
                           "Robot", "Skin", "View", "Help (F1)"}) {
    EXPECT_NE(ImGui::FindWindowByName(name), nullptr) << name;
  }
  s.world->set_pps_params(PpsParams::two_dimensional());
  s.ui.parameters.edited = s.world->pps().params();
  s.world->step_for(1.0);
  EXPECT_NO_FATAL_FAILURE(draw_some_frames(s, frames));
}

TEST(PanelsTest, NoSelectionNoPinsAndAFrozenPlotStillDraw) {
  testing::ImGuiFrames frames;
  AppState s = testing::app_state(kScene);
  s.view.selected.clear();
  s.world->probes().clear();
  draw_some_frames(s, frames);
  s.world->probes().add({SkinPartId::LeftForearm, 291});
  s.world->step_for(0.5);
  s.ui.plots.frozen = true;
  s.ui.plots.frozen_at = 0.2;
  s.world->step_for(0.5);
  EXPECT_NO_FATAL_FAILURE(draw_some_frames(s, frames));
  EXPECT_DOUBLE_EQ(s.ui.plots.frozen_at, 0.2);  // drawing does not move a frozen view
}

TEST(PanelsTest, TheBinsConfirmationIsAModalThatCancelKeepsTheCounts) {
  testing::ImGuiFrames frames;
  AppState s = testing::app_state(kScene);
  BodyRepresentation body = s.world->pps().representation();  // something learned
  body.parts().front().representation(0).add_sample(0.05, 0.0, true);
  s.world->set_representation(body);
  const auto learned = s.world->pps().representation().total_samples();
  ASSERT_GT(learned, 0u);
  s.ui.parameters.edited.d_bins = 8;
  ASSERT_EQ(propose_bins(s, 0.0), BinChange::NeedsConfirmation);
  draw_some_frames(s, frames, 2);
  bool open = false;
  frames.frame([&] {
    draw_panels(s, 0.0);
    open = ImGui::IsPopupOpen("Reset the learned counts?");  // begun at the top level
  });
  EXPECT_TRUE(open);
  EXPECT_EQ(s.world->pps().representation().total_samples(), learned);
  cancel_bins(s);
  draw_some_frames(s, frames, 2);
  EXPECT_EQ(s.world->pps().params().d_bins, 20);
  EXPECT_EQ(s.world->pps().representation().total_samples(), learned);
}

// ImGui 1.86 asserts when a window appears after a modal that is not yet active: the
// modals are begun last, so panels may open in any frame while one is up.
TEST(PanelsTest, PanelsOpenWhileTheConfirmationIsUp) {
  testing::ImGuiFrames frames;
  AppState s = testing::app_state("[scene]\nname = \"p\"\n[view]\npanels = [\"parameters\"]\n");
  BodyRepresentation body = s.world->pps().representation();
  body.parts().front().representation(0).add_sample(0.05, 0.0, true);
  s.world->set_representation(body);
  s.ui.parameters.edited.d_bins = 8;
  ASSERT_EQ(propose_bins(s, 0.0), BinChange::NeedsConfirmation);
  s.ui.inspector_panel = s.ui.plots_panel = true;  // first drawn in the modal's first frame
  draw_some_frames(s, frames, 1);
  s.ui.help = s.ui.simulation_panel = true;  // and while it is up
  EXPECT_NO_FATAL_FAILURE(draw_some_frames(s, frames, 2));
  bool open = false;
  frames.frame([&] {
    draw_panels(s, 0.0);
    open = ImGui::IsPopupOpen("Reset the learned counts?");
  });
  EXPECT_TRUE(open);
}

TEST(PanelsTest, OpeningAPanelLaysThePanelsOutAgain) {
  testing::ImGuiFrames frames;
  AppState s = testing::app_state("[scene]\nname = \"p\"\n[view]\npanels = [\"skin\"]\n");
  draw_some_frames(s, frames);
  ImGuiWindow* skin = ImGui::FindWindowByName("Skin");
  ASSERT_NE(skin, nullptr);
  const float skin_height = skin->Size.y;
  s.ui.inspector_panel = true;  // shares the right column with Skin now
  draw_some_frames(s, frames);
  EXPECT_LT(skin->Size.y, skin_height);
}

TEST(PanelsTest, TheParametersPanelOffersTheAutosaveHistory) {
  testing::TempDir dir;
  const std::filesystem::path file = dir / "panels.pps";
  for (int k = 0; k < 2; ++k) {  // two earlier sessions
    AppState old = testing::app_state(kScene);
    Autosave a(file, *old.world, 0.0);
    BodyRepresentation body = old.world->pps().representation();
    body.parts().front().representation(0).add_sample(0.01 * (k + 1), 0.0, true);
    old.world->set_representation(body);
    ASSERT_TRUE(a.flush(*old.world, 1.0));
    std::filesystem::last_write_time(
        file, std::filesystem::file_time_type::clock::now() - std::chrono::minutes(10 - k));
  }
  testing::ImGuiFrames frames;
  AppState s = testing::app_state(kScene);
  s.autosave = std::make_shared<Autosave>(file, *s.world, 0.0);
  ASSERT_EQ(s.autosave->history().size(), 1u);
  EXPECT_NO_FATAL_FAILURE(draw_some_frames(s, frames));
  EXPECT_NE(ImGui::FindWindowByName("Parameters"), nullptr);
}

}  // namespace
}  // namespace periskin::app

namespace periskin::app {
namespace {

// A click on a button drawn at `r` (min x, min y, max x, max y), as the mouse does it:
// pressed over it in one frame, released in the next.
void click(testing::ImGuiFrames& f, AppState& s, ImVec4 r) {
  ImGuiIO& io = ImGui::GetIO();
  io.MousePos = ImVec2((r.x + r.z) / 2, (r.y + r.w) / 2);
  f.frame([&] { draw_panels(s, 0.0); });
  io.MouseDown[0] = true;
  f.frame([&] { draw_panels(s, 0.0); });
  io.MouseDown[0] = false;
  f.frame([&] { draw_panels(s, 0.0); });
  io.MousePos = ImVec2(-FLT_MAX, -FLT_MAX);
  f.frame([&] { draw_panels(s, 0.0); });  // what a click asks for may happen a frame later
}

std::vector<std::string> files_in(const std::filesystem::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

std::size_t count_like(const std::vector<std::string>& files, const std::string& prefix,
                       const std::string& ext) {
  return static_cast<std::size_t>(std::count_if(files.begin(), files.end(), [&](const auto& f) {
    return f.rfind(prefix, 0) == 0 && f.size() > ext.size() &&
           f.compare(f.size() - ext.size(), ext.size(), ext) == 0;
  }));
}

// The Plots panel's and the inspector's Export buttons write a PNG and a CSV of each of
// their plots into the current directory, and say so in the status bar.
TEST(PanelsTest, ExportButtonsWritePngAndCsvOfEveryPlot) {
  testing::TempDir dir;
  const auto cwd = std::filesystem::current_path();
  std::filesystem::current_path(dir.path());
  testing::ImGuiFrames frames;
  AppState s = AppState::load(resource_file("scenes", "gui-learning.toml"));
  s.world->step_for(3.0);
  draw_some_frames(s, frames);
  ASSERT_GT(s.ui.plots.plots_export_button.z, s.ui.plots.plots_export_button.x);
  ASSERT_TRUE(files_in(dir.path()).empty());

  click(frames, s, s.ui.plots.plots_export_button);
  std::vector<std::string> files = files_in(dir.path());
  EXPECT_EQ(count_like(files, "periskin-plots-distance-", ".png"), 1u);
  EXPECT_EQ(count_like(files, "periskin-plots-distance-", ".csv"), 1u);
  EXPECT_EQ(count_like(files, "periskin-plots-activation-", ".png"), 1u);
  EXPECT_EQ(count_like(files, "periskin-plots-activation-", ".csv"), 1u);
  EXPECT_EQ(files.size(), 4u) << "one click, one export";
  EXPECT_NE(s.ui.status.find("exported 2 plots"), std::string::npos) << s.ui.status;

  click(frames, s, s.ui.plots.inspector_export_button);
  files = files_in(dir.path());
  const std::string inspector = "periskin-inspector-l_forearm-291-";
  EXPECT_EQ(count_like(files, inspector + "activation-", ".png"), 1u);
  EXPECT_EQ(count_like(files, inspector + "activation-", ".csv"), 1u);
  EXPECT_EQ(count_like(files, inspector + "counts-", ".png"), 1u);
  EXPECT_EQ(count_like(files, inspector + "counts-", ".csv"), 1u);
  for (const auto& f : files) {
    if (f.size() > 4 && f.compare(f.size() - 4, 4, ".csv") == 0) {
      EXPECT_EQ(read_text_file(dir / f).rfind("series,kind,x,y,y2\n", 0), 0u) << f;
    }
  }
  std::filesystem::current_path(cwd);
}

}  // namespace
}  // namespace periskin::app
