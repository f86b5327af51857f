#include "sim/log_replay.h"

#include <algorithm>

#include "core/error.h"

namespace periskin {

namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace

LogReplay::LogReplay(const std::filesystem::path& directory, const SkinModel& skin) {
  skin_ = skin.parts();
  std::vector<net::DumperLog> logs;
  if (std::filesystem::exists(directory / "data.log")) {
    logs.push_back(net::read_dumper_log(directory));
  } else if (std::filesystem::is_directory(directory)) {
    std::vector<std::filesystem::path> dirs;
    for (const auto& e : std::filesystem::directory_iterator(directory)) {
      if (e.is_directory() && std::filesystem::exists(e.path() / "data.log")) dirs.push_back(e.path());
    }
    std::sort(dirs.begin(), dirs.end());
    for (const auto& d : dirs) logs.push_back(net::read_dumper_log(d));
  }
  if (logs.empty()) {
    throw Error("no dataDumper log here (data.log + info.log, or folders of them)", SourceLocation(directory.string()));
  }
  double origin = logs.front().start_time();
  for (const auto& l : logs) {
    if (!l.records.empty()) origin = std::min(origin, l.start_time());
  }
  for (auto& l : logs) {
    const std::string port = l.port();
    Track t{Kind::Joints, JointPart::Torso, SkinPartId::LeftForearm, port, net::LogPlayback(net::DumperLog{}, origin)};
    bool known = false;
    if (ends_with(port, "skin_events:o")) {
      t.kind = Kind::SkinEvents;
      known = true;
    }
    for (JointPart p : kJointParts) {
      if (ends_with(port, "/" + std::string(joint_part_name(p)) + "/state:o")) {
        t.kind = Kind::Joints;
        t.joint_part = p;
        known = true;
      }
    }
    for (SkinPartId id : kAllSkinParts) {
      if (ends_with(port, "/skin/" + std::string(skin_port_part_name(id)) + "_comp")) {
        t.kind = Kind::Skin;
        t.skin_part = id;
        known = true;
      }
    }
    if (!known && !l.records.empty()) {
      // Any other port replays as objects when it carries visual events or a point (what
      // RobotLink records of its events and point ports, whatever their names).
      try {
        parse_visual_events(l.records.front().bottle, port);
        t.kind = Kind::Objects;
        known = true;
      } catch (const Error&) {
      }
    }
    if (!known) {
      throw Error("cannot replay port '" + port +
                      "' (joints .../state:o, skin .../skin/<part>_comp, skin_events:o, visual events or a point)",
                  SourceLocation((l.directory / "info.log").string(), 0, 0, "port"));
    }
    t.playback = net::LogPlayback(std::move(l), origin);
    tracks_.push_back(std::move(t));
  }
}

RobotSample LogReplay::advance(double dt, JointVector& q) {
  RobotSample sample;
  std::vector<double> values;
  for (Track& t : tracks_) {
    const auto passed = t.playback.advance(dt);
    const net::DumperRecord* now = t.playback.current();
    const std::string where = t.port;
    try {
      switch (t.kind) {
        case Kind::Joints:
          sample.joint_frames += static_cast<int>(passed.size());
          if (passed.empty()) break;
          values.clear();
          for (const auto& v : passed.back().bottle) values.push_back(v.as_double());
          apply_joint_state(t.joint_part, values, q, where);
          break;
        case Kind::Skin: {
          sample.skin_frames += static_cast<int>(passed.size());
          if (passed.empty()) break;
          values.clear();
          for (const auto& v : passed.back().bottle) values.push_back(v.as_double());
          for (const SkinPart& part : skin_) {
            if (part.id == t.skin_part) sample.pressures.emplace_back(part.id, taxel_pressures(part, values, where));
          }
          break;
        }
        case Kind::Objects:
          if (!passed.empty()) sample.objects = parse_visual_events(passed.back().bottle, where);
          break;
        case Kind::SkinEvents: {
          sample.skin_frames += static_cast<int>(passed.size());
          // The state is the newest line: what touches now (nothing before the first line).
          std::vector<SkinEventContact> contacts;
          if (now) contacts = parse_skin_events(now->bottle, where + " line " + std::to_string(now->line));
          for (const SkinPart& part : skin_) {
            std::vector<double> p(part.taxels.size(), 0.0);
            for (const SkinEventContact& c : contacts) {
              if (c.skin_part != part.id) continue;
              for (int slot : c.taxels) {
                const int k = slot < part.num_slots ? part.slot_to_taxel[static_cast<std::size_t>(slot)] : -1;
                if (k < 0) {
                  if (!passed.empty()) ++unmapped_;
                  continue;
                }
                p[static_cast<std::size_t>(k)] = std::max(p[static_cast<std::size_t>(k)], c.pressure);
              }
            }
            sample.pressures.emplace_back(part.id, std::move(p));
          }
          break;
        }
      }
    } catch (const Error& e) {
      sample.errors.push_back(e.what());
    }
  }
  return sample;
}

void LogReplay::set_speed(double s) {
  for (auto& t : tracks_) t.playback.set_speed(s);
}
double LogReplay::speed() const { return tracks_.front().playback.speed(); }
void LogReplay::pause(bool paused) {
  for (auto& t : tracks_) paused ? t.playback.pause() : t.playback.resume();
}
bool LogReplay::paused() const { return tracks_.front().playback.paused(); }
void LogReplay::seek(double seconds) {
  for (auto& t : tracks_) t.playback.seek(seconds);
}
double LogReplay::position() const {
  double p = 0;
  for (const auto& t : tracks_) p = std::max(p, t.playback.position());
  return p;
}
double LogReplay::duration() const {
  double d = 0;
  for (const auto& t : tracks_) d = std::max(d, t.playback.duration());
  return d;
}
bool LogReplay::finished() const {
  return std::all_of(tracks_.begin(), tracks_.end(), [](const Track& t) { return t.playback.finished(); });
}
std::vector<std::string> LogReplay::ports() const {
  std::vector<std::string> out;
  for (const auto& t : tracks_) out.push_back(t.port);
  return out;
}

}  // namespace periskin
