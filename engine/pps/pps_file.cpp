// [SECTION] Writing
// [SECTION] The checksum
// [SECTION] Reading      version 1 and version 2
#include "pps/pps_file.h"

#include <functional>
#include <map>
#include <optional>

#include "core/error.h"
#include "core/file_io.h"
#include "core/limits.h"
#include "core/line_record.h"
#include "core/text_scanner.h"
#include "pps/text_support.h"

namespace periskin {

using pps_text::format_number;

namespace {

// Every required parameter key, in the order they are written; version 2 requires them all.
// rf_preset and fields are optional (absent: custom and every_taxel, what older files meant).
constexpr const char* kParameterKeys[] = {
    "modality",    "rf_shape",      "rf_half_angle_deg", "rf_apex_offset",   "rf_extent",
    "rf_depth",    "rf_below_skin", "d_range",           "d_bins",           "ttc_range",
    "ttc_bins",    "sigma_bins",    "normalisation",     "min_bin_samples",  "buffer_length",
    "sample_step", "idle_clear",    "threshold",         "use_object_radius"};

// ---- [SECTION] The checksum --------------------------------------------------------------------
// FNV-1a over the tokens of a line, a unit separator between tokens and a newline after
// the line: the text as written, whatever the spacing.
class Checksum {
 public:
  void add(const TextLine& line) {
    for (const Token& t : line.tokens) {
      if (t.kind == Token::Kind::String) byte('"');
      for (char c : t.text) byte(static_cast<unsigned char>(c));
      byte(0x1f);
    }
    byte('\n');
  }
  std::string hex() const {
    static const char* digits = "0123456789abcdef";
    std::string s(16, '0');
    for (int i = 0; i < 16; ++i) s[15 - i] = digits[(hash_ >> (4 * i)) & 0xf];
    return s;
  }

 private:
  void byte(unsigned char c) {
    hash_ ^= c;
    hash_ *= 0x100000001b3ULL;
  }
  std::uint64_t hash_ = 0xcbf29ce484222325ULL;
};

// The checksum of the lines of `text` (as the reader will see them).
std::string checksum_of(const std::string& text) {
  const TextScanner sc(text, "");
  Checksum c;
  for (const TextLine& line : sc.lines())
    if (!line.empty()) c.add(line);
  return c.hex();
}

}  // namespace

// ---- [SECTION] Writing -------------------------------------------------------------------------
std::string format_representation(const BodyRepresentation& body) {
  std::string s = "parts " + std::to_string(body.parts().size()) + "\n";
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
    s += "slots " + std::to_string(part.slot_count()) + "\n";
    s += "mapping " + pps_text::format_ints(part.mapping()) + "\n";
    s += "taxels " + std::to_string(part.size()) + "\n";
    for (int k = 0; k < part.size(); ++k) {
      const Representation& r = part.representation(k);
      s += "taxel " + std::to_string(part.ids()[k]) + " " +
           pps_text::format_counts(r.positive_counts()) + " " +
           pps_text::format_counts(r.negative_counts()) + "\n";
    }
    s += "end_part\n";
  }
  return "# Periskin peripersonal-space representation: parameters and counts per skin part.\n"
         "periskin_pps " +
         std::to_string(kPpsFileVersion) + "\n" + s + "checksum " + checksum_of(s) + "\nend\n";
}

// ---- [SECTION] Reading -------------------------------------------------------------------------
namespace {

struct PartBlock {
  explicit PartBlock(const TextLine& h, std::string n)
      : header(&h), name(std::move(n)), keys("part") {}
  const TextLine* header;
  std::string name;
  KeyLines keys;
  PpsParams params;
  std::vector<int> mapping;
  std::vector<pps_text::TaxelCounts> taxels;
};

class Parser {
 public:
  Parser(std::string_view text, const std::string& file) : sc_(text, file) {}

