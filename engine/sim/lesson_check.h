// The checks of a lesson's steps: small predicates on what the student has done,
// read from a LessonContext (plain values the app fills from the World and its
// own UI state once a frame), so that the lessons never reach into the World.
//
//   check = "contacts(l_forearm) >= 5"
//   check = ["sigma == 4", "d_bins == 8"]         every clause must hold
//   check = "mode == avoid and kept_clear >= 3"
//
// A clause is `quantity op value`: op one of == != >= <= > <, value a number or a
// name (a mode, a modality, a camera preset). Quantities either describe the state
// now (sigma, selected(l_forearm), panel(inspector)) or COUNT what happened since
// the step began (contacts, learned, kept_clear...): a step is done by what the
// student does in it, not by what happened before. The list is lesson_quantities().
//
// [SECTION] LessonContext    what a check can see
// [SECTION] Quantities       the names a check may use
// [SECTION] LessonCheck      parsing and evaluation
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/error.h"
#include "sim/scene.h"

namespace periskin {

// ---- [SECTION] LessonContext -------------------------------------------------------------------
struct LessonContext {
  // The UI.
  std::set<std::string> open_panels;  // "inspector", "parameters", ... (as in [view] panels)
  std::vector<TaxelRef> selected;     // the last one is inspected
  bool inspected_is_virtual = false;  // the inspected taxel is its triangle's virtual taxel
  bool receptive_fields = false;      // the cones of the selection are drawn
  int pinned = 0;                     // taxels pinned to the live plots
  std::string camera;                 // camera preset
  bool paused = false;
  bool projector = false;

  // The World now.
  double time = 0;  // s simulated
  int objects = 0;
  bool learning = true;
  bool shower_active = false;
  std::map<SkinPartId, std::uint64_t> samples;  // examples learned per part (positive + negative)
  std::map<SkinPartId, double> max_activation;  // of the part's taxels now
  std::map<SkinPartId, double> belief_offset;   // m, size of the believed taxel offset
  // The inspected taxel: its virtual taxel's counts and curve, and the objects it sees.
  bool has_inspected = false;
  std::uint64_t inspected_positives = 0, inspected_negatives = 0;
  double inspected_peak = std::numeric_limits<double>::quiet_NaN();  // m, D where f smoothed peaks
  // m, centre of the lowest D bin with a positive example: where contacts happen, as the
  // robot sees them (NaN when it has none)
  double inspected_contact_d = std::numeric_limits<double>::quiet_NaN();
  bool inspected_sees_object = false;  // an object is inside its receptive field
  double inspected_distance = std::numeric_limits<double>::quiet_NaN();  // m, D of the nearest
  double inspected_activation = 0;
  // The peripersonal-space parameters.
  double sigma = 1;  // bin widths
  int d_bins = 20;
  double threshold = 0.4;
  double rf_angle = 40;  // degrees
  std::string modality = "1D";
  std::string normalisation = "probability";
  std::string contact_rule = "represented";  // [pps] contacts
  std::string fields = "virtual";            // [pps] fields
  // The controller.
  std::string mode = "off";
  std::string leading_part;  // the controller's most activated part now ("" when none)
  int voters = 0;

  // Counts since the World began; checks see them since the step began.
  std::map<SkinPartId, std::uint64_t> contacts;  // contact onsets per part
  std::uint64_t learned = 0;                     // contacts that became examples
  std::uint64_t throws = 0, approaches = 0;
  std::uint64_t kept_clear = 0;              // approaches that ended without touching anything
  std::map<SkinPartId, std::uint64_t> touched;  // approaches that pressed this part
  std::uint64_t bumped = 0;                  // approaches that hit the body off the skin
};

// ---- [SECTION] Quantities ----------------------------------------------------------------------
enum class QuantityArgument { None, Part, Panel };
struct LessonQuantity {
  const char* name;
  QuantityArgument argument;
  bool counts_since_step;  // a count of events: seen from the step's start
  const char* unit;        // "" for none; distances are written in cm in checks
  const char* meaning;     // for the README and the Lesson panel
};
const std::vector<LessonQuantity>& lesson_quantities();
// panel(NAME) takes the app's panel names; the app checks them when it opens a lesson
// (the engine knows no panels).

// ---- [SECTION] LessonCheck ---------------------------------------------------------------------
enum class CheckOp { Eq, Ne, Ge, Le, Gt, Lt };

struct CheckClause {
  std::string quantity;
  std::string argument;  // the part or panel name, "" when none
  CheckOp op = CheckOp::Eq;
  std::optional<double> number;  // the value, when it is a number
  std::string word;              // the value, when it is a name
  std::string text;              // as written, for the panel
};

// One clause evaluated: whether it holds, and the value it read (for "3 of 5").
struct ClauseResult {
  bool holds = false;
  std::string now;  // the value read, formatted ("3", "avoid", "-4.5 cm")
};

class LessonCheck {
 public:
  static constexpr std::size_t kMaxClauses = 8;

  // Parses the clauses; an error names `where` (the check's key) and the clause.
  static LessonCheck parse(const std::vector<std::string>& clauses, const SourceLocation& where);

  const std::vector<CheckClause>& clauses() const { return clauses_; }
  bool empty() const { return clauses_.empty(); }
  // `now` is the context this frame, `at_start` when the step began (for the counts).
  std::vector<ClauseResult> evaluate(const LessonContext& now, const LessonContext& at_start) const;
  bool holds(const LessonContext& now, const LessonContext& at_start) const;

 private:
  std::vector<CheckClause> clauses_;
};

}  // namespace periskin
