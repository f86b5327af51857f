#include "robot/dh_chain.h"

#include <array>
#include <cassert>
#include <cmath>
#include <utility>

namespace periskin {

Iso3 dh_transform(const DhLink& link, double q) {
  const double theta = q + link.offset;
  const double ct = std::cos(theta), st = std::sin(theta);
  const double ca = std::cos(link.alpha), sa = std::sin(link.alpha);
  Iso3 h;
  // Rz(theta) * Tz(d) * Tx(a) * Rx(alpha), written out.
  h.matrix() << ct, -st * ca, st * sa, link.a * ct,  //
      st, ct * ca, -ct * sa, link.a * st,            //
      0, sa, ca, link.d,                             //
      0, 0, 0, 1;
  return h;
}

DhChain::DhChain(Iso3 base, std::vector<DhLink> links)
    : base_(std::move(base)), links_(std::move(links)) {}

std::vector<Iso3> DhChain::frames(const VecX& q) const {
  assert(q.size() == size());
  std::vector<Iso3> out(static_cast<std::size_t>(size()));
  frames(q.data(), out.data());
  return out;
}

void DhChain::frames(const double* q, Iso3* out) const {
  Iso3 f = base_;
  for (std::size_t i = 0; i < links_.size(); ++i) {
    f = f * dh_transform(links_[i], q[i]);
    out[i] = f;
  }
}

Eigen::Matrix<double, 6, Eigen::Dynamic> DhChain::jacobian(const VecX& q, int upto,
                                                           const Vec3& p) const {
  assert(q.size() == size());
  assert(upto >= 0 && upto < size());
  std::array<Iso3, kMaxLinks> stack;
  std::vector<Iso3> heap;  // only for chains longer than any iCub chain
  Iso3* f = stack.data();
  if (size() > kMaxLinks) {
    heap.resize(static_cast<std::size_t>(size()));
    f = heap.data();
  }
  frames(q.data(), f);
  Eigen::Matrix<double, 6, Eigen::Dynamic> j(6, upto + 1);
  jacobian(f, upto, p, j);
  return j;
}

void DhChain::jacobian(const Iso3* frames_in, int upto, const Vec3& p,
                       Eigen::Ref<Eigen::Matrix<double, 6, Eigen::Dynamic>> out) const {
  assert(upto >= 0 && upto < size());
  assert(out.cols() == upto + 1);
  for (int i = 0; i <= upto; ++i) {
    // Joint i turns about the z axis of the frame before it.
    const Iso3& before = i == 0 ? base_ : frames_in[i - 1];
    const Vec3 z = before.linear().col(2);
    const Vec3 o = before.translation();
    out.block<3, 1>(0, i) = z.cross(p - o);
    out.block<3, 1>(3, i) = z;
  }
}

}  // namespace periskin
