// Every panel drawn in ImGui frames without GL, as a user would see them after a
// scripted run: in 1D and 2D, with objects, a shower, pinned taxels, no selection,
// a frozen plot; the bins confirmation opens as a modal and its answer is obeyed.
#include "app/ui/panels.h"

#include <gtest/gtest.h>
#include <imgui_internal.h>  // FindWindowByName: which windows a frame drew

#include <algorithm>
#include <cfloat>
#include <chrono>
#include <filesystem>
#include <optional>
#include <set>

#include "app/ui/autosave.h"
#include "app/ui/imgui_setup.h"
#include "app/ui/lesson_runner.h"
#include "app/ui/representation_files.h"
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

// A taxel of the skin part `p` that reads its representation `k` (the last in slot order).
std::optional<int> slot_reading(const SkinPps& pps, std::size_t p, int k) {
  std::optional<int> slot;
  for (int sl : pps.taxel_slots(p))
    if (pps.part(p).representation_of_slot(sl) == k) slot = sl;
  return slot;
}

// Vertices of this colour drawn by the inspector (its window and its plots' child windows).
int inspector_vertices(ImU32 colour) {
  int n = 0;
  for (ImGuiWindow* w : ImGui::GetCurrentContext()->Windows) {
    if (!w->WasActive || std::string(w->Name).rfind("Taxel inspector", 0) != 0) continue;
    for (const ImDrawVert& v : w->DrawList->VtxBuffer) n += v.col == colour;
  }
  return n;
}

// The real robot's learned 1D files (../shared/data/pps-learned) in the inspector: every
// learned taxel, selected, draws its smoothed curve (the inspector's green).
TEST(PanelsTest, TheRealLearnedFilesRenderInTheInspector) {
  for (const char* name : {"pps-learned/taxels1D_learned_rightHandLeftForearm.ini",
                           "pps-learned/taxels1D_45cmRF_skinV2_perfect_all.ini"}) {
    PERISKIN_REQUIRE_SHARED(file, name);
    testing::ImGuiFrames frames;
    AppState s = testing::app_state("[scene]\nname = \"real\"\n[view]\npanels = [\"inspector\"]\n");
    try {
      import_ini_representation(*s.world, file);
    } catch (const Error& e) {
      ADD_FAILURE() << name << ": " << e.what();
      continue;
    }
    int learned = 0;
    const SkinPps& pps = s.world->pps();
    for (std::size_t p = 0; p < pps.part_count(); ++p)
      for (int k = 0; k < pps.part(p).size(); ++k) {
        if (pps.part(p).representation(k).total_samples() == 0) continue;
        const std::optional<int> slot = slot_reading(pps, p, k);
        if (!slot) continue;
        ++learned;
        select_taxel(s, {s.world->skin().parts()[p].id, *slot}, false, 0.0);
        draw_some_frames(s, frames, 2);
        EXPECT_GT(inspector_vertices(IM_COL32(70, 225, 100, 255)), 20)
            << name << " " << pps.part(p).name() << ":"
            << pps.part(p).ids()[static_cast<std::size_t>(k)];
      }
    EXPECT_GT(learned, 0) << name;
  }
}

// Distinct vertex colours the inspector drew (its window and its plots' child windows).
std::size_t inspector_colours() {
  std::set<ImU32> colours;
  for (ImGuiWindow* w : ImGui::GetCurrentContext()->Windows) {
    if (!w->WasActive || std::string(w->Name).rfind("Taxel inspector", 0) != 0) continue;
    for (const ImDrawVert& v : w->DrawList->VtxBuffer) colours.insert(v.col);
  }
  return colours.size();
}

// The real robot's learned 2D file in the inspector: every learned taxel, selected, draws
// its D x TTC heat map, many shades where an unlearned taxel's map is of one.
TEST(PanelsTest, TheRealLearned2DFileRendersItsHeatMapsInTheInspector) {
  PERISKIN_REQUIRE_SHARED(file, "pps-learned/taxels2D_learned_rightHandLeftForearm.ini");
  testing::ImGuiFrames frames;
  AppState s = testing::app_state("[scene]\nname = \"real\"\n[pps]\nmodality = \"2D\"\n"
                                  "[view]\npanels = [\"inspector\"]\n");
  import_ini_representation(*s.world, file);
  const SkinPps& pps = s.world->pps();
  // A taxel that learned nothing (the torso's): the baseline of the panel's own colours.
  const std::size_t torso = *s.world->part_index(SkinPartId::Torso);
  ASSERT_EQ(pps.part(torso).total_samples(), 0u);
  select_taxel(s, {SkinPartId::Torso, pps.taxel_slots(torso).front()}, false, 0.0);
  draw_some_frames(s, frames, 2);
  const std::size_t baseline = inspector_colours();
  int learned = 0;
  for (std::size_t p = 0; p < pps.part_count(); ++p)
    for (int k = 0; k < pps.part(p).size(); ++k) {
      if (pps.part(p).representation(k).total_samples() == 0) continue;
      ASSERT_EQ(pps.part(p).representation(k).modality(), Modality::D2);
      const std::optional<int> slot = slot_reading(pps, p, k);
      if (!slot) continue;
      ++learned;
      select_taxel(s, {s.world->skin().parts()[p].id, *slot}, false, 0.0);
      draw_some_frames(s, frames, 2);
      EXPECT_GT(inspector_colours(), baseline + 100)  // measured: 363-417 against 44
          << pps.part(p).name() << ":" << pps.part(p).ids()[static_cast<std::size_t>(k)];
    }
  EXPECT_EQ(learned, 13);  // the file's learned taxels (IniFormat counts them too)
}

