// Save, load, import and export of the learned representation from the GUI, on
// files the test writes: round trips, and bad files that leave the World untouched
// with an error naming the file and line.
#include "app/ui/representation_files.h"

#include <gtest/gtest.h>

#include "app_test_support.h"
#include "core/file_io.h"
#include "pps/ini_format.h"
#include "support/test_support.h"

namespace periskin::app {
namespace {

constexpr const char* kScene = "[scene]\nname = \"files\"\n";

void learn(World& w) {
  BodyRepresentation body = w.pps().representation();
  auto& r = body.parts().front().representation(2);
  r.add_sample(0.03, 0.0, true);
  r.add_sample(0.03, 0.0, true);
  r.add_sample(0.12, 0.0, false);
  w.set_representation(body);
}

TEST(RepresentationFilesTest, SaveAndLoadGiveBackTheCounts) {
  testing::TempDir dir;
  AppState a = testing::app_state(kScene);
  learn(*a.world);
  const std::string saved = save_representation_file(*a.world, dir / "r.pps");
  EXPECT_NE(saved.find("3 samples"), std::string::npos) << saved;
  AppState b = testing::app_state(kScene);
  load_representation_file(*b.world, dir / "r.pps");
  const auto& pa = a.world->pps().representation().parts().front().representation(2);
  const auto& pb = b.world->pps().representation().parts().front().representation(2);
  EXPECT_EQ(pa.positive_counts(), pb.positive_counts());
  EXPECT_EQ(pa.negative_counts(), pb.negative_counts());
}

TEST(RepresentationFilesTest, AMalformedFileNamesFileAndLineAndChangesNothing) {
  testing::TempDir dir;
  write_file_atomic(dir / "bad.pps", "periskin_pps 1\npart l_forearm\nmodality 1D\nd_bins many\n");
  AppState s = testing::app_state(kScene);
  learn(*s.world);
  try {
    load_representation_file(*s.world, dir / "bad.pps");
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "bad.pps").string() + ":"), std::string::npos)
        << e.what();
    EXPECT_GT(e.where().line, 0);
  }
  EXPECT_EQ(s.world->pps().representation().total_samples(), 3u);
}

TEST(RepresentationFilesTest, AFileForAnotherSkinIsRefusedWithItsName) {
  testing::TempDir dir;
  // A valid .ini whose l_forearm has 400 slots: more than this skin's 384.
  std::string mapping = "Mapping (3 3 3";
  for (int k = 3; k < 400; ++k) mapping += " -1";
  write_file_atomic(
      dir / "small.ini",
      "[l_forearm]\nmodality 1D\nsize 400\nnTaxels 1\next (-0.1 0.2)\nbinsNum (4 1)\n" + mapping +
          ")\n3 (5 4 1 0) (0 2 3 7)\n");
  AppState s = testing::app_state(kScene);
  learn(*s.world);
  try {
    import_ini_representation(*s.world, dir / "small.ini");
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("small.ini"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("l_forearm"), std::string::npos) << e.what();
  }
  EXPECT_EQ(s.world->pps().representation().total_samples(), 3u);
  EXPECT_EQ(s.world->pps().params().d_bins, 20);
}

TEST(RepresentationFilesTest, ExportAndImportIniKeepCountsAndTheOtherParameters) {
  testing::TempDir dir;
  AppState a = testing::app_state(kScene);
  learn(*a.world);
  export_ini_representation(*a.world, dir / "r.ini");
  AppState b = testing::app_state(kScene);
  PpsParams p = b.world->pps().params();
  p.threshold = 0.3;  // not in .ini files: stays the World's
  b.world->set_pps_params(p);
  const std::string line = import_ini_representation(*b.world, dir / "r.ini");
  EXPECT_NE(line.find("imported 3 samples"), std::string::npos) << line;
  EXPECT_DOUBLE_EQ(b.world->pps().params().threshold, 0.3);
  EXPECT_EQ(b.world->pps().representation().parts().front().representation(2).positive_counts(),
            a.world->pps().representation().parts().front().representation(2).positive_counts());
}

TEST(RepresentationFilesTest, NoFileNameIsAnError) {
  AppState s = testing::app_state(kScene);
  EXPECT_THROW(save_representation_file(*s.world, ""), Error);
  EXPECT_THROW(load_representation_file(*s.world, ""), Error);
  EXPECT_THROW(import_ini_representation(*s.world, ""), Error);
  EXPECT_THROW(export_ini_representation(*s.world, ""), Error);
}

TEST(RepresentationFilesTest, AMissingFileIsAnErrorNamingIt) {
  testing::TempDir dir;
  AppState s = testing::app_state(kScene);
  try {
    load_representation_file(*s.world, dir / "absent.pps");
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("absent.pps"), std::string::npos) << e.what();
  }
}

// The real robot's learned files (../shared/data/pps-learned) through the GUI's Import
// button: either they fit this skin and their counts arrive, or the refusal names the
// file and the World keeps what it had.
TEST(RepresentationFilesTest, RealLearnedFilesImportOrAreRefusedCleanly) {
  for (const char* name : {"pps-learned/taxels1D_learned_rightHandLeftForearm.ini",
                           "pps-learned/taxels2D_learned_rightHandLeftForearm.ini",
                           "pps-learned/taxels1D_45cmRF_skinV2_perfect_all.ini"}) {
    PERISKIN_REQUIRE_SHARED(file, name);
    AppState s = testing::app_state(kScene);
    learn(*s.world);
    const BodyRepresentation expected = import_ini_file(file, s.world->pps().params());
    try {
      import_ini_representation(*s.world, file);
      EXPECT_EQ(s.world->pps().representation().total_samples(), expected.total_samples()) << name;
      for (const PartRepresentation& part : expected.parts())
        EXPECT_NE(s.world->pps().representation().find(part.name()), nullptr)
            << name << " " << part.name();
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(file.filename().string()), std::string::npos)
          << e.what();
      EXPECT_EQ(s.world->pps().representation().total_samples(), 3u) << name;
    }
  }
}

}  // namespace
}  // namespace periskin::app
