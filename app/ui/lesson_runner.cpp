#include "app/ui/lesson_runner.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "app/ui/app_state.h"
#include "app/ui/user_actions.h"
#include "core/file_io.h"
#include "core/resources.h"
#include "render/camera.h"

namespace periskin::app {

// ---- what the checks see --------------------------------------------------------------------
namespace {

void fill_ui(const AppState& state, LessonContext& c) {
  const UiState& ui = state.ui;
  auto panel = [&](const char* name, bool open) {
    if (open && ui.panels_visible) c.open_panels.insert(name);
  };
  panel("simulation", ui.simulation_panel);
  panel("objects", ui.objects_panel);
  panel("inspector", ui.inspector_panel);
  panel("plots", ui.plots_panel);
  panel("parameters", ui.parameters_panel);
  panel("robot", ui.robot_panel);
  panel("skin", ui.skin_panel);
  panel("view", ui.view_panel);
  panel("controller", ui.controller_panel);
  panel("lesson", ui.lesson_panel);
  if (ui.help) c.open_panels.insert("help");
  c.selected = state.view.selected;
  c.receptive_fields = state.view.show_receptive_fields;
  c.camera = state.camera_preset;
  c.paused = state.stepper.paused();
  c.projector = ui.projector;
}

// D where the smoothed curve peaks, on a grid of a tenth of a bin (NaN when it is flat at 0).
double peak_of(const Representation& r) {
  const BinAxis& d = r.d_axis();
  double best = 0, at = std::numeric_limits<double>::quiet_NaN();
  const int n = d.bins * 10;
  for (int i = 0; i <= n; ++i) {
    const double x = d.min + (d.max - d.min) * i / n;
    double v = 0;
    for (int t = 0; t < r.ttc_axis().bins; ++t) v = std::max(v, r.activation(x, r.ttc_axis().centre(t)));
    if (v > best + 1e-12) {
      best = v;
      at = x;
    }
  }
  return at;
}

// The centre of the lowest D bin holding a positive example (NaN when none).
double lowest_positive_d(const Representation& r) {
  const int columns = r.ttc_axis().bins;
  const auto& positives = r.positive_counts();
  for (int d = 0; d < r.d_axis().bins; ++d)
    for (int t = 0; t < columns; ++t)
      if (positives[static_cast<std::size_t>(d * columns + t)] > 0) return r.d_axis().centre(d);
  return std::numeric_limits<double>::quiet_NaN();
}

void fill_inspected(const AppState& state, LessonContext& c) {
  const auto ref = state.inspected();
  if (!ref) return;
  const World& world = *state.world;
  const Taxel* taxel = world.find_taxel(*ref);
  const auto p = world.part_index(ref->part);
  if (!taxel || !p) return;
  c.has_inspected = true;
  c.inspected_is_virtual = taxel->representative == taxel->slot;
  const PartRepresentation& part = world.pps().part(*p);
  const int index = part.representation_of_slot(ref->slot);
  if (index >= 0) {
    const Representation& r = part.representation(index);
    for (auto n : r.positive_counts()) c.inspected_positives += n;
    for (auto n : r.negative_counts()) c.inspected_negatives += n;
    if (r.total_samples() > 0) c.inspected_peak = peak_of(r);
    c.inspected_contact_d = lowest_positive_d(r);
  }
  for (const World::TaxelView& v : world.observe_taxel(*ref)) {
    if (!v.observation.inside) continue;
    if (!c.inspected_sees_object || std::abs(v.observation.distance) < std::abs(c.inspected_distance))
      c.inspected_distance = v.observation.distance;
    c.inspected_sees_object = true;
    c.inspected_activation = std::max(c.inspected_activation, v.activation);
  }
}

void fill_world(const AppState& state, LessonContext& c) {
  const World& world = *state.world;
  c.time = world.time();
  c.objects = static_cast<int>(world.objects().size());
  c.learning = world.learning();
  c.shower_active = world.shower().active;
  for (std::size_t p = 0; p < world.skin().parts().size(); ++p) {
    const SkinPartId id = world.skin().parts()[p].id;
    c.samples[id] = world.pps().part(p).total_samples();
    const auto& act = world.skin_state()[p].activation;
    c.max_activation[id] = act.empty() ? 0.0 : *std::max_element(act.begin(), act.end());
  }
  for (const auto& [id, e] : world.belief().part_errors) c.belief_offset[id] = e.translation().norm();
  const PpsParams& pps = world.pps().params();
  c.sigma = pps.sigma_bins;
  c.d_bins = pps.d_bins;
  c.threshold = pps.threshold;
  c.rf_angle = rad2deg(pps.rf.half_angle);
  c.modality = std::string(to_string(pps.modality));
  c.normalisation = std::string(to_string(pps.normalisation));
  c.contact_rule = std::string(to_string(world.pps().contact_rule()));
  c.fields = std::string(to_string(pps.fields));
  const AvoidReachController& ctl = world.controller();
  c.mode = std::string(to_string(ctl.mode()));
  c.leading_part = ctl.status().active_part < 0 ? "" : ctl.status().active_part_name;
  c.voters = ctl.status().voters;
  const World::Counters& k = world.counters();
  c.contacts = k.part_contacts;
  c.learned = k.learned_events;
  c.throws = k.throws;
  c.approaches = k.approaches;
  for (const ApproachOutcome& o : world.approach_outcomes()) {
    if (o.touched && o.touched_part) ++c.touched[*o.touched_part];
    if (o.bumped) ++c.bumped;
    if (!o.touched && !o.bumped) ++c.kept_clear;
  }
}

}  // namespace

LessonContext lesson_context(const AppState& state) {
  LessonContext c;
  fill_ui(state, c);
  fill_world(state, c);
  fill_inspected(state, c);
  c.pinned = static_cast<int>(state.world->probes().size());
  return c;
}

// ---- LessonRunner ---------------------------------------------------------------------------
std::size_t LessonRunner::done_count() const {
  return static_cast<std::size_t>(std::count(done_.begin(), done_.end(), true));
}

void LessonRunner::restore_done(std::size_t count) {
  for (std::size_t i = 0; i < std::min(count, done_.size()); ++i) done_[i] = true;
}

void LessonRunner::run_action(AppState& state, const LessonAction& a, double now) {
  const std::string& v = a.verb;
  if (v == "select") {
    state.view.selected = {*a.taxel};
  } else if (v == "clear_selection") {
    state.view.selected.clear();
  } else if (v == "pin") {
    if (!is_pinned(state, *a.taxel)) toggle_pin(state, *a.taxel, now);
  } else if (v == "clear_objects") {
    clear_objects(state, now);
  } else if (v == "pause") {
    state.stepper.set_paused(true);
  } else if (v == "run") {
    state.stepper.set_paused(false);
  } else if (v == "speed") {
    state.stepper.set_speed(a.number);
  } else if (v == "posture") {
    set_posture(state, a.args[0], now);
  } else if (v == "mode") {
    set_control_mode(state, *control_mode_from(a.args[0]), now);
  } else if (v == "learning") {
    if (state.world->learning() != (a.args[0] == "on")) toggle_learning(state, now);
  } else if (v == "contacts") {
    set_contact_rule(state, *contact_rule_from_string(a.args[0]), now);
  } else if (v == "fields") {
    PpsParams p = state.world->pps().params();
    p.fields = *taxel_fields_from_string(a.args[0]);
    if (p.fields != state.world->pps().params().fields) apply_live_parameters(state, p, now);
  } else if (v == "receptive_fields") {
    state.view.show_receptive_fields = a.args[0] == "on";
  } else if (v == "shower") {
    const auto it = std::find(std::begin(kAllSkinParts), std::end(kAllSkinParts), *a.part);
    state.ui.objects.part = static_cast<int>(it - std::begin(kAllSkinParts));
    state.ui.objects.shower_count = static_cast<int>(a.number);
    if (state.world->shower().active) toggle_shower(state, now);  // stop the one under way
    toggle_shower(state, now);
  } else if (v == "reset_counts") {
    reset_counts(state, now);
  } else if (v == "reset_belief") {
    set_belief(state, BodyErrors{}, now);
  }
}

void LessonRunner::start(AppState& state, std::size_t i, double now) {
  step_ = std::min(i, steps() - 1);
  const LessonStep& s = current();
  if (s.camera) state.set_camera_preset(*s.camera);
  for (const std::string& p : s.panels) open_panel(state.ui, p);
  for (const LessonAction& a : s.actions) run_action(state, a, now);
  at_start_ = lesson_context(state);
  update(state);
}

void LessonRunner::update(const AppState& state) {
  const LessonContext now = lesson_context(state);
  results_ = current().check.evaluate(now, at_start_);
  holds_ = std::all_of(results_.begin(), results_.end(),
                       [](const ClauseResult& r) { return r.holds; });
  if (holds_) done_[step_] = true;
}

bool LessonRunner::next(AppState& state, double now, bool skip) {
  if (!holds_ && !skip && !done_[step_]) return false;
  if (step_ + 1 >= steps()) return false;
  start(state, step_ + 1, now);
  return true;
}

bool LessonRunner::back(AppState& state, double now) {
  if (step_ == 0) return false;
  start(state, step_ - 1, now);
  return true;
}

void LessonRunner::load_scene(AppState& state, double now) const {
  reload_scene(state, lesson_.scene, now);
  state.ui.lesson_panel = true;
  if (lesson_.approach_spread) state.ui.objects.spread = static_cast<float>(*lesson_.approach_spread);
}

void LessonRunner::restart(AppState& state, double now) {
  load_scene(state, now);
  std::fill(done_.begin(), done_.end(), false);
  start(state, 0, now);
}

// ---- LessonProgress -------------------------------------------------------------------------
std::filesystem::path LessonProgress::default_file(const char* xdg_data_home, const char* home) {
  std::filesystem::path dir;
  if (xdg_data_home && *xdg_data_home && std::filesystem::path(xdg_data_home).is_absolute())
    dir = std::filesystem::path(xdg_data_home) / "periskin";
  else if (home && *home && std::filesystem::path(home).is_absolute())
    dir = std::filesystem::path(home) / ".local" / "share" / "periskin";
  return dir.empty() ? dir : dir / "lessons-progress.txt";
}

std::string LessonProgress::load() {
  entries_.clear();
  std::error_code ec;
  if (!std::filesystem::exists(file_, ec)) return {};
  std::ifstream in(file_);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    Entry e;
    long long done = -1, steps = -1;
    std::string extra;
    if (!(words >> e.id >> done >> steps) || (words >> extra) || done < 0 || steps <= 0 ||
        done > steps || steps > static_cast<long long>(Lesson::kMaxSteps)) {
      entries_.clear();
      return file_.string() + ":" + std::to_string(n) +
             ": expected 'lesson steps_done steps'; the lesson progress starts afresh";
    }
    if (entries_.size() >= kMaxLessons) break;
    e.done = static_cast<std::size_t>(done);
    e.steps = static_cast<std::size_t>(steps);
    entries_.push_back(e);
  }
  return {};
}

