// The quality choice and what auto makes of it (no GL: frame times are fed by hand).
#include "app/ui/render_quality.h"

#include <gtest/gtest.h>

#include <cmath>

namespace periskin::app {
namespace {

TEST(RenderQuality, ChoicesHaveNames) {
  for (QualityChoice c : {QualityChoice::High, QualityChoice::Fast, QualityChoice::Auto})
    EXPECT_EQ(parse_quality_choice(to_string(c)), c);
  EXPECT_FALSE(parse_quality_choice("medium"));
  EXPECT_EQ(quality_choice_names(), (std::vector<std::string>{"high", "fast", "auto"}));
}

TEST(RenderQuality, SoftwareRasterisersAreRecognised) {
  EXPECT_TRUE(is_software_gl("llvmpipe (LLVM 15.0.6, 256 bits)"));
  EXPECT_TRUE(is_software_gl("softpipe"));
  EXPECT_TRUE(is_software_gl("Google SwiftShader"));
  EXPECT_FALSE(is_software_gl("NVIDIA GeForce RTX 3060/PCIe/SSE2"));
  EXPECT_FALSE(is_software_gl("Mesa Intel(R) UHD Graphics 620 (KBL GT2)"));
}

TEST(RenderQuality, AutoStartsFastOnSoftwareGlAndHighElsewhere) {
  EXPECT_EQ(AutoQuality(QualityChoice::Auto, true).options().quality, RenderQuality::Fast);
  EXPECT_EQ(AutoQuality(QualityChoice::Auto, false).options().quality, RenderQuality::High);
  // A fixed choice is what it says, on any GL.
  EXPECT_EQ(AutoQuality(QualityChoice::High, true).options().quality, RenderQuality::High);
  EXPECT_EQ(AutoQuality(QualityChoice::Fast, false).options().quality, RenderQuality::Fast);
  EXPECT_EQ(AutoQuality(QualityChoice::Fast, false).options().resolution_scale, 1.0f);
  EXPECT_EQ(AutoQuality().options().quality, RenderQuality::High);  // headless renders
}

TEST(RenderQuality, AutoStepsDownWhileTheMedianFrameIsSlow) {
  AutoQuality q(QualityChoice::Auto, false);
  EXPECT_EQ(q.describe(), "auto: high");
  // Fast frames: it stays.
  for (int i = 0; i < 5 * AutoQuality::kWindow; ++i) EXPECT_FALSE(q.frame(0.020));
  EXPECT_EQ(q.step(), 0);
  // A few very slow frames among fast ones (a dialog, a window drag): no trend.
  for (int i = 0; i < AutoQuality::kWindow; ++i) EXPECT_FALSE(q.frame(i % 4 == 0 ? 0.5 : 0.02));
  EXPECT_EQ(q.step(), 0);
  // Slow frames: one step per window of them, down to half resolution and no further.
  int steps = 0;
  for (int i = 0; i < 10 * AutoQuality::kWindow; ++i) steps += q.frame(0.050);
  EXPECT_EQ(steps, 3);
  EXPECT_EQ(q.options().quality, RenderQuality::Fast);
  EXPECT_EQ(q.options().resolution_scale, 0.5f);
  EXPECT_EQ(q.describe(), "auto: fast at 50%");
  // Choosing again starts over; fixed choices never step.
  q.reset(QualityChoice::Auto, true);
  EXPECT_EQ(q.describe(), "auto: fast");
  AutoQuality high(QualityChoice::High, true);
  for (int i = 0; i < 5 * AutoQuality::kWindow; ++i) EXPECT_FALSE(high.frame(1.0));
  EXPECT_EQ(high.describe(), "high");
  // Garbage frame times are ignored.
  AutoQuality a(QualityChoice::Auto, false);
  for (int i = 0; i < 5 * AutoQuality::kWindow; ++i) EXPECT_FALSE(a.frame(i % 2 ? NAN : -1.0));
  EXPECT_EQ(a.step(), 0);
}

}  // namespace
}  // namespace periskin::app
