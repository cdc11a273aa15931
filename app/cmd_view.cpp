// lucent view: the scene in a window through the same renderer and settings as `lucent render`, with a Dear ImGui
// panel that edits every setting, shows per-pass GPU times and memory, loads scenes and saves settings and images.
// Scripted runs (--frames, --screenshot, --script) let tests drive it without a person.
#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <fmt/format.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli.h"
#include "core/error.h"
#include "core/file.h"
#include "gl/debug.h"
#include "gl/resources.h"
#include "platform/gl_context.h"
#include "render/animation_player.h"
#include "render/renderer.h"
#include "scene/gltf_loader.h"
#include "scene/image_io.h"
#include "ui/camera_controller.h"
#include "ui/performance_panel.h"
#include "ui/settings_panel.h"

namespace lucent::app {
namespace {

const char* kViewHelp = R"(usage: lucent view [SCENE] [OPTIONS]

Opens a window on SCENE (.gltf/.glb; the built-in Cornell box when omitted) with a panel for every setting.
Drop a .gltf/.glb on the window to load it; a file that fails to load leaves the current scene and shows why.

Controls: right mouse drag looks (fly) or rotates (orbit), WASD/QE move, mouse wheel changes speed (fly) or
distance (orbit), F frames the whole scene (as a file without a camera starts), Tab toggles the panel, F12 writes a
screenshot, Space plays or pauses the scene's animation (the panel picks which, its time and speed).

options:
  --width W --height H   window size in screen coordinates (default 1280x720)
  --camera N             start from the scene's N-th camera
  --preset NAME          fast, balanced (the defaults) or accurate (as `lucent render --preset`)
  --settings FILE        settings JSON (the same file `lucent render --settings` reads)
  --set KEY=VALUE        change one setting (repeatable)
  --frames N             close after N frames (and, when the bounce light has not converged by then, once it has)
  --environment FILE     an equirectangular HDR image (.exr, .hdr) of the light around the scene (as `lucent
                         render --environment`)
  --sky                  the clear sky of the file's own sun as the environment (as `lucent render --sky`)
  --screenshot FILE      write the last frame (window with panel) to FILE (.png; .exr writes the HDR scene) and
                         FILE.json with the panel's rectangle
  --script FILE          commands by frame, one per line: `FRAME COMMAND ARGS`, with COMMAND one of
                         set KEY=VALUE | move RIGHT UP FORWARD | turn YAW PITCH (degrees) | fly | orbit |
                         camera N (-1: free camera) | frame | panel show|hide | load PATH | drop PATH |
                         save-settings PATH | load-settings PATH | screenshot PATH | play | pause |
                         time SECONDS (pauses there) | animation N | quit
  --no-vsync             do not wait for the display
)";

struct ScriptCommand {
  int frame;
  std::string command, arguments;
};

std::vector<ScriptCommand> readScript(const std::string& path) {
  std::vector<ScriptCommand> commands;
  std::istringstream lines(readFile(path));
  std::string line;
  int number = 0;
  while (std::getline(lines, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    ScriptCommand c;
    if (!(words >> c.frame >> c.command)) fail("{}:{}: expected FRAME COMMAND [ARGS]", path, number);
    std::getline(words, c.arguments);
    c.arguments.erase(0, c.arguments.find_first_not_of(' '));
    commands.push_back(c);
  }
  return commands;
}

class Viewer {
 public:
  Viewer(Scene scene, Settings settings, int camera, WindowContext& window) : window_(window), settings_(settings) {
    adopt(std::make_unique<Scene>(std::move(scene)));
    if (camera >= 0) {
      cameraIndex_ = camera;
      controller_.fromView(sceneCamera(*scene_, camera, 1.0f), sceneRadius());
    }
  }

  void adopt(std::unique_ptr<Scene> scene) {
    renderer_.reset();
    scene_ = std::move(scene);
    renderer_ = std::make_unique<Renderer>(*scene_, settings_);
    // Start where `lucent render` looks: the scene's first camera, else the framing camera.
    adoptCamera();
    cameraIndex_ = scene_->cameraNodes.empty() ? -1 : 0;
    statistics_ = {scene_->triangleCount(), scene_->materials.size(), scene_->lightNodes.size(),
                   scene_->cameraNodes.size(), -1};
    voxelsCounted_ = false;
    scenePath_ = scene_->source;
    player_ = std::make_unique<AnimationPlayer>(*scene_);
  }

  void drawAnimationPanel() {
    AnimationPlayer& p = *player_;
    if (!p.hasAnimations() || !ImGui::CollapsingHeader("Animation", ImGuiTreeNodeFlags_DefaultOpen)) return;
    if (ImGui::BeginCombo("animation", p.current().name.c_str())) {
      for (size_t i = 0; i < scene_->animations.size(); ++i)
        if (ImGui::Selectable(fmt::format("{}: {}", i, scene_->animations[i].name).c_str(),
                              p.animation == static_cast<int>(i)))
          p.select(static_cast<int>(i));
      ImGui::EndCombo();
    }
    ImGui::Checkbox("play", &p.playing);
    ImGui::SameLine();
    ImGui::SliderFloat("time (s)", &p.time, p.current().start, p.current().end, "%.3f");
    ImGui::SliderFloat("speed", &p.speed, 0.0f, 4.0f, "%.2fx");
  }

  // Loads a scene file; on failure keeps the current scene and shows the error.
  void load(const std::string& path) {
    try {
      // The map given with --environment lights every scene dropped after it.
      GltfOptions options;
      options.defaultSun = !scene_->environment.present();
      auto next = std::make_unique<Scene>(loadGltf(path, options));
      next->environment = scene_->environment;
      adopt(std::move(next));
      status_ = "loaded " + path;
      error_.clear();
    } catch (const Error& e) {
      error_ = e.what();
      status_.clear();
    }
    std::printf("viewer: %s\n", error_.empty() ? status_.c_str() : ("error: " + error_).c_str());
  }

  void applyCommand(const ScriptCommand& c) {
    std::printf("viewer: frame %d: %s %s\n", frame_, c.command.c_str(), c.arguments.c_str());
    std::istringstream args(c.arguments);
    if (c.command == "set") {
      try {
        applySetting(settings_, c.arguments, "script");
      } catch (const Error& e) {
        error_ = e.what();
      }
    } else if (c.command == "move") {
      glm::vec3 d(0.0f);
      args >> d.x >> d.y >> d.z;
      cameraIndex_ = -1;
      controller_.move(d);
    } else if (c.command == "turn") {
      float yaw = 0, pitch = 0;
      args >> yaw >> pitch;
      cameraIndex_ = -1;
      controller_.turn(glm::radians(yaw), glm::radians(pitch));
    } else if (c.command == "fly" || c.command == "orbit") {
      controller_.mode = c.command == "fly" ? CameraController::Mode::fly : CameraController::Mode::orbit;
    } else if (c.command == "camera") {
      args >> cameraIndex_;
    } else if (c.command == "frame") {
      frameScene();
    } else if (c.command == "panel") {
      showPanel_ = c.arguments != "hide";
    } else if (c.command == "load" || c.command == "drop") {
      load(c.arguments);
    } else if (c.command == "save-settings") {
      saveSettings(c.arguments);
    } else if (c.command == "load-settings") {
      loadSettings(c.arguments);
    } else if (c.command == "time") {
      args >> player_->time;
      player_->playing = false;
    } else if (c.command == "animation") {
      int index = -1;
      args >> index;
      if (index < 0 || static_cast<size_t>(index) >= scene_->animations.size())
        error_ = fmt::format("script: the scene has {} animation(s)", scene_->animations.size());
      else
        player_->select(index);
    } else if (c.command == "play" || c.command == "pause") {
      player_->playing = c.command == "play" && player_->hasAnimations();
    } else if (c.command == "screenshot") {
      pendingScreenshot_ = c.arguments;
    } else if (c.command == "quit") {
      quit_ = true;
    } else {
      error_ = "script: unknown command '" + c.command + "'";
    }
  }

  void saveSettings(const std::string& path) {
    try {
      writeFile(path, settingsToJson(settings_));
      status_ = "saved " + path;
    } catch (const Error& e) {
      error_ = e.what();
    }
  }

  void loadSettings(const std::string& path) {
    Settings loaded;
    try {
      loadSettingsFile(loaded, path);
      settings_ = loaded;
      status_ = "loaded " + path;
    } catch (const Error& e) {
      error_ = e.what();
    }
  }

  int run(int frames, const std::string& screenshot, const std::vector<ScriptCommand>& script, bool vsync) {
    glfwSwapInterval(vsync ? 1 : 0);
    blitSource_ = gl::Framebuffer("viewer blit source");
    auto last = std::chrono::steady_clock::now();
    // A scripted run (--frames N) also waits, past frame N, for the bounce light to converge (voxel.feedback), so its
    // last frame and screenshot show what `lucent render` writes; at most 1000 frames more.
    int frameCount = frames;
    for (frame_ = 0; !window_.shouldClose() && !quit_ && (frames == 0 || frame_ < frameCount); ++frame_) {
      if (frames > 0 && frame_ == frameCount - 1 && !renderer_->settled() && frameCount < frames + 1000) ++frameCount;
      glfwPollEvents();
      for (const ScriptCommand& c : script)
        if (c.frame == frame_) applyCommand(c);
      for (const std::string& path : droppedFiles_) load(path);
      droppedFiles_.clear();
      auto now = std::chrono::steady_clock::now();
      double seconds = std::chrono::duration<double>(now - last).count();
      last = now;
      cpuFrameMs_ = cpuFrameMs_ * 0.9 + seconds * 1e3 * 0.1;

      int width = 0, height = 0;
      window_.framebufferSize(width, height);
      if (width <= 0 || height <= 0) continue;  // minimized
      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      handleInput(static_cast<float>(seconds));
      if (showPanel_) drawPanel(width, height);
      // A scripted run's last frames hold the pose still, so the bounce light can settle for its screenshot.
      if (frames > 0 && frame_ >= frames - 1) player_->playing = false;
      player_->advance(seconds);
      player_->apply(*renderer_);
      ImGui::Render();

      renderer_->setSettings(settings_);
      float aspect = static_cast<float>(width) / static_cast<float>(height);
      CameraView view = cameraIndex_ >= 0 && cameraIndex_ < static_cast<int>(scene_->cameraNodes.size())
                            ? sceneCamera(*scene_, cameraIndex_, aspect)
                            : controller_.view(aspect);
      try {
        renderer_->render(view, width, height);
      } catch (const Error& e) {  // e.g. a setting this GL cannot do: show it and go back to the last good settings
        error_ = e.what();
        settings_ = renderer_->settings();
        continue;
      }
      if (!voxelsCounted_) countVoxels();
      glNamedFramebufferTexture(blitSource_.get(), GL_COLOR_ATTACHMENT0, renderer_->ldrTexture(), 0);
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      glBlitNamedFramebuffer(blitSource_.get(), 0, 0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT,
                             GL_NEAREST);
      glViewport(0, 0, width, height);
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      bool lastFrame = frames > 0 && frame_ == frameCount - 1;
      if (!pendingScreenshot_.empty()) writeScreenshot(pendingScreenshot_, width, height), pendingScreenshot_.clear();
      if (lastFrame && !screenshot.empty()) writeScreenshot(screenshot, width, height);
      window_.swapBuffers();
    }
    return glErrorCount() > 0 ? 1 : 0;
  }

  void onDrop(int count, const char** paths) {
    for (int i = 0; i < count; ++i) droppedFiles_.emplace_back(paths[i]);
  }
  void onScroll(double y) {
    if (ImGui::GetIO().WantCaptureMouse) return;
    if (controller_.mode == CameraController::Mode::fly)
      controller_.speed *= static_cast<float>(std::pow(1.2, y));
    else
      controller_.move({0, 0, static_cast<float>(y) * 0.1f * glm::length(controller_.position - controller_.target)});
  }

 private:
  float sceneRadius() const { return scene_->bounds.empty() ? 1.0f : 0.5f * glm::length(scene_->bounds.extent()); }

  bool pressed(int key) {  // true on the frame the key goes down
    bool down = glfwGetKey(window_.window(), key) == GLFW_PRESS;
    bool was = keysDown_[key];
    keysDown_[key] = down;
    return down && !was;
  }

  void handleInput(float seconds) {
    ImGuiIO& io = ImGui::GetIO();
    GLFWwindow* w = window_.window();
    if (!io.WantCaptureKeyboard) {
      if (pressed(GLFW_KEY_TAB)) showPanel_ = !showPanel_;
      if (pressed(GLFW_KEY_F12)) pendingScreenshot_ = fmt::format("lucent_{}.png", frame_);
      if (pressed(GLFW_KEY_F)) frameScene();
      if (pressed(GLFW_KEY_SPACE) && player_->hasAnimations()) player_->playing = !player_->playing;
      glm::vec3 d(0.0f);
      if (glfwGetKey(w, GLFW_KEY_W)) d.z += 1;
      if (glfwGetKey(w, GLFW_KEY_S)) d.z -= 1;
      if (glfwGetKey(w, GLFW_KEY_D)) d.x += 1;
      if (glfwGetKey(w, GLFW_KEY_A)) d.x -= 1;
      if (glfwGetKey(w, GLFW_KEY_E)) d.y += 1;
      if (glfwGetKey(w, GLFW_KEY_Q)) d.y -= 1;
      if (d != glm::vec3(0.0f)) {
        cameraIndex_ = -1;
        controller_.move(d * controller_.speed * seconds);
      }
    }
    if (!io.WantCaptureMouse && ImGui::IsMouseDragging(ImGuiMouseButton_Right, 0.0f)) {
      ImVec2 delta = io.MouseDelta;
      cameraIndex_ = -1;
      controller_.turn(-delta.x * 0.004f, -delta.y * 0.004f);
    }
  }

  void drawPanel(int width, int height) {
    float scale = ImGui::GetIO().FontGlobalScale;
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(std::min(380.0f * scale, static_cast<float>(width)), static_cast<float>(height)));
    ImGui::Begin("Lucent", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
    if (!error_.empty()) ImGui::TextColored(ImVec4(1, 0.35f, 0.3f, 1), "%s", error_.c_str());
    if (!status_.empty()) ImGui::TextDisabled("%s", status_.c_str());
    if (ImGui::CollapsingHeader("Scene", ImGuiTreeNodeFlags_DefaultOpen)) {
      ImGui::InputText("path", &scenePath_);
      ImGui::SameLine();
      if (ImGui::Button("load")) load(scenePath_);
      int camera = cameraIndex_;
      std::string preview = camera < 0 ? "free camera" : fmt::format("camera {}", camera);
      if (ImGui::BeginCombo("camera", preview.c_str())) {
        if (ImGui::Selectable("free camera", camera < 0)) cameraIndex_ = -1;
        for (size_t i = 0; i < scene_->cameraNodes.size(); ++i) {
          const Node& node = scene_->nodes[static_cast<size_t>(scene_->cameraNodes[i])];
          if (ImGui::Selectable(fmt::format("{}: {}", i, node.name).c_str(), camera == static_cast<int>(i))) {
            cameraIndex_ = static_cast<int>(i);
            controller_.fromView(sceneCamera(*scene_, cameraIndex_, 1.0f), sceneRadius());
          }
        }
        ImGui::EndCombo();
      }
      int mode = controller_.mode == CameraController::Mode::fly ? 0 : 1;
      if (ImGui::Combo("mode", &mode, "fly\0orbit\0"))
        controller_.mode = mode == 0 ? CameraController::Mode::fly : CameraController::Mode::orbit;
      ImGui::SameLine();
      if (ImGui::Button("reset view")) adoptCamera();
      ImGui::SameLine();
      if (ImGui::Button("frame scene (F)")) frameScene();
      if (ImGui::Checkbox("vsync", &vsync_)) glfwSwapInterval(vsync_ ? 1 : 0);
    }
    drawAnimationPanel();
    if (settings_.render.debugView == DebugView::lightCount) drawLightCountLegend();
    if (ImGui::CollapsingHeader("Settings", ImGuiTreeNodeFlags_DefaultOpen)) drawSettingsPanel(settings_, error_);
    if (ImGui::CollapsingHeader("Files")) {
      ImGui::InputText("settings file", &settingsPath_);
      if (ImGui::Button("save settings")) saveSettings(settingsPath_);
      ImGui::SameLine();
      if (ImGui::Button("load settings")) loadSettings(settingsPath_);
      ImGui::InputText("screenshot", &screenshotPath_);
      if (ImGui::Button("take screenshot")) pendingScreenshot_ = screenshotPath_;
    }
    if (ImGui::CollapsingHeader("Performance", ImGuiTreeNodeFlags_DefaultOpen)) {
      if (ImGui::Button("count voxels")) voxelsCounted_ = false;
      drawPerformancePanel(renderer_->timers(), renderer_->memory(), statistics_, cpuFrameMs_);
    }
    ImVec2 pos = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
    ImGui::End();
    ImVec2 framebufferScale = ImGui::GetIO().DisplayFramebufferScale;
    panelRect_ = {pos.x * framebufferScale.x, pos.y * framebufferScale.y, size.x * framebufferScale.x,
                  size.y * framebufferScale.y};
  }

  // Legend of the light-count heat map: the same ramp as glsl/passes/lighting.comp, 0 to one round's capacity.
  void drawLightCountLegend() {
    ImGui::Text(settings_.lights.culling == LightCulling::clustered ? "lights per cluster" : "lights per tile");
    ImDrawList* draw = ImGui::GetWindowDrawList();
    ImVec2 origin = ImGui::GetCursorScreenPos();
    float width = ImGui::GetContentRegionAvail().x, height = 14.0f;
    const int steps = 48;
    for (int i = 0; i < steps; ++i) {
      float t = (static_cast<float>(i) + 0.5f) / steps;
      float r = std::clamp(2.0f * t - 0.5f, 0.0f, 1.0f),
            g = std::clamp(1.0f - std::abs(2.0f * t - 1.0f) * 1.5f, 0.0f, 1.0f),
            b = std::clamp(1.0f - 2.0f * t + 0.5f, 0.0f, 1.0f);
      float x0 = origin.x + width * static_cast<float>(i) / steps,
            x1 = origin.x + width * static_cast<float>(i + 1) / steps;
      draw->AddRectFilled(ImVec2(x0, origin.y), ImVec2(x1, origin.y + height), ImGui::GetColorU32(ImVec4(r, g, b, 1)));
    }
    ImGui::Dummy(ImVec2(width, height));
    int capacity = settings_.lights.tileCapacity;
    ImGui::Text("0%*d%*d", static_cast<int>(width / ImGui::CalcTextSize("0").x / 2), capacity / 2,
                static_cast<int>(width / ImGui::CalcTextSize("0").x / 2) - 2, capacity);
    ImGui::TextDisabled("black: none; white: more than %d (tiled deferred: several culling rounds)", capacity);
  }

  // The free camera frames the whole scene as a file without a camera starts (framingCamera).
  void frameScene() {
    cameraIndex_ = -1;
    controller_.fromView(framingCamera(*scene_, 1.0f), sceneRadius());
    controller_.yfov = kFramingYfov;
  }

  // The free camera takes over the first scene camera's pose and field of view (or the framing camera's).
  void adoptCamera() {
    cameraIndex_ = -1;
    bool hasCamera = !scene_->cameraNodes.empty();
    controller_.fromView(sceneCamera(*scene_, hasCamera ? 0 : -1, 1.0f), sceneRadius());
    if (hasCamera) {
      const Camera& c =
          scene_->cameras[static_cast<size_t>(scene_->nodes[static_cast<size_t>(scene_->cameraNodes[0])].camera)];
      if (c.perspective) controller_.yfov = c.yfov, controller_.znear = c.znear;
    }
  }

  void countVoxels() {
    voxelsCounted_ = true;
    VoxelVolume* v = renderer_->voxels();
    if (!v) return;
    std::vector<uint32_t> data(static_cast<size_t>(v->resolution) * v->resolution * v->resolution);
    glGetTextureImage(renderer_->resources().texture(Res::voxelAlbedo).get(), 0, GL_RED_INTEGER, GL_UNSIGNED_INT,
                      static_cast<GLsizei>(data.size() * 4), data.data());
    statistics_.voxelsOccupied = std::count_if(data.begin(), data.end(), [](uint32_t x) { return (x >> 24) != 0; });
  }

  void writeScreenshot(const std::string& path, int width, int height) {
    try {
      if (std::filesystem::path(path).extension() == ".exr") {
        writeExr(path, renderer_->readHdr());
      } else {
        ImageRGBA8 image{width, height, std::vector<uint8_t>(static_cast<size_t>(width) * height * 4)};
        std::vector<uint8_t> raw(image.pixels.size());
        glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
        glReadBuffer(GL_BACK);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, raw.data());
        size_t row = static_cast<size_t>(width) * 4;
        for (int y = 0; y < height; ++y)
          std::copy_n(&raw[static_cast<size_t>(height - 1 - y) * row], row,
                      &image.pixels[static_cast<size_t>(y) * row]);
        for (size_t i = 3; i < image.pixels.size(); i += 4) image.pixels[i] = 255;
        writePng(path, image);
      }
      nlohmann::json info = {{"width", width},
                             {"height", height},
                             {"panelVisible", showPanel_},
                             {"panel", {panelRect_[0], panelRect_[1], panelRect_[2], panelRect_[3]}}};
      writeFile(path + ".json", info.dump(2) + "\n");
      std::printf("viewer: wrote %s\n", path.c_str());
      status_ = "wrote " + path;
    } catch (const Error& e) {
      error_ = e.what();
    }
  }

  WindowContext& window_;
  Settings settings_;
  std::unique_ptr<Scene> scene_;
  std::unique_ptr<Renderer> renderer_;
  CameraController controller_;
  int cameraIndex_ = -1;
  int frame_ = 0;
  std::unique_ptr<AnimationPlayer> player_;  // the scene's animation (none: it does nothing)
  bool showPanel_ = true, quit_ = false, vsync_ = true, voxelsCounted_ = false;
  std::string error_, status_, scenePath_, settingsPath_ = "lucent_settings.json", screenshotPath_ = "lucent.png";
  std::string pendingScreenshot_;
  std::vector<std::string> droppedFiles_;
  SceneStatistics statistics_;
  double cpuFrameMs_ = 0;
  std::array<float, 4> panelRect_{0, 0, 0, 0};  // x, y (top-left origin), width, height in framebuffer pixels
  gl::Framebuffer blitSource_;
  std::map<int, bool> keysDown_;
};

Viewer* activeViewer = nullptr;

}  // namespace

