// lucent view: the scene in a window through the same renderer and settings as `lucent render`.
// (The full viewer with camera controls and the settings panel is issue 5; this draws the scene's camera.)
#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cstdio>

#include "cli.h"
#include "core/error.h"
#include "gl/resources.h"
#include "platform/gl_context.h"
#include "render/renderer.h"
#include "scene/image_io.h"

namespace lucent::app {

int runView(int argc, char** argv) {
  Args args(argc, argv, 2);
  if (args.flag("--help") || args.flag("-h")) {
    std::puts("usage: lucent view [SCENE] [--camera N] [--settings FILE] [--set KEY=VALUE] [--frames N]\n"
              "                   [--screenshot FILE.png]\n\n"
              "Opens a window on SCENE (default: the built-in Cornell box). --frames N closes it after N frames;\n"
              "--screenshot writes the last frame.");
    return 0;
  }
  Settings settings = settingsFromArgs(args);
  int camera = args.intValue("--camera", 0, 1 << 20).value_or(-1);
  int frames = args.intValue("--frames", 1, 1 << 30).value_or(0);
  auto screenshot = args.value("--screenshot");
  Scene scene = sceneFromArgs(args.positional());
  WindowContext window("lucent — " + scene.name, 1280, 720);
  Renderer renderer(scene, settings);
  gl::Framebuffer readback("view blit source");
  for (int frame = 0; !window.shouldClose() && (frames == 0 || frame < frames); ++frame) {
    glfwPollEvents();
    int width = 0, height = 0;
    window.framebufferSize(width, height);
    if (width <= 0 || height <= 0) continue;  // minimized
    renderer.render(sceneCamera(scene, camera, static_cast<float>(width) / static_cast<float>(height)), width, height);
    glNamedFramebufferTexture(readback.get(), GL_COLOR_ATTACHMENT0, renderer.ldrTexture(), 0);
    glBlitNamedFramebuffer(readback.get(), 0, 0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT,
                           GL_NEAREST);
    if (screenshot && frames > 0 && frame == frames - 1) writePng(*screenshot, renderer.readLdr());
    window.swapBuffers();
  }
  return 0;
}

}  // namespace lucent::app
