// The glTF metallic-roughness BRDF lives in shared/brdf.h, compiled by GLSL and by C++ (the reference path tracer).
#pragma once
#include "shared/brdf.h"
