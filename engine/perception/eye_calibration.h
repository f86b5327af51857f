// The iCub's camera calibration files (icubEyes.ini, written by the
// stereoCalib module): the [CAMERA_CALIBRATION_LEFT] and
// [CAMERA_CALIBRATION_RIGHT] groups set the eye cameras' intrinsics.
//
//   [CAMERA_CALIBRATION_LEFT]
//   projection  pinhole
//   drawCenterCross 0
//   w  320
//   h  240
//   fx 219.4
//   fy 219.0
//   cx 174.3
//   cy 102.5
//   k1 -0.37
//   k2 0.17
//   p1 0.0
//   p2 0.0
//
// One key and its value per line; '#' and "//" start comments. Other groups
// ([STEREO_DISPARITY], ...) are skipped. In the two camera groups
// every key of fx fy cx cy must be present; k1 k2 p1 p2 default to 0; w and h,
// when present, are the size the calibration was made at, and the intrinsics
// are scaled to the eye image size (a 640 x 480 calibration used at 320 x 240).
// Unknown keys, repeated keys or groups, missing groups and bad values are
// errors that name file:line:col and the field (lines read as core/line_record.h
// records, like the representation files). A file is read whole, up to
// limits::kMaxFileBytes.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "core/camera_intrinsics.h"

namespace periskin {

// `image_width` x `image_height`: the size of the eye images the intrinsics are for.
StereoIntrinsics parse_eye_calibration(std::string_view text, const std::string& file_name,
                                       int image_width = 320, int image_height = 240);
StereoIntrinsics read_eye_calibration(const std::filesystem::path& path, int image_width = 320,
                                      int image_height = 240);

// The two groups as the file writes them (w, h, then one key per line).
std::string format_eye_calibration(const StereoIntrinsics& intrinsics);

}  // namespace periskin
