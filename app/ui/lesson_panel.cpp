// The Lesson panel: where the student is in the path and in the lesson, the step's
// text and task, each clause of its check with the value it reads now and a check
// mark when it holds, and Back / Next / Restart (B, N, Ctrl+R: the whole flow works
// from the keyboard). Next waits for the check (Shift+N skips, for a teacher).
// Also the main menu bar: File (recent files), Lessons (the path), View (projector,
// recording).
#include <imgui.h>

#include <cstdio>

#include "app/ui/lesson_runner.h"
#include "app/ui/panels.h"
#include "app/ui/user_actions.h"
#include "core/error.h"

namespace periskin::app {

namespace {
const ImVec4 kTaskColour(0.55f, 0.80f, 1.0f, 1.0f);
const ImVec4 kDoneColour(0.45f, 0.90f, 0.50f, 1.0f);
const ImVec4 kWaitColour(0.80f, 0.80f, 0.80f, 1.0f);

// A check mark (or an empty box) one text line high, drawn rather than a glyph: the UI
// font holds Latin-1 only.
void check_box(bool on) {
  const float h = ImGui::GetTextLineHeight();
  const ImVec2 p = ImGui::GetCursorScreenPos();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImU32 col = on ? ImGui::GetColorU32(kDoneColour) : ImGui::GetColorU32(ImGuiCol_TextDisabled);
  dl->AddRect(p, ImVec2(p.x + h, p.y + h), col, 2.0f, 0, 1.5f);
  if (on) {
    const ImVec2 a(p.x + h * 0.20f, p.y + h * 0.55f), b(p.x + h * 0.42f, p.y + h * 0.78f),
        c(p.x + h * 0.82f, p.y + h * 0.22f);
    const ImVec2 pts[] = {a, b, c};
    dl->AddPolyline(pts, 3, col, 0, h * 0.16f);
  }
  ImGui::Dummy(ImVec2(h, h));
}
}  // namespace

void draw_lesson_panel(AppState& state, double now) {
  if (!begin_panel(PanelId::Lesson, "Lesson", &state.ui.lesson_panel)) return;
  if (!state.lesson) {
    ImGui::TextWrapped("No lesson is open. Choose one in the Lessons menu, or start one with "
                       "periskin lesson NAME.");
    ImGui::End();
    return;
  }
  LessonRunner& r = *state.lesson;
  const Lesson& lesson = r.lesson();
  const LessonStep& step = r.current();

  ImGui::Text("Lesson %zu of %zu: %s", r.path_index + 1, r.path_count, lesson.title.c_str());
  const float path = (static_cast<float>(r.path_done_before) +
                      static_cast<float>(r.done_count()) / static_cast<float>(r.steps())) /
                     static_cast<float>(r.path_count);
  char overlay[64];
  std::snprintf(overlay, sizeof overlay, "step %zu of %zu, %zu done", r.step() + 1, r.steps(),
                r.done_count());
  ImGui::ProgressBar(path, ImVec2(-1, 0), overlay);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("the path of %zu lessons", r.path_count);
  ImGui::Separator();

  ImGui::TextColored(kTaskColour, "%s", step.title.c_str());
  ImGui::TextWrapped("%s", step.text.c_str());
  ImGui::Spacing();
  ImGui::TextColored(kTaskColour, "Task");
  ImGui::SameLine();
  ImGui::TextWrapped("%s", step.task.c_str());

  const auto& clauses = step.check.clauses();
  const auto& results = r.clause_results();
  for (std::size_t i = 0; i < clauses.size() && i < results.size(); ++i) {
    check_box(results[i].holds);
    ImGui::SameLine();
    ImGui::TextColored(results[i].holds ? kDoneColour : kWaitColour, "%s", clauses[i].text.c_str());
    ImGui::SameLine();
    ImGui::TextDisabled("(now %s)", results[i].now.c_str());
  }
  if (r.check_holds()) {
    ImGui::TextColored(kDoneColour, r.step() + 1 < r.steps() ? "Done: N for the next step."
                                                            : "Lesson done: N for the next lesson.");
  }
  ImGui::Separator();
  ImGui::BeginDisabled(r.step() == 0);
  if (ImGui::Button("< Back (B)")) lesson_back(state, now);
  ImGui::EndDisabled();
  ImGui::SameLine();
  const bool can_next = r.check_holds() || r.done()[r.step()];
  ImGui::BeginDisabled(!can_next);
  if (ImGui::Button(r.step() + 1 < r.steps() ? "Next (N) >" : "Next lesson (N) >"))
    lesson_next(state, now, false);
  ImGui::EndDisabled();
  if (!can_next && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("do the task first (Shift+N skips the step)");
  ImGui::SameLine();
  if (ImGui::Button("Restart (Ctrl+R)")) lesson_restart(state, now);
  ImGui::End();
}

void lesson_next(AppState& state, double now, bool skip) {
  if (!state.lesson) return;
  LessonRunner& r = *state.lesson;
  if (r.step() + 1 >= r.steps()) {
    if (r.check_holds() || r.done()[r.step()] || skip) {
      try {
        if (!open_next_lesson(state, now)) state.message("the last lesson of the path is done", now);
      } catch (const Error& e) {
        state.message(e.what(), now, 10.0);
      }
    }
    return;
  }
  if (!r.next(state, now, skip)) state.message("do the task first (Shift+N skips the step)", now);
}

void lesson_back(AppState& state, double now) {
  if (state.lesson) state.lesson->back(state, now);
}

void lesson_restart(AppState& state, double now) {
  if (!state.lesson) return;
  const auto keep = state.lesson;  // restart replaces the AppState's World, not the lesson
  keep->restart(state, now);
  state.message("lesson restarted", now);
}

// ---- the menu bar -----------------------------------------------------------------------------
float menu_bar_height() {
  return ImGui::GetFrameHeight();
}

void draw_menu_bar(AppState& state, double now) {
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("Screenshot", "Ctrl+P")) state.screenshot_request = "periskin-screenshot.png";
    if (ImGui::BeginMenu("Recent", !state.recent_files.empty())) {
      for (const auto& f : state.recent_files)
        if (ImGui::MenuItem(f.c_str())) state.open_request = f;
      ImGui::EndMenu();
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) state.quit_request = true;
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Lessons")) {
    if (!state.lesson_catalog) state.lesson_catalog = std::make_shared<std::vector<LessonEntry>>(
                                   lesson_catalog(lessons_directory()));
    int i = 0;
    for (const LessonEntry& e : *state.lesson_catalog) {
      char label[160];
      std::snprintf(label, sizeof label, "%d. %s", ++i, e.title.c_str());
      char progress[32] = "";
      if (state.lesson_progress && e.steps > 0)
        std::snprintf(progress, sizeof progress, "%zu/%zu", state.lesson_progress->done(e.id),
                      e.steps);
      const bool current = state.lesson && state.lesson->lesson().id == e.id;
      if (ImGui::MenuItem(label, progress, current, e.error.empty())) {
        try {
          open_lesson(state, e.file, now);
        } catch (const Error& err) {
          state.message(err.what(), now, 10.0);
        }
      }
      if (!e.error.empty() && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
        ImGui::SetTooltip("%s", e.error.c_str());
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Lesson panel", nullptr, state.ui.lesson_panel))
      state.ui.lesson_panel = !state.ui.lesson_panel;
    if (ImGui::MenuItem("Restart the lesson", "Ctrl+R", false, state.lesson != nullptr))
      lesson_restart(state, now);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    if (ImGui::MenuItem("Projector mode", "F11", state.ui.projector))
      toggle_projector(state, now);
    if (ImGui::MenuItem("Panels", "Tab", state.ui.panels_visible))
      state.ui.panels_visible = !state.ui.panels_visible;
    if (ImGui::MenuItem("Connect panel", "Ctrl+K", state.ui.connect_panel)) {
      state.ui.connect_panel = !state.ui.connect_panel;
      if (state.ui.connect_panel) state.ui.panels_visible = true;
    }
    if (ImGui::MenuItem("Eyes panel", "Ctrl+E", state.ui.eyes_panel)) {
      state.ui.eyes_panel = !state.ui.eyes_panel;
      if (state.ui.eyes_panel) state.ui.panels_visible = true;
    }
    const auto mode = state.world->perception_mode();
    if (ImGui::MenuItem("Perceive through the eyes", "V", mode == PerceptionMode::Stereo,
                        mode.has_value()))
      toggle_perception_mode(state, now);
    if (ImGui::MenuItem("Help", "F1", state.ui.help)) state.ui.help = !state.ui.help;
    ImGui::EndMenu();
  }
  if (state.lesson) {
    ImGui::Separator();
    ImGui::TextDisabled("%s: step %zu of %zu", state.lesson->lesson().title.c_str(),
                        state.lesson->step() + 1, state.lesson->steps());
  }
  ImGui::EndMainMenuBar();
}

}  // namespace periskin::app
