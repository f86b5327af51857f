// Shell scripts that drive the real window under Xvfb with xdotool, as a user's keyboard
// would, for the window tests (window_record_test.cpp, window_eyes_test.cpp). The test's
// target defines PERISKIN_BIN, XVFB_RUN and XDOTOOL.
//
// Nothing waits a fixed time: a script polls for the file or the line it needs, with a
// bound, and exits with its own code when the bound passes; the app runs under `timeout`,
// so a run that goes wrong ends by itself instead of hanging the suite.
#pragma once

#include <cstdlib>
#include <initializer_list>
#include <string>

#include "core/file_io.h"
#include "support/test_support.h"

namespace periskin::xvfb_script {

// Runs `script` (sh) in `dir` under its own Xvfb (screen `screen`, WxHxD); its output goes to
// dir/log.txt. Returns std::system's status (0: the script exited 0).
inline int run(const testing::TempDir& dir, const std::string& script,
               const std::string& screen = "1024x768x24") {
  write_file_atomic(dir / "script.sh", "set -u\ncd " + dir.path().string() + "\n" + script);
  const std::string cmd = std::string(XVFB_RUN) + " -a -s '-screen 0 " + screen + " -noreset' sh " +
                          (dir / "script.sh").string() + " >" + (dir / "log.txt").string() +
                          " 2>&1";
  return std::system(cmd.c_str());
}

// A shell loop that waits up to `seconds` for `condition` (a shell test), else exits `code`.
inline std::string poll(const std::string& condition, int seconds, int code) {
  return "i=0; until " + condition + "; do i=$((i+1)); [ $i -gt " + std::to_string(seconds * 20) +
         " ] && exit " + std::to_string(code) + "; sleep 0.05; done\n";
}

// The app under `timeout`, its user config and data in the test's directory, its output in
// app.txt; then its window found and focused by xdotool (search --sync waits for it to map).
// No window manager runs under Xvfb: the focus is set directly, and keys then go through
// XTEST, as a keyboard's do (GLFW ignores synthetic events sent to a window).
inline std::string start_app(const testing::TempDir& dir, const std::string& args,
                             int timeout_s = 150) {
  const std::string x = XDOTOOL;
  return "HOME=" + dir.path().string() + " XDG_CONFIG_HOME=" + (dir / "config").string() +
         " XDG_DATA_HOME=" + (dir / "data").string() + " timeout " + std::to_string(timeout_s) +
         " " + PERISKIN_BIN + " " + args + " >app.txt 2>&1 &\napp=$!\nid=$(" + x +
         " search --sync --onlyvisible --name '^Periskin') || exit 3\n" + x +
         " windowfocus --sync $id || exit 4\n";
}

// A quick tap of one key or chord ("ctrl+q").
inline std::string key(const std::string& k) {
  return std::string(XDOTOOL) + " key --delay 0 " + k + "\n";
}

// A chord pressed as a hand does: each key down in turn (modifiers first), then up in the
// reverse order (`press({"ctrl", "e"})`).
inline std::string press(std::initializer_list<const char*> keys) {
  std::string down, up;
  for (const char* k : keys) {
    down += " keydown --delay 0 " + std::string(k);
    up = " keyup --delay 0 " + std::string(k) + up;
  }
  return std::string(XDOTOOL) + down + up + "\n";
}

}  // namespace periskin::xvfb_script
