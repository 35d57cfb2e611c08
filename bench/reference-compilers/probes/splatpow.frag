#version 100
precision highp float;
varying vec4 v;
void main() { gl_FragColor = vec4(pow(vec3(v.x), vec3(v.y)), 1.0); }
