#include "perception/eye_calibration.h"

#include <gtest/gtest.h>

#include <string>

#include "core/error.h"
#include "core/limits.h"
#include "core/resources.h"
#include "core/rng.h"
#include "support/test_support.h"

namespace periskin {
namespace {

const char* kPlain = R"([CAMERA_CALIBRATION_LEFT]
projection pinhole
fx 221.5
fy 222.0
cx 158.25
cy 121.5
k1 -0.3
k2 0.1
p1 0.001
p2 -0.002

[CAMERA_CALIBRATION_RIGHT]
fx 219.0
fy 218.5
cx 161.0
cy 118.0
)";

// The location an Error names, as "line:col field".
std::string where(const std::string& text) {
  try {
    parse_eye_calibration(text, "eyes.ini");
  } catch (const Error& e) {
    return std::to_string(e.where().line) + ":" + std::to_string(e.where().column) + " " +
           e.where().field;
  }
  return "no error";
}

TEST(EyeCalibration, ReadsBothGroups) {
  const StereoIntrinsics s = parse_eye_calibration(kPlain, "eyes.ini");
  EXPECT_EQ(s.left.width, 320);
  EXPECT_EQ(s.left.height, 240);
  EXPECT_DOUBLE_EQ(s.left.fx, 221.5);
  EXPECT_DOUBLE_EQ(s.left.fy, 222.0);
  EXPECT_DOUBLE_EQ(s.left.cx, 158.25);
  EXPECT_DOUBLE_EQ(s.left.cy, 121.5);
  EXPECT_DOUBLE_EQ(s.left.k1, -0.3);
  EXPECT_DOUBLE_EQ(s.left.k2, 0.1);
  EXPECT_DOUBLE_EQ(s.left.p1, 0.001);
  EXPECT_DOUBLE_EQ(s.left.p2, -0.002);
  EXPECT_DOUBLE_EQ(s.right.fx, 219.0);
  EXPECT_DOUBLE_EQ(s.right.cy, 118.0);
  EXPECT_FALSE(s.right.has_distortion());  // k1..p2 default to 0
}

TEST(EyeCalibration, ScalesACalibrationMadeAtAnotherSize) {
  // tests/fixtures/eyes/icub_eyes_640.ini: written at 640 x 480, CRLF, tabs, other groups.
  const StereoIntrinsics s =
      read_eye_calibration(source_dir() / "tests/fixtures/eyes/icub_eyes_640.ini");
  EXPECT_DOUBLE_EQ(s.right.fx, 224.5);
  EXPECT_DOUBLE_EQ(s.right.fy, 225.5);
  // Pixel centres scale about the image corner: (321 + 0.5) / 2 - 0.5.
  EXPECT_DOUBLE_EQ(s.right.cx, 160.25);
  EXPECT_DOUBLE_EQ(s.right.cy, 116.25);
  EXPECT_DOUBLE_EQ(s.right.k1, -0.36);  // distortion is per normalised coordinate: unscaled
  EXPECT_DOUBLE_EQ(s.left.fx, 221.0);
  EXPECT_DOUBLE_EQ(s.left.cx, 155.25);
  EXPECT_EQ(s.left.width, 320);
  // The same file for 640 x 480 images is read as written.
  const StereoIntrinsics full =
      read_eye_calibration(source_dir() / "tests/fixtures/eyes/icub_eyes_640.ini", 640, 480);
  EXPECT_DOUBLE_EQ(full.right.fx, 449.0);
  EXPECT_DOUBLE_EQ(full.right.cx, 321.0);
}

TEST(EyeCalibration, FormatReadsBack) {
  StereoIntrinsics s = parse_eye_calibration(kPlain, "eyes.ini");
  s.right.cx = 160.123456789012;
  const StereoIntrinsics back = parse_eye_calibration(format_eye_calibration(s), "out.ini");
  EXPECT_EQ(back, s);
}

TEST(EyeCalibration, ErrorsNameLineColumnAndField) {
  const std::string head = "[CAMERA_CALIBRATION_LEFT]\nfx 220\nfy 220\ncx 160\ncy 120\n";
  const std::string right = "[CAMERA_CALIBRATION_RIGHT]\nfx 220\nfy 220\ncx 160\ncy 120\n";
  EXPECT_EQ(where(head + right), "no error");
  EXPECT_EQ(where(head), "6:0 CAMERA_CALIBRATION_RIGHT");  // missing: at the end of the file
  EXPECT_EQ(where("[CAMERA_CALIBRATION_LEFT]\nfx 220\nfy 220\ncx 160\n" + right),
            "1:1 CAMERA_CALIBRATION_LEFT.cy");  // missing key: at the group's header
  EXPECT_EQ(where(head + right + "[CAMERA_CALIBRATION_LEFT]\n"), "11:1 CAMERA_CALIBRATION_LEFT");
  EXPECT_EQ(where(head + "fx 221\n" + right), "6:1 CAMERA_CALIBRATION_LEFT.fx");
  EXPECT_EQ(where(head + "  fov 60\n" + right), "6:3 CAMERA_CALIBRATION_LEFT.fov");
  EXPECT_EQ(where(head + "k1 abc\n" + right), "6:4 CAMERA_CALIBRATION_LEFT.k1");
  EXPECT_EQ(where(head + "k1 nan\n" + right), "6:4 CAMERA_CALIBRATION_LEFT.k1");
  EXPECT_EQ(where(head + "k1\n" + right), "6:1 CAMERA_CALIBRATION_LEFT.k1");
  EXPECT_EQ(where(head + "k1 0.1 0.2\n" + right), "6:8 CAMERA_CALIBRATION_LEFT.k1");
  EXPECT_EQ(where(head + "projection fisheye\n" + right), "6:12 CAMERA_CALIBRATION_LEFT.projection");
  EXPECT_EQ(where(head + "k2 50\n" + right), "6:4 CAMERA_CALIBRATION_LEFT.k2");
  EXPECT_EQ(where(head + "w 320.5\n" + right), "6:3 CAMERA_CALIBRATION_LEFT.w");
  EXPECT_EQ(where(head + "w 640\nh 240\n" + right), "6:3 CAMERA_CALIBRATION_LEFT.w");  // aspect
  EXPECT_EQ(where("[CAMERA_CALIBRATION_LEFT]\nfx -3\nfy 220\ncx 160\ncy 120\n" + right),
            "2:4 CAMERA_CALIBRATION_LEFT.fx");
  EXPECT_EQ(where("[CAMERA_CALIBRATION_LEFT]\nfx 220\nfy 220\ncx 400\ncy 120\n" + right),
            "4:4 CAMERA_CALIBRATION_LEFT.cx");
  EXPECT_EQ(where(head + "[CAMERA_CALIBRATION_RIGHT\n"), "6:1 ");
  // Keys outside the two groups (and other groups) are not ours: skipped.
  EXPECT_EQ(where("fov 3\n[STEREO_DISPARITY]\nQL (1 2 3)\n" + head + right), "no error");
}

TEST(EyeCalibration, ErrorsFromFilesNameTheFile) {
  testing::TempDir dir;
  EXPECT_THROW(read_eye_calibration(dir / "absent.ini"), Error);
  const auto bad = dir / "bad.ini";
  {
    std::FILE* f = std::fopen(bad.c_str(), "w");
    std::fputs("[CAMERA_CALIBRATION_LEFT]\nfx oops\n", f);
    std::fclose(f);
  }
  try {
    read_eye_calibration(bad);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.where().file, bad.string());
    EXPECT_EQ(e.where().line, 2);
    EXPECT_NE(std::string(e.what()).find("bad.ini:2:4"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_eye_calibration(kPlain, "x.ini", 8, 240), Error);
  EXPECT_THROW(parse_eye_calibration(std::string(limits::kMaxFileBytes + 1, '#'), "big.ini"),
               Error);
}

// Random edits of a valid file (bytes replaced, inserted, deleted, lines duplicated)
// never crash or hang the reader: each either parses into valid intrinsics or throws Error.
TEST(EyeCalibration, FuzzedFilesParseOrThrowError) {
  const std::string base = kPlain;
  const std::string alphabet = "[]()#/ \t\r\n-+.eE0123456789abcfhkpwxyCAMERLFTIGHN_";
  Rng rng(20240611);
  int parsed = 0, errors = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    std::string s = base;
    const int edits = rng.uniform_int(1, 6);
    for (int e = 0; e < edits && !s.empty(); ++e) {
      const auto at = static_cast<std::size_t>(rng.uniform_int(0, int(s.size()) - 1));
      const char c = alphabet[std::size_t(rng.uniform_int(0, int(alphabet.size()) - 1))];
      switch (rng.uniform_int(0, 3)) {
        case 0:
          s[at] = c;
          break;
        case 1:
          s.insert(at, 1, c);
          break;
        case 2:
          s.erase(at, 1);
          break;
        default: {
          const auto line_end = s.find('\n', at);
          const auto line_start = s.rfind('\n', at);
          const auto b = line_start == std::string::npos ? 0 : line_start + 1;
          const auto len = (line_end == std::string::npos ? s.size() : line_end + 1) - b;
          s.insert(b, s.substr(b, len));
        }
      }
    }
    try {
      const StereoIntrinsics k = parse_eye_calibration(s, "fuzz.ini");
      EXPECT_NO_THROW(k.left.validate());
      EXPECT_NO_THROW(k.right.validate());
      ++parsed;
    } catch (const Error& e) {
      EXPECT_EQ(e.where().file, "fuzz.ini");
      ++errors;
    }
  }
  // Both outcomes occur: the edits reach the values and the structure.
  EXPECT_GT(parsed, 100);
  EXPECT_GT(errors, 100);
}

}  // namespace
}  // namespace periskin
