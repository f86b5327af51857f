#include "app/cli/args.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "core/limits.h"

namespace periskin::app {

Args::Args(const std::vector<std::string>& argv, std::vector<Spec> specs, bool allow_positional)
    : specs_(std::move(specs)) {
  for (std::size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (a == "--help" || a == "-h") {
      help_ = true;
      continue;
    }
    if (a.rfind("--", 0) != 0 || a.size() == 2) {
      if (!allow_positional) throw UsageError("unexpected argument '" + a + "'");
      positional_.push_back(a);
      continue;
    }
    std::string name = a.substr(2);
    std::optional<std::string> inline_value;
    if (const auto eq = name.find('='); eq != std::string::npos) {
      inline_value = name.substr(eq + 1);
      name = name.substr(0, eq);
    }
    const Spec* spec = nullptr;
    for (const auto& s : specs_)
      if (s.name == name) spec = &s;
    if (!spec) throw UsageError("unknown option --" + name);
    if (!spec->takes_value) {
      if (inline_value) throw UsageError("option --" + name + " takes no value");
      values_[name] = "1";
      continue;
    }
    if (values_.count(name)) throw UsageError("option --" + name + " is given twice");
    if (inline_value) {
      values_[name] = *inline_value;
    } else {
      // "--out --seed 3": a flag followed by another flag has no value (negative numbers
      // such as "--offset -0.08" are values).
      const bool next_is_flag = i + 1 < argv.size() && argv[i + 1].rfind("--", 0) == 0;
      if (i + 1 >= argv.size() || next_is_flag)
        throw UsageError("option --" + name + " needs a value (" + spec->value_name + ")");
      values_[name] = argv[++i];
    }
  }
}

bool Args::flag(const std::string& name) const {
  return values_.count(name) > 0;
}

std::optional<std::string> Args::value(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::optional<double> Args::number(const std::string& name, double min, double max) const {
  auto v = value(name);
  if (!v) return std::nullopt;
  double x = 0;
  auto [p, ec] = std::from_chars(v->data(), v->data() + v->size(), x);
  if (ec != std::errc() || p != v->data() + v->size() || !std::isfinite(x))
    throw UsageError("--" + name + ": '" + *v + "' is not a number");
  if (x < min || x > max) {
    std::ostringstream s;
    s << "--" << name << ": " << x << " is out of range [" << min << ", " << max << "]";
    throw UsageError(s.str());
  }
  return x;
}

std::optional<long long> Args::integer(const std::string& name, long long min,
                                       long long max) const {
  auto v = value(name);
  if (!v) return std::nullopt;
  long long x = 0;
  auto [p, ec] = std::from_chars(v->data(), v->data() + v->size(), x);
  if (ec != std::errc() || p != v->data() + v->size())
    throw UsageError("--" + name + ": '" + *v + "' is not an integer");
  if (x < min || x > max)
    throw UsageError("--" + name + ": " + std::to_string(x) + " is out of range [" +
                     std::to_string(min) + ", " + std::to_string(max) + "]");
  return x;
}

std::optional<std::pair<int, int>> Args::size(const std::string& name) const {
  auto v = value(name);
  if (!v) return std::nullopt;
  const auto x = v->find('x');
  int w = 0, h = 0;
  bool ok = x != std::string::npos;
  if (ok) {
    auto r1 = std::from_chars(v->data(), v->data() + x, w);
    auto r2 = std::from_chars(v->data() + x + 1, v->data() + v->size(), h);
    ok = r1.ec == std::errc() && r1.ptr == v->data() + x && r2.ec == std::errc() &&
         r2.ptr == v->data() + v->size();
  }
  if (!ok)
    throw UsageError("--" + name + ": '" + *v + "' is not a size WIDTHxHEIGHT, e.g. 1280x720");
  if (w < limits::kMinImageSide || h < limits::kMinImageSide || w > limits::kMaxImageSide ||
      h > limits::kMaxImageSide)
    throw UsageError("--" + name + ": " + *v + " is out of range (" +
                     std::to_string(limits::kMinImageSide) + " to " +
                     std::to_string(limits::kMaxImageSide) + " pixels each way)");
  return std::make_pair(w, h);
}

std::optional<std::string> Args::choice(const std::string& name,
                                        const std::vector<std::string>& choices) const {
  auto v = value(name);
  if (!v) return std::nullopt;
  if (std::find(choices.begin(), choices.end(), *v) != choices.end()) return v;
  std::string known;
  for (const std::string& c : choices) known += (known.empty() ? "" : ", ") + c;
  throw UsageError("--" + name + ": '" + *v + "' is not one of " + known);
}

std::string Args::usage() const {
  std::string out;
  for (const auto& s : specs_) {
    std::string left = "  --" + s.name + (s.takes_value ? " " + s.value_name : "");
    if (left.size() < 26) left.resize(26, ' ');
    out += left + " " + s.help + "\n";
  }
  out += "  --help                   show this help\n";
  return out;
}

}  // namespace periskin::app
