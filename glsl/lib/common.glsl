// Declarations every pass shares: the frame uniforms and the scene's storage buffers.
#pragma once
#include "shared/bindings.h"
#include "shared/types.h"

layout(std140, binding = LUCENT_UBO_FRAME) uniform FrameBlock { FrameUniforms frame; };

layout(std430, binding = LUCENT_SSBO_DRAWS) readonly buffer DrawBlock { GpuDraw draws[]; };
layout(std430, binding = LUCENT_SSBO_MATERIALS) readonly buffer MaterialBlock { GpuMaterial materials[]; };
layout(std430, binding = LUCENT_SSBO_LIGHTS) readonly buffer LightBlock { GpuLight lights[]; };
layout(std430, binding = LUCENT_SSBO_SHADOW_VIEWS) readonly buffer ShadowViewBlock { GpuShadowView shadowViews[]; };

// PI comes from shared/lang.h (through shared/types.h), the same constant C++ uses.