int runView(int argc, char** argv) {
  Args args(argc, argv, 2);
  if (args.flag("--help") || args.flag("-h")) {
    std::fputs(kViewHelp, stdout);
    return 0;
  }
  Settings settings = settingsFromArgs(args);
  int camera = args.intValue("--camera", 0, 1 << 20).value_or(-1);
  int frames = args.intValue("--frames", 1, 1 << 30).value_or(0);
  int width = args.intValue("--width", 64, 16384).value_or(1280);
  int height = args.intValue("--height", 64, 16384).value_or(720);
  std::string screenshot = args.value("--screenshot").value_or("");
  std::vector<ScriptCommand> script;
  if (auto path = args.value("--script")) script = readScript(*path);
  bool vsync = !args.flag("--no-vsync");
  std::optional<std::string> environment = args.value("--environment");
  bool sky = args.flag("--sky");
  Scene scene = sceneFromArgs(args.positional(), environment, sky);
  WindowContext window("lucent — " + scene.name, width, height, ContextOptions{true, true});

  Viewer viewer(std::move(scene), settings, camera, window);
  activeViewer = &viewer;
  // Our callbacks first: ImGui's GLFW backend chains to callbacks installed before it.
  glfwSetDropCallback(window.window(),
                      [](GLFWwindow*, int count, const char** paths) { activeViewer->onDrop(count, paths); });
  glfwSetScrollCallback(window.window(), [](GLFWwindow*, double, double y) { activeViewer->onScroll(y); });
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini beside the user's files
  float xscale = 1.0f, yscale = 1.0f;
  glfwGetWindowContentScale(window.window(), &xscale, &yscale);
  ImGui::GetIO().FontGlobalScale = std::max(xscale, 1.0f);
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(window.window(), true);
  ImGui_ImplOpenGL3_Init("#version 450 core");
  int status = viewer.run(frames, screenshot, script, vsync);
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  activeViewer = nullptr;
  return status;
}

}  // namespace lucent::app
