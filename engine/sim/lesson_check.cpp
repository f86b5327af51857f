#include "sim/lesson_check.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace periskin {

// ---- [SECTION] Quantities ----------------------------------------------------------------------
const std::vector<LessonQuantity>& lesson_quantities() {
  using A = QuantityArgument;
  static const std::vector<LessonQuantity> list = {
      {"panel", A::Panel, false, "", "1 when the panel is open"},
      {"selected", A::Part, false, "", "taxels selected (on the part, when one is named)"},
      {"inspected_is_virtual", A::None, false, "", "1 when the inspected taxel is a virtual taxel"},
      {"receptive_fields", A::None, false, "", "1 when the selection's receptive fields are drawn"},
      {"pinned", A::None, false, "", "taxels pinned to the live plots"},
      {"camera", A::None, false, "", "the camera preset"},
      {"paused", A::None, false, "", "1 while the simulation is paused"},
      {"projector", A::None, false, "", "1 in projector mode"},
      {"objects", A::None, false, "", "objects in the scene now"},
      {"learning", A::None, false, "", "1 while learning is on"},
      {"shower_active", A::None, false, "", "1 while a shower of approaches runs"},
      {"samples", A::Part, false, "", "examples learned by the part (positive and negative)"},
      {"max_activation", A::Part, false, "", "the highest activation of the part's taxels now"},
      {"belief_offset", A::Part, false, "cm", "how far the robot believes the part's skin is"},
      {"positives", A::None, false, "", "positive examples of the inspected taxel"},
      {"negatives", A::None, false, "", "negative examples of the inspected taxel"},
      {"peak", A::None, false, "cm", "D where the inspected taxel's smoothed curve peaks"},
      {"contact_d", A::None, false, "cm",
       "the lowest D (bin centre) where the inspected taxel has positive examples"},
      {"sees_object", A::None, false, "", "1 when an object is inside the inspected taxel's field"},
      {"distance", A::None, false, "cm", "D of the nearest object seen by the inspected taxel"},
      {"activation", A::None, false, "", "the inspected taxel's activation now"},
      {"sigma", A::None, false, "bins", "the Parzen window's sigma, in bin widths"},
      {"d_bins", A::None, false, "", "bins of the distance D"},
      {"threshold", A::None, false, "", "the activation at which the controller reacts"},
      {"rf_angle", A::None, false, "deg", "the receptive field's half-angle"},
      {"modality", A::None, false, "", "1D or 2D"},
      {"normalisation", A::None, false, "", "probability or peak_one"},
      {"contact_rule", A::None, false, "", "which contacts teach ([pps] contacts): represented or part"},
      {"fields", A::None, false, "", "which taxels have a field ([pps] fields): virtual or every_taxel"},
      {"mode", A::None, false, "", "the controller: off, avoid or reach"},
      {"leading_part", A::None, false, "", "the controller's most activated part now"},
      {"voters", A::None, false, "", "taxels voting in the controller now"},
      {"contacts", A::Part, true, "", "contacts on the skin (of the part) since the step began"},
      {"learned", A::None, true, "", "contacts learned from since the step began"},
      {"throws", A::None, true, "", "objects thrown since the step began"},
      {"approaches", A::None, true, "", "approaches started since the step began"},
      {"kept_clear", A::None, true, "", "approaches that ended off the skin since the step began"},
      {"touched", A::Part, true, "", "approaches that pressed the skin (of the part)"},
      {"bumped", A::None, true, "", "approaches that hit the body where it has no skin"},
  };
  return list;
}

