#include "app/ui/window_layout.h"

#include <array>
#include <cstdio>
#include <optional>

#include "app/ui/app_state.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/line_record.h"
#include "core/text_scanner.h"

namespace periskin::app {

// ---- [SECTION] The layout and its file ---------------------------------------------------------
namespace {
constexpr const char* kMagic = "periskin_window_layout";
constexpr int kVersion = 1;

// Every placed panel, in PanelId order: the file lists them by their names (panel_name).
constexpr auto kPanels = [] {
  std::array<PanelId, kPanelCount> ids{};
  for (std::size_t i = 0; i < kPanelCount; ++i) ids[i] = static_cast<PanelId>(i);
  return ids;
}();

std::optional<PanelId> find_panel(const std::string& name) {
  for (const PanelId id : kPanels)
    if (name == panel_name(id)) return id;
  return std::nullopt;
}

std::string known_panels() {
  std::string s;
  for (const PanelId id : kPanels) s += (s.empty() ? "" : ", ") + std::string(panel_name(id));
  return s;
}

std::string number(float v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f", static_cast<double>(v));
  return buf;
}
}  // namespace

std::filesystem::path window_layout_file(const char* xdg_config_home, const char* home) {
  if (xdg_config_home && *xdg_config_home && std::filesystem::path(xdg_config_home).is_absolute())
    return std::filesystem::path(xdg_config_home) / "periskin" / "window-layout.txt";
  if (home && *home && std::filesystem::path(home).is_absolute())
    return std::filesystem::path(home) / ".config" / "periskin" / "window-layout.txt";
  return {};
}

std::string format_window_layout(const WindowLayout& l) {
  std::string s = std::string(kMagic) + " " + std::to_string(kVersion) + "\n";
  s += "# the window layout periskin restores (README, \"Window layout\")\n";
  if (!l.scene.empty() && l.scene.find('"') == std::string::npos)
    s += "scene \"" + l.scene + "\"\n";
  s += "display " + number(l.display.x) + " " + number(l.display.y) + "\n";
  s += std::string("projector ") + (l.projector ? "on" : "off") + "\n";
  for (const PanelId id : kPanels) {
    const auto i = static_cast<std::size_t>(id);
    if (!l.open[i]) continue;
    s += std::string("panel ") + panel_name(id);
    if (const auto& r = l.rects[i])
      s += " " + number(r->pos.x) + " " + number(r->pos.y) + " " + number(r->size.x) + " " +
           number(r->size.y);
    s += "\n";
  }
  return s;
}

WindowLayout parse_window_layout(const std::string& text, const std::string& file_name) {
  const TextScanner sc(text, file_name);
  WindowLayout l;
  KeyLines keys("the window layout");
  bool header = false;
  constexpr long long kSide = WindowLayout::kMaxSide;
  for (const TextLine& line : sc.lines()) {
    if (line.empty()) continue;
    const LineRecord r(sc, line, "window_layout." + line.tokens[0].text);
    const std::string key = r.key().text;
    if (!header) {
      if (key != kMagic) r.fail(std::string("expected '") + kMagic + " " +
                                std::to_string(kVersion) + "' first");
      r.expect_values(1);
      if (r.integer(kVersion, kVersion) != kVersion) r.fail("unknown version");
      header = true;
      continue;
    }
    if (key == "panel") {
      if (r.size() != 2 && r.size() != 6)
        r.fail("takes a panel name, then x y width height (px) or nothing");
      const std::optional<PanelId> id = find_panel(r.token(1).text);
      if (!id) r.fail_at(1, "unknown panel '" + r.token(1).text + "' (known: " + known_panels() + ")");
      const auto i = static_cast<std::size_t>(*id);
      if (l.open[i]) r.fail_at(1, "panel '" + r.token(1).text + "' given twice");
      l.open[i] = true;
      if (r.size() == 6) {
        const auto v = [&](std::size_t k, long long lo) {
          return static_cast<float>(r.integer_at(k, lo, kSide, r.field()));
        };
        l.rects[i] = PanelRect{ImVec2(v(2, -kSide), v(3, -kSide)), ImVec2(v(4, 1), v(5, 1))};
      }
      continue;
    }
    keys.add(r);
    if (key == "scene") {
      r.expect_values(1);
      if (r.token(1).kind != Token::Kind::String) r.fail_at(1, "expected a quoted path");
      l.scene = r.token(1).text;
    } else if (key == "display") {
      r.expect_values(2);
      l.display = ImVec2(static_cast<float>(r.integer_at(1, 1, kSide, r.field())),
                         static_cast<float>(r.integer_at(2, 1, kSide, r.field())));
    } else if (key == "projector") {
      const std::string w = r.word();
      if (w != "on" && w != "off") r.fail_at(1, "expected on or off, got '" + w + "'");
      l.projector = w == "on";
    } else {
      r.fail("unknown key (known: scene, display, projector, panel)");
    }
  }
  if (!header)
    throw Error(std::string("empty: expected '") + kMagic + " " + std::to_string(kVersion) + "'",
                sc.end_location("window_layout"));
  return l;
}

std::optional<WindowLayout> read_window_layout(const std::filesystem::path& file,
                                               std::string& warning) {
  warning.clear();
  std::error_code ec;
  if (file.empty() || !std::filesystem::exists(file, ec)) return std::nullopt;
  try {
    return parse_window_layout(read_text_file(file), file.string());
  } catch (const Error& e) {
    warning = std::string(e.what()) + "; the window starts with the default layout";
    return std::nullopt;
  }
}

std::string save_window_layout(const std::filesystem::path& file, const WindowLayout& layout) {
  try {
    write_file_atomic(file, format_window_layout(layout));
    return {};
  } catch (const Error& e) {
    return e.what();
  }
}

// ---- [SECTION] The UI's layout -----------------------------------------------------------------
namespace {
std::string scene_key(const AppState& state) {
  if (state.scene.file.empty()) return {};
  std::error_code ec;
  const auto abs = std::filesystem::absolute(state.scene.file, ec);
  return (ec ? state.scene.file : abs.lexically_normal()).string();
}
}  // namespace

WindowLayout current_window_layout(const AppState& state) {
  WindowLayout l;
  l.scene = scene_key(state);
  l.display = ImVec2(state.ui.layout_width, state.ui.layout_height);
  l.projector = state.ui.projector;
  for (const PanelId id : kPanels) {
    const auto i = static_cast<std::size_t>(id);
    l.open[i] = state.ui.*panel_open_flag(id);
    if (l.open[i]) l.rects[i] = state.ui.drawn_rects[i];
  }
  return l;
}

void restore_window_layout(AppState& state, const WindowLayout& layout) {
  state.ui.projector = layout.projector;
  if (layout.scene != scene_key(state)) return;
  for (const PanelId id : kPanels) {
    const auto i = static_cast<std::size_t>(id);
    state.ui.*panel_open_flag(id) = layout.open[i];
    state.ui.restore_rects[i] = layout.open[i] ? layout.rects[i] : std::nullopt;
  }
  state.ui.restore_display = layout.display;
}

}  // namespace periskin::app
