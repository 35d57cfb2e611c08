// compile-error: an input tierlint could not analyze because the front end
// (preprocessor, glslang, spirv-val) refused it at a line of a file. Not a lint
// rule — no check, not configurable, never suppressed or baselined: it names
// what the SARIF results, `tierlint explain` and docs/rules/ say about such
// an error, as clang-tidy's `clang-diagnostic-error` does for compiler errors.
#include "rules/rules.h"

namespace tierlint {

RuleInfo CompileErrorInfo() {
  RuleInfo info;
  info.id = "compile-error";
  info.summary = "a shader that does not compile (or preprocess), at the compiler's line";
  info.default_severity = Severity::kError;
  info.what_it_flags =
      "Every error the front end gives an input at a line of a file: glslang's syntax and type "
      "errors in the shader's own language, preprocessor errors (an `#include` that cannot be "
      "found or is refused, `#error`, a macro expansion over `--max-macro-expansion`), an error "
      "in a preamble file (at the preamble's line). In SARIF each is an error-level result at "
      "the compiler's file, line and column (the same error from several variants once), "
      "besides the run's `toolExecutionNotifications`; an input error that points at no line (a "
      "`.spv` file spirv-val refuses, a missing or too large file, a time-out) is only a "
      "notification. Either way the run exits 2.";
  info.why =
      "A shader that does not compile runs on no GPU, and tierlint has measured nothing of it: "
      "its cycles, registers and hazards are unknown on every model, so no budget or rule can "
      "pass it. Code scanning shows results as alerts and notifications only on the tool's "
      "status page: without a result at the line, a pull request that breaks a shader would "
      "show no alert where it broke it.";
  info.example =
      "#version 300 es\nprecision mediump float;\nout vec4 color;\nvoid main() {\n"
      "  color = vec4(undefined_thing);  // error: 'undefined_thing' : undeclared identifier\n}";
  info.instead =
      "Fix the error where the compiler points; for an `#include`, pass the folder with `-I` "
      "or the config's `\"include_dirs\"`. It cannot be turned off or suppressed: an input "
      "tierlint cannot compile is an error whatever the config says.";
  info.models_affected = "Every model: the shader is analyzed on none.";
  return info;
}

}  // namespace tierlint
