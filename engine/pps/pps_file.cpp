#include "pps/pps_file.h"

#include <functional>
#include <map>
#include <optional>

#include "core/error.h"
#include "core/file_io.h"
#include "core/text_scanner.h"
#include "pps/text_support.h"

namespace periskin {

using pps_text::format_number;

std::string format_representation(const BodyRepresentation& body) {
  std::string s;
  s += "# Periskin peripersonal-space representation: parameters and counts per skin part.\n";
  s += "periskin_pps " + std::to_string(kPpsFileVersion) + "\n";
  for (const PartRepresentation& part : body.parts()) {
    const PpsParams& p = part.params();
    s += "part " + part.name() + "\n";
    s += "modality " + std::string(to_string(p.modality)) + "\n";
    s += "rf_preset " + std::string(to_string(p.rf.preset)) + "\n";
    s += "fields " + std::string(to_string(p.fields)) + "\n";
    s += "rf_shape " + std::string(to_string(p.rf.shape)) + "\n";
    s += "rf_half_angle_deg " + format_number(rad2deg(p.rf.half_angle)) + "\n";
    s += "rf_apex_offset " + format_number(p.rf.apex_offset) + "\n";
    s += "rf_extent " + format_number(p.rf.extent) + "\n";
    s += "rf_depth " + format_number(p.rf.depth) + "\n";
    s += "rf_below_skin " + std::string(to_string(p.rf.below_skin)) + "\n";
    s += "d_range (" + format_number(p.d_min) + " " + format_number(p.d_max) + ")\n";
    s += "d_bins " + std::to_string(p.d_bins) + "\n";
    s += "ttc_range (" + format_number(p.ttc_min) + " " + format_number(p.ttc_max) + ")\n";
    s += "ttc_bins " + std::to_string(p.ttc_bins) + "\n";
    s += "sigma_bins " + format_number(p.sigma_bins) + "\n";
    s += "normalisation " + std::string(to_string(p.normalisation)) + "\n";
    s += "min_bin_samples " + std::to_string(p.min_bin_samples) + "\n";
    s += "buffer_length " + format_number(p.buffer_length) + "\n";
    s += "sample_step " + format_number(p.sample_step) + "\n";
    s += "idle_clear " + format_number(p.idle_clear) + "\n";
    s += "threshold " + format_number(p.threshold) + "\n";
    s += std::string("use_object_radius ") + (p.use_object_radius ? "true" : "false") + "\n";
    s += "mapping " + pps_text::format_ints(part.mapping()) + "\n";
    for (int k = 0; k < part.size(); ++k) {
      const Representation& r = part.representation(k);
      s += "taxel " + std::to_string(part.ids()[k]) + " " +
           pps_text::format_counts(r.positive_counts()) + " " +
           pps_text::format_counts(r.negative_counts()) + "\n";
    }
    s += "end_part\n";
  }
  s += "end\n";
  return s;
}

namespace {

struct TaxelLine {
  const TextLine* line = nullptr;
  int id = 0;
  std::vector<std::uint32_t> pos, neg;
};

struct PartBlock {
  const TextLine* header = nullptr;
  std::string name;
  PpsParams params;
  std::vector<int> mapping;
  std::vector<TaxelLine> taxels;
  std::map<std::string, int> seen;  // key -> line, to reject duplicates
};

class Parser {
 public:
  Parser(std::string_view text, const std::string& file) : sc_(text, file) {}

  BodyRepresentation run() {
    BodyRepresentation body;
    bool have_header = false, ended = false;
    std::optional<PartBlock> part;
    for (const TextLine& line : sc_.lines()) {
      if (line.empty()) continue;
      const Token& key = line.tokens[0];
      if (ended) throw Error("text after 'end'", sc_.location(key));
      if (!have_header) {
        if (!key.is_word("periskin_pps"))
          throw Error("not a Periskin representation file (expected 'periskin_pps <version>')",
                      sc_.location(key));
        expect_tokens(line, 2, "periskin_pps");
        const long long v = pps_text::read_integer(sc_, line.tokens[1], "version", 0, 1 << 20);
        if (v != kPpsFileVersion)
          throw Error("unsupported version " + std::to_string(v) + " (this build reads version " +
                          std::to_string(kPpsFileVersion) + ")",
                      sc_.location(line.tokens[1], "version"));
        have_header = true;
        continue;
      }
      if (!part) {
        if (key.is_word("end")) {
          expect_tokens(line, 1, "end");
          ended = true;
          continue;
        }
        if (!key.is_word("part")) throw Error("expected 'part <name>' or 'end'", sc_.location(key));
        expect_tokens(line, 2, "part");
        if (line.tokens[1].kind != Token::Kind::Word)
          throw Error("a part name is a word, got '" + line.tokens[1].text + "'",
                      sc_.location(line.tokens[1], "part"));
        if (body.find(line.tokens[1].text))
          throw Error("part '" + line.tokens[1].text + "' appears twice",
                      sc_.location(line.tokens[1], "part"));
        part.emplace();
        part->header = &line;
        part->name = line.tokens[1].text;
        continue;
      }
      if (key.is_word("end"))
        throw Error("'end' inside part '" + part->name + "' (missing 'end_part')",
                    sc_.location(key));
      if (key.is_word("end_part")) {
        expect_tokens(line, 1, "end_part");
        body.add(finish(*part));
        part.reset();
        continue;
      }
      part_line(*part, line);
    }
    if (!have_header)
      throw Error("empty file (expected 'periskin_pps <version>')", {sc_.file_name()});
    if (part)
      throw Error("part '" + part->name + "' is never closed with 'end_part' (truncated file?)",
                  sc_.location(*part->header, part->name));
    if (!ended) throw Error("missing the final 'end' line (truncated file?)", {sc_.file_name()});
    return body;
  }