// The inspector's header row, from its window's draw list: the Pin button's frame (the
// topmost of the button colour) and the disabled text ("virtual 207 (1D)") beside it. No
// glyph of that text lies under the button, and the button stays inside the panel.
// `button_top`: the button's top, from the window's (one line lower when it moved below).
void expect_header_uncovered(const std::string& what, float* button_top = nullptr) {
  const ImGuiWindow* w = ImGui::FindWindowByName("Taxel inspector");
  ASSERT_NE(w, nullptr) << what;
  const ImU32 button = ImGui::GetColorU32(ImGuiCol_Button);
  const ImU32 disabled = ImGui::GetColorU32(ImGuiCol_TextDisabled);
  float top = FLT_MAX;
  for (const ImDrawVert& v : w->DrawList->VtxBuffer)
    if (v.col == button) top = std::min(top, v.pos.y);
  ImVec2 lo(FLT_MAX, FLT_MAX), hi(-FLT_MAX, -FLT_MAX);
  for (const ImDrawVert& v : w->DrawList->VtxBuffer)
    if (v.col == button && v.pos.y < top + ImGui::GetFrameHeight()) {
      lo = ImVec2(std::min(lo.x, v.pos.x), std::min(lo.y, v.pos.y));
      hi = ImVec2(std::max(hi.x, v.pos.x), std::max(hi.y, v.pos.y));
    }
  ASSERT_LT(lo.x, hi.x) << what << ": no Pin button";
  if (button_top) *button_top = lo.y - w->Pos.y;
  EXPECT_LE(hi.x, w->Pos.x + w->Size.x) << what;
  int header = 0, covered = 0;
  for (const ImDrawVert& v : w->DrawList->VtxBuffer)
    if (v.col == disabled && v.pos.y < hi.y) {
      ++header;
      covered += v.pos.x > lo.x - 0.5f * ImGui::GetStyle().ItemSpacing.x && v.pos.x < hi.x &&
                 v.pos.y > lo.y;
    }
  EXPECT_GT(header, 20) << what << ": the header's text was not found";
  EXPECT_EQ(covered, 0) << what;
}

// The Pin button beside the inspector's header never covers it: pinned or not, for the
// shortest and the longest taxel names, at the default size and in projector mode.
TEST(PanelsTest, TheInspectorsPinButtonNeverCoversItsHeader) {
  for (const bool projector : {false, true}) {
    testing::ImGuiFrames frames(projector ? ImVec2(1920, 1080) : ImVec2(1280, 720));
    AppState s = testing::app_state("[scene]\nname = \"pin\"\n[view]\npanels = [\"inspector\"]\n");
    s.ui.projector = projector;
    apply_ui_mode(projector);
    // The longest name of all: the part with the longest name, its highest slot learned.
    TaxelRef longest{SkinPartId::LeftForearm, 0};
    std::size_t longest_chars = 0;
    for (const SkinPartId part : kAllSkinParts) {
      const auto index = s.world->part_index(part);
      if (!index) continue;
      for (int slot = 0; slot < 2000; ++slot)
        if (const TaxelRef t{part, slot};
            s.world->pps().part(*index).representation_of_slot(slot) >= 0 &&
            to_string(t).size() >= longest_chars) {
          longest = t;
          longest_chars = to_string(t).size();
        }
    }
    // Alone, and below the Skin panel (as in lesson 5), shorter, with a scroll bar.
    for (const bool below_skin : {false, true})
      for (const TaxelRef& t :
           {TaxelRef{SkinPartId::LeftForearm, 3}, TaxelRef{SkinPartId::LeftForearm, 207}, longest})
        for (const bool pinned : {false, true}) {
          s.ui.skin_panel = below_skin;
          s.view.selected = {t};
          s.world->probes().clear();
          if (pinned) s.world->probes().add(t);
          draw_some_frames(s, frames);
          expect_header_uncovered(to_string(t) + (pinned ? " pinned" : "") +
                                  (below_skin ? " below the Skin panel" : "") +
                                  (projector ? " in projector mode" : ""));
        }
    s.ui.skin_panel = false;
    // A panel the user narrowed: the button goes below the text, at the right.
    s.view.selected = {longest};
    s.world->probes().clear();
    float beside = 0, below = 0;
    draw_some_frames(s, frames);
    expect_header_uncovered(to_string(longest), &beside);
    frames.frame([&] {
      ImGui::SetWindowSize("Taxel inspector", ImVec2(projector ? 360.0f : 250.0f, 400.0f));
      draw_panels(s, 0.0);
    });
    draw_some_frames(s, frames);
    expect_header_uncovered(
        to_string(longest) + " narrowed" + (projector ? " in projector mode" : ""), &below);
    EXPECT_GT(below, beside + 0.5f * ImGui::GetTextLineHeight()) << "a line lower";
    const ImGuiWindow* w = ImGui::FindWindowByName("Taxel inspector");
    EXPECT_LT(w->Size.x, projector ? 400.0f : 300.0f) << "the panel kept its narrowed width";
  }
}

