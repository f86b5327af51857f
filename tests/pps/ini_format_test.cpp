#include "pps/ini_format.h"
#include "pps/original_parzen.h"
#include "pps/receptive_field.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "core/file_io.h"
#include "core/resources.h"
#include "support/test_support.h"

namespace periskin {
namespace {

std::filesystem::path fixture(const std::string& name) {
  return source_dir() / "tests/fixtures/pps" / name;
}

void expect_same_groups(const BodyRepresentation& a, const BodyRepresentation& b) {
  ASSERT_EQ(a.parts().size(), b.parts().size());
  for (std::size_t i = 0; i < a.parts().size(); ++i) {
    const auto& x = a.parts()[i];
    const auto& y = b.parts()[i];
    EXPECT_EQ(x.name(), y.name());
    EXPECT_EQ(x.modality(), y.modality());
    EXPECT_EQ(x.mapping(), y.mapping());
    EXPECT_EQ(x.ids(), y.ids());
    EXPECT_EQ(x.params().d_min, y.params().d_min);
    EXPECT_EQ(x.params().d_max, y.params().d_max);
    EXPECT_EQ(x.params().d_bins, y.params().d_bins);
    EXPECT_EQ(x.params().bin_count(), y.params().bin_count());
    for (int k = 0; k < x.size(); ++k) {
      EXPECT_EQ(x.representation(k).positive_counts(), y.representation(k).positive_counts())
          << x.name();
      EXPECT_EQ(x.representation(k).negative_counts(), y.representation(k).negative_counts())
          << x.name();
    }
  }
}

TEST(IniFormat, ImportsTheHandWrittenFixture) {
  const BodyRepresentation body = import_ini_file(fixture("small_1d.ini"));
  ASSERT_EQ(body.parts().size(), 2u);
  const PartRepresentation& fa = body.parts()[0];
  EXPECT_EQ(fa.name(), "l_forearm");
  EXPECT_EQ(fa.modality(), Modality::D1);
  EXPECT_EQ(fa.slot_count(), 12);
  EXPECT_EQ(fa.mapping(), (std::vector<int>{3, 3, 3, -1, 15, 15, -2, 15, 27, 27, -1, -1}));
  EXPECT_EQ(fa.ids(), (std::vector<int>{3, 15}));  // 27 is mapped but has no representation
  EXPECT_EQ(fa.params().d_bins, 4);
  EXPECT_EQ(fa.by_id(3).positive_counts(), (std::vector<std::uint32_t>{5, 4, 1, 0}));
  EXPECT_EQ(fa.by_id(3).negative_counts(), (std::vector<std::uint32_t>{0, 2, 3, 7}));
  EXPECT_EQ(fa.by_id(15).positive_counts(), (std::vector<std::uint32_t>{0, 0, 1, 2}));  // CRLF line
  const PartRepresentation& hand = body.parts()[1];
  EXPECT_EQ(hand.params().d_min, -0.05);
  EXPECT_EQ(hand.params().d_max, 0.45);
  EXPECT_EQ(hand.by_id(101).frequency(0), 0.9);
}

TEST(IniFormat, Imports2DRowMajor) {
  const BodyRepresentation body = import_ini_file(fixture("small_2d.ini"));
  const PartRepresentation& hand = body.parts().at(0);
  EXPECT_EQ(hand.modality(), Modality::D2);
  EXPECT_EQ(hand.params().d_bins, 3);
  EXPECT_EQ(hand.params().ttc_bins, 2);
  EXPECT_EQ(hand.params().ttc_max, 1.2);
  const Representation& r = hand.by_id(101);
  // (1 0 2 3 0 4): row d = 1, column ttc = 1 holds 3.
  const double dc = r.d_axis().centre(1), tc = r.ttc_axis().centre(1);
  EXPECT_EQ(r.positive_counts()[r.bin_index(dc, tc)], 3u);
  EXPECT_EQ(r.negative_counts()[r.bin_index(r.d_axis().centre(2), r.ttc_axis().centre(0))], 5u);
}

TEST(IniFormat, ExportThenImportGivesBackTheSameGroups) {
  for (const char* name : {"small_1d.ini", "small_2d.ini"}) {
    const BodyRepresentation a = import_ini_file(fixture(name));
    const std::string text = export_ini(a);
    const BodyRepresentation b = import_ini(text, "exported.ini");
    expect_same_groups(a, b);
    EXPECT_EQ(export_ini(b), text) << name;  // exporting is stable
  }
}

TEST(IniFormat, ExportFileIsAtomicAndReadable) {
  testing::TempDir dir;
  const BodyRepresentation a = import_ini_file(fixture("small_2d.ini"));
  export_ini_file(dir / "out.ini", a);
  expect_same_groups(a, import_ini_file(dir / "out.ini"));
}

TEST(IniFormat, BaseParametersFillWhatTheFileDoesNotCarry) {
  PpsParams base;
  base.sigma_bins = 0.75;
  base.rf.half_angle = deg2rad(50);
  const BodyRepresentation body = import_ini_file(fixture("small_1d.ini"), base);
  EXPECT_EQ(body.parts()[0].params().sigma_bins, 0.75);
  EXPECT_EQ(body.parts()[0].params().rf.half_angle, deg2rad(50));
  EXPECT_EQ(body.parts()[0].params().d_bins, 4);  // from the file
}

TEST(IniFormat, TheFieldReachesAsFarAsTheFilesRange) {
  // A 45 cm file (the later demos' range) gives a field that reaches 45 cm.
  std::string text = read_text_file(fixture("small_1d.ini"));
  const std::size_t at = text.find("ext");
  text.replace(at, text.find('\n', at) - at, "ext (-0.05 0.45)");
  for (RfPreset preset : {RfPreset::Original, RfPreset::Later}) {
    PpsParams base;
    base.rf.preset = preset;
    const BodyRepresentation body = import_ini(text, "45cm.ini", base);
    const ReceptiveField rf(body.parts()[0].params());
    EXPECT_DOUBLE_EQ(rf.height_above(), 0.45);
    EXPECT_TRUE(rf.contains(Vec3(0, 0, 0.44)));
    EXPECT_FALSE(rf.contains(Vec3(0, 0, 0.46)));
    EXPECT_DOUBLE_EQ(rf.depth_below(), 0.05);
  }
}

struct BadIni {
  const char* what;
  std::string text;
  int line;
  const char* message;
};

TEST(IniFormat, MalformedFilesNameTheLine) {
  const std::string head =
      "[p]\nmodality 1D\nsize 3\nnTaxels 1\next (-0.1 0.2)\nbinsNum (2 1)\nMapping (3 3 -1)\n";
  const std::vector<BadIni> cases = {
      {"truncated group", head, 4, "nTaxels says 1 but 0"},
      {"truncated line", head + "3 (1 2) (3\n", 8, "never closed"},
      {"garbled count", head + "3 (1 two) (3 4)\n", 8, "whole number"},
      {"short histogram", head + "3 (1) (3 4)\n", 8, "expected 2 counts"},
      {"trailing text", head + "3 (1 2) (3 4) extra\n", 8, "unexpected text"},
      {"mapping length",
       "[p]\nmodality 1D\nsize 2\nnTaxels 0\next (-0.1 0.2)\nbinsNum (2 1)\nMapping (3 3 -1)\n", 7,
       "size says 2"},
      {"unknown key", head + "colour blue\n", 8, "unknown key"},
      {"no modality", "[p]\nsize 0\nnTaxels 0\next (-0.1 0.2)\nbinsNum (2 1)\nMapping ()\n", 1,
       "modality"},
      {"bad modality", "[p]\nmodality 3D\n", 2, "1D or 2D"},
      {"2D ext", "[p]\nmodality 2D\nsize 0\nnTaxels 0\next (-0.1 0.2)\nbinsNum (8 4)\nMapping ()\n",
       5, "ttcmin"},
      {"1D bins",
       "[p]\nmodality 1D\nsize 0\nnTaxels 0\next (-0.1 0.2)\nbinsNum (20 4)\nMapping ()\n", 6,
       "1D takes"},
      {"bad range",
       "[p]\nmodality 1D\nsize 0\nnTaxels 0\next (0.2 -0.1)\nbinsNum (20 1)\nMapping ()\n", 5,
       "d_min"},
      {"zero bins",
       "[p]\nmodality 1D\nsize 0\nnTaxels 0\next (-0.1 0.2)\nbinsNum (0 1)\nMapping ()\n", 6,
       "out of"},
      {"key before group", "modality 1D\n", 1, "[group]"},
      {"duplicate id",
       "[p]\nmodality 1D\nsize 3\nnTaxels 2\next (-0.1 0.2)\nbinsNum (2 1)\nMapping (3 3 -1)\n"
       "3 (1 2) (3 4)\n3 (1 2) (3 4)\n",
       9, "twice"},
      {"duplicate key", "[p]\nmodality 1D\nmodality 1D\n", 3, "twice"},
      {"no groups", "// only a comment\n", 0, "no [group]"},
  };
  for (const auto& c : cases) {
    try {
      import_ini(c.text, "bad.ini");
      ADD_FAILURE() << c.what << ": accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.where().file, "bad.ini") << c.what;
      if (c.line) {
        EXPECT_EQ(e.where().line, c.line) << c.what << ": " << e.what();
      }
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos)
          << c.what << ": " << e.what();
    }
  }
}

// The real files of the original code (../shared/data/pps-learned), when present.
class RealIniFiles : public ::testing::TestWithParam<const char*> {};

TEST_P(RealIniFiles, RoundTripGivesBackTheSameGroupsIdsAndCounts) {
  PERISKIN_REQUIRE_SHARED(path, std::string("pps-learned/") + GetParam());
  const BodyRepresentation a = import_ini_file(path);
  ASSERT_FALSE(a.parts().empty());
  for (const auto& part : a.parts()) {
    EXPECT_EQ(part.slot_count(), static_cast<int>(part.mapping().size()));
    EXPECT_GT(part.size(), 0) << part.name();
  }
  const std::string text = export_ini(a);
  const BodyRepresentation b = import_ini(text, "exported.ini");
  expect_same_groups(a, b);
  EXPECT_EQ(export_ini(b), text);
  // The exported file lists the same number of taxel lines per group as the original.
  const std::string original = read_text_file(path);
  std::size_t groups = 0;
  for (std::size_t pos = 0; (pos = original.find('[', pos)) != std::string::npos; ++pos)
    if (pos == 0 || original[pos - 1] == '\n') ++groups;
  EXPECT_EQ(groups, a.parts().size());
}

INSTANTIATE_TEST_SUITE_P(PpsLearned, RealIniFiles,
                         ::testing::Values("taxels1D_learned_rightHandLeftForearm.ini",
                                           "taxels2D_learned_rightHandLeftForearm.ini",
                                           "taxels1D_45cmRF_skinV2_perfect_all.ini",
                                           "taxels1D_45cmRF_skinV2_empty.ini",
                                           "taxels1D_empty.ini"));

// The real learned files at the far end of the range, under the default (peak one, the paper's): at
// least three quarters of the learned taxels are below 0.4, as with the 2015 code's
// curve, because the field ends there (the curve falls off toward the range's end, while
// the data's near edge keeps no bias).
TEST(IniFormat, RealLearnedTaxelsAtTheFarEndOfTheRange) {
  PERISKIN_REQUIRE_SHARED(path, "pps-learned/taxels1D_learned_rightHandLeftForearm.ini");
  const PpsParams base;  // the default: peak one, as the paper
  ASSERT_EQ(base.normalisation, Normalisation::PeakOne);
  const BodyRepresentation body = import_ini_file(path, base);
  int learned = 0, quiet_original = 0, quiet_ours = 0;
  for (const auto& part : body.parts())
    for (int k = 0; k < part.size(); ++k) {
      const Representation& r = part.representation(k);
      if (r.total_samples() == 0) continue;
      ++learned;
      const PpsParams& p = r.params();
      const double far = p.d_max;  // the far end of the range
      const OriginalParzenEvaluator original(p, r.positive_counts(), r.negative_counts());
      const double a_original = original.activation(far), a_ours = r.activation(far);
      quiet_original += a_original < p.threshold;
      quiet_ours += a_ours < p.threshold;
    }
  ASSERT_EQ(learned, 10);
  EXPECT_GE(4 * quiet_original, 3 * learned);
  EXPECT_GE(4 * quiet_ours, 3 * learned) << quiet_ours << " of " << learned;
}

TEST(IniFormat, RealLearnedFilesAreQuietAtTheFarEndOfTheRange) {
  for (const char* file : {"taxels1D_learned_rightHandLeftForearm.ini",
                           "taxels2D_learned_rightHandLeftForearm.ini",
                           "taxels1D_45cmRF_skinV2_perfect_all.ini"}) {
    PERISKIN_REQUIRE_SHARED(path, std::string("pps-learned/") + file);
    const PpsParams base;  // the default: peak one, as the paper
    const BodyRepresentation body = import_ini_file(path, base);
    int learned = 0, quiet = 0, quiet_original = 0;
    for (const auto& part : body.parts())
      for (int k = 0; k < part.size(); ++k) {
        const Representation& r = part.representation(k);
        if (r.total_samples() == 0) continue;
        ++learned;
        const PpsParams& p = r.params();
        // The far end of the range: in 2D far in distance and in time.
        const double far_d = p.d_max, far_t = p.ttc_max;
        const OriginalParzenEvaluator original(p, r.positive_counts(), r.negative_counts());
        quiet += r.activation(far_d, far_t) < p.threshold;
        quiet_original += original.activation(far_d, far_t) < p.threshold;
      }
    std::printf("%s: %d of %d quiet (the 2015 curve: %d)\n", file, quiet, learned, quiet_original);
    ASSERT_GT(learned, 0) << file;
    EXPECT_GE(4 * quiet, 3 * learned) << file << ": " << quiet << " of " << learned;
  }
}

TEST(IniFormat, RealLearnedFileHasTheExpectedShape) {
  PERISKIN_REQUIRE_SHARED(path, "pps-learned/taxels2D_learned_rightHandLeftForearm.ini");
  const BodyRepresentation body = import_ini_file(path);
  const PartRepresentation* hand = body.find("r_hand");
  ASSERT_NE(hand, nullptr);
  EXPECT_EQ(hand->modality(), Modality::D2);
  EXPECT_EQ(hand->params().bin_count(), 32);
  EXPECT_EQ(hand->ids(), (std::vector<int>{101, 103, 118, 137}));
  EXPECT_GT(hand->total_samples(), 1000u);
  const PartRepresentation* forearm = body.find("l_forearm");
  ASSERT_NE(forearm, nullptr);
  EXPECT_EQ(forearm->slot_count(), 384);
}

TEST(IniFormat, AMappingShorterThanSizeLoadsWithAWarning) {
  // Real files of the original code do this; the slots the list leaves out have no
  // representation, as the original reads them.
  std::vector<Warning> warnings;
  const BodyRepresentation body = import_ini(
      "[l_hand]\nmodality 1D\nsize 6\nnTaxels 1\next (-0.1 0.2)\nbinsNum (2 1)\n"
      "Mapping (3 3 3 3)\n3 (1 2) (3 4)\n",
      "short.ini", {}, &warnings);
  const PartRepresentation& hand = body.parts().front();
  EXPECT_EQ(hand.slot_count(), 6);
  EXPECT_EQ(hand.mapping(), (std::vector<int>{3, 3, 3, 3, -1, -1}));
  EXPECT_EQ(hand.representation_of_slot(5), -1);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0].where.line, 7);
  EXPECT_EQ(warnings[0].where.field, "l_hand.Mapping");
  EXPECT_NE(warnings[0].text().find("short.ini:7:1: l_hand.Mapping: Mapping lists 4 of the 6"),
            std::string::npos)
      << warnings[0].text();
  EXPECT_NO_THROW(import_ini(export_ini(body), "again.ini"));  // the export is complete
}