 private:
  void expect_tokens(const TextLine& line, std::size_t n, const std::string& field) const {
    if (line.tokens.size() != n)
      throw Error("'" + field + "' takes " + std::to_string(n - 1) + " value(s), got " +
                      std::to_string(line.tokens.size() - 1),
                  sc_.location(line.tokens.size() > n ? line.tokens[n] : line.tokens[0], field));
  }

  double number(const TextLine& line, const std::string& field) const {
    expect_tokens(line, 2, field);
    const Token& t = line.tokens[1];
    if (t.kind != Token::Kind::Number)
      throw Error("expected a number, got '" + t.text + "'", sc_.location(t, field));
    return t.number;
  }

  std::string word(const TextLine& line, const std::string& field) const {
    expect_tokens(line, 2, field);
    const Token& t = line.tokens[1];
    if (t.kind != Token::Kind::Word)
      throw Error("expected a word, got '" + t.text + "'", sc_.location(t, field));
    return t.text;
  }

  std::pair<double, double> range(const TextLine& line, const std::string& field) const {
    std::size_t i = 1;
    const auto v = read_number_list(sc_, line, i, field);
    if (v.size() != 2 || i != line.tokens.size())
      throw Error("expected '(min max)'", sc_.location(line.tokens[0], field));
    return {v[0], v[1]};
  }

  void part_line(PartBlock& part, const TextLine& line) {
    const Token& key = line.tokens[0];
    if (key.kind != Token::Kind::Word)
      throw Error("expected a key, got '" + key.text + "'", sc_.location(key));
    const std::string field = part.name + "." + key.text;
    PpsParams& p = part.params;
    if (key.text == "taxel") {
      TaxelLine t;
      t.line = &line;
      if (line.tokens.size() < 2)
        throw Error("'taxel' needs an id and two lists", sc_.location(key, field));
      t.id = static_cast<int>(pps_text::read_integer(sc_, line.tokens[1], field, 0, (1 << 20) - 1));
      std::size_t i = 2;
      t.pos = pps_text::read_count_list(sc_, line, i, field + ".positive");
      t.neg = pps_text::read_count_list(sc_, line, i, field + ".negative");
      if (i != line.tokens.size())
        throw Error("unexpected text after the counts", sc_.location(line.tokens[i], field));
      part.taxels.push_back(std::move(t));
      return;
    }
    if (auto [it, fresh] = part.seen.emplace(key.text, line.number); !fresh)
      throw Error("'" + key.text + "' is given twice in this part (first on line " +
                      std::to_string(it->second) + ")",
                  sc_.location(key, field));
    const std::map<std::string, std::function<void()>> setters = {
        {"modality",
         [&] {
           const auto m = modality_from_string(word(line, field));
           if (!m) throw Error("expected 1D or 2D", sc_.location(line.tokens[1], field));
           p.modality = *m;
         }},
        {"rf_preset",
         [&] {
           const auto r = rf_preset_from_string(word(line, field));
           if (!r)
             throw Error("expected original, later or custom", sc_.location(line.tokens[1], field));
           p.rf.preset = *r;
         }},
        {"fields",
         [&] {
           const auto f = taxel_fields_from_string(word(line, field));
           if (!f) throw Error("expected virtual or every_taxel", sc_.location(line.tokens[1], field));
           p.fields = *f;
         }},
        {"rf_shape",
         [&] {
           const auto s = rf_shape_from_string(word(line, field));
           if (!s)
             throw Error("expected cone or spherical_sector", sc_.location(line.tokens[1], field));
           p.rf.shape = *s;
         }},
        {"rf_half_angle_deg", [&] { p.rf.half_angle = deg2rad(number(line, field)); }},
        {"rf_apex_offset", [&] { p.rf.apex_offset = number(line, field); }},
        {"rf_extent", [&] { p.rf.extent = number(line, field); }},
        {"rf_depth", [&] { p.rf.depth = number(line, field); }},
        {"rf_below_skin",
         [&] {
           const auto b = below_skin_from_string(word(line, field));
           if (!b)
             throw Error("expected cylinder or mirrored", sc_.location(line.tokens[1], field));
           p.rf.below_skin = *b;
         }},
        {"d_range", [&] { std::tie(p.d_min, p.d_max) = range(line, field); }},
        {"d_bins", [&] { p.d_bins = static_cast<int>(integer(line, field)); }},
        {"ttc_range", [&] { std::tie(p.ttc_min, p.ttc_max) = range(line, field); }},
        {"ttc_bins", [&] { p.ttc_bins = static_cast<int>(integer(line, field)); }},
        {"sigma_bins", [&] { p.sigma_bins = number(line, field); }},
        {"normalisation",
         [&] {
           const auto n = normalisation_from_string(word(line, field));
           if (!n)
             throw Error("expected probability or peak_one", sc_.location(line.tokens[1], field));
           p.normalisation = *n;
         }},
        {"min_bin_samples", [&] { p.min_bin_samples = static_cast<int>(integer(line, field)); }},
        {"buffer_length", [&] { p.buffer_length = number(line, field); }},
        {"sample_step", [&] { p.sample_step = number(line, field); }},
        {"idle_clear", [&] { p.idle_clear = number(line, field); }},
        {"threshold", [&] { p.threshold = number(line, field); }},
        {"use_object_radius",
         [&] {
           const std::string w = word(line, field);
           if (w != "true" && w != "false")
             throw Error("expected true or false", sc_.location(line.tokens[1], field));
           p.use_object_radius = w == "true";
         }},
        {"mapping",
         [&] {
           std::size_t i = 1;
           const auto v = read_number_list(sc_, line, i, field);
           if (i != line.tokens.size())
             throw Error("unexpected text after the mapping", sc_.location(line.tokens[i], field));
           part.mapping.clear();
           for (std::size_t k = 0; k < v.size(); ++k) {
             const Token& t = line.tokens[2 + k];
             part.mapping.push_back(
                 static_cast<int>(pps_text::read_integer(sc_, t, field, -1000000, 1 << 20)));
           }
         }},
    };
    const auto it = setters.find(key.text);
    if (it == setters.end())
      throw Error("unknown key '" + key.text + "'", sc_.location(key, field));
    it->second();
  }

