#include "pps/activation_evaluator.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"

namespace periskin {

TaxelBatch TaxelBatch::for_virtual_taxels(const PartRepresentation& part,
                                          std::span<const TaxelPose> poses) {
  if (static_cast<int>(poses.size()) != part.size())
    throw Error("part " + part.name() + " has " + std::to_string(part.size()) +
                " virtual taxels but " + std::to_string(poses.size()) + " poses were given");
  TaxelBatch b;
  b.reserve(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i)
    b.add(poses[i].position, poses[i].normal, static_cast<int>(i));
  return b;
}

void TaxelBatch::clear() {
  for (auto* v : {&px_, &py_, &pz_, &nx_, &ny_, &nz_, &ax_, &ay_, &az_, &vx_, &vy_, &vz_}) v->clear();
  rep_.clear();
}

void TaxelBatch::reserve(std::size_t n) {
  for (auto* v : {&px_, &py_, &pz_, &nx_, &ny_, &nz_, &ax_, &ay_, &az_, &vx_, &vy_, &vz_}) v->reserve(n);
  rep_.reserve(n);
}

void TaxelBatch::add(const Vec3& position, const Vec3& normal, int representation) {
  for (auto* v : {&px_, &py_, &pz_, &nx_, &ny_, &nz_, &ax_, &ay_, &az_, &vx_, &vy_, &vz_}) v->push_back(0.0);
  rep_.push_back(representation);
  set_pose(rep_.size() - 1, position, normal);
}

void TaxelBatch::set_pose(std::size_t i, const Vec3& position, const Vec3& normal) {
  const double len = normal.norm();
  const Vec3 n =
      len > 0 ? Vec3(normal / len) : Vec3(normal);  // a zero normal stays zero: never inside
  px_[i] = position.x();
  py_[i] = position.y();
  pz_[i] = position.z();
  nx_[i] = n.x();
  ny_[i] = n.y();
  nz_[i] = n.z();
  const Vec3 x = len > 0 ? Vec3(frame_from_z(n).col(0)) : Vec3::Zero();
  ax_[i] = x.x();
  ay_[i] = x.y();
  az_[i] = x.z();
}

void TaxelBatch::set_velocity(std::size_t i, const Vec3& velocity) {
  vx_[i] = velocity.x();
  vy_[i] = velocity.y();
  vz_[i] = velocity.z();
}

TaxelPose TaxelBatch::pose(std::size_t i) const {
  return {Vec3(px_[i], py_[i], pz_[i]), Vec3(nx_[i], ny_[i], nz_[i])};
}

namespace {

// Objects as structure-of-arrays, the radius already resolved (0 when unknown or unused).
struct ObjectArrays {
  std::vector<double> x, y, z, vx, vy, vz, r;
  std::vector<const PerceivedObject*> shaped;  // the object when its surface is used, else null
  std::vector<int> index;                      // into the caller's span
};

struct Ranges {
  double d_min, d_max, t_min, t_max;
};

template <RfPreset Preset, bool TwoD, bool TrackBest>
void evaluate_kernel(const RfGeometry& g, const Ranges& range,
                     const std::vector<const ActivationTable*>& tables, const TaxelBatch& taxels,
                     const ObjectArrays& obj, float* out, int* best_out) {
  const std::size_t n = taxels.size();
  const std::size_t m = obj.x.size();
  const double* px = taxels.px();
  const double* py = taxels.py();
  const double* pz = taxels.pz();
  const double* nx = taxels.nx();
  const double* ny = taxels.ny();
  const double* nz = taxels.nz();
  const double* tx_x = taxels.ax();
  const double* tx_y = taxels.ay();
  const double* tx_z = taxels.az();
  const int* reps = taxels.representations();
  const double* tvx = taxels.vx();
  const double* tvy = taxels.vy();
  const double* tvz = taxels.vz();
  const double* ox = obj.x.data();
  const double* oy = obj.y.data();
  const double* oz = obj.z.data();
  const double* ovx = obj.vx.data();
  const double* ovy = obj.vy.data();
  const double* ovz = obj.vz.data();
  const double* orad = obj.r.data();
  constexpr bool square = Preset == RfPreset::Later;
  constexpr double kInf = std::numeric_limits<double>::infinity();

  for (std::size_t i = 0; i < n; ++i) {
    const int rep = reps[i];
    double best = 0.0;
    int best_j = -1;
    if (rep >= 0) {
      const ActivationTable& tab = *tables[rep];
      const double tx = px[i], ty = py[i], tz = pz[i];
      const double ax = nx[i], ay = ny[i], az = nz[i];
      for (std::size_t j = 0; j < m; ++j) {
        // The centre relative to the taxel: membership (receptive_field.h).
        const double cx = ox[j] - tx, cy = oy[j] - ty, cz = oz[j] - tz;
        const double hc = cx * ax + cy * ay + cz * az;
        double dx, dy, dz, dd, D, extent, radial2;
        if (const PerceivedObject* shaped = obj.shaped[j]) {
          const ObjectDisplacement md =
              measure_object(Vec3(tx, ty, tz), Vec3(ax, ay, az), *shaped, true);
          dx = md.d.x();
          dy = md.d.y();
          dz = md.d.z();
          dd = md.d.squaredNorm();
          D = md.distance;
          extent = shaped->surface.extent_along(Vec3(-ax, -ay, -az));
          radial2 = std::max(0.0, cx * cx + cy * cy + cz * cz - hc * hc);
        } else {
          // Radius-only objects: D to the centre moved toward the skin by the radius.
          dx = cx - orad[j] * ax;
          dy = cy - orad[j] * ay;
          dz = cz - orad[j] * az;
          const double h = dx * ax + dy * ay + dz * az;
          dd = dx * dx + dy * dy + dz * dz;
          radial2 = dd - h * h;  // the same for the centre: the shift is along the normal
          const double dist = std::sqrt(dd);
          D = h < 0.0 ? -dist : dist;
          extent = orad[j];
        }
        double mx = 0.0, my = 0.0;
        if constexpr (square) {
          const double ex = tx_x[i], ey = tx_y[i], ez = tx_z[i];
          mx = cx * ex + cy * ey + cz * ez;
          // y axis = normal x x axis
          const double yx = ay * ez - az * ey, yy = az * ex - ax * ez, yz = ax * ey - ay * ex;
          my = cx * yx + cy * yy + cz * yz;
        }
        const double mz = square ? hc - extent : hc;
        bool inside = rf_contains_as<Preset>(g, mx, my, radial2, mz, extent);
        inside &= D >= range.d_min && D <= range.d_max;
        double a;
        if constexpr (TwoD) {
          // The object's velocity relative to the taxel's point on its moving link.
          const double dv =
              dx * (ovx[j] - tvx[i]) + dy * (ovy[j] - tvy[i]) + dz * (ovz[j] - tvz[i]);
          const double ttc = dv != 0.0 ? -dd / dv : (dd == 0.0 ? 0.0 : kInf);
          inside &= ttc >= range.t_min && ttc <= range.t_max;
          if (!inside) continue;
          a = tab.lookup_2d(D, ttc);
        } else {
          if (!inside) continue;
          a = tab.lookup_1d(D);
        }
        if (a > best) {
          best = a;
          if constexpr (TrackBest) best_j = obj.index[j];
        }
      }
    }
    out[i] = static_cast<float>(best);
    if constexpr (TrackBest) best_out[i] = best_j;
  }
}

template <RfPreset Preset, bool TwoD>
void dispatch_best(const RfGeometry& g, const Ranges& range,
                   const std::vector<const ActivationTable*>& tables, const TaxelBatch& taxels,
                   const ObjectArrays& obj, float* out, int* best) {
  if (best)
    evaluate_kernel<Preset, TwoD, true>(g, range, tables, taxels, obj, out, best);
  else
    evaluate_kernel<Preset, TwoD, false>(g, range, tables, taxels, obj, out, nullptr);
}

template <bool TwoD>
void dispatch_preset(const RfGeometry& g, const Ranges& range,
                     const std::vector<const ActivationTable*>& tables, const TaxelBatch& taxels,
                     const ObjectArrays& obj, float* out, int* best) {
  switch (g.preset) {
    case RfPreset::Original:
      return dispatch_best<RfPreset::Original, TwoD>(g, range, tables, taxels, obj, out, best);
    case RfPreset::Later:
      return dispatch_best<RfPreset::Later, TwoD>(g, range, tables, taxels, obj, out, best);
    case RfPreset::Custom:
      return dispatch_best<RfPreset::Custom, TwoD>(g, range, tables, taxels, obj, out, best);
  }
}

}  // namespace

EvaluationStats evaluate_activations(const PartRepresentation& part, const TaxelBatch& taxels,
                                     std::span<const PerceivedObject> objects, std::span<float> out,
                                     std::span<int> best_object) {
  const std::size_t n = taxels.size();
  if (out.size() < n)
    throw Error("activation output holds " + std::to_string(out.size()) + " values for " +
                std::to_string(n) + " taxels");
  if (!best_object.empty() && best_object.size() < n)
    throw Error("best-object output holds " + std::to_string(best_object.size()) + " values for " +
                std::to_string(n) + " taxels");
  const int* reps = taxels.representations();
  for (std::size_t i = 0; i < n; ++i)
    if (reps[i] >= part.size())
      throw Error("taxel " + std::to_string(i) + " reads representation " +
                  std::to_string(reps[i]) + " but part " + part.name() + " has " +
                  std::to_string(part.size()));

  const PpsParams& p = part.params();
  EvaluationStats stats;
  ObjectArrays obj;
  for (std::size_t j = 0; j < objects.size(); ++j) {
    const PerceivedObject& o = objects[j];
    if (!is_finite(o)) {
      ++stats.objects_rejected;
      continue;
    }
    obj.x.push_back(o.position.x());
    obj.y.push_back(o.position.y());
    obj.z.push_back(o.position.z());
    obj.vx.push_back(o.velocity.x());
    obj.vy.push_back(o.velocity.y());
    obj.vz.push_back(o.velocity.z());
    obj.r.push_back(p.use_object_radius && o.radius > 0 ? o.radius : 0.0);
    obj.shaped.push_back(p.use_object_radius && o.surface.known() ? &o : nullptr);
    obj.index.push_back(static_cast<int>(j));
  }
  stats.objects_used = static_cast<int>(obj.x.size());

  std::vector<const ActivationTable*> tables(part.size());
  for (int k = 0; k < part.size(); ++k) tables[k] = &part.representation(k).table();

  const RfGeometry g(p);
  const Ranges range{p.d_min, p.d_max, p.ttc_min, p.ttc_max};
  int* best = best_object.empty() ? nullptr : best_object.data();
  if (p.modality == Modality::D2)
    dispatch_preset<true>(g, range, tables, taxels, obj, out.data(), best);
  else
    dispatch_preset<false>(g, range, tables, taxels, obj, out.data(), best);
  return stats;
}

}  // namespace periskin
