#include "pps/text_support.h"

#include <map>

#include "core/error.h"

namespace periskin::pps_text {

long long read_integer(const TextScanner& sc, const Token& t, const std::string& field,
                       long long lo, long long hi) {
  const TextLine line{t.line, {}, {t}};
  return LineRecord(sc, line, field).integer_at(0, lo, hi, field);
}

std::vector<std::uint32_t> read_count_list(const TextScanner& sc, const TextLine& line,
                                           std::size_t& i, const std::string& field) {
  return LineRecord(sc, line, field).counts(i, field);
}

namespace {
// Virtual taxel ids are slot numbers.
constexpr long long kMaxTaxelId = (1 << 20) - 1;
}  // namespace

TaxelCounts read_taxel_counts(const LineRecord& r, std::size_t id_token, const std::string& part) {
  TaxelCounts t;
  t.line = &r.line();
  t.id_token = id_token;
  if (r.size() <= id_token) r.fail("'" + r.key().text + "' needs an id and two lists");
  t.id = static_cast<int>(r.integer_at(id_token, 0, kMaxTaxelId, part + ".taxel"));
  const std::string field = part + ".taxel " + std::to_string(t.id);
  std::size_t i = id_token + 1;
  t.positive = r.counts(i, field + ".positive");
  t.negative = r.counts(i, field + ".negative");
  if (i < r.size()) throw Error("unexpected text after the two histograms", r.location(i, field));
  return t;
}

std::vector<int> taxel_ids(const TextScanner& sc, const std::vector<TaxelCounts>& taxels,
                           const std::string& part) {
  std::vector<int> ids;
  std::map<int, int> first_line;
  for (const TaxelCounts& t : taxels) {
    if (auto [it, fresh] = first_line.emplace(t.id, t.line->number); !fresh)
      throw Error("virtual taxel " + std::to_string(t.id) + " appears twice (first on line " +
                      std::to_string(it->second) + ")",
                  sc.location(t.line->tokens[t.id_token], part + ".taxel"));
    ids.push_back(t.id);
  }
  return ids;
}

void check_bin_counts(const TextScanner& sc, const std::vector<TaxelCounts>& taxels,
                      std::size_t bins, const std::string& part, const std::string& what) {
  for (const TaxelCounts& t : taxels)
    if (t.positive.size() != bins || t.negative.size() != bins)
      throw Error("expected " + std::to_string(bins) + " counts per " + what + ", got " +
                      std::to_string(t.positive.size()) + " and " +
                      std::to_string(t.negative.size()),
                  sc.location(t.line->tokens[t.id_token], part + ".taxel " + std::to_string(t.id)));
}

namespace {
template <typename T, typename F>
std::string join(const std::vector<T>& values, const char* sep, F&& fmt) {
  std::string s = "(";
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (k) s += sep;
    s += fmt(values[k]);
  }
  return s + ")";
}
}  // namespace

std::string format_list(const std::vector<double>& values, const char* sep) {
  return join(values, sep, [](double v) { return format_number(v); });
}
std::string format_counts(const std::vector<std::uint32_t>& values, const char* sep) {
  return join(values, sep, [](std::uint32_t v) { return std::to_string(v); });
}
std::string format_ints(const std::vector<int>& values, const char* sep) {
  return join(values, sep, [](int v) { return std::to_string(v); });
}

}  // namespace periskin::pps_text
