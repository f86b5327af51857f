// The Monte Carlo single-taxel model of the paper (section II-C, results III-A).
//
// One virtual taxel at the origin (normal +z) and `neighbours` neighbouring virtual
// taxels on a circle of radius `neighbour_distance` around it, all on the plane
// z = 0, form one skin part. A "shower" of objects is fired at it: start points
// uniform in the starting zone above the taxel, landing points on the plane drawn
// from a Gaussian centred on the taxel (sigma 5 cm), straight paths at a constant
// speed uniform in [5, 15] cm/s, observed every 50 ms. An object landing within
// `positive_radius` (2 cm) of a virtual taxel's centre touches that taxel (the
// nearest one when two are that close); one landing anywhere else touches nothing
// and, as on the robot, teaches nothing. The samples are fed through the real
// PartLearner: positives for the touched taxel, negatives for the other ones; the
// result shown is the central taxel's representation.
//
// Measurement errors act on what the learner sees, never on where the object
// really goes: a systematic `offset` (m) added to every measured position along the
// taxel normal (paper Fig. 7: -8 / +8 cm), and Gaussian noise on every position and
// velocity component (Fig. 8c: 2 cm, 5 cm/s).
//
// [SECTION] Configuration   [SECTION] Results   [SECTION] Running   [SECTION] Curve checks
// [SECTION] The paper's configurations (Figs. 6, 7, 8)
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "pps/params.h"
#include "pps/representation.h"

namespace periskin {

// ---- [SECTION] Configuration -------------------------------------------------------------------
struct SingleTaxelConfig {
  int events = 100;  // objects fired per trial (or contacts, see count_contacts_only)
  int trials = 1;
  int bins = 20;                // D bins over [pps.d_min, pps.d_max]
  double sigma_bins = 1;        // kernel sigma in bin widths
  double offset = 0.0;          // m, systematic error on measured positions along the normal
  double position_noise = 0.0;  // m, sigma per component
  double velocity_noise = 0.0;  // m/s, sigma per component
  std::uint64_t seed = 1;
  // When true, `events` counts objects that touched one of the virtual taxels (the
  // misses are fired too but not counted); when false, every fired object counts.
  bool count_contacts_only = false;

  // The model (paper II-C).
  double taxel_radius = 0.00235;  // m, the real taxel (drawing only)
  double positive_radius = 0.02;  // m, a landing this close to a centre touches that taxel
  int neighbours = 3;
  double neighbour_distance = 0.04;           // m between the centres (discs of 2 cm just touch)
  double landing_sigma = 0.05;                // m
  double speed_min = 0.05, speed_max = 0.15;  // m/s
  double start_half_width = 0.20;             // m: start x, y uniform in [-w, w]
  double start_z_min = 0.20, start_z_max = 0.30;  // m
  PpsParams pps;  // RF, D range, buffers, normalisation (bins/sigma set from above)

  PpsParams effective_params() const;  // pps with bins and sigma_bins applied, 1D
  // Throws Error (field "experiment.<member>") on absurd values.
  void validate() const;
};

// ---- [SECTION] Results -------------------------------------------------------------------------
struct SingleTaxelTrial {
  std::vector<std::uint32_t> positive, negative;  // central taxel's counts per bin
  std::vector<double> frequency;                  // f per bin
  std::vector<double> curve;                      // smoothed activation on the result's grid
  int fired = 0;                                  // objects fired
  int contacts = 0;                               // landed on one of the virtual taxels
  int central_contacts = 0;                       // landed on the central taxel (positive events)
  int rejected = 0;                               // samples rejected by the learner (non-finite)
};

struct SingleTaxelResult {
  SingleTaxelConfig config;
  std::vector<double> bin_centres;  // D of each bin centre
  std::vector<double> grid;         // D values of the curves (1 mm steps)
  std::vector<SingleTaxelTrial> trials;
  std::vector<double> mean_curve, std_curve;          // over trials, per grid point
  std::vector<double> mean_frequency, std_frequency;  // over trials, per bin
};

// ---- [SECTION] Running -------------------------------------------------------------------------
// `progress(done, total)` is called after every trial. Deterministic for a given config.
SingleTaxelResult run_single_taxel(const SingleTaxelConfig& config,
                                   const std::function<void(int, int)>& progress = {});

// ---- [SECTION] Curve checks --------------------------------------------------------------------
// D where `curve` is largest (the first such point); NaN when the curve is empty.
double peak_position(const std::vector<double>& grid, const std::vector<double>& curve);
// Root-mean-square difference of two curves on the same grid.
double rms_difference(const std::vector<double>& a, const std::vector<double>& b);
// Average over the grid of the across-trial standard deviation (how much trials disagree).
double mean_spread(const SingleTaxelResult& r);
double max_spread(const SingleTaxelResult& r);

// ---- [SECTION] The paper's configurations ------------------------------------------------------
struct PaperConfiguration {
  std::string figure;  // "6", "7", "8"
  std::string key;     // file-name friendly, e.g. "fig6_bins8_sigma4"
  std::string title;   // for the figure panel
  SingleTaxelConfig config;
};
// Fig. 6: 100 events, bins {8, 48} x sigma {4, 0.25}; Fig. 7: offset -8 / +8 cm
// (100 events, 20 bins, sigma 1, 10 trials so that the peak can be checked), and the
// same with the 2015 robot code's field (figure "7o"); Fig. 8: 10 trials each of
// a) 1000 events, b) 10 events, c) 1000 events with noise. All with the paper's
// normalisation (peak one) and the model's own cone (paper_model_params()).
std::vector<PaperConfiguration> paper_configurations(std::uint64_t seed);
// The Monte Carlo model's representation: the paper's peak-one curve, and its own
// receptive field, a 40-degree cone 3 cm wide at the skin continued below it as a
// cylinder (the Custom preset's defaults): the paper does not give the MATLAB model's
// field, and with the 2015 robot code's wider, mirrored one the contacts on the
// neighbouring taxels 4 cm away fall into the central taxel's field at the -8 cm
// offset (report.md shows that run too).
PpsParams paper_model_params();

}  // namespace periskin
