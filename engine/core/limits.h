// The caps on every count or size that drives memory or time. Input beyond a cap
// is refused where it is read, with file:line:col and the field, so that a typo
// or a hostile file cannot take the machine's memory or hang a run. The README's
// "Limits" table lists them; a change here goes there too.
#pragma once

#include <cstddef>

namespace periskin::limits {

// Files: a text file Periskin reads (scene, representation, position file) is read
// whole into memory.
inline constexpr std::size_t kMaxFileBytes = std::size_t{64} << 20;  // 64 MiB

// Bins of a representation. The smoothed curve is tabulated on a grid that is
// several points per bin, and every learning event refreshes the whole table.
inline constexpr int kMaxDBins1D = 200;       // D bins in 1D
inline constexpr int kMaxBinsPerAxis2D = 64;  // D bins and TTC bins in 2D
// The 2D table's grid (D points x TTC points): the resolution is lowered beyond it.
inline constexpr long kMaxTablePoints2D = 1L << 18;
// Samples one object's event buffer keeps (buffer_length / sample_step).
inline constexpr int kMaxBufferSamples = 10000;

// Slots of one skin part in a representation or position file (the iCub's largest
// port, the torso, has 768).
inline constexpr int kMaxSlots = 4096;

// Scenes.
inline constexpr int kMaxObjects = 1000;        // [physics] max_objects and [[objects]]
inline constexpr int kMaxShowers = 100;         // [[showers]] tables
inline constexpr int kMaxShowerCount = 100000;  // approaches of one shower
inline constexpr int kMaxSelectedTaxels = 256;  // [skin] selected (each may draw its field)
inline constexpr int kMaxLoggedTaxels = 100;    // [run] log and --log
inline constexpr int kMaxScreenshots = 100;     // [run] screenshots (distinct times)
inline constexpr int kMaxLessonSteps = 200;     // steps of one lesson
inline constexpr int kMaxSessionEvents = 1000000;  // user actions of one recorded session
inline constexpr double kMaxRunDuration = 1e6;  // s simulated by one periskin run

// Images: rendered and screenshot sizes, each side (an RGBA image of 4096 x 4096 is 64 MiB).
inline constexpr int kMinImageSide = 16;
inline constexpr int kMaxImageSide = 4096;

}  // namespace periskin::limits