  long long integer(const TextLine& line, const std::string& field) const {
    expect_tokens(line, 2, field);
    return pps_text::read_integer(sc_, line.tokens[1], field, -(1LL << 31), (1LL << 31) - 1);
  }

  PartRepresentation finish(PartBlock& b) {
    // Files written before the presets existed spell their field out with rf_*.
    if (!b.seen.count("rf_preset")) b.params.rf.preset = RfPreset::Custom;
    if (!b.seen.count("fields")) b.params.fields = TaxelFields::EveryTaxel;
    b.params.validate(sc_.location(*b.header));
    std::vector<int> ids;
    std::map<int, int> first_line;
    for (const auto& t : b.taxels) {
      if (auto [it, fresh] = first_line.emplace(t.id, t.line->number); !fresh)
        throw Error("virtual taxel " + std::to_string(t.id) + " appears twice (first on line " +
                        std::to_string(it->second) + ")",
                    sc_.location(t.line->tokens[1], b.name + ".taxel"));
      ids.push_back(t.id);
    }
    std::optional<PartRepresentation> part;
    try {
      part.emplace(b.name, b.params, b.mapping, ids);
    } catch (const Error& e) {
      SourceLocation w = sc_.location(*b.header, e.where().field);
      throw Error(e.message(), w);
    }
    const std::size_t bins = static_cast<std::size_t>(b.params.bin_count());
    for (std::size_t k = 0; k < b.taxels.size(); ++k) {
      const TaxelLine& t = b.taxels[k];
      if (t.pos.size() != bins || t.neg.size() != bins)
        throw Error("expected " + std::to_string(bins) +
                        " counts per list (d_bins x ttc_bins), got " +
                        std::to_string(t.pos.size()) + " and " + std::to_string(t.neg.size()),
                    sc_.location(*t.line, b.name + ".taxel " + std::to_string(t.id)));
      part->representation(static_cast<int>(k)).set_counts(t.pos, t.neg);
    }
    return std::move(*part);
  }

  TextScanner sc_;
};

}  // namespace

BodyRepresentation parse_representation(std::string_view text, const std::string& file_name) {
  return Parser(text, file_name).run();
}

void save_representation(const std::filesystem::path& path, const BodyRepresentation& body) {
  write_file_atomic(path, format_representation(body));
}

BodyRepresentation load_representation(const std::filesystem::path& path) {
  return parse_representation(read_text_file(path), path.string());
}

void load_representation_into(const std::filesystem::path& path, BodyRepresentation& target) {
  BodyRepresentation loaded = load_representation(path);
  target = std::move(loaded);
}

}  // namespace periskin
