// TEXCOORD_1 for the passes that read the scene's vertices from storage buffers (the raster passes take it as the
// vertex attribute LUCENT_ATTR_TEXCOORD1). The buffer holds one vec2 per vertex, or a single (0, 0) when no material
// of the scene reads the second set (then every vertex reads that one).
#pragma once

layout(std430, binding = LUCENT_SSBO_SCENE_TEXCOORDS1) readonly buffer SceneTexcoord1Block { vec2 sceneTexcoords1[]; };

// Whether the scene has a second texcoord set: uniform over a dispatch, so a pass branches around its reads when not.
bool sceneHasTexcoords1() { return sceneTexcoords1.length() > 1; }

vec2 texcoord1(uint vertex) { return sceneHasTexcoords1() ? sceneTexcoords1[vertex] : vec2(0.0); }
