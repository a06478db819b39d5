#version 460
// The classification of the indexed fan draw (render.draw = "indexed"): classify_common.glsl, also writing
// each tet's thick vertex and case word (ptvk_shared.h, BIND_THICK).
#extension GL_GOOGLE_include_directive : require
#define PT_WRITE_THICK 1
#include "classify_common.glsl"
