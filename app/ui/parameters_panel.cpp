// The Parameters panel, all live: threshold, sigma, normalisation, receptive field,
// which taxels have one, which contacts teach, buffers, sampling; the bins (modality,
// ranges, counts) ask first when the change would reset learned counts
// (SkinPps::changes_layout). Then the files: save, load and reset of representations
// (own format) and import/export of the original .ini files, and the autosave.
//
// [SECTION] Live parameters
// [SECTION] Bins (confirmed)
// [SECTION] Files and autosave
#include <imgui.h>

#include <cstdio>

#include "app/ui/autosave.h"
#include "app/ui/panels.h"
#include "app/ui/representation_files.h"
#include "app/ui/row_label.h"
#include "app/ui/user_actions.h"
#include "core/error.h"

namespace periskin::app {

namespace {
constexpr RowLabelStyle kLabels{128.0f, false, true};

void label(const char* text) {
  row_label(text, kLabels);
}

// What the control above does, and which choice the paper/2015 code made.
void tooltip(const char* text) {
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text);
}

// ---- [SECTION] Live parameters -----------------------------------------------------------------
// Which taxels have a field and which contacts teach ([pps] fields, contacts).
void learning_rules(AppState& state, PpsParams& p, bool& changed, double now) {
  int fields = p.fields == TaxelFields::Virtual ? 0 : 1;
  label("fields");
  if (ImGui::Combo("##fields", &fields, "virtual taxels (paper)\0every taxel\0")) {
    p.fields = fields == 0 ? TaxelFields::Virtual : TaxelFields::EveryTaxel;
    changed = true;
  }
  tooltip(
      "Which taxels have a receptive field ([pps] fields). Virtual, the paper's and\n"
      "the 2015 code's (the default): the triangle centres only, a module's taxels\n"
      "show its centre's activation. Every taxel: each at its own pose, reading its\n"
      "virtual taxel's representation (closes the gaps between narrow fields).");
  int contacts = state.world->pps().contact_rule() == ContactRule::Represented ? 0 : 1;
  label("contacts");
  if (ImGui::Combo("##contacts", &contacts, "represented (2015)\0whole part (paper)\0"))
    set_contact_rule(state, contacts == 0 ? ContactRule::Represented : ContactRule::AnyOnPart, now);
  tooltip(
      "Which contacts teach ([pps] contacts). Represented, the 2015 code's (the\n"
      "default): those that press a taxel mapped to a module (\"the fingers will not\n"
      "be considered\"). Whole part, as the paper words it: every contact\n"
      "on the part, the represented taxels it did not press learn negatives.");
}

void live_parameters(AppState& state, double now) {
  PpsParams& p = state.ui.parameters.edited;
  bool changed = false;
  float v = static_cast<float>(p.threshold);
  label("threshold");
  if (ImGui::SliderFloat("##threshold", &v, 0.0f, 0.99f, "%.2f")) p.threshold = v, changed = true;
  v = static_cast<float>(p.sigma_bins);
  label("sigma");
  if (ImGui::SliderFloat("##sigma", &v, 0.1f, 4.0f, "%.2f bin widths",
                         ImGuiSliderFlags_Logarithmic))
    p.sigma_bins = v, changed = true;
  int norm = p.normalisation == Normalisation::Probability ? 0 : 1;
  label("normalisation");
  if (ImGui::Combo("##norm", &norm, "probability (avg of f)\0peak at 1 (original)\0")) {
    p.normalisation = norm == 0 ? Normalisation::Probability : Normalisation::PeakOne;
    changed = true;
  }
  tooltip(
      "The 2015 code (the default): each curve divided by its own peak, so the\n"
      "threshold is a fraction of it. Probability: the smoothed frequency of contact.");
  int preset = static_cast<int>(p.rf.preset);
  label("receptive field");
  if (ImGui::Combo("##rf", &preset, "original (2015, 50 deg)\0later (square, 14 cm)\0custom\0")) {
    p.rf.preset = static_cast<RfPreset>(preset);
    changed = true;
  }
  tooltip(
      "Original, the 2015 code's (the default): a 50 deg cone, 7 cm wide at the skin.\n"
      "Later: the later code's square sector, 14 cm wide. Both reach as far as the\n"
      "D range. Custom: the cone of the sliders below.");
  if (p.rf.preset == RfPreset::Custom) {
    v = static_cast<float>(rad2deg(p.rf.half_angle));
    label("RF half angle");
    if (ImGui::SliderFloat("##angle", &v, 5.0f, 85.0f, "%.0f deg"))
      p.rf.half_angle = deg2rad(v), changed = true;
    v = static_cast<float>(p.rf.extent * 100);
    label("RF extent");
    if (ImGui::SliderFloat("##extent", &v, 2.0f, 60.0f, "%.0f cm"))
      p.rf.extent = v / 100.0, changed = true;
  } else {
    ImGui::TextDisabled("reaches %.0f cm, as the D range", p.d_max * 100);
  }
  // Not in a lesson: its steps teach the paper's rules, and its panels fit a 1280 x 720 display.
  if (!state.lesson) {
    next_section_open(state.ui, "parameters.rules", true);
    if (ImGui::CollapsingHeader("Learning rules")) learning_rules(state, p, changed, now);
  }
  v = static_cast<float>(p.buffer_length);
  label("buffer length");
  if (ImGui::SliderFloat("##buffer", &v, 0.2f, 10.0f, "%.1f s"))
    p.buffer_length = v, changed = true;
  v = static_cast<float>(p.sample_step * 1000);
  label("sampling step");
  if (ImGui::SliderFloat("##step", &v, 5.0f, 500.0f, "%.0f ms", ImGuiSliderFlags_Logarithmic))
    p.sample_step = v / 1000.0, changed = true;
  if (changed && !state.ui.parameters.layout_pending) apply_live_parameters(state, p, now);
}

// ---- [SECTION] Bins (confirmed) ----------------------------------------------------------------
void bin_parameters(AppState& state, double now) {
  PpsParams& p = state.ui.parameters.edited;
  int modality = p.modality == Modality::D1 ? 0 : 1;
  label("modality");
  bool done = false;
  bool clicked = ImGui::RadioButton("1D: D", &modality, 0);
  ImGui::SameLine();
  clicked |= ImGui::RadioButton("2D: D x TTC", &modality, 1);
  if (clicked && (modality == 1) != (p.modality == Modality::D2)) {
    // Each modality starts from its own default bins; RF, sigma, buffers stay.
    p = p.with_layout_of(modality == 0 ? PpsParams{} : PpsParams::two_dimensional());
    done = true;
  }
  float range[2] = {static_cast<float>(p.d_min * 100), static_cast<float>(p.d_max * 100)};
  label("D range");
  if (ImGui::DragFloat2("##drange", range, 0.5f, -50.0f, 100.0f, "%.0f cm")) {
    p.d_min = std::min(range[0], range[1] - 1.0f) / 100.0;
    p.d_max = range[1] / 100.0;
  }
  done |= ImGui::IsItemDeactivatedAfterEdit();
  label("D bins");
  ImGui::DragInt("##dbins", &p.d_bins, 0.2f, 2, 200);
  done |= ImGui::IsItemDeactivatedAfterEdit();
  if (p.modality == Modality::D2) {
    float trange[2] = {static_cast<float>(p.ttc_min), static_cast<float>(p.ttc_max)};
    label("TTC range");
    if (ImGui::DragFloat2("##trange", trange, 0.02f, 0.0f, 10.0f, "%.2f s")) {
      p.ttc_min = std::max(0.0f, std::min(trange[0], trange[1] - 0.05f));
      p.ttc_max = trange[1];
    }
    done |= ImGui::IsItemDeactivatedAfterEdit();
    label("TTC bins");
    ImGui::DragInt("##tbins", &p.ttc_bins, 0.2f, 1, 100);
    done |= ImGui::IsItemDeactivatedAfterEdit();
  }
  if (done) propose_bins(state, now);
  ParameterControls& pc = state.ui.parameters;
  if (pc.layout_pending && !pc.ask_layout) {
    // The question stays open until answered here or in the modal.
    if (ImGui::Button("Apply the new bins...")) pc.ask_layout = true;
    ImGui::SameLine();
    if (ImGui::Button("Keep the old ones")) cancel_bins(state);
  }
}

void layout_modal(AppState& state, double now) {
  ParameterControls& pc = state.ui.parameters;
  if (pc.ask_layout) {
    ImGui::OpenPopup("Reset the learned counts?");
    pc.ask_layout = false;
  }
  ImGui::SetNextWindowPos(ImGui::GetMainViewport()->GetCenter(), ImGuiCond_Appearing,
                          ImVec2(0.5f, 0.5f));
  if (!ImGui::BeginPopupModal("Reset the learned counts?", nullptr,
                              ImGuiWindowFlags_AlwaysAutoResize))
    return;
  const PpsParams& cur = state.world->pps().params();
  ImGui::Text("The new bins (%s, %d x %d) cannot keep the %llu samples learned so far",
              std::string(to_string(pc.edited.modality)).c_str(), pc.edited.d_bins,
              pc.edited.ttc_bins_used(),
              static_cast<unsigned long long>(state.world->pps().representation().total_samples()));
  ImGui::Text("in the old ones (%s, %d x %d): every count is reset.",
              std::string(to_string(cur.modality)).c_str(), cur.d_bins, cur.ttc_bins_used());
  ImGui::TextDisabled("Save the representation first to keep them (Parameters > Files).");
  if (ImGui::Button("Reset the counts and apply")) {
    confirm_bins(state, now);
    ImGui::CloseCurrentPopup();
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel")) {
    cancel_bins(state);
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

void reset_modal(AppState& state, double now) {
  ParameterControls& pc = state.ui.parameters;
  if (pc.ask_reset) {
    ImGui::OpenPopup("Forget what was learned?");
    pc.ask_reset = false;
  }
  ImGui::SetNextWindowPos(ImGui::GetMainViewport()->GetCenter(), ImGuiCond_Appearing,
                          ImVec2(0.5f, 0.5f));
  if (!ImGui::BeginPopupModal("Forget what was learned?", nullptr,
                              ImGuiWindowFlags_AlwaysAutoResize))
    return;
  ImGui::Text("Every count of every taxel (%llu samples) goes back to zero.",
              static_cast<unsigned long long>(state.world->pps().representation().total_samples()));
  if (ImGui::Button("Reset the counts")) {
    reset_counts(state, now);
    ImGui::CloseCurrentPopup();
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

// ---- [SECTION] Files and autosave --------------------------------------------------------------
template <class Action>
void file_action(AppState& state, double now, Action action) {
  try {
    state.message(action(), now, 6.0);
    state.ui.parameters.edited = state.world->pps().params();
    state.ui.parameters.layout_pending = false;
  } catch (const Error& e) {
    state.message(e.what(), now, 12.0);  // the representation is untouched
  }
}

void files(AppState& state, double now) {
  ParameterControls& pc = state.ui.parameters;
  World& world = *state.world;
  ImGui::SetNextItemWidth(-1);
  ImGui::InputTextWithHint("##pps", "learned.pps", pc.representation_file,
                           sizeof pc.representation_file);
  if (ImGui::Button("Save"))
    file_action(state, now,
                [&] { return save_representation_file(world, pc.representation_file); });
  ImGui::SameLine();
  if (ImGui::Button("Load"))
    file_action(state, now, [&] {
      note_unrecorded(state, "a representation file");
      return load_representation_file(world, pc.representation_file);
    });
  ImGui::SameLine();
  if (ImGui::Button("Reset the counts...")) pc.ask_reset = true;
  ImGui::SetNextItemWidth(-1);
  ImGui::InputTextWithHint("##ini", "taxels1D_learned.ini", pc.ini_file, sizeof pc.ini_file);
  if (ImGui::Button("Import .ini"))
    file_action(state, now, [&] {
      note_unrecorded(state, "a representation file");
      return import_ini_representation(world, pc.ini_file);
    });
  ImGui::SameLine();
  if (ImGui::Button("Export .ini"))
    file_action(state, now, [&] { return export_ini_representation(world, pc.ini_file); });
  ImGui::SameLine();
  ImGui::TextDisabled("(original format)");

  if (!state.autosave) {
    ImGui::TextDisabled("Autosave: off (headless or --no-autosave)");
    return;
  }
  Autosave& a = *state.autosave;
  ImGui::TextDisabled("Autosave every %.0f s:", a.period());
  ImGui::SameLine();
  if (a.last_save())
    ImGui::TextDisabled("saved %.0f s ago", now - *a.last_save());
  else
    ImGui::TextDisabled("nothing new yet");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", a.file().c_str());
  if (!a.last_error().empty())
    ImGui::TextColored(ImVec4(1, 0.5f, 0.4f, 1), "%s", a.last_error().c_str());
  ImGui::BeginDisabled(!a.available());
  if (ImGui::Button("Restore the autosave"))
    file_action(state, now, [&] {
      note_unrecorded(state, "the autosave");
      return a.restore(world);
    });
  ImGui::EndDisabled();
  if (a.history().empty()) return;
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-1);
  if (ImGui::BeginCombo("##history", "or an older one...")) {
    for (const AutosaveGeneration& g : a.history()) {
      if (ImGui::Selectable(g.date.c_str()))
        file_action(state, now, [&] {
          note_unrecorded(state, "the autosave");
          return a.restore(world, g);
        });
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", g.file.c_str());
    }
    ImGui::EndCombo();
  }
}
}  // namespace

void draw_parameters_panel(AppState& state, double now) {
  if (!begin_panel(PanelId::Parameters, "Parameters", &state.ui.parameters_panel)) return;
  ParameterControls& pc = state.ui.parameters;
  // The panel shows the World's parameters unless a change of bins awaits confirmation.
  if (!pc.layout_pending) pc.edited = state.world->pps().params();
  live_parameters(state, now);
  ImGui::Separator();
  bin_parameters(state, now);
  ImGui::Separator();
  // In a lesson the files start closed: its steps ask about the parameters above them.
  next_section_open(state.ui, "parameters.files", !state.lesson);
  if (ImGui::CollapsingHeader("Files")) files(state, now);
  ImGui::End();
}

void draw_parameter_modals(AppState& state, double now) {
  layout_modal(state, now);
  reset_modal(state, now);
}

}  // namespace periskin::app
