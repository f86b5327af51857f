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
  while (!events_.empty()) {
    const InputEvent& e = events_.front();
    if (e.kind == InputEvent::Kind::Key && e.action != GLFW_REPEAT) {
      if (std::find(changed.begin(), changed.end(), e.key) != changed.end()) break;
      changed.push_back(e.key);
    }
    out.push_back(e);
    events_.pop_front();
  }
  return out;
}

}  // namespace periskin::app
