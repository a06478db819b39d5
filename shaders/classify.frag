#version 460
// The classification of the fan draw that pulls its vertices (render.draw =
// "pull"): see classify_common.glsl.
#extension GL_GOOGLE_include_directive : require
#define PT_WRITE_THICK 0
#include "classify_common.glsl"
