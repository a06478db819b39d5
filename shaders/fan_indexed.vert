#version 460
// The indexed fan draw's vertex stage: see fan_indexed_vertex.glsl.
#extension GL_GOOGLE_include_directive : require
#define PT_CAPTURE 0
#include "fan_indexed_vertex.glsl"
