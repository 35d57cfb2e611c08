// Fuzz target (b): arbitrary bytes as a .spv file. The IR reader must never
// read out of bounds on anything (it runs in-process on the raw bytes); then
// the product's path: spirv-val and spirv-opt (in a worker, see
// fuzz_common.h) and every analysis of what the validator accepts, with and
// without optimization.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "fuzz_common.h"
#include "ir/spirv_reader.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  tierlint::fuzz::Initialize();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace tierlint;
  if (size > 256 * 1024) return 0;
  // An exact-size word buffer, so that ASan sees any read past its end.
  std::vector<uint32_t> words(size / 4);
  if (!words.empty()) std::memcpy(words.data(), data, words.size() * 4);
  auto module = ir::ReadSpirv(words);
  if (module) {
    for (const ir::Function& f : module->functions)
      for (const ir::Block& b : f.blocks) (void)b.terminator();
  }

  const std::string bytes(reinterpret_cast<const char*>(data), size);
  for (bool optimize : {false, true}) {
    CompileOptions options;
    options.optimize = optimize;
    options.isolation = fuzz::Pool();
    for (Stage stage : {Stage::kFragment, Stage::kVertex}) {
      AnalyzedInput input = AnalyzeSource("fuzz.spv", bytes, stage, SourceKind::kSpirv, options);
      fuzz::RecordContained(input, data, size);
      if (!input.analysis) break;  // rejected: the same for every stage
      fuzz::ExerciseAnalysis(*input.analysis, input);
    }
  }
  return 0;
}
