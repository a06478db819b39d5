#version 460
// Average colouring of the silhouette draw: see fan_common.glsl (PT_SILHOUETTE).
#extension GL_GOOGLE_include_directive : require
#define PT_PREINTEGRATED 0
#define PT_SILHOUETTE 1
#include "fan_common.glsl"
