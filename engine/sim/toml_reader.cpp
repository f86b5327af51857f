#include "sim/toml_reader.h"

#include <toml++/toml.h>

#include <cmath>
#include <sstream>

#include "core/file_io.h"

namespace periskin {

namespace {
std::string join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a number";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::table:
      return "a table";
    default:
      return "a date/time";
  }
}

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
}  // namespace

TomlTable::TomlTable(const toml::table& table, std::string path,
                     std::shared_ptr<const std::string> file,
                     std::shared_ptr<FieldLocations> locations)
    : table_(&table),
      path_(std::move(path)),
      file_(std::move(file)),
      locations_(locations ? std::move(locations) : std::make_shared<FieldLocations>()) {}

void TomlTable::use(const std::string& key, const toml::node& n) {
  used_.insert(key);
  const std::string field = join(path_, key);
  const auto at = [&](const toml::node& x, const std::string& f) {
    const auto& b = x.source().begin;
    (*locations_)[f] = {*file_, static_cast<int>(b.line), static_cast<int>(b.column), f};
  };
  at(n, field);
  if (const toml::array* a = n.as_array(); a && !a->is_array_of_tables())
    for (std::size_t i = 0; i < a->size(); ++i)
      at(*a->get(i), field + "[" + std::to_string(i) + "]");
}

const toml::node* TomlTable::node(const std::string& key) const {
  return table_->get(key);
}

bool TomlTable::has(const std::string& key) const {
  return node(key) != nullptr;
}

std::vector<std::string> TomlTable::keys() const {
  std::vector<std::pair<toml::source_position, std::string>> k;
  for (const auto& [key, value] : *table_)
    k.emplace_back(value.source().begin, std::string(key.str()));
  std::stable_sort(k.begin(), k.end(), [](const auto& a, const auto& b) {
    return a.first.line != b.first.line ? a.first.line < b.first.line
                                        : a.first.column < b.first.column;
  });
  std::vector<std::string> out;
  for (auto& [pos, key] : k) out.push_back(std::move(key));
  return out;
}

SourceLocation TomlTable::location(const std::string& key) const {
  const toml::node* n = key.empty() ? table_ : node(key);
  if (!n) n = table_;
  const auto& b = n->source().begin;
  return {*file_, static_cast<int>(b.line), static_cast<int>(b.column),
          key.empty() ? path_ : join(path_, key)};
}

SourceLocation TomlTable::location(const std::string& key, std::size_t index) const {
  const toml::node* n = node(key);
  const toml::array* a = n ? n->as_array() : nullptr;
  if (!a || index >= a->size()) return location(key);
  const auto& b = a->get(index)->source().begin;
  return {*file_, static_cast<int>(b.line), static_cast<int>(b.column),
          join(path_, key) + "[" + std::to_string(index) + "]"};
}

Error TomlTable::error(const std::string& key, const std::string& message) const {
  return Error(message, location(key));
}

std::optional<std::string> TomlTable::get_string(const std::string& key) {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  use(key, *n);
  if (!n->is_string()) throw error(key, "expected a string, found " + type_name(*n));
  return std::string(n->as_string()->get());
}

std::optional<bool> TomlTable::get_bool(const std::string& key) {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  use(key, *n);
  if (!n->is_boolean()) throw error(key, "expected true or false, found " + type_name(*n));
  return n->as_boolean()->get();
}

std::optional<double> TomlTable::get_number(const std::string& key, double min, double max) {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  use(key, *n);
  double v = 0;
  if (n->is_integer()) {
    v = static_cast<double>(n->as_integer()->get());
  } else if (n->is_floating_point()) {
    v = n->as_floating_point()->get();
  } else {
    throw error(key, "expected a number, found " + type_name(*n));
  }
  if (!std::isfinite(v)) throw error(key, "must be a finite number");
  if (v < min || v > max)
    throw error(key, "value " + fmt(v) + " is out of range [" + fmt(min) + ", " + fmt(max) + "]");
  return v;
}

std::optional<long long> TomlTable::get_int(const std::string& key, long long min, long long max) {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  use(key, *n);
  if (!n->is_integer()) throw error(key, "expected an integer, found " + type_name(*n));
  const long long v = n->as_integer()->get();
  if (v < min || v > max)
    throw error(key, "value " + std::to_string(v) + " is out of range [" + std::to_string(min) +
                         ", " + std::to_string(max) + "]");
  return v;
}

