// Where the panels go: inside the display, above the status bar, never on top of
// each other, in their columns, and (for the foundation's panels) where they were.
#include "app/ui/panel_layout.h"

#include <gtest/gtest.h>

namespace periskin::app {
namespace {

constexpr float kStatus = 30.0f;

OpenPanels only(std::initializer_list<PanelId> ids) {
  OpenPanels o{};
  for (PanelId id : ids) o[static_cast<std::size_t>(id)] = true;
  return o;
}

bool overlap(const PanelRect& a, const PanelRect& b) {
  return a.pos.x < b.pos.x + b.size.x && b.pos.x < a.pos.x + a.size.x &&
         a.pos.y < b.pos.y + b.size.y && b.pos.y < a.pos.y + a.size.y;
}

void expect_tidy(const PanelRects& r, ImVec2 display) {
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (!r[i]) continue;
    EXPECT_GE(r[i]->pos.x, 0) << i;
    EXPECT_GE(r[i]->pos.y, 0) << i;
    EXPECT_LE(r[i]->pos.x + r[i]->size.x, display.x) << i;
    EXPECT_LE(r[i]->pos.y + r[i]->size.y, display.y - kStatus + 0.01f) << i;
    for (std::size_t j = i + 1; j < r.size(); ++j)
      if (r[j]) {
        EXPECT_FALSE(overlap(*r[i], *r[j])) << i << " and " << j;
      }
  }
}

TEST(PanelLayoutTest, EveryPanelOpenStaysTidyAt1280x720) {
  OpenPanels all;
  all.fill(true);
  const ImVec2 d(1280, 720);
  const PanelRects r = layout_panels(d, kStatus, all);
  for (const auto& p : r) EXPECT_TRUE(p.has_value());
  expect_tidy(r, d);
}

TEST(PanelLayoutTest, ClosedPanelsGetNoPlace) {
  const PanelRects r = layout_panels(ImVec2(1280, 720), kStatus, only({PanelId::Inspector}));
  for (std::size_t i = 0; i < r.size(); ++i)
    EXPECT_EQ(r[i].has_value(), i == static_cast<std::size_t>(PanelId::Inspector)) << i;
}

TEST(PanelLayoutTest, TheFoundationsPanelsKeepTheirPlaces) {
  // Robot on the left, full height; Skin 70% and View 30% on the right.
  const ImVec2 d(1280, 720);
  const float avail = d.y - kStatus - 2 * kPanelMargin;
  const PanelRects r =
      layout_panels(d, kStatus, only({PanelId::Robot, PanelId::Skin, PanelId::View}));
  const auto& robot = *r[static_cast<std::size_t>(PanelId::Robot)];
  const auto& skin = *r[static_cast<std::size_t>(PanelId::Skin)];
  const auto& view = *r[static_cast<std::size_t>(PanelId::View)];
  EXPECT_FLOAT_EQ(robot.pos.x, kPanelMargin);
  EXPECT_FLOAT_EQ(robot.size.y, avail);
  EXPECT_FLOAT_EQ(skin.pos.x, d.x - kRightColumnWidth - kPanelMargin);
  EXPECT_FLOAT_EQ(skin.size.y, avail * 0.70f);
  EXPECT_FLOAT_EQ(view.pos.y, kPanelMargin + avail * 0.70f + kPanelMargin);
  EXPECT_FLOAT_EQ(view.size.y, avail * 0.30f - kPanelMargin);
}

// A least height (the inspector's plots) holds against the shares, in a lesson or not; in
// a lesson the panels of known content go first, and the least height takes what they leave.
TEST(PanelLayoutTest, ALeastHeightHoldsUnlessALessonsPanelsNeedTheRoom) {
  const ImVec2 d(1280, 720);
  const float avail = d.y - kStatus - 2 * kPanelMargin;
  const auto inspector = static_cast<std::size_t>(PanelId::Inspector);
  const auto skin = static_cast<std::size_t>(PanelId::Skin);
  const auto parameters = static_cast<std::size_t>(PanelId::Parameters);
  PanelHeights least{};
  least[inspector] = 420;
  const OpenPanels open = only({PanelId::Skin, PanelId::Inspector});
  const PanelRects plain = layout_panels(d, kStatus, open);
  ASSERT_LT(plain[inspector]->size.y, 420.0f);  // its share
  PanelRects r = layout_panels(d, kStatus, open, 0, 1, nullptr, &least);
  EXPECT_FLOAT_EQ(r[inspector]->size.y, 420.0f);
  EXPECT_FLOAT_EQ(r[skin]->size.y, avail - 420.0f - kPanelMargin);
  expect_tidy(r, d);
  // Alone, a column shorter than the display by its shares grows to hold it.
  least[inspector] = 500;
  r = layout_panels(d, kStatus, only({PanelId::Inspector}), 0, 1, nullptr, &least);
  EXPECT_FLOAT_EQ(r[inspector]->size.y, 500.0f);
  // More than the column: scaled down to it.
  least[inspector] = 2000;
  r = layout_panels(d, kStatus, open, 0, 1, nullptr, &least);
  EXPECT_FLOAT_EQ(r[skin]->size.y, 40.0f);
  expect_tidy(r, d);
  // A lesson: the Parameters' content (300 px) shows whole, the inspector takes the rest.
  least[inspector] = 420;
  PanelHeights fit{};
  fit[parameters] = 300;
  r = layout_panels(d, kStatus, only({PanelId::Inspector, PanelId::Parameters}), 0, 1, &fit,
                    &least);
  EXPECT_FLOAT_EQ(r[parameters]->size.y, 300.0f);
  EXPECT_FLOAT_EQ(r[inspector]->size.y, avail - 300.0f - kPanelMargin);
  // With room for both, the least height holds there too.
  fit[parameters] = 150;
  r = layout_panels(d, kStatus, only({PanelId::Inspector, PanelId::Parameters}), 0, 1, &fit,
                    &least);
  EXPECT_FLOAT_EQ(r[parameters]->size.y, 150.0f);
  EXPECT_GE(r[inspector]->size.y, 420.0f);
  expect_tidy(r, d);
}

TEST(PanelLayoutTest, PlotsGoBetweenTheColumnsAtTheBottom) {
  const ImVec2 d(1280, 720);
  const PanelRects r =
      layout_panels(d, kStatus, only({PanelId::Simulation, PanelId::Inspector, PanelId::Plots}));
  const auto& plots = *r[static_cast<std::size_t>(PanelId::Plots)];
  EXPECT_FLOAT_EQ(plots.pos.x, 2 * kPanelMargin + kLeftColumnWidth);
  EXPECT_FLOAT_EQ(plots.pos.x + plots.size.x, d.x - kRightColumnWidth - 2 * kPanelMargin);
  EXPECT_FLOAT_EQ(plots.pos.y + plots.size.y, d.y - kStatus - kPanelMargin);
  EXPECT_LT(plots.size.y, 0.5f * d.y);  // the robot above it stays in sight
  // Alone, they take the whole width.
  const PanelRects alone = layout_panels(d, kStatus, only({PanelId::Plots}));
  EXPECT_FLOAT_EQ(alone[static_cast<std::size_t>(PanelId::Plots)]->size.x, d.x - 2 * kPanelMargin);
}

TEST(PanelLayoutTest, TheControllerGoesInTheLeftColumnBelowTheSimulation) {
  const ImVec2 d(1280, 720);
  const PanelRects r =
      layout_panels(d, kStatus, only({PanelId::Simulation, PanelId::Controller, PanelId::Skin}));
  const auto& sim = *r[static_cast<std::size_t>(PanelId::Simulation)];
  const auto& ctl = *r[static_cast<std::size_t>(PanelId::Controller)];
  EXPECT_FLOAT_EQ(ctl.pos.x, kPanelMargin);
  EXPECT_FLOAT_EQ(ctl.size.x, kLeftColumnWidth);
  EXPECT_FLOAT_EQ(ctl.pos.y, sim.pos.y + sim.size.y + kPanelMargin);
  EXPECT_GT(ctl.size.y, sim.size.y);  // its settings, status and outcomes need the room
  expect_tidy(r, d);
  // Alone it has the whole column.
  const PanelRects alone = layout_panels(d, kStatus, only({PanelId::Controller}));
  EXPECT_FLOAT_EQ(alone[static_cast<std::size_t>(PanelId::Controller)]->size.y,
                  d.y - kStatus - 2 * kPanelMargin);
}

// A lesson with the Controller (lessons 6 and 7): the lesson's text keeps the left column,
// the Controller heads the right one, each with the room of a column of its own.
TEST(PanelLayoutTest, WithALessonTheControllerHeadsTheRightColumn) {
  const ImVec2 d(1280, 720);
  const float avail = d.y - kStatus - 2 * kPanelMargin;
  const PanelRects r = layout_panels(d, kStatus, only({PanelId::Lesson, PanelId::Controller}));
  const auto& lesson = *r[static_cast<std::size_t>(PanelId::Lesson)];
  const auto& ctl = *r[static_cast<std::size_t>(PanelId::Controller)];
  EXPECT_FLOAT_EQ(lesson.pos.x, kPanelMargin);
  EXPECT_FLOAT_EQ(lesson.size.y, 0.62f * avail);  // its share, not scaled down
  EXPECT_FLOAT_EQ(ctl.pos.x, d.x - kRightColumnWidth - kPanelMargin);
  EXPECT_FLOAT_EQ(ctl.pos.y, kPanelMargin);
  EXPECT_FLOAT_EQ(ctl.size.y, avail);
  expect_tidy(r, d);
  // Above the Inspector when both are open; the Simulation keeps the left column.
  const PanelRects more = layout_panels(
      d, kStatus,
      only({PanelId::Lesson, PanelId::Controller, PanelId::Inspector, PanelId::Simulation}));
  const auto& inspector = *more[static_cast<std::size_t>(PanelId::Inspector)];
  EXPECT_FLOAT_EQ(more[static_cast<std::size_t>(PanelId::Controller)]->pos.x, ctl.pos.x);
  EXPECT_LT(more[static_cast<std::size_t>(PanelId::Controller)]->pos.y, inspector.pos.y);
  EXPECT_FLOAT_EQ(more[static_cast<std::size_t>(PanelId::Simulation)]->pos.x, kPanelMargin);
  expect_tidy(more, d);
}

TEST(PanelLayoutTest, ASmallDisplayStaysTidy) {
  OpenPanels all;
  all.fill(true);
  const ImVec2 d(900, 500);
  expect_tidy(layout_panels(d, kStatus, all), d);
}

// The Eyes panel between the columns at the top: both images at their own size when the
// room allows it (centred), the plots below it, nothing covered.
TEST(PanelLayoutTest, TheEyesGoBetweenTheColumnsAtTheTop) {
  const ImVec2 d(1920, 1080);
  const PanelRects r = layout_panels(
      d, kStatus, only({PanelId::Simulation, PanelId::Skin, PanelId::Plots, PanelId::Eyes}));
  const auto& eyes = *r[static_cast<std::size_t>(PanelId::Eyes)];
  const auto& plots = *r[static_cast<std::size_t>(PanelId::Plots)];
  EXPECT_FLOAT_EQ(eyes.pos.y, kPanelMargin);
  EXPECT_FLOAT_EQ(eyes.size.x, 2 * kEyesImageWidth + kEyesChromeWidth);
  EXPECT_FLOAT_EQ(eyes.size.y, kEyesChromeHeight + kEyesImageHeight);
  const float mid =
      0.5f * (2 * kPanelMargin + kLeftColumnWidth + d.x - kRightColumnWidth - 2 * kPanelMargin);
  EXPECT_FLOAT_EQ(eyes.pos.x + 0.5f * eyes.size.x, mid);
  EXPECT_LE(eyes.pos.y + eyes.size.y + kPanelMargin, plots.pos.y + 0.01f);
  expect_tidy(r, d);
  // At 1280 x 720 the images are reduced to the room between the columns.
  const ImVec2 small(1280, 720);
  const PanelRects s = layout_panels(
      small, kStatus, only({PanelId::Simulation, PanelId::Skin, PanelId::Plots, PanelId::Eyes}));
  const auto& e = *s[static_cast<std::size_t>(PanelId::Eyes)];
  EXPECT_FLOAT_EQ(e.size.x, small.x - kLeftColumnWidth - kRightColumnWidth - 4 * kPanelMargin);
  EXPECT_GT(e.size.y, kEyesChromeHeight + 0.5f * kEyesImageHeight);
  expect_tidy(s, small);
}

// With no room between the columns, the eyes join the right column.
TEST(PanelLayoutTest, OnANarrowDisplayTheEyesJoinTheRightColumn) {
  const ImVec2 d(900, 600);
  const PanelRects r =
      layout_panels(d, kStatus, only({PanelId::Simulation, PanelId::Skin, PanelId::Eyes}));
  const auto& eyes = *r[static_cast<std::size_t>(PanelId::Eyes)];
  EXPECT_FLOAT_EQ(eyes.pos.x, d.x - kRightColumnWidth - kPanelMargin);
  EXPECT_FLOAT_EQ(eyes.size.x, kRightColumnWidth);
  expect_tidy(r, d);
}

// Given their contents' heights (a lesson's layout), the panels of fixed content take just
// that and the inspector, which fills what it gets, the rest of the column; when that would
// leave the inspector less than 240 px, the shares decide again.
TEST(PanelLayoutTest, PanelsOfKnownContentTakeItsHeightAndTheInspectorTheRest) {
  const ImVec2 d(1280, 720);
  const OpenPanels open = only({PanelId::Skin, PanelId::Inspector});
  const auto i = [](PanelId id) { return static_cast<std::size_t>(id); };
  const PanelRects shares = layout_panels(d, kStatus, open);
  PanelHeights fit{};
  fit[i(PanelId::Skin)] = 186;
  fit[i(PanelId::Inspector)] = 0;  // fills
  const PanelRects fitted = layout_panels(d, kStatus, open, 0.0f, 1.0f, &fit);
  expect_tidy(fitted, d);
  EXPECT_FLOAT_EQ(fitted[i(PanelId::Skin)]->size.y, 186);
  const float column = shares[i(PanelId::Skin)]->size.y + kPanelMargin +
                       shares[i(PanelId::Inspector)]->size.y;
  EXPECT_FLOAT_EQ(fitted[i(PanelId::Inspector)]->size.y, column - 186 - kPanelMargin);
  EXPECT_GT(fitted[i(PanelId::Inspector)]->size.y, shares[i(PanelId::Inspector)]->size.y);
  // More than its share, as long as the inspector keeps 240 px.
  fit[i(PanelId::Skin)] = 380;
  const PanelRects tall = layout_panels(d, kStatus, open, 0.0f, 1.0f, &fit);
  EXPECT_FLOAT_EQ(tall[i(PanelId::Skin)]->size.y, 380);
  EXPECT_GE(tall[i(PanelId::Inspector)]->size.y, 240);
  fit[i(PanelId::Skin)] = 600;
  const PanelRects shared = layout_panels(d, kStatus, open, 0.0f, 1.0f, &fit);
  EXPECT_FLOAT_EQ(shared[i(PanelId::Skin)]->size.y, shares[i(PanelId::Skin)]->size.y);
  EXPECT_FLOAT_EQ(shared[i(PanelId::Inspector)]->size.y, shares[i(PanelId::Inspector)]->size.y);
}

}  // namespace
}  // namespace periskin::app
