#include "app/ui/plot_export.h"

#include <cmath>
#include <ctime>
#include <sstream>

#include "core/error.h"
#include "core/file_io.h"
#include "plot/figure.h"

namespace periskin::app {

namespace {

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string number(double v) {
  if (!std::isfinite(v)) return "";
  std::ostringstream s;
  s.precision(9);
  s << v;
  return s.str();
}

struct CsvRows {
  std::ostringstream out;
  void row(const std::string& series, const char* kind, double x, double y,
           double y2 = std::nan("")) {
    out << quoted(series) << "," << kind << "," << number(x) << "," << number(y) << ","
        << number(y2) << "\n";
  }
};

}  // namespace

std::string panel_csv(const plot::Panel& panel) {
  CsvRows csv;
  csv.out << "series,kind,x,y,y2\n";
  for (const plot::Series& s : panel.series) {
    if (const auto* l = std::get_if<plot::Line>(&s)) {
      for (std::size_t i = 0; i < l->x.size() && i < l->y.size(); ++i)
        csv.row(l->label, "line", l->x[i], l->y[i]);
    } else if (const auto* b = std::get_if<plot::Bars>(&s)) {
      for (std::size_t i = 0; i < b->left.size(); ++i)
        csv.row(b->label, "bar", b->left[i], b->height[i], b->right[i]);
    } else if (const auto* band = std::get_if<plot::Band>(&s)) {
      for (std::size_t i = 0; i < band->x.size(); ++i)
        csv.row(band->label, "band", band->x[i], band->lower[i], band->upper[i]);
    } else if (const auto* h = std::get_if<plot::HLine>(&s)) {
      csv.row(h->label, "hline", std::nan(""), h->y);
    } else if (const auto* v = std::get_if<plot::VLine>(&s)) {
      csv.row(v->label, "vline", v->x, std::nan(""));
    } else if (const auto* span = std::get_if<plot::XSpan>(&s)) {
      csv.row(span->label, "xspan", span->from, std::nan(""), span->to);
    } else if (const auto* m = std::get_if<plot::XMarker>(&s)) {
      csv.row(m->tag, "marker", m->x, std::nan(""));
    } else if (const auto* p = std::get_if<plot::PointMarker>(&s)) {
      csv.row(p->tag, "point", p->x, p->y);
    } else if (const auto* hm = std::get_if<plot::Heatmap>(&s)) {
      // One row per cell, at its centre: x, y and the value.
      const double cell_w = (hm->x.max - hm->x.min) / std::max(hm->cols, 1);
      const double cell_h = (hm->y.max - hm->y.min) / std::max(hm->rows, 1);
      for (int r = 0; r < hm->rows; ++r)
        for (int c = 0; c < hm->cols; ++c)
          csv.row(hm->label, "cell", hm->x.min + (c + 0.5) * cell_w, hm->y.min + (r + 0.5) * cell_h,
                  hm->values[static_cast<std::size_t>(r * hm->cols + c)]);
    }
  }
  return csv.out.str();
}

void export_panel(const plot::Panel& panel, const std::filesystem::path& stem, int width,
                  int height) {
  plot::Figure fig(width, height);
  fig.panel(0, 0) = panel;
  std::filesystem::path png = stem, csv = stem;
  png += ".png";
  csv += ".csv";
  fig.save_png(png);
  write_file_atomic(csv, panel_csv(panel));
}

std::filesystem::path export_stem(const std::string& name) {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  localtime_r(&t, &tm);
  char buf[48];
  std::strftime(buf, sizeof buf, "%Y%m%d-%H%M%S", &tm);
  return "periskin-" + name + "-" + buf;
}

void PanelExport::add(const std::string& plot, const plot::Panel& p) {
  if (!pressed_) return;
  const std::filesystem::path stem = export_stem(panel_ + "-" + plot);
  try {
    export_panel(p, stem);
    ++written_;
    message_ = "exported " + std::to_string(written_) + " plot" + (written_ == 1 ? "" : "s") +
               " as PNG and CSV (the last " + stem.string() + ")";
  } catch (const Error& e) {
    message_ = e.what();
    pressed_ = false;  // one error is enough
  }
}

}  // namespace periskin::app