// What a class sees in each step of each lesson on a 1280x720 display (the step's panels
// opened, as Shift+N reaches it): no panel needs its scrollbar, every row shows whole (the
// lesson goldens show the first steps).
TEST(PanelsTest, EveryLessonStepFitsA1280x720Display) {
  int lessons = 0;
  for (const auto& entry : std::filesystem::directory_iterator(resource_file("scenes", "lessons"))) {
    if (entry.path().extension() != ".toml") continue;
    testing::ImGuiFrames frames;
    AppState s = AppState::from_scene(SceneDescription{});
    open_lesson(s, entry.path(), 0);
    ++lessons;
    for (std::size_t step = 1; step <= s.lesson->steps(); ++step) {
      draw_some_frames(s, frames);
      int panels = 0;
      for (const ImGuiWindow* w : GImGui->Windows) {
        // The panels: not their child regions (the event list scrolls), nor the menu and
        // status bars, which never scroll.
        if (!w->Active || (w->Flags & (ImGuiWindowFlags_ChildWindow | ImGuiWindowFlags_NoScrollbar)))
          continue;
        panels += w->Size.y > 100;
        EXPECT_LE(w->ScrollMax.y, 0.0f)
            << entry.path().filename() << ", step " << step << ": the panel " << w->Name
            << " scrolls (" << w->ContentSize.y << " px of content in " << w->Size.y << ")";
      }
      EXPECT_GE(panels, 1) << entry.path().filename() << ", step " << step;
      frames.frame([&] { lesson_next(s, 0.0, /*skip=*/true); });
    }
  }
  EXPECT_EQ(lessons, 7);
}

// Outside a lesson the inspector shares the right column with the Skin panel (as in
// learn-left-forearm and the stereo scenes: skin, inspector, plots), whose content is taller
// than its share: the inspector still gets the height at which its plots are legible, at
// the default window size and on a larger display (where the plots grow), and shows whole:
// no scrolling, the plots inside it above its last row. The Skin panel scrolls instead.
TEST(PanelsTest, OutsideALessonTheInspectorsPlotsStayLegible) {
  std::vector<float> activation_h;
  for (const ImVec2 display : {ImVec2(1280, 720), ImVec2(1920, 1080)}) {
    testing::ImGuiFrames frames(display);
    AppState s = testing::app_state(
        "[skin]\nselected = [\"l_forearm:207\"]\n[view]\npanels = [\"skin\", \"inspector\", "
        "\"plots\"]\n");
    ASSERT_FALSE(s.lesson);
    draw_some_frames(s, frames);
    const ImGuiWindow* w = ImGui::FindWindowByName("Taxel inspector");
    const ImGuiWindow* skin = ImGui::FindWindowByName("Skin");
    ASSERT_TRUE(w && skin);
    EXPECT_LE(w->ScrollMax.y, 0.0f) << display.x << ": " << w->ContentSize.y << " px of content in "
                                    << w->Size.y;
    const ImVec4 a = s.ui.plots.inspector_areas[0], c = s.ui.plots.inspector_areas[1];
    const ImVec4 exp = s.ui.plots.inspector_export_button;
    EXPECT_GE(a.w - a.y, 80.0f) << display.x;
    EXPECT_GE(c.w - c.y, 48.0f) << display.x;
    EXPECT_GT(a.y, w->Pos.y);
    EXPECT_LT(a.w, c.y);
    EXPECT_LT(c.w, exp.y);
    EXPECT_LE(exp.w, w->Pos.y + w->Size.y);
    if (display.x == 1280) {
      EXPECT_GT(skin->ScrollMax.y, 0.0f) << "precondition: the Skin panel wants more than its share";
    }
    activation_h.push_back(a.w - a.y);
  }
  EXPECT_GT(activation_h[1], activation_h[0] + 20) << "a larger display gives the plots more";
}

// A scene's [view] collapsed sections start closed: the Skin panel without its parts' table
// and the selected taxel's details is shorter by their rows.
TEST(PanelsTest, ASceneCollapsesTheSectionsItNames) {
  const auto skin_content = [](const std::string& view) {
    testing::ImGuiFrames frames;
    AppState s = testing::app_state("[skin]\nselected = [\"l_forearm:291\"]\n[view]\npanels = [\"skin\"]\n" + view);
    draw_some_frames(s, frames);
    const ImGuiWindow* w = ImGui::FindWindowByName("Skin");
    return w ? w->ContentSize.y / ImGui::GetFontSize() : 0.0f;  // in lines of text
  };
  const float open = skin_content("");
  const float folded = skin_content("collapsed = [\"skin.parts\", \"skin.taxel\"]\n");
  EXPECT_GT(open - folded, 7 + 8) << "7 parts and 8 rows of details";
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

