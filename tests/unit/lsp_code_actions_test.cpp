// The language server's quick fixes (analyzer/lsp/code_actions.cpp) on small
// documents: the suppression comment keeps the line's indentation, and the
// fp16-divisor-underflow floor raises a flushed guard or wraps the divisor.
#include <gtest/gtest.h>

#include "lsp/features.h"

namespace tierlint {
namespace {

Json Diagnostic(const std::string& rule, int line, int character) {
  return {{"source", "tierlint"},
          {"code", rule},
          {"range",
           {{"start", {{"line", line}, {"character", character}}},
            {"end", {{"line", line}, {"character", character}}}}}};
}

// The edit of the action whose title starts with `prefix`, or null.
Json EditOf(const Json& actions, const std::string& prefix) {
  for (const Json& a : actions)
    if (a["title"].get<std::string>().rfind(prefix, 0) == 0) return a["edit"]["changes"]["u"][0];
  return nullptr;
}

TEST(LspCodeActions, SuppressionGoesAboveTheLineWithItsIndentation) {
  const DocumentText text("void main() {\n    gl_FragColor = vec4(1.0);\n}\n");
  const Json actions =
      CodeActions(text, "u", Json::array({Diagnostic("tier-budget-exceeded", 1, 4)}));
  ASSERT_EQ(actions.size(), 1u);
  const Json edit = EditOf(actions, "Suppress");
  EXPECT_EQ(edit["newText"], "    // tierlint: disable-next-line tier-budget-exceeded\n");
  EXPECT_EQ(edit["range"]["start"], Json({{"line", 1}, {"character", 0}}));
}

TEST(LspCodeActions, DivisorFloorRaisesTheFlushedGuard) {
  const DocumentText text("  float g = a / max(d, 0.0000001); // 1e-9 in a comment\n");
  const Json actions =
      CodeActions(text, "u", Json::array({Diagnostic("fp16-divisor-underflow", 0, 14)}));
  const Json edit = EditOf(actions, "Raise the guard 0.0000001");
  ASSERT_TRUE(edit.is_object()) << actions.dump();
  EXPECT_EQ(edit["newText"], "1e-4");
  const int at = static_cast<int>(text.Line(0).find("0.0000001"));  // ASCII: bytes = UTF-16
  EXPECT_EQ(edit["range"]["start"]["character"], at);
  EXPECT_EQ(edit["range"]["end"]["character"], at + 9);
}

TEST(LspCodeActions, DivisorWithoutAGuardIsWrappedInMax) {
  const DocumentText text("  float q = n / (vX * vX) + tex2D;\n  s /= len.x;\n");
  const Json wrap_group =
      CodeActions(text, "u", Json::array({Diagnostic("fp16-divisor-underflow", 0, 12)}));
  const Json edit = EditOf(wrap_group, "Floor the divisor");
  ASSERT_TRUE(edit.is_object()) << wrap_group.dump();
  EXPECT_EQ(edit["newText"], "max((vX * vX), 1e-4)");
  const Json wrap_name =
      CodeActions(text, "u", Json::array({Diagnostic("fp16-divisor-underflow", 1, 2)}));
  EXPECT_EQ(EditOf(wrap_name, "Floor the divisor")["newText"], "max(len.x, 1e-4)");
}

TEST(LspCodeActions, OthersDiagnosticsAndCompileErrorsGetNone) {
  const DocumentText text("x\n");
  Json foreign = Diagnostic("fp16-divisor-underflow", 0, 0);
  foreign["source"] = "glslang";
  EXPECT_TRUE(
      CodeActions(text, "u", Json::array({foreign, Diagnostic("compile-error", 0, 0)})).empty());
}

}  // namespace
}  // namespace tierlint
