#version 460
// Partial pre-integrated colouring of the silhouette draw against opaque context geometry: see
// fan_common.glsl (PT_SILHOUETTE, PT_CONTEXT_DEPTH).
#extension GL_GOOGLE_include_directive : require
#define PT_PREINTEGRATED 1
#define PT_CONTEXT_DEPTH 1
#define PT_SILHOUETTE 1
#include "fan_common.glsl"
