// Every GPU resource passes share, by id, and what one is: a texture (or a set of identical ones), a view of another
// texture's storage, or a buffer. Passes declare which they create, read and write (pass.h); the frame graph
// (render/frame_graph.h) allocates them from those declarations, frees what no pass declares, and reports memory.
#pragma once

#include <cstddef>
#include <string>

#include "gl/resources.h"

namespace lucent {

enum class Res {
  // Inputs that are no allocation: the renderer marks them changed (the camera every frame, geometry when a node
  // moves, lights when they change); a pass that reads one runs in the frames it changed.
  camera,
  geometry,
  lights,
  // Screen targets
  hdr,                   // RGBA16F linear radiance
  ldr,                   // RGBA8 display-referred, sRGB-encoded
  gbufferAlbedo,         // the G-buffer (gbuffer.h documents the formats)
  gbufferAlbedoStorage,  // an RGBA8 view of gbufferAlbedo that the visibility resolve stores into
  gbufferNormal,
  gbufferEmissive,
  depth,                 // reversed depth of the nearest surface (R32F when the compute rasterizer resolves it)
  visibility,            // per pixel the draw index + 1 and the triangle (visibility.h)
  materialBins,          // per material the 8x8 tiles that show it (material_bins.h)
  materialTiles,
  rasterCounters,        // the compute rasterizer's counters, lists and per-pixel words (visibility_raster.h)
  rasterTriangles,
  rasterTiles,
  rasterPixels,
  rasterClipped,
  forwardColor,          // forward shading with MSAA: multisampled radiance and depth, resolved into hdr
  forwardDepth,
  coneNormal,            // forward shading with GI: the opaque surfaces' normal, depth and fragment depth
  coneDepth,
  coneFragmentDepth,
  indirectDiffuse,       // cone-traced irradiance / pi (rgb) and ambient occlusion (a), full resolution
  indirectSpecular,      // cone-traced specular radiance
  coneDiffuse,           // cone.downsample > 1: what the cones traced, one texel per block (cone_upsample.h)
  coneSpecular,
  shadowMaps,            // depth layers of the shadowed lights (shadow.h)
  // Voxel volumes (render/voxel_volume.h documents the formats)
  voxelAlbedo,
  voxelNormal,
  voxelEmission,
  voxelVisibility,
  voxelRadiance,
  voxelFiltered,
  voxelDirectional,  // six volumes: +X -X +Y -Y +Z -Z
  voxelWalls,
  voxelWallFlags,
  voxelBounce,          // each voxel's bounce light (voxel_bounce.h)
  voxelLargeTriangles,  // compute voxelizer: per draw its large triangles' dispatch, count and indices
  // The light grid (render/light_grid.h)
  gridCells,
  gridHeaders,
  gridList,
  gridBlocks,
  gridLargeLights,
  gridStats,
  count
};

inline bool isInput(Res r) { return r == Res::camera || r == Res::geometry || r == Res::lights; }

struct ResourceDesc {
  enum class Kind { texture, view, buffer };
  Kind kind = Kind::texture;
  std::string label;           // the GL object's label and its line in the memory report
  gl::TextureDesc texture;     // texture: its storage; view: the view's format in texture.format
  int count = 1;               // texture: this many textures of the same storage (the six directional volumes)
  Res viewOf = Res::count;     // view: the texture whose level 0 it views
  size_t bytes = 0;            // buffer: its size
  bool clear = false;          // zeroed when allocated (else its contents are undefined until a pass writes them)
  bool operator==(const ResourceDesc& other) const;
};

ResourceDesc texture2D(std::string label, GLenum format, int width, int height, int samples = 1);
ResourceDesc texture3D(std::string label, GLenum format, int size, int levels = 1, int count = 1);
ResourceDesc textureArray(std::string label, GLenum format, int width, int height, int layers);
ResourceDesc textureView(std::string label, Res of, GLenum format);
ResourceDesc buffer(std::string label, size_t bytes);

}  // namespace lucent
