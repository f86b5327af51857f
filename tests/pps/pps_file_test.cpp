#include "pps/pps_file.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "core/file_io.h"
#include "core/resources.h"
#include "core/rng.h"
#include "support/test_support.h"

namespace periskin {
namespace {

BodyRepresentation sample_body() {
  Rng rng(9);
  BodyRepresentation body;
  PpsParams p1;
  p1.rf.half_angle = deg2rad(37.5);
  p1.rf.below_skin = BelowSkin::Mirrored;
  p1.sigma_bins = 0.75;
  p1.normalisation = Normalisation::PeakOne;
  p1.use_object_radius = false;
  p1.min_bin_samples = 3;
  PartRepresentation a("l_forearm", p1, {3, 3, -1, 15, -2}, {3, 15});
  PpsParams p2 = PpsParams::two_dimensional();
  p2.ttc_max = 3.0;
  p2.rf.shape = RfShape::SphericalSector;
  PartRepresentation b("r_hand", p2, {101, 101}, {101});
  for (PartRepresentation* part : {&a, &b})
    for (int k = 0; k < part->size(); ++k) {
      const int n = part->params().bin_count();
      std::vector<std::uint32_t> pos(n), neg(n);
      for (auto& c : pos) c = static_cast<std::uint32_t>(rng.uniform_int(0, 1000));
      for (auto& c : neg) c = static_cast<std::uint32_t>(rng.uniform_int(0, 1000));
      part->representation(k).set_counts(pos, neg);
    }
  body.add(a);
  body.add(b);
  return body;
}

void expect_same(const BodyRepresentation& x, const BodyRepresentation& y) {
  ASSERT_EQ(x.parts().size(), y.parts().size());
  for (std::size_t i = 0; i < x.parts().size(); ++i) {
    const PartRepresentation& a = x.parts()[i];
    const PartRepresentation& b = y.parts()[i];
    EXPECT_EQ(a.name(), b.name());
    EXPECT_EQ(a.mapping(), b.mapping());
    EXPECT_EQ(a.ids(), b.ids());
    const PpsParams &p = a.params(), &q = b.params();
    EXPECT_EQ(p.modality, q.modality);
    EXPECT_EQ(p.rf.shape, q.rf.shape);
    EXPECT_EQ(p.rf.below_skin, q.rf.below_skin);
    EXPECT_NEAR(p.rf.half_angle, q.rf.half_angle, 1e-15);
    EXPECT_EQ(p.rf.apex_offset, q.rf.apex_offset);
    EXPECT_EQ(p.rf.extent, q.rf.extent);
    EXPECT_EQ(p.rf.depth, q.rf.depth);
    EXPECT_EQ(p.d_min, q.d_min);
    EXPECT_EQ(p.d_max, q.d_max);
    EXPECT_EQ(p.d_bins, q.d_bins);
    EXPECT_EQ(p.ttc_min, q.ttc_min);
    EXPECT_EQ(p.ttc_max, q.ttc_max);
    EXPECT_EQ(p.ttc_bins, q.ttc_bins);
    EXPECT_EQ(p.sigma_bins, q.sigma_bins);
    EXPECT_EQ(p.normalisation, q.normalisation);
    EXPECT_EQ(p.min_bin_samples, q.min_bin_samples);
    EXPECT_EQ(p.buffer_length, q.buffer_length);
    EXPECT_EQ(p.sample_step, q.sample_step);
    EXPECT_EQ(p.idle_clear, q.idle_clear);
    EXPECT_EQ(p.threshold, q.threshold);
    EXPECT_EQ(p.use_object_radius, q.use_object_radius);
    for (int k = 0; k < a.size(); ++k) {
      EXPECT_EQ(a.representation(k).positive_counts(), b.representation(k).positive_counts());
      EXPECT_EQ(a.representation(k).negative_counts(), b.representation(k).negative_counts());
    }
  }
}

TEST(PpsFile, RoundTripKeepsParametersAndCounts) {
  const BodyRepresentation body = sample_body();
  const std::string text = format_representation(body);
  const BodyRepresentation back = parse_representation(text, "mem.pps");
  expect_same(body, back);
  EXPECT_EQ(format_representation(back), text);
}

TEST(PpsFile, KeepsTheReceptiveFieldPresetAndReadsOlderFilesAsCustom) {
  BodyRepresentation body = sample_body();
  PpsParams p = body.parts()[0].params();
  p.rf.preset = RfPreset::Later;
  p.fields = TaxelFields::Virtual;
  body.add(PartRepresentation("r_hand", p, {-1, 4, 4}, {4}));
  const std::string text = format_representation(body);
  EXPECT_NE(text.find("rf_preset later"), std::string::npos);
  const BodyRepresentation back = parse_representation(text, "again.pps");
  EXPECT_EQ(back.find("r_hand")->params().rf.preset, RfPreset::Later);
  EXPECT_EQ(back.find("r_hand")->params().fields, TaxelFields::Virtual);
  // A file written before the presets existed spells its field out: custom.
  std::string old = text;
  for (const char* key : {"rf_preset ", "fields "})
    for (std::size_t at; (at = old.find(key)) != std::string::npos;)
      old.erase(at, old.find('\n', at) - at + 1);
  // The checksum covers the deletion; a file written so (version 2 before the presets)
  // carries the checksum of its own lines, the one the error gives.
  std::string signed_old;
  try {
    parse_representation(old, "old.pps");
    ADD_FAILURE() << "the checksum missed two deleted lines";
  } catch (const Error& e) {
    const std::string m = e.message(), tag = "write checksum ";
    ASSERT_NE(m.find(tag), std::string::npos) << e.what();
    const std::string sum = m.substr(m.find(tag) + tag.size(), 16);
    const auto at = old.find("\nchecksum ") + 10;
    signed_old = old.replace(at, old.find('\n', at) - at, sum);
  }
  const BodyRepresentation older = parse_representation(signed_old, "old.pps");
  for (const auto& part : older.parts())
    EXPECT_EQ(part.params().rf.preset, RfPreset::Custom) << part.name();
  for (const auto& part : older.parts()) EXPECT_EQ(part.params().fields, TaxelFields::EveryTaxel);
  std::string bad = text;
  bad.replace(bad.find("rf_preset later"), 15, "rf_preset wide");
  EXPECT_THROW(parse_representation(bad, "bad.pps"), Error);
}

TEST(PpsFile, SaveAndLoadThroughAFileAtomically) {
  testing::TempDir dir;
  const BodyRepresentation body = sample_body();
  save_representation(dir / "learned.pps", body);
  expect_same(body, load_representation(dir / "learned.pps"));
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, 1);  // no temporary left behind
}

TEST(PpsFile, FailedLoadLeavesTheTargetUntouched) {
  testing::TempDir dir;
  BodyRepresentation target = sample_body();
  const std::string before = format_representation(target);
  std::string text = before;
  text.resize(text.size() / 2);  // truncated
  write_file_atomic(dir / "bad.pps", text);
  EXPECT_THROW(load_representation_into(dir / "bad.pps", target), Error);
  EXPECT_EQ(format_representation(target), before);
  EXPECT_THROW(load_representation_into(dir / "missing.pps", target), Error);
  EXPECT_EQ(format_representation(target), before);
  save_representation(dir / "good.pps", BodyRepresentation{});
  load_representation_into(dir / "good.pps", target);
  EXPECT_TRUE(target.parts().empty());
}

TEST(PpsFile, HandWrittenFixtureLoads) {
  const auto path = source_dir() / "tests/fixtures/pps/representation_v1.pps";
  const BodyRepresentation body = load_representation(path);
  ASSERT_EQ(body.parts().size(), 2u);
  const PartRepresentation& hand = body.parts()[0];
  EXPECT_EQ(hand.name(), "l_hand");
  EXPECT_EQ(hand.params().rf.shape, RfShape::SphericalSector);
  EXPECT_EQ(hand.params().rf.below_skin, BelowSkin::Mirrored);
  EXPECT_NEAR(rad2deg(hand.params().rf.half_angle), 50.0, 1e-12);
  EXPECT_EQ(hand.params().normalisation, Normalisation::PeakOne);
  EXPECT_EQ(hand.params().d_bins, 5);
  EXPECT_EQ(hand.params().sample_step, PpsParams{}.sample_step);  // not given: default
  EXPECT_EQ(hand.mapping(), (std::vector<int>{99, 99, 101, -1}));
  EXPECT_EQ(hand.by_id(99).positive_counts(), (std::vector<std::uint32_t>{1, 2, 3, 4, 5}));
  EXPECT_EQ(hand.by_id(101).negative_counts(), (std::vector<std::uint32_t>{0, 0, 0, 0, 0}));
  const PartRepresentation& torso = body.parts()[1];
  EXPECT_EQ(torso.modality(), Modality::D2);
  EXPECT_EQ(torso.params().bin_count(), 6);
  EXPECT_EQ(torso.by_id(3).positive_counts()[5], 2u);
}

struct BadFile {
  const char* what;
  std::string text;
  int line;             // expected line of the error (0: do not check)
  const char* message;  // a piece of the expected message
};

TEST(PpsFile, MalformedFilesNameTheLine) {
  const std::string head = "periskin_pps 1\npart p\nd_bins 2\n";
  const std::vector<BadFile> cases = {
      {"empty", "", 0, "empty file"},
      {"not ours", "[l_hand]\nmodality 1D\n", 1, "not a Periskin"},
      {"version", "periskin_pps 3\nend\n", 1, "unsupported version"},
      {"no end", head + "taxel 3 (1 2) (3 4)\nend_part\n", 0, "truncated"},
      {"no end_part", head + "taxel 3 (1 2) (3 4)\nend\n", 5, "'end_part'"},
      {"cut in a part", head + "taxel 3 (1 2) (3 4)\n", 2, "never closed"},
      {"garbled count", head + "taxel 3 (1 x) (3 4)\nend_part\nend\n", 4, "whole number"},
      {"negative count", head + "taxel 3 (1 -1) (3 4)\nend_part\nend\n", 4, "out of"},
      {"fractional count", head + "taxel 3 (1 0.5) (3 4)\nend_part\nend\n", 4, "whole number"},
      {"unclosed list", head + "taxel 3 (1 2 (3 4)\nend_part\nend\n", 4, ""},
      {"wrong length", head + "taxel 3 (1 2 3) (3 4 5)\nend_part\nend\n", 4, "expected 2 counts"},
      {"unknown key", head + "colour red\nend_part\nend\n", 4, "unknown key"},
      {"duplicate key", head + "d_bins 3\nend_part\nend\n", 4, "twice"},
      {"duplicate taxel", head + "taxel 3 (1 2) (3 4)\ntaxel 3 (1 2) (3 4)\nend_part\nend\n", 5,
       "twice"},
      {"bad params", "periskin_pps 1\npart p\nd_bins 0\nend_part\nend\n", 2, ""},
      {"bad modality", head + "modality 3D\nend_part\nend\n", 4, "1D or 2D"},
      {"text after end", head + "end_part\nend\npart q\n", 6, "after 'end'"},
      {"duplicate part", head + "end_part\npart p\nend_part\nend\n", 5, "twice"},
  };
  for (const auto& c : cases) {
    try {
      parse_representation(c.text, "bad.pps");
      ADD_FAILURE() << c.what << ": accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.where().file, "bad.pps") << c.what;
      if (c.line) {
        EXPECT_EQ(e.where().line, c.line) << c.what << ": " << e.what();
      }
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos)
          << c.what << ": " << e.what();
    }
  }
}

