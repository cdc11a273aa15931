// The frame graph against what its declarations say: order by data, allocation and freeing, which passes run when
// (settings, inputs, fresh outputs, propagation, in-place rewrites), and the renderer's use of it (only what changed
// runs; a bad setting never reaches the passes).
#include <algorithm>
#include <functional>
#include <map>

#include "core/error.h"
#include "gpu_test.h"
#include "render/camera.h"
#include "render/frame_graph.h"
#include "render/gpu_scene.h"
#include "render/lights.h"
#include "render/renderer.h"
#include "scene/gltf_loader.h"

namespace lucent {
namespace {

class FrameGraphTest : public test::GpuTest {};

// A pass made of lambdas: what it declares and whether it is enabled, with a count of its runs.
struct TestPass final : Pass {
  std::string label;
  std::function<void(PassBuilder&, const Frame&)> declareFn;
  std::function<bool(const Frame&)> enabledFn = [](const Frame&) { return true; };
  int runs = 0;
  bool lastFull = false;
  const char* name() const override { return label.c_str(); }
  bool enabled(const Frame& frame) const override { return enabledFn(frame); }
  void declare(PassBuilder& b, const Frame& frame) const override { declareFn(b, frame); }
  void execute(Frame& frame) override {
    ++runs;
    lastFull = frame.fullRun;
  }
  std::vector<gl::ProgramDesc> programs() const override { return {}; }
};

struct Harness {
  test::SceneBuilder builder;
  Scene scene = builder.build();
  GpuScene gpuScene{scene};
  gl::GpuTimers timers;
  gpu::FrameUniforms uniforms{};
  ShadowViews shadows;
  Settings settings;
  FrameGraph graph;
  TestPass* add(const std::string& name, std::function<void(PassBuilder&, const Frame&)> declare) {
    auto pass = std::make_unique<TestPass>();
    pass->label = name;
    pass->declareFn = std::move(declare);
    TestPass* raw = pass.get();
    graph.add(std::move(pass));
    return raw;
  }
  std::vector<std::string> run(std::vector<Res> changed = {}, int width = 8) {
    Frame frame{settings, gpuScene, timers, graph.resources(), uniforms, width, 8, shadows};
    graph.run(frame, changed);
    return graph.ranLastFrame();
  }
};

using Names = std::vector<std::string>;

TEST_F(FrameGraphTest, PassesRunAfterThePassesThatWriteWhatTheyRead) {
  Harness h;
  // Registered in the wrong order: the graph puts each writer before its reader.
  h.add("tone map", [](PassBuilder& b, const Frame& f) {
    b.read(Res::hdr);
    b.create(Res::ldr, texture2D("ldr", GL_RGBA8, f.width, f.height));
  });
  h.add("lighting", [](PassBuilder& b, const Frame& f) {
    b.read(Res::depth);
    b.create(Res::hdr, texture2D("hdr", GL_RGBA16F, f.width, f.height));
  });
  h.add("depth", [](PassBuilder& b, const Frame& f) {
    b.read(Res::camera);
    b.create(Res::depth, texture2D("depth", GL_R32F, f.width, f.height));
  });
  EXPECT_EQ(h.run({Res::camera}), (Names{"depth", "lighting", "tone map"}));
}

TEST_F(FrameGraphTest, OnlyWhatChangedRunsAndWhatReadsIt) {
  Harness h;
  TestPass* shadow = h.add("shadow", [](PassBuilder& b, const Frame& f) {
    b.read(Res::lights);
    b.setting(f.settings.shadow.slopeBias);
    b.create(Res::shadowMaps, textureArray("maps", GL_DEPTH_COMPONENT32F, 16, 16, 1));
  });
  h.add("inject", [](PassBuilder& b, const Frame&) {
    b.read(Res::shadowMaps);
    b.create(Res::voxelRadiance, texture3D("radiance", GL_RGBA16F, 4));
  });
  h.add("screen", [](PassBuilder& b, const Frame& f) {
    b.read(Res::camera);
    b.read(Res::voxelRadiance);
    b.create(Res::hdr, texture2D("hdr", GL_RGBA16F, f.width, f.height));
  });
  EXPECT_EQ(h.run({Res::camera}), (Names{"shadow", "inject", "screen"}));  // new: everything
  EXPECT_TRUE(shadow->lastFull);
  EXPECT_EQ(h.run({Res::camera}), (Names{"screen"}));
  EXPECT_EQ(h.run({Res::lights}), (Names{"shadow", "inject", "screen"}));  // an input: its reader and what follows
  EXPECT_FALSE(shadow->lastFull);
  EXPECT_EQ(h.run(), (Names{}));
  h.settings.shadow.slopeBias = 3.0f;  // a setting the shadow pass declared
  EXPECT_EQ(h.run(), (Names{"shadow", "inject", "screen"}));
  EXPECT_TRUE(shadow->lastFull);
  h.settings.shadow.pcfRadius = 2.0f;  // a setting no pass declared
  EXPECT_EQ(h.run(), (Names{}));
  EXPECT_EQ(h.run({}, 16), (Names{"screen"}));  // a new size: only the pass whose target changed
  EXPECT_EQ(h.graph.resources().texture(Res::hdr).desc().width, 16);
}

TEST_F(FrameGraphTest, WhatNoEnabledPassCreatesIsFreed) {
  Harness h;
  bool gi = true;
  TestPass* cones = h.add("cones", [](PassBuilder& b, const Frame& f) {
    b.create(Res::indirectDiffuse, texture2D("indirect", GL_RGBA16F, f.width, f.height));
  });
  cones->enabledFn = [&](const Frame&) { return gi; };
  h.add("lighting", [&](PassBuilder& b, const Frame& f) {
    if (gi) b.read(Res::indirectDiffuse);
    b.create(Res::hdr, texture2D("hdr", GL_RGBA16F, f.width, f.height));
  });
  h.run();
  EXPECT_TRUE(h.graph.resources().has(Res::indirectDiffuse));
  size_t before = 0;
  for (const MemoryEntry& m : h.graph.memory()) before += m.bytes;
  EXPECT_EQ(before, 2u * 8 * 8 * 8);  // two RGBA16F 8x8 targets
  gi = false;
  EXPECT_EQ(h.run(), (Names{}));  // lighting's settings are code here: nothing it reads changed
  EXPECT_FALSE(h.graph.resources().has(Res::indirectDiffuse));
  gi = true;
  EXPECT_EQ(h.run(), (Names{"cones", "lighting"}));  // enabled again: it runs, and its reader after it
}

TEST_F(FrameGraphTest, AnInPlaceRewriteRerunsTheWriterOfItsInput) {
  // inject writes radiance; mips read it; bounce reads the mips and rewrites radiance and mips in place. Re-running
  // the bounce or the mips alone would add the bounce twice: the graph runs inject with them.
  Harness h;
  h.add("inject", [](PassBuilder& b, const Frame&) {
    b.read(Res::lights);
    b.create(Res::voxelRadiance, texture3D("radiance", GL_RGBA16F, 4));
  });
  h.add("mips", [](PassBuilder& b, const Frame& f) {
    b.read(Res::voxelRadiance);
    b.setting(f.settings.voxel.mipFilter);
    b.create(Res::voxelDirectional, texture3D("directional", GL_RGBA16F, 2, 1, 6));
  });
  h.add("bounce", [](PassBuilder& b, const Frame& f) {
    b.read(Res::voxelRadiance);
    b.read(Res::voxelDirectional);
    b.setting(f.settings.cone.stepFactor);
    b.write(Res::voxelRadiance);
    b.write(Res::voxelDirectional);
  });
  h.add("cones", [](PassBuilder& b, const Frame& f) {
    b.read(Res::camera);
    b.read(Res::voxelDirectional);
    b.create(Res::hdr, texture2D("hdr", GL_RGBA16F, f.width, f.height));
  });
  Names all = {"inject", "mips", "bounce", "cones"};
  EXPECT_EQ(h.run({Res::camera}), all);
  EXPECT_EQ(h.run({Res::camera}), (Names{"cones"}));  // the bounce's writes feed no earlier pass this frame
  h.settings.cone.stepFactor = 0.7f;
  EXPECT_EQ(h.run({Res::camera}), all);
  h.settings.voxel.mipFilter = MipFilter::box;
  EXPECT_EQ(h.run({Res::camera}), all);
  EXPECT_EQ(h.run({Res::camera}), (Names{"cones"}));
}

TEST_F(FrameGraphTest, TwoPassesCreatingOneResourceDifferentlyIsAnError) {
  Harness h;
  h.add("a", [](PassBuilder& b, const Frame&) { b.create(Res::hdr, texture2D("hdr", GL_RGBA16F, 8, 8)); });
  h.add("b", [](PassBuilder& b, const Frame&) { b.create(Res::hdr, texture2D("hdr", GL_RGBA8, 8, 8)); });
  EXPECT_THROW(h.run(), Error);
  Harness g;
  g.add("reader", [](PassBuilder& b, const Frame&) { b.read(Res::depth); });  // nothing creates it
  EXPECT_THROW(g.run(), Error);
}

TEST_F(FrameGraphTest, AResourcePastTheDriversLimitsIsRefusedBeforeAnythingIsAllocated) {
  GLint size = 0, size3D = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &size);
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &size3D);
  auto messageOf = [](Harness& h) {
    try {
      h.run();
    } catch (const Error& error) {
      return std::string(error.what());
    }
    return std::string();
  };
  Harness wide;
  wide.add("wide",
           [&](PassBuilder& b, const Frame&) { b.create(Res::hdr, texture2D("hdr", GL_RGBA16F, size + 1, 8)); });
  EXPECT_NE(messageOf(wide).find("GL_MAX_TEXTURE_SIZE"), std::string::npos);
  Harness deep;
  deep.add("deep", [&](PassBuilder& b, const Frame&) {
    b.create(Res::voxelAlbedo, texture3D("albedo", GL_RGBA8, size3D + 1));
  });
  EXPECT_NE(messageOf(deep).find("GL_MAX_3D_TEXTURE_SIZE"), std::string::npos);
  // A storage buffer one byte past what one shader storage block may hold (llvmpipe: 128 MiB). Nothing is allocated:
  // the check comes first, so the size costs nothing here.
  GLint64 block = 0;
  glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &block);
  Harness large;
  large.add("large", [&](PassBuilder& b, const Frame&) {
    b.create(Res::gridList, buffer("lists", static_cast<size_t>(block) + 1));
  });
  EXPECT_NE(messageOf(large).find("GL_MAX_SHADER_STORAGE_BLOCK_SIZE"), std::string::npos);
  // The scene's own buffers, read by the visibility and voxelization passes as storage blocks: checked before upload.
  Scene huge;
  huge.name = "huge";
  huge.vertices.resize(static_cast<size_t>(block) / sizeof(Vertex) + 1);
  try {
    GpuScene gpuScene(huge);
    ADD_FAILURE() << "vertices past the limit were uploaded";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("huge: " + std::to_string(huge.vertices.size()) + " vertices"),
              std::string::npos)
        << error.what();
  }
  Harness fits;
  fits.add("fits", [&](PassBuilder& b, const Frame&) { b.create(Res::gridList, buffer("lists", 1 << 20)); });
  EXPECT_EQ(messageOf(fits), "");
}

