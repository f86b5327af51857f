// The fast path: activations of N taxels x M objects, every tick.
//
// The simulation fills a TaxelBatch per skin part (positions and outward normals
// of the taxels in the common frame, plus which representation of the part each
// taxel reads), updates the poses every tick with set_pose(), and calls
// evaluate_activations() with the perceived objects. Each taxel gets the maximum
// activation over the objects (0 when no object is inside its RF and range).
//
//   TaxelBatch batch = TaxelBatch::for_virtual_taxels(part, poses);   // once
//   ... every tick:
//   for (i...) batch.set_pose(i, p_i, n_i);
//   evaluate_activations(part, batch, objects, activations);
//
// Inside, the taxels are stored as structure-of-arrays and the loop uses the normal
// (D, TTC and the round fields are symmetric about it) and, for the Later preset's
// square section only, the frame's x and y axes (TaxelFrame::from_pose's); TTC uses
// d . v, which needs no frame change at all. Objects whose surface is known are
// measured to it (measure_object); the others the fast way (centre, or centre minus
// radius along the normal). The activation comes from each representation's table.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "pps/part_representation.h"
#include "pps/receptive_field.h"

namespace periskin {

class TaxelBatch {
 public:
  // One taxel per virtual taxel of `part`, in the order of part.ids(); poses.size()
  // must be part.size() (throws Error otherwise).
  static TaxelBatch for_virtual_taxels(const PartRepresentation& part,
                                       std::span<const TaxelPose> poses);

  void clear();
  void reserve(std::size_t n);
  // Appends a taxel reading representation `representation` of the part (-1: none,
  // its activation is always 0). The normal is normalised here.
  void add(const Vec3& position, const Vec3& normal, int representation);
  void set_pose(std::size_t i, const Vec3& position, const Vec3& normal);
  void set_pose(std::size_t i, const TaxelPose& pose) { set_pose(i, pose.position, pose.normal); }
  // The velocity of taxel i's point on its moving link (0 until set): TTC is computed from
  // the object's velocity relative to it.
  void set_velocity(std::size_t i, const Vec3& velocity);
  void set_representation(std::size_t i, int representation) { rep_[i] = representation; }

  std::size_t size() const { return rep_.size(); }
  TaxelPose pose(std::size_t i) const;
  int representation(std::size_t i) const { return rep_[i]; }

  // Structure-of-arrays views for the evaluator.
  const double* px() const { return px_.data(); }
  const double* py() const { return py_.data(); }
  const double* pz() const { return pz_.data(); }
  const double* nx() const { return nx_.data(); }
  const double* ny() const { return ny_.data(); }
  const double* nz() const { return nz_.data(); }
  // The x axis of TaxelFrame::from_pose(pose(i)) (its y axis is normal x this).
  const double* ax() const { return ax_.data(); }
  const double* ay() const { return ay_.data(); }
  const double* az() const { return az_.data(); }
  const double* vx() const { return vx_.data(); }
  const double* vy() const { return vy_.data(); }
  const double* vz() const { return vz_.data(); }
  const int* representations() const { return rep_.data(); }

 private:
  std::vector<double> px_, py_, pz_, nx_, ny_, nz_, ax_, ay_, az_, vx_, vy_, vz_;
  std::vector<int> rep_;
};

struct EvaluationStats {
  int objects_used = 0;
  int objects_rejected = 0;  // NaN/Inf in position, velocity or radius: ignored
};

// out[i] = max over objects of the activation of taxel i (out.size() must be at least
// taxels.size()). `best_object`, when not empty, receives the index in `objects` of
// the object giving that maximum (-1 when the activation is 0). Throws Error when
// a taxel reads a representation the part does not have.
EvaluationStats evaluate_activations(const PartRepresentation& part, const TaxelBatch& taxels,
                                     std::span<const PerceivedObject> objects, std::span<float> out,
                                     std::span<int> best_object = {});

}  // namespace periskin
