// A small, strict command-line parser for the sub-commands: "--name value",
// "--name=value" and boolean "--flag". Unknown flags and bad values are errors
// (exit code 2) that say which flag is wrong and what was expected.
#pragma once

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace periskin::app {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Args {
 public:
  struct Spec {
    std::string name;  // without dashes: "scene"
    bool takes_value;  // false: a boolean flag
    std::string help;  // for --help
    std::string value_name = "VALUE";
  };

  // Throws UsageError for unknown flags or missing values. "--help" sets help().
  Args(const std::vector<std::string>& argv, std::vector<Spec> specs, bool allow_positional = true);

  bool help() const { return help_; }
  bool flag(const std::string& name) const;
  std::optional<std::string> value(const std::string& name) const;
  const std::vector<std::string>& positional() const { return positional_; }

  // Typed getters: throw UsageError naming the flag when the value is malformed or out of range.
  std::optional<double> number(const std::string& name, double min, double max) const;
  std::optional<long long> integer(const std::string& name, long long min, long long max) const;
  // "WxH", e.g. "1280x720".
  std::optional<std::pair<int, int>> size(const std::string& name) const;
  // One of `choices` (exactly), e.g. --quality high|fast|auto.
  std::optional<std::string> choice(const std::string& name,
                                    const std::vector<std::string>& choices) const;

  // "  --name VALUE   help" lines.
  std::string usage() const;

 private:
  std::vector<Spec> specs_;
  std::map<std::string, std::string> values_;
  std::vector<std::string> positional_;
  bool help_ = false;
};

}  // namespace periskin::app
