// The frame's passes in registration order. Adding a pass is its own files (engine/passes/NAME.{h,cpp}, next to its
// shaders glsl/passes/NAME.*) and one line in registry.cpp; the frame graph orders, allocates and schedules it from
// what it declares (render/frame_graph.h).
#pragma once

#include <memory>
#include <vector>

#include "passes/pass.h"

namespace lucent {

std::vector<std::unique_ptr<Pass>> makePasses();

}  // namespace lucent