TEST(PpsFile, BadParametersNameTheField) {
  try {
    parse_representation("periskin_pps 1\npart p\nsigma_bins -2\nend_part\nend\n", "x.pps");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.where().field, "pps.sigma_bins");
    EXPECT_EQ(e.where().line, 2);
  }
}

// ---- version 2: what a deleted or edited line can no longer hide -------------------------------
std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (std::size_t end; (end = text.find('\n', start)) != std::string::npos; start = end + 1)
    out.push_back(text.substr(start, end - start));
  return out;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

Error load_error(const std::string& text) {
  try {
    parse_representation(text, "edited.pps");
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return Error("none");
}

TEST(PpsFileVersion2, StatesItsCountsAndAChecksum) {
  const std::string text = format_representation(sample_body());
  EXPECT_NE(text.find("periskin_pps 2\nparts 2\n"), std::string::npos);
  EXPECT_NE(text.find("slots 5\nmapping (3 3 -1 15 -2)\ntaxels 2\n"), std::string::npos);
  EXPECT_NE(text.find("\nchecksum "), std::string::npos);
  EXPECT_EQ(text.substr(text.size() - 5), "\nend\n");
}

TEST(PpsFileVersion2, EveryDeletedLineIsFound) {
  const std::vector<std::string> lines = lines_of(format_representation(sample_body()));
  for (std::size_t k = 0; k < lines.size(); ++k) {
    if (lines[k].rfind("#", 0) == 0) continue;  // a comment is not data
    std::vector<std::string> cut = lines;
    cut.erase(cut.begin() + static_cast<long>(k));
    const Error e = load_error(joined(cut));
    EXPECT_EQ(e.where().file, "edited.pps") << "line " << k + 1 << " (" << lines[k] << ")";
    EXPECT_GT(e.where().line, 0) << "line " << k + 1 << ": " << e.what();
  }
}

TEST(PpsFileVersion2, ADeletedTaxelLineNamesTheCount) {
  std::vector<std::string> lines = lines_of(format_representation(sample_body()));
  const auto taxel = std::find_if(lines.begin(), lines.end(),
                                  [](const std::string& l) { return l.rfind("taxel ", 0) == 0; });
  lines.erase(taxel);
  const Error e = load_error(joined(lines));
  EXPECT_EQ(e.where().field, "l_forearm.taxels");
  EXPECT_NE(e.message().find("taxels says 2 but 1 taxel lines follow"), std::string::npos)
      << e.what();
}

TEST(PpsFileVersion2, ADeletedParameterLineIsMissingNotDefaulted) {
  std::vector<std::string> lines = lines_of(format_representation(sample_body()));
  lines.erase(std::find(lines.begin(), lines.end(), "sigma_bins 0.75"));
  const Error e = load_error(joined(lines));
  EXPECT_EQ(e.where().field, "l_forearm.sigma_bins");
  EXPECT_NE(e.message().find("missing 'sigma_bins'"), std::string::npos) << e.what();
}

TEST(PpsFileVersion2, AnEditedCountFailsTheChecksum) {
  std::string text = format_representation(sample_body());
  const auto at = text.find("taxel 15 (") + 10;
  text[at] = text[at] == '9' ? '8' : '9';  // one digit of one count
  const Error e = load_error(text);
  EXPECT_NE(e.message().find("checksum does not match"), std::string::npos) << e.what();
  EXPECT_EQ(e.where().line, static_cast<int>(lines_of(text).size()) - 1);
}

TEST(PpsFileVersion2, SpacingAndLineEndsAreNotEdits) {
  const BodyRepresentation body = sample_body();
  std::string text = format_representation(body);
  std::string crlf;
  for (char c : text) {
    if (c == ' ')
      crlf += "\t ";
    else if (c == '\n')
      crlf += "   \r\n";
    else
      crlf += c;
  }
  expect_same(body, parse_representation(crlf, "reindented.pps"));
  // Comments may be added anywhere.
  expect_same(body, parse_representation("# mine\n" + text + "# after\n", "commented.pps"));
}

TEST(PpsFileVersion2, APartCountThatDisagreesIsFound) {
  std::string text = format_representation(sample_body());
  text.replace(text.find("parts 2"), 7, "parts 3");
  const Error e = load_error(text);
  EXPECT_EQ(e.where().field, "parts");
  EXPECT_NE(e.message().find("parts says 3 but 2"), std::string::npos) << e.what();
}

TEST(PpsFileVersion1, IsStillReadWithItsDefaults) {
  const BodyRepresentation body = parse_representation(
      "periskin_pps 1\npart l_hand\nd_bins 2\nmapping (3 3)\ntaxel 3 (1 2) (3 4)\nend_part\nend\n",
      "old.pps");
  ASSERT_EQ(body.parts().size(), 1u);
  EXPECT_EQ(body.parts()[0].params().sigma_bins, PpsParams{}.sigma_bins);
  EXPECT_EQ(body.parts()[0].representation(0).negative_counts(),
            (std::vector<std::uint32_t>{3, 4}));
  // Saving it again writes version 2.
  EXPECT_NE(format_representation(body).find("periskin_pps 2"), std::string::npos);
}

TEST(PpsFile, PartsRememberTheirLineForLaterChecks) {
  const BodyRepresentation body =
      parse_representation(format_representation(sample_body()), "o.pps");
  EXPECT_EQ(body.parts()[0].origin().file, "o.pps");
  EXPECT_EQ(body.parts()[0].origin().line, 4);  // "part l_forearm" after the comment, header, parts
  EXPECT_GT(body.parts()[1].origin().line, body.parts()[0].origin().line);
}

TEST(PpsFile, BinCountsBeyondTheCapsAreRefusedAtTheirLine) {
  const Error e = load_error("periskin_pps 1\npart p\nd_bins 4096\nend_part\nend\n");
  EXPECT_EQ(e.where().field, "pps.d_bins");
  EXPECT_NE(e.message().find("must be in [1, 200], got 4096"), std::string::npos) << e.what();
}

}  // namespace
}  // namespace periskin
