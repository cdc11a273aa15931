#version 450 core
// Used only by tests/gpu/layout_test.cpp: touches every member of every shared block so none is optimized away and
// the driver reports each member's offset.
#include "lib/common.glsl"
#include "lib/voxel_atomics.glsl"
#include "lib/light_grid_build.glsl"

layout(local_size_x = 1) in;
layout(std430, binding = LUCENT_SSBO_LAYOUT_TEST) writeonly buffer Sink { vec4 sink[]; };
layout(std430, binding = LUCENT_SSBO_RASTER_TRIANGLES) readonly buffer TriangleBlock { RasterTriangle listed[]; };
layout(std430, binding = LUCENT_SSBO_RASTER_COUNTERS) readonly buffer CounterBlock { RasterCounters counters[]; };

void main() {
  vec4 s = frame.view[0] + frame.projection[0] + frame.viewProjection[0] + frame.inverseViewProjection[0] +
           frame.cameraPosition + frame.viewport + vec4(frame.counts) + frame.background + frame.shadow + frame.exposure + frame.indirect;
  GpuLight l = lights[gl_GlobalInvocationID.x];
  s += l.positionRange + l.directionType + l.color + l.spotShadow;
  GpuShadowView v = shadowViews[gl_GlobalInvocationID.x];
  s += v.viewProjection[0] + v.params;
  GpuMaterial m = materials[gl_GlobalInvocationID.x];
  s += m.baseColorFactor + m.emissive + m.params + vec4(m.flags) + m.uvTransform[gl_GlobalInvocationID.x % 10u];
  GpuDraw d = draws[gl_GlobalInvocationID.x];
  s += d.model[0] + d.normalMatrix[0] + vec4(d.indices);
  s += voxel.volumeMin + voxel.volume + vec4(voxel.modes) + voxel.emission + voxel.cone + voxel.coneShape +
       vec4(voxel.toggles) + voxel.sky + vec4(voxel.voxelization) + voxel.coneDirections[gl_GlobalInvocationID.x % 16u];
  s += vec4(voxelStats.counters);
  s += vec4(grid.cells) + grid.depth + vec4(grid.options);
  LightGridCell c = cells[gl_GlobalInvocationID.x];
  s += c.planes[0] + c.boxMin + c.boxMax + vec4(c.state);
  s += vec4(cullStats.counters);
  RasterTriangle r = listed[gl_GlobalInvocationID.x];
  s += r.v0 + r.v1 + r.v2 + r.uv01 + vec4(r.extra) + vec4(counters[gl_GlobalInvocationID.x].counts);
  sink[gl_GlobalInvocationID.x] = s;
}
