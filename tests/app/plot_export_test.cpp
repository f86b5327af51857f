// Export of a live plot: the PNG is the plot description drawn by the figures' canvas
// at the size asked, and the CSV holds every point of every series with its label.
#include "app/ui/plot_export.h"

#include <gtest/gtest.h>

#include <sstream>

#include "core/error.h"
#include "core/file_io.h"
#include "core/image.h"
#include "support/test_support.h"

namespace periskin::app {
namespace {

plot::Panel example() {
  plot::Panel p;
  p.x_label = "D (cm)";
  p.y_label = "probability";
  p.add(plot::centred_bars(std::vector<double>{0, 1.5}, std::vector<double>{0.25, 0.75}, 1.5,
                           plot::Color::hex(0x4a78c2), "f(D)"));
  p.add(plot::Line{{0, 1, 2}, {0.1, 0.5, 0.9}, plot::Color::hex(0xd62728), 2, false,
                   "l_forearm:207, \"smoothed\""});
  p.add(plot::HLine{0.4, plot::Color::hex(0x444444), 1.5, true, "threshold"});
  return p;
}

std::size_t lines(const std::string& s) {
  std::size_t n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

TEST(PlotExport, CsvHoldsEverySeriesPointWithItsLabel) {
  const std::string csv = panel_csv(example());
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "series,kind,x,y,y2");
  EXPECT_EQ(lines(csv), 1u + 2 + 3 + 1);
  EXPECT_NE(csv.find("\"f(D)\",bar,-0.75,0.25,0.75\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\"l_forearm:207, \"\"smoothed\"\"\",line,2,0.9,\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\"threshold\",hline,,0.4,\n"), std::string::npos) << csv;
}

TEST(PlotExport, WritesThePngAtItsSizeAndTheCsv) {
  testing::TempDir dir;
  export_panel(example(), dir / "plot", 640, 360);
  const Image png = read_png(dir / "plot.png");
  EXPECT_EQ(png.width, 640);
  EXPECT_EQ(png.height, 360);
  // Not blank: the bars' blue is in it.
  int blue = 0;
  for (std::size_t i = 0; i + 3 < png.rgba.size(); i += 4)
    blue += png.rgba[i + 2] > 150 && png.rgba[i] < 120;
  EXPECT_GT(blue, 100);
  EXPECT_EQ(read_text_file(dir / "plot.csv"), panel_csv(example()));
  write_file_atomic(dir / "a-file", "x");  // no directory can be made under a file
  EXPECT_THROW(export_panel(example(), dir / "a-file" / "plot"), Error);
}

TEST(PlotExport, NamesCarryTheirPlotAndTheTime) {
  const std::string s = export_stem("distance").string();
  EXPECT_EQ(s.rfind("periskin-distance-", 0), 0u);
  EXPECT_EQ(s.size(), std::string("periskin-distance-20261218-120000").size());
}

}  // namespace
}  // namespace periskin::app
