#include "pps/params.h"

#include <cmath>

#include "core/limits.h"
#include "core/validation.h"

namespace periskin {

std::string_view to_string(Modality m) {
  return m == Modality::D1 ? "1D" : "2D";
}
std::string_view to_string(RfPreset p) {
  switch (p) {
    case RfPreset::Original:
      return "original";
    case RfPreset::Later:
      return "later";
    case RfPreset::Custom:
      return "custom";
  }
  return "custom";
}
std::optional<RfPreset> rf_preset_from_string(std::string_view s) {
  for (const RfPreset p : {RfPreset::Original, RfPreset::Later, RfPreset::Custom})
    if (to_string(p) == s) return p;
  return std::nullopt;
}
std::string_view to_string(TaxelFields f) {
  return f == TaxelFields::Virtual ? "virtual" : "every_taxel";
}
std::optional<TaxelFields> taxel_fields_from_string(std::string_view s) {
  if (s == "virtual") return TaxelFields::Virtual;
  if (s == "every_taxel") return TaxelFields::EveryTaxel;
  return std::nullopt;
}
std::string_view to_string(RfShape s) {
  return s == RfShape::Cone ? "cone" : "spherical_sector";
}
std::string_view to_string(Normalisation n) {
  return n == Normalisation::Probability ? "probability" : "peak_one";
}

std::string_view to_string(BelowSkin b) {
  return b == BelowSkin::Cylinder ? "cylinder" : "mirrored";
}

std::optional<BelowSkin> below_skin_from_string(std::string_view s) {
  if (s == "cylinder") return BelowSkin::Cylinder;
  if (s == "mirrored") return BelowSkin::Mirrored;
  return std::nullopt;
}

std::optional<Modality> modality_from_string(std::string_view s) {
  if (s == "1D" || s == "1d") return Modality::D1;
  if (s == "2D" || s == "2d") return Modality::D2;
  return std::nullopt;
}
std::optional<RfShape> rf_shape_from_string(std::string_view s) {
  if (s == "cone") return RfShape::Cone;
  if (s == "spherical_sector") return RfShape::SphericalSector;
  return std::nullopt;
}
std::optional<Normalisation> normalisation_from_string(std::string_view s) {
  if (s == "probability") return Normalisation::Probability;
  if (s == "peak_one") return Normalisation::PeakOne;
  return std::nullopt;
}

PpsParams PpsParams::two_dimensional() {
  PpsParams p;
  p.modality = Modality::D2;
  p.d_bins = 8;
  p.ttc_bins = 4;
  return p;
}

bool PpsParams::same_layout(const PpsParams& o) const {
  if (modality != o.modality || d_min != o.d_min || d_max != o.d_max || d_bins != o.d_bins)
    return false;
  return modality != Modality::D2 ||
         (ttc_min == o.ttc_min && ttc_max == o.ttc_max && ttc_bins == o.ttc_bins);
}

PpsParams PpsParams::with_layout_of(const PpsParams& layout) const {
  PpsParams p = *this;
  p.modality = layout.modality;
  p.d_min = layout.d_min;
  p.d_max = layout.d_max;
  p.d_bins = layout.d_bins;
  p.ttc_min = layout.ttc_min;
  p.ttc_max = layout.ttc_max;
  p.ttc_bins = layout.ttc_bins;
  return p;
}

namespace {
// Limits beyond which a value is certainly a mistake (a unit slip, a typo).
constexpr double kMaxLength = 10.0;    // m
constexpr double kMaxTime = 600.0;     // s
constexpr double kMinBinWidth = 1e-6;  // m or s: narrower bins are a typo (or denormal)
}  // namespace

void PpsParams::validate(const SourceLocation& where) const {
  const FieldCheck check("pps", where);
  check.finite("rf.half_angle", rf.half_angle);
  check.finite("rf.apex_offset", rf.apex_offset);
  check.finite("rf.extent", rf.extent);
  check.finite("rf.depth", rf.depth);
  check.finite("d_min", d_min);
  check.finite("d_max", d_max);
  check.finite("ttc_min", ttc_min);
  check.finite("ttc_max", ttc_max);
  check.finite("sigma_bins", sigma_bins);
  check.finite("buffer_length", buffer_length);
  check.finite("sample_step", sample_step);
  check.finite("idle_clear", idle_clear);
  check.finite("threshold", threshold);

  if (!(rf.half_angle > 0.0 && rf.half_angle < deg2rad(90.0)))
    check.fail("rf.half_angle", "must be in (0, 90) degrees, got " +
                                    format_number(rad2deg(rf.half_angle)) + " degrees");
  check.in_range("rf.apex_offset", rf.apex_offset, Interval::closed(0, 1), "m");
  check.in_range("rf.extent", rf.extent, Interval::above(0, kMaxLength), "m");
  check.in_range("rf.depth", rf.depth, Interval::closed(0, kMaxLength), "m");

  const bool two_d = modality == Modality::D2;
  check.require(d_min < d_max, "d_min", "d_min must be below d_max");
  check.require(d_max - d_min <= 2 * kMaxLength, "d_max", "the D range exceeds 20 m");
  check.count("d_bins", d_bins, 1, two_d ? limits::kMaxBinsPerAxis2D : limits::kMaxDBins1D);
  check.require(d_bin_width() >= kMinBinWidth, "d_bins",
                "the D bins are " + format_number(d_bin_width()) +
                    " m wide (less than 1 um: the range is too narrow)");
  if (two_d) {
    check.require(ttc_min < ttc_max, "ttc_min", "ttc_min must be below ttc_max");
    check.require(ttc_max - ttc_min <= kMaxTime, "ttc_max", "the TTC range exceeds 600 s");
    check.count("ttc_bins", ttc_bins, 1, limits::kMaxBinsPerAxis2D);
    check.require(ttc_bin_width() >= kMinBinWidth, "ttc_bins",
                  "the TTC bins are " + format_number(ttc_bin_width()) +
                      " s wide (less than 1 us: the range is too narrow)");
  }
  check.in_range("sigma_bins", sigma_bins, Interval::above(0, 100), "bin widths");
  check.require(min_bin_samples >= 0, "min_bin_samples", "must not be negative");

  check.in_range("buffer_length", buffer_length, Interval::above(0, kMaxTime), "s");
  check.require(sample_step > 0.0 && sample_step <= buffer_length, "sample_step",
                "must be positive and at most buffer_length, got " + format_number(sample_step));
  check.require(buffer_length / sample_step <= limits::kMaxBufferSamples, "sample_step",
                "buffer_length / sample_step exceeds " + std::to_string(limits::kMaxBufferSamples) +
                    " samples");
  check.in_range("idle_clear", idle_clear, Interval::above(0, kMaxTime), "s");
  check.in_range("threshold", threshold, Interval::closed(0, 1));
}

}  // namespace periskin
