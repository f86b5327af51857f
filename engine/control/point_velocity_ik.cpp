#include "control/point_velocity_ik.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"
#include "core/validation.h"

namespace periskin {
namespace {

constexpr int kMax = DhChain::kMaxLinks;
using Jacobian6 = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMax>;
using Jacobian3 = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMax>;

const FieldCheck kControl("control");
// Damping of the orientation task (rad/s per rad/s): near a configuration where the
// joints left over cannot turn the frame about some axis, that axis is given up.
constexpr double kOrientationDamping = 0.05;

void check_chain(const RobotModel& robot, ChainId chain, int frame) {
  kControl.require(
      chain == ChainId::LeftArm || chain == ChainId::RightArm || chain == ChainId::Torso, "chain",
      "the controller moves arm and torso chains only");
  const int n = robot.chain(chain).size();
  kControl.require(frame >= 0 && frame < n, "frame",
                   "frame " + std::to_string(frame) + " is outside the chain (0.." +
                       std::to_string(n - 1) + ")");
}

// Frames of an arm or torso chain at q (no eye coupling on these chains).
void compute_frames(const RobotModel& robot, const JointVector& q, ChainId chain, Iso3* frames) {
  const std::vector<int>& map = robot.chain_joints(chain);
  std::array<double, kMax> angles{};
  for (std::size_t i = 0; i < map.size(); ++i) angles[i] = q[map[i]];
  robot.chain(chain).frames(angles.data(), frames);
}

// Adds to x (the position task's joint velocities) the motion in the position task's null
// space that brings the frame's angular velocity Jw x closest to `target` (the header's
// formula). J N = 0 to rounding, so P's velocity does not change.
void hold_orientation(const Jacobian3& jp, const Jacobian3& jw, const Vec3& target,
                      Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMax, 1>& x) {
  using MatX = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMax, kMax>;
  const int f = static_cast<int>(jp.cols());
  // N = I - V V^T over the right singular vectors of the position Jacobian's range.
  const Eigen::JacobiSVD<Jacobian3> svd(jp, Eigen::ComputeFullV);
  const auto& v = svd.matrixV();
  MatX n = MatX::Identity(f, f);
  for (int k = 0; k < std::min(3, f); ++k)
    if (svd.singularValues()[k] > 1e-9) n -= v.col(k) * v.col(k).transpose();
  const Jacobian3 a = jw * n;
  const Mat3 aat = a * a.transpose() + kOrientationDamping * kOrientationDamping * Mat3::Identity();
  const Vec3 error = target - jw * x;
  const Vec3 w = aat.ldlt().solve(error);
  const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMax, 1> z = a.transpose() * w;
  const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMax, 1> dq = n * z;
  x += dq;
}

bool is_torso(int flat) {
  return flat == kTorsoPitch || flat == kTorsoRoll || flat == kTorsoYaw;
}

}  // namespace

void DlsParams::validate() const {
  kControl.in_range("damping", damping, Interval::closed(1e-4, 1), "m");
  kControl.in_range("damping_region", damping_region, Interval::above(0, 1), "m");
  kControl.in_range("limit_margin", limit_margin, Interval::closed(0, deg2rad(10)), "rad");
}

Iso3 chain_frame(const RobotModel& robot, const JointVector& q, ChainId chain, int frame) {
  check_chain(robot, chain, frame);
  std::array<Iso3, kMax> frames;
  compute_frames(robot, q, chain, frames.data());
  return frames[static_cast<std::size_t>(frame)];
}

Vec3 chain_point(const RobotModel& robot, const JointVector& q, ChainId chain, int frame,
                 const Vec3& local) {
  return chain_frame(robot, q, chain, frame) * local;
}

PointVelocitySolution solve_point_velocity(const RobotModel& robot, const JointVector& q,
                                           const PointVelocityTask& task, const DlsParams& params,
                                           double dt) {
  check_chain(robot, task.chain, task.frame);
  kControl.require(std::isfinite(dt) && dt > 0, "dt", "the time step must be positive");
  kControl.require(all_finite(q), "q", "the joint angles are not finite");
  kControl.require(all_finite(task.point), "point", "the control point is not finite");
  kControl.require(all_finite(task.velocity), "velocity", "the velocity is not finite");

  PointVelocitySolution out;
  std::array<Iso3, kMax> frames;
  compute_frames(robot, q, task.chain, frames.data());
  Jacobian6 j6(6, task.frame + 1);
  robot.chain(task.chain).jacobian(frames.data(), task.frame, task.point, j6);

  // The joints that move: chain links 0..frame, less the torso unless asked (or the torso chain).
  const std::vector<int>& map = robot.chain_joints(task.chain);
  const bool torso_moves = task.use_torso || task.chain == ChainId::Torso;
  std::array<int, kMax> joint{};  // flat joint of each column
  std::array<double, kMax> lo{}, hi{}, vmax{};
  Jacobian3 j(3, 0), jw(3, 0);  // position and angular Jacobians of the moving columns
  int m = 0;
  for (int i = 0; i <= task.frame; ++i) {
    const int flat = map[static_cast<std::size_t>(i)];
    if (!torso_moves && (flat == kTorsoPitch || flat == kTorsoRoll || flat == kTorsoYaw)) continue;
    const JointInfo& info = robot.joints()[static_cast<std::size_t>(flat)];
    j.conservativeResize(3, m + 1);
    j.col(m) = j6.block<3, 1>(0, i);
    jw.conservativeResize(3, m + 1);
    jw.col(m) = j6.block<3, 1>(3, i);
    joint[static_cast<std::size_t>(m)] = flat;
    // The velocity bounds that keep q + qdot dt inside [min + margin, max - margin];
    // a joint already in the margin may only move inward.
    lo[static_cast<std::size_t>(m)] =
        std::min(0.0, (info.min + params.limit_margin - q[flat]) / dt);
    hi[static_cast<std::size_t>(m)] =
        std::max(0.0, (info.max - params.limit_margin - q[flat]) / dt);
    vmax[static_cast<std::size_t>(m)] = info.max_velocity;
    ++m;
  }
  if (m == 0 || task.velocity.squaredNorm() == 0) return out;

  std::array<bool, kMax> frozen{};
  std::array<double, kMax> qd{};
  Vec3 remaining = task.velocity;
  Vec3 remaining_w = Vec3::Zero();  // the angular velocity the free joints should give
  Jacobian3 jf(3, m);
  std::array<int, kMax> free_cols{};
  for (int pass = 0; pass <= m; ++pass) {
    int f = 0;
    for (int c = 0; c < m; ++c)
      if (!frozen[static_cast<std::size_t>(c)]) {
        free_cols[static_cast<std::size_t>(f)] = c;
        ++f;
      }
    if (f == 0) break;
    jf.resize(3, f);
    for (int k = 0; k < f; ++k) jf.col(k) = j.col(free_cols[static_cast<std::size_t>(k)]);
    // J J^T = U diag(sigma_i^2) U^T; only the directions with a small sigma_i are damped.
    const Mat3 jjt = jf * jf.transpose();
    Eigen::SelfAdjointEigenSolver<Mat3> eig;
    eig.computeDirect(jjt);
    Vec3 inverse_gain;
    for (int k = 0; k < 3; ++k) {
      const double sigma = std::sqrt(std::max(eig.eigenvalues()[k], 0.0));
      double lambda2 = 1e-12;
      if (sigma < params.damping_region) {
        const double r = sigma / params.damping_region;
        lambda2 += params.damping * params.damping * (1 - r * r);
      }
      inverse_gain[k] = 1 / (sigma * sigma + lambda2);
      if (pass == 0) out.singular_values[k] = sigma;
      if (pass == 0 && k == 0) {  // eigenvalues ascend: k = 0 is the smallest
        out.smallest_singular_value = sigma;
        out.lambda = std::sqrt(lambda2);
      }
    }
    const Mat3& u = eig.eigenvectors();
    const Vec3 y = u * inverse_gain.cwiseProduct(u.transpose() * remaining);
    Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMax, 1> x = jf.transpose() * y;
    if (task.hold_orientation) {
      // With the arm's free joints only: the torso helps P's motion but does not turn the
      // part back (bending the torso for it swings the head into the object's path).
      // The angular velocity the torso's share already gives counts against the target.
      Jacobian3 jpa(3, 0), jwa(3, 0);
      std::array<int, kMax> arm{};
      Vec3 target = remaining_w;
      int a = 0;
      for (int k = 0; k < f; ++k) {
        const auto c = static_cast<std::size_t>(free_cols[static_cast<std::size_t>(k)]);
        if (is_torso(joint[c]) && task.chain != ChainId::Torso) {
          target -= jw.col(static_cast<Eigen::Index>(c)) * x[k];
          continue;
        }
        jpa.conservativeResize(3, a + 1);
        jwa.conservativeResize(3, a + 1);
        jpa.col(a) = jf.col(k);
        jwa.col(a) = jw.col(static_cast<Eigen::Index>(c));
        arm[static_cast<std::size_t>(a)] = k;
        ++a;
      }
      if (a > 0) {
        Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMax, 1> xa(a);
        for (int k = 0; k < a; ++k) xa[k] = x[arm[static_cast<std::size_t>(k)]];
        hold_orientation(jpa, jwa, target, xa);
        for (int k = 0; k < a; ++k) x[arm[static_cast<std::size_t>(k)]] = xa[k];
      }
    }

    // The worst bound violation among the free joints, if any.
    int worst = -1;
    double worst_excess = 0;
    for (int k = 0; k < f; ++k) {
      const auto c = static_cast<std::size_t>(free_cols[static_cast<std::size_t>(k)]);
      const double excess = std::max(x[k] - hi[c], lo[c] - x[k]);
      if (excess > worst_excess) {
        worst_excess = excess;
        worst = k;
      }
    }
    if (worst < 0) {
      for (int k = 0; k < f; ++k)
        qd[static_cast<std::size_t>(free_cols[static_cast<std::size_t>(k)])] = x[k];
      break;
    }
    const int c = free_cols[static_cast<std::size_t>(worst)];
    const auto cs = static_cast<std::size_t>(c);
    qd[cs] = std::clamp(x[worst], lo[cs], hi[cs]);
    remaining -= j.col(c) * qd[cs];
    remaining_w -= jw.col(c) * qd[cs];
    frozen[cs] = true;
    ++out.frozen_joints;
  }

  // Speed limits: one factor for all joints keeps the direction of P's motion.
  double ratio = 0;
  for (int c = 0; c < m; ++c)
    ratio = std::max(ratio,
                     std::abs(qd[static_cast<std::size_t>(c)]) / vmax[static_cast<std::size_t>(c)]);
  Vec3 predicted = Vec3::Zero();
  for (int c = 0; c < m; ++c) predicted += j.col(c) * qd[static_cast<std::size_t>(c)];
  out.max_speed = ratio > 0 ? predicted.norm() / ratio : 0;
  const double scale = ratio > 1 ? 1 / ratio : 1;
  out.speed_scale = scale;
  for (int c = 0; c < m; ++c) {
    const auto cs = static_cast<std::size_t>(c);
    // The clamp is a no-op by construction (bounds contain 0, scaling shrinks toward it),
    // kept so that no rounding ever crosses a limit.
    out.qdot[joint[cs]] = std::clamp(qd[cs] * scale, lo[cs], hi[cs]);
  }
  out.predicted_velocity = predicted * scale;
  for (int c = 0; c < m; ++c)
    out.predicted_angular_velocity += jw.col(c) * out.qdot[joint[static_cast<std::size_t>(c)]];
  return out;
}

}  // namespace periskin
