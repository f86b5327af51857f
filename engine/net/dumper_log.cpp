// dataDumper logs: reading with caps, writing as the dumper does.
#include "net/dumper_log.h"

#include <charconv>
#include <cstdio>

#include "core/error.h"
#include "core/file_io.h"

namespace periskin::net {

// ---- [SECTION] Reading ---------------------------------------------------------------------

std::string DumperLog::port() const { return events.empty() ? std::string() : events.front().port; }

namespace {

std::string read_capped(const std::filesystem::path& p, std::uintmax_t cap) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(p, ec);
  if (ec) throw Error("cannot read: " + ec.message(), SourceLocation(p.string()));
  if (size > cap) {
    throw Error("larger than " + std::to_string(cap >> 20) + " MiB", SourceLocation(p.string(), 0, 0, "size"));
  }
  return read_text_file(p);
}

struct LineCursor {
  std::string_view text;
  std::size_t pos = 0;
  int number = 0;
  bool next(std::string_view& line) {
    if (pos >= text.size()) return false;
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    line = text.substr(pos, end - pos);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos = end + 1;
    ++number;
    return true;
  }
};

std::size_t skip_spaces(std::string_view s, std::size_t i) {
  while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
  return i;
}

std::size_t word_end(std::string_view s, std::size_t i) {
  while (i < s.size() && s[i] != ' ' && s[i] != '\t') ++i;
  return i;
}

void parse_info(std::string_view info, const std::string& name, DumperLog& log, int& stamps) {
  LineCursor lc{info};
  std::string_view line;
  while (lc.next(line)) {
    std::size_t i = skip_spaces(line, 0);
    if (i >= line.size()) continue;
    if (line.substr(i).rfind("Type:", 0) == 0) {
      std::string_view t = line.substr(i + 5);
      const std::size_t a = skip_spaces(t, 0);
      std::size_t b = t.find(';', a);
      if (b == std::string_view::npos) b = t.size();
      log.type = std::string(t.substr(a, b - a));
      continue;
    }
    if (line.substr(i).rfind("Stamp:", 0) == 0) {
      if (line.find("tx+rx") != std::string_view::npos || line.find("rx+tx") != std::string_view::npos) stamps = 2;
      continue;
    }
    if (line[i] == '[') {
      const std::size_t close = line.find(']', i);
      if (close == std::string_view::npos) {
        throw Error("'[' without ']'", SourceLocation(name, lc.number, static_cast<int>(i) + 1, "time"));
      }
      DumperEvent e;
      const std::string_view t = line.substr(i + 1, close - i - 1);
      auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), e.time);
      if (ec != std::errc() || p != t.data() + t.size()) {
        throw Error("bad time '" + std::string(t) + "'", SourceLocation(name, lc.number, static_cast<int>(i) + 2, "time"));
      }
      std::size_t j = skip_spaces(line, close + 1);
      const std::size_t k = word_end(line, j);
      e.port = std::string(line.substr(j, k - j));
      j = skip_spaces(line, k);
      std::string_view what = line.substr(j);
      if (!what.empty() && what.front() == '[') what.remove_prefix(1);
      if (!what.empty() && what.back() == ']') what.remove_suffix(1);
      e.what = std::string(what);
      log.events.push_back(e);
    }
    // Other lines (newer dumpers add some) carry nothing Periskin needs.
  }
}

}  // namespace

