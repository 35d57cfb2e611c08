// Per-stage timings of the pipeline on a bundled shader: front end (lift +
// glslang + spirv-opt), IR reading + analyses, and scoring on one vs all models.
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>

#include "core/json.h"
#include "cost/cost_engine.h"
#include "driver/inputs.h"
#include "ir/spirv_reader.h"
#include "models/gpu_model.h"
#include "reports/profile_json.h"
#include "reports/score_json.h"

namespace tierlint {
namespace {

std::string ReadShader(const std::string& name) {
  std::ifstream in(std::string(TIERLINT_SOURCE_DIR) + "/shaders/" + name);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const std::string kPath = std::string(TIERLINT_SOURCE_DIR) + "/shaders/brdf/proposed.frag";

void BM_FrontEnd(benchmark::State& state) {
  const std::string source = ReadShader("brdf/proposed.frag");
  for (auto _ : state) {
    CompiledShader compiled = Compile({kPath, source, Stage::kFragment, SourceKind::kGlsl}, {});
    benchmark::DoNotOptimize(compiled.spirv.data());
  }
}
BENCHMARK(BM_FrontEnd)->Unit(benchmark::kMillisecond);

void BM_Analyses(benchmark::State& state) {
  const std::string source = ReadShader("brdf/proposed.frag");
  CompiledShader compiled = Compile({kPath, source, Stage::kFragment, SourceKind::kGlsl}, {});
  for (auto _ : state) {
    auto analysis = ShaderAnalysis::Create(compiled.spirv, Stage::kFragment);
    benchmark::DoNotOptimize(analysis.value()->profile());
    benchmark::DoNotOptimize(analysis.value()->register_pressure());
  }
}
BENCHMARK(BM_Analyses)->Unit(benchmark::kMicrosecond);

void BM_Score(benchmark::State& state) {
  const std::string source = ReadShader("brdf/proposed.frag");
  auto input = AnalyzeSource(kPath, source, Stage::kFragment, SourceKind::kGlsl, {});
  auto models = LoadModels();
  const size_t count = state.range(0) == 0 ? models->models.size() : 1;
  for (auto _ : state) {
    for (size_t i = 0; i < count; ++i) {
      const GpuModel& m = models->models[i];
      benchmark::DoNotOptimize(ScoreOnModel(*input.analysis, m, models->budget(m.tier)));
    }
  }
  state.SetLabel(count == 1 ? "one model" : "all models");
}
BENCHMARK(BM_Score)->Arg(1)->Arg(0)->Unit(benchmark::kMicrosecond);

// A report's bulk: one input's profile and its scores on every model (the
// per-line tables included), written as analyze --format json writes it
// (Arg 1) or as nlohmann's dump(2) would (Arg 0).
void BM_WriteReport(benchmark::State& state) {
  const std::string source = ReadShader("brdf/proposed.frag");
  auto input = AnalyzeSource(kPath, source, Stage::kFragment, SourceKind::kGlsl, {});
  auto models = LoadModels();
  Json entry;
  entry["profile"] = ProfileToJson(*input.analysis);
  Json gpus = Json::array();
  for (const GpuModel& m : models->models)
    gpus.push_back(ScoreToJson(ScoreOnModel(*input.analysis, m, models->budget(m.tier)), kPath));
  entry["gpus"] = std::move(gpus);
  const Json report = {{"inputs", Json::array({entry, entry, entry, entry})}};
  size_t bytes = 0;
  for (auto _ : state) {
    const std::string text = state.range(0)
                                 ? DumpReadable(report)
                                 : report.dump(2, ' ', false, Json::error_handler_t::replace);
    bytes = text.size();
    benchmark::DoNotOptimize(text.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * bytes));
  state.SetLabel(state.range(0) ? "DumpReadable" : "dump(2)");
}
BENCHMARK(BM_WriteReport)->Arg(1)->Arg(0)->Unit(benchmark::kMicrosecond);

void BM_LoadModels(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(LoadModels());
}
BENCHMARK(BM_LoadModels)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace tierlint
