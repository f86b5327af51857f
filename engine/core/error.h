// periskin::Error: the one exception type of the engine.
//
// Parse boundaries (scene files, skin position files, representation files,
// network input) throw Error with the location of the problem so that the user
// reads "file:line:col: field: what is wrong". The engine never calls exit().
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace periskin {

struct SourceLocation {
  SourceLocation() = default;
  SourceLocation(std::string file_, int line_ = 0, int column_ = 0, std::string field_ = {})
      : file(std::move(file_)), line(line_), column(column_), field(std::move(field_)) {}

  std::string file;   // path as given by the user; empty when not from a file
  int line = 0;       // 1-based; 0 = unknown
  int column = 0;     // 1-based; 0 = unknown
  std::string field;  // e.g. "robot.posture.l_elbow"; empty when not applicable

  // "file:line:col" (parts that are unknown are left out), empty when nothing is known.
  std::string to_string() const;
};

// "file:line:col: field: message", the parts that are unknown left out.
std::string located_message(const std::string& message, const SourceLocation& where);

// A problem that does not stop a load (a quirk of a real file), located like an Error.
struct Warning {
  std::string message;
  SourceLocation where;
  std::string text() const { return located_message(message, where); }
};

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message, SourceLocation where = {});

  const SourceLocation& where() const { return where_; }
  // The message without the location prefix.
  const std::string& message() const { return message_; }

  // A copy with the location filled in where it was unknown (used when a
  // lower layer throws without knowing the file name).
  Error with_file(const std::string& file) const;

 private:
  std::string message_;
  SourceLocation where_;
};

}  // namespace periskin
