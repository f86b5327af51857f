// The orbit camera shared by the window and headless renders: rotate about a
// target, pan the target, zoom the distance; named presets.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/math.h"

namespace periskin {

struct Ray {
  Vec3 origin;
  Vec3 direction;  // unit
};

struct Camera {
  Vec3 target = Vec3(0, 0, 0.05);  // world point the camera orbits (m)
  double distance = 1.6;           // m
  double azimuth = 0;              // rad, about world z; 0 looks at the robot's face (from -x)
  double elevation = 0.25;         // rad above the horizontal
  double fovy = 0.7;               // vertical field of view, rad
  double near_clip = 0.01, far_clip = 50;

  Vec3 eye() const;
  Mat4 view() const;  // world -> camera
  Mat4 projection(double aspect) const;
  // Ray through pixel (px, py) of a width x height image (py = 0 at the top).
  Ray ray(double px, double py, int width, int height) const;

  // Mouse interaction (dx, dy in pixels of a viewport of height `h`).
  void rotate(double dx, double dy);
  void pan(double dx, double dy, int h);
  void zoom(double steps);  // > 0 moves closer
};

// Presets: "front", "left", "right", "back", "top", "three_quarter", "left_arm",
// "right_arm", "torso"; the default is "front".
const std::vector<std::string>& camera_preset_names();
std::optional<Camera> camera_preset(std::string_view name);

}  // namespace periskin
