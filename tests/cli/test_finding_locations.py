"""Where findings point: the call a rule is about (not an identifier that
contains its name, not a comment before it), and suppression comments whose
rule names are no rules, at the name."""
import os

from cli_util import check, finish, run_json, temp_dir

tmp = temp_dir()
shader = os.path.join(tmp, "locations.frag")
with open(shader, "w") as f:
    f.write("""#version 100
precision mediump float;
uniform sampler2D uAlbedo;
varying vec2 vUV;
/* The old version:
void main() { gl_FragColor = vec4(1.0); }
*/
void main() {
  vec3 c = texture2D(uAlbedo, vUV).rgb;
  vec3 power = pow(c, vec3(2.2));
  /* pow(c, 2.2) */ vec3 d = pow (c, vec3(0.4545));
  // tierlint: disable-line no-such-rule
  vec3 e = c * c;
  // tierlint: disable-next-line pow-gama-conversion, complex-op-pressure
  vec3 g = c;
  /* tierlint: disable-line pow-gamma-conversion */ vec3 h = pow(c * 0.5, vec3(2.2));
  gl_FragColor = vec4(power + d + e + g + h, 1.0);
}
""")
rc, report, err = run_json("lint", shader, "--gpu", "mali-400-mp", "--format", "json",
                           "--fail-on", "never", "--no-cache")
findings = report["findings"]


def at(rule, line):
    return [(f["column"], f["message"]) for f in findings if f["rule"] == rule and f["line"] == line]


whole = [(f["line"], f["column"]) for f in findings if f["rule"] == "alu-tex-imbalance"]
check(whole and all(w == (8, 1) for w in whole),
      f"whole-shader findings go to main(), not to one in a comment: {whole}")
check([c for c, _ in at("pow-gamma-conversion", 10)] == [16],
      f"pow() is reported at the call, not at `power`: {at('pow-gamma-conversion', 10)}")
check([c for c, _ in at("pow-gamma-conversion", 11)] == [30],
      f"a pow in a comment before the call is not the call: {at('pow-gamma-conversion', 11)}")

typo = at("unused-suppression", 12)
check(len(typo) == 1 and typo[0][0] == 29 and
      typo[0][1] == "'no-such-rule' is not a tierlint rule",
      f"a name that is no rule is called out at the name: {typo}")
near = at("unused-suppression", 14)
check((34, "'pow-gama-conversion' is not a tierlint rule; did you mean 'pow-gamma-conversion'?")
      in near, f"a near miss gets a suggestion: {near}")
# The real rule it also names suppresses nothing there either: reported at the comment.
check((3, "this tierlint suppression comment suppresses nothing") in near and len(near) == 2,
      f"the comment's other, real rule is still reported unused, at the comment: {near}")
# A block-comment suppression in front of the code on its line works like `//`.
check(not at("pow-gamma-conversion", 16) and not at("unused-suppression", 16),
      f"/* tierlint: disable-line RULE */ suppresses on its line: {at('pow-gamma-conversion', 16)}")
finish("finding locations")
