// What the eyes saw, with what the stereo pipeline made of it (the paper's Fig. 4):
// the sparse flow (grey where it is the eye's own motion, yellow where something
// moves on its own), the colour tracker's particles (red), the tracked blob (cyan)
// and the filtered 3D point reprojected through the believed camera (magenta).
//
// One description (eye_overlay_shapes), two backends: draw_eye_overlay on a CPU
// canvas for the figures of `periskin run`, and the Eyes panel on ImDrawList.
#pragma once

#include <string>
#include <vector>

#include "core/image.h"
#include "core/math.h"
#include "perception/stereo_pipeline.h"
#include "plot/canvas.h"

namespace periskin::app {

struct EyeOverlayShape {
  enum class Kind { Line, Circle, Dot, Cross };
  Kind kind = Kind::Line;
  Vec2 a = Vec2::Zero();  // image pixels (OpenCV's convention: (0, 0) the top-left pixel's centre)
  Vec2 b = Vec2::Zero();  // Line: the other end
  double radius = 1;      // Circle, Dot, Cross: px of the image
  plot::Color colour;
  double width = 1;  // px of the drawing
};

// The colours of the overlay, for legends.
plot::Color eye_flow_colour(bool independent);
plot::Color eye_particle_colour();
plot::Color eye_blob_colour();
plot::Color eye_reprojection_colour();

// Flow, then particles, then the blob, then the reprojected point (the drawing order).
std::vector<EyeOverlayShape> eye_overlay_shapes(const EyeOverlay& overlay);

// Draws the shapes where the image's pixel (u, v) has its centre at
// (x0 + (u + 0.5) * scale, y0 + (v + 0.5) * scale).
void draw_eye_overlay(plot::Canvas& canvas, const std::vector<EyeOverlayShape>& shapes, double x0,
                      double y0, double scale);

// Both eyes side by side, each `scale` times its size, with their overlays, a title
// and a legend. The images must have the same size (throws Error otherwise).
Image stereo_figure(const Image& left, const Image& right, const EyeOverlay& left_overlay,
                    const EyeOverlay& right_overlay, const std::string& title, int scale = 2);

}  // namespace periskin::app
