// The macro expansion limit: exact bounds on chains of object-like and
// function-like macros, cycles, #if expressions, includes, and no limit at 0.
#include "frontend/macro_expansion.h"

#include <gtest/gtest.h>

#include <string>

namespace tierlint {
namespace {

// `levels` macros, each using the previous one twice: M<levels> is 2^levels
// copies of M0's two tokens.
std::string Doubling(int levels, const std::string& use) {
  std::string text = "#define M0 x+\n";
  for (int i = 1; i <= levels; ++i)
    text += "#define M" + std::to_string(i) + " M" + std::to_string(i - 1) + " M" +
            std::to_string(i - 1) + "\n";
  return text + use;
}

std::optional<Diagnostic> Check(const std::string& text, uint64_t limit) {
  return FindOversizedMacroUse({{"a.frag", text}}, limit);
}

TEST(MacroExpansion, ExponentialChainIsRefusedAtItsUseWithTheExactCount) {
  const std::string text = Doubling(10, "void main() { float y = M10 1.0; }\n");
  auto d = Check(text, 2047);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->location.file, "a.frag");
  EXPECT_EQ(d->location.line, 12);
  EXPECT_EQ(d->location.column, 25);
  EXPECT_NE(d->message.find("'M10' expands to up to 2048 tokens"), std::string::npos) << d->message;
  ASSERT_FALSE(d->notes.empty());
  EXPECT_NE(d->notes[0].find("'M10' uses 'M9' 2 times"), std::string::npos) << d->notes[0];
  EXPECT_FALSE(Check(text, 2048).has_value());
}

TEST(MacroExpansion, NoLimitAtZeroAndNoMacrosNoWork) {
  EXPECT_FALSE(Check(Doubling(60, "float y = M60;\n"), 0).has_value());
  EXPECT_FALSE(Check("void main() { float x = 1.0; }\n", 1).has_value());
}

TEST(MacroExpansion, SizesSaturateInsteadOfOverflowing) {
  auto d = Check(Doubling(100, "float y = M100;\n"), 1000);
  ASSERT_TRUE(d.has_value());
  EXPECT_NE(d->message.find("more than 2^62"), std::string::npos) << d->message;
}

TEST(MacroExpansion, FunctionLikeMacrosMultiplyTheirArguments) {
  // D(x) doubles its argument: four nested calls make 16 copies of `a`.
  const std::string text = "#define D(x) x x\nfloat y = D(D(D(D(a))));\n";
  EXPECT_TRUE(Check(text, 15).has_value());
  EXPECT_FALSE(Check(text, 16).has_value());
  // Q(x) = D(D(x)) in its body: 4 copies per call, 64 for three nested calls.
  const std::string nested = "#define D(x) x x\n#define Q(x) D(D(x))\nfloat y = Q(Q(Q(a)));\n";
  EXPECT_TRUE(Check(nested, 63).has_value());
  EXPECT_FALSE(Check(nested, 64).has_value());
  // The largest argument counts: P(a, b) = a b a with a 3-token argument.
  const std::string two = "#define P(a, b) a b a\nfloat y = P(u + v, w);\n";
  EXPECT_FALSE(Check(two, 9).has_value());
  EXPECT_TRUE(Check(two, 8).has_value());
}

TEST(MacroExpansion, AFunctionLikeNameWithoutParenthesesIsOneToken) {
  EXPECT_FALSE(Check("#define D(x) x x x x x x\nfloat D = 1.0;\n", 1).has_value());
}

TEST(MacroExpansion, RecursiveMacrosEndWithoutExpandingThemselves) {
  EXPECT_FALSE(Check("#define A B B\n#define B A A\nfloat A = 1.0;\n", 4).has_value());
  EXPECT_TRUE(Check("#define A B B\n#define B A A\nfloat A = 1.0;\n", 3).has_value());
}

TEST(MacroExpansion, IfExpressionsAreExpandedButDefinedIsNot) {
  EXPECT_TRUE(Check(Doubling(12, "#if M12\n#endif\n"), 1000).has_value());
  EXPECT_FALSE(Check(Doubling(12, "#if defined(M12) || defined M12\n#endif\n"), 1000).has_value());
  // A directive that is not #if/#elif expands nothing.
  EXPECT_FALSE(Check(Doubling(12, "#ifdef M12\n#endif\n"), 1000).has_value());
}

TEST(MacroExpansion, CommentsAndContinuationsAreTokenizedAsThePreprocessorDoes) {
  // The continued body is 4 tokens; the commented-out use is no use.
  const std::string text =
      "#define A \\\n  b b /* c c c */ b b // d d\n// A A A\n/* A\nA */ float y = A;\n";
  EXPECT_FALSE(Check(text, 4).has_value());
  auto d = Check(text, 3);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->location.line, 5);
  EXPECT_EQ(d->location.column, 16);
}

TEST(MacroExpansion, MacrosOfAnIncludedFileCountAndTheirUsesAreReportedThere) {
  const std::string header = Doubling(12, "float from_header = M12;\n");
  auto d = FindOversizedMacroUse({{"", "#define EXTRA 1\n"},
                                  {"main.frag", "#include \"h.glsl\"\nfloat y = M3;\n"},
                                  {"h.glsl", header}},
                                 1000);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->location.file, "h.glsl");
  EXPECT_EQ(d->location.line, 14);
  // The preamble (text without a path) defines macros but is never reported.
  EXPECT_FALSE(FindOversizedMacroUse(
                   {{"", Doubling(12, "float y = M12;\n")}, {"main.frag", "float y = M1;\n"}}, 1000)
                   .has_value());
}

}  // namespace
}  // namespace tierlint