// A GPU reset cannot be provoked on llvmpipe, so the driver's answer is: glGetGraphicsResetStatus reports one
// (epoxy's entry point is a pointer the test replaces), as an NVIDIA driver does after a pass ran past its watchdog.
// The frame's timer queries then hold garbage (seen on an H100: 1.8e12 ms, then zeros); the renderer must stop with
// one line naming the reset and a pass, and keep no timing of the lost frames.
TEST_F(FrameGraphTest, ALostContextIsOneLineNamingThePassAndNoTimings) {
  Scene scene = loadDefaultScene();
  Settings settings;
  settings.voxel.resolution = 32;
  Renderer renderer(scene, settings);
  CameraView camera = sceneCamera(scene, 0, 1.0f);
  renderer.render(camera, 32, 32);
  std::vector<std::string> passes = renderer.timers().passOrder();
  ASSERT_FALSE(passes.empty());
  std::map<std::string, size_t> before;
  for (const std::string& pass : passes) before[pass] = renderer.timers().samples(pass).size();

  auto driver = epoxy_glGetGraphicsResetStatus;
  epoxy_glGetGraphicsResetStatus = []() -> GLenum { return GL_GUILTY_CONTEXT_RESET; };
  std::string message;
  try {
    for (int frame = 0; frame < 4 && message.empty(); ++frame) renderer.render(camera, 32, 32);
  } catch (const Error& error) {
    message = error.what();
  }
  epoxy_glGetGraphicsResetStatus = driver;

  EXPECT_NE(message.find("the GPU reset the GL context (caused by this context)"), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  bool namesAPass = false;
  for (const std::string& pass : passes) namesAPass = namesAPass || message.find("'" + pass + "'") != std::string::npos;
  EXPECT_TRUE(namesAPass) << message;
  // The frames in flight when the reset was seen leave no sample.
  for (const std::string& pass : passes) EXPECT_EQ(renderer.timers().samples(pass).size(), before[pass]) << pass;
}

TEST_F(FrameGraphTest, RendererRefusesSettingsOutsideTheTable) {
  Scene scene = loadDefaultScene();
  Settings settings;
  settings.lights.tileSize = 13;  // what the viewer's panel could once pass straight to the renderer
  EXPECT_THROW(Renderer(scene, settings), Error);
  Settings good;
  Renderer renderer(scene, good);
  for (auto change : std::vector<std::function<void(Settings&)>>{[](Settings& s) { s.cone.downsample = 3; },
                                                                 [](Settings& s) { s.render.msaa = 3; },
                                                                 [](Settings& s) { s.lights.tileSize = 13; }}) {
    Settings bad = good;
    change(bad);
    EXPECT_THROW(renderer.setSettings(bad), Error);
    EXPECT_TRUE(renderer.settings() == good);
  }
}

}  // namespace
}  // namespace lucent
