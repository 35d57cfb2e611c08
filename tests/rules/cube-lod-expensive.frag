#version 100
#extension GL_EXT_shader_texture_lod : require
// Fixture for cube-lod-expensive: a per-pixel LOD on a cube map is 4x a
// constant-LOD read on PowerVR (data: nonconstant_lod_multiplier 4); literal
// LODs are not reported; Mali-T760 (multipliers 1) is never listed. GLSL ES
// 1.00 with the extension, so that the ES 2.0 SGX runs it too.
precision mediump float;

uniform samplerCube uEnvCube;
uniform sampler2D uRoughness;
varying vec3 vReflect;
varying vec2 vUV;

void main() {
  float r = texture2D(uRoughness, vUV).a;
  // expect-models: g6x30,g6x50,sgx-54x
  // expect-not-models: mali-t760,adreno-3x0,mali-400-mp
  // expect: cube-lod-expensive
  vec3 glossy = textureCubeLodEXT(uEnvCube, vReflect, r * 6.0).rgb;
  vec3 sharp = textureCubeLodEXT(uEnvCube, vReflect, 0.0).rgb;
  vec3 blurred = textureCubeLodEXT(uEnvCube, vReflect, 6.0).rgb;
  gl_FragColor = vec4(glossy + mix(sharp, blurred, r), 1.0);
}
