# tierlint as a pre-commit hook: lints the shader files a commit changes.
# The tierlint binary must be on PATH (build it with scripts/build.sh and put
# build/analyzer/ on PATH, or install it).
- id: tierlint
  name: tierlint (mobile GPU shader cost lint)
  description: Lints changed shaders against every mobile GPU model; fails on error-level findings.
  entry: tierlint lint --quiet --fail-on error
  language: system
  # Files whose name says the stage (x.frag, x.frag.glsl, .spv). A bare .glsl is
  # usually an include and .hlsl needs --stage / --entry: see the README to add them.
  files: '\.(vert|frag|comp|geom|tesc|tese|vs|fs|cs|gs|vsh|fsh|csh)(\.glsl)?$|\.spv$'
  exclude: '(^|/)include/'
  pass_filenames: true
  require_serial: true
