// Cone tracing through the voxel radiance volumes (Crassin et al., "Interactive Indirect Illumination Using Voxel
// Cone Tracing", 2011). A cone marches from its apex; each sample's footprint matches the cone's diameter there:
// below one voxel it reads the isotropic full-resolution radiance, from one to two voxels it blends into the first
// directional level, beyond that it reads directional level log2(diameter / 2 voxels), where the +-X, +-Y, +-Z
// volumes the cone faces are blended by the squared components of its direction. Samples are composited front to
// back; opacity is corrected for the step length (a sample is a slab one diameter thick, the step is stepFactor
// diameters), and the march stops at the occlusion threshold, the maximum distance, or the volume's edge, where the
// unoccluded remainder sees the environment map (lib/environment.glsl) or the sky radiance. With LUCENT_THIN_WALLS
// (voxel.thinWalls: a variant of every program that traces cones) samples keep to their side of walls thinner than
// their footprint (glsl/lib/voxel_walls.glsl).
#pragma once
#include "lib/environment.glsl"
#include "lib/voxel_bricks.glsl"
#include "lib/voxel_directional.glsl"
#include "lib/voxel_walls.glsl"

layout(binding = LUCENT_TEX_VOXEL_RADIANCE) uniform sampler3D voxelRadianceTexture;
#ifdef LUCENT_THIN_WALLS
layout(binding = LUCENT_TEX_VOXEL_WALLS) uniform usampler3D voxelWallFlags;
#endif

// Where a cone's axis has been, for the thin-walls crossing tests: the previous sample's position, the apex's, and
// the coarsest directional level the previous sample tested (-1 before the first sample).
struct ConePath {
  vec3 previous;
  vec3 apex;
  int testedLevel;
};

#ifdef LUCENT_THIN_WALLS
// Where a crossing test on level l starts: the previous sample, or, on levels 0 and 1, the apex where no earlier
// sample tested level l. A wall's plane is not at the same place on every level (a two-voxel wall with faces in
// voxels 37 and 39 separates level 0's texels at 38 and straddles level 1's at 38.5), so a cone can pass level 1's
// plane while its samples test only level 0, and level 0's while they test only levels 1 and 2: per pixel, 4.4e-4
// of leak in the two-room test and 0.0126 in a corner of the two-room asset, both 0 from the apex. From level 2
// on the apex is a texel away and that first test ends cones at walls they pass beside: the sunlit courtyard came
// out 4 % brighter (relMSE 0.68 -> 2.08 against its reference), so coarser levels start at the previous sample.
vec3 crossingStart(ConePath path, int l) { return l > path.testedLevel && l <= 1 ? path.apex : path.previous; }

// The axis of a wall that the cone's axis crossed between `tp` and `t` (texel coordinates of one level; k and kp
// their texels, flags and previousFlags their wall flags), or -1; fromHigh: the side it came from.
int wallCrossing(uvec2 flags, uvec2 previousFlags, vec3 t, vec3 tp, ivec3 k, ivec3 kp, out bool fromHigh) {
  fromHigh = false;
  bool moved = any(notEqual(k, kp));
  for (int axis = 0; axis < 3; ++axis) {
    // A step across the boundary in this texel's row or in the previous one's (a diagonal step leaves the row
    // where the wall stands, e.g. past a wall's end into a floor slab): previous's bits mirrored.
    uint previousHits = (previousFlags.y >> (2 * axis)) & 3u;
    uint hits = ((flags.y >> (2 * axis)) & 3u) | ((previousHits & 1u) << 1) | ((previousHits & 2u) >> 1);
    if (kp[axis] < k[axis] && (hits & 1u) != 0u) return axis;
    if (kp[axis] > k[axis] && (hits & 2u) != 0u) {
      fromHigh = true;
      return axis;
    }
    // A straddled texel's wall plane passed, this texel's or the previous one's.
    for (int which = 0; which < (moved ? 2 : 1); ++which) {
      uvec2 g = which == 0 ? flags : previousFlags;
      if ((wallAxisFlags(g.x, axis) & LUCENT_WALL_OWN_STRADDLED) == 0u) continue;
      float plane = float(which == 0 ? k[axis] : kp[axis]) + wallPlane(g, axis);
      if ((tp[axis] > plane) != (t[axis] > plane)) {
        fromHigh = tp[axis] > plane;
        return axis;
      }
    }
  }
  return -1;
}

