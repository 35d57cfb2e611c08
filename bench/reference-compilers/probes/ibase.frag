#version 300 es
precision highp float;
precision highp int;
flat in ivec4 v;
out vec4 o;
void main() { o = vec4(float(v.x * v.y + v.z)); }
