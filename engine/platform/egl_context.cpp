#include <epoxy/egl.h>
#include <epoxy/gl.h>
#include <fmt/format.h>

#include <iterator>
#include <vector>

#include "core/error.h"
#include "core/log.h"
#include "gl/debug.h"
#include "platform/gl_context.h"

namespace lucent {

struct HeadlessContext::State {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
};

namespace {

bool hasClientExtension(const char* name) { return epoxy_has_egl_extension(EGL_NO_DISPLAY, name); }

// Initializes `display` and creates a 4.5 core context on it; returns EGL_NO_CONTEXT (and terminates the
// display) when this display cannot give one, with the reason appended to `log`.
EGLContext createContext(EGLDisplay display, const ContextOptions& options, std::string& log) {
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display, &major, &minor)) {
    log += fmt::format("eglInitialize failed (0x{:x}); ", eglGetError());
    return EGL_NO_CONTEXT;
  }
  if (!epoxy_has_egl_extension(display, "EGL_KHR_surfaceless_context")) {
    log += "no EGL_KHR_surfaceless_context; ";
    eglTerminate(display);
    return EGL_NO_CONTEXT;
  }
  if (!eglBindAPI(EGL_OPENGL_API)) {
    log += fmt::format("eglBindAPI(EGL_OPENGL_API) failed (0x{:x}); ", eglGetError());
    eglTerminate(display);
    return EGL_NO_CONTEXT;
  }
  const EGLint configAttributes[] = {EGL_SURFACE_TYPE, 0, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint configCount = 0;
  bool haveConfig = eglChooseConfig(display, configAttributes, &config, 1, &configCount) && configCount > 0;
  const EGLint contextAttributes[] = {
      EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5, EGL_CONTEXT_OPENGL_PROFILE_MASK,
      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_CONTEXT_OPENGL_DEBUG, options.debug ? EGL_TRUE : EGL_FALSE,
      // Lose the context on a GPU reset (e.g. a dispatch that ran past the
      // driver's limit), so glGetGraphicsResetStatus reports it instead of the
      // frame's timer queries returning garbage (EGL 1.5).
      EGL_CONTEXT_OPENGL_RESET_NOTIFICATION_STRATEGY, EGL_LOSE_CONTEXT_ON_RESET, EGL_NONE};
  EGLConfig chosen = haveConfig ? config : EGL_NO_CONFIG_KHR;
  EGLContext context = eglCreateContext(display, chosen, EGL_NO_CONTEXT, contextAttributes);
  if (context == EGL_NO_CONTEXT) {  // a driver without reset notification: the same context without it
    const size_t withoutReset = std::size(contextAttributes) - 3;
    std::vector<EGLint> attributes(contextAttributes, contextAttributes + withoutReset);
    attributes.push_back(EGL_NONE);
    context = eglCreateContext(display, chosen, EGL_NO_CONTEXT, attributes.data());
  }
  if (context == EGL_NO_CONTEXT || !eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
    log += fmt::format("{} failed (0x{:x}, {} config); ",
                       context == EGL_NO_CONTEXT ? "eglCreateContext" : "eglMakeCurrent", eglGetError(),
                       haveConfig ? "with a" : "without a");
    if (context != EGL_NO_CONTEXT) eglDestroyContext(display, context);
    eglTerminate(display);
    return EGL_NO_CONTEXT;
  }
  return context;
}

}  // namespace

HeadlessContext::HeadlessContext(const ContextOptions& options) : state_(std::make_unique<State>()) {
  // 1. EGL device platform: one display per GPU, no window system. Mesa also lists a software device here, but
  //    its surfaceless platform is the documented path for llvmpipe, so only hardware devices are tried first.
  //    libglvnd advertises enumeration as part of EGL_EXT_device_base.
  bool enumeration = hasClientExtension("EGL_EXT_device_enumeration") || hasClientExtension("EGL_EXT_device_base");
  if (!enumeration)
    log_ += "device platform: no EGL_EXT_device_enumeration; ";
  else if (!hasClientExtension("EGL_EXT_platform_device"))
    log_ += "device platform: no EGL_EXT_platform_device; ";
  if (enumeration && hasClientExtension("EGL_EXT_platform_device")) {
    EGLint count = 0;
    eglQueryDevicesEXT(0, nullptr, &count);
    std::vector<EGLDeviceEXT> devices(static_cast<size_t>(count));
    if (count > 0) eglQueryDevicesEXT(count, devices.data(), &count);
    if (count == 0) log_ += "device platform: no devices; ";
    for (size_t i = 0; i < devices.size(); ++i) {
      EGLDeviceEXT device = devices[i];
      const char* extensions = eglQueryDeviceStringEXT(device, EGL_EXTENSIONS);
      if (extensions && std::string(extensions).find("EGL_MESA_device_software") != std::string::npos) {
        log_ += fmt::format("device {}: software, skipped; ", i);
        continue;
      }
      EGLDisplay display = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
      if (display == EGL_NO_DISPLAY) {
        log_ += fmt::format("device {}: no display (0x{:x}); ", i, eglGetError());
        continue;
      }
      std::string reason;
      EGLContext context = createContext(display, options, reason);
      if (context == EGL_NO_CONTEXT) log_ += fmt::format("device {}: {}", i, reason);
      if (context != EGL_NO_CONTEXT) {
        state_->display = display;
        state_->context = context;
        platform_ = "EGL device";
        break;
      }
    }
  }
  // 2. Mesa's surfaceless platform (llvmpipe on machines without a GPU).
  if (state_->context == EGL_NO_CONTEXT && hasClientExtension("EGL_MESA_platform_surfaceless")) {
    EGLDisplay display = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display != EGL_NO_DISPLAY) {
      std::string reason;
      EGLContext context = createContext(display, options, reason);
      if (context == EGL_NO_CONTEXT) log_ += "surfaceless: " + reason;
      if (context != EGL_NO_CONTEXT) {
        state_->display = display;
        state_->context = context;
        platform_ = "EGL surfaceless";
      }
    }
  }
  if (state_->context == EGL_NO_CONTEXT)
    fail("EGL: no OpenGL 4.5 core context from the EGL device platform or the surfaceless platform ({})", log_);
  if (options.debug) installDebugCallback(options.synchronousDebug);
}

HeadlessContext::~HeadlessContext() {
  if (state_->context != EGL_NO_CONTEXT) {
    eglMakeCurrent(state_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(state_->display, state_->context);
  }
  // The display is not terminated: Mesa and NVIDIA share displays per process, and terminating one while another
  // context of the process (a second test) uses it would pull it out from under that context.
}

}  // namespace lucent
