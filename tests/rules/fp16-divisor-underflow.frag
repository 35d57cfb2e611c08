#version 100
// Fixture for fp16-divisor-underflow: a divisor floored at 1e-5 is floored at
// 0 at FP16; 1e-4 is safe. abs() and squares of a varying without a range
// annotation are [0, +inf] only because the varying is unknown: no evidence.
precision mediump float;

varying vec3 vNormal;
varying vec3 vView;
varying vec3 vLight;
varying float vX;

void main() {
  vec3 N = normalize(vNormal);
  float NoV = clamp(dot(N, normalize(vView)), 0.0, 1.0);
  float NoL = clamp(dot(N, normalize(vLight)), 0.0, 1.0);
  // expect-models: mali-400-mp,sgx-54x,mali-t760
  // expect-not-models: tegra-k1,tegra-3
  // expect: fp16-divisor-underflow
  float bad = NoL / max(4.0 * NoL * NoV, 0.00001);
  float good = NoL / max(4.0 * NoL * NoV, 0.0001);
  float unknown_abs = 1.0 / abs(vX);
  float unknown_square = 1.0 / (vX * vX);
  // expect: fp16-divisor-underflow
  float guarded_abs = 1.0 / max(abs(vX), 0.00001);
  gl_FragColor = vec4(bad, good, unknown_abs + unknown_square, guarded_abs);
}
