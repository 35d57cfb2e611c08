#include "frontend/loop_unrolling.h"

#include <algorithm>
#include <cstring>
#include <regex>
#include <unordered_set>

#include <spirv-tools/libspirv.hpp>
#include <spirv-tools/optimizer.hpp>

#include "frontend/optimizer_passes.h"
#include "ir/loops.h"
#include "ir/spirv_reader.h"

namespace tierlint {
namespace {

constexpr uint32_t kHeaderWords = 5;
constexpr const char* kProcessedPrefix = "tierlint: unrolled ";

// How many loops the module still has (unrolling removes the ones it did).
size_t LoopCount(const ir::Module& module) {
  size_t count = 0;
  for (const ir::Function& function : module.functions)
    for (const ir::Block& block : function.blocks) count += block.is_loop_header ? 1 : 0;
  return count;
}

// Words of a literal string, NUL-terminated and padded to a word.
std::vector<uint32_t> StringWords(const std::string& text) {
  std::vector<uint32_t> out(text.size() / 4 + 1, 0);
  std::memcpy(out.data(), text.data(), text.size());
  return out;
}

// True for the opcodes that precede OpModuleProcessed in a module's layout
// (capabilities, extensions, imports, memory model, entry points, execution
// modes, strings, sources and names).
bool PrecedesModuleProcessed(uint32_t opcode) {
  switch (opcode) {
    case spv::OpCapability:
    case spv::OpExtension:
    case spv::OpExtInstImport:
    case spv::OpMemoryModel:
    case spv::OpEntryPoint:
    case spv::OpExecutionMode:
    case spv::OpExecutionModeId:
    case spv::OpString:
    case spv::OpSourceExtension:
    case spv::OpSource:
    case spv::OpSourceContinued:
    case spv::OpName:
    case spv::OpMemberName:
    case spv::OpModuleProcessed:
      return true;
    default:
      return false;
  }
}

void RecordUnrolled(std::vector<uint32_t>* words, int count) {
  const std::vector<uint32_t> text =
      StringWords(kProcessedPrefix + std::to_string(count) + " constant-trip loops");
  size_t at = kHeaderWords;
  while (at < words->size()) {
    const uint32_t length = (*words)[at] >> 16, opcode = (*words)[at] & 0xffff;
    if (length == 0 || !PrecedesModuleProcessed(opcode)) break;
    at += length;
  }
  std::vector<uint32_t> instruction;
  instruction.push_back(static_cast<uint32_t>((text.size() + 1) << 16) | spv::OpModuleProcessed);
  instruction.insert(instruction.end(), text.begin(), text.end());
  words->insert(words->begin() + static_cast<std::ptrdiff_t>(std::min(at, words->size())),
                instruction.begin(), instruction.end());
}

}  // namespace

int UnrollConstantTripLoops(std::vector<uint32_t>* words, spv_target_env env,
                            const UnrollLimits& limits) {
  // Most shaders have no loop: a scan for OpLoopMerge spares them reading the module.
  if (!ir::ContainsOpcode(*words, spv::OpLoopMerge)) return 0;
  auto module = ir::ReadSpirv(*words);
  if (!module) return 0;
  // The headers of the loops to unroll, by label id.
  std::unordered_set<uint32_t> headers;
  for (const ir::Function& function : module->functions) {
    for (const LoopInfo& loop : FindLoops(*module, function)) {
      if (!loop.trip_count || *loop.trip_count > limits.max_trip_count) continue;
      uint64_t instructions = 0;
      for (uint32_t b : loop.blocks) instructions += function.blocks[b].instructions.size();
      if (instructions * *loop.trip_count > limits.max_unrolled_instructions) continue;
      headers.insert(function.blocks[loop.header].label);
    }
  }
  if (headers.empty()) return 0;

  // Ask for the unroll with the loop's control mask (the unroller only unrolls
  // loops that carry the hint); a loop marked DontUnroll, or with control
  // parameters, is left as written.
  std::vector<uint32_t> marked = *words;
  uint32_t current_label = 0;
  size_t marked_count = 0;
  for (size_t at = kHeaderWords; at < marked.size();) {
    const uint32_t length = marked[at] >> 16, opcode = marked[at] & 0xffff;
    if (length == 0 || at + length > marked.size()) break;
    if (opcode == spv::OpLabel && length >= 2) current_label = marked[at + 1];
    if (opcode == spv::OpLoopMerge && length == 4 && headers.count(current_label) &&
        (marked[at + 3] & ~static_cast<uint32_t>(spv::LoopControlUnrollMask)) == 0) {
      marked[at + 3] = spv::LoopControlUnrollMask;
      ++marked_count;
    }
    at += length;
  }
  if (marked_count == 0) return 0;

  spvtools::Optimizer optimizer(env);
  optimizer.SetMessageConsumer(
      [](spv_message_level_t, const char*, const spv_position_t&, const char*) {});
  optimizer.RegisterPass(spvtools::CreateLoopUnrollPass(/*fully_unroll=*/true));
  optimizer.RegisterPassesFromFlags(PostUnrollPassFlags());
  spvtools::OptimizerOptions options;
  options.set_run_validator(false);
  std::vector<uint32_t> unrolled;
  if (!optimizer.Run(marked.data(), marked.size(), &unrolled, options)) return 0;
  spvtools::SpirvTools tools(env);
  tools.SetMessageConsumer(
      [](spv_message_level_t, const char*, const spv_position_t&, const char*) {});
  // The unroller must not make a module invalid. (The module before it need not
  // pass spirv-val: glslang's OpenGL-semantics output can hold a bool in a
  // uniform block, which the validator's universal environment refuses.)
  if (!tools.Validate(unrolled) && tools.Validate(*words)) return 0;
  auto after = ir::ReadSpirv(unrolled);
  if (!after) return 0;
  const size_t before_loops = LoopCount(*module), after_loops = LoopCount(*after);
  if (after_loops >= before_loops) return 0;
  const int count = static_cast<int>(before_loops - after_loops);
  RecordUnrolled(&unrolled, count);
  *words = std::move(unrolled);
  return count;
}

int UnrolledLoopCount(const std::vector<std::string>& processed) {
  static const std::regex kRecord(R"(^tierlint: unrolled (\d+) constant-trip loops$)");
  int count = 0;
  for (const std::string& text : processed) {
    std::smatch m;
    if (std::regex_match(text, m, kRecord)) count += std::stoi(m[1].str());
  }
  return count;
}

}  // namespace tierlint