  BodyRepresentation run() {
    BodyRepresentation body;
    const TextLine* header = nullptr;
    const TextLine* parts_line = nullptr;
    const TextLine* checksum_line = nullptr;
    bool ended = false;
    std::optional<PartBlock> part;
    Checksum checksum;
    for (const TextLine& line : sc_.lines()) {
      if (line.empty()) continue;
      const LineRecord r(sc_, line, line.tokens[0].text);
      const Token& key = r.key();
      if (ended) r.fail("text after 'end'");
      if (!header) {
        if (!key.is_word("periskin_pps"))
          throw Error("not a Periskin representation file (expected 'periskin_pps <version>')",
                      sc_.location(key));
        r.expect_values(1);
        version_ = static_cast<int>(r.integer_at(1, 0, 1 << 20, "version"));
        if (version_ != 1 && version_ != kPpsFileVersion)
          r.fail_at(1, "unsupported version " + std::to_string(version_) +
                           " (this build reads versions 1 and " + std::to_string(kPpsFileVersion) +
                           ")");
        header = &line;
        continue;
      }
      if (checksum_line) {
        if (!key.is_word("end")) r.fail("expected 'end' after the checksum");
      } else if (v2() && !key.is_word("checksum") && !key.is_word("end")) {
        checksum.add(line);
      }
      if (!part) {
        if (key.is_word("end")) {
          r.expect_values(0);
          if (v2() && !checksum_line)
            r.fail("missing the 'checksum' line before 'end' (version 2 files have one)");
          ended = true;
          continue;
        }
        if (v2() && key.is_word("parts")) {
          if (parts_line || !body.parts().empty())
            r.fail("'parts' comes once, before the first part");
          r.expect_values(1);
          r.integer_at(1, 0, 1 << 20, "parts");
          parts_line = &line;
          continue;
        }
        if (v2() && key.is_word("checksum")) {
          r.expect_values(1);
          check_parts(parts_line, header, body);
          const std::string expected = checksum.hex();
          if (r.token(1).text != expected)
            r.fail_at(1,
                      "the checksum does not match the lines above: the file was changed "
                      "after it was written (a deleted or edited line?); if the edit was on "
                      "purpose, write checksum " +
                          expected);
          checksum_line = &line;
          continue;
        }
        if (!key.is_word("part"))
          r.fail(v2() ? "expected 'part <name>', 'checksum' or 'end'"
                      : "expected 'part <name>' or 'end'");
        if (v2() && !parts_line) r.fail("expected 'parts <count>' before the first part");
        r.expect_values(1);
        if (r.token(1).kind != Token::Kind::Word)
          r.fail_at(1, "a part name is a word, got '" + r.token(1).text + "'");
        if (body.find(r.token(1).text))
          r.fail_at(1, "part '" + r.token(1).text + "' appears twice");
        part.emplace(line, r.token(1).text);
        continue;
      }
      if (key.is_word("end"))
        throw Error("'end' inside part '" + part->name + "' (missing 'end_part')",
                    sc_.location(key));
      if (key.is_word("end_part")) {
        r.expect_values(0);
        body.add(finish(*part));
        part.reset();
        continue;
      }
      part_line(*part, line);
    }
    if (!header) throw Error("empty file (expected 'periskin_pps <version>')", sc_.end_location());
    if (part)
      throw Error("part '" + part->name + "' is never closed with 'end_part' (truncated file?)",
                  sc_.location(*part->header, part->name));
    if (!ended) throw Error("missing the final 'end' line (truncated file?)", sc_.end_location());
    return body;
  }

 private:
  bool v2() const { return version_ >= 2; }

  void check_parts(const TextLine* parts_line, const TextLine* header,
                   const BodyRepresentation& body) const {
    if (!parts_line)
      throw Error("missing the 'parts <count>' line", sc_.location(*header, "parts"));
    const auto stated = static_cast<std::size_t>(parts_line->tokens[1].number);
    if (stated != body.parts().size())
      throw Error("parts says " + std::to_string(stated) + " but " +
                      std::to_string(body.parts().size()) +
                      " part blocks follow (a part was deleted?)",
                  sc_.location(parts_line->tokens[1], "parts"));
  }

  std::pair<double, double> range(const LineRecord& r) const {
    std::size_t i = 1;
    const auto v = r.numbers(i, r.field());
    if (v.size() != 2 || i != r.size()) r.fail("expected '(min max)'");
    return {v[0], v[1]};
  }

  template <typename T, typename Parse>
  T named(const LineRecord& r, Parse parse, const char* expected) const {
    const auto v = parse(r.word());
    if (!v) r.fail_at(1, std::string("expected ") + expected);
    return *v;
  }