// Whether the cone's axis crossed a wall since the previous sample (crossingStart) to `uvw`, on directional level 0
// (for the samples finer than it, which read the isotropic base volume).
int baseWallCrossing(vec3 uvw, ConePath path, out bool fromHigh) {
  fromHigh = false;
  int n = max(voxelResolution() / 2, 1);
  vec3 t = uvw * float(n), tp = crossingStart(path, 0) * float(n);
  ivec3 k = clamp(ivec3(t), ivec3(0), ivec3(n - 1)), kp = clamp(ivec3(tp), ivec3(0), ivec3(n - 1));
  return wallCrossing(texelFetch(voxelWallFlags, k, 0).xy, texelFetch(voxelWallFlags, kp, 0).xy, t, tp, k, kp,
                      fromHigh);
}

// Where a sample finer than directional level 0 reads the isotropic base volume: trilinear filtering reaches the
// voxel beside the sample, which can lie beyond the slab that level 0 keeps the sample from (a cone that starts
// within a voxel of a two-voxel wall steps into its hollow core, where it read 20 % of the far face's voxel).
// Clamped to the voxels on the sample's side of a separated boundary or of its own straddled texel's plane.
vec3 keepBaseToWallSide(vec3 uvw) {
  int n = max(voxelResolution() / 2, 1);
  ivec3 k = clamp(ivec3(uvw * float(n)), ivec3(0), ivec3(n - 1));
  uvec2 flags = texelFetch(voxelWallFlags, k, 0).xy;
  if (flags.x == 0u) return uvw;
  float resolution = float(voxelResolution());
  vec3 v = uvw * resolution;  // voxel coordinates; texel k spans voxels 2k and 2k + 1
  for (int axis = 0; axis < 3; ++axis) {
    uint f = wallAxisFlags(flags.x, axis);
    float low = 2.0 * float(k[axis]);
    if ((f & LUCENT_WALL_SEPARATED_LOW) != 0u) v[axis] = max(v[axis], low + 0.5);
    if ((f & LUCENT_WALL_SEPARATED_HIGH) != 0u) v[axis] = min(v[axis], low + 1.5);
    if ((f & LUCENT_WALL_OWN_STRADDLED) != 0u) {
      float plane = low + 2.0 * wallPlane(flags, axis);
      v[axis] = v[axis] > plane ? max(v[axis], floor(plane) + 0.5) : min(v[axis], ceil(plane) - 0.5);
    }
  }
  return v / resolution;
}

// One mip level's share of a thin-walls sample: where it reads (moved off walls) and the wall it looks across, if
// any. (Giving the part of the footprint the move drops the wall's near face instead, opaque, was tried: it makes
// every slab occlude the cones that start on it, against the surface lift.)
struct WallSide {
  vec3 uvw;
  int across;  // axis, or -1
  bool fromHigh;
};