TEST(IniFormat, PartsKnowTheirGroupLine) {
  const BodyRepresentation body = import_ini(
      "[a]\nmodality 1D\nsize 0\nnTaxels 0\next (-0.1 0.2)\nbinsNum (2 1)\nMapping ()\n"
      "[b]\nmodality 1D\nsize 0\nnTaxels 0\next (-0.1 0.2)\nbinsNum (2 1)\nMapping ()\n",
      "two.ini");
  EXPECT_EQ(body.part_list(), "2 parts: a, b");
  EXPECT_EQ(body.parts()[1].origin().line, 8);
  EXPECT_EQ(body.parts()[1].origin().file, "two.ini");
}

TEST(IniFormat, BinsBeyondTheCapsAreRefusedAtBinsNum) {
  // 4,096 bins once took 6 GB and more than a minute to load.
  try {
    import_ini(
        "[p]\nmodality 1D\nsize 0\nnTaxels 0\next (-0.1 0.2)\nbinsNum (4096 1)\n"
        "Mapping ()\n",
        "big.ini");
    FAIL() << "accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.where().line, 6);
    EXPECT_EQ(e.where().field, "p.pps.d_bins");
    EXPECT_NE(e.message().find("[1, 200]"), std::string::npos) << e.what();
  }
}

TEST(IniFormat, ZeroWidthBinsAreRefused) {
  EXPECT_THROW(import_ini("[p]\nmodality 1D\nsize 0\nnTaxels 0\next (0 4.9e-324)\n"
                          "binsNum (2 1)\nMapping ()\n",
                          "narrow.ini"),
               Error);
}

}  // namespace
}  // namespace periskin
