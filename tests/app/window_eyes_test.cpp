// The Eyes panel's keys in the real window (under Xvfb), typed by xdotool as a user's
// keyboard: on the stereo scene, Ctrl+E opens the panel, V switches the perception to the
// oracle and back, Ctrl+E closes the panel and opens it again, Ctrl+P saves a screenshot
// after each step and Ctrl+Q closes the window. What the app writes says what happened:
//  - each screenshot, in the panel's rectangle: the stereo legend's swatches (independent
//    motion, particles, the reprojected estimate) while the eyes perceive, only the
//    oracle's swatch while it does, neither of the stereo's own two while the panel is
//    closed (the 3D view shows there);
//  - the window layout written on close lists the Eyes panel (and gives its rectangle);
//  - the recorded session holds both switches at their ticks, and its replay headless
//    switches there too (the pairs its eyes rendered are those of the stereo stretches)
//    and learns the same bytes.
// Nothing waits a fixed time (xvfb_script.h): each step waits for its screenshot.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli/eye_figure.h"
#include "core/file_io.h"
#include "core/image.h"
#include "core/resources.h"
#include "sim/world.h"
#include "support/test_support.h"
#include "xvfb_script.h"

namespace periskin {
namespace {

using xvfb_script::poll;
using xvfb_script::press;

struct Rect {
  int x = 0, y = 0, w = 0, h = 0;
};

// The rectangle of `panel` in the window layout file's text ("panel eyes x y w h").
std::optional<Rect> layout_panel(const std::string& layout, const std::string& panel) {
  std::smatch m;
  const std::regex line("(^|\n)panel " + panel + " ([0-9]+) ([0-9]+) ([0-9]+) ([0-9]+)");
  if (!std::regex_search(layout, m, line)) return std::nullopt;
  return Rect{std::stoi(m[2]), std::stoi(m[3]), std::stoi(m[4]), std::stoi(m[5])};
}

// Pixels of `img` inside `r` within 6 levels of `c` in each channel. A legend swatch
// (ImGui's filled rectangle, one text line high) is about 140 of them.
int pixels_of(const Image& img, const Rect& r, const plot::Color& c) {
  int n = 0;
  for (int y = std::max(r.y, 0); y < std::min(r.y + r.h, img.height); ++y)
    for (int x = std::max(r.x, 0); x < std::min(r.x + r.w, img.width); ++x) {
      const std::uint8_t* p = img.pixel(x, y);
      if (std::abs(p[0] - c.r) <= 6 && std::abs(p[1] - c.g) <= 6 && std::abs(p[2] - c.b) <= 6) ++n;
    }
  return n;
}

// What the Eyes panel's rectangle of a screenshot shows, by the legend's swatch colours.
struct PanelColours {
  int independent_motion = 0, particles = 0, estimate = 0;
};
std::ostream& operator<<(std::ostream& os, const PanelColours& p) {
  return os << "independent motion " << p.independent_motion << ", particles " << p.particles
            << ", estimate " << p.estimate << " px";
}
PanelColours panel_colours(const Image& img, const Rect& r) {
  return {pixels_of(img, r, app::eye_flow_colour(true)),
          pixels_of(img, r, app::eye_particle_colour()),
          pixels_of(img, r, app::eye_reprojection_colour())};
}

constexpr int kSwatch = 80;  // px: a legend swatch drawn (most of its ~140)
constexpr int kStray = 20;   // px: no swatch (a few anti-aliased pixels of the 3D view)

std::string without_wall_clock(std::string s) {
  return std::regex_replace(s, std::regex(" in [0-9.e+-]+ s wall: [0-9.e+-]+x real time"), "");
}

// The eyes' section of a summary.md ("" when it has none), and the rest without it.
std::string eyes_section(const std::string& summary) {
  const auto at = summary.find("\n## Perception: the robot's eyes");
  if (at == std::string::npos) return "";
  // Up to the next section or the closing line.
  const auto end = std::min(summary.find("\n## ", at + 1), summary.find("\nRun completed", at));
  return summary.substr(at, end == std::string::npos ? std::string::npos : end - at);
}
std::string without_eyes_section(std::string summary) {
  const std::string eyes = eyes_section(summary);
  if (!eyes.empty()) summary.erase(summary.find(eyes), eyes.size());
  return summary;
}

TEST(WindowEyesTest, KeysOpenTheEyesPanelAndSwitchThePerceptionLive) {
  testing::TempDir dir;
  const std::string scene = resource_file("scenes", "stereo-learn-left-forearm.toml").string();
  // Ctrl+P writes periskin-<time>.png whole (a rename); each step waits for it and names it.
  const std::string shot = "shot() {\n  " + press({"ctrl", "p"}) + "  " +
                           poll("ls periskin-*.png >/dev/null 2>&1", 60, 5) +
                           "  mv periskin-*.png \"$1.png\"\n}\n";
  const std::string script =
      shot +
      xvfb_script::start_app(dir, "--record rec " + scene + " --size 1280x720 --no-autosave", 240) +
      "shot 1-closed\n" + press({"ctrl", "e"}) + "shot 2-open\n" + press({"v"}) +
      "shot 3-oracle\n" + press({"v"}) + "shot 4-stereo\n" + press({"ctrl", "e"}) +
      "shot 5-closed\n" + press({"ctrl", "e"}) + press({"ctrl", "q"}) + "wait $app || exit 7\n" +
      PERISKIN_BIN + " run --replay rec/session.txt --out out >replay.txt 2>&1 || exit 8\n";
  ASSERT_EQ(xvfb_script::run(dir, script, "1600x900x24"), 0)
      << read_text_file(dir / "log.txt") << "\n"
      << read_text_file(dir / "app.txt");

  // The layout on close: the Eyes panel open, between the columns at the top.
  const std::string layout = read_text_file(dir / "config" / "periskin" / "window-layout.txt");
  const auto eyes = layout_panel(layout, "eyes");
  ASSERT_TRUE(eyes) << layout;
  EXPECT_GE(eyes->w, 400) << layout;
  EXPECT_GE(eyes->h, 200) << layout;

  // The panel in each screenshot. Its rectangle is the layout's: no step moved it.
  auto colours = [&](const char* step) {
    const Image img = read_png(dir / (std::string(step) + ".png"));
    EXPECT_EQ(img.width, 1280);
    EXPECT_EQ(img.height, 720);
    return panel_colours(img, *eyes);
  };
  const PanelColours closed = colours("1-closed"), open = colours("2-open"),
                     oracle = colours("3-oracle"), stereo = colours("4-stereo"),
                     closed_again = colours("5-closed");
  // Closed, the 3D view shows there; the perceived ball's ghost is drawn in the
  // estimate's colour, so only the stereo legend's other two colours say "closed".
  for (const PanelColours& c : {closed, closed_again}) {
    EXPECT_LT(c.independent_motion, kStray) << "closed: " << c;
    EXPECT_LT(c.particles, kStray) << "closed: " << c;
  }
  for (const PanelColours& c : {open, stereo}) {
    EXPECT_GE(c.independent_motion, kSwatch) << "stereo: " << c;
    EXPECT_GE(c.particles, kSwatch) << "stereo: " << c;
    EXPECT_GE(c.estimate, kSwatch) << "stereo: " << c;
  }
  EXPECT_LT(oracle.independent_motion, kStray) << "oracle: " << oracle;
  EXPECT_LT(oracle.particles, kStray) << "oracle: " << oracle;
  EXPECT_GE(oracle.estimate, kSwatch) << "oracle: " << oracle;
  if (HasFailure())  // the screenshots beside the test, to look at
    for (const char* step : {"1-closed", "2-open", "3-oracle", "4-stereo", "5-closed"})
      std::filesystem::copy_file(dir / (std::string(step) + ".png"),
                                 std::string("window-eyes-") + step + ".png",
                                 std::filesystem::copy_options::overwrite_existing);

  // The session: the switch to the oracle, then back to the eyes, at their ticks.
  const std::string session = read_text_file(dir / "rec" / "session.txt");
  auto tick_of = [&](const std::string& pattern) -> long {
    std::smatch t;
    return std::regex_search(session, t, std::regex("(^|\n)" + pattern + "\n")) ? std::stol(t[2])
                                                                                : -1;
  };
  const long to_oracle = tick_of("at ([0-9]+) perception mode oracle");
  const long to_stereo = tick_of("at ([0-9]+) perception mode stereo");
  const long end = tick_of("end ([0-9]+)");
  ASSERT_GE(to_oracle, 0) << session;
  EXPECT_LE(to_oracle, to_stereo) << session;
  EXPECT_LE(to_stereo, end) << session;

  // The replay: the same bytes, and the eyes rendered (at 30 Hz) only while they perceived.
  EXPECT_EQ(read_text_file(dir / "out" / "representation.pps"),
            read_text_file(dir / "rec" / "representation.pps"));
  const std::string replayed = read_text_file(dir / "out" / "summary.md");
  const std::string recorded = read_text_file(dir / "rec" / "summary.md");
  // Both summaries have the eyes' section (the window tallies it tick by tick, as `periskin
  // run` does, from the World's own count of the pairs its perception took), and the same
  // one: the window's figures are the replay's (the pairs, the errors, the approaches').
  EXPECT_NE(eyes_section(recorded).find("eye pairs: "), std::string::npos) << recorded;
  EXPECT_EQ(without_wall_clock(without_eyes_section(replayed)),
            without_wall_clock(without_eyes_section(recorded)));
  EXPECT_EQ(eyes_section(replayed), eyes_section(recorded)) << session;
  const std::string eyes_md = eyes_section(replayed);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(eyes_md, m, std::regex("eye pairs: ([0-9]+) rendered")))
      << replayed;
  // Each stereo stretch opens with a pair and may end between two camera times: up to a
  // pair or two more than 30 Hz times its length (1.4 to 2.4 seen). The oracle's stretch
  // (a screenshot between the two V) lasted 0.3 s on a quiet machine, 1.0 to 1.4 s loaded:
  // 9 pairs or more, which a replay that missed the switches would have rendered.
  const double stereo_s = World::kTimeStep * static_cast<double>(end - (to_stereo - to_oracle));
  EXPECT_NEAR(std::stod(m[1]), 30 * stereo_s, 3.0)
      << "stereo for " << stereo_s << " s of " << World::kTimeStep * static_cast<double>(end)
      << "\n"
      << session;
}

}  // namespace
}  // namespace periskin