std::string LessonProgress::save() const {
  std::ostringstream out;
  out << "# lesson steps_done steps (periskin)\n";
  for (const Entry& e : entries_) out << e.id << " " << e.done << " " << e.steps << "\n";
  try {
    std::filesystem::create_directories(file_.parent_path());
    write_file_atomic(file_, out.str());
  } catch (const std::exception& e) {
    return e.what();
  }
  return {};
}

std::size_t LessonProgress::done(const std::string& lesson) const {
  for (const Entry& e : entries_)
    if (e.id == lesson) return e.done;
  return 0;
}

bool LessonProgress::complete(const std::string& lesson) const {
  for (const Entry& e : entries_)
    if (e.id == lesson) return e.done >= e.steps;
  return false;
}

void LessonProgress::set_done(const std::string& lesson, std::size_t done, std::size_t steps) {
  for (Entry& e : entries_)
    if (e.id == lesson) {
      e.done = done;
      e.steps = steps;
      return;
    }
  if (entries_.size() < kMaxLessons) entries_.push_back({lesson, done, steps});
}

}  // namespace periskin::app

namespace periskin::app {

std::filesystem::path lessons_directory() {
  return resource_file("scenes", "lessons");
}

std::vector<LessonEntry> lesson_catalog(const std::filesystem::path& directory) {
  static const RobotModel robot = RobotModel::icub_v2();
  std::vector<LessonEntry> out;
  for (const auto& f : lesson_files(directory)) {
    LessonEntry e;
    e.file = f;
    e.id = f.stem().string();
    try {
      const Lesson l = load_lesson(f, robot);
      e.title = l.title;
      e.steps = l.steps.size();
    } catch (const Error& err) {
      e.title = e.id;
      e.error = err.what();
    }
    out.push_back(std::move(e));
  }
  return out;
}

void open_lesson(AppState& state, const std::filesystem::path& file, double now) {
  static const RobotModel robot = RobotModel::icub_v2();
  Lesson lesson = load_lesson(file, robot);
  // What the engine leaves to the app: camera presets and panel names.
  for (const LessonStep& s : lesson.steps) {
    if (s.camera && !camera_preset(*s.camera))
      throw Error("unknown camera preset '" + *s.camera + "'", s.camera_location);
    for (const std::string& p : s.panels)
      if (!panel_switch(p))
        throw Error("unknown panel '" + p + "' (known: " + panel_names() + ")", s.panels_location);
    for (const CheckClause& c : s.check.clauses())
      if (c.quantity == "panel" && !panel_switch(c.argument))
        throw Error("check '" + c.text + "': unknown panel '" + c.argument + "' (known: " +
                        panel_names() + ")",
                    s.check_location);
  }
  auto runner = std::make_shared<LessonRunner>(std::move(lesson));
  const auto catalog = lesson_files(file.parent_path());
  runner->path_count = std::max<std::size_t>(1, catalog.size());
  for (std::size_t i = 0; i < catalog.size(); ++i)
    if (std::filesystem::equivalent(catalog[i], file)) runner->path_index = i;
  if (state.lesson_progress) {
    runner->restore_done(state.lesson_progress->done(runner->lesson().id));
    for (const auto& f : catalog) {
      const std::string id = f.stem().string();
      if (id != runner->lesson().id && state.lesson_progress->complete(id))
        ++runner->path_done_before;
    }
  }
  state.lesson = runner;
  runner->load_scene(state, now);
  std::size_t first = 0;
  while (first < runner->steps() && runner->done()[first]) ++first;
  runner->start(state, first < runner->steps() ? first : 0, now);
}

bool open_next_lesson(AppState& state, double now) {
  if (!state.lesson) return false;
  const std::filesystem::path dir = state.lesson->lesson().scene.file.parent_path();
  const auto files = lesson_files(dir);
  const std::size_t next = state.lesson->path_index + 1;
  if (next >= files.size()) return false;
  open_lesson(state, files[next], now);
  return true;
}

void update_lesson(AppState& state) {
  if (!state.lesson) return;
  LessonRunner& r = *state.lesson;
  const std::size_t before = r.done_count();
  r.update(state);
  if (state.lesson_progress && r.done_count() != before) {
    state.lesson_progress->set_done(r.lesson().id, r.done_count(), r.steps());
    if (const std::string e = state.lesson_progress->save(); !e.empty()) state.message(e, 0, 8);
  }
}

}  // namespace periskin::app