namespace {

const LessonQuantity* find_quantity(const std::string& name) {
  for (const LessonQuantity& q : lesson_quantities())
    if (name == q.name) return &q;
  return nullptr;
}

std::string trim(std::string s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

std::string fmt(double v) {
  char buf[32];
  if (v == std::floor(v) && std::abs(v) < 1e12)
    std::snprintf(buf, sizeof buf, "%.0f", v);
  else
    std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

std::uint64_t part_count(const std::map<SkinPartId, std::uint64_t>& m, const std::string& part) {
  if (part.empty()) {
    std::uint64_t n = 0;
    for (const auto& [id, v] : m) n += v;
    return n;
  }
  const auto id = skin_part_from_name(part);
  const auto it = id ? m.find(*id) : m.end();
  return it == m.end() ? 0 : it->second;
}

double part_value(const std::map<SkinPartId, double>& m, const std::string& part) {
  if (part.empty()) {
    double best = 0;
    for (const auto& [id, v] : m) best = std::max(best, v);
    return best;
  }
  const auto id = skin_part_from_name(part);
  const auto it = id ? m.find(*id) : m.end();
  return it == m.end() ? 0 : it->second;
}

// A quantity's value: a number, or a word for names.
struct Value {
  std::optional<double> number;
  std::string word;
};

Value read(const LessonContext& c, const CheckClause& k) {
  const std::string& q = k.quantity;
  const std::string& a = k.argument;
  auto num = [](double v) { return Value{v, {}}; };
  auto word = [](std::string w) { return Value{std::nullopt, std::move(w)}; };
  constexpr double kCm = 100.0;
  if (q == "panel") return num(c.open_panels.count(a) ? 1 : 0);
  if (q == "selected") {
    if (a.empty()) return num(static_cast<double>(c.selected.size()));
    const auto id = skin_part_from_name(a);
    return num(static_cast<double>(std::count_if(c.selected.begin(), c.selected.end(),
                                                 [&](const TaxelRef& t) { return t.part == id; })));
  }
  if (q == "inspected_is_virtual") return num(c.inspected_is_virtual);
  if (q == "receptive_fields") return num(c.receptive_fields);
  if (q == "pinned") return num(c.pinned);
  if (q == "camera") return word(c.camera);
  if (q == "paused") return num(c.paused);
  if (q == "projector") return num(c.projector);
  if (q == "objects") return num(c.objects);
  if (q == "learning") return num(c.learning);
  if (q == "shower_active") return num(c.shower_active);
  if (q == "samples") return num(static_cast<double>(part_count(c.samples, a)));
  if (q == "max_activation") return num(part_value(c.max_activation, a));
  if (q == "belief_offset") return num(part_value(c.belief_offset, a) * kCm);
  if (q == "positives") return num(static_cast<double>(c.inspected_positives));
  if (q == "negatives") return num(static_cast<double>(c.inspected_negatives));
  if (q == "peak") return num(c.inspected_peak * kCm);
  if (q == "contact_d") return num(c.inspected_contact_d * kCm);
  if (q == "sees_object") return num(c.inspected_sees_object);
  if (q == "distance") return num(c.inspected_distance * kCm);
  if (q == "activation") return num(c.inspected_activation);
  if (q == "sigma") return num(c.sigma);
  if (q == "d_bins") return num(c.d_bins);
  if (q == "threshold") return num(c.threshold);
  if (q == "rf_angle") return num(c.rf_angle);
  if (q == "modality") return word(c.modality);
  if (q == "normalisation") return word(c.normalisation);
  if (q == "contact_rule") return word(c.contact_rule);
  if (q == "fields") return word(c.fields);
  if (q == "mode") return word(c.mode);
  if (q == "leading_part") return word(c.leading_part);
  if (q == "voters") return num(c.voters);
  if (q == "contacts") return num(static_cast<double>(part_count(c.contacts, a)));
  if (q == "learned") return num(static_cast<double>(c.learned));
  if (q == "throws") return num(static_cast<double>(c.throws));
  if (q == "approaches") return num(static_cast<double>(c.approaches));
  if (q == "kept_clear") return num(static_cast<double>(c.kept_clear));
  if (q == "touched") return num(static_cast<double>(part_count(c.touched, a)));
  if (q == "bumped") return num(static_cast<double>(c.bumped));
  return num(std::numeric_limits<double>::quiet_NaN());
}

bool compare(double x, CheckOp op, double v) {
  if (!std::isfinite(x)) return false;  // "no peak yet" satisfies nothing
  // Parameters set from sliders carry float rounding: "sigma == 4" must hold for 3.9999999.
  const double tol = 1e-6 * std::max(1.0, std::abs(v));
  switch (op) {
    case CheckOp::Eq: return std::abs(x - v) <= tol;
    case CheckOp::Ne: return std::abs(x - v) > tol;
    case CheckOp::Ge: return x >= v - tol;
    case CheckOp::Le: return x <= v + tol;
    case CheckOp::Gt: return x > v + tol;
    case CheckOp::Lt: return x < v - tol;
  }
  return false;
}

// The quantities that are names, and the names they may be compared with.
std::optional<std::vector<std::string>> word_values(const std::string& quantity) {
  if (quantity == "mode") return std::vector<std::string>{"off", "avoid", "reach"};
  if (quantity == "modality") return std::vector<std::string>{"1D", "2D"};
  if (quantity == "normalisation") return std::vector<std::string>{"probability", "peak_one"};
  if (quantity == "contact_rule") return std::vector<std::string>{"represented", "part"};
  if (quantity == "fields") return std::vector<std::string>{"virtual", "every_taxel"};
  if (quantity == "leading_part") {
    std::vector<std::string> parts = {"none"};
    for (SkinPartId id : kAllSkinParts) parts.emplace_back(skin_part_name(id));
    return parts;
  }
  if (quantity == "camera") return std::vector<std::string>{};  // any preset name (the app checks)
  return std::nullopt;
}

CheckClause parse_clause(const std::string& raw, const SourceLocation& where) {
  auto fail = [&](const std::string& why) {
    return Error("check '" + raw + "': " + why, where);
  };
  CheckClause c;
  c.text = trim(raw);
  static constexpr std::pair<const char*, CheckOp> kOps[] = {
      {"==", CheckOp::Eq}, {"!=", CheckOp::Ne}, {">=", CheckOp::Ge},
      {"<=", CheckOp::Le}, {">", CheckOp::Gt},  {"<", CheckOp::Lt}};
  std::size_t at = std::string::npos, len = 0;
  for (const auto& [text, op] : kOps) {
    const auto p = c.text.find(text);
    if (p != std::string::npos && (at == std::string::npos || p < at)) {
      at = p;
      len = std::char_traits<char>::length(text);
      c.op = op;
    }
  }
  if (at == std::string::npos)
    throw fail("write 'quantity op value' with op one of == != >= <= > <");
  std::string lhs = trim(c.text.substr(0, at));
  const std::string rhs = trim(c.text.substr(at + len));
  if (lhs.empty() || rhs.empty()) throw fail("a side of the comparison is empty");
  if (const auto open = lhs.find('('); open != std::string::npos) {
    if (lhs.back() != ')') throw fail("a ')' is missing");
    c.argument = trim(lhs.substr(open + 1, lhs.size() - open - 2));
    lhs = trim(lhs.substr(0, open));
  }
  c.quantity = lhs;
  const LessonQuantity* q = find_quantity(c.quantity);
  if (!q) {
    std::string names;
    for (const LessonQuantity& k : lesson_quantities()) names += (names.empty() ? "" : ", ") + std::string(k.name);
    throw fail("unknown quantity '" + c.quantity + "' (known: " + names + ")");
  }
  switch (q->argument) {
    case QuantityArgument::None:
      if (!c.argument.empty()) throw fail("'" + c.quantity + "' takes no argument");
      break;
    case QuantityArgument::Part:
      if (!c.argument.empty() && !skin_part_from_name(c.argument))
        throw fail("unknown skin part '" + c.argument + "'");
      break;
    case QuantityArgument::Panel:
      if (c.argument.empty()) throw fail("panel(NAME) needs a panel's name");
      break;
  }
  if (const auto words = word_values(c.quantity)) {
    if (c.op != CheckOp::Eq && c.op != CheckOp::Ne)
      throw fail("'" + c.quantity + "' is a name: compare it with == or !=");
    if (!words->empty() && std::find(words->begin(), words->end(), rhs) == words->end()) {
      std::string known;
      for (const auto& w : *words) known += (known.empty() ? "" : ", ") + w;
      throw fail("'" + rhs + "' is not a value of " + c.quantity + " (known: " + known + ")");
    }
    c.word = rhs == "none" && c.quantity == "leading_part" ? std::string() : rhs;
    return c;
  }
  double v = 0;
  const char* b = rhs.data();
  const char* e = b + rhs.size();
  const auto [p, ec] = std::from_chars(b, e, v);
  if (ec != std::errc() || p != e || !std::isfinite(v))
    throw fail("'" + rhs + "' is not a number");
  c.number = v;
  return c;
}

}  // namespace

// ---- [SECTION] LessonCheck ---------------------------------------------------------------------
LessonCheck LessonCheck::parse(const std::vector<std::string>& clauses,
                               const SourceLocation& where) {
  LessonCheck check;
  for (const std::string& text : clauses) {
    // "a and b" is two clauses.
    std::size_t from = 0;
    while (true) {
      const auto at = text.find(" and ", from);
      const std::string part = text.substr(from, at == std::string::npos ? std::string::npos
                                                                        : at - from);
      check.clauses_.push_back(parse_clause(part, where));
      if (check.clauses_.size() > kMaxClauses)
        throw Error("a check has at most " + std::to_string(kMaxClauses) + " clauses", where);
      if (at == std::string::npos) break;
      from = at + 5;
    }
  }
  return check;
}

std::vector<ClauseResult> LessonCheck::evaluate(const LessonContext& now,
                                                const LessonContext& at_start) const {
  std::vector<ClauseResult> out;
  for (const CheckClause& c : clauses_) {
    const LessonQuantity* q = find_quantity(c.quantity);
    Value v = read(now, c);
    if (q && q->counts_since_step && v.number) *v.number -= *read(at_start, c).number;
    ClauseResult r;
    if (c.number) {
      r.holds = v.number && compare(*v.number, c.op, *c.number);
      r.now = v.number && std::isfinite(*v.number) ? fmt(*v.number) : "none";
      if (q && q->unit[0] && r.now != "none") r.now += std::string(" ") + q->unit;
    } else {
      const bool equal = v.word == c.word;
      r.holds = c.op == CheckOp::Eq ? equal : !equal;
      r.now = v.word.empty() ? "none" : v.word;
    }
    out.push_back(std::move(r));
  }
  return out;
}

bool LessonCheck::holds(const LessonContext& now, const LessonContext& at_start) const {
  for (const ClauseResult& r : evaluate(now, at_start))
    if (!r.holds) return false;
  return true;
}

}  // namespace periskin
