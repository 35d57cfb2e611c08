#version 100
// Fixture for fp16-cancellation: 1 - (N.H)^2 near the highlight centre at
// mediump (the GGX artifact), reaching the divisor of Filament's D_GGX form;
// |cross(N, H)|^2 computes it without cancelling. A cancelled blend weight
// that reaches no divisor is not reported (only_feeding_divisor, default 1).
precision mediump float;

uniform float uRoughness;
varying vec3 vNormal;
varying vec3 vHalf;
varying float vLod;

void main() {
  vec3 N = normalize(vNormal);
  vec3 H = normalize(vHalf);
  float NoH = clamp(dot(N, H), 0.0, 1.0);
  float a = NoH * uRoughness;
  // expect-models: mali-400-mp,g6x30,sgx-54x
  // expect-not-models: tegra-k1,tegra-3
  // expect: fp16-cancellation
  float sinSq = 1.0 - NoH * NoH;
  float k = uRoughness / (sinSq + a * a);
  vec3 NxH = cross(N, H);
  float kExact = uRoughness / (dot(NxH, NxH) + a * a);
  float lod = clamp(vLod, 0.0, 1.0) * 3.0 + 1.0;
  float weight = 4.0 - lod;
  gl_FragColor = vec4(k * k, kExact * kExact, mix(NoH, a, weight), 1.0);
}
