// Export of a live plot (the Plots panel, the inspector): the same plot description
// (plot/panel.h) drawn into a PNG by the paper figures' CPU canvas (plot/figure.h), and
// its data as CSV, one row per point of each series:
//
//   series,kind,x,y,y2          y2: a band's upper edge, a bar's right edge (x its left)
//   "l_forearm:207 distance",line,12.5,0.031,
//
// A right-click on a plot exports it; the panels' Export button exports all of theirs.
#pragma once

#include <filesystem>
#include <string>

#include "plot/panel.h"

namespace periskin::app {

std::string panel_csv(const plot::Panel& panel);
// Writes `stem`.png (width x height) and `stem`.csv, atomically; throws Error.
void export_panel(const plot::Panel& panel, const std::filesystem::path& stem, int width = 960,
                  int height = 540);
// periskin-NAME-YYYYmmdd-HHMMSS in the current directory, as screenshots are.
std::filesystem::path export_stem(const std::string& name);

// A panel's Export button: when it was pressed this frame, every plot the panel then
// draws goes to periskin-PANEL-PLOT-YYYYmmdd-HHMMSS.png and .csv; message() is what the
// status bar says ("" when it was not pressed).
class PanelExport {
 public:
  PanelExport(bool pressed, std::string panel) : pressed_(pressed), panel_(std::move(panel)) {}
  void add(const std::string& plot, const plot::Panel& p);
  bool pressed() const { return pressed_; }
  const std::string& message() const { return message_; }

 private:
  bool pressed_;
  std::string panel_;
  std::string message_;
  int written_ = 0;
};

}  // namespace periskin::app
