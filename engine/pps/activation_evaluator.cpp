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
  for (auto* v : {&px_, &py_, &pz_, &nx_, &ny_, &nz_}) v->clear();
  rep_.clear();
}

void TaxelBatch::reserve(std::size_t n) {
  for (auto* v : {&px_, &py_, &pz_, &nx_, &ny_, &nz_}) v->reserve(n);
  rep_.reserve(n);
}

void TaxelBatch::add(const Vec3& position, const Vec3& normal, int representation) {
  for (auto* v : {&px_, &py_, &pz_, &nx_, &ny_, &nz_}) v->push_back(0.0);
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
}

TaxelPose TaxelBatch::pose(std::size_t i) const {
  return {Vec3(px_[i], py_[i], pz_[i]), Vec3(nx_[i], ny_[i], nz_[i])};
}

namespace {

// Objects as structure-of-arrays, the radius already resolved (0 when unknown or unused).
struct ObjectArrays {
  std::vector<double> x, y, z, vx, vy, vz, r;
  std::vector<int> index;  // into the caller's span
};

struct Geometry {
  double tan2, apex, extent, depth;
  bool cylinder_below;
  double cylinder_r2;                   // (apex tan)^2: the RF's radius at the skin, squared
  double sector_above2, sector_below2;  // (apex + extent)^2, (apex + depth)^2
  double d_min, d_max, t_min, t_max;
};

template <RfShape Shape, bool TwoD, bool TrackBest>
void evaluate_kernel(const Geometry& g, const std::vector<const ActivationTable*>& tables,
                     const TaxelBatch& taxels, const ObjectArrays& obj, float* out, int* best_out) {
  const std::size_t n = taxels.size();
  const std::size_t m = obj.x.size();
  const double* px = taxels.px();
  const double* py = taxels.py();
  const double* pz = taxels.pz();
  const double* nx = taxels.nx();
  const double* ny = taxels.ny();
  const double* nz = taxels.nz();
  const int* reps = taxels.representations();
  const double* ox = obj.x.data();
  const double* oy = obj.y.data();
  const double* oz = obj.z.data();
  const double* ovx = obj.vx.data();
  const double* ovy = obj.vy.data();
  const double* ovz = obj.vz.data();
  const double* orad = obj.r.data();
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
        const double dx = ox[j] - tx - orad[j] * ax;
        const double dy = oy[j] - ty - orad[j] * ay;
        const double dz = oz[j] - tz - orad[j] * az;
        const double h = dx * ax + dy * ay + dz * az;  // height of the surface along the normal
        const double dd = dx * dx + dy * dy + dz * dz;
        const double radial2 = dd - h * h;  // the same for the centre: the shift is along the normal
        // Membership is tested on the centre (receptive_field.h), D on the surface.
        const double hc = h + orad[j];
        const double ah = std::abs(hc);
        const double from_apex = ah + g.apex;
        bool inside;
        if (hc < 0.0 && g.cylinder_below) {
          inside = ah <= g.depth && radial2 <= g.cylinder_r2;
        } else {
          inside = radial2 <= from_apex * from_apex * g.tan2;
          if constexpr (Shape == RfShape::Cone) {
            inside &= ah <= (hc >= 0.0 ? g.extent : g.depth);
          } else {
            inside &=
                radial2 + from_apex * from_apex <= (hc >= 0.0 ? g.sector_above2 : g.sector_below2);
          }
        }
        const double dist = std::sqrt(dd);
        const double D = h < 0.0 ? -dist : dist;
        inside &= D >= g.d_min && D <= g.d_max;
        double a;
        if constexpr (TwoD) {
          const double dv = dx * ovx[j] + dy * ovy[j] + dz * ovz[j];
          const double ttc = dv != 0.0 ? -dd / dv : (dd == 0.0 ? 0.0 : kInf);
          inside &= ttc >= g.t_min && ttc <= g.t_max;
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

template <RfShape Shape, bool TwoD>
void dispatch_best(const Geometry& g, const std::vector<const ActivationTable*>& tables,
                   const TaxelBatch& taxels, const ObjectArrays& obj, float* out, int* best) {
  if (best)
    evaluate_kernel<Shape, TwoD, true>(g, tables, taxels, obj, out, best);
  else
    evaluate_kernel<Shape, TwoD, false>(g, tables, taxels, obj, out, nullptr);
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
    obj.index.push_back(static_cast<int>(j));
  }
  stats.objects_used = static_cast<int>(obj.x.size());

  std::vector<const ActivationTable*> tables(part.size());
  for (int k = 0; k < part.size(); ++k) tables[k] = &part.representation(k).table();

  Geometry g{};
  const double t = std::tan(p.rf.half_angle);
  g.tan2 = t * t;
  g.apex = p.rf.apex_offset;
  g.extent = p.rf.extent;
  g.depth = p.rf.depth;
  g.cylinder_below = p.rf.below_skin == BelowSkin::Cylinder;
  g.cylinder_r2 = g.apex * g.apex * g.tan2;
  g.sector_above2 = (p.rf.apex_offset + p.rf.extent) * (p.rf.apex_offset + p.rf.extent);
  g.sector_below2 = (p.rf.apex_offset + p.rf.depth) * (p.rf.apex_offset + p.rf.depth);
  g.d_min = p.d_min;
  g.d_max = p.d_max;
  g.t_min = p.ttc_min;
  g.t_max = p.ttc_max;

  int* best = best_object.empty() ? nullptr : best_object.data();
  const bool two_d = p.modality == Modality::D2;
  if (p.rf.shape == RfShape::Cone) {
    if (two_d)
      dispatch_best<RfShape::Cone, true>(g, tables, taxels, obj, out.data(), best);
    else
      dispatch_best<RfShape::Cone, false>(g, tables, taxels, obj, out.data(), best);
  } else {
    if (two_d)
      dispatch_best<RfShape::SphericalSector, true>(g, tables, taxels, obj, out.data(), best);
    else
      dispatch_best<RfShape::SphericalSector, false>(g, tables, taxels, obj, out.data(), best);
  }
  return stats;
}

}  // namespace periskin
