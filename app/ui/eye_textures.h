// The Eyes panel's two GL textures, uploaded from the rendered eye pairs only when a
// new pair arrived: a frame that draws the panel between two camera times uploads
// nothing (at 60 fps and 30 pairs a second, every other frame).
//
// [SECTION] Upload gate   which pair the textures hold (pure, tested without GL)
// [SECTION] Textures      the GL side (needs the context current)
#pragma once

#include <cstdint>
#include <optional>

#include "core/image.h"

namespace periskin::app {

// ---- [SECTION] Upload gate ---------------------------------------------------------------------
// Pairs are numbered by their source (RenderedEyes::serial()): a new number is a new pair.
class PairUploadGate {
 public:
  // True when the pair numbered `serial` is not the one uploaded last.
  bool due(std::uint64_t serial) const { return !held_ || *held_ != serial; }
  void uploaded(std::uint64_t serial) {
    held_ = serial;
    ++uploads_;
  }
  std::optional<std::uint64_t> held() const { return held_; }
  std::uint64_t uploads() const { return uploads_; }  // pairs uploaded so far

 private:
  std::optional<std::uint64_t> held_;
  std::uint64_t uploads_ = 0;
};

// ---- [SECTION] Textures ------------------------------------------------------------------------
class EyeTextures {
 public:
  EyeTextures() = default;
  ~EyeTextures();  // the GL context must be current
  EyeTextures(const EyeTextures&) = delete;
  EyeTextures& operator=(const EyeTextures&) = delete;

  // Uploads the pair numbered `serial` when it is new (a new size reallocates). Returns
  // whether it uploaded. Images of no size are not uploaded.
  bool update(const Image& left, const Image& right, std::uint64_t serial);
  // GL texture names (0 before the first upload).
  unsigned left() const { return names_[0]; }
  unsigned right() const { return names_[1]; }
  int width() const { return width_; }
  int height() const { return height_; }
  const PairUploadGate& gate() const { return gate_; }

 private:
  unsigned names_[2] = {0, 0};
  int width_ = 0, height_ = 0;
  PairUploadGate gate_;
};

}  // namespace periskin::app
