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

TEST(AttributedLines, LinedInstructionsKeepTheirLine) {
  Function f;
  f.blocks = {BlockOfLines({3, 4, 4, 9})};
  EXPECT_EQ(LineNumbers(f), (std::vector<std::vector<uint32_t>>{{3, 4, 4, 9}}));
}

// spirv-opt's flattened `if (c) x = K;`: the select after OpNoLine, at the end
// of the block that computes c, counts on c's line.
TEST(AttributedLines, AfterOpNoLineTheLineBeforeInTheBlock) {
  Function f;
  f.blocks = {BlockOfLines({31, 33, 0, 0})};
  EXPECT_EQ(LineNumbers(f), (std::vector<std::vector<uint32_t>>{{31, 33, 33, 33}}));
}

// A select or copy at a merge block's head feeds the statement that follows.
TEST(AttributedLines, AtABlocksHeadTheLineAfterInTheBlock) {
  Function f;
  f.blocks = {BlockOfLines({20}), BlockOfLines({0, 0, 36})};
  EXPECT_EQ(LineNumbers(f), (std::vector<std::vector<uint32_t>>{{20}, {36, 36, 36}}));
}

TEST(AttributedLines, ABlockWithNoLineTakesTheLastLineOfTheBlockBefore) {
  Function f;
  f.blocks = {BlockOfLines({20, 22}), BlockOfLines({0, 0}), BlockOfLines({0}), BlockOfLines({25})};
  EXPECT_EQ(LineNumbers(f), (std::vector<std::vector<uint32_t>>{{20, 22}, {22, 22}, {22}, {25}}));
}

TEST(AttributedLines, BeforeAnyLineTheFunctionsFirstLine) {
  Function f;
  f.blocks = {BlockOfLines({0}), BlockOfLines({0, 18, 19})};
  EXPECT_EQ(LineNumbers(f), (std::vector<std::vector<uint32_t>>{{18}, {18, 18, 19}}));
}

TEST(AttributedLines, AFunctionWithoutLinesKeepsNone) {
  Function f;
  f.blocks = {BlockOfLines({0, 0}), BlockOfLines({0})};
  EXPECT_EQ(LineNumbers(f), (std::vector<std::vector<uint32_t>>{{0, 0}, {0}}));
  EXPECT_FALSE(HasLine(AttributedLines(f)[0][0]));
}

}  // namespace
}  // namespace tierlint::ir
