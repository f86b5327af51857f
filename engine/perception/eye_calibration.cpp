#include "perception/eye_calibration.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <sstream>

#include "core/error.h"
#include "core/file_io.h"
#include "core/limits.h"
#include "core/line_record.h"
#include "core/text_scanner.h"

namespace periskin {

namespace {

constexpr std::string_view kLeftGroup = "CAMERA_CALIBRATION_LEFT";
constexpr std::string_view kRightGroup = "CAMERA_CALIBRATION_RIGHT";
constexpr std::array<std::string_view, 10> kNumberKeys = {"w",  "h",  "fx", "fy", "cx",
                                                           "cy", "k1", "k2", "p1", "p2"};

// "[name]" (spaces allowed around the name); nullopt when the line is not a group header.
std::optional<std::string> group_header(std::string_view raw) {
  const auto b = raw.find_first_not_of(" \t");
  if (b == std::string_view::npos || raw[b] != '[') return std::nullopt;
  const auto e = raw.find(']', b);
  if (e == std::string_view::npos) return std::string("\n");  // unterminated: reported by caller
  std::string_view in = raw.substr(b + 1, e - b - 1);
  const auto ib = in.find_first_not_of(" \t");
  if (ib == std::string_view::npos) return std::string();
  const auto ie = in.find_last_not_of(" \t");
  return std::string(in.substr(ib, ie - ib + 1));
}

struct CameraGroup {
  const TextLine* header = nullptr;
  KeyLines keys{"group"};
  std::map<std::string, std::pair<double, const Token*>> numbers;
};

class EyeCalibrationParser {
 public:
  EyeCalibrationParser(std::string_view text, const std::string& file, int width, int height)
      : sc_(text, file), width_(width), height_(height) {}

  StereoIntrinsics run() {
    CameraGroup* group = nullptr;  // the camera group being read; null in any other group
    for (const TextLine& line : sc_.lines()) {
      if (line.empty()) continue;
      if (auto name = group_header(line.raw)) {
        if (*name == "\n") throw Error("group header without ']'", sc_.location(line.tokens[0]));
        group = nullptr;
        if (*name == kLeftGroup || *name == kRightGroup) {
          CameraGroup& g = *name == kLeftGroup ? left_ : right_;
          if (g.header)
            throw Error("group [" + *name + "] appears twice (first on line " +
                            std::to_string(g.header->number) + ")",
                        sc_.location(line.tokens[0], *name));
          g.header = &line;
          group = &g;
          group_name_ = *name;
        }
        continue;
      }
      if (group) key_line(*group, line);
    }
    StereoIntrinsics out;
    out.left = finish(left_, kLeftGroup);
    out.right = finish(right_, kRightGroup);
    return out;
  }

 private:
  void key_line(CameraGroup& g, const TextLine& line) {
    const LineRecord r(sc_, line, group_name_ + "." + line.tokens[0].text);
    if (r.key().kind != Token::Kind::Word)
      throw Error("expected a key, got '" + r.key().text + "'", sc_.location(r.key(), group_name_));
    const bool known = r.key().text == "projection" || r.key().text == "drawCenterCross" ||
                       std::find(kNumberKeys.begin(), kNumberKeys.end(), r.key().text) !=
                           kNumberKeys.end();
    if (!known)
      r.fail("unknown key '" + r.key().text +
             "' (expected w h fx fy cx cy k1 k2 p1 p2, projection, drawCenterCross)");
    g.keys.add(r);
    if (r.key().text == "projection") {
      if (r.word() != "pinhole") r.fail_at(1, "only the pinhole projection is supported");
      return;
    }
    if (r.key().text == "drawCenterCross") return;  // a display option of the camera viewer
    const double v = r.number();
    g.numbers.emplace(r.key().text, std::make_pair(v, &r.token(1)));
  }

