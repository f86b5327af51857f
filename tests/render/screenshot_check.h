// Golden-image checks for screenshot tests, shared by the renderer's tests and
// the app's whole-scene tests (library periskin_screenshot_check).
//
//   EXPECT_TRUE(periskin::testing::matches_golden(image, "render/taxels.png", tolerance));
//
// The golden lives at <source>/screenshots/<relative>. On a mismatch (or a
// missing golden) the actual image and a diff map are written to
// <working dir>/screenshot-failures/ (ctest runs tests in their build dir), and
// the failure message gives the figures and both paths. With the environment
// variable PERISKIN_UPDATE_GOLDENS=1 the golden is (re)written instead and the
// check passes: the deliberate way to accept a new look.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "render/image.h"

namespace periskin::testing {

// <source>/screenshots/<relative>.
std::filesystem::path golden_path(const std::string& relative);

// True when PERISKIN_UPDATE_GOLDENS=1.
bool updating_goldens();

::testing::AssertionResult matches_golden(const Image& actual, const std::string& relative,
                                          const ImageTolerance& tolerance);

// The same against any golden file; failure images are named after its stem.
::testing::AssertionResult matches_golden_file(const Image& actual,
                                               const std::filesystem::path& golden_file,
                                               const ImageTolerance& tolerance);

}  // namespace periskin::testing
