#include "pps/params.h"

#include <cmath>

#include "pps/text_support.h"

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
constexpr int kMaxBins = 4096;
constexpr double kMaxLength = 10.0;  // m
constexpr double kMaxTime = 600.0;   // s

[[noreturn]] void reject(const SourceLocation& where, const std::string& field,
                         const std::string& what) {
  SourceLocation w = where;
  w.field = "pps." + field;
  throw Error(what, w);
}

void require_finite(const SourceLocation& where, const std::string& field, double v) {
  if (!std::isfinite(v)) reject(where, field, "must be a finite number");
}

}  // namespace

void PpsParams::validate(const SourceLocation& where) const {
  const auto finite = [&](const char* f, double v) { require_finite(where, f, v); };
  finite("rf.half_angle", rf.half_angle);
  finite("rf.apex_offset", rf.apex_offset);
  finite("rf.extent", rf.extent);
  finite("rf.depth", rf.depth);
  finite("d_min", d_min);
  finite("d_max", d_max);
  finite("ttc_min", ttc_min);
  finite("ttc_max", ttc_max);
  finite("sigma_bins", sigma_bins);
  finite("buffer_length", buffer_length);
  finite("sample_step", sample_step);
  finite("idle_clear", idle_clear);
  finite("threshold", threshold);

  if (!(rf.half_angle > 0.0 && rf.half_angle < deg2rad(90.0)))
    reject(where, "rf.half_angle",
           "must be in (0, 90) degrees, got " + pps_text::format_number(rad2deg(rf.half_angle)) +
               " degrees");
  if (rf.apex_offset < 0.0 || rf.apex_offset > 1.0)
    reject(where, "rf.apex_offset",
           "must be in [0, 1] m, got " + pps_text::format_number(rf.apex_offset));
  if (!(rf.extent > 0.0) || rf.extent > kMaxLength)
    reject(where, "rf.extent", "must be in (0, 10] m, got " + pps_text::format_number(rf.extent));
  if (rf.depth < 0.0 || rf.depth > kMaxLength)
    reject(where, "rf.depth", "must be in [0, 10] m, got " + pps_text::format_number(rf.depth));

  if (!(d_min < d_max)) reject(where, "d_min", "d_min must be below d_max");
  if (d_max - d_min > 2 * kMaxLength) reject(where, "d_max", "the D range exceeds 20 m");
  if (d_bins < 1 || d_bins > kMaxBins)
    reject(where, "d_bins", "must be in [1, 4096], got " + std::to_string(d_bins));
  if (modality == Modality::D2) {
    if (!(ttc_min < ttc_max)) reject(where, "ttc_min", "ttc_min must be below ttc_max");
    if (ttc_max - ttc_min > kMaxTime) reject(where, "ttc_max", "the TTC range exceeds 600 s");
    if (ttc_bins < 1 || ttc_bins > kMaxBins)
      reject(where, "ttc_bins", "must be in [1, 4096], got " + std::to_string(ttc_bins));
    if (static_cast<long>(d_bins) * ttc_bins > 65536)
      reject(where, "ttc_bins", "d_bins x ttc_bins exceeds 65536 bins");
  }
  if (!(sigma_bins > 0.0) || sigma_bins > 100.0)
    reject(where, "sigma_bins",
           "must be in (0, 100] bin widths, got " + pps_text::format_number(sigma_bins));
  if (min_bin_samples < 0) reject(where, "min_bin_samples", "must not be negative");

  if (!(buffer_length > 0.0) || buffer_length > kMaxTime)
    reject(where, "buffer_length",
           "must be in (0, 600] s, got " + pps_text::format_number(buffer_length));
  if (!(sample_step > 0.0) || sample_step > buffer_length)
    reject(
        where, "sample_step",
        "must be positive and at most buffer_length, got " + pps_text::format_number(sample_step));
  if (buffer_length / sample_step > 100000.0)
    reject(where, "sample_step", "buffer_length / sample_step exceeds 100000 samples");
  if (!(idle_clear > 0.0) || idle_clear > kMaxTime)
    reject(where, "idle_clear",
           "must be in (0, 600] s, got " + pps_text::format_number(idle_clear));
  if (threshold < 0.0 || threshold > 1.0)
    reject(where, "threshold", "must be in [0, 1], got " + pps_text::format_number(threshold));
}

}  // namespace periskin