  CameraIntrinsics finish(const CameraGroup& g, std::string_view name) const {
    const std::string group(name);
    if (!g.header) {
      // Where it was looked for to the end: the file's last line.
      const int last = sc_.lines().empty() ? 1 : sc_.lines().back().number;
      throw Error("no [" + group + "] group in the file", {sc_.file_name(), last, 0, group});
    }
    auto location = [&](const std::string& key) {
      auto it = g.numbers.find(key);
      return it != g.numbers.end() ? sc_.location(*it->second.second, group + "." + key)
                                   : sc_.location(g.header->tokens[0], group + "." + key);
    };
    auto get = [&](const std::string& key, std::optional<double> fallback) -> double {
      auto it = g.numbers.find(key);
      if (it != g.numbers.end()) return it->second.first;
      if (!fallback) throw Error("missing key '" + key + "'", location(key));
      return *fallback;
    };
    const double w = get("w", double(width_)), h = get("h", double(height_));
    if (!(w >= 16 && w <= 4096 && w == std::floor(w)))
      throw Error("must be a whole number of pixels in [16, 4096]", location("w"));
    if (!(h >= 16 && h <= 4096 && h == std::floor(h)))
      throw Error("must be a whole number of pixels in [16, 4096]", location("h"));
    const double sx = width_ / w, sy = height_ / h;
    if (std::abs(sx - sy) > 1e-6 * std::max(sx, sy))
      throw Error("the calibration's aspect (" + std::to_string(int(w)) + "x" +
                      std::to_string(int(h)) + ") differs from the eye images' (" +
                      std::to_string(width_) + "x" + std::to_string(height_) + ")",
                  location("w"));
    CameraIntrinsics k;
    k.width = width_;
    k.height = height_;
    // Pixel centres scale about the image corner at (-0.5, -0.5).
    k.fx = get("fx", std::nullopt) * sx;
    k.fy = get("fy", std::nullopt) * sy;
    k.cx = (get("cx", std::nullopt) + 0.5) * sx - 0.5;
    k.cy = (get("cy", std::nullopt) + 0.5) * sy - 0.5;
    k.k1 = get("k1", 0.0);
    k.k2 = get("k2", 0.0);
    k.p1 = get("p1", 0.0);
    k.p2 = get("p2", 0.0);
    try {
      k.validate(group);
    } catch (const Error& e) {
      // Point at the value written in the file.
      const std::string& f = e.where().field;
      const std::string key = f.substr(f.rfind('.') + 1);
      std::string file_key = key == "width" ? "w" : key == "height" ? "h" : key;
      throw Error(e.message(), location(file_key));
    }
    return k;
  }

  TextScanner sc_;
  int width_, height_;
  CameraGroup left_, right_;
  std::string group_name_;
};

}  // namespace

StereoIntrinsics parse_eye_calibration(std::string_view text, const std::string& file_name,
                                       int image_width, int image_height) {
  if (image_width < limits::kMinImageSide || image_width > limits::kMaxImageSide ||
      image_height < limits::kMinImageSide || image_height > limits::kMaxImageSide)
    throw Error("eye image size must be in [16, 4096] px", {file_name, 0, 0, "size"});
  if (text.size() > limits::kMaxFileBytes)
    throw Error("file is larger than " + std::to_string(limits::kMaxFileBytes) + " bytes",
                {file_name});
  return EyeCalibrationParser(text, file_name, image_width, image_height).run();
}

StereoIntrinsics read_eye_calibration(const std::filesystem::path& path, int image_width,
                                      int image_height) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > limits::kMaxFileBytes)
    throw Error("file is larger than " + std::to_string(limits::kMaxFileBytes) + " bytes",
                {path.string()});
  return parse_eye_calibration(read_text_file(path), path.string(), image_width, image_height);
}

std::string format_eye_calibration(const StereoIntrinsics& in) {
  std::ostringstream out;
  out.precision(17);
  auto group = [&](std::string_view name, const CameraIntrinsics& k) {
    out << "[" << name << "]\n\n"
        << "projection pinhole\n"
        << "drawCenterCross 0\n\n"
        << "w " << k.width << "\nh " << k.height << "\n"
        << "fx " << k.fx << "\nfy " << k.fy << "\ncx " << k.cx << "\ncy " << k.cy << "\n"
        << "k1 " << k.k1 << "\nk2 " << k.k2 << "\np1 " << k.p1 << "\np2 " << k.p2 << "\n\n";
  };
  group(kLeftGroup, in.left);
  group(kRightGroup, in.right);
  return out.str();
}

}  // namespace periskin
