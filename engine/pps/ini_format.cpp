#include "pps/ini_format.h"

#include <map>
#include <optional>

#include "core/error.h"
#include "core/file_io.h"
#include "core/text_scanner.h"
#include "pps/text_support.h"

namespace periskin {

namespace {

struct IniTaxel {
  const TextLine* line = nullptr;
  int id = 0;
  std::vector<std::uint32_t> pos, neg;
};

struct IniGroup {
  const TextLine* header = nullptr;
  std::string name;
  std::optional<Modality> modality;
  const TextLine* modality_line = nullptr;
  std::optional<int> size, n_taxels;
  const TextLine* size_line = nullptr;
  const TextLine* ntaxels_line = nullptr;
  std::vector<double> ext, bins;
  const TextLine* ext_line = nullptr;
  const TextLine* bins_line = nullptr;
  std::optional<std::vector<int>> mapping;
  const TextLine* mapping_line = nullptr;
  std::vector<IniTaxel> taxels;
};

// "[name]" with optional spaces inside the brackets; nullopt when the line is not a header.
std::optional<std::string> group_name(std::string_view raw) {
  const auto b = raw.find_first_not_of(" \t");
  const auto e = raw.find_last_not_of(" \t\r");
  if (b == std::string_view::npos || raw[b] != '[' || raw[e] != ']') return std::nullopt;
  std::string_view in = raw.substr(b + 1, e - b - 1);
  const auto ib = in.find_first_not_of(" \t");
  const auto ie = in.find_last_not_of(" \t");
  if (ib == std::string_view::npos) return std::string();
  return std::string(in.substr(ib, ie - ib + 1));
}

class IniParser {
 public:
  IniParser(std::string_view text, const std::string& file, const PpsParams& base)
      : sc_(text, file), base_(base) {}

  BodyRepresentation run() {
    BodyRepresentation body;
    std::optional<IniGroup> group;
    for (const TextLine& line : sc_.lines()) {
      if (line.empty()) continue;
      if (auto name = group_name(line.raw)) {
        if (group) body.add(finish(*group));
        if (name->empty()) throw Error("empty group name", sc_.location(line, "group"));
        if (body.find(*name))
          throw Error("group [" + *name + "] appears twice", sc_.location(line, *name));
        group.emplace();
        group->header = &line;
        group->name = *name;
        continue;
      }
      if (!group)
        throw Error("expected a [group] header before any key", sc_.location(line.tokens[0]));
      group_line(*group, line);
    }
    if (group) body.add(finish(*group));
    if (body.parts().empty()) throw Error("no [group] in the file", {sc_.file_name()});
    return body;
  }

 private:
  static void once(const TextLine*& seen, const TextLine& line, const TextScanner& sc,
                   const std::string& field) {
    if (seen)
      throw Error("given twice in this group (first on line " + std::to_string(seen->number) + ")",
                  sc.location(line.tokens[0], field));
    seen = &line;
  }

  int single_integer(const TextLine& line, const std::string& field, long long lo,
                     long long hi) const {
    if (line.tokens.size() != 2)
      throw Error("expected one whole number", sc_.location(line.tokens[0], field));
    return static_cast<int>(pps_text::read_integer(sc_, line.tokens[1], field, lo, hi));
  }

  std::vector<double> list(const TextLine& line, const std::string& field) const {
    std::size_t i = 1;
    auto v = read_number_list(sc_, line, i, field);
    if (i != line.tokens.size())
      throw Error("unexpected text after the list", sc_.location(line.tokens[i], field));
    return v;
  }

