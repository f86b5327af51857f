#include "sim/probes.h"

#include <algorithm>
#include <cmath>

namespace periskin {

TaxelProbes::TaxelProbes(double period, std::size_t capacity)
    : period_(period), capacity_(capacity) {}

std::size_t TaxelProbes::add(const TaxelRef& taxel) {
  const auto it = std::find(taxels_.begin(), taxels_.end(), taxel);
  if (it != taxels_.end()) return static_cast<std::size_t>(it - taxels_.begin());
  taxels_.push_back(taxel);
  samples_.emplace_back();
  return taxels_.size() - 1;
}

bool TaxelProbes::remove(const TaxelRef& taxel) {
  const auto it = std::find(taxels_.begin(), taxels_.end(), taxel);
  if (it == taxels_.end()) return false;
  const auto i = it - taxels_.begin();
  taxels_.erase(it);
  samples_.erase(samples_.begin() + i);
  return true;
}

void TaxelProbes::clear() {
  taxels_.clear();
  samples_.clear();
}

void TaxelProbes::record(std::size_t i, const ProbeSample& s) {
  auto& q = samples_[i];
  q.push_back(s);
  while (q.size() > capacity_) q.pop_front();
}

void TaxelProbes::advance(double time) {
  next_ = (std::floor(time / period_ + 1e-6) + 1.0) * period_;
}

void TaxelProbes::reset_time() {
  next_ = 0;
}

}  // namespace periskin
