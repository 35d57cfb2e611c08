// Where a run's time goes, stage by stage (`--time-stages`, like a compiler's
// -ftime-report): the CPU time of the thread that did each stage's work and
// how often it ran, summed over the run's threads and over the compiler worker
// processes, whose own totals come back with each reply
// (frontend/isolated_compiler.cpp). Always measured: a timer is two
// clock_gettime calls, and a stage runs a few times per file at most.
#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace tierlint {

enum class RunStage : uint8_t {
  kCollectInputs,     // walking the paths, finding configs
  kReadInputs,        // reading each file, hashing it for the cache key
  kCacheLoad,         // reading and decoding a cached result
  kVariants,          // preprocessing each variant to find identical ones
  kWarmUp,            // the worker spawner building glslang's built-in tables
  kMacroBound,        // the macro-expansion bound (frontend/macro_expansion.h)
  kLifting,           // ES / old GLSL: the own-language check and the lifting
  kGlslangParse,      // glslang parsing the shader (its built-ins the first time)
  kSpirvGeneration,   // glslang linking and emitting SPIR-V
  kOptimizer,         // spirv-opt's passes
  kLoopUnrolling,     // unrolling constant-trip loops (frontend/loop_unrolling.h)
  kIsolation,         // the parent's side of a worker call, less the worker's stages
  kAnalysisAndScore,  // IR, analyses, every model's score, the rules
  kCacheStore,        // encoding and writing a result to the cache
  kReport,            // assembling the run's report
  kOutput,            // rendering the chosen format and writing it
  kCount,
};

// One sample of every stage: CPU nanoseconds and calls.
struct StageTotals {
  std::array<uint64_t, static_cast<size_t>(RunStage::kCount)> cpu_ns{};
  std::array<uint64_t, static_cast<size_t>(RunStage::kCount)> calls{};
};

// The process's totals so far (thread-safe).
StageTotals CurrentStageTotals();
// Adds `totals` (another process's, or a difference) to the process's.
void AddStageTotals(const StageTotals& totals);
// `after - before`, stage by stage.
StageTotals StageTotalsSince(const StageTotals& before, const StageTotals& after);
// CPU nanoseconds of the calling thread.
uint64_t ThreadCpuNanoseconds();

// Adds the calling thread's CPU time from construction to destruction to
// `stage`, less the time of the timers nested in it on the same thread: each
// stage's figure is its own work, and the stages add up to the whole.
class StageTimer {
 public:
  explicit StageTimer(RunStage stage);
  ~StageTimer();
  StageTimer(const StageTimer&) = delete;
  StageTimer& operator=(const StageTimer&) = delete;

 private:
  RunStage stage_;
  uint64_t start_ns_;
  uint64_t nested_ns_ = 0;
  StageTimer* enclosing_;
};

// The table `--time-stages` prints: each stage that ran, its calls, CPU
// seconds and share of the whole, then the total beside the process's CPU
// time as getrusage gives it (self and reaped workers).
std::string FormatStageTimes(const StageTotals& totals);

}  // namespace tierlint