std::optional<std::vector<double>> TomlTable::get_numbers(const std::string& key, double min,
                                                          double max) {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  use(key, *n);
  const toml::array* a = n->as_array();
  if (!a) throw error(key, "expected an array of numbers, found " + type_name(*n));
  std::vector<double> out;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::node& e = *a->get(i);
    double v = 0;
    if (e.is_integer()) {
      v = static_cast<double>(e.as_integer()->get());
    } else if (e.is_floating_point()) {
      v = e.as_floating_point()->get();
    } else {
      const auto& b = e.source().begin;
      throw Error("element " + std::to_string(i) + " should be a number, found " + type_name(e),
                  {*file_, static_cast<int>(b.line), static_cast<int>(b.column), join(path_, key)});
    }
    if (!std::isfinite(v) || v < min || v > max) {
      const auto& b = e.source().begin;
      throw Error("element " + std::to_string(i) + " = " + fmt(v) + " is out of range [" +
                      fmt(min) + ", " + fmt(max) + "]",
                  {*file_, static_cast<int>(b.line), static_cast<int>(b.column), join(path_, key)});
    }
    out.push_back(v);
  }
  return out;
}

std::optional<Vec3> TomlTable::get_vec3(const std::string& key) {
  auto v = get_numbers(key, -1e6, 1e6);
  if (!v) return std::nullopt;
  if (v->size() != 3)
    throw error(key, "expected 3 numbers [x, y, z], found " + std::to_string(v->size()));
  return Vec3((*v)[0], (*v)[1], (*v)[2]);
}

std::optional<std::vector<std::string>> TomlTable::get_strings(const std::string& key) {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  use(key, *n);
  const toml::array* a = n->as_array();
  if (!a) throw error(key, "expected an array of strings, found " + type_name(*n));
  std::vector<std::string> out;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::node& e = *a->get(i);
    if (!e.is_string()) {
      const auto& b = e.source().begin;
      throw Error("element " + std::to_string(i) + " should be a string, found " + type_name(e),
                  {*file_, static_cast<int>(b.line), static_cast<int>(b.column), join(path_, key)});
    }
    out.emplace_back(e.as_string()->get());
  }
  return out;
}

std::optional<std::vector<std::string>> TomlTable::get_string_or_strings(const std::string& key) {
  const toml::node* n = node(key);
  if (n && n->is_string()) return std::vector<std::string>{*get_string(key)};
  return get_strings(key);
}

std::optional<TomlTable> TomlTable::get_table(const std::string& key) {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  use(key, *n);
  if (!n->is_table()) throw error(key, "expected a table, found " + type_name(*n));
  return TomlTable(*n->as_table(), join(path_, key), file_, locations_);
}

std::vector<TomlTable> TomlTable::get_tables(const std::string& key) {
  std::vector<TomlTable> out;
  const toml::node* n = node(key);
  if (!n) return out;
  use(key, *n);
  const toml::array* a = n->as_array();
  if (!a || !a->is_array_of_tables())
    throw error(key, "expected an array of tables ([[" + join(path_, key) + "]])");
  for (std::size_t i = 0; i < a->size(); ++i)
    out.emplace_back(*a->get(i)->as_table(), join(path_, key) + "[" + std::to_string(i) + "]",
                     file_, locations_);
  return out;
}

void TomlTable::finish() const {
  for (const auto& key : keys())
    if (!used_.count(key)) throw error(key, "unknown key '" + key + "'");
}

TomlDocument::TomlDocument(std::string_view text, const std::string& file_name)
    : file_(std::make_shared<const std::string>(file_name)),
      locations_(std::make_shared<FieldLocations>()) {
  try {
    doc_ = std::make_unique<toml::table>(toml::parse(text, file_name));
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw Error(std::string(e.description()),
                {file_name, static_cast<int>(b.line), static_cast<int>(b.column)});
  }
}

TomlDocument TomlDocument::load(const std::filesystem::path& path) {
  return TomlDocument(read_text_file(path), path.string());
}

TomlDocument::~TomlDocument() = default;
TomlDocument::TomlDocument(TomlDocument&&) noexcept = default;

TomlTable TomlDocument::root() const {
  return TomlTable(*doc_, "", file_, locations_);
}

}  // namespace periskin
