// PpsParams: the model of the peripersonal-space representation (a Model in
// the MuJoCo sense: it does not change while the simulation runs).
//
// Defaults are the paper's setting (Roncone et al. 2015) as its 2015 code ran it
// (../shared/reference/pps-algorithm.md): 1D, one receptive field per virtual taxel (the
// triangle centres) with the 2015 code's geometry, the distance D binned over
// [-0.10, 0.20] m in 20 bins, Gaussian smoothing with sigma = one bin width, the curve
// divided by its own peak and compared with the threshold 0.4, event buffers of 3 s
// sampled every 50 ms. The probability normalisation, per-taxel fields, the custom
// field and 2D are options.
// `PpsParams::two_dimensional()` gives the D x TTC variant of the follow-up work
// (8 x 4 bins over [-0.1, 0.2] m x [0, 1.2] s).
//
// validate() rejects absurd values with an Error whose field names the member
// ("pps.d_bins"), so a scene or file that sets it can point at the culprit.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "core/error.h"
#include "core/math.h"

namespace periskin {

enum class Modality { D1, D2 };  // 1D: D only; 2D: D x time to contact
// The receptive-field geometry (reference "Receptive field"):
//  Original: the 2015 code's (Taxel1D::insideRFCheck): x^2 + y^2 < (z / tan 40 deg)^2,
//            the 40 degrees measured from the skin PLANE (a 50-degree half-angle from
//            the normal), apex at the taxel, mirrored below the skin (z is squared);
//            for |z| <= 2 bin widths also a cylinder of radius 2 bin widths / tan 40 deg
//            (3.6 cm with 20 bins over 0.3 m), so about 7 cm wide at the skin. Tested
//            on the object's centre; reach bounded by the D range.
//  Later:    the later code's (taxelPWE): a 50-degree sector with its apex 0.0587 m
//            below the taxel (7 cm half-width at the skin) and a square cross-section
//            (|x|, |y| <= the half-width), bounded by the sphere about the apex through
//            the end of the D range, mirrored below the skin with the apex above it.
//            Tested on the centre moved toward the skin by the object's extent (the
//            later code's z - radius).
//  Custom:   the parametric cone or spherical sector of ReceptiveFieldParams.
// For Original and Later the field reaches as far as the D range (a 45 cm .ini file
// gives a 45 cm field); their shape does not depend on the Custom members.
enum class RfPreset { Original, Later, Custom };
enum class RfShape { Cone, SphericalSector };  // Custom: receptive-field volume above the skin
// Which taxels have a receptive field of their own:
//  Virtual:    the virtual taxels only (the triangle centres, paper II-A.1): a module's
//              taxels all show and vote with its centre's activation, as in the paper;
//  EveryTaxel: every taxel, at its own pose, reading its virtual taxel's representation
//              (closes the gaps between the centres when the fields are narrow).
enum class TaxelFields { Virtual, EveryTaxel };
// The receptive field below the skin (objects seemingly inside the body because of
// model errors): the taxel's footprint extended inwards (Cylinder, default), or the
// volume above mirrored (Mirrored, like the later code), which widens with depth
// and at a few cm already spans the neighbouring modules and the far side of a limb.
enum class BelowSkin { Cylinder, Mirrored };
// How the smoothed curve is normalised:
//  Probability: kernel-weighted average of the bin frequencies f (a Nadaraya-Watson
//               estimate), so the activation stays a probability of contact in [0, 1];
//  PeakOne:     the original code's choice (the default): the curve divided by its
//               maximum, so it always peaks at 1 whatever the data say, and the paper's
//               threshold 0.4 means 40% of each taxel's own peak.
enum class Normalisation { Probability, PeakOne };

std::string_view to_string(Modality m);       // "1D", "2D"
std::string_view to_string(RfPreset p);       // "original", "later", "custom"
std::string_view to_string(TaxelFields f);    // "virtual", "every_taxel"
std::string_view to_string(RfShape s);        // "cone", "spherical_sector"
std::string_view to_string(Normalisation n);  // "probability", "peak_one"
std::string_view to_string(BelowSkin b);      // "cylinder", "mirrored"
std::optional<Modality> modality_from_string(std::string_view s);
std::optional<RfShape> rf_shape_from_string(std::string_view s);
std::optional<RfPreset> rf_preset_from_string(std::string_view s);
std::optional<TaxelFields> taxel_fields_from_string(std::string_view s);
std::optional<Normalisation> normalisation_from_string(std::string_view s);
std::optional<BelowSkin> below_skin_from_string(std::string_view s);

// The receptive field of one taxel, in its own frame (z = outward normal): a preset
// (RfPreset), or the Custom geometry below. Custom: the volume's apex sits `apex_offset` below the taxel on the -z axis, so the RF is
// already 2 * apex_offset * tan(half_angle) wide at the skin (default: about one
// triangle module, 3 cm). Above the skin it reaches `extent` along z (cone) or
// `apex_offset + extent` from the apex (spherical sector). Below the skin it goes
// down to `depth` (see BelowSkin), so that objects seemingly "inside" the body
// because of model errors still get (negative) distances.
struct ReceptiveFieldParams {
  RfPreset preset = RfPreset::Original;
  // Custom only:
  RfShape shape = RfShape::Cone;
  double half_angle = deg2rad(40.0);  // rad, measured from the normal
  double apex_offset = 0.018;         // m
  double extent = 0.20;               // m above the skin
  double depth = 0.10;                // m below the skin
  BelowSkin below_skin = BelowSkin::Cylinder;
};

struct PpsParams {
  Modality modality = Modality::D1;
  ReceptiveFieldParams rf;
  TaxelFields fields = TaxelFields::Virtual;

  // Range and bins of the signed distance D (m).
  double d_min = -0.10;
  double d_max = 0.20;
  int d_bins = 20;
  // Range and bins of the time to contact (s); used by the 2D modality only.
  double ttc_min = 0.0;
  double ttc_max = 1.2;
  int ttc_bins = 4;

  double sigma_bins = 1.0;  // Gaussian kernel sigma, in bin widths (per axis)
  Normalisation normalisation = Normalisation::PeakOne;
  int min_bin_samples = 0;  // bins with fewer samples count as f = 0 (the journal used 10-60)

  double buffer_length = 3.0;  // s of history kept per object
  double sample_step = 0.05;   // s between two buffered samples
  double idle_clear = 2.0;  // s without the object in any RF of a part before its buffer is cleared
  double threshold = 0.4;   // activation at which consumers (controllers) react

  bool use_object_radius = true;  // when an object's radius is known, measure D to its surface

  // The D x TTC variant: 8 x 4 bins over [-0.1, 0.2] m x [0, 1.2] s.
  static PpsParams two_dimensional();

  // The bin layout: modality, D range and bins, and in 2D the TTC range and bins.
  // Counts learned under one layout cannot be kept under another.
  bool same_layout(const PpsParams& other) const;
  // These parameters with the layout (modality, ranges, bin counts) of `layout`.
  PpsParams with_layout_of(const PpsParams& layout) const;

  int ttc_bins_used() const { return modality == Modality::D2 ? ttc_bins : 1; }
  int bin_count() const { return d_bins * ttc_bins_used(); }
  double d_bin_width() const { return (d_max - d_min) / d_bins; }
  double ttc_bin_width() const { return (ttc_max - ttc_min) / ttc_bins; }

  // Throws Error (field "pps.<member>", e.g. "pps.rf.half_angle") for absurd values.
  // `where` gives the file/line of the Error when the parameters came from a file
  // (its field is replaced by the offending member).
  void validate(const SourceLocation& where = {}) const;
};

}  // namespace periskin
