#include "app/ui/panel_layout.h"

#include <algorithm>
#include <vector>

namespace periskin::app {

namespace {
struct ColumnEntry {
  PanelId id;
  float share;  // of the column's height
};
constexpr ColumnEntry kLeft[] = {{PanelId::Lesson, 0.62f},     {PanelId::Connect, 0.9f},
                                 {PanelId::Simulation, 0.48f}, {PanelId::Objects, 0.52f},
                                 {PanelId::Controller, 1.3f},  {PanelId::Robot, 1.0f}};
constexpr ColumnEntry kRight[] = {{PanelId::Skin, 0.70f},
                                  {PanelId::Inspector, 0.64f},
                                  {PanelId::Parameters, 0.72f},
                                  {PanelId::View, 0.30f}};
constexpr float kPlotsShare = 0.44f;
constexpr float kEyesShare = 0.52f;

bool is_open(const OpenPanels& open, PanelId id) {
  return open[static_cast<std::size_t>(id)];
}

// Stacks the open panels of a column from the top; returns true when any is open.
bool stack(const std::vector<ColumnEntry>& column, const OpenPanels& open, float x, float width,
           float top, float avail, const PanelHeights* fit, const PanelHeights* least,
           PanelRects& out) {
  std::vector<ColumnEntry> shown;
  float total = 0;
  for (const ColumnEntry& e : column)
    if (is_open(open, e.id)) {
      shown.push_back(e);
      total += e.share;
    }
  // Each panel's slot: its share of the column (scaled down when the shares ask for more),
  // of which the next ones give a margin to the gap above them. A panel never gets less
  // than its least height (kMinPanelHeight, or more where `least` says so, scaled down
  // to what the column can give): the ones that would are held there and the others share
  // the rest. With `fit`, the panels of known content whose slot is more than it needs are
  // held at that height, and go first (below).
  constexpr float kMinPanelHeight = 40.0f;
  const auto want = [&](std::size_t i) {
    return fit ? (*fit)[static_cast<std::size_t>(shown[i].id)] : 0.0f;
  };
  const auto gap = [](std::size_t i) { return i == 0 ? 0.0f : kPanelMargin; };
  std::vector<float> lo(shown.size(), kMinPanelHeight);
  float lows = 0;
  for (std::size_t i = 0; i < shown.size(); ++i) {
    if (least) lo[i] = std::max(lo[i], (*least)[static_cast<std::size_t>(shown[i].id)]);
    lows += lo[i] + gap(i);
  }
  // A column whose shares ask for less than the display still holds its least heights.
  float column_h = (total > 1.0f ? 1.0f : total) * avail;
  column_h = std::min(avail, std::max(column_h, lows));
  std::vector<float> slot(shown.size());
  std::vector<bool> held(shown.size(), false);
  // With `fit`, the panels of known content take its height whenever that leaves the
  // panels that fill what they get (the Lesson, the inspector's plots) kMinFillHeight
  // each: in a lesson what a step asks about shows whole, before a least height.
  constexpr float kMinFillHeight = 240.0f;
  float fixed = 0, fills = 0;
  for (std::size_t i = 0; i < shown.size(); ++i) {
    if (want(i) > 0)
      fixed += std::max(want(i), kMinPanelHeight) + gap(i);
    else
      fixed += gap(i), ++fills;
  }
  if (fills > 0 && (column_h - fixed) / fills >= kMinFillHeight)
    for (std::size_t i = 0; i < shown.size(); ++i)
      if (want(i) > 0) {
        slot[i] = std::max(want(i), kMinPanelHeight) + gap(i);
        held[i] = true;
      }
  // The least heights of the others, what they ask for above kMinPanelHeight scaled down
  // to what is left when they ask for more.
  float left_h = column_h, above = 0, mins = 0;
  for (std::size_t i = 0; i < shown.size(); ++i)
    if (held[i]) {
      left_h -= slot[i];
    } else {
      left_h -= gap(i);
      above += lo[i] - kMinPanelHeight;
      mins += kMinPanelHeight;
    }
  if (mins + above > left_h && above > 0) {
    const float k = std::max(left_h - mins, 0.0f) / above;
    for (std::size_t i = 0; i < shown.size(); ++i)
      if (!held[i]) lo[i] = kMinPanelHeight + (lo[i] - kMinPanelHeight) * k;
  }
  for (bool changed = true; changed;) {
    changed = false;
    float free_h = column_h, free_share = 0;
    for (std::size_t i = 0; i < shown.size(); ++i)
      if (held[i])
        free_h -= slot[i];
      else
        free_share += shown[i].share;
    for (std::size_t i = 0; i < shown.size(); ++i) {
      if (held[i]) continue;
      slot[i] = free_share > 0 ? shown[i].share / free_share * std::max(free_h, 0.0f) : 0.0f;
      if (slot[i] - gap(i) < lo[i]) {
        slot[i] = lo[i] + gap(i);
        held[i] = changed = true;
      } else if (want(i) > 0 && slot[i] - gap(i) > std::max(want(i), lo[i])) {
        slot[i] = std::max(want(i), lo[i]) + gap(i);
        held[i] = changed = true;
      }
    }
  }
  float y = top + kPanelMargin;
  for (std::size_t i = 0; i < shown.size(); ++i) {
    const float h = slot[i] - (i == 0 ? 0.0f : kPanelMargin);
    out[static_cast<std::size_t>(shown[i].id)] = PanelRect{ImVec2(x, y), ImVec2(width, h)};
    y += h + kPanelMargin;
  }
  return !shown.empty();
}
}  // namespace

PanelRects layout_panels(ImVec2 display, float status_bar, const OpenPanels& open, float menu_bar,
                         float scale, const PanelHeights* fit, const PanelHeights* least) {
  PanelRects out;
  const float avail = std::max(display.y - status_bar - menu_bar - 2 * kPanelMargin, 100.0f);
  const float left_width = kLeftColumnWidth * scale, right_width = kRightColumnWidth * scale;
  const float right_x = display.x - right_width - kPanelMargin;
  // A lesson keeps its text in the left column: the Controller, the tallest panel, then
  // heads the right one, so that neither has to scroll (lessons 6 and 7 open both).
  std::vector<ColumnEntry> left(std::begin(kLeft), std::end(kLeft));
  std::vector<ColumnEntry> right(std::begin(kRight), std::end(kRight));
  if (is_open(open, PanelId::Lesson)) {
    const auto controller = std::find_if(
        left.begin(), left.end(), [](const ColumnEntry& e) { return e.id == PanelId::Controller; });
    right.insert(right.begin(), *controller);
    left.erase(controller);
  }
  bool left_open = false, right_open = false;
  for (const ColumnEntry& e : left) left_open |= is_open(open, e.id);
  for (const ColumnEntry& e : right) right_open |= is_open(open, e.id);
  const float x0 = left_open ? 2 * kPanelMargin + left_width : kPanelMargin;
  const float x1 = right_open ? right_x - kPanelMargin : display.x - kPanelMargin;
  // The plots and the eyes want room between the columns; on a narrow display they join
  // the right column.
  const bool between = x1 - x0 >= 320.0f;
  const bool plots_between = is_open(open, PanelId::Plots) && between;
  const bool eyes_between = is_open(open, PanelId::Eyes) && between;
  stack(left, open, kPanelMargin, left_width, menu_bar, avail, fit, least, out);
  if (!between) {
    right.push_back({PanelId::Eyes, kEyesShare});
    right.push_back({PanelId::Plots, kPlotsShare});
  }
  stack(right, open, right_x, right_width, menu_bar, avail, fit, least, out);
  const float plots_h = kPlotsShare * avail;
  if (plots_between)
    out[static_cast<std::size_t>(PanelId::Plots)] = PanelRect{
        ImVec2(x0, display.y - status_bar - kPanelMargin - plots_h), ImVec2(x1 - x0, plots_h)};
  if (eyes_between) {
    // As wide as the images at their own size (times the projector's scale) need, centred;
    // as tall as that width needs, leaving the plots their place.
    const float w = std::min(x1 - x0, (2 * kEyesImageWidth + kEyesChromeWidth) * scale);
    const float images = std::min(scale, (w - kEyesChromeWidth * scale) / (2 * kEyesImageWidth));
    float h = std::min(kEyesChromeHeight * scale + kEyesImageHeight * images, kEyesShare * avail);
    if (plots_between) h = std::min(h, avail - plots_h - kPanelMargin);
    out[static_cast<std::size_t>(PanelId::Eyes)] = PanelRect{
        ImVec2(x0 + 0.5f * (x1 - x0 - w), menu_bar + kPanelMargin), ImVec2(w, std::max(h, 40.0f))};
  }
  return out;
}

void place_panel(const PanelRects& rects, PanelId id, bool relayout) {
  const auto& r = rects[static_cast<std::size_t>(id)];
  if (!r) return;
  const ImGuiCond cond = relayout ? ImGuiCond_Always : ImGuiCond_FirstUseEver;
  ImGui::SetNextWindowPos(r->pos, cond);
  ImGui::SetNextWindowSize(r->size, cond);
}

}  // namespace periskin::app
