// Every GPU resource passes share, by id, and what one is: a texture (or a set of identical ones), a view of another
// texture's storage, or a buffer. Passes declare which they create, read and write (pass.h); the frame graph
// (render/frame_graph.h) allocates them from those declarations, frees what no pass declares, and reports memory.
#pragma once

#include <cstddef>
#include <string>

#include "gl/resources.h"

namespace lucent {

// Every resource by name, once: the enum and resourceName() both come from this list.
// clang-format off
#define LUCENT_RESOURCES(X)                                                                                       \
  /* Inputs that are no allocation: the renderer marks them changed (the camera every frame, geometry when a node \
     moves, lights when they change); a pass that reads one runs in the frames it changed. */                     \
  X(camera) X(geometry) X(lights)                                                                                 \
  /* Screen targets: hdr (RGBA16F linear radiance), ldr (RGBA8 sRGB), the G-buffer (passes/targets.h), its RGBA8   \
     view the visibility resolve stores into, depth, the visibility buffer (visibility.h), material bins           \
     (material_bins.h), the compute rasterizer's lists and per-pixel words (visibility_raster.h), forward shading's \
     multisampled targets, forward GI's cone g-buffer (cone_gbuffer.h), the indirect light (cone_trace.h) and what \
     downsampled cones traced (cone_upsample.h) */                                                                 \
  X(hdr) X(ldr) X(gbufferAlbedo) X(gbufferAlbedoStorage) X(gbufferNormal) X(gbufferEmissive) X(depth)             \
  X(visibility) X(materialBins) X(materialTiles) X(rasterCounters) X(rasterTriangles) X(rasterTiles)             \
  X(rasterPixels) X(rasterClipped) X(forwardColor) X(forwardDepth) X(coneNormal) X(coneDepth)                     \
  X(coneFragmentDepth) X(indirectDiffuse) X(indirectSpecular) X(coneDiffuse) X(coneSpecular)                      \
  /* Shadow maps (shadow.h) and the voxel volumes (voxel/voxel_volume.h documents the formats) */                 \
  X(shadowMaps) X(voxelAlbedo) X(voxelNormal) X(voxelEmission) X(voxelVisibility) X(voxelRadiance)                \
  X(voxelFiltered) X(voxelDirectional) X(voxelWalls) X(voxelWallFlags) X(voxelBounce) X(voxelLargeTriangles)     \
  X(voxelBricks) X(voxelBrickList) X(voxelDirectionalPool) X(voxelDirectionalBricks) X(voxelDirectionalBrickList) \
  /* The light grid (render/light_grid.h) */                                                                       \
  X(gridCells) X(gridHeaders) X(gridList) X(gridBlocks) X(gridLargeLights) X(gridStats)

enum class Res {
#define LUCENT_RESOURCE_ENUM(name) name,
  LUCENT_RESOURCES(LUCENT_RESOURCE_ENUM)
#undef LUCENT_RESOURCE_ENUM
  count
};
// clang-format on

const char* resourceName(Res r);

inline bool isInput(Res r) { return r == Res::camera || r == Res::geometry || r == Res::lights; }

struct ResourceDesc {
  enum class Kind { texture, view, buffer };
  Kind kind = Kind::texture;
  std::string label;        // the GL object's label and its line in the memory report
  gl::TextureDesc texture;  // texture: its storage; view: the view's format in texture.format
  int count = 1;            // texture: this many textures of the same storage (the six directional volumes)
  Res viewOf = Res::count;  // view: the texture whose level 0 it views
  size_t bytes = 0;         // buffer: its size
  bool clear = false;       // zeroed when allocated (else its contents are undefined until a pass writes them)
  bool operator==(const ResourceDesc& other) const;
};

ResourceDesc texture2D(std::string label, GLenum format, int width, int height, int samples = 1);
ResourceDesc texture3D(std::string label, GLenum format, int size, int levels = 1, int count = 1);
ResourceDesc textureArray(std::string label, GLenum format, int width, int height, int layers);
ResourceDesc textureView(std::string label, Res of, GLenum format);
ResourceDesc buffer(std::string label, size_t bytes);

}  // namespace lucent
