// OpenGL 4.5 core contexts: headless EGL (device platform first, for NVIDIA; then Mesa's surfaceless platform,
// for llvmpipe) and a GLFW window for the interactive viewer. Both make the context current on creation and load
// GL entry points through libepoxy.
#pragma once

#include <memory>
#include <string>

struct GLFWwindow;

namespace lucent {

struct ContextOptions {
  bool debug = true;  // a debug context with KHR_debug output (synchronous when `synchronousDebug`)
  bool synchronousDebug = false;
};

class HeadlessContext {
 public:
  explicit HeadlessContext(const ContextOptions& options = {});
  ~HeadlessContext();
  HeadlessContext(const HeadlessContext&) = delete;
  HeadlessContext& operator=(const HeadlessContext&) = delete;

  const std::string& platform() const { return platform_; }  // "EGL device" or "EGL surfaceless"
  const std::string& attempts() const { return log_; }       // why earlier platforms were not used

 private:
  struct State;
  std::unique_ptr<State> state_;
  std::string platform_;
  std::string log_;
};

class WindowContext {
 public:
  WindowContext(const std::string& title, int width, int height, const ContextOptions& options = {});
  ~WindowContext();
  WindowContext(const WindowContext&) = delete;
  WindowContext& operator=(const WindowContext&) = delete;

  GLFWwindow* window() const { return window_; }
  bool shouldClose() const;
  void swapBuffers();
  void framebufferSize(int& width, int& height) const;

 private:
  GLFWwindow* window_ = nullptr;
};

}  // namespace lucent
