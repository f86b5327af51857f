#include "robot/dh_chain.h"

#include <gtest/gtest.h>

#include "core/rng.h"

namespace periskin {
namespace {

DhChain test_chain() {
  // An arbitrary 5-link chain with every parameter non-zero, on a non-trivial base.
  Iso3 base = Iso3::Identity();
  base.linear() = Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  base.translation() = Vec3(0.1, -0.2, 0.3);
  return DhChain(base, {{0.10, 0.02, 0.5, 0.1},
                        {0.03, -0.05, -1.2, 0.7},
                        {-0.07, 0.11, 1.57, -0.4},
                        {0.02, 0.00, -0.3, 2.0},
                        {0.05, 0.04, 0.9, 0.0}});
}

VecX random_angles(Rng& rng, int n) {
  VecX q(n);
  for (int i = 0; i < n; ++i) q[i] = rng.uniform(-kPi, kPi);
  return q;
}

TEST(DhTransform, IsRzTzTxRx) {
  const DhLink l{0.12, -0.07, 0.8, -0.3};
  const double q = 0.45;
  const Iso3 expected = Iso3(Eigen::AngleAxisd(q + l.offset, Vec3::UnitZ())) *
                        Eigen::Translation3d(0, 0, l.d) * Eigen::Translation3d(l.a, 0, 0) *
                        Iso3(Eigen::AngleAxisd(l.alpha, Vec3::UnitX()));
  EXPECT_TRUE(dh_transform(l, q).matrix().isApprox(expected.matrix(), 1e-12));
}

TEST(DhChain, FramesComposeLinkTransformsOnTheBase) {
  const DhChain c = test_chain();
  Rng rng(3);
  const VecX q = random_angles(rng, c.size());
  const std::vector<Iso3> f = c.frames(q);
  ASSERT_EQ(static_cast<int>(f.size()), c.size());
  Iso3 acc = c.base();
  for (int i = 0; i < c.size(); ++i) {
    acc = acc * dh_transform(c.links()[static_cast<std::size_t>(i)], q[i]);
    EXPECT_TRUE(f[static_cast<std::size_t>(i)].matrix().isApprox(acc.matrix(), 1e-12)) << i;
  }
}

TEST(DhChain, AllocationFreeOverloadMatches) {
  const DhChain c = test_chain();
  Rng rng(4);
  const VecX q = random_angles(rng, c.size());
  const std::vector<Iso3> f = c.frames(q);
  Iso3 out[8];
  c.frames(q.data(), out);
  for (int i = 0; i < c.size(); ++i)
    EXPECT_TRUE(out[i].matrix().isApprox(f[static_cast<std::size_t>(i)].matrix(), 1e-15));
}

// The Jacobian of a point rigidly attached to frame `upto`, by central differences.
Eigen::Matrix<double, 6, Eigen::Dynamic> numeric_jacobian(const DhChain& c, const VecX& q, int upto,
                                                          const Vec3& p) {
  const double h = 1e-6;
  const Iso3 f0 = c.frames(q)[static_cast<std::size_t>(upto)];
  const Vec3 p_local = f0.inverse() * p;
  Eigen::Matrix<double, 6, Eigen::Dynamic> j(6, upto + 1);
  for (int i = 0; i <= upto; ++i) {
    VecX qp = q, qm = q;
    qp[i] += h;
    qm[i] -= h;
    const Iso3 fp = c.frames(qp)[static_cast<std::size_t>(upto)];
    const Iso3 fm = c.frames(qm)[static_cast<std::size_t>(upto)];
    j.block<3, 1>(0, i) = (fp * p_local - fm * p_local) / (2 * h);
    const Eigen::AngleAxisd w(fp.linear() * fm.linear().transpose());
    j.block<3, 1>(3, i) = w.axis() * w.angle() / (2 * h);
  }
  return j;
}

TEST(DhChain, JacobianMatchesFiniteDifferences) {
  const DhChain c = test_chain();
  Rng rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    const VecX q = random_angles(rng, c.size());
    const int upto = trial % c.size();
    const Vec3 p(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5));
    const auto analytic = c.jacobian(q, upto, p);
    const auto numeric = numeric_jacobian(c, q, upto, p);
    ASSERT_EQ(analytic.cols(), upto + 1);
    EXPECT_LT((analytic - numeric).cwiseAbs().maxCoeff(), 1e-7) << "trial " << trial;
  }
}

TEST(DhChain, JacobianFromFramesMatchesAndWritesInPlace) {
  const DhChain c = test_chain();
  Rng rng(6);
  const VecX q = random_angles(rng, c.size());
  const Vec3 p(0.2, 0.1, -0.3);
  const std::vector<Iso3> f = c.frames(q);
  Eigen::Matrix<double, 6, Eigen::Dynamic> out(6, 3);
  out.setConstant(42);
  c.jacobian(f.data(), 2, p, out);
  const Eigen::Matrix<double, 6, Eigen::Dynamic> expected = c.jacobian(q, 2, p);
  EXPECT_TRUE(out.isApprox(expected, 1e-14));
}

TEST(DhChain, FirstJointTurnsAboutTheBaseZ) {
  const DhChain c = test_chain();
  const auto j = c.jacobian(VecX::Zero(c.size()), 0, Vec3::Zero());
  const Vec3 axis = j.block<3, 1>(3, 0);
  EXPECT_TRUE(axis.isApprox(c.base().linear().col(2), 1e-14));
}

}  // namespace
}  // namespace periskin