// `flags`: the wall flags of the sample's texel k at level l (n texels per side), t its texel coordinates.
WallSide keepToWallSide(vec3 uvw, vec3 t, ivec3 k, int n, uvec2 flags) {
  WallSide w = WallSide(uvw, -1, false);
  if (flags.x == 0u) return w;
  for (int axis = 0; axis < 3; ++axis) {
    uint f = wallAxisFlags(flags.x, axis);
    if (f == 0u) continue;
    float local = t[axis] - float(k[axis]);  // [0, 1] across the texel
    bool high = local > 0.5;                 // the side of the neighbour the filter reaches
    bool beyond = (f & (high ? LUCENT_WALL_SEPARATED_HIGH : LUCENT_WALL_SEPARATED_LOW)) != 0u;
    if (!beyond && (f & LUCENT_WALL_STRADDLED) != 0u) {
      bool side = local > wallPlane(flags, axis);
      beyond = high != side;  // the neighbour the filter reaches lies beyond this texel's wall
      if (w.across < 0) {
        w.across = axis;
        w.fromHigh = side;
      }
    } else if (!beyond && w.across < 0 &&
               (f & (high ? LUCENT_WALL_NEIGHBOUR_STRADDLED_HIGH : LUCENT_WALL_NEIGHBOUR_STRADDLED_LOW)) != 0u) {
      w.across = axis;
      w.fromHigh = !high;
    }
    if (beyond) w.uvw[axis] = (float(k[axis]) + 0.5) / float(n);  // read this texel only along the axis
  }
  return w;
}

vec4 sampleAcross(WallSide w, vec3 direction, float level) {
  vec4 s = sampleDirectional(w.uvw, direction, level);
  if (w.across >= 0) {
    // Seen from the high side is the -axis volume (it integrates from the high side first), index 2 axis + 1.
    vec4 side = sampleDirectionalVolume(2 * w.across + (w.fromHigh ? 1 : 0), w.uvw, level);
    s.rgb = side.a > 1e-4 ? side.rgb * (s.a / side.a) : vec3(0.0);
  }
  return s;
}

// What a cone whose axis crossed a wall along `axis` (from the high side if fromHigh) since `path` sees: the
// wall's near face, opaque. At each level the filter blends, the volume that looks along the axis from the
// previous side, read at the previous sample's texel along the axis (a slab at a boundary has its near face there,
// and nothing of its far side is) and elsewhere where that level keeps the sample off other walls (fineUvw,
// coarseUvw; across: each level's wall looked across, x/z the axis or -1, y/w 1 from the high side).
vec4 wallFace(vec3 fineUvw, vec3 coarseUvw, ivec4 across, ConePath path, float level, int axis, bool fromHigh) {
  int levels = int(voxel.volume.w);
  int fine = min(int(level), levels - 1);
  vec3 face = vec3(0.0);
  for (int pass = 0; pass < 2; ++pass) {
    float weight = pass == 0 ? 1.0 - fract(level) : fract(level);
    if (weight <= 0.0) continue;
    int l = min(fine + pass, levels - 1);
    int n = max((voxelResolution() / 2) >> l, 1);
    vec3 p = pass == 0 ? fineUvw : coarseUvw;
    // The previous sample's texel along the axis: a wall the axis hits has its near face there.
    float previousTexel = floor(clamp(crossingStart(path, l)[axis] * float(n), 0.0, float(n) - 0.5));
    // Where that level's texels there hold a wall's two faces across another axis, look across that wall (from the
    // sample's side) instead: a view along the crossed axis would average both of its faces.
    int acrossAxis = pass == 0 ? across.x : across.z;
    bool acrossFromHigh = (pass == 0 ? across.y : across.w) != 0;
    int volume = acrossAxis >= 0 && acrossAxis != axis ? 2 * acrossAxis + (acrossFromHigh ? 1 : 0)
                                                        : 2 * axis + (fromHigh ? 1 : 0);
    p[axis] = (previousTexel + 0.5) / float(n);
    vec4 seen = sampleDirectionalVolume(volume, p, float(l));
    if (seen.a > 1e-4) face += weight * seen.rgb / seen.a;
  }
  return vec4(face, 1.0);
}

