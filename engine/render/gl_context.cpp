// The headless half of the GL contexts: EGL without any window system.
//
// [SECTION] Helpers     extension strings, EGL error names
// [SECTION] Display     one initialised EGL display, reference-counted
// [SECTION] Context     the GlContext on an EGL display, surfaceless
// [SECTION] Platforms   surfaceless Mesa first, then the device platform
#include "render/gl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "render/gl.h"

namespace periskin {

namespace {

// ---- [SECTION] Helpers ------------------------------------------------------------------------

bool has_extension(const char* list, std::string_view name) {
  if (!list) return false;
  std::string_view all(list);
  std::size_t pos = 0;
  while ((pos = all.find(name, pos)) != std::string_view::npos) {
    const bool starts = pos == 0 || all[pos - 1] == ' ';
    const std::size_t end = pos + name.size();
    const bool ends = end == all.size() || all[end] == ' ';
    if (starts && ends) return true;
    pos = end;
  }
  return false;
}

std::string egl_error_name(EGLint e) {
  switch (e) {
    case EGL_SUCCESS:
      return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED:
      return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
      return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
      return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
      return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
      return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
      return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY:
      return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
      return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER:
      return "EGL_BAD_PARAMETER";
    default:
      return "EGL error " + std::to_string(e);
  }
}

std::string last_egl_error() {
  return egl_error_name(eglGetError());
}

struct EglEntryPoints {
  PFNEGLGETPLATFORMDISPLAYEXTPROC get_platform_display = nullptr;
  PFNEGLQUERYDEVICESEXTPROC query_devices = nullptr;
  PFNEGLQUERYDEVICESTRINGEXTPROC query_device_string = nullptr;
};

EglEntryPoints load_entry_points() {
  EglEntryPoints p;
  p.get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  p.query_devices =
      reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  p.query_device_string = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(
      eglGetProcAddress("eglQueryDeviceStringEXT"));
  return p;
}

// ---- [SECTION] Display ------------------------------------------------------------------------
// eglGetPlatformDisplayEXT returns the same handle for the same native display,
// and eglTerminate would destroy every context on it, so displays are counted.
std::mutex g_display_mutex;
std::map<EGLDisplay, int> g_display_users;

void acquire_display(EGLDisplay d) {
  std::lock_guard lock(g_display_mutex);
  ++g_display_users[d];
}

void release_display(EGLDisplay d) {
  std::lock_guard lock(g_display_mutex);
  auto it = g_display_users.find(d);
  if (it == g_display_users.end()) return;
  if (--it->second == 0) {
    g_display_users.erase(it);
    eglTerminate(d);
  }
}

// ---- [SECTION] Context ------------------------------------------------------------------------
class EglContext : public GlContext {
 public:
  EglContext(EGLDisplay display, EGLContext context, std::string platform)
      : display_(display), context_(context), platform_(std::move(platform)) {
    make_current();
    renderer_ = gl::renderer_string();
    version_ = gl::version_string();
  }
  ~EglContext() override {
    if (eglGetCurrentContext() == context_)
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
    release_display(display_);
  }

  void make_current() override {
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
      throw Error("eglMakeCurrent failed on the " + platform_ + " platform: " + last_egl_error());
  }

  std::string description() const override {
    return "EGL " + platform_ + " (" + renderer_ + ", OpenGL " + version_ + ")";
  }

 private:
  EGLDisplay display_;
  EGLContext context_;
  std::string platform_;
  std::string renderer_, version_;
};

// Initialises `display` and creates a 3.3 core context that is made current
// without any surface. Returns nullptr and appends the reason to `why` on failure.
std::unique_ptr<GlContext> context_on(EGLDisplay display, const std::string& platform,
                                      std::string& why) {
  if (display == EGL_NO_DISPLAY) {
    why = "no display (" + last_egl_error() + ")";
    return nullptr;
  }
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display, &major, &minor)) {
    why = "eglInitialize failed (" + last_egl_error() + ")";
    return nullptr;
  }
  acquire_display(display);
  auto give_up = [&](const std::string& reason) -> std::unique_ptr<GlContext> {
    why = reason;
    release_display(display);
    return nullptr;
  };
  const char* extensions = eglQueryString(display, EGL_EXTENSIONS);
  if (!has_extension(extensions, "EGL_KHR_surfaceless_context"))
    return give_up("EGL " + std::to_string(major) + "." + std::to_string(minor) +
                   " display lacks EGL_KHR_surfaceless_context");
  if (!has_extension(extensions, "EGL_KHR_create_context") &&
      (major < 1 || (major == 1 && minor < 5)))
    return give_up("display lacks EGL_KHR_create_context (needed for a core profile)");
  if (!eglBindAPI(EGL_OPENGL_API))
    return give_up("eglBindAPI(EGL_OPENGL_API) failed: desktop GL unsupported");

