#version 100
precision highp float;
varying vec4 v;
void main() { gl_FragColor = vec4(atan(v.x * v.y + v.z)); }
