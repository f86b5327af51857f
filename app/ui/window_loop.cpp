#include "app/ui/window_loop.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <functional>

#include "app/ui/autosave.h"
#include "app/ui/eye_cameras.h"
#include "app/ui/frame.h"
#include "app/ui/open_file.h"
#include "app/ui/session_record.h"
#include "render/framebuffer.h"
#include "render/renderer.h"

namespace periskin::app {

// ---- [SECTION] Redraw policy -------------------------------------------------------------------

bool RedrawPolicy::should_draw(const Inputs& in) {
  if (in.input) settle_ = kSettleFrames;
  if (settle_ > 0) return true;
  if (!in.paused && !in.at_rest) return true;                                   // something moves
  if (in.status_until != status_shown_until_) return true;                      // a new message
  if (in.now >= in.status_until && last_drawn_ < in.status_until) return true;  // it ended
  return !in.paused && in.now - last_drawn_ >= kRestRefresh;  // the clock readouts
}

void RedrawPolicy::drawn(const Inputs& in) {
  if (settle_ > 0) --settle_;
  last_drawn_ = in.now;
  status_shown_until_ = in.status_until;
}

double RedrawPolicy::wait_seconds(const Inputs& in) const {
  if (in.input || settle_ > 0 || (!in.paused && !in.at_rest)) return 0;
  // Paused, the loop still wakes now and then (the autosave, a message to take down).
  double wait = in.paused ? kRestRefresh : kRestWake;
  if (in.status_until > in.now) wait = std::min(wait, in.status_until - in.now + 0.01);
  return std::max(wait, 0.0);
}

// ---- [SECTION] Window loop ---------------------------------------------------------------------

namespace {

using Clock = std::chrono::steady_clock;

// What GLFW's callbacks fill, reached through the window's user pointer.
struct CallbackTarget {
  InputQueue queue;
  bool input = false;  // anything arrived since the last frame
  std::vector<std::string> dropped;  // files dropped on the window since the last frame
};

CallbackTarget* target_of(GLFWwindow* w) {
  return static_cast<CallbackTarget*>(glfwGetWindowUserPointer(w));
}

void queue_key(GLFWwindow* w, int key, int scancode, int action, int mods) {
  if (CallbackTarget* t = target_of(w)) {
    InputEvent e;
    e.kind = InputEvent::Kind::Key;
    e.key = key;
    e.scancode = scancode;
    e.action = action;
    e.mods = mods;
    t->queue.push(e);
    t->input = true;
  }
}

void queue_char(GLFWwindow* w, unsigned codepoint) {
  if (CallbackTarget* t = target_of(w)) {
    InputEvent e;
    e.kind = InputEvent::Kind::Char;
    e.codepoint = codepoint;
    t->queue.push(e);
    t->input = true;
  }
}

void note_input(GLFWwindow* w) {
  if (CallbackTarget* t = target_of(w)) t->input = true;
}
void note_cursor(GLFWwindow* w, double, double) {
  note_input(w);
}
void note_button(GLFWwindow* w, int, int, int) {
  note_input(w);
}
void note_scroll(GLFWwindow* w, double, double) {
  note_input(w);
}
void note_focus(GLFWwindow* w, int) {
  note_input(w);
}
void note_enter(GLFWwindow* w, int) {
  note_input(w);
}
void note_size(GLFWwindow* w, int, int) {
  note_input(w);
}
void note_drop(GLFWwindow* w, int count, const char** paths) {
  if (CallbackTarget* t = target_of(w))
    for (int i = 0; i < count; ++i) t->dropped.emplace_back(paths[i]);
  note_input(w);
}

// Nothing moves and nothing is scheduled: no object, no shower to come, the joints as
// they were at the last check.
bool world_at_rest(const World& world, JointVector& last_joints) {
  const bool still = world.objects().empty() && !world.showers_pending() &&
                     !world.dragged_object() && world.joints() == last_joints;
  last_joints = world.joints();
  return still;
}

}  // namespace

struct WindowLoop::Impl {
  Window& window;
  WindowLoopOptions options;
  CallbackTarget callbacks;
  std::unique_ptr<Renderer> renderer;
  std::unique_ptr<RenderedEyes> eyes;  // the robot's, drawn with the window's renderer
  std::unique_ptr<Framebuffer> multisampled;  // high: the frame is drawn here, then resolved
  RedrawPolicy policy;
  Clock::time_point start = Clock::now(), last_step = start;
  bool stepped_once = false;
  JointVector last_joints = JointVector::Zero();
  double fps_time = 0;  // s of the frames counted for the fps readout
  int fps_frames = 0;
  double fps_cpu = 0;       // the process's CPU time (s) over the same frames
  double last_frame_cpu = 0;  // the process's CPU clock at the end of the last frame
  bool fps_continuous = false;  // the last iteration drew too (no rest in between)

