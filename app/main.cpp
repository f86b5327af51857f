// periskin: the GUI (default) and the command-line tools.
//
//   periskin [SCENE.toml]            the interactive app (GLFW window + Dear ImGui)
//   periskin <command> [args...]     see "periskin --help"
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "app/cli/args.h"
#include "app/command.h"
#include "core/error.h"

namespace periskin::app {

namespace {
std::vector<Command>& registry() {
  static std::vector<Command> r;
  return r;
}
}  // namespace

const std::vector<Command>& commands() { return registry(); }

CommandRegistration::CommandRegistration(Command c) { registry().push_back(std::move(c)); }

}  // namespace periskin::app

namespace {

void print_help() {
  std::printf(
      "periskin: a simulated iCub learns its peripersonal space through its skin\n\n"
      "usage:\n"
      "  periskin [SCENE.toml]          start the app (default scene: scenes/default.toml)\n"
      "  periskin <command> [args...]   run a command; 'periskin <command> --help' for its options\n\n"
      "commands:\n");
  for (const auto& c : periskin::app::commands())
    std::printf("  %-12s %s\n", c.name.c_str(), c.summary.c_str());
}

const periskin::app::Command* find_command(const std::string& name) {
  for (const auto& c : periskin::app::commands())
    if (c.name == name) return &c;
  return nullptr;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h" || args[0] == "help")) {
    print_help();
    return periskin::app::kExitOk;
  }
  // "periskin", "periskin scene.toml" and "periskin --headless ..." go to the GUI command.
  std::string name = "gui";
  if (!args.empty() && find_command(args[0])) {
    name = args[0];
    args.erase(args.begin());
  } else if (!args.empty() && args[0] == "--headless") {
    name = "render";
    args.erase(args.begin());
  }
  const auto* cmd = find_command(name);
  if (!cmd) {
    std::fprintf(stderr, "periskin: unknown command '%s' (see periskin --help)\n", name.c_str());
    return periskin::app::kExitBadInput;
  }
  try {
    return cmd->run(args);
  } catch (const periskin::app::UsageError& e) {
    std::fprintf(stderr, "periskin %s: %s (see 'periskin %s --help')\n", name.c_str(), e.what(),
                 name == "gui" ? "" : name.c_str());
    return periskin::app::kExitBadInput;
  } catch (const periskin::Error& e) {
    std::fprintf(stderr, "periskin %s: %s\n", name.c_str(), e.what());
    return periskin::app::kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "periskin %s: error: %s\n", name.c_str(), e.what());
    return periskin::app::kExitFailure;
  }
}
