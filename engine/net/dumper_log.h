// YARP dataDumper logs: a directory with `data.log` and `info.log`, as yarpdatadumper writes
// them and yarpdataplayer reads them (../shared/data/skin-events-log/ is one).
//
//   info.log   Type: Bottle;
//              [1412842921.891635] /skinManager/skin_events:o [connected]
//              [1412842991.697784] /skinManager/skin_events:o [disconnected]
//   data.log   <seq> <time> <the Bottle in text form>        one line per message
//
// The sequence number is the message's envelope count when it had one (else the dumper's own
// count); the time is the envelope's (or the arrival time), seconds since the epoch, "%.6f". An
// empty Bottle leaves the line as "<seq> <time> ". A "Stamp: tx+rx;" line in info.log (or lines
// with two times) is read as two times, the first kept.
//
// [SECTION] Reading   with caps: 512 MiB per data.log, 1 MiB per line, errors with file:line:col
// [SECTION] Writing   streamed lines; info.log rewritten atomically at each connect/disconnect
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "net/bottle.h"

namespace periskin::net {

// ---- [SECTION] Reading ---------------------------------------------------------------------

struct DumperRecord {
  std::int64_t sequence = 0;
  double time = 0;
  Bottle bottle;
  int line = 0;  // in data.log, 1-based
};

struct DumperEvent {
  double time = 0;
  std::string port;
  std::string what;  // "connected", "disconnected"
};

struct DumperLog {
  std::filesystem::path directory;
  std::string type = "Bottle";
  std::vector<DumperEvent> events;
  std::vector<DumperRecord> records;  // in file order
  std::string port() const;           // the port named in info.log, empty when none
  double start_time() const { return records.empty() ? 0 : records.front().time; }
  double end_time() const { return records.empty() ? 0 : records.back().time; }
};

struct DumperLimits {
  std::uintmax_t max_file_bytes = 512ull << 20;
  std::size_t max_line_bytes = 1u << 20;
};

// Reads `directory`/info.log (optional) and `directory`/data.log. Throws Error with the file,
// line, column and field on anything malformed (a bad sequence number, time, Bottle text, a
// time that goes backwards by more than a second, an oversized file or line).
DumperLog read_dumper_log(const std::filesystem::path& directory, const DumperLimits& limits = {});
// The same from text (for tests and the fuzzer): `info` may be empty.
DumperLog parse_dumper_log(std::string_view info, std::string_view data, const std::string& data_name,
                           const DumperLimits& limits = {});

// ---- [SECTION] Writing ---------------------------------------------------------------------

class DumperLogWriter {
 public:
  // Creates `directory` and starts data.log and info.log for `port` ("connected" at `time`).
  DumperLogWriter(const std::filesystem::path& directory, const std::string& port, double time);
  ~DumperLogWriter();
  DumperLogWriter(const DumperLogWriter&) = delete;
  DumperLogWriter& operator=(const DumperLogWriter&) = delete;

  void write(std::int64_t sequence, double time, const Bottle& b);
  void write_line(std::int64_t sequence, double time, std::string_view bottle_text);
  // Ends the log ("disconnected" at `time`). The destructor does it with the last time written.
  void close(double time);
  std::uint64_t lines() const { return lines_; }
  const std::filesystem::path& directory() const { return directory_; }

 private:
  void write_info();
  std::filesystem::path directory_;
  std::string port_;
  std::vector<DumperEvent> events_;
  std::ofstream data_;
  std::uint64_t lines_ = 0;
  double last_time_ = 0;
  bool closed_ = false;
};

std::string format_dumper_line(std::int64_t sequence, double time, std::string_view bottle_text);

}  // namespace periskin::net