// sampleDirectional, kept to the sample's side of thin walls: per mip level the filter blends, one wall-flag word
// for the sample's texel (and one for the previous sample's, where it lay in another).
// - Where the filter would reach a texel on the far side of a wall, the sample moves to its texel's centre along
//   that axis (the footprint keeps its size). Each level moves by its own flags: where the two levels' positions
//   differ, they are read apart and blended (a coarse texel's centre lies a whole finer texel away).
// - Where its texel (or the one it reaches) holds both faces of a wall, its colour per unit opacity comes from the
//   volume that looks across the wall from the sample's side, and it does not reach past that wall.
// - Where the axis crossed a wall since `previous` (the previous sample's position), the cone has hit the wall's
//   near face: the sample is that face, opaque (wallFace). The directional blend alone lets an oblique cone through
//   a wall thinner than its footprint (a wall across x is opaque to the x volume only, which weighs d.x^2).
// hitWall: the cone's axis crossed a wall (the sample is its face, opaque).
vec4 sampleDirectionalThinWalls(vec3 uvw, ConePath path, vec3 direction, float level, out bool hitWall) {
  hitWall = false;
  int levels = int(voxel.volume.w);
  int fine = min(int(level), levels - 1);
  int coarse = min(fine + 1, levels - 1);
  bool blends = level > float(fine) && coarse != fine;
  int crossed = -1;
  bool crossedFromHigh = false;
  WallSide fineSide, coarseSide;
  for (int pass = 0; pass < (blends ? 2 : 1); ++pass) {
    int l = pass == 0 ? fine : coarse;
    int n = max((voxelResolution() / 2) >> l, 1);
    vec3 t = uvw * float(n), tp = crossingStart(path, l) * float(n);
    ivec3 k = clamp(ivec3(t), ivec3(0), ivec3(n - 1)), kp = clamp(ivec3(tp), ivec3(0), ivec3(n - 1));
    uvec2 flags = texelFetch(voxelWallFlags, k, l).xy;
    if (crossed < 0) {
      uvec2 previousFlags = any(notEqual(k, kp)) ? texelFetch(voxelWallFlags, kp, l).xy : uvec2(0u);
      if (any(notEqual(flags | previousFlags, uvec2(0u))))
        crossed = wallCrossing(flags, previousFlags, t, tp, k, kp, crossedFromHigh);
    }
    WallSide side = keepToWallSide(uvw, t, k, n, flags);
    if (pass == 0) fineSide = side;
    coarseSide = side;
  }
  hitWall = crossed >= 0;
  if (hitWall)
    return wallFace(fineSide.uvw, coarseSide.uvw,
                    ivec4(fineSide.across, fineSide.fromHigh ? 1 : 0, coarseSide.across, coarseSide.fromHigh ? 1 : 0),
                    path, level, crossed, crossedFromHigh);
  if (!blends || fineSide == coarseSide) return sampleAcross(fineSide, direction, level);
  return mix(sampleAcross(fineSide, direction, float(fine)), sampleAcross(coarseSide, direction, float(coarse)),
             level - float(fine));
}

#endif  // LUCENT_THIN_WALLS

