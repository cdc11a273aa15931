// Animation through the renderer: a scene posed at a time before the renderer is made (`lucent render --time`) and
// the same scene moved there while it runs (the viewer's playback: Renderer::setNodeWorld, which re-voxelizes only
// the voxels the node left and entered) give the same image.
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "gpu_test.h"
#include "passes/resources.h"
#include "render/camera.h"
#include "render/renderer.h"
#include "scene/animation.h"
#include "scene/gltf_loader.h"

namespace lucent {
namespace {

class AnimationTest : public test::GpuTest {};

int nodeNamed(const Scene& scene, const std::string& name) {
  for (size_t i = 0; i < scene.nodes.size(); ++i)
    if (scene.nodes[i].name == name) return static_cast<int>(i);
  return -1;
}

TEST_F(AnimationTest, PlaybackMovesTheRendererWhereAPosedSceneStarts) {
  // The built-in Cornell box with its short block sliding 14 cm and turning 40 degrees within the room (inside the
  // bounds the loader fitted, as the loader's own bounds over an animation's keys would be).
  Scene scene = loadDefaultScene();
  int block = nodeNamed(scene, "short_block");
  ASSERT_GE(block, 0);
  const Node& rest = scene.nodes[static_cast<size_t>(block)];
  AnimationChannel slide{block, AnimationPath::translation, Interpolation::linear, {0.0f, 2.0f}, {}, {}, 0};
  slide.values = {glm::vec4(rest.translation, 0.0f), glm::vec4(rest.translation + glm::vec3(-0.1f, 0.0f, 0.1f), 0.0f)};
  AnimationChannel turn{block, AnimationPath::rotation, Interpolation::linear, {0.0f, 2.0f}, {}, {}, 0};
  glm::quat end = glm::angleAxis(glm::radians(40.0f), glm::vec3(0, 1, 0)) *
                  glm::quat(rest.rotation.w, rest.rotation.x, rest.rotation.y, rest.rotation.z);
  turn.values = {rest.rotation, glm::vec4(end.x, end.y, end.z, end.w)};
  scene.animations.push_back(Animation{"slide", {slide, turn}, 0.0f, 2.0f});
  scene.nodes[static_cast<size_t>(block)].dynamic = true;

  CameraView view = sceneCamera(scene, 0, 1.0f);
  const float time = 1.5f;
  Scene posed = scene;
  poseScene(posed, 0, time);
  std::vector<glm::mat4> worlds = animatedWorlds(scene, 0, time);
  for (bool feedback : {false, true}) {
    SCOPED_TRACE(feedback ? "feedback" : "two fixed bounces");
    Settings settings;
    for (const char* s : {"voxel.resolution=64", "cone.downsample=1"}) applySetting(settings, s);
    if (!feedback) applySetting(settings, "voxel.feedback=false"), applySetting(settings, "voxel.bounces=2");

    Renderer fresh(posed, settings);
    fresh.settle(view, 64, 64);
    ImageRGBA32F expected = fresh.readHdr();

    Renderer playing(scene, settings);
    playing.settle(view, 64, 64);
    ImageRGBA32F atRest = playing.readHdr();
    int moved = 0;
    for (int node : scene.meshNodes)
      if (worlds[static_cast<size_t>(node)] != scene.nodes[static_cast<size_t>(node)].world) {
        playing.setNodeWorld(node, worlds[static_cast<size_t>(node)]);
        ++moved;
      }
    EXPECT_EQ(moved, 1);  // only the block
    playing.settle(view, 64, 64);
    ImageRGBA32F image = playing.readHdr();

    double fromRest = 0, difference = 0, mean = 0;
    size_t channels = 0;
    for (size_t i = 0; i < image.pixels.size(); ++i) {
      if (i % 4 == 3) continue;
      fromRest += std::abs(atRest.pixels[i] - expected.pixels[i]);
      difference += std::abs(image.pixels[i] - expected.pixels[i]);
      mean += expected.pixels[i];
      ++channels;
    }
    EXPECT_GT(fromRest, 0.05 * mean) << "the block moved in the image";
    if (!feedback) {
      // Fixed bounces are computed again from the voxels, which the moved node's boxes re-voxelized exactly.
      EXPECT_EQ(image.pixels, expected.pixels);
    } else {
      // The feedback settles again from the bounce light it had, a fresh renderer from nothing; each stops once a
      // sweep changes the light by less than voxel.feedbackTolerance, so they agree to that, not bit for bit:
      // measured 0.39 % of the image's mean per channel on average (0.5 %, as after a light moves: voxel_test.cpp).
      EXPECT_LT(difference / static_cast<double>(channels), 0.005 * mean / static_cast<double>(channels));
    }
  }
}

TEST_F(AnimationTest, AMorphingMeshUploadsItsVerticesAndMatchesAPosedScene) {
  // The short block of the built-in Cornell box given one morph target that raises its top by 12 cm, its weight
  // animated from 0 to 1 over a second: the renderer that is handed the posed vertices (the viewer's playback:
  // updateNodeVertices) draws, shadows and voxelizes what a renderer made for the posed scene does.
  Scene scene = loadDefaultScene();
  int block = nodeNamed(scene, "short_block");
  ASSERT_GE(block, 0);
  Mesh& mesh = scene.meshes[static_cast<size_t>(scene.nodes[static_cast<size_t>(block)].mesh)];
  mesh.weights = {0.0f};
  for (Primitive& primitive : mesh.primitives) {
    primitive.firstDelta = static_cast<uint32_t>(scene.morphDeltas.size());
    primitive.targetCount = 1;
    for (uint32_t i = 0; i < primitive.vertexCount; ++i) {
      bool top = scene.vertices[primitive.firstVertex + i].position.y > 0.0f;
      scene.morphDeltas.push_back(MorphDelta{glm::vec3(0.0f, top ? 0.12f : 0.0f, 0.0f), glm::vec3(0.0f)});
    }
  }
  scene.restVertices = scene.vertices;
  scene.deformedNodes = {block};
  scene.nodes[static_cast<size_t>(block)].dynamic = true;
  AnimationChannel grow{block, AnimationPath::weights, Interpolation::linear, {0.0f, 1.0f}, {}, {0.0f, 1.0f}, 1};
  scene.animations.push_back(Animation{"grow", {grow}, 0.0f, 1.0f});

  Settings settings;
  for (const char* s : {"voxel.resolution=64", "cone.downsample=1", "voxel.feedback=false", "voxel.bounces=2"})
    applySetting(settings, s);
  CameraView view = sceneCamera(scene, 0, 1.0f);
  Scene posed = scene;
  poseScene(posed, 0, 0.75f);
  EXPECT_NEAR(
      posed.meshes[static_cast<size_t>(posed.nodes[static_cast<size_t>(block)].mesh)].primitives[0].bounds.max.y,
      mesh.primitives[0].bounds.max.y + 0.09f, 1e-5f);
  Renderer fresh(posed, settings);
  fresh.settle(view, 64, 64);
  ImageRGBA32F expected = fresh.readHdr();

  Scene playing = scene;
  Renderer renderer(playing, settings);
  renderer.settle(view, 64, 64);
  ImageRGBA32F atRest = renderer.readHdr();
  deformMeshes(playing, animatedWorlds(playing, 0, 0.75f), animatedWeights(playing, 0, 0.75f));
  renderer.updateNodeVertices(block);
  renderer.settle(view, 64, 64);
  EXPECT_NE(atRest.pixels, expected.pixels);
  EXPECT_EQ(renderer.readHdr().pixels, expected.pixels);
}

// A moved node redraws the shadow maps only inside the texels its old and new boxes cover (passes/shadow.cpp): the maps
// then equal a fresh renderer's, made for the scene with the node where it moved, texel for texel; for the Cornell
// box's spot light (a perspective view) and for a directional sun added to it (orthographic).
TEST_F(AnimationTest, AMovedNodeRedrawsOnlyItsPartOfTheShadowMapsAndTheyMatchAFreshRenderersMaps) {
  for (bool sun : {false, true}) {
    SCOPED_TRACE(sun ? "sun" : "spot");
    Scene scene = loadDefaultScene();
    if (sun) {
      Light light;
      light.type = LightType::directional;
      light.intensity = 2.0f;
      scene.lights.push_back(light);
      Node node;
      node.name = "sun";
      node.light = static_cast<int>(scene.lights.size()) - 1;
      node.world = node.local = glm::mat4_cast(glm::angleAxis(glm::radians(-60.0f), glm::vec3(1, 0, 0.3f)));
      scene.nodes.push_back(node);
      scene.lightNodes.push_back(static_cast<int>(scene.nodes.size()) - 1);
    }
    int block = nodeNamed(scene, "short_block");
    ASSERT_GE(block, 0);
    scene.nodes[static_cast<size_t>(block)].dynamic = true;
    glm::mat4 moved =
        glm::translate(glm::mat4(1.0f), glm::vec3(-0.08f, 0.0f, 0.05f)) * scene.nodes[static_cast<size_t>(block)].world;
    Settings settings;
    for (const char* s : {"voxel.enabled=false", "shadow.resolution=256"}) applySetting(settings, s);
    CameraView view = sceneCamera(scene, 0, 1.0f);
    auto maps = [&](Renderer& renderer) {
      const gl::Texture& texture = renderer.resources().texture(Res::shadowMaps);
      GLint layers = 0;
      glGetTextureLevelParameteriv(texture.get(), 0, GL_TEXTURE_DEPTH, &layers);
      std::vector<float> depth(static_cast<size_t>(256 * 256 * layers));
      glGetTextureImage(texture.get(), 0, GL_DEPTH_COMPONENT, GL_FLOAT, static_cast<GLsizei>(depth.size() * 4),
                        depth.data());
      return depth;
    };
    Renderer playing(scene, settings);
    playing.render(view, 32, 32);
    std::vector<float> rest = maps(playing);
    playing.setNodeWorld(block, moved);
    playing.render(view, 32, 32);
    std::vector<float> partial = maps(playing);

    Scene posed = scene;
    posed.nodes[static_cast<size_t>(block)].world = moved;
    Renderer fresh(posed, settings);
    fresh.render(view, 32, 32);
    std::vector<float> full = maps(fresh);
    ASSERT_EQ(full.size(), partial.size());
    EXPECT_NE(rest, full) << "the block's shadow moved";
    size_t differing = 0;
    for (size_t i = 0; i < full.size(); ++i) differing += full[i] != partial[i];
    EXPECT_EQ(differing, 0u);
  }
}

}  // namespace
}  // namespace lucent
