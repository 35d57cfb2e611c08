#version 100
// Fixture for unused-suppression: a suppression that matches no finding is
// reported at the comment; one that suppresses something is not; a name in it
// that is no rule id is reported at the name.
precision mediump float;

uniform sampler2D uAlbedo;
varying vec2 vUV;

void main() {
  vec3 c = texture2D(uAlbedo, vUV).rgb;
  // expect: unused-suppression
  // tierlint: disable-next-line pow-gamma-conversion
  vec3 squared = c * c;
  // tierlint: disable-next-line pow-gamma-conversion
  vec3 linear = pow(c, vec3(2.2));
  // expect: unused-suppression
  // tierlint: disable-line no-such-rule
  vec3 doubled = c + c;
  gl_FragColor = vec4(squared + linear + doubled, 1.0);
}
