// Serial kinematic chains in the iKin Denavit-Hartenberg convention.
//
// Link i: H_i = Rz(q_i + offset_i) * Tz(d_i) * Tx(a_i) * Rx(alpha_i).
// A chain maps its joint angles to the pose of the frame after every link, in
// the robot root frame: F_i = base * H_0 * ... * H_i.
#pragma once

#include <vector>

#include "core/math.h"

namespace periskin {

struct DhLink {
  double a = 0;       // m
  double d = 0;       // m
  double alpha = 0;   // rad
  double offset = 0;  // rad
};

// The homogeneous transform of one DH link at joint angle q.
Iso3 dh_transform(const DhLink& link, double q);

class DhChain {
 public:
  // Longest chain whose hot-loop calls never allocate (the iCub arm has 10 links).
  static constexpr int kMaxLinks = 16;

  DhChain() = default;
  DhChain(Iso3 base, std::vector<DhLink> links);

  int size() const { return static_cast<int>(links_.size()); }
  const Iso3& base() const { return base_; }
  const std::vector<DhLink>& links() const { return links_; }

  // frames[i] = base * H_0(q_0) * ... * H_i(q_i); `q` has size() entries.
  std::vector<Iso3> frames(const VecX& q) const;
  // Same, written into a caller-owned array of size() poses (no allocation).
  void frames(const double* q, Iso3* out) const;

  // 6 x (upto+1) geometric Jacobian (rows: linear velocity, then angular) of a
  // point `p` (root frame) rigidly attached to frame `upto`, w.r.t. q_0..q_upto.
  // Joint i turns about the z axis of the frame before it (base for i = 0).
  Eigen::Matrix<double, 6, Eigen::Dynamic> jacobian(const VecX& q, int upto, const Vec3& p) const;
  // Same from frames already computed by frames() (so a controller computes the
  // frames once per tick and the Jacobians of many points from them), written into
  // `out` (6 x (upto+1)); no allocation.
  void jacobian(const Iso3* frames, int upto, const Vec3& p,
                Eigen::Ref<Eigen::Matrix<double, 6, Eigen::Dynamic>> out) const;

 private:
  Iso3 base_ = Iso3::Identity();
  std::vector<DhLink> links_;
};

}  // namespace periskin
