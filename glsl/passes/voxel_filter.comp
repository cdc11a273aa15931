#version 450 core
// Optional pre-filter of the full-resolution radiance volume before mipmapping, the fix the seed design names for
// the banding of anisotropic voxels: a 3x3x3 box or a 3x3x3 binomial (1-2-1, a discrete Gaussian with sigma ~0.7
// voxels) over premultiplied radiance and opacity. It blurs opacity too, so thin walls leak more: measure both.
#include "lib/voxel_bricks.glsl"

layout(local_size_x = LUCENT_VOXEL_GROUP, local_size_y = LUCENT_VOXEL_GROUP, local_size_z = LUCENT_VOXEL_GROUP) in;

layout(binding = LUCENT_TEX_VOXEL_SOURCE) uniform sampler3D source;
layout(binding = LUCENT_IMG_VOXEL_FILTERED, rgba16f) uniform writeonly image3D filtered;
layout(location = LUCENT_LOC_FILTER_GAUSSIAN) uniform int gaussian;  // 1: binomial weights, 0: box

void main() {
  ivec3 p = ivec3(gl_GlobalInvocationID);
  ivec3 size = imageSize(filtered);
  if (any(greaterThanEqual(p, size))) return;
  vec4 sum = vec4(0.0);
  float weightSum = 0.0;
  for (int z = -1; z <= 1; ++z)
    for (int y = -1; y <= 1; ++y)
      for (int x = -1; x <= 1; ++x) {
        ivec3 q = p + ivec3(x, y, z);
        if (any(lessThan(q, ivec3(0))) || any(greaterThanEqual(q, size))) continue;
        float w = gaussian != 0 ? float((2 - abs(x)) * (2 - abs(y)) * (2 - abs(z))) : 1.0;
        ivec3 at = voxelAddress(q);  // the radiance volume: bricks or dense (the filtered copy is always dense)
        sum += w * (at.x < 0 ? vec4(0.0) : texelFetch(source, at, 0));
        weightSum += w;
      }
  imageStore(filtered, p, sum / weightSum);
}
