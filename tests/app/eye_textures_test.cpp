// The Eyes panel uploads a pair to its textures only when a new one arrived.
#include "app/ui/eye_textures.h"

#include <gtest/gtest.h>

namespace periskin::app {
namespace {

TEST(PairUploadGate, UploadsEachPairOnce) {
  PairUploadGate gate;
  EXPECT_FALSE(gate.held().has_value());
  EXPECT_TRUE(gate.due(0));  // nothing held yet: even the first number is new
  gate.uploaded(1);
  EXPECT_EQ(gate.held(), 1u);
  // Frames drawn between two camera times find the same pair: nothing to upload.
  for (int frame = 0; frame < 5; ++frame) EXPECT_FALSE(gate.due(1));
  EXPECT_TRUE(gate.due(2));
  gate.uploaded(2);
  EXPECT_FALSE(gate.due(2));
  EXPECT_EQ(gate.uploads(), 2u);
}

// A source that starts again (a new window's eyes) numbers its pairs from the start: any
// number other than the one held is a new pair, a smaller one too.
TEST(PairUploadGate, AnyOtherNumberIsANewPair) {
  PairUploadGate gate;
  gate.uploaded(40);
  EXPECT_TRUE(gate.due(1));
  EXPECT_TRUE(gate.due(41));
  EXPECT_FALSE(gate.due(40));
}

}  // namespace
}  // namespace periskin::app
