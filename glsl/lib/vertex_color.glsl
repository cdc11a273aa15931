// COLOR_0 for the passes that read the scene's vertices from storage buffers (the raster passes take it as the
// vertex attribute LUCENT_ATTR_COLOR). The buffer holds one RGBA8 per vertex, or a single white one when the scene
// has no vertex colours (then every vertex reads that one: a one-element buffer only ever means that).
// Every pass interpolates 1 - colour, not the colour: interpolation weights need not sum to exactly 1, but any
// weights applied to zero give exactly zero, so white vertices (all of a scene without colours) give exactly white.
// An alpha test at its cutoff then decides as it did without vertex colours, the same in every path.
#pragma once

layout(std430, binding = LUCENT_SSBO_SCENE_COLORS) readonly buffer SceneColorBlock { uint sceneColors[]; };

// Whether the scene has vertex colours: uniform over a dispatch, so a pass branches around its reads when not.
bool sceneHasColors() { return sceneColors.length() > 1; }

vec4 vertexColor(uint vertex) { return unpackUnorm4x8(sceneColors[sceneHasColors() ? vertex : 0u]); }
