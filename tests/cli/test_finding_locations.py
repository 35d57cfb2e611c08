"""Where findings point: the call a rule is about, not an identifier that
contains its name nor a comment before it."""
import os

from cli_util import check, finish, run_json, temp_dir

tmp = temp_dir()
shader = os.path.join(tmp, "locations.frag")
with open(shader, "w") as f:
    f.write("""#version 100
precision mediump float;
uniform sampler2D uAlbedo;
varying vec2 vUV;
void main() {
  vec3 c = texture2D(uAlbedo, vUV).rgb;
  vec3 power = pow(c, vec3(2.2));
  /* pow(c, 2.2) */ vec3 d = pow (c, vec3(0.4545));
  // tierlint: disable-line no-such-rule
  vec3 e = c * c;
  // tierlint: disable-next-line pow-gama-conversion, complex-op-pressure
  vec3 g = c;
  gl_FragColor = vec4(power + d + e + g, 1.0);
}
""")
rc, report, err = run_json("lint", shader, "--gpu", "mali-400-mp", "--format", "json",
                           "--fail-on", "never", "--no-cache")
findings = report["findings"]


def at(rule, line):
    return [(f["column"], f["message"]) for f in findings if f["rule"] == rule and f["line"] == line]


check([c for c, _ in at("pow-gamma-conversion", 7)] == [16],
      f"pow() is reported at the call, not at `power`: {at('pow-gamma-conversion', 7)}")
check([c for c, _ in at("pow-gamma-conversion", 8)] == [30],
      f"a pow in a comment before the call is not the call: {at('pow-gamma-conversion', 8)}")

finish("finding locations")