// Radiance and opacity of the volume over a footprint `diameterVoxels` wide at `uvw`, seen along `direction`;
// `path`: where the cone's axis has been (thin walls).
vec4 sampleVoxels(vec3 uvw, ConePath path, vec3 direction, float diameterVoxels) {
#ifdef LUCENT_THIN_WALLS
  bool hitWall;
#ifdef LUCENT_CONE_SKIP_BASE
  return sampleDirectionalThinWalls(uvw, path, direction, max(log2(diameterVoxels * 0.5), 0.0), hitWall);
#endif
  if (diameterVoxels <= 1.0) {
    bool fromHigh;
    int crossed = baseWallCrossing(uvw, path, fromHigh);
    if (crossed >= 0) return wallFace(uvw, uvw, ivec4(-1, 0, -1, 0), path, 0.0, crossed, fromHigh);
    return sampleTracedRadiance(voxelRadianceTexture, keepBaseToWallSide(uvw));
  }
  if (diameterVoxels < 2.0) {
    vec4 directional = sampleDirectionalThinWalls(uvw, path, direction, 0.0, hitWall);
    if (hitWall) return directional;
    return mix(sampleTracedRadiance(voxelRadianceTexture, keepBaseToWallSide(uvw)), directional, diameterVoxels - 1.0);
  }
  return sampleDirectionalThinWalls(uvw, path, direction, log2(diameterVoxels * 0.5), hitWall);
#else
#ifdef LUCENT_CONE_SKIP_BASE
  // The second-bounce pass writes the base radiance volume while tracing: read only the directional mips.
  return sampleDirectional(uvw, direction, max(log2(diameterVoxels * 0.5), 0.0));
#endif
  if (diameterVoxels <= 1.0) return sampleTracedRadiance(voxelRadianceTexture, uvw);
  if (diameterVoxels < 2.0)
    return mix(sampleTracedRadiance(voxelRadianceTexture, uvw), sampleDirectional(uvw, direction, 0.0), diameterVoxels - 1.0);
  return sampleDirectional(uvw, direction, log2(diameterVoxels * 0.5));
#endif
}

// rgb: radiance arriving along the cone's axis at its apex, a: occlusion (0 = open, 1 = blocked).
// `surfaceNormal`/`lift`: a sample's footprint is a voxel-aligned cube one diameter wide, and trilinear filtering
// reaches a texel further; near a grazing cone's apex that box contains the surface the cone starts from, which
// then occludes its own cone (a flat open floor would report AO). Samples are raised along the normal until the
// filtered footprint clears the tangent plane: by lift * max(0, 1.5 diameter - height of the axis point).
vec4 traceCone(vec3 apex, vec3 direction, float tanHalfAngle, float maxDistance, vec3 surfaceNormal, float lift) {
  float size = voxelSize();
  float stepFactor = voxel.cone.y;
  float threshold = voxel.cone.w;
  vec3 color = vec3(0.0);
  float alpha = 0.0;
  float distance = size;  // the first sample is centred one voxel out, covering the apex's own voxel
  bool leftVolume = false;
  vec3 apexUvw = clamp(worldToVolumeUvw(apex), vec3(0.0), vec3(1.0));
  ConePath path = ConePath(apexUvw, apexUvw, -1);  // a wall between apex and first sample counts
  for (int i = 0; i < 512 && alpha < threshold; ++i) {
    if (distance > maxDistance) break;
    float diameter = max(2.0 * tanHalfAngle * distance, size);
    float height = distance * dot(direction, surfaceNormal);
    vec3 position = apex + direction * distance + surfaceNormal * (lift * max(0.0, 1.5 * diameter - height));
    vec3 uvw = worldToVolumeUvw(position);
    // A step that leaves the volume takes one last sample where the axis crosses the boundary, so coarse steps do
    // not jump over a wall that lies on the boundary (a closed room fitted by its own bounds).
    bool leaving = any(lessThan(uvw, vec3(0.0))) || any(greaterThan(uvw, vec3(1.0)));
    if (leaving) uvw = clamp(uvw, vec3(0.0), vec3(1.0));
    vec4 s = sampleVoxels(uvw, path, direction, diameter / size);
    path.previous = uvw;
    // The coarsest level this sample tested: directional level 0 below two voxels, else the coarser of the two
    // levels it blends.
    float level = log2(max(diameter / size, 2.0) * 0.5);
    path.testedLevel = min(int(ceil(level)), int(voxel.volume.w) - 1);
    // Beyond the scene's bounds (cone.sceneBounds) nothing reflects or emits: a sample there sees the scene's light
    // only blurred into coarse texels (both sides of a wall in one), so it keeps its opacity but brings no light.
    if (any(lessThan(uvw, voxel.sceneMin.xyz)) || any(greaterThan(uvw, voxel.sceneMax.xyz))) s.rgb = vec3(0.0);
    if (s.a > 0.0) {
      // A sample stands for a slab one diameter thick; the step covers stepFactor of that. The sample where the axis
      // leaves the volume stands for the boundary texel the cone crossed whole: its whole opacity (a step's share let
      // finer steps pass more of a wall on the boundary, so cone.stepFactor did not converge: docs/ACCURACY.md).
      float corrected = 1.0 - pow(max(1.0 - s.a, 0.0), leaving ? 1.0 : stepFactor);
      s.rgb *= corrected / s.a;
      s.a = corrected;
      color += (1.0 - alpha) * s.rgb;
      alpha += (1.0 - alpha) * s.a;
    }
    if (leaving) {
      leftVolume = true;
      break;
    }
    distance += stepFactor * diameter;
  }
  // What lies beyond the volume: the environment map over the cone's footprint, else the constant sky.
  if (leftVolume)
    color += (1.0 - alpha) * (voxel.emission.y != 0.0 ? environmentRadiance(direction, tanHalfAngle) : voxel.sky.rgb);
  return vec4(color, alpha);
}

