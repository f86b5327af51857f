#include "pps/ini_format.h"

#include <optional>

#include "core/error.h"
#include "core/file_io.h"
#include "core/limits.h"
#include "core/line_record.h"
#include "pps/text_support.h"

namespace periskin {

namespace {

struct IniGroup {
  explicit IniGroup(const TextLine& h, std::string n)
      : header(&h), name(std::move(n)), keys("group") {}
  const TextLine* header;
  std::string name;
  KeyLines keys;
  std::optional<Modality> modality;
  int size = 0, n_taxels = 0;
  std::vector<double> ext;
  std::vector<long long> bins;
  std::vector<int> mapping;
  std::vector<pps_text::TaxelCounts> taxels;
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
  IniParser(std::string_view text, const std::string& file, const PpsParams& base,
            std::vector<Warning>* warnings)
      : sc_(text, file), base_(base), warnings_(warnings) {}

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
        group.emplace(line, *name);
        continue;
      }
      if (!group)
        throw Error("expected a [group] header before any key", sc_.location(line.tokens[0]));
      group_line(*group, line);
    }
    if (group) body.add(finish(*group));
    if (body.parts().empty()) throw Error("no [group] in the file", sc_.end_location());
    return body;
  }

 private:
  // The one list after the key.
  template <typename Read>
  auto only_list(const LineRecord& r, Read read) const {
    std::size_t i = 1;
    auto v = read(i);
    r.expect_end(i, "the list");
    return v;
  }

  void group_line(IniGroup& g, const TextLine& line) {
    const Token& key = line.tokens[0];
    const LineRecord r(sc_, line, g.name + "." + key.text);
    if (key.kind == Token::Kind::Number) {  // a taxel line: id (pos...) (neg...)
      g.taxels.push_back(pps_text::read_taxel_counts(r, 0, g.name));
      return;
    }
    if (key.kind != Token::Kind::Word)
      throw Error("expected a key or a taxel id, got '" + key.text + "'",
                  sc_.location(key, g.name));
    const std::string& field = r.field();
    if (key.text == "modality") {
      g.keys.add(r);
      if (r.size() != 2) r.fail("expected 1D or 2D");
      g.modality = modality_from_string(r.token(1).text);
      if (!g.modality) r.fail_at(1, "expected 1D or 2D, got '" + r.token(1).text + "'");
    } else if (key.text == "size" || key.text == "nTaxels") {
      g.keys.add(r);
      if (r.size() != 2) r.fail("expected one whole number");
      const int v = static_cast<int>(r.integer_at(1, 0, limits::kMaxSlots, field));
      (key.text == "size" ? g.size : g.n_taxels) = v;
    } else if (key.text == "ext") {
      g.keys.add(r);
      g.ext = only_list(r, [&](std::size_t& i) { return r.numbers(i, field); });
    } else if (key.text == "binsNum") {
      g.keys.add(r);
      g.bins = only_list(r, [&](std::size_t& i) { return r.integers(i, 1, 65536, field); });
    } else if (key.text == "Mapping") {
      g.keys.add(r);
      const auto v = only_list(
          r, [&](std::size_t& i) { return r.integers(i, -1000000, limits::kMaxSlots, field); });
      g.mapping.assign(v.begin(), v.end());
    } else {
      r.fail("unknown key '" + key.text + "'");
    }
  }

  const TextLine& key_line(const IniGroup& g, const char* key) const {
    const TextLine* line = g.keys.line(key);
    if (!line)
      throw Error(std::string("group has no '") + key + "' line",
                  sc_.location(*g.header, g.name + "." + key));
    return *line;
  }

  PartRepresentation finish(IniGroup& g) {
    for (const char* key : {"modality", "size", "nTaxels", "ext", "binsNum", "Mapping"})
      key_line(g, key);
    const TextLine& ext_line = key_line(g, "ext");
    const TextLine& bins_line = key_line(g, "binsNum");
    const TextLine& mapping_line = key_line(g, "Mapping");

    PpsParams p = base_;
    p.modality = *g.modality;
    const bool two_d = p.modality == Modality::D2;
    if (g.ext.size() != (two_d ? 4u : 2u))
      throw Error(std::string("expected ") + (two_d ? "(dmin dmax ttcmin ttcmax)" : "(dmin dmax)") +
                      " for modality " + std::string(to_string(p.modality)),
                  sc_.location(ext_line.tokens[0], g.name + ".ext"));
    p.d_min = g.ext[0];
    p.d_max = g.ext[1];
    if (two_d) {
      p.ttc_min = g.ext[2];
      p.ttc_max = g.ext[3];
    }
    const Token& bins_key = bins_line.tokens[0];
    if (g.bins.empty() || g.bins.size() > 2)
      throw Error("expected (dBins ttcBins)", sc_.location(bins_key, g.name + ".binsNum"));
    p.d_bins = static_cast<int>(g.bins[0]);
    if (two_d) {
      if (g.bins.size() != 2)
        throw Error("2D needs (dBins ttcBins)", sc_.location(bins_key, g.name + ".binsNum"));
      p.ttc_bins = static_cast<int>(g.bins[1]);
    } else if (g.bins.size() == 2 && g.bins[1] != 1) {
      throw Error("1D takes (dBins 1), got a second value of " + std::to_string(g.bins[1]),
                  sc_.location(bins_line.tokens[3], g.name + ".binsNum"));
    }
    try {
      p.validate();
    } catch (const Error& e) {
      // The ranges come from ext, the bin counts from binsNum.
      const bool bins = e.where().field.find("bins") != std::string::npos;
      throw Error(e.message(),
                  sc_.location(bins ? bins_line : ext_line, g.name + "." + e.where().field));
    }
    const int mapped = static_cast<int>(g.mapping.size());
    if (mapped > g.size)
      throw Error("size says " + std::to_string(g.size) + " slots but Mapping has " +
                      std::to_string(mapped) + " values",
                  sc_.location(mapping_line.tokens[0], g.name + ".Mapping"));
    if (mapped < g.size) {
      // Real files of the original code do this; it reads them the same way: the slots the
      // list leaves out have no representation.
      if (warnings_)
        warnings_->push_back({"Mapping lists " + std::to_string(mapped) + " of the " +
                                  std::to_string(g.size) + " slots that size says; slots " +
                                  std::to_string(mapped) + " to " + std::to_string(g.size - 1) +
                                  " get no representation",
                              sc_.location(mapping_line.tokens[0], g.name + ".Mapping")});
      g.mapping.resize(static_cast<std::size_t>(g.size), -1);
    }
    if (static_cast<int>(g.taxels.size()) != g.n_taxels)
      throw Error("nTaxels says " + std::to_string(g.n_taxels) + " but " +
                      std::to_string(g.taxels.size()) + " taxel lines follow (truncated file?)",
                  sc_.location(key_line(g, "nTaxels"), g.name + ".nTaxels"));

    PartRepresentation part(g.name, p, g.mapping, pps_text::taxel_ids(sc_, g.taxels, g.name));
    part.set_origin(sc_.location(*g.header, g.name));
    pps_text::check_bin_counts(sc_, g.taxels, static_cast<std::size_t>(p.bin_count()), g.name,
                               "histogram");
    for (std::size_t k = 0; k < g.taxels.size(); ++k)
      part.representation(static_cast<int>(k))
          .set_counts(std::move(g.taxels[k].positive), std::move(g.taxels[k].negative));
    return part;
  }

  TextScanner sc_;
  PpsParams base_;
  std::vector<Warning>* warnings_;
};

}  // namespace

BodyRepresentation import_ini(std::string_view text, const std::string& file_name,
                              const PpsParams& base, std::vector<Warning>* warnings) {
  return IniParser(text, file_name, base, warnings).run();
}

BodyRepresentation import_ini_file(const std::filesystem::path& path, const PpsParams& base,
                                   std::vector<Warning>* warnings) {
  return import_ini(read_text_file(path), path.string(), base, warnings);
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
