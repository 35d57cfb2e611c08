#version 100
// Fixture for vector-lanes-wasted: the seed's "avoid multiplying two 4
// component vectors, if you going to use only 3 components in the end": mat4 *
// vec4 with only .xyz used costs a fourth row on scalar GPUs whose compiler
// keeps dead lanes (PowerVR Rogue); not on Tegra K1/X1 or Adreno 3xx/4xx (they
// drop them) nor on vec4 pipes.
attribute vec4 aPosition;
attribute vec3 aNormal;
uniform mat4 uModel;
uniform mat4 uViewProjection;
uniform mat3 uNormalMatrix;
varying vec3 vNormal;

void main() {
  // expect-models: g6x30,g6x50
  // expect-not-models: tegra-k1,tegra-x1,adreno-3x0,adreno-305,mali-t760,sgx-54x
  // expect: vector-lanes-wasted
  vNormal = normalize((uModel * vec4(aNormal, 0.0)).xyz);
  vec3 exact = uNormalMatrix * aNormal;
  gl_Position = uViewProjection * (uModel * aPosition) + vec4(exact * 0.0, 0.0);
}