DumperLog parse_dumper_log(std::string_view info, std::string_view data, const std::string& data_name,
                           const DumperLimits& limits) {
  DumperLog log;
  int stamps = 1;
  parse_info(info, data_name.substr(0, data_name.rfind('/') + 1) + "info.log", log, stamps);
  if (log.type != "Bottle") {
    throw Error("only Bottle logs are read (this one is '" + log.type + "')", SourceLocation("info.log", 0, 0, "Type"));
  }
  LineCursor lc{data};
  std::string_view line;
  double last_time = 0;
  while (lc.next(line)) {
    if (line.size() > limits.max_line_bytes) {
      throw Error("line longer than " + std::to_string(limits.max_line_bytes) + " bytes",
                  SourceLocation(data_name, lc.number, 1, "line"));
    }
    std::size_t i = skip_spaces(line, 0);
    if (i >= line.size()) continue;
    DumperRecord r;
    r.line = lc.number;
    std::size_t e = word_end(line, i);
    {
      auto [p, ec] = std::from_chars(line.data() + i, line.data() + e, r.sequence);
      if (ec != std::errc() || p != line.data() + e) {
        throw Error("expected a sequence number", SourceLocation(data_name, lc.number, static_cast<int>(i) + 1, "sequence"));
      }
    }
    for (int s = 0; s < stamps; ++s) {
      i = skip_spaces(line, e);
      e = word_end(line, i);
      double t = 0;
      auto [p, ec] = std::from_chars(line.data() + i, line.data() + e, t);
      if (i == e || ec != std::errc() || p != line.data() + e || !(t == t)) {
        throw Error("expected a time in seconds", SourceLocation(data_name, lc.number, static_cast<int>(i) + 1, "time"));
      }
      if (s == 0) r.time = t;
    }
    if (!log.records.empty() && r.time < last_time - 1.0) {
      throw Error("time goes back by more than a second", SourceLocation(data_name, lc.number, 0, "time"));
    }
    last_time = std::max(last_time, r.time);
    const std::size_t body = skip_spaces(line, e);
    try {
      r.bottle = parse_text(line.substr(body), data_name);
    } catch (const Error& err) {
      throw Error(err.message(), SourceLocation(data_name, lc.number, static_cast<int>(body) + err.where().column, err.where().field));
    }
    log.records.push_back(std::move(r));
  }
  return log;
}

DumperLog read_dumper_log(const std::filesystem::path& directory, const DumperLimits& limits) {
  const auto info_path = directory / "info.log";
  const auto data_path = directory / "data.log";
  std::string info;
  if (std::filesystem::exists(info_path)) info = read_capped(info_path, 1u << 20);
  if (!std::filesystem::exists(data_path)) {
    throw Error("no data.log in " + directory.string() + " (a YARP dataDumper log directory has data.log and info.log)",
                SourceLocation(data_path.string()));
  }
  const std::string data = read_capped(data_path, limits.max_file_bytes);
  DumperLog log;
  try {
    log = parse_dumper_log(info, data, data_path.string(), limits);
  } catch (const Error& e) {
    if (e.where().file == "info.log") throw e.with_file(info_path.string());
    throw;
  }
  log.directory = directory;
  return log;
}

// ---- [SECTION] Writing ---------------------------------------------------------------------

std::string format_dumper_line(std::int64_t sequence, double time, std::string_view bottle_text) {
  char head[64];
  std::snprintf(head, sizeof head, "%lld %.6f ", static_cast<long long>(sequence), time);
  std::string out(head);
  out += bottle_text;
  out += '\n';
  return out;
}

DumperLogWriter::DumperLogWriter(const std::filesystem::path& directory, const std::string& port, double time)
    : directory_(directory), port_(port), last_time_(time) {
  std::filesystem::create_directories(directory_);
  events_.push_back({time, port, "connected"});
  write_info();
  data_.open(directory_ / "data.log", std::ios::binary | std::ios::trunc);
  if (!data_) throw Error("cannot write", SourceLocation((directory_ / "data.log").string()));
}

DumperLogWriter::~DumperLogWriter() {
  try {
    close(last_time_);
  } catch (const Error&) {
    // A destructor cannot report; close() explicitly to see the error.
  }
}

void DumperLogWriter::write_info() {
  std::string text = "Type: Bottle;\n";
  for (const auto& e : events_) {
    char t[64];
    std::snprintf(t, sizeof t, "[%.6f] ", e.time);
    text += t + e.port + " [" + e.what + "]\n";
  }
  write_file_atomic(directory_ / "info.log", text);
}

void DumperLogWriter::write(std::int64_t sequence, double time, const Bottle& b) {
  write_line(sequence, time, to_text(b));
}

void DumperLogWriter::write_line(std::int64_t sequence, double time, std::string_view bottle_text) {
  if (closed_) return;
  data_ << format_dumper_line(sequence, time, bottle_text);
  ++lines_;
  last_time_ = time;
  // Flushed every 50 lines (about a second of a 50 Hz port): a crash loses at most that.
  if (lines_ % 50 == 0) data_.flush();
}

void DumperLogWriter::close(double time) {
  if (closed_) return;
  closed_ = true;
  data_.flush();
  data_.close();
  events_.push_back({time, port_, "disconnected"});
  write_info();
}

}  // namespace periskin::net
