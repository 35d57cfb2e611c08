#version 100
precision highp float;
varying vec4 v;
void main() { gl_FragColor = vec4(acos(v.x * v.y + v.z)); }
