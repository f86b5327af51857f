#include "core/error.h"

namespace periskin {

std::string SourceLocation::to_string() const {
  std::string s = file;
  if (line > 0) {
    s.append(s.empty() ? "line " : ":");
    s.append(std::to_string(line));
    if (column > 0) {
      s.push_back(':');
      s.append(std::to_string(column));
    }
  }
  return s;
}

Error::Error(const std::string& message, SourceLocation where)
    : std::runtime_error(located_message(message, where)),
      message_(message),
      where_(std::move(where)) {}

std::string located_message(const std::string& message, const SourceLocation& where) {
  std::string s = where.to_string();
  if (!s.empty()) s += ": ";
  if (!where.field.empty()) s += where.field + ": ";
  return s + message;
}

Error Error::with_file(const std::string& file) const {
  SourceLocation w = where_;
  if (w.file.empty()) w.file = file;
  return Error(message_, w);
}

}  // namespace periskin