  void group_line(IniGroup& g, const TextLine& line) {
    const Token& key = line.tokens[0];
    const std::string field = g.name + "." + key.text;
    if (key.kind == Token::Kind::Number) {  // a taxel line: id (pos...) (neg...)
      IniTaxel t;
      t.line = &line;
      t.id =
          static_cast<int>(pps_text::read_integer(sc_, key, g.name + ".taxel", 0, (1 << 20) - 1));
      std::size_t i = 1;
      const std::string tf = g.name + ".taxel " + key.text;
      t.pos = pps_text::read_count_list(sc_, line, i, tf + ".posHist");
      t.neg = pps_text::read_count_list(sc_, line, i, tf + ".negHist");
      if (i != line.tokens.size())
        throw Error("unexpected text after the two histograms", sc_.location(line.tokens[i], tf));
      g.taxels.push_back(std::move(t));
      return;
    }
    if (key.kind != Token::Kind::Word)
      throw Error("expected a key or a taxel id, got '" + key.text + "'",
                  sc_.location(key, g.name));
    if (key.text == "modality") {
      once(g.modality_line, line, sc_, field);
      if (line.tokens.size() != 2) throw Error("expected 1D or 2D", sc_.location(key, field));
      g.modality = modality_from_string(line.tokens[1].text);
      if (!g.modality)
        throw Error("expected 1D or 2D, got '" + line.tokens[1].text + "'",
                    sc_.location(line.tokens[1], field));
    } else if (key.text == "size") {
      once(g.size_line, line, sc_, field);
      g.size = single_integer(line, field, 0, 1 << 20);
    } else if (key.text == "nTaxels") {
      once(g.ntaxels_line, line, sc_, field);
      g.n_taxels = single_integer(line, field, 0, 1 << 20);
    } else if (key.text == "ext") {
      once(g.ext_line, line, sc_, field);
      g.ext = list(line, field);
    } else if (key.text == "binsNum") {
      once(g.bins_line, line, sc_, field);
      g.bins = list(line, field);
    } else if (key.text == "Mapping") {
      once(g.mapping_line, line, sc_, field);
      const auto v = list(line, field);
      std::vector<int> m;
      for (std::size_t k = 0; k < v.size(); ++k)
        m.push_back(static_cast<int>(
            pps_text::read_integer(sc_, line.tokens[2 + k], field, -1000000, 1 << 20)));
      g.mapping = std::move(m);
    } else {
      throw Error("unknown key '" + key.text + "'", sc_.location(key, field));
    }
  }

