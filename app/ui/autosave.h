// Periodic autosave of the learned representation, so that nothing learned is
// lost when the app is closed or killed: every `period` seconds of wall time when
// something changed, and on quit. Writes are atomic (save_representation), so a
// kill at any moment leaves the previous autosave or the new one, never a mix.
//
// Autosaves live in $XDG_DATA_HOME/periskin/ (default ~/.local/share/periskin/),
// one per scene ("<scene file stem>.pps"). Only the window app makes an Autosave;
// headless runs and tests never read or write the user's autosaves.
//
// An autosave left by an earlier session is not overwritten by a new session that
// did not restore it: before the first save it joins the history as
// "<stem>.<date>.pps" (the date of its last save, "2026-12-18_09-15-02"). The history
// keeps the last kAutosaveHistory generations; the Parameters panel restores any.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sim/world.h"

namespace periskin::app {

// The autosave directory from the values of XDG_DATA_HOME and HOME (either may be
// null or empty; a relative XDG_DATA_HOME is ignored, as the XDG spec says). Empty
// when neither gives an absolute directory.
std::filesystem::path autosave_directory(const char* xdg_data_home, const char* home);
// The file for a scene: "<scene file stem>.pps", or a name made of the scene's name
// (letters, digits, '-', '_') when it came from no file.
std::filesystem::path autosave_file(const std::filesystem::path& directory,
                                    const SceneDescription& scene);

// Older sessions' autosaves kept beside the current one.
inline constexpr std::size_t kAutosaveHistory = 5;

struct AutosaveGeneration {
  std::filesystem::path file;
  std::string date;  // "2026-12-18 09:15:02", local time of its last save
};

class Autosave {
 public:
  // `now`: the wall time at start (s). The World's current state counts as saved.
  Autosave(std::filesystem::path file, const World& world, double now, double period = 10.0);

  const std::filesystem::path& file() const { return file_; }
  double period() const { return period_; }
  // True when a file to restore exists (from this session or an earlier one).
  bool available() const;

  // Call once a frame: saves when `period` has passed since the last save and the
  // representation changed. Returns true when it saved. Errors are kept in
  // last_error() (and retried a period later), never thrown: a full disk must not
  // stop the app.
  bool tick(const World& world, double now);
  // Saves now if anything changed since the last save (on quit). Returns true when it saved.
  bool flush(const World& world, double now);
  // Loads the autosave into the World (throws Error, the World untouched on error).
  // Returns the status line.
  std::string restore(World& world);
  // The older generations, newest first (at most kAutosaveHistory).
  const std::vector<AutosaveGeneration>& history() const { return history_; }
  // Loads one of them into the World (throws Error, the World untouched on error). The
  // current autosave stays as it is until the next save.
  std::string restore(World& world, const AutosaveGeneration& generation);

  std::optional<double> last_save() const { return last_save_; }  // wall time
  const std::string& last_error() const { return last_error_; }
  std::uint64_t saves() const { return saves_; }

 private:
  // Saves when the representation's text differs from what was saved last.
  bool save_if_changed(const World& world, double now);
  // Moves the earlier session's file into the history and drops the oldest beyond
  // kAutosaveHistory.
  void rotate();
  void read_history();

  std::filesystem::path file_;
  double period_;
  double last_attempt_ = 0;
  std::optional<double> last_save_;
  std::size_t saved_hash_ = 0;  // of format_representation at the last save (or at start)
  bool keep_previous_ = false;  // an earlier session's file is still to be set aside
  std::string last_error_;
  std::uint64_t saves_ = 0;
  std::vector<AutosaveGeneration> history_;
};

}  // namespace periskin::app
