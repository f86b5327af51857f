// [SECTION] Header       name, spatial_sampling, taxel2Repr (a list that may span lines)
// [SECTION] Rows         the [calibration] section
// [SECTION] Taxels       which rows are pressure taxels; normals the file leaves out
// [SECTION] Export
#include "skin/position_file.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>

#include "core/error.h"
#include "core/file_io.h"
#include "core/text_scanner.h"
#include "skin/triangle_module.h"

namespace periskin {
namespace {

constexpr double kMaxCoordinate = 2.0;  // m: no taxel is that far from its link frame
constexpr double kMaxNormalComponent = 1.5;

struct Row {
  std::array<double, 6> v{};
  int line = 0;
};

struct Header {
  std::optional<Token> name;
  std::optional<Token> spatial_sampling;
  std::vector<Token> taxel2repr;  // the numbers, with their locations
  std::optional<Token> taxel2repr_open;
  std::optional<TextLine> calibration;
};

std::string known_part_names() {
  std::string s;
  for (const SkinPartId id : kAllSkinParts) {
    if (!s.empty()) s += ", ";
    s += skin_part_name(id);
  }
  return s + " (or chest)";
}

// ---- [SECTION] Header --------------------------------------------------------------------------
// Reads the parenthesised list that opens at lines[li].tokens[ti], across lines if
// needed; leaves li on the line of the closing parenthesis.
std::vector<Token> read_list(const TextScanner& sc, std::size_t& li, std::size_t ti,
                             const std::string& field) {
  const auto& lines = sc.lines();
  const Token& open = lines[li].tokens[ti];
  std::vector<Token> out;
  std::size_t i = ti + 1;
  for (; li < lines.size(); ++li, i = 0) {
    const auto& tk = lines[li].tokens;
    for (; i < tk.size(); ++i) {
      if (tk[i].kind == Token::Kind::Close) {
        if (i + 1 < tk.size())
          throw Error("unexpected '" + tk[i + 1].text + "' after the list",
                      sc.location(tk[i + 1], field));
        return out;
      }
      if (tk[i].kind == Token::Kind::Word && !tk[i].text.empty() && tk[i].text[0] == '[')
        throw Error("list opened here is not closed before " + tk[i].text,
                    sc.location(open, field));
      if (tk[i].kind != Token::Kind::Number)
        throw Error("expected an integer in the list, got '" + tk[i].text + "'",
                    sc.location(tk[i], field));
      out.push_back(tk[i]);
    }
  }
  throw Error("list opened here is never closed", sc.location(open, field));
}

Header read_header(const TextScanner& sc, std::size_t& li) {
  Header h;
  const auto& lines = sc.lines();
  for (; li < lines.size(); ++li) {
    const TextLine& line = lines[li];
    if (line.empty()) continue;
    const Token& key = line.tokens[0];
    if (key.is_word("[calibration]")) {
      if (line.tokens.size() > 1)
        throw Error("unexpected '" + line.tokens[1].text + "' after [calibration]",
                    sc.location(line.tokens[1]));
      h.calibration = line;
      ++li;
      return h;
    }
    if (key.kind == Token::Kind::Number)
      throw Error(
          "missing section [calibration]: the rows of numbers must follow a "
          "[calibration] line",
          sc.location(key));
    if (key.kind != Token::Kind::Word)
      throw Error("expected a key (name, spatial_sampling, taxel2Repr) or [calibration], got '" +
                      key.text + "'",
                  sc.location(key));
    auto single_word = [&](std::optional<Token>& into) {
      if (into) throw Error("'" + key.text + "' given twice", sc.location(key, key.text));
      if (line.tokens.size() != 2 || line.tokens[1].kind != Token::Kind::Word)
        throw Error("expected one word after '" + key.text + "'",
                    sc.location(line.tokens.size() > 1 ? line.tokens[1] : key, key.text));
      into = line.tokens[1];
    };
    if (key.text == "name") {
      single_word(h.name);
    } else if (key.text == "spatial_sampling") {
      single_word(h.spatial_sampling);
      const std::string& v = h.spatial_sampling->text;
      if (v != "taxel" && v != "triangle")
        throw Error("expected 'taxel' or 'triangle', got '" + v + "'",
                    sc.location(*h.spatial_sampling, "spatial_sampling"));
    } else if (key.text == "taxel2Repr") {
      if (h.taxel2repr_open)
        throw Error("'taxel2Repr' given twice", sc.location(key, "taxel2Repr"));
      if (line.tokens.size() < 2 || line.tokens[1].kind != Token::Kind::Open)
        throw Error("expected '(' to open the list",
                    sc.location(line.tokens.size() > 1 ? line.tokens[1] : key, "taxel2Repr"));
      h.taxel2repr_open = line.tokens[1];
      h.taxel2repr = read_list(sc, li, 1, "taxel2Repr");
    }
    // Other keys are tolerated (skinGui ignores what it does not know either).
  }
  return h;
}

// ---- [SECTION] Rows ----------------------------------------------------------------------------
std::vector<Row> read_rows(const TextScanner& sc, std::size_t li) {
  static const char* kColumns[6] = {"x", "y", "z", "nx", "ny", "nz"};
  std::vector<Row> rows;
  for (const auto& lines = sc.lines(); li < lines.size(); ++li) {
    const TextLine& line = lines[li];
    if (line.empty()) continue;
    const std::string field = "[calibration] row " + std::to_string(rows.size());
    for (const Token& t : line.tokens)
      if (t.kind != Token::Kind::Number)
        throw Error("expected a number, got '" + t.text + "'", sc.location(t, field));
    if (line.tokens.size() != 6)
      throw Error(
          "expected 6 numbers (x y z nx ny nz), found " + std::to_string(line.tokens.size()),
          sc.location(line.tokens[std::min<std::size_t>(6, line.tokens.size() - 1)], field));
    Row r;
    r.line = line.number;
    for (std::size_t c = 0; c < 6; ++c) {
      r.v[c] = line.tokens[c].number;
      const double limit = c < 3 ? kMaxCoordinate : kMaxNormalComponent;
      if (std::abs(r.v[c]) > limit)
        throw Error(std::string(kColumns[c]) + " = " + line.tokens[c].text + " is out of range (|" +
                        kColumns[c] + "| <= " + (c < 3 ? "2 m" : "1.5") + ")",
                    sc.location(line.tokens[c], field));
    }
    rows.push_back(r);
  }
  return rows;
}

// ---- [SECTION] Taxels --------------------------------------------------------------------------
bool is_hand(SkinPartId id) {
  return id == SkinPartId::LeftHand || id == SkinPartId::RightHand;
}

// Normals the file leaves at zero (the real V1 "nomesh" files): the normal of the
// plane through the taxel's neighbours, turned away from the middle of the part.
void estimate_missing_normals(std::vector<Taxel>& taxels, const std::vector<bool>& missing) {
  Vec3 centroid = Vec3::Zero();
  for (const Taxel& t : taxels) centroid += t.position;
  centroid /= static_cast<double>(std::max<std::size_t>(1, taxels.size()));
  for (std::size_t i = 0; i < taxels.size(); ++i) {
    if (!missing[i]) continue;
    const Vec3 p = taxels[i].position;
    std::vector<std::pair<double, std::size_t>> near;
    for (std::size_t j = 0; j < taxels.size(); ++j) {
      const double d = (taxels[j].position - p).norm();
      if (j != i && d > 1e-4 && d < 0.02) near.emplace_back(d, j);
    }
    std::sort(near.begin(), near.end());
    if (near.size() > 8) near.resize(8);
    Vec3 away = p - centroid;
    if (away.norm() < 1e-9) away = Vec3::UnitZ();
    Vec3 n = away.normalized();
    if (near.size() >= 3) {
      Vec3 mean = p;
      for (const auto& [d, j] : near) mean += taxels[j].position;
      mean /= static_cast<double>(near.size() + 1);
      Mat3 cov = (p - mean) * (p - mean).transpose();
      for (const auto& [d, j] : near)
        cov += (taxels[j].position - mean) * (taxels[j].position - mean).transpose();
      const Eigen::SelfAdjointEigenSolver<Mat3> eig(cov);
      // A plane only when the neighbours spread in two directions.
      if (eig.eigenvalues()[1] > 4 * eig.eigenvalues()[0]) n = eig.eigenvectors().col(0);
    }
    taxels[i].normal = n.dot(away) < 0 ? Vec3(-n) : n;
  }
}

}  // namespace

SkinPart parse_skin_position_file(std::string_view text, const std::string& file_name,
                                  std::optional<SkinPartId> id) {
  const TextScanner sc(text, file_name);
  std::size_t li = 0;
  const Header h = read_header(sc, li);
  const SourceLocation end_of_file = sc.end_location();
  if (!id) {
    if (!h.name)
      throw Error("missing 'name' (the skin part: " + known_part_names() + ")", end_of_file);
    id = skin_part_from_name(h.name->text);
    if (!id)
      throw Error("unknown skin part '" + h.name->text + "' (known: " + known_part_names() + ")",
                  sc.location(*h.name, "name"));
  }
  if (!h.calibration) throw Error("missing section [calibration]", end_of_file);

  SkinPart part;
  part.id = *id;
  part.name = skin_part_name(*id);
  part.link = skin_part_link(*id);
  part.num_slots = skin_part_slots(*id);
  part.source = file_name;
  const auto slots = static_cast<std::size_t>(part.num_slots);

  // taxel2Repr: one integer per slot, a representative slot, -1 or -2.
  if (h.taxel2repr_open) {
    if (h.taxel2repr.size() != slots)
      throw Error("taxel2Repr has " + std::to_string(h.taxel2repr.size()) + " entries, expected " +
                      std::to_string(slots) + " for " + part.name,
                  sc.location(*h.taxel2repr_open, "taxel2Repr"));
    for (const Token& t : h.taxel2repr) {
      if (t.number != std::floor(t.number) || t.number < -2 || t.number >= part.num_slots)
        throw Error("'" + t.text + "' is not a slot of " + part.name + " (0.." +
                        std::to_string(part.num_slots - 1) + "), -1 or -2",
                    sc.location(t, "taxel2Repr"));
      part.taxel2repr.push_back(static_cast<int>(t.number));
    }
  } else {
    part.taxel2repr.assign(slots, -1);
  }

  const std::vector<Row> rows = read_rows(sc, li);
  if (rows.size() != slots)
    throw Error("[calibration] has " + std::to_string(rows.size()) + " rows, expected " +
                    std::to_string(slots) + " (one per slot of " + part.name + ")",
                sc.location(*h.calibration, "[calibration]"));

  std::vector<bool> missing_normal;
  for (std::size_t s = 0; s < slots; ++s) {
    const Row& r = rows[s];
    if (std::all_of(r.v.begin(), r.v.end(), [](double v) { return v == 0.0; })) continue;
    const int repr = part.taxel2repr[s];
    const bool thermal = repr == -2 || (is_hand(*id) ? (h.taxel2repr_open && repr == -1)
                                                     : is_thermal_pad_slot(static_cast<int>(s)));
    if (thermal) continue;
    Taxel t;
    t.slot = static_cast<int>(s);
    t.position = Vec3(r.v[0], r.v[1], r.v[2]);
    const Vec3 n(r.v[3], r.v[4], r.v[5]);
    missing_normal.push_back(n.norm() < 1e-6);
    t.normal = missing_normal.back() ? Vec3::UnitZ() : n.normalized();
    t.representative = repr;
    part.taxels.push_back(t);
  }
  estimate_missing_normals(part.taxels, missing_normal);
  part.reindex();
  return part;
}

SkinPart read_skin_position_file(const std::filesystem::path& path, std::optional<SkinPartId> id) {
  return parse_skin_position_file(read_text_file(path), path.string(), id);
}

// ---- [SECTION] Export --------------------------------------------------------------------------
namespace {
void append_number(std::string& out, double v) {
  if (v == 0.0) v = 0.0;  // no "-0"
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest form that reads back exactly
  out.append(buf, r.ptr);
}
}  // namespace

std::string format_skin_position_file(const SkinPart& part) {
  std::vector<int> repr = part.taxel2repr;
  if (static_cast<int>(repr.size()) != part.num_slots) {
    repr.assign(static_cast<std::size_t>(std::max(0, part.num_slots)), -1);
    for (const Taxel& t : part.taxels)
      if (t.slot >= 0 && t.slot < part.num_slots)
        repr[static_cast<std::size_t>(t.slot)] = t.representative;
  }
  std::string out;
  out += "name             " + std::string(skin_part_name(part.id)) + "\n";
  out += "spatial_sampling taxel\n";
  out += "taxel2Repr       (";
  for (std::size_t i = 0; i < repr.size(); ++i) {
    if (i) out += ' ';
    out += std::to_string(repr[i]);
  }
  out += ")\n\n[calibration]\n";
  std::vector<const Taxel*> at(static_cast<std::size_t>(std::max(0, part.num_slots)), nullptr);
  for (const Taxel& t : part.taxels)
    if (t.slot >= 0 && t.slot < part.num_slots) at[static_cast<std::size_t>(t.slot)] = &t;
  for (const Taxel* t : at) {
    if (!t) {
      out += "0 0 0 0 0 0\n";
      continue;
    }
    const double v[6] = {t->position.x(), t->position.y(), t->position.z(),
                         t->normal.x(),   t->normal.y(),   t->normal.z()};
    for (int c = 0; c < 6; ++c) {
      if (c) out += ' ';
      append_number(out, v[c]);
    }
    out += '\n';
  }
  return out;
}

void write_skin_position_file(const std::filesystem::path& path, const SkinPart& part) {
  write_file_atomic(path, format_skin_position_file(part));
}

}  // namespace periskin