  // A config is only needed to name the API; pbuffer-capable configs are the
  // ones every driver (NVIDIA's too) offers. No surface is ever created.
  const EGLint config_attribs[] = {EGL_SURFACE_TYPE,
                                   EGL_PBUFFER_BIT,
                                   EGL_RENDERABLE_TYPE,
                                   EGL_OPENGL_BIT,
                                   EGL_RED_SIZE,
                                   8,
                                   EGL_GREEN_SIZE,
                                   8,
                                   EGL_BLUE_SIZE,
                                   8,
                                   EGL_NONE};
  EGLConfig config = nullptr;
  EGLint num_configs = 0;
  if (!eglChooseConfig(display, config_attribs, &config, 1, &num_configs) || num_configs < 1) {
    if (has_extension(extensions, "EGL_KHR_no_config_context"))
      config = EGL_NO_CONFIG_KHR;
    else
      return give_up("no EGL config with OpenGL and 8-bit RGB");
  }
  const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                    3,
                                    EGL_CONTEXT_MINOR_VERSION,
                                    3,
                                    EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                    EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                    EGL_NONE};
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attribs);
  if (context == EGL_NO_CONTEXT)
    return give_up("eglCreateContext(OpenGL 3.3 core) failed (" + last_egl_error() + ")");
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
    const std::string e = last_egl_error();
    eglDestroyContext(display, context);
    return give_up("surfaceless eglMakeCurrent failed (" + e + ")");
  }
  // The display reference now belongs to the context object.
  return std::make_unique<EglContext>(display, context, platform);
}

// ---- [SECTION] Platforms ----------------------------------------------------------------------
std::unique_ptr<GlContext> try_surfaceless(const EglEntryPoints& egl, const char* client_ext,
                                           std::vector<std::string>& tried) {
  const std::string name = "surfaceless Mesa platform (EGL_MESA_platform_surfaceless)";
  if (!has_extension(client_ext, "EGL_MESA_platform_surfaceless")) {
    tried.push_back(name + ": extension not offered by libEGL");
    return nullptr;
  }
  std::string why;
  EGLDisplay d =
      egl.get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (auto c = context_on(d, "surfaceless", why)) return c;
  tried.push_back(name + ": " + why);
  return nullptr;
}

std::unique_ptr<GlContext> try_devices(const EglEntryPoints& egl, const char* client_ext,
                                       std::vector<std::string>& tried) {
  const std::string name = "EGL device platform (EGL_EXT_platform_device)";
  if (!has_extension(client_ext, "EGL_EXT_platform_device") || !egl.query_devices) {
    tried.push_back(name + ": extension not offered by libEGL");
    return nullptr;
  }
  EGLint count = 0;
  if (!egl.query_devices(0, nullptr, &count) || count <= 0) {
    tried.push_back(name + ": eglQueryDevicesEXT found no device");
    return nullptr;
  }
  std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
  egl.query_devices(count, devices.data(), &count);
  for (EGLint i = 0; i < count; ++i) {
    std::string label = "device " + std::to_string(i);
    if (egl.query_device_string) {
      const char* dev_ext = egl.query_device_string(devices[i], EGL_EXTENSIONS);
      if (has_extension(dev_ext, "EGL_EXT_device_drm")) {
        if (const char* file = egl.query_device_string(devices[i], EGL_DRM_DEVICE_FILE_EXT)) {
          label += ' ';
          label += file;
        }
      } else if (has_extension(dev_ext, "EGL_MESA_device_software")) {
        label += " (software)";
      }
    }
    std::string why;
    EGLDisplay d = egl.get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
    if (auto c = context_on(d, label, why)) return c;
    tried.push_back(name + ", " + label + ": " + why);
  }
  return nullptr;
}

}  // namespace

std::unique_ptr<GlContext> create_headless_context() {
  std::vector<std::string> tried;
  const char* client_ext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  const EglEntryPoints egl = load_entry_points();
  if (!client_ext || !egl.get_platform_display) {
    throw Error(
        "no headless OpenGL: libEGL lacks client extensions / eglGetPlatformDisplayEXT "
        "(EGL_EXT_platform_base); install Mesa's EGL (libegl-mesa0)");
  }
  // PERISKIN_EGL_PLATFORM=device tries the GPU devices first (e.g. an NVIDIA
  // card next to Mesa); the default is surfaceless first, as llvmpipe is what
  // gives deterministic screenshots.
  const char* order = std::getenv("PERISKIN_EGL_PLATFORM");
  const bool device_first = order && std::strcmp(order, "device") == 0;
  if (device_first) {
    if (auto c = try_devices(egl, client_ext, tried)) return c;
    if (auto c = try_surfaceless(egl, client_ext, tried)) return c;
  } else {
    if (auto c = try_surfaceless(egl, client_ext, tried)) return c;
    if (auto c = try_devices(egl, client_ext, tried)) return c;
  }
  std::string message = "could not create a headless OpenGL 3.3 core context; tried:";
  for (const auto& t : tried) message += "\n  " + t;
  throw Error(message);
}

}  // namespace periskin
