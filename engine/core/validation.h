// Checks of values that come from files, the command line or the API, with one error
// format everywhere: "file:line:col: field: must be in [lo, hi] unit, got v".
//
// A FieldCheck knows where the values come from (a location in a file, or nothing
// when they were set through the API) and the dotted path of their parent
// ("pps", "control.gaze"); every check names the full path of the field it refuses
// ("pps.d_bins"), so that the user can find the culprit in the file.
#pragma once

#include <string>
#include <string_view>

#include "core/error.h"
#include "core/math.h"

namespace periskin {

// A range of numbers; each end is closed ("[") or open ("(").
struct Interval {
  double lo = 0;
  double hi = 0;
  bool open_lo = false;
  bool open_hi = false;

  static Interval closed(double lo, double hi) { return {lo, hi, false, false}; }
  static Interval above(double lo, double hi) { return {lo, hi, true, false}; }  // (lo, hi]
  static Interval below(double lo, double hi) { return {lo, hi, false, true}; }  // [lo, hi)

  bool contains(double v) const;  // false for NaN
  std::string to_string() const;  // "[0, 1]", "(0, 600]"
};

// The shortest text that reads back as exactly `v` ("0.2", "-0.1", "1e-05").
std::string format_number(double v);

class FieldCheck {
 public:
  explicit FieldCheck(std::string prefix = {}, SourceLocation where = {});

  // The checks of a nested table: prefix "control" / "gaze" gives "control.gaze".
  FieldCheck nested(std::string_view name) const;

  // "prefix.field" (or "field" without a prefix; "prefix" for an empty field).
  std::string path(std::string_view field) const;
  // The location the checks report, with path(field) as its field.
  SourceLocation location(std::string_view field) const;

  [[noreturn]] void fail(std::string_view field, const std::string& what) const;
  void require(bool ok, std::string_view field, const std::string& what) const {
    if (!ok) fail(field, what);
  }
  void finite(std::string_view field, double v) const;
  void finite(std::string_view field, const Vec3& v) const;
  // v is finite and inside `range`: "must be in (0, 1] m/s, got 3".
  void in_range(std::string_view field, double v, Interval range, std::string_view unit = {}) const;
  // A count or size that drives memory or time: whole, at least `lo`, at most `cap`.
  void count(std::string_view field, long long v, long long lo, long long cap) const;

 private:
  std::string prefix_;
  SourceLocation where_;
};

}  // namespace periskin
