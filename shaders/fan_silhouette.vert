#version 460
// The silhouette draw's vertex stage: see fan_silhouette_vertex.glsl.
#extension GL_GOOGLE_include_directive : require
#define PT_CAPTURE 0
#include "fan_silhouette_vertex.glsl"
