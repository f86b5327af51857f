#include "core/validation.h"

#include <charconv>
#include <cmath>

namespace periskin {

bool Interval::contains(double v) const {
  if (!(v == v)) return false;
  const bool above_lo = open_lo ? v > lo : v >= lo;
  const bool below_hi = open_hi ? v < hi : v <= hi;
  return above_lo && below_hi;
}

std::string Interval::to_string() const {
  return std::string(open_lo ? "(" : "[") + format_number(lo) + ", " + format_number(hi) +
         (open_hi ? ")" : "]");
}

std::string format_number(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

FieldCheck::FieldCheck(std::string prefix, SourceLocation where)
    : prefix_(std::move(prefix)), where_(std::move(where)) {}

FieldCheck FieldCheck::nested(std::string_view name) const {
  return FieldCheck(path(name), where_);
}

std::string FieldCheck::path(std::string_view field) const {
  if (prefix_.empty()) return std::string(field);
  if (field.empty()) return prefix_;
  return prefix_ + "." + std::string(field);
}

SourceLocation FieldCheck::location(std::string_view field) const {
  SourceLocation w = where_;
  w.field = path(field);
  return w;
}

void FieldCheck::fail(std::string_view field, const std::string& what) const {
  throw Error(what, location(field));
}

void FieldCheck::finite(std::string_view field, double v) const {
  if (!std::isfinite(v)) fail(field, "must be a finite number, got " + format_number(v));
}

void FieldCheck::finite(std::string_view field, const Vec3& v) const {
  if (!v.allFinite()) fail(field, "must be finite (NaN or Inf in a component)");
}

void FieldCheck::in_range(std::string_view field, double v, Interval range,
                          std::string_view unit) const {
  if (range.contains(v) && std::isfinite(v)) return;
  std::string what = "must be in " + range.to_string();
  if (!unit.empty()) what += " " + std::string(unit);
  fail(field, what + ", got " + format_number(v));
}

void FieldCheck::count(std::string_view field, long long v, long long lo, long long cap) const {
  if (v >= lo && v <= cap) return;
  fail(field, "must be in [" + std::to_string(lo) + ", " + std::to_string(cap) + "], got " +
                  std::to_string(v));
}

}  // namespace periskin
