#include "render/screenshot_check.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "core/error.h"
#include "core/resources.h"

namespace periskin::testing {

namespace fs = std::filesystem;

fs::path golden_path(const std::string& relative) {
  return source_dir() / "screenshots" / relative;
}

bool updating_goldens() {
  const char* v = std::getenv("PERISKIN_UPDATE_GOLDENS");
  return v && std::strcmp(v, "1") == 0;
}

namespace {
// "render/taxels.png" -> "render_taxels": failure files of different goldens never collide.
std::string stem_for(const fs::path& golden_file) {
  const fs::path shots = source_dir() / "screenshots";
  fs::path rel = golden_file.lexically_relative(shots);
  if (rel.empty() || *rel.begin() == "..") rel = golden_file.filename();
  std::string s = rel.replace_extension().string();
  for (char& c : s)
    if (c == '/' || c == '\\') c = '_';
  return s;
}

std::string figures(const ImageDiff& d, const ImageTolerance& t) {
  char text[256];
  std::snprintf(
      text, sizeof text,
      "worst channel diff %d (limit %d), differing pixels %.4f%% (limit %.4f%%, noise floor "
      "%d), mean diff %.3f",
      d.worst_channel_diff, t.max_channel_diff, 100 * d.differing_share,
      100 * t.max_differing_share, t.noise_floor, d.mean_abs_diff);
  return text;
}
}  // namespace

::testing::AssertionResult matches_golden(const Image& actual, const std::string& relative,
                                          const ImageTolerance& tolerance) {
  return matches_golden_file(actual, golden_path(relative), tolerance);
}

::testing::AssertionResult matches_golden_file(const Image& actual, const fs::path& golden_file,
                                               const ImageTolerance& tolerance) {
  try {
    if (updating_goldens()) {
      write_png(golden_file, actual);
      return ::testing::AssertionSuccess() << "golden rewritten: " << golden_file;
    }
    const fs::path out_dir = fs::current_path() / "screenshot-failures";
    const fs::path actual_file = out_dir / (stem_for(golden_file) + ".actual.png");
    const fs::path diff_file = out_dir / (stem_for(golden_file) + ".diff.png");
    std::error_code ec;
    if (!fs::exists(golden_file, ec)) {
      write_png(actual_file, actual);
      return ::testing::AssertionFailure()
             << "no golden " << golden_file << "; actual written to " << actual_file
             << "; run with PERISKIN_UPDATE_GOLDENS=1 to accept it";
    }
    const Image golden = read_png(golden_file);
    const ImageDiff diff = compare_images(actual, golden, tolerance);
    if (diff.passes(tolerance)) return ::testing::AssertionSuccess() << figures(diff, tolerance);
    write_png(actual_file, actual);
    if (diff.same_size) write_png(diff_file, diff.diff);
    auto failure = ::testing::AssertionFailure();
    if (!diff.same_size)
      failure << "size " << actual.width << "x" << actual.height << " differs from the golden's "
              << golden.width << "x" << golden.height << "; ";
    else
      failure << figures(diff, tolerance) << "; diff " << diff_file << "; ";
    return failure << "actual " << actual_file << " vs golden " << golden_file
                   << " (PERISKIN_UPDATE_GOLDENS=1 accepts the new look)";
  } catch (const Error& e) {
    return ::testing::AssertionFailure() << e.what();
  }
}

}  // namespace periskin::testing
