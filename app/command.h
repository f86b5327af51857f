// Sub-commands of the periskin executable ("periskin render ...", "periskin
// experiment ..."). Each lives in its own file and registers itself with a
// static CommandRegistration, so main.cpp needs no list of them.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace periskin::app {

// Exit codes shared by every command.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;    // the command ran and failed (e.g. a test check)
inline constexpr int kExitBadInput = 2;   // bad arguments or a malformed input file

struct Command {
  std::string name;
  std::string summary;  // one line for "periskin --help"
  // Receives the arguments after the command name. Returns an exit code.
  std::function<int(const std::vector<std::string>& args)> run;
};

const std::vector<Command>& commands();

struct CommandRegistration {
  explicit CommandRegistration(Command c);
};

}  // namespace periskin::app