// Specular cone aperture from GGX roughness. GGX importance sampling (Walter et al. 2007) draws half-vector angles
// with tan(theta_h) = alpha * sqrt(xi / (1 - xi)), alpha = roughness^2; the median (xi = 1/2) is tan(theta_h) = alpha.
// Reflection doubles the angle between the half vector and the normal, so half the reflected lobe's directions lie
// within 2 atan(alpha) of the mirror direction: that is the cone's half-angle (times the user's aperture scale),
// kept below 60 degrees, where one cone stops being a useful model of the lobe.
float specularConeTan(float roughness) {
  float alpha = roughness * roughness;
  float halfAngle = min(2.0 * atan(alpha) * voxel.coneShape.y, 1.0472);
  return tan(halfAngle);
}

// The apex of a surface's cones: a few voxels off the surface, so a cone does not see the surface's own voxels.
vec3 coneApex(vec3 position, vec3 N) { return position + N * voxel.cone.x * voxelSize(); }

// Diffuse: the cone set over the hemisphere around N, whose weights integrate the cosine lobe (they sum to pi).
// rgb: irradiance / pi, a: ambient occlusion. The surface passes trace it per pixel, the voxel bounce per voxel.
vec4 gatherDiffuse(vec3 position, vec3 N) {
  vec3 apex = coneApex(position, N);
  vec3 T = normalize(abs(N.x) < 0.9 ? cross(N, vec3(1, 0, 0)) : cross(N, vec3(0, 1, 0)));
  vec3 B = cross(N, T);
  float occlusion = 0.0;
  vec3 irradiance = vec3(0.0);
  uint count = uint(voxel.coneShape.z);
  for (uint i = 0u; i < count; ++i) {
    vec4 cone = voxel.coneDirections[i];
    vec3 direction = normalize(T * cone.x + B * cone.y + N * cone.z);
    vec4 traced = traceCone(apex, direction, voxel.coneShape.x, voxel.cone.z, N, voxel.sky.w);
    irradiance += cone.w * traced.rgb;
    occlusion += cone.w * traced.a;
  }
  return vec4(irradiance / PI, occlusion / PI);
}

// The same for a surface pixel: zero when diffuse cones are off.
vec4 traceDiffuseCones(vec3 position, vec3 N) {
  if (voxel.toggles.x == 0u) return vec4(0.0);
  return gatherDiffuse(position, N);
}

// Specular: one cone along the mirror direction. Zero when specular cones are off.
vec3 traceSpecularCone(vec3 position, vec3 N, vec3 V, float roughness) {
  if (voxel.toggles.y == 0u) return vec3(0.0);
  return traceCone(coneApex(position, N), reflect(-V, N), specularConeTan(roughness), voxel.cone.z, N, voxel.sky.w).rgb;
}
