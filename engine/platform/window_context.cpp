#include <epoxy/gl.h>
// epoxy before GLFW: GLFW must not include the system GL header.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "core/error.h"
#include "gl/debug.h"
#include "platform/gl_context.h"

namespace lucent {

WindowContext::WindowContext(const std::string& title, int width, int height, const ContextOptions& options) {
  if (!glfwInit()) fail("GLFW: cannot initialize (is there a display? set DISPLAY or use `lucent render`)");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, options.debug ? GLFW_TRUE : GLFW_FALSE);
  glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window_) {
    glfwTerminate();
    fail("GLFW: cannot create a window with an OpenGL 4.5 core context");
  }
  glfwMakeContextCurrent(window_);
  if (options.debug) installDebugCallback(options.synchronousDebug);
}

WindowContext::~WindowContext() {
  if (window_) glfwDestroyWindow(window_);
  glfwTerminate();
}

bool WindowContext::shouldClose() const { return glfwWindowShouldClose(window_); }

void WindowContext::swapBuffers() { glfwSwapBuffers(window_); }

void WindowContext::framebufferSize(int& width, int& height) const { glfwGetFramebufferSize(window_, &width, &height); }

}  // namespace lucent
