#version 100
precision highp float;
#extension GL_GOOGLE_include_directive : enable
#include <mad_body.glsl>
varying vec4 v;
uniform vec4 k;
void main() { gl_FragColor = Mad(Mad(v, k, v), k, v); }
