// Sources that are not Bullet: a body whose contacts (and the joints it reports) are
// given tick by tick, and a perception whose objects are. The tick must not tell
// them from the simulated body and the oracle.
#pragma once

#include <algorithm>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "perception/perception.h"
#include "sim/body_source.h"

namespace periskin::testing {

class ScriptedBody final : public BodySource {
 public:
  explicit ScriptedBody(const SkinModel& skin) {
    for (const SkinPart& p : skin.parts())
      tactile_.emplace_back(static_cast<std::size_t>(p.num_slots), 0.0);
  }
  std::string name() const override { return "scripted"; }
  void command(const JointVector& q, std::span<const Iso3>, BodyMotion motion) override {
    commanded = q;
    last_motion = motion;
  }
  void advance(double) override {
    ++ticks;
    current_.clear();
    if (auto it = script.find(ticks); it != script.end()) current_ = it->second;
    // The tactile values the contacts imply: the highest pressure of each slot.
    for (auto& part : tactile_) std::fill(part.begin(), part.end(), 0.0);
    for (const SkinContact& c : current_) {
      if (!c.part) continue;
      const std::size_t p = part_of.at(*c.part);
      for (std::size_t k = 0; k < c.slots.size(); ++k) {
        double& v = tactile_[p][static_cast<std::size_t>(c.slots[k])];
        v = std::max(v, c.pressures.empty() ? 255.0 : c.pressures[k]);
      }
    }
  }
  std::optional<JointVector> measured_joints() const override { return encoders; }
  const std::vector<std::vector<double>>& tactile() const override { return tactile_; }
  std::span<const SkinContact> contacts() const override { return current_; }
  void set_skin(const SkinModel&) override {}

  std::map<std::uint64_t, std::vector<SkinContact>> script;  // by tick number (1 = first)
  std::map<SkinPartId, std::size_t> part_of;                 // part -> index in the skin
  std::optional<JointVector> encoders;
  JointVector commanded = JointVector::Zero();
  BodyMotion last_motion = BodyMotion::Move;
  std::uint64_t ticks = 0;

 private:
  std::vector<std::vector<double>> tactile_;
  std::vector<SkinContact> current_;
};

class ScriptedPerception final : public Perception {
 public:
  void update(double, std::span<const TrueObject> truth, Rng&) override {
    ++ticks;
    truth_seen = truth.size();
    if (auto it = script.find(ticks); it != script.end()) objects_ = it->second;
  }
  const std::vector<TrackedObject>& objects() const override { return objects_; }
  std::string name() const override { return "scripted"; }

  // By tick number (1 = first): the objects from then on.
  std::map<std::uint64_t, std::vector<TrackedObject>> script;
  std::uint64_t ticks = 0;
  std::size_t truth_seen = 0;

 private:
  std::vector<TrackedObject> objects_;
};

// Part index of every part of `skin`, for ScriptedBody::part_of.
inline std::map<SkinPartId, std::size_t> part_indices(const SkinModel& skin) {
  std::map<SkinPartId, std::size_t> out;
  for (std::size_t i = 0; i < skin.parts().size(); ++i) out[skin.parts()[i].id] = i;
  return out;
}

}  // namespace periskin::testing
