// The reference renderer: an unbiased CPU path tracer over the scene the raster renderer draws, with the same camera,
// the same punctual lights (glsl/shared/lights.h) and the same glTF BRDF (glsl/shared/brdf.h), so that its image is
// the answer a real-time frame is measured against. Embree finds the ray hits.
//
// Estimator: paths from the camera; at every surface vertex, next-event estimation to every punctual light (delta
// lights, no MIS) and to one emissive triangle chosen by power, combined with BSDF sampling (a lobe mixture of
// cosine-weighted diffuse and GGX visible normals) by the power heuristic; Russian roulette from the 4th vertex on.
//
// Bounces: vertex 0 is the surface a camera ray hits first. `bounces` = B collects direct light (emitters, punctual
// lights and the background, reached by light sampling and by BSDF sampling) at vertices 0..B, plus the emission seen
// at vertex 0. So B = 0 is direct lighting only, B = 1 adds one bounce of indirect light (what a one-bounce cone
// tracer computes), and B < 0 is unlimited (paths end by Russian roulette, or after 1024 vertices). In a closed box of
// albedo a whose walls all emit Le this gives Le (1 - a^(B+2)) / (1 - a), and Le / (1 - a) unlimited.
//
// Deterministic: each sample's random numbers depend only on (seed, pixel, sample index), and each pixel's samples
// are summed in order by one thread, so the image is bitwise the same for any thread count.
#pragma once

#include <cstdint>
#include <functional>
#include <glm/glm.hpp>
#include <memory>
#include <vector>

#include "render/camera.h"
#include "scene/image_io.h"
#include "scene/scene.h"

namespace lucent {

struct ReferenceOptions {
  int width = 256, height = 256;  // pixels
  int samplesPerPixel = 64;
  int bounces = -1;  // see above; < 0: unlimited
  uint64_t seed = 0;
  int threads = 0;             // 0: every hardware thread
  glm::vec3 background{0.0f};  // radiance of rays that leave the scene (render.background), W/sr/m^2 per channel
  bool jitter = true;          // false: every sample through the pixel centre (tests with noise-free answers)
  bool lambertOnly = false;    // tests: Lambert with albedo = base colour instead of the glTF BRDF, for exactly
                               // known albedos (furnace, analytic irradiance)
  // Next-event estimation samples the environment map by its texels' power, weighted against BSDF sampling (false:
  // BSDF sampling alone reaches it; tests compare the two).
  bool environmentSampling = true;
  // Called on the calling thread with (tiles done, tiles in all), about every 0.1 s and once at the end.
  std::function<void(int, int)> progress;
};

struct ReferenceResult {
  ImageRGBA32F image;             // mean radiance per pixel (alpha 1), row 0 at the top
  std::vector<float> variance;    // 3 per pixel: variance of each channel's pixel mean (sample variance / samples
                                  // kept); 0 where fewer than 2 samples were kept
  uint64_t samples = 0;           // radiance samples taken
  uint64_t discardedSamples = 0;  // NaN or infinite samples, left out of their pixel's mean
  uint64_t rays = 0;              // rays traced: closest hit and shadow
  double seconds = 0;             // wall time of render()
};

class PathTracer {
 public:
  // Builds the acceleration structure (Embree, with up to `threads` threads; 0: all). `scene` must outlive the tracer.
  explicit PathTracer(const Scene& scene, int threads = 0);
  ~PathTracer();
  PathTracer(const PathTracer&) = delete;
  PathTracer& operator=(const PathTracer&) = delete;

  ReferenceResult render(const CameraView& view, const ReferenceOptions& options) const;

  size_t triangleCount() const;
  size_t emissiveTriangleCount() const;
  float rayOffset() const;  // metres: the scene-size part of the self-intersection offset

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lucent
