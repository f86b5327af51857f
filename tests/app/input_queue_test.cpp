// The key queue alone (no window): a frame takes the events up to the first one that
// would change a key a second time or release one after a press, so a tap shorter than
// a frame spans two frames.
#include "app/ui/input_queue.h"

#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

namespace periskin::app {
namespace {

InputEvent key(int k, int action) {
  InputEvent e;
  e.kind = InputEvent::Kind::Key;
  e.key = k;
  e.action = action;
  return e;
}

InputEvent chr(unsigned c) {
  InputEvent e;
  e.kind = InputEvent::Kind::Char;
  e.codepoint = c;
  return e;
}

TEST(InputQueue, ATapWithinOneFrameIsAPressThenAReleaseNextFrame) {
  InputQueue q;
  q.push(key(GLFW_KEY_F1, GLFW_PRESS));
  q.push(key(GLFW_KEY_F1, GLFW_RELEASE));
  const auto first = q.next_frame();
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first[0].action, GLFW_PRESS);
  const auto second = q.next_frame();
  ASSERT_EQ(second.size(), 1u);
  EXPECT_EQ(second[0].action, GLFW_RELEASE);
  EXPECT_TRUE(q.next_frame().empty());
  EXPECT_TRUE(q.empty());
}

TEST(InputQueue, DifferentKeysShareAFrameAndShortcutsKeepTheirModifier) {
  InputQueue q;
  // Ctrl+P typed quickly, then Tab and Space tapped, all before the next frame.
  for (const auto& e : {key(GLFW_KEY_LEFT_CONTROL, GLFW_PRESS), key(GLFW_KEY_P, GLFW_PRESS),
                        key(GLFW_KEY_P, GLFW_RELEASE), key(GLFW_KEY_LEFT_CONTROL, GLFW_RELEASE),
                        key(GLFW_KEY_TAB, GLFW_PRESS), key(GLFW_KEY_TAB, GLFW_RELEASE),
                        key(GLFW_KEY_SPACE, GLFW_PRESS), key(GLFW_KEY_SPACE, GLFW_RELEASE)})
    q.push(e);
  const auto f1 = q.next_frame();  // Ctrl and P down together: the shortcut sees both
  ASSERT_EQ(f1.size(), 2u);
  EXPECT_EQ(f1[1].key, GLFW_KEY_P);
  const auto f2 = q.next_frame();  // P and Ctrl up, Tab down
  ASSERT_EQ(f2.size(), 3u);
  EXPECT_EQ(f2[2].key, GLFW_KEY_TAB);
  const auto f3 = q.next_frame();  // Tab up, Space down
  ASSERT_EQ(f3.size(), 2u);
  const auto f4 = q.next_frame();  // Space up
  ASSERT_EQ(f4.size(), 1u);
  EXPECT_EQ(f4[0].action, GLFW_RELEASE);
  int presses = 0;
  for (const auto& f : {f1, f2, f3, f4})
    for (const InputEvent& e : f) presses += e.action == GLFW_PRESS;
  EXPECT_EQ(presses, 4);
}

// Ctrl let go before the Q of Ctrl+Q (as fast typing and `xdotool key ctrl+q` do):
// the frame where Q goes down still has Ctrl down, whether Ctrl came in an earlier
// frame or in the same one.
TEST(InputQueue, AModifierLetGoFirstStillModifiesTheKey) {
  const InputEvent ctrl_down = key(GLFW_KEY_LEFT_CONTROL, GLFW_PRESS),
                   ctrl_up = key(GLFW_KEY_LEFT_CONTROL, GLFW_RELEASE),
                   q_down = key(GLFW_KEY_Q, GLFW_PRESS), q_up = key(GLFW_KEY_Q, GLFW_RELEASE);
  InputQueue together;
  for (const auto& e : {ctrl_down, q_down, ctrl_up, q_up}) together.push(e);
  const auto f1 = together.next_frame();
  ASSERT_EQ(f1.size(), 2u);
  EXPECT_EQ(f1[0].key, GLFW_KEY_LEFT_CONTROL);
  EXPECT_EQ(f1[1].key, GLFW_KEY_Q);
  EXPECT_EQ(together.next_frame().size(), 2u);  // both up
  EXPECT_TRUE(together.empty());

  InputQueue apart;  // Ctrl went down a frame earlier
  apart.push(ctrl_down);
  ASSERT_EQ(apart.next_frame().size(), 1u);
  for (const auto& e : {q_down, ctrl_up, q_up}) apart.push(e);
  const auto f2 = apart.next_frame();
  ASSERT_EQ(f2.size(), 1u);  // Q down alone: Ctrl is still held in this frame
  EXPECT_EQ(f2[0].action, GLFW_PRESS);
  EXPECT_EQ(apart.next_frame().size(), 2u);
}

TEST(InputQueue, RepeatsAndCharactersNeverSplitAFrame) {
  InputQueue q;
  q.push(key(GLFW_KEY_A, GLFW_PRESS));
  q.push(chr('a'));
  q.push(key(GLFW_KEY_A, GLFW_REPEAT));
  q.push(chr('a'));
  q.push(key(GLFW_KEY_B, GLFW_PRESS));
  q.push(chr('b'));
  EXPECT_EQ(q.next_frame().size(), 6u);
}

TEST(InputQueue, AStuckQueueStaysBounded) {
  InputQueue q;
  for (std::size_t i = 0; i < InputQueue::kMaxEvents + 10; ++i)
    q.push(key(GLFW_KEY_A, i % 2 ? GLFW_RELEASE : GLFW_PRESS));
  EXPECT_EQ(q.size(), InputQueue::kMaxEvents);
  EXPECT_EQ(q.dropped(), 10u);
}

}  // namespace
}  // namespace periskin::app
