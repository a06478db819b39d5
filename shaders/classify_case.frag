#version 460
// The classification of the silhouette draw (render.draw = "silhouette"): classify_common.glsl, also writing
// each tet's case word with the sliver-fan test (its record gather, draw_records.frag, makes the thick vertex).
#extension GL_GOOGLE_include_directive : require
#define PT_WRITE_THICK 2
#include "classify_common.glsl"
