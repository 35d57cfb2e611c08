#include "core/stage_times.h"

#include <sys/resource.h>
#include <time.h>

#include <atomic>
#include <cstdio>

namespace tierlint {
namespace {

constexpr size_t kStages = static_cast<size_t>(RunStage::kCount);

struct AtomicTotals {
  std::array<std::atomic<uint64_t>, kStages> cpu_ns{};
  std::array<std::atomic<uint64_t>, kStages> calls{};
};
AtomicTotals& ProcessTotals() {
  static AtomicTotals totals;
  return totals;
}

const char* StageName(size_t stage) {
  static const char* const kNames[kStages] = {"collect inputs",
                                              "read + hash inputs",
                                              "cache load",
                                              "variant dedup (preprocess)",
                                              "built-in tables warm-up",
                                              "macro bound",
                                              "own-language check + lifting",
                                              "glslang parse",
                                              "glslang link + SPIR-V",
                                              "spirv-opt",
                                              "loop unrolling",
                                              "worker calls (IPC)",
                                              "analyses + scores + rules",
                                              "cache store",
                                              "report assembly",
                                              "output"};
  return kNames[stage];
}

double Seconds(uint64_t ns) { return static_cast<double>(ns) / 1e9; }

double RusageSeconds(int who) {
  rusage usage{};
  if (getrusage(who, &usage) != 0) return 0;
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) / 1e6;
}

}  // namespace

uint64_t ThreadCpuNanoseconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<uint64_t>(now.tv_sec) * 1000000000u + static_cast<uint64_t>(now.tv_nsec);
}

StageTotals CurrentStageTotals() {
  StageTotals out;
  AtomicTotals& totals = ProcessTotals();
  for (size_t i = 0; i < kStages; ++i) {
    out.cpu_ns[i] = totals.cpu_ns[i].load(std::memory_order_relaxed);
    out.calls[i] = totals.calls[i].load(std::memory_order_relaxed);
  }
  return out;
}

void AddStageTotals(const StageTotals& totals) {
  AtomicTotals& process = ProcessTotals();
  for (size_t i = 0; i < kStages; ++i) {
    process.cpu_ns[i].fetch_add(totals.cpu_ns[i], std::memory_order_relaxed);
    process.calls[i].fetch_add(totals.calls[i], std::memory_order_relaxed);
  }
}

StageTotals StageTotalsSince(const StageTotals& before, const StageTotals& after) {
  StageTotals out;
  for (size_t i = 0; i < kStages; ++i) {
    out.cpu_ns[i] = after.cpu_ns[i] - before.cpu_ns[i];
    out.calls[i] = after.calls[i] - before.calls[i];
  }
  return out;
}

namespace {
// The timer whose span the next one nests in, per thread.
thread_local StageTimer* g_innermost_timer = nullptr;
}  // namespace

StageTimer::StageTimer(RunStage stage)
    : stage_(stage), start_ns_(ThreadCpuNanoseconds()), enclosing_(g_innermost_timer) {
  g_innermost_timer = this;
}

StageTimer::~StageTimer() {
  const uint64_t span = ThreadCpuNanoseconds() - start_ns_;
  AtomicTotals& totals = ProcessTotals();
  const auto i = static_cast<size_t>(stage_);
  totals.cpu_ns[i].fetch_add(span > nested_ns_ ? span - nested_ns_ : 0, std::memory_order_relaxed);
  totals.calls[i].fetch_add(1, std::memory_order_relaxed);
  if (enclosing_) enclosing_->nested_ns_ += span;
  g_innermost_timer = enclosing_;
}

std::string FormatStageTimes(const StageTotals& totals) {
  uint64_t sum = 0;
  for (uint64_t ns : totals.cpu_ns) sum += ns;
  std::string out = "time by stage (CPU seconds of the threads and workers that ran it):\n";
  char line[160];
  for (size_t i = 0; i < kStages; ++i) {
    if (totals.calls[i] == 0) continue;
    std::snprintf(
        line, sizeof line, "  %-30s %8llu calls %9.3f s %6.1f%%\n", StageName(i),
        static_cast<unsigned long long>(totals.calls[i]), Seconds(totals.cpu_ns[i]),
        sum ? 100.0 * static_cast<double>(totals.cpu_ns[i]) / static_cast<double>(sum) : 0.0);
    out += line;
  }
  std::snprintf(line, sizeof line,
                "  %-30s %15s %9.3f s (process: %.3f s, reaped workers: %.3f s)\n", "staged total",
                "", Seconds(sum), RusageSeconds(RUSAGE_SELF), RusageSeconds(RUSAGE_CHILDREN));
  out += line;
  return out;
}

}  // namespace tierlint
