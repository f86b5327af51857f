#include "app/ui/input_queue.h"

#include <GLFW/glfw3.h>

#include <algorithm>

namespace periskin::app {

void InputQueue::push(const InputEvent& e) {
  if (events_.size() >= kMaxEvents) {
    events_.pop_front();
    ++dropped_;
  }
  events_.push_back(e);
}

std::vector<InputEvent> InputQueue::next_frame() {
  std::vector<InputEvent> out;
  std::vector<int> changed;  // keys pressed or released in this frame
  bool pressed = false;      // some key went down in this frame
  while (!events_.empty()) {
    const InputEvent& e = events_.front();
    if (e.kind == InputEvent::Kind::Key && e.action != GLFW_REPEAT) {
      if (std::find(changed.begin(), changed.end(), e.key) != changed.end()) break;
      // A key that went down in this frame is read with every key held with it: a
      // release waits for the next frame (Ctrl let go just before the Q of Ctrl+Q).
      if (e.action == GLFW_RELEASE && pressed) break;
      pressed = pressed || e.action == GLFW_PRESS;
      changed.push_back(e.key);
    }
    out.push_back(e);
    events_.pop_front();
  }
  return out;
}

}  // namespace periskin::app