  Impl(Window& w, const WindowLoopOptions& o) : window(w), options(o) {}
};

WindowLoop::WindowLoop(AppState& state, Window& window, const WindowLoopOptions& options)
    : impl_(std::make_unique<Impl>(window, options)), state_(state) {
  GLFWwindow* w = window.handle();
  glfwSetWindowUserPointer(w, &impl_->callbacks);
  // ImGui's GLFW half calls the callbacks it finds installed: these only note that
  // something happened (the loop then draws instead of resting).
  glfwSetMouseButtonCallback(w, note_button);
  glfwSetScrollCallback(w, note_scroll);
  glfwSetWindowFocusCallback(w, note_focus);
  glfwSetCursorEnterCallback(w, note_enter);
  ImGui_ImplGlfw_InitForOpenGL(w, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  // Keys and characters go to the queue instead of straight to ImGui (input_queue.h).
  glfwSetKeyCallback(w, queue_key);
  glfwSetCharCallback(w, queue_char);
  glfwSetCursorPosCallback(w, note_cursor);
  glfwSetFramebufferSizeCallback(w, note_size);
  glfwSetWindowRefreshCallback(w, note_input);
  glfwSetDropCallback(w, note_drop);

  window.make_current();
  impl_->renderer = std::make_unique<Renderer>();
  impl_->eyes = std::make_unique<RenderedEyes>(*impl_->renderer);
  state.ui.renderer = window.description();
  state.ui.software_gl = is_software_gl(state.ui.renderer);
  state.ui.quality.reset(options.quality, state.ui.software_gl);
  impl_->last_joints = state.world->joints();
}

WindowLoop::~WindowLoop() {
  impl_->window.make_current();
  if (state_.world && state_.world->eye_image_source() == impl_->eyes.get())
    state_.world->set_eye_image_source(nullptr);
  impl_->eyes.reset();
  impl_->multisampled.reset();
  impl_->renderer.reset();
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  GLFWwindow* w = impl_->window.handle();
  glfwSetKeyCallback(w, nullptr);
  glfwSetCharCallback(w, nullptr);
  glfwSetCursorPosCallback(w, nullptr);
  glfwSetFramebufferSizeCallback(w, nullptr);
  glfwSetWindowRefreshCallback(w, nullptr);
  glfwSetDropCallback(w, nullptr);
  glfwSetWindowUserPointer(w, nullptr);
}

double WindowLoop::now() const {
  return std::chrono::duration<double>(Clock::now() - impl_->start).count();
}

bool WindowLoop::iterate() {
  Impl& m = *impl_;
  AppState& state = state_;
  auto inputs = [&] {
    RedrawPolicy::Inputs in;
    in.input = m.callbacks.input || !m.callbacks.queue.empty();
    in.paused = state.stepper.paused();
    in.at_rest = !in.paused && world_at_rest(*state.world, m.last_joints);
    in.now = now();
    in.status_until = state.ui.status_until;
    return in;
  };
  if (m.options.scripted) {
    glfwPollEvents();
  } else {
    const double wait = state.ui.recording ? 0.0 : m.policy.wait_seconds(inputs());
    if (wait > 0) {
      glfwWaitEventsTimeout(wait);
      m.fps_continuous = false;
    } else {
      glfwPollEvents();
    }
  }
  // Files dropped on the window and File > Recent open between frames (open_file.h).
  for (const std::string& f : m.callbacks.dropped) open_file(state, f, now());
  m.callbacks.dropped.clear();
  if (state.open_request) {
    const std::string f = *state.open_request;
    state.open_request.reset();
    open_file(state, f, now());
  }
  const auto frame_start = Clock::now();
  // The World runs between frames at the stepper's speed, whatever the frame rate: it
  // may use up to half of each frame's wall time (at least 30 ms) before it gives up
  // keeping pace (the achieved speed then shows it). The first frame steps nothing.
  const double wall_dt =
      m.stepped_once ? std::chrono::duration<double>(frame_start - m.last_step).count() : 0.0;
  m.last_step = frame_start;
  m.stepped_once = true;
  // A stereo perception's eye pairs are rendered during the steps (a loaded scene brings a
  // new World, so the source is set every frame).
  state.world->set_eye_image_source(m.eyes.get());
  // A recorded session tallies what the eyes saw after each tick, as `periskin run` does.
  std::function<void()> tally;
  if (state.recorder)
    tally = [&] { state.recorder->eyes().after_tick(*state.world); };
  state.stepper.advance(*state.world, wall_dt, std::clamp(0.5 * wall_dt, 0.03, 0.2), tally);
  // On a robot, Periskin's outputs (pps_events_aggreg, skinGui) after each step.
  if (state.robot) state.robot->publish(*state.world);
  const double t = now();
  if (state.autosave && state.autosave->tick(*state.world, t))
    state.message("autosaved to " + state.autosave->file().string(), t, 2.0);

  int width = 0, height = 0;
  m.window.framebuffer_size(width, height);
  const RedrawPolicy::Inputs in = inputs();
  if (width <= 0 || height <= 0) {  // minimised: nothing to draw until it comes back
    glfwWaitEventsTimeout(0.25);
    m.fps_continuous = false;
    return false;
  }
  // A video under way needs every frame (the recorder keeps its own clock).
  if (!m.options.scripted && !state.ui.recording && !m.policy.should_draw(in)) {
    m.fps_continuous = false;
    return false;
  }
  m.callbacks.input = false;

  // This frame's keys: ImGui sees each change (input_queue.h).
  for (const InputEvent& e : m.callbacks.queue.next_frame()) {
    if (e.kind == InputEvent::Kind::Char) {
      ImGui_ImplGlfw_CharCallback(m.window.handle(), e.codepoint);
      continue;
    }
    ImGui_ImplGlfw_KeyCallback(m.window.handle(), e.key, e.scancode, e.action, e.mods);
    if (e.action == GLFW_PRESS) ++key_presses_[e.key];
  }
  ImGui_ImplGlfw_NewFrame();

  // High draws into a multisampled framebuffer resolved into the window (whose own
  // framebuffer has no samples, so that fast costs none); fast draws into the window.
  const RenderOptions options = state.render_options();
  const int samples = msaa_samples_for(options.quality);
  if (samples > 0) {
    if (!m.multisampled || m.multisampled->width() != width || m.multisampled->height() != height)
      m.multisampled = std::make_unique<Framebuffer>(width, height, samples);
    m.multisampled->bind();
  } else {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, width, height);
  }
  FrameSettings fs;
  fs.width = width;
  fs.height = height;
  fs.now = t;
  fs.ignore_mouse = m.options.scripted;  // no hover from a stray pointer
  if (after_scene)
    fs.after_scene = [&] {
      if (samples > 0) m.multisampled->resolve_into(0);
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      after_scene();
      if (samples > 0) m.multisampled->bind();
    };
  result_ = draw_frame(state, *m.renderer, fs);
  if (samples > 0) m.multisampled->resolve_into(0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (before_swap) before_swap();
  m.window.swap_buffers();
  m.policy.drawn(in);
  ++frames_;

  // The whole frame's time drives auto; the fps readout counts frames drawn one after
  // the other (a rest in between is no slow frame).
  const double frame_seconds = std::chrono::duration<double>(Clock::now() - frame_start).count();
  if (state.ui.quality.frame(frame_seconds))
    state.message("frames took over 33 ms: quality " + state.ui.quality.describe(), t, 4.0);
  PassTimes cpu_clock;
  cpu_clock.process_cpu = true;
  const double cpu_now = cpu_clock.clock_now();
  if (m.fps_continuous) {
    m.fps_time += wall_dt;
    m.fps_cpu += cpu_now - m.last_frame_cpu;
    if (++m.fps_frames >= 20) {
      state.ui.fps = m.fps_frames / std::max(m.fps_time, 1e-9);
      state.ui.frame_cpu_ms = 1e3 * m.fps_cpu / m.fps_frames;
      m.fps_time = 0;
      m.fps_cpu = 0;
      m.fps_frames = 0;
    }
  }
  m.last_frame_cpu = cpu_now;
  m.fps_continuous = true;
  return true;
}

Image WindowLoop::read_pixels() const {
  int width = 0, height = 0;
  impl_->window.framebuffer_size(width, height);
  Image img(width, height);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  std::vector<std::uint8_t> rows(img.rgba.size());
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
  const std::size_t stride = static_cast<std::size_t>(width) * 4;
  for (int y = 0; y < height; ++y)  // GL's first row is the bottom one
    std::copy_n(&rows[static_cast<std::size_t>(height - 1 - y) * stride], stride,
                &img.rgba[static_cast<std::size_t>(y) * stride]);
  return img;
}

}  // namespace periskin::app
