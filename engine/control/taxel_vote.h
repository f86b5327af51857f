// The vote of the activated taxels (paper II-D, eqs. 5-6): where the threat (or
// the goal) is on a body part, and which way that part should move.
//
// Over the k taxels of ONE part whose activation exceeds the threshold:
//
//   paper (VoteWeighting::Paper):               P = (1/k) sum a_i p_i,   N = (1/k) sum a_i n_i
//   activation-weighted mean (::WeightedMean):  P = sum a_i p_i / sum a_i, N = sum a_i n_i / sum
//   a_i
//
// The two N differ only by the positive factor sum a_i / k, so their DIRECTION is
// the same and the controller, which moves along N / |N|, behaves identically.
// The two P differ: with activations below 1 the paper's P is shrunk toward the
// origin of the root frame (by the mean activation, e.g. to 60% of the way when
// every a_i = 0.6), so it is no longer a point on the body; used as the control
// point it would sit tens of centimetres inside the robot and the commanded
// motion would turn the part about the wrong place. The weighted mean is always a
// convex combination of taxel positions (on or just under the skin patch). The
// controller therefore defaults to WeightedMean (it is also what the authors'
// later code does); Paper is kept for comparison with the article's equations.
//
// Positions and normals are in the root frame; normals are directions (rotated,
// never translated, by whoever brings them into the root frame).
//
// Several parts at once: averaging across parts misleads (the paper's own
// warning: a palm and a forearm facing each other have opposite normals that
// cancel, and their mean position lies in the air between them). So every part
// votes on its own and the controller follows ONE part: the most activated
// (highest single activation; ties go to the part with more voting taxels, then
// to the earlier part in the input order).
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/math.h"
#include "robot/robot_model.h"

namespace periskin {

enum class VoteWeighting { WeightedMean, Paper };
std::string_view to_string(VoteWeighting w);  // "weighted_mean", "paper"
std::optional<VoteWeighting> vote_weighting_from(std::string_view name);

// One (virtual) taxel as the simulation sees it this tick, in the root frame of
// the BELIEVED body.
struct ControlTaxel {
  Vec3 position = Vec3::Zero();  // m
  Vec3 normal = Vec3::UnitZ();   // outward; normalised by the vote (zero or non-finite: ignored)
  double activation = 0;         // [0, 1]; values above 1 count as 1
  int id = -1;                   // the caller's name for it (e.g. the virtual taxel's slot)
};

// A skin part for the controller: its taxels and the frame of the kinematic chain
// it is mounted on (the part moves with that frame). Arms: hand frame 9, forearm
// 7, upper arm 5 of the 10-link arm chain; torso skin: frame 2 of the torso chain.
struct ControlPart {
  std::string name;  // for the status and the GUI ("l_forearm")
  ChainId chain = ChainId::LeftArm;
  int frame = 0;
  std::vector<ControlTaxel> taxels;  // refilled every tick (keep the vector: no allocation)
};

// The part mounted on RobotModel link `link_name` ("l_forearm", "r_hand", "chest",
// ...), with no taxels yet. Throws Error (field "control.part.link") when the
// link is unknown, is the root, or lies on an eye chain.
ControlPart make_control_part(const RobotModel& robot, std::string name,
                              std::string_view link_name);

// What one part voted this tick.
struct PartVote {
  int voters = 0;                 // k: taxels above the threshold
  double max_activation = 0;      // of the voters (0 when none)
  double activation_sum = 0;      // sum a_i of the voters
  Vec3 point = Vec3::Zero();      // P (weighting as asked)
  Vec3 normal = Vec3::Zero();     // N (weighting as asked; not unit)
  Vec3 direction = Vec3::Zero();  // N / |N|, zero when the normals cancel
  int ignored = 0;                // taxels with a non-finite activation, position or normal
  // Voted and has a direction: the part can lead the motion.
  bool usable() const { return voters > 0 && direction.squaredNorm() > 0.5; }
};

// |N| below this share of the mean voter activation means the normals cancel.
inline constexpr double kCancelledNormal = 0.01;

// Votes one part: taxels with activation > threshold. `voters`, when given, is
// cleared and receives the indices (into part.taxels) of the voting taxels.
PartVote vote_part(std::span<const ControlTaxel> taxels, double threshold, VoteWeighting weighting,
                   std::vector<int>* voters = nullptr);

// The index of the most activated usable vote (see the header comment), or
// nullopt when no part can lead.
std::optional<int> most_activated(std::span<const PartVote> votes);

}  // namespace periskin
