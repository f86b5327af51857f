// The live link to a real iCub.
#include "sim/robot_link.h"

#include <chrono>
#include <cstdio>

#include "core/error.h"

namespace periskin {

std::string port_folder_name(const std::string& port) {
  std::string out;
  for (char c : port) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-';
    out += keep ? c : '_';
  }
  while (!out.empty() && out.front() == '_') out.erase(out.begin());
  return out.empty() ? "port" : out;
}

RobotLink::RobotLink(RobotLinkOptions options, const SkinModel& skin) : options_(std::move(options)) {
  auto reader = [&](const std::string& source) {
    net::RemoteReaderOptions o;
    o.source = source;
    o.reader_name = options_.local_prefix + source + ":i";
    o.name_server = options_.name_server;
    o.carrier = options_.carrier;
    o.lossless = options_.lossless;
    o.first_backoff = options_.first_backoff;
    o.max_backoff = options_.max_backoff;
    return std::make_unique<net::RemoteReader>(o);
  };
  if (options_.joints) {
    for (JointPart p : kJointParts) {
      links_.push_back(Link{Kind::Joints, p, SkinPartId::LeftForearm, reader(joint_state_port(options_.robot, p))});
    }
  }
  for (SkinPartId id : options_.skin_parts) {
    const SkinPart* part = skin.find(id);
    if (!part) continue;  // a part the scene does not show is not read
    skin_.push_back(*part);
    links_.push_back(Link{Kind::Skin, JointPart::Torso, id, reader(skin_port(options_.robot, id))});
  }
  if (!options_.events_port.empty()) links_.push_back(Link{Kind::Events, {}, {}, reader(options_.events_port)});
  if (!options_.point_port.empty()) links_.push_back(Link{Kind::Point, {}, {}, reader(options_.point_port)});
}

RobotLink::~RobotLink() {
  // All asked first, then joined: a name server that does not answer costs one timeout in
  // total, not one per port.
  for (auto& l : links_) l.reader->request_stop();
  for (auto& l : links_) l.reader->stop();
}

namespace {

const char* kind_name(int k) {
  static const char* names[] = {"joints", "skin", "events", "point"};
  return names[k];
}

bool numbers_of(const std::string& content, std::vector<double>& out) {
  return net::decode_number_vector(std::span(reinterpret_cast<const std::uint8_t*>(content.data()), content.size()),
                                   out);
}

double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

}  // namespace

RobotSample RobotLink::take(JointVector& q) {
  RobotSample sample;
  std::vector<double> values;
  for (std::size_t i = 0; i < links_.size(); ++i) {
    Link& l = links_[i];
    const std::string& port = l.reader->options().source;
    std::vector<net::Received> got = l.reader->messages().drain();
    if (got.empty()) continue;
    if (i < recorders_.size() && recorders_[i]) {
      for (const auto& m : got) {
        long long seq = static_cast<long long>(m.sequence);
        double t = 0;
        if (std::sscanf(m.envelope.c_str(), "%lld %lf", &seq, &t) != 2) t = wall_seconds();
        try {
          recorders_[i]->write(seq, t, net::decode_binary(m.content));
        } catch (const Error& e) {
          sample.errors.push_back(port + ": not recorded: " + e.message());
        }
      }
    }
    const net::Received& newest = got.back();
    try {
      switch (l.kind) {
        case Kind::Joints:
          sample.joint_frames += static_cast<int>(got.size());
          if (!numbers_of(newest.content, values)) throw Error("not a vector of numbers", SourceLocation(port));
          apply_joint_state(l.joint_part, values, q, port);
          break;
        case Kind::Skin: {
          sample.skin_frames += static_cast<int>(got.size());
          if (!numbers_of(newest.content, values)) throw Error("not a vector of numbers", SourceLocation(port));
          for (const SkinPart& part : skin_) {
            if (part.id == l.skin_part) sample.pressures.emplace_back(part.id, taxel_pressures(part, values, port));
          }
          break;
        }
        case Kind::Events:
        case Kind::Point:
          sample.objects = parse_visual_events(net::decode_binary(newest.content), port);
          break;
      }
    } catch (const Error& e) {
      sample.errors.push_back(port + ": " + e.what());
    }
  }
  return sample;
}

std::vector<RobotLink::PortRow> RobotLink::ports() const {
  std::vector<PortRow> out;
  for (const auto& l : links_) {
    out.push_back(PortRow{l.reader->options().source, kind_name(static_cast<int>(l.kind)), l.reader->status(),
                          l.reader->messages().size()});
  }
  return out;
}

bool RobotLink::all_connected() const {
  for (const auto& l : links_) {
    if (l.reader->status().state != net::LinkState::Connected) return false;
  }
  return !links_.empty();
}

void RobotLink::start_recording(const std::filesystem::path& directory, double now) {
  stop_recording(now);
  recording_dir_ = directory;
  for (const auto& l : links_) {
    const std::string& port = l.reader->options().source;
    recorders_.push_back(std::make_unique<net::DumperLogWriter>(directory / port_folder_name(port), port, now));
  }
}

void RobotLink::stop_recording(double now) {
  for (auto& r : recorders_) r->close(now);
  recorders_.clear();
}

}  // namespace periskin