  void part_line(PartBlock& part, const TextLine& line) {
    const Token& key = line.tokens[0];
    if (key.kind != Token::Kind::Word)
      throw Error("expected a key, got '" + key.text + "'", sc_.location(key));
    const LineRecord r(sc_, line, part.name + "." + key.text);
    PpsParams& p = part.params;
    if (key.text == "taxel") {
      part.taxels.push_back(pps_text::read_taxel_counts(r, 1, part.name));
      return;
    }
    part.keys.add(r);
    const auto integer = [&] { return static_cast<int>(r.integer(-(1LL << 31), (1LL << 31) - 1)); };
    const std::map<std::string, std::function<void()>> setters = {
        {"modality", [&] { p.modality = named<Modality>(r, modality_from_string, "1D or 2D"); }},
        {"rf_preset",
         [&] { p.rf.preset = named<RfPreset>(r, rf_preset_from_string, "original, later or custom"); }},
        {"fields",
         [&] { p.fields = named<TaxelFields>(r, taxel_fields_from_string, "virtual or every_taxel"); }},
        {"rf_shape",
         [&] { p.rf.shape = named<RfShape>(r, rf_shape_from_string, "cone or spherical_sector"); }},
        {"rf_half_angle_deg", [&] { p.rf.half_angle = deg2rad(r.number()); }},
        {"rf_apex_offset", [&] { p.rf.apex_offset = r.number(); }},
        {"rf_extent", [&] { p.rf.extent = r.number(); }},
        {"rf_depth", [&] { p.rf.depth = r.number(); }},
        {"rf_below_skin",
         [&] {
           p.rf.below_skin = named<BelowSkin>(r, below_skin_from_string, "cylinder or mirrored");
         }},
        {"d_range", [&] { std::tie(p.d_min, p.d_max) = range(r); }},
        {"d_bins", [&] { p.d_bins = integer(); }},
        {"ttc_range", [&] { std::tie(p.ttc_min, p.ttc_max) = range(r); }},
        {"ttc_bins", [&] { p.ttc_bins = integer(); }},
        {"sigma_bins", [&] { p.sigma_bins = r.number(); }},
        {"normalisation",
         [&] {
           p.normalisation =
               named<Normalisation>(r, normalisation_from_string, "probability or peak_one");
         }},
        {"min_bin_samples", [&] { p.min_bin_samples = integer(); }},
        {"buffer_length", [&] { p.buffer_length = r.number(); }},
        {"sample_step", [&] { p.sample_step = r.number(); }},
        {"idle_clear", [&] { p.idle_clear = r.number(); }},
        {"threshold", [&] { p.threshold = r.number(); }},
        {"use_object_radius",
         [&] {
           const std::string w = r.word();
           if (w != "true" && w != "false") r.fail_at(1, "expected true or false");
           p.use_object_radius = w == "true";
         }},
        {"mapping",
         [&] {
           std::size_t i = 1;
           const auto v = r.integers(i, -1000000, 1 << 20, r.field());
           r.expect_end(i, "the mapping");
           if (v.size() > static_cast<std::size_t>(limits::kMaxSlots))
             r.fail("more than " + std::to_string(limits::kMaxSlots) + " slots");
           part.mapping.assign(v.begin(), v.end());
         }},
        {"slots", [&] { r.integer(0, limits::kMaxSlots); }},
        {"taxels", [&] { r.integer(0, limits::kMaxSlots); }},
    };
    const auto it = setters.find(key.text);
    if (it == setters.end() || (!v2() && (key.text == "slots" || key.text == "taxels")))
      r.fail("unknown key '" + key.text + "'");
    it->second();
  }

  // Version 2: every key given, and the stated counts match what follows.
  void check_complete(const PartBlock& b) const {
    const auto missing = [&](const char* key) {
      throw Error(std::string("missing '") + key + "' (a version 2 file gives every key)",
                  sc_.location(*b.header, b.name + "." + key));
    };
    for (const char* key : kParameterKeys)
      if (!b.keys.has(key)) missing(key);
    for (const char* key : {"slots", "mapping", "taxels"})
      if (!b.keys.has(key)) missing(key);
    const auto stated = [&](const char* key) {
      return static_cast<std::size_t>(b.keys.line(key)->tokens[1].number);
    };
    const TextLine& slots = *b.keys.line("slots");
    if (stated("slots") != b.mapping.size())
      throw Error("slots says " + std::to_string(stated("slots")) + " but the mapping has " +
                      std::to_string(b.mapping.size()) + " values",
                  sc_.location(slots.tokens[1], b.name + ".slots"));
    const TextLine& taxels = *b.keys.line("taxels");
    if (stated("taxels") != b.taxels.size())
      throw Error("taxels says " + std::to_string(stated("taxels")) + " but " +
                      std::to_string(b.taxels.size()) +
                      " taxel lines follow (a taxel line was deleted?)",
                  sc_.location(taxels.tokens[1], b.name + ".taxels"));
  }

  PartRepresentation finish(PartBlock& b) {
    if (v2()) check_complete(b);
    // Files written before the presets existed spell their field out with rf_* (custom) and
    // learned on every taxel; both keys are optional, so those files keep their meaning.
    if (!b.keys.has("rf_preset")) b.params.rf.preset = RfPreset::Custom;
    if (!b.keys.has("fields")) b.params.fields = TaxelFields::EveryTaxel;
    b.params.validate(sc_.location(*b.header));
    const std::vector<int> ids = pps_text::taxel_ids(sc_, b.taxels, b.name);
    std::optional<PartRepresentation> part;
    try {
      part.emplace(b.name, b.params, b.mapping, ids);
    } catch (const Error& e) {
      throw Error(e.message(), sc_.location(*b.header, e.where().field));
    }
    part->set_origin(sc_.location(*b.header, b.name));
    pps_text::check_bin_counts(sc_, b.taxels, static_cast<std::size_t>(b.params.bin_count()),
                               b.name, "list (d_bins x ttc_bins)");
    for (std::size_t k = 0; k < b.taxels.size(); ++k)
      part->representation(static_cast<int>(k))
          .set_counts(std::move(b.taxels[k].positive), std::move(b.taxels[k].negative));
    return std::move(*part);
  }

  TextScanner sc_;
  int version_ = 0;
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
