// The frame's lights: the scene's light nodes (render/gpu_light.h encodes each), the random lights of
// lights.randomCount, and a shadow view per shadow-map layer of the shadowed ones. Rebuilt when the lights or the
// settings that shape them change; the shadow pass (passes/shadow.h) renders the layers.
#pragma once

#include <vector>

#include "gl/resources.h"
#include "glsl/shared/types.h"
#include "render/settings.h"
#include "scene/scene.h"

namespace lucent {

// Depth layers for shadowed lights: one per directional or spot light, six (a cube) per point light.
struct ShadowViews {
  int resolution = 0;                     // texels per side; 0 when no light is shadowed
  std::vector<gpu::GpuShadowView> views;  // one per layer
  std::vector<int> layersPerLight;        // for each shadowed light in light order: 1, or 6 for a point light
  gl::Buffer viewBuffer;                  // the views (one empty view when there are none)
  gl::Sampler compareSampler;             // GL_GEQUAL comparison, bilinear (hardware 2x2 PCF per tap)
  gl::Texture none;                       // bound where shadow maps are absent
};

struct SceneLights {
  std::vector<gpu::GpuLight> lights;
  ShadowViews shadows;
};

// Lights for the scene with `settings`: directional lights get an orthographic shadow box around the scene's
// bounding sphere, spot lights a frustum as wide as the outer cone, point lights six 90-degree frusta (a cube).
SceneLights buildLights(const Scene& scene, const Settings& settings);

// Whether a change of settings from `a` to `b` changes the lights or their shadow views.
bool lightsChanged(const Settings& a, const Settings& b);

// Whether this frame has shadow maps (the shadow pass creates them), and binds them (or the stand-in when there are
// none) with their comparison sampler.
struct Frame;
bool hasShadowMaps(const Frame& frame);
void bindShadowMaps(const Frame& frame);

}  // namespace lucent
