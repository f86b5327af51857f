#include "skin/position_file.h"

#include <gtest/gtest.h>

#include <map>

#include "core/error.h"
#include "core/file_io.h"
#include "core/resources.h"
#include "skin/procedural_skin.h"
#include "support/test_support.h"

namespace periskin {
namespace {

namespace fs = std::filesystem;

// tests/fixtures/skin/quirky_l_hand.txt (written for this project): a left hand with
// the real files' quirks - tabs and spaces mixed, trailing spaces, some CRLF line
// ends, taxel2Repr spread over three lines with -1 and -2 markers, rows of zeros in
// two spellings. It has the index fingertip (slots 0-11, representative 9) and palm
// slots 96-107: 96-99 -> 99, 101-105 -> 101, slot 100 all zeros, 106 a thermal pad
// with a position (-1), 107 a thermal pad (-2).
fs::path quirky_hand() {
  return source_dir() / "tests/fixtures/skin/quirky_l_hand.txt";
}

const RobotModel& icub() {
  static const RobotModel m = RobotModel::icub_v2();
  return m;
}

TEST(PositionFile, ReadsTheQuirkyFixture) {
  const SkinPart p = read_skin_position_file(quirky_hand());
  EXPECT_EQ(p.id, SkinPartId::LeftHand);
  EXPECT_EQ(p.num_slots, 192);
  EXPECT_EQ(p.source, quirky_hand().string());
  ASSERT_EQ(p.taxels.size(), 21u);
  for (int s = 0; s < 12; ++s) ASSERT_NE(p.taxel_at_slot(s), nullptr) << s;
  for (int s : {96, 97, 98, 99, 101, 102, 103, 104, 105})
    EXPECT_NE(p.taxel_at_slot(s), nullptr) << s;
  for (int s : {100, 106, 107, 12, 143}) EXPECT_EQ(p.taxel_at_slot(s), nullptr) << s;
  EXPECT_EQ(p.virtual_taxels, (std::vector<int>{9, 99, 101}));
  EXPECT_EQ(p.taxel2repr[107], -2);
  EXPECT_EQ(p.taxel2repr[106], -1);
  EXPECT_EQ(p.taxel_at_slot(104)->representative, 101);
  const Taxel* t = p.taxel_at_slot(97);
  EXPECT_NEAR(t->position.x(), -0.0025, 1e-12);
  EXPECT_NEAR(t->position.y(), -0.0050, 1e-12);
  EXPECT_EQ(t->normal, Vec3(0, 0, -1));
  for (const Taxel& x : p.taxels) EXPECT_NEAR(x.normal.norm(), 1.0, 1e-12);
}

TEST(PositionFile, ExplicitIdOverridesTheName) {
  const SkinPart p = read_skin_position_file(quirky_hand(), SkinPartId::RightHand);
  EXPECT_EQ(p.id, SkinPartId::RightHand);
  EXPECT_EQ(p.name, "r_hand");
  EXPECT_EQ(p.link, "r_hand");
}

TEST(PositionFile, RoundTripsEveryProceduralPart) {
  const SkinModel skin = make_procedural_skin(icub());
  for (const SkinPart& p : skin.parts()) {
    const SkinPart back = parse_skin_position_file(format_skin_position_file(p), "mem.txt");
    EXPECT_EQ(back.id, p.id);
    EXPECT_EQ(back.taxel2repr, p.taxel2repr) << p.name;
    EXPECT_EQ(back.virtual_taxels, p.virtual_taxels) << p.name;
    ASSERT_EQ(back.taxels.size(), p.taxels.size()) << p.name;
    for (std::size_t i = 0; i < p.taxels.size(); ++i) {
      EXPECT_EQ(back.taxels[i].slot, p.taxels[i].slot);
      EXPECT_EQ(back.taxels[i].position, p.taxels[i].position);  // exact: shortest round-trip form
      EXPECT_LT((back.taxels[i].normal - p.taxels[i].normal).norm(), 1e-15);
      EXPECT_EQ(back.taxels[i].representative, p.taxels[i].representative);
    }
  }
}

TEST(PositionFile, WritesAtomicallyAndReadsBack) {
  testing::TempDir dir;
  const SkinPart p = make_procedural_part(icub(), SkinPartId::LeftForearm);
  const fs::path out = dir / "sub/l_forearm.txt";
  write_skin_position_file(out, p);
  write_skin_position_file(out, p);  // over an existing file
  int files = 0;
  for (const auto& e : fs::directory_iterator(out.parent_path())) files += e.is_regular_file();
  EXPECT_EQ(files, 1);  // no temporary left behind
  const SkinPart back = read_skin_position_file(out);
  EXPECT_EQ(back.taxels.size(), p.taxels.size());
  EXPECT_EQ(back.source, out.string());
}

TEST(PositionFile, EstimatesNormalsTheFileLeavesOut) {
  // A ring of taxels around the y axis (like a forearm) with zero normals.
  SkinPart ring;
  ring.id = SkinPartId::RightForearm;
  ring.num_slots = 384;
  int slot = 0;
  for (int row = 0; row < 6; ++row)
    for (int k = 0; k < 36; ++k, ++slot) {
      if (slot % 12 == 6 || slot % 12 == 10) continue;
      const double a = 2 * kPi * k / 36;
      ring.taxels.push_back({slot,
                             Vec3(0.035 * std::cos(a), 0.02 + 0.006 * row, 0.035 * std::sin(a)),
                             Vec3::UnitX(), -1});
    }
  ring.reindex();
  std::string text = format_skin_position_file(ring);
  // Blank the normals: keep the first three numbers of every row.
  std::string blanked;
  std::size_t pos = 0;
  bool rows = false;
  while (pos < text.size()) {
    const std::size_t end = text.find('\n', pos);
    std::string line = text.substr(pos, end - pos);
    if (rows) {
      std::istringstream in(line);
      double x, y, z;
      in >> x >> y >> z;
      line = std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(z) + " 0 0 0";
    }
    if (line == "[calibration]") rows = true;
    blanked += line + "\n";
    pos = end + 1;
  }
  const SkinPart p = parse_skin_position_file(blanked, "blank.txt");
  ASSERT_EQ(p.taxels.size(), ring.taxels.size());
  for (const Taxel& t : p.taxels) {
    const Vec3 radial = Vec3(t.position.x(), 0, t.position.z()).normalized();
    EXPECT_GT(t.normal.dot(radial), 0.95) << t.slot;
  }
}

// ---- malformed input: every error names file, line, column and field

std::string valid_text() {
  return format_skin_position_file(make_procedural_part(icub(), SkinPartId::LeftForearm));
}

// Replaces line `line` (1-based) of `text`.
std::string replace_line(const std::string& text, int line, const std::string& with) {
  std::size_t start = 0;
  for (int i = 1; i < line; ++i) start = text.find('\n', start) + 1;
  std::string out = text;
  out.replace(start, text.find('\n', start) - start, with);
  return out;
}

std::string line_of(const std::string& text, int line) {
  std::size_t start = 0;
  for (int i = 1; i < line; ++i) start = text.find('\n', start) + 1;
  return text.substr(start, text.find('\n', start) - start);
}

Error parse_error(const std::string& text) {
  try {
    parse_skin_position_file(text, "bad.txt");
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "no error";
  return Error("none");
}

// Line 6 is the first calibration row of a formatted file (name, sampling, taxel2Repr,
// blank, [calibration]).
constexpr int kFirstRow = 6;

TEST(PositionFileErrors, NonNumberIsLocated) {
  const std::string text = replace_line(valid_text(), kFirstRow + 2, "0.01 abc 0 0 0 1");
  const Error e = parse_error(text);
  EXPECT_EQ(e.where().file, "bad.txt");
  EXPECT_EQ(e.where().line, kFirstRow + 2);
  EXPECT_EQ(e.where().column, 6);
  EXPECT_EQ(e.where().field, "[calibration] row 2");
  EXPECT_NE(std::string(e.what()).find("bad.txt:8:"), std::string::npos) << e.what();
  EXPECT_NE(e.message().find("'abc'"), std::string::npos);
}

TEST(PositionFileErrors, NaNAndInfinityAreNotNumbers) {
  for (const char* bad : {"nan", "inf", "-inf"}) {
    const Error e =
        parse_error(replace_line(valid_text(), kFirstRow, std::string(bad) + " 0 0 0 0 1"));
    EXPECT_EQ(e.where().line, kFirstRow) << bad;
    EXPECT_EQ(e.where().column, 1) << bad;
  }
}

TEST(PositionFileErrors, WrongColumnCount) {
  const Error five = parse_error(replace_line(valid_text(), kFirstRow, "0 0 0 0 0"));
  EXPECT_EQ(five.where().line, kFirstRow);
  EXPECT_NE(five.message().find("found 5"), std::string::npos) << five.what();
  const Error seven = parse_error(replace_line(valid_text(), kFirstRow, "0 0 0 0 0 0 1"));
  EXPECT_EQ(seven.where().column, 13);  // the seventh number
}

TEST(PositionFileErrors, WrongRowCount) {
  std::string text = valid_text();
  text.erase(text.rfind('\n', text.size() - 2) + 1);  // drop the last row
  const Error e = parse_error(text);
  EXPECT_EQ(e.where().line, 5);  // the [calibration] line
  EXPECT_EQ(e.where().field, "[calibration]");
  EXPECT_NE(e.message().find("383 rows, expected 384"), std::string::npos) << e.what();
  const Error more = parse_error(valid_text() + "0 0 0 0 0 0\n");
  EXPECT_NE(more.message().find("385 rows"), std::string::npos) << more.what();
}

TEST(PositionFileErrors, MissingSectionOrName) {
  ASSERT_EQ(line_of(valid_text(), 5), "[calibration]");
  const Error no_cal = parse_error(replace_line(valid_text(), 5, ""));
  EXPECT_NE(no_cal.message().find("missing section [calibration]"), std::string::npos)
      << no_cal.what();
  EXPECT_EQ(no_cal.where().file, "bad.txt");
  EXPECT_EQ(no_cal.where().line, 6);  // the first row
  const std::string header_only = valid_text().substr(0, valid_text().find("[calibration]"));
  const Error at_end = parse_error(header_only);
  EXPECT_NE(at_end.message().find("missing section [calibration]"), std::string::npos);
  EXPECT_GT(at_end.where().line, 3);
  const Error no_name = parse_error(replace_line(valid_text(), 1, "nome l_forearm"));
  EXPECT_NE(no_name.message().find("missing 'name'"), std::string::npos) << no_name.what();
}

TEST(PositionFileErrors, BadName) {
  const Error e = parse_error(replace_line(valid_text(), 1, "name             l_leg"));
  EXPECT_EQ(e.where().line, 1);
  EXPECT_EQ(e.where().column, 18);
  EXPECT_EQ(e.where().field, "name");
  EXPECT_NE(e.message().find("'l_leg'"), std::string::npos);
  EXPECT_NE(e.message().find("l_forearm"), std::string::npos);  // lists the known names
  const Error twice = parse_error("name l_forearm\nname r_forearm\n" + valid_text());
  EXPECT_EQ(twice.where().line, 2);
}

TEST(PositionFileErrors, BadTaxel2Repr) {
  const std::string t2r = line_of(valid_text(), 3);
  ASSERT_EQ(t2r.rfind("taxel2Repr       (3 ", 0), 0u);
  auto with_first = [&](const std::string& first) {
    return replace_line(valid_text(), 3, "taxel2Repr       (" + first + t2r.substr(19));
  };
  const Error count =
      parse_error(replace_line(valid_text(), 3, "taxel2Repr       (" + t2r.substr(20)));
  EXPECT_EQ(count.where().line, 3);
  EXPECT_EQ(count.where().field, "taxel2Repr");
  EXPECT_NE(count.message().find("383 entries, expected 384"), std::string::npos) << count.what();
  const Error range = parse_error(with_first("400"));
  EXPECT_NE(range.message().find("'400'"), std::string::npos) << range.what();
  EXPECT_EQ(range.where().column, 19);
  const Error fraction = parse_error(with_first("3.5"));
  EXPECT_NE(fraction.message().find("'3.5'"), std::string::npos);
  const Error word = parse_error(with_first("x"));
  EXPECT_NE(word.message().find("'x'"), std::string::npos);
  const Error open = parse_error(replace_line(valid_text(), 3, t2r.substr(0, t2r.size() - 1)));
  EXPECT_NE(open.message().find("not closed before [calibration]"), std::string::npos)
      << open.what();
  EXPECT_EQ(open.where().line, 3);
  EXPECT_EQ(open.where().column, 18);
}

TEST(PositionFileErrors, AbsurdCoordinates) {
  const Error e = parse_error(replace_line(valid_text(), kFirstRow, "0 7 0 0 0 1"));
  EXPECT_EQ(e.where().column, 3);
  EXPECT_NE(e.message().find("y = 7"), std::string::npos) << e.what();
}

TEST(PositionFileErrors, UnreadableFileNamesIt) {
  try {
    read_skin_position_file("/nonexistent/dir/file.txt");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/file.txt"), std::string::npos);
  }
}

// ---- the real robot's files (../shared/data; skipped when absent)

struct RealFile {
  const char* file;
  SkinPartId id;
  std::size_t taxels;
};

TEST(PositionFileReal, EveryRealFileParsesWithItsCounts) {
  // Counts by the documented rule (rows not all zero, thermal pads excluded).
  const RealFile files[] = {
      {"left_forearm_V2.txt", SkinPartId::LeftForearm, 240},
      {"right_forearm_V2.txt", SkinPartId::RightForearm, 240},
      {"left_forearm_mesh.txt", SkinPartId::LeftForearm, 230},
      {"right_forearm_mesh.txt", SkinPartId::RightForearm, 230},
      {"left_forearm_nomesh.txt", SkinPartId::LeftForearm, 229},  // one row of zeros
      {"right_forearm_nomesh.txt", SkinPartId::RightForearm, 229},
      {"left_hand_V2_1.txt", SkinPartId::LeftHand, 44},
      {"right_hand_V2_1.txt", SkinPartId::RightHand, 44},
      {"left_arm_mesh.txt", SkinPartId::LeftUpperArm, 361},
      {"torso.txt", SkinPartId::Torso, 440}};
  for (const RealFile& f : files) {
    PERISKIN_REQUIRE_SHARED(path, std::string("icub-skin-positions/") + f.file);
    const SkinPart p = read_skin_position_file(path);
    EXPECT_EQ(p.id, f.id) << f.file;
    EXPECT_EQ(p.num_slots, skin_part_slots(f.id)) << f.file;
    EXPECT_EQ(p.taxels.size(), f.taxels) << f.file;
    for (const Taxel& t : p.taxels) {
      EXPECT_NEAR(t.normal.norm(), 1.0, 1e-9) << f.file << " slot " << t.slot;
      EXPECT_TRUE(all_finite(t.position));
    }
  }
}

TEST(PositionFileReal, VirtualTaxelsAreTheReferences) {
  PERISKIN_REQUIRE_SHARED(forearm, "icub-skin-positions/left_forearm_V2.txt");
  std::vector<int> v2;
  for (int k = 0; k < 16; ++k) v2.push_back(12 * k + 3);
  for (int k : {16, 17, 19, 22, 24, 25, 28, 29}) v2.push_back(12 * k + 3);
  EXPECT_EQ(read_skin_position_file(forearm).virtual_taxels, v2);
  PERISKIN_REQUIRE_SHARED(left, "icub-skin-positions/left_hand_V2_1.txt");
  PERISKIN_REQUIRE_SHARED(right, "icub-skin-positions/right_hand_V2_1.txt");
  // The fingertip representatives (9, 21, ...) have no positions in these files.
  EXPECT_EQ(read_skin_position_file(left).virtual_taxels,
            (std::vector<int>{99, 101, 109, 122, 134}));
  EXPECT_EQ(read_skin_position_file(right).virtual_taxels,
            (std::vector<int>{101, 103, 118, 124, 137}));
  PERISKIN_REQUIRE_SHARED(torso, "icub-skin-positions/torso.txt");
  EXPECT_EQ(read_skin_position_file(torso).virtual_taxels.size(), 44u);
}

TEST(PositionFileReal, NomeshNormalsAreEstimatedOutward) {
  PERISKIN_REQUIRE_SHARED(path, "icub-skin-positions/left_forearm_nomesh.txt");
  const SkinPart p = read_skin_position_file(path);
  int outward = 0;
  for (const Taxel& t : p.taxels)
    outward += t.normal.dot(Vec3(t.position.x(), 0, t.position.z())) > 0;
  EXPECT_GT(outward, 0.95 * static_cast<double>(p.taxels.size()));
}

TEST(PositionFileReal, RoundTripsARealFile) {
  PERISKIN_REQUIRE_SHARED(path, "icub-skin-positions/torso.txt");
  const SkinPart p = read_skin_position_file(path);
  const SkinPart back = parse_skin_position_file(format_skin_position_file(p), "again.txt");
  ASSERT_EQ(back.taxels.size(), p.taxels.size());
  for (std::size_t i = 0; i < p.taxels.size(); ++i) {
    EXPECT_EQ(back.taxels[i].position, p.taxels[i].position);
    EXPECT_EQ(back.taxels[i].representative, p.taxels[i].representative);
  }
  EXPECT_EQ(back.taxel2repr, p.taxel2repr);  // -2 markers kept
}

TEST(PositionFileReal, ReplacesOneProceduralPart) {
  PERISKIN_REQUIRE_SHARED(path, "icub-skin-positions/left_forearm_V2.txt");
  SkinModel skin = make_procedural_skin(icub());
  const int before = skin.total_taxels();
  const std::size_t right_before = skin.find(SkinPartId::RightForearm)->taxels.size();
  skin.replace(read_skin_position_file(path));
  EXPECT_EQ(skin.parts().size(), 7u);
  EXPECT_EQ(skin.find(SkinPartId::LeftForearm)->source, path.string());
  EXPECT_EQ(skin.find(SkinPartId::RightForearm)->source, "procedural");
  EXPECT_EQ(skin.find(SkinPartId::RightForearm)->taxels.size(), right_before);
  EXPECT_EQ(skin.total_taxels(), before);  // 240 for 240
}


}  // namespace
}  // namespace periskin
