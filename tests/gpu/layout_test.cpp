// The driver's std140/std430 offsets for every shared struct equal C++'s offsetof (glsl/shared/types.h).
#include <epoxy/gl.h>

#include "glsl/shared/types.h"
#include "glsl/shared/voxel.h"
#include "gpu_test.h"
#include "shader/program.h"

namespace lucent {
namespace {

using namespace lucent::gpu;

class LayoutTest : public test::GpuTest {};

struct Member {
  std::string name;
  size_t offset;
};

GLint resourceProperty(GLuint program, GLenum interface, const std::string& name, GLenum property) {
  GLuint index = glGetProgramResourceIndex(program, interface, name.c_str());
  EXPECT_NE(index, GL_INVALID_INDEX) << name;
  if (index == GL_INVALID_INDEX) return -1;
  GLint value = -1;
  glGetProgramResourceiv(program, interface, index, 1, &property, 1, nullptr, &value);
  return value;
}

void expectLayout(GLuint program, GLenum interface, const std::string& prefix, const std::vector<Member>& members,
                  size_t size, bool checkStride) {
  for (const Member& m : members) {
    EXPECT_EQ(resourceProperty(program, interface, prefix + m.name, GL_OFFSET), static_cast<GLint>(m.offset))
        << prefix + m.name;
  }
  if (checkStride) {
    EXPECT_EQ(resourceProperty(program, interface, prefix + members[0].name, GL_TOP_LEVEL_ARRAY_STRIDE),
              static_cast<GLint>(size));
  }
}

TEST_F(LayoutTest, DriverOffsetsMatchOffsetof) {
  gl::Program program({"layout test", {"tests/layout.comp"}, {}});
  expectLayout(program.get(), GL_UNIFORM, "frame.",
               {{"view", offsetof(FrameUniforms, view)},
                {"projection", offsetof(FrameUniforms, projection)},
                {"viewProjection", offsetof(FrameUniforms, viewProjection)},
                {"inverseViewProjection", offsetof(FrameUniforms, inverseViewProjection)},
                {"cameraPosition", offsetof(FrameUniforms, cameraPosition)},
                {"viewport", offsetof(FrameUniforms, viewport)},
                {"counts", offsetof(FrameUniforms, counts)},
                {"background", offsetof(FrameUniforms, background)},
                {"shadow", offsetof(FrameUniforms, shadow)},
                {"exposure", offsetof(FrameUniforms, exposure)},
                {"indirect", offsetof(FrameUniforms, indirect)}},
               sizeof(FrameUniforms), false);
  expectLayout(program.get(), GL_UNIFORM, "voxel.",
               {{"volumeMin", offsetof(VoxelUniforms, volumeMin)},
                {"volume", offsetof(VoxelUniforms, volume)},
                {"modes", offsetof(VoxelUniforms, modes)},
                {"emission", offsetof(VoxelUniforms, emission)},
                {"cone", offsetof(VoxelUniforms, cone)},
                {"coneShape", offsetof(VoxelUniforms, coneShape)},
                {"toggles", offsetof(VoxelUniforms, toggles)},
                {"sky", offsetof(VoxelUniforms, sky)},
                {"voxelization", offsetof(VoxelUniforms, voxelization)},
                {"coneDirections[0]", offsetof(VoxelUniforms, coneDirections)}},
               sizeof(VoxelUniforms), false);
  expectLayout(program.get(), GL_BUFFER_VARIABLE, "voxelStats.", {{"counters", offsetof(VoxelStats, counters)}},
               sizeof(VoxelStats), false);
  expectLayout(program.get(), GL_UNIFORM, "grid.",
               {{"cells", offsetof(LightGridUniforms, cells)},
                {"depth", offsetof(LightGridUniforms, depth)},
                {"options", offsetof(LightGridUniforms, options)},
                {"assign", offsetof(LightGridUniforms, assign)}},
               sizeof(LightGridUniforms), false);
  expectLayout(program.get(), GL_BUFFER_VARIABLE, "cells[0].",
               {{"planes[0]", offsetof(LightGridCell, planes)},
                {"boxMin", offsetof(LightGridCell, boxMin)},
                {"boxMax", offsetof(LightGridCell, boxMax)},
                {"state", offsetof(LightGridCell, state)}},
               sizeof(LightGridCell), true);
  expectLayout(program.get(), GL_BUFFER_VARIABLE, "cullStats.", {{"counters", offsetof(LightCullStats, counters)}},
               sizeof(LightCullStats), false);
  expectLayout(program.get(), GL_BUFFER_VARIABLE, "lights[0].",
               {{"positionRange", offsetof(GpuLight, positionRange)},
                {"directionType", offsetof(GpuLight, directionType)},
                {"color", offsetof(GpuLight, color)},
                {"spotShadow", offsetof(GpuLight, spotShadow)}},
               sizeof(GpuLight), true);
  expectLayout(
      program.get(), GL_BUFFER_VARIABLE, "shadowViews[0].",
      {{"viewProjection", offsetof(GpuShadowView, viewProjection)}, {"params", offsetof(GpuShadowView, params)}},
      sizeof(GpuShadowView), true);
  expectLayout(program.get(), GL_BUFFER_VARIABLE, "materials[0].",
               {{"baseColorFactor", offsetof(GpuMaterial, baseColorFactor)},
                {"emissive", offsetof(GpuMaterial, emissive)},
                {"params", offsetof(GpuMaterial, params)},
                {"flags", offsetof(GpuMaterial, flags)},
                {"uvTransform[0]", offsetof(GpuMaterial, uvTransform)}},
               sizeof(GpuMaterial), true);
  expectLayout(program.get(), GL_BUFFER_VARIABLE, "draws[0].",
               {{"model", offsetof(GpuDraw, model)},
                {"normalMatrix", offsetof(GpuDraw, normalMatrix)},
                {"indices", offsetof(GpuDraw, indices)}},
               sizeof(GpuDraw), true);
  expectLayout(program.get(), GL_BUFFER_VARIABLE, "listed[0].",
               {{"v0", offsetof(RasterTriangle, v0)},
                {"v1", offsetof(RasterTriangle, v1)},
                {"v2", offsetof(RasterTriangle, v2)},
                {"uv01", offsetof(RasterTriangle, uv01)},
                {"extra", offsetof(RasterTriangle, extra)}},
               sizeof(RasterTriangle), true);
  expectLayout(program.get(), GL_BUFFER_VARIABLE, "counters[0].", {{"counts", offsetof(RasterCounters, counts)}},
               sizeof(RasterCounters), true);
}

}  // namespace
}  // namespace lucent
