// Key and character events queued from GLFW's callbacks and handed to Dear ImGui
// a frame at a time, so that no key press is lost however slow the frame.
//
// ImGui 1.86 keeps the state of each key (io.KeysDown), not its events: a press
// and its release between two frames leave no trace, and a quick tap of F1 on a
// 10 fps software-GL window did nothing. Here a frame takes the queued events in
// order up to the first one that would change a key already changed in this
// frame, or release a key after another went down in it; the rest wait for the
// next frame. A tap shorter than a frame is then a press in one frame and a
// release in the next: its shortcut fires exactly once, and a shortcut whose
// modifier is let go first (Ctrl down, Q down, Ctrl up, Q up) still sees Ctrl.
#pragma once

#include <cstddef>
#include <deque>
#include <vector>

namespace periskin::app {

struct InputEvent {
  enum class Kind { Key, Char };
  Kind kind = Kind::Key;
  int key = 0, scancode = 0, action = 0, mods = 0;  // Key: GLFW's values
  unsigned codepoint = 0;                           // Char
};

class InputQueue {
 public:
  // Events beyond this many wait unrecorded (a stuck key repeating while frames
  // stall must not grow the queue without bound): the oldest are dropped.
  static constexpr std::size_t kMaxEvents = 1024;

  void push(const InputEvent& e);
  // The events of the next frame (see above). Key repeats change no state: they
  // never end a frame's batch.
  std::vector<InputEvent> next_frame();
  bool empty() const { return events_.empty(); }
  std::size_t size() const { return events_.size(); }
  std::size_t dropped() const { return dropped_; }

 private:
  std::deque<InputEvent> events_;
  std::size_t dropped_ = 0;
};

}  // namespace periskin::app
