// Punctual lights (KHR_lights_punctual) live in shared/lights.h, compiled by GLSL and by C++ (the reference path
// tracer).
#pragma once
#include "shared/lights.h"
