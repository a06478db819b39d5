#version 460
// The silhouette draw's vertex stage, also recording each vertex id's clip
// position for the raster-only baseline: see fan_silhouette_vertex.glsl.
#extension GL_GOOGLE_include_directive : require
#define PT_CAPTURE 1
#include "fan_silhouette_vertex.glsl"