  PartRepresentation finish(const IniGroup& g) {
    const auto missing = [&](const char* what) {
      throw Error(std::string("group has no '") + what + "' line",
                  sc_.location(*g.header, g.name + "." + what));
    };
    if (!g.modality) missing("modality");
    if (!g.size) missing("size");
    if (!g.n_taxels) missing("nTaxels");
    if (!g.ext_line) missing("ext");
    if (!g.bins_line) missing("binsNum");
    if (!g.mapping) missing("Mapping");

    PpsParams p = base_;
    p.modality = *g.modality;
    const bool two_d = p.modality == Modality::D2;
    if (g.ext.size() != (two_d ? 4u : 2u))
      throw Error(std::string("expected ") + (two_d ? "(dmin dmax ttcmin ttcmax)" : "(dmin dmax)") +
                      " for modality " + std::string(to_string(p.modality)),
                  sc_.location(g.ext_line->tokens[0], g.name + ".ext"));
    p.d_min = g.ext[0];
    p.d_max = g.ext[1];
    if (two_d) {
      p.ttc_min = g.ext[2];
      p.ttc_max = g.ext[3];
    }
    const Token& bins_key = g.bins_line->tokens[0];
    if (g.bins.empty() || g.bins.size() > 2)
      throw Error("expected (dBins ttcBins)", sc_.location(bins_key, g.name + ".binsNum"));
    // Whole numbers: the list tokens start at index 2.
    std::vector<int> bins;
    for (std::size_t k = 0; k < g.bins.size(); ++k)
      bins.push_back(static_cast<int>(
          pps_text::read_integer(sc_, g.bins_line->tokens[2 + k], g.name + ".binsNum", 1, 65536)));
    p.d_bins = bins[0];
    if (two_d) {
      if (bins.size() != 2)
        throw Error("2D needs (dBins ttcBins)", sc_.location(bins_key, g.name + ".binsNum"));
      p.ttc_bins = bins[1];
    } else if (bins.size() == 2 && bins[1] != 1) {
      throw Error("1D takes (dBins 1), got a second value of " + std::to_string(bins[1]),
                  sc_.location(g.bins_line->tokens[3], g.name + ".binsNum"));
    }
    try {
      p.validate(sc_.location(*g.ext_line));
    } catch (const Error& e) {
      throw Error(e.message(), sc_.location(*g.ext_line, g.name + "." + e.where().field));
    }
    if (static_cast<int>(g.mapping->size()) != *g.size)
      throw Error("size says " + std::to_string(*g.size) + " slots but Mapping has " +
                      std::to_string(g.mapping->size()) + " values",
                  sc_.location(g.mapping_line->tokens[0], g.name + ".Mapping"));
    if (static_cast<int>(g.taxels.size()) != *g.n_taxels)
      throw Error("nTaxels says " + std::to_string(*g.n_taxels) + " but " +
                      std::to_string(g.taxels.size()) + " taxel lines follow (truncated file?)",
                  sc_.location(*g.ntaxels_line, g.name + ".nTaxels"));

    std::vector<int> ids;
    std::map<int, int> first;
    for (const auto& t : g.taxels) {
      if (auto [it, fresh] = first.emplace(t.id, t.line->number); !fresh)
        throw Error("taxel " + std::to_string(t.id) + " appears twice (first on line " +
                        std::to_string(it->second) + ")",
                    sc_.location(t.line->tokens[0], g.name + ".taxel"));
      ids.push_back(t.id);
    }
    PartRepresentation part(g.name, p, *g.mapping, ids);
    const std::size_t n = static_cast<std::size_t>(p.bin_count());
    for (std::size_t k = 0; k < g.taxels.size(); ++k) {
      const IniTaxel& t = g.taxels[k];
      if (t.pos.size() != n || t.neg.size() != n)
        throw Error("expected " + std::to_string(n) + " counts per histogram, got " +
                        std::to_string(t.pos.size()) + " and " + std::to_string(t.neg.size()),
                    sc_.location(t.line->tokens[0], g.name + ".taxel " + std::to_string(t.id)));
      part.representation(static_cast<int>(k)).set_counts(t.pos, t.neg);
    }
    return part;
  }

  TextScanner sc_;
  PpsParams base_;
};

}  // namespace

BodyRepresentation import_ini(std::string_view text, const std::string& file_name,
                              const PpsParams& base) {
  return IniParser(text, file_name, base).run();
}

BodyRepresentation import_ini_file(const std::filesystem::path& path, const PpsParams& base) {
  return import_ini(read_text_file(path), path.string(), base);
}

std::string export_ini(const BodyRepresentation& body) {
  using pps_text::format_number;
  std::string s;
  for (const PartRepresentation& part : body.parts()) {
    const PpsParams& p = part.params();
    const bool two_d = p.modality == Modality::D2;
    s += "[" + part.name() + "]\n";
    s += "modality\t" + std::string(to_string(p.modality)) + "\n";
    s += "size    \t" + std::to_string(part.slot_count()) + "\n";
    s += "nTaxels \t" + std::to_string(part.size()) + "\n";
    s += "ext     \t(" + format_number(p.d_min) + " " + format_number(p.d_max);
    if (two_d) s += " " + format_number(p.ttc_min) + " " + format_number(p.ttc_max);
    s += ")\n";
    s += "binsNum \t(" + std::to_string(p.d_bins) + "\t" + std::to_string(two_d ? p.ttc_bins : 1) +
         ")\n";
    s += "Mapping\t" + pps_text::format_ints(part.mapping()) + "\n";
    for (int k = 0; k < part.size(); ++k) {
      const Representation& r = part.representation(k);
      s += std::to_string(part.ids()[k]) + " " + pps_text::format_counts(r.positive_counts()) +
           " " + pps_text::format_counts(r.negative_counts()) + "\n";
    }
  }
  return s;
}

void export_ini_file(const std::filesystem::path& path, const BodyRepresentation& body) {
  write_file_atomic(path, export_ini(body));
}

}  // namespace periskin
