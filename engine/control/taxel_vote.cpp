#include "control/taxel_vote.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace periskin {

std::string_view to_string(VoteWeighting w) {
  return w == VoteWeighting::Paper ? "paper" : "weighted_mean";
}

std::optional<VoteWeighting> vote_weighting_from(std::string_view name) {
  if (name == "paper") return VoteWeighting::Paper;
  if (name == "weighted_mean") return VoteWeighting::WeightedMean;
  return std::nullopt;
}

ControlPart make_control_part(const RobotModel& robot, std::string name,
                              std::string_view link_name) {
  const SourceLocation where({}, 0, 0, "control.part.link");
  const std::optional<int> link = robot.link_index(link_name);
  if (!link)
    throw Error("unknown link '" + std::string(link_name) + "' for skin part '" + name + "'",
                where);
  const LinkInfo& info = robot.links()[static_cast<std::size_t>(*link)];
  if (info.frame < 0)
    throw Error("skin part '" + name + "' cannot be mounted on the root frame", where);
  if (info.chain == ChainId::LeftEye || info.chain == ChainId::RightEye)
    throw Error("skin part '" + name + "' is mounted on the head ('" + std::string(link_name) +
                    "'): the controller moves the arms and the torso only",
                where);
  ControlPart part;
  part.name = std::move(name);
  part.chain = info.chain;
  part.frame = info.frame;
  return part;
}

PartVote vote_part(std::span<const ControlTaxel> taxels, double threshold, VoteWeighting weighting,
                   std::vector<int>* voters) {
  if (voters) voters->clear();
  PartVote v;
  Vec3 sum_ap = Vec3::Zero(), sum_an = Vec3::Zero();
  for (std::size_t i = 0; i < taxels.size(); ++i) {
    const ControlTaxel& t = taxels[i];
    const double n2 = t.normal.squaredNorm();
    if (!std::isfinite(t.activation) || !all_finite(t.position) || !std::isfinite(n2) ||
        n2 < 1e-24) {
      ++v.ignored;
      continue;
    }
    if (!(t.activation > threshold)) continue;
    const double a = std::min(t.activation, 1.0);
    ++v.voters;
    v.max_activation = std::max(v.max_activation, a);
    v.activation_sum += a;
    sum_ap += a * t.position;
    sum_an += (a / std::sqrt(n2)) * t.normal;
    if (voters) voters->push_back(static_cast<int>(i));
  }
  if (v.voters == 0) return v;
  const double divisor = weighting == VoteWeighting::Paper ? v.voters : v.activation_sum;
  v.point = sum_ap / divisor;
  v.normal = sum_an / divisor;
  // |sum a n| / sum a is in [0, 1] whatever the weighting: 1 when all normals agree.
  const double agreement = sum_an.norm() / v.activation_sum;
  if (agreement > kCancelledNormal) v.direction = sum_an.normalized();
  return v;
}

std::optional<int> most_activated(std::span<const PartVote> votes) {
  std::optional<int> best;
  for (std::size_t i = 0; i < votes.size(); ++i) {
    const PartVote& v = votes[i];
    if (!v.usable()) continue;
    if (!best) {
      best = static_cast<int>(i);
      continue;
    }
    const PartVote& b = votes[static_cast<std::size_t>(*best)];
    if (v.max_activation > b.max_activation ||
        (v.max_activation == b.max_activation && v.voters > b.voters))
      best = static_cast<int>(i);
  }
  return best;
}

}  // namespace periskin
