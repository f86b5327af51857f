// Golden-image comparison for the screenshot tests (Image and PNG I/O are in core/image.h).
#pragma once

#include "core/image.h"

namespace periskin {

// Comparison against a golden image with the two tolerances of the screenshot tests.
struct ImageTolerance {
  int max_channel_diff = 48;          // worst-pixel limit: no channel may differ more than this...
  double max_differing_share = 0.01;  // ...and at most this share of pixels may differ at all
  int noise_floor = 8;                // channel differences up to this are "equal"
};

struct ImageDiff {
  bool same_size = false;
  int worst_channel_diff = 0;  // over all pixels and RGB channels
  double differing_share = 0;  // share of pixels with a diff above noise_floor
  double mean_abs_diff = 0;    // mean over all channels
  Image diff;                  // where they differ (red intensity), for humans
  bool passes(const ImageTolerance& tol) const;
};

ImageDiff compare_images(const Image& actual, const Image& golden, const ImageTolerance& tol);

}  // namespace periskin
