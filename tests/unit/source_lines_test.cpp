// ir::AttributedLines: where an instruction without an OpLine counts, on
// functions written out by hand (only the lines matter here, not the opcodes).
#include "ir/source_lines.h"

#include <gtest/gtest.h>

namespace tierlint::ir {
namespace {

constexpr Id kFile = 7;  // the OpString of the source file

// A block whose instructions have these line numbers (0 = no OpLine).
Block BlockOfLines(const std::vector<uint32_t>& lines) {
  Block block;
  for (uint32_t line : lines) {
    Instruction instruction;
    instruction.opcode = spv::OpFAdd;
    if (line) instruction.line = {kFile, line, 1};
    block.instructions.push_back(instruction);
  }
  return block;
}

std::vector<std::vector<uint32_t>> LineNumbers(const Function& function) {
  std::vector<std::vector<uint32_t>> out;
  for (const std::vector<SourceLine>& block : AttributedLines(function)) {
    out.emplace_back();
    for (const SourceLine& line : block) {
      EXPECT_TRUE(line.line == 0 || line.file == kFile);
      out.back().push_back(line.line);
    }
  }
  return out;
}

using Lines = std::vector<std::vector<uint32_t>>;

// The line numbers AttributedLines gives a function whose blocks have `lines`.
Lines Attributed(const Lines& lines) {
  Function f;
  for (const std::vector<uint32_t>& block : lines) f.blocks.push_back(BlockOfLines(block));
  return LineNumbers(f);
}

TEST(AttributedLines, LinedInstructionsKeepTheirLine) {
  EXPECT_EQ(Attributed({{3, 4, 4, 9}}), (Lines{{3, 4, 4, 9}}));
}

// spirv-opt's flattened `if (c) x = K;`: the select after OpNoLine, at the end
// of the block that computes c, counts on c's line.
TEST(AttributedLines, AfterOpNoLineTheLineBeforeInTheBlock) {
  EXPECT_EQ(Attributed({{31, 33, 0, 0}}), (Lines{{31, 33, 33, 33}}));
}

// A select or copy at a merge block's head feeds the statement that follows.
TEST(AttributedLines, AtABlocksHeadTheLineAfterInTheBlock) {
  EXPECT_EQ(Attributed({{20}, {0, 0, 36}}), (Lines{{20}, {36, 36, 36}}));
}

TEST(AttributedLines, ABlockWithNoLineTakesTheLastLineOfTheBlockBefore) {
  EXPECT_EQ(Attributed({{20, 22}, {0, 0}, {0}, {25}}), (Lines{{20, 22}, {22, 22}, {22}, {25}}));
}

TEST(AttributedLines, BeforeAnyLineTheFunctionsFirstLine) {
  EXPECT_EQ(Attributed({{0}, {0, 18, 19}}), (Lines{{18}, {18, 18, 19}}));
}

TEST(AttributedLines, AFunctionWithoutLinesKeepsNone) {
  EXPECT_EQ(Attributed({{0, 0}, {0}}), (Lines{{0, 0}, {0}}));
  Function f;
  f.blocks = {BlockOfLines({0})};
  EXPECT_FALSE(HasLine(AttributedLines(f)[0][0]));
}

}  // namespace
}  // namespace tierlint::ir
