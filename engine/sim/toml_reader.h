// Strict reading of TOML tables for scene files: every value is checked for its
// type and range, every key the engine does not read is an error, and every
// error names file:line:col and the dotted field ("robot.joints.l_elbow").
//
// toml++ is used only behind this header so the rest of sim/ stays free of it.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/math.h"

namespace toml {
inline namespace v3 {
class table;
class node;
}  // namespace v3
}  // namespace toml

namespace periskin {

// Where each value that was read stands in the file, by dotted field: "pps.load",
// "showers[0].slot", and for the elements of an array "skin.selected[2]". Checks
// made after parsing (against the skin, the files a scene names) report these.
using FieldLocations = std::map<std::string, SourceLocation>;

// One TOML table being read. Keys are marked as used by the getters; finish()
// throws for any key left unread (a typo in a scene file must not pass silently).
class TomlTable {
 public:
  TomlTable(const toml::table& table, std::string path, std::shared_ptr<const std::string> file,
            std::shared_ptr<FieldLocations> locations = nullptr);

  bool has(const std::string& key) const;
  std::vector<std::string> keys() const;  // in file order

  std::optional<std::string> get_string(const std::string& key);
  std::optional<bool> get_bool(const std::string& key);
  // Integers are accepted where doubles are expected.
  std::optional<double> get_number(const std::string& key, double min, double max);
  std::optional<long long> get_int(const std::string& key, long long min, long long max);
  std::optional<Vec3> get_vec3(const std::string& key);
  std::optional<std::vector<std::string>> get_strings(const std::string& key);
  // One string or an array of them ("a" reads as ["a"]).
  std::optional<std::vector<std::string>> get_string_or_strings(const std::string& key);
  std::optional<std::vector<double>> get_numbers(const std::string& key, double min, double max);
  std::optional<TomlTable> get_table(const std::string& key);
  // An array of tables ([[objects]]); empty when absent.
  std::vector<TomlTable> get_tables(const std::string& key);

  // Location of a key's value (or of the table itself when `key` is empty).
  SourceLocation location(const std::string& key = {}) const;
  // Location of the element `index` of an array's value ("key[index]"); the array's when
  // it has no such element.
  SourceLocation location(const std::string& key, std::size_t index) const;
  // An Error located at `key`, with the dotted field name.
  Error error(const std::string& key, const std::string& message) const;

  // Throws for the first key that no getter asked for.
  void finish() const;

  const std::string& path() const { return path_; }

 private:
  const toml::node* node(const std::string& key) const;
  // Marks `key` as read and records where it (and its elements, for an array) stands.
  void use(const std::string& key, const toml::node& n);
  const toml::table* table_;
  std::string path_;  // dotted path of this table ("" for the root)
  std::shared_ptr<const std::string> file_;
  std::shared_ptr<FieldLocations> locations_;
  std::set<std::string> used_;
};

// Parses a TOML document. Syntax errors become Error with file:line:col.
// The returned object owns the parsed document; root() reads it.
class TomlDocument {
 public:
  TomlDocument(std::string_view text, const std::string& file_name);
  static TomlDocument load(const std::filesystem::path& path);
  ~TomlDocument();
  TomlDocument(TomlDocument&&) noexcept;
  TomlTable root() const;
  // Where the values read so far through root() and its tables stand.
  const FieldLocations& locations() const { return *locations_; }

 private:
  std::unique_ptr<toml::table> doc_;
  std::shared_ptr<const std::string> file_;
  std::shared_ptr<FieldLocations> locations_;
};

}  // namespace periskin
