#version 100
// N multiply-adds, N given by the reference row's variant (-D N=...).
precision highp float;
varying vec4 v;
uniform vec4 k;
void main() {
  vec4 x = v;
  for (int i = 0; i < N; i++) x = x * k + v;
  gl_FragColor = x;
}
