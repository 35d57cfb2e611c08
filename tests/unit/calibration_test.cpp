// Calibration: the reference readers, the agreement statistics on hand-made
// data with known answers, the fit recovering numbers from data a known model
// generated, and a whole run on a small fixture.
#include <cmath>
#include <map>

#include "calibration/fit.h"
#include "calibration/json_report.h"
#include "calibration/reference.h"
#include "calibration/runner.h"
#include "calibration/statistics.h"
#include "calibration/text_report.h"
#include "test_util.h"

namespace tierlint {
namespace {

using testing::AnalyzeOk;

std::string DataDir() { return testing::SourceDir() + "/tests/data/calibration"; }

// ---- statistics -------------------------------------------------------------

TEST(CalibrationStatistics, PerfectOrderIsOne) {
  EXPECT_DOUBLE_EQ(SpearmanRho({1, 2, 3, 4, 5}, {10, 20, 30, 40, 50}), 1.0);
  // Rank correlation sees only the order: any increasing map is perfect.
  EXPECT_DOUBLE_EQ(SpearmanRho({1, 2, 3, 4}, {1, 8, 27, 1000}), 1.0);
}

TEST(CalibrationStatistics, ReversedOrderIsMinusOne) {
  EXPECT_DOUBLE_EQ(SpearmanRho({1, 2, 3, 4, 5}, {5, 4, 3, 2, 1}), -1.0);
}

TEST(CalibrationStatistics, TiesShareTheirMeanRank) {
  const std::vector<double> ranks = FractionalRanks({10, 20, 20, 5});
  EXPECT_EQ(ranks, (std::vector<double>{2, 3.5, 3.5, 1}));
  // Ranks {1, 2.5, 2.5, 4} against {1, 2, 3, 4}: cov 4.5, variances 4.5 and 5,
  // rho = 4.5 / sqrt(22.5) = 3 / sqrt(10).
  EXPECT_NEAR(SpearmanRho({1, 2, 2, 3}, {1, 2, 3, 4}), 3.0 / std::sqrt(10.0), 1e-12);
}

TEST(CalibrationStatistics, ConstantSideIsUndefined) {
  EXPECT_TRUE(std::isnan(SpearmanRho({3, 3, 3}, {1, 2, 3})));
  EXPECT_TRUE(std::isnan(SpearmanRho({1}, {1})));
}

TEST(CalibrationStatistics, RelativeErrorAndMedian) {
  EXPECT_DOUBLE_EQ(RelativeError(90, 100), 0.1);
  EXPECT_DOUBLE_EQ(RelativeError(0, 0), 0.0);
  EXPECT_DOUBLE_EQ(RelativeError(1, 0), 1.0);  // counts below one count as one
  EXPECT_DOUBLE_EQ(Median({3, 1, 2}), 2.0);
  EXPECT_DOUBLE_EQ(Median({4, 1, 3, 2}), 2.5);
  EXPECT_TRUE(std::isnan(Median({})));
}

TEST(CalibrationStatistics, CompareGivesBiasAndError) {
  // The model is half the reference everywhere: perfect order, 50% off, ratio 0.5.
  const Agreement a = Compare({5, 10, 20}, {10, 20, 40});
  EXPECT_EQ(a.count, 3u);
  EXPECT_DOUBLE_EQ(a.spearman, 1.0);
  EXPECT_DOUBLE_EQ(a.median_rel_error, 0.5);
  EXPECT_DOUBLE_EQ(a.median_ratio, 0.5);
  EXPECT_NEAR(a.mean_abs_log_ratio, std::log(2.0), 1e-12);
}

// ---- shader-db CSV ----------------------------------------------------------

TEST(CalibrationCsv, ReadsTheSharedFormat) {
  auto data = ReadShaderDbCsv(DataDir() + "/stats_small.csv");
  ASSERT_TRUE(data) << data.error();
  EXPECT_EQ(data->rows.size(), 9u);
  EXPECT_EQ(data->skipped, 1u);  // the status=error row
  EXPECT_EQ(data->targets, (std::vector<std::string>{"lima-pp", "ir3-a330"}));
  const ReferenceRow& lima = data->rows[0];
  EXPECT_EQ(lima.shader, "shaders/mad4.frag");
  EXPECT_EQ(lima.path, DataDir() + "/shaders/mad4.frag");  // relative to the CSV's folder
  EXPECT_EQ(lima.stage, Stage::kFragment);
  EXPECT_EQ(lima.line, 2);
  EXPECT_EQ(lima.Stat("inst"), 10.0);
  EXPECT_EQ(lima.Stat("pp_regs"), 3.0);
  EXPECT_FALSE(lima.Stat("bundles"));  // empty cell: not printed
  const ReferenceRow& vert = data->rows[8];
  EXPECT_EQ(vert.stage, Stage::kVertex);
  EXPECT_EQ(vert.Stat("cat4"), 1.0);
}

TEST(CalibrationCsv, QuotedFieldsMayHoldCommasAndQuotes) {
  auto data = ParseShaderDbCsv(
      "path,stage,target,status,error,inst\n"
      "\"a,b.frag\",frag,lima-pp,ok,\"said \"\"hi\"\"\",7\n",
      "q.csv", "");
  ASSERT_TRUE(data) << data.error();
  ASSERT_EQ(data->rows.size(), 1u);
  EXPECT_EQ(data->rows[0].shader, "a,b.frag");
  EXPECT_EQ(data->rows[0].Stat("inst"), 7.0);
}

TEST(CalibrationCsv, WrongFieldCountNamesFileAndLine) {
  auto data = ParseShaderDbCsv(
      "path,stage,target,inst\n"
      "a.frag,frag,lima-pp,7\n"
      "b.frag,frag,lima-pp\n",
      "bad.csv", "");
  ASSERT_FALSE(data);
  EXPECT_EQ(data.error(), "bad.csv:3: error: the row has 3 fields, the header has 4");
}

TEST(CalibrationCsv, NonNumericStatisticNamesTheColumn) {
  auto data =
      ParseShaderDbCsv("path,stage,target,inst\na.frag,frag,lima-pp,seven\n", "bad.csv", "");
  ASSERT_FALSE(data);
  EXPECT_NE(data.error().find("bad.csv:2: error: column 'inst' is 'seven', not a number"),
            std::string::npos)
      << data.error();
}

TEST(CalibrationCsv, MissingColumnAndBadStage) {
  auto no_target = ParseShaderDbCsv("path,stage,inst\na.frag,frag,7\n", "h.csv", "");
  ASSERT_FALSE(no_target);
  EXPECT_NE(no_target.error().find("h.csv:1: error: the header has no 'target' column"),
            std::string::npos)
      << no_target.error();
  auto stage = ParseShaderDbCsv("path,stage,target,inst\na.glsl,banana,lima-pp,7\n", "s.csv", "");
  ASSERT_FALSE(stage);
  EXPECT_NE(stage.error().find("s.csv:2: error: stage 'banana'"), std::string::npos)
      << stage.error();
}

TEST(CalibrationCsv, UnclosedQuoteNamesTheLineItOpened) {
  auto data =
      ParseShaderDbCsv("path,stage,target,inst\n\"a.frag,frag,lima-pp,7\nb,c,d,1\n", "q.csv", "");
  ASSERT_FALSE(data);
  EXPECT_EQ(data.error(), "q.csv:2: error: a quoted field is never closed (opened on this line)");
}

TEST(CalibrationCsv, MissingFileIsAnError) {
  auto data = ReadShaderDbCsv(DataDir() + "/no_such.csv");
  ASSERT_FALSE(data);
  EXPECT_NE(data.error().find("no_such.csv: error: no such file"), std::string::npos);
}

// ---- malioc JSON ------------------------------------------------------------

TEST(CalibrationMalioc, ReadsThePerformanceReport) {
  auto data = ReadMaliocJson(DataDir() + "/malioc_t760.json");
  ASSERT_TRUE(data) << data.error();
  ASSERT_EQ(data->rows.size(), 4u);  // one per variant
  EXPECT_EQ(data->targets, (std::vector<std::string>{"Mali-T760"}));
  const ReferenceRow& mad = data->rows[0];
  EXPECT_EQ(mad.path, DataDir() + "/shaders/mad4.frag");
  EXPECT_EQ(mad.stage, Stage::kFragment);
  EXPECT_EQ(mad.variant, "Main");
  EXPECT_EQ(mad.Stat("total_cycles"), 4.0);  // the bound pipeline
  EXPECT_EQ(mad.Stat("total_cycles.load_store"), 1.0);
  EXPECT_EQ(mad.Stat("work_registers_used"), 2.0);
  EXPECT_EQ(mad.Stat("has_stack_spilling"), 0.0);
  EXPECT_EQ(mad.Stat("has_uniform_computation"), 0.0);  // a shader property
  const ReferenceRow& tex = data->rows[1];
  EXPECT_EQ(tex.Stat("total_cycles"), 2.0);
  EXPECT_FALSE(tex.Stat("longest_path_cycles"));  // null: loops make it unknowable
  EXPECT_EQ(data->rows[2].stage, Stage::kVertex);
  EXPECT_EQ(data->rows[3].variant, "Varying");
}

TEST(CalibrationMalioc, WrongSchemaNamesFileAndLine) {
  auto data = ParseMaliocJson(
      "{\n  \"schema\": {\"name\": \"cfg\", \"version\": 1},\n"
      "  \"shaders\": []\n}\n",
      "r.json", "");
  ASSERT_FALSE(data);
  EXPECT_EQ(data.error(),
            "r.json:2: error: at /schema: expected schema name \"performance\" (malioc --format "
            "json), got \"cfg\"");
}

TEST(CalibrationMalioc, ErrorReportIsAnError) {
  auto data = ParseMaliocJson(
      "{\"schema\": {\"name\": \"error\", \"version\": 1}, \"errors\": [\"bad core\"]}", "e.json",
      "");
  ASSERT_FALSE(data);
  EXPECT_NE(data.error().find("malioc reported an error"), std::string::npos) << data.error();
  EXPECT_NE(data.error().find("bad core"), std::string::npos) << data.error();
}

TEST(CalibrationMalioc, MismatchedCycleCountNamesTheLine) {
  const std::string text = R"({
  "schema": {"name": "performance", "version": 1},
  "shaders": [
    {
      "filename": "a.frag",
      "shader": {"type": "Fragment"},
      "variants": [
        {
          "name": "Main",
          "performance": {
            "pipelines": ["arithmetic", "load_store", "texture"],
            "total_cycles": {
              "cycle_count": [1.0, 2.0],
              "bound_pipelines": ["load_store"]
            }
          }
        }
      ]
    }
  ]
}
)";
  auto data = ParseMaliocJson(text, "m.json", "");
  ASSERT_FALSE(data);
  EXPECT_EQ(data.error(),
            "m.json:13: error: at /shaders/0/variants/0/performance/total_cycles/cycle_count: has "
            "2 numbers for 3 pipelines");
}

TEST(CalibrationMalioc, SyntaxErrorNamesTheLine) {
  auto data = ParseMaliocJson(
      "{\n  \"schema\": {\"name\": \"performance\"},\n  \"shaders\": [,]\n}", "s.json", "");
  ASSERT_FALSE(data);
  EXPECT_EQ(data.error().rfind("s.json:3: error: malformed JSON", 0), 0u) << data.error();
}

// ---- the fit ----------------------------------------------------------------

// Fragment shaders with different mixes of MADs, reciprocal square roots and
// exponentials, so that each number moves the cycles of some of them.
std::string Mix(int mads, int rsqs, int exps) {
  std::string body = "  vec4 c = v;\n";
  for (int i = 0; i < mads; ++i) body += "  c = c * k + v;\n";
  for (int i = 0; i < rsqs; ++i)
    body += "  c.x = inversesqrt(c.x + " + std::to_string(i) + ".0);\n";
  for (int i = 0; i < exps; ++i) body += "  c.y = exp2(c.y * " + std::to_string(i + 2) + ".0);\n";
  return "#version 310 es\nprecision highp float;\nuniform vec4 k;\n"
         "layout(location=0) in vec4 v;\nlayout(location=0) out vec4 o;\nvoid main() {\n" +
         body + "  o = c;\n}\n";
}

// A loop too long to unroll stays rolled in the compiler's code: its static
// count (what shader-db prints) has the body once, whatever the trip count.
std::string RolledLoop(int trips) {
  return "#version 310 es\nprecision highp float;\nuniform vec4 k;\n"
         "layout(location=0) in vec4 v;\nlayout(location=0) out vec4 o;\nvoid main() {\n"
         "  vec4 c = v;\n  for (int i = 0; i < " +
         std::to_string(trips) + "; ++i) c = c * k + v;\n  o = c;\n}\n";
}

TEST(CalibrationStatic, RolledLoopCountsItsBodyOnce) {
  auto models = LoadModels();
  ASSERT_TRUE(models) << models.error();
  const StageModel& stage = models->Find("adreno-3x0")->fragment;
  AnalyzedInput hundred = AnalyzeOk(RolledLoop(100));
  AnalyzedInput thousand = AnalyzeOk(RolledLoop(1000));
  AnalyzedInput unrolled = AnalyzeOk(RolledLoop(4));
  const double rolled_cycles = StaticPipeCycles(*hundred.analysis, stage).alu;
  EXPECT_GT(rolled_cycles, 0);
  EXPECT_DOUBLE_EQ(rolled_cycles, StaticPipeCycles(*thousand.analysis, stage).alu);
  EXPECT_DOUBLE_EQ(StaticCounts(*hundred.analysis).alu.Sum().simple,
                   StaticCounts(*thousand.analysis).alu.Sum().simple);
  // A short loop is unrolled as Mesa unrolls it: four bodies, more static code.
  EXPECT_GT(StaticCounts(*unrolled.analysis).alu.Sum().simple,
            StaticCounts(*hundred.analysis).alu.Sum().simple);
}

TEST(CalibrationFit, RecoversTheNumbersThatGeneratedTheData) {
  auto models = LoadModels();
  ASSERT_TRUE(models) << models.error();
  const GpuModel* bundled = models->Find("adreno-3x0");
  ASSERT_NE(bundled, nullptr);
  // The starting model, pinned here so that the test does not follow the
  // bundled numbers: complex ops add to the issue, every rate and cost 1.
  GpuModel start_model = *bundled;
  start_model.fragment.alu.complex_issue = ComplexIssue::kShared;
  start_model.fragment.alu.simple_per_cycle.value = 1;
  start_model.fragment.alu.fp16_simple_per_cycle.value = 1;
  for (Sourced& c : start_model.fragment.alu.complex_cycles) c.value = 1;
  start_model.fragment.alu.per_shader_slots.value = 0;
  start_model.fragment.alu.complex_issue_slots.value = 0;
  start_model.fragment.alu.dependent_alu_slots.value = 0;
  start_model.fragment.alu.dependent_sync_slots.value = 0;
  start_model.fragment.texture.alu_slots_per_fetch.value = 0;
  const GpuModel* start = &start_model;
  // The "true" model: half the simple rate, rsq 4 cycles, exp 2 cycles.
  GpuModel truth = *start;
  truth.fragment.alu.simple_per_cycle.value = 0.5;
  truth.fragment.alu.complex_cycles[static_cast<size_t>(ComplexOp::kRsq)].value = 4;
  truth.fragment.alu.complex_cycles[static_cast<size_t>(ComplexOp::kExp)].value = 2;

  std::vector<AnalyzedInput> inputs;
  const int mixes[][3] = {{2, 0, 0}, {8, 0, 0},  {1, 3, 0}, {4, 1, 2}, {0, 2, 3}, {6, 4, 1},
                          {3, 0, 4}, {10, 2, 2}, {5, 5, 0}, {2, 1, 1}, {7, 3, 3}, {1, 0, 2}};
  for (const auto& m : mixes) inputs.push_back(AnalyzeOk(Mix(m[0], m[1], m[2])));
  std::vector<FitSample> samples;
  for (AnalyzedInput& input : inputs) {
    FitSample s;
    s.analysis = input.analysis.get();
    s.reference_cycles =
        PredictCycles(*s.analysis, truth.fragment, CyclesMeasure::kAlu, CycleUnits::kPerThread);
    samples.push_back(s);
  }
  FitOptions options;
  options.measure = CyclesMeasure::kAlu;
  options.units = CycleUnits::kPerThread;
  const StageFit fit =
      FitStage(*start, Stage::kFragment, models->budget(start->tier), samples, options);
  EXPECT_DOUBLE_EQ(fit.stage.alu.simple_per_cycle.value, 0.5);
  EXPECT_DOUBLE_EQ(fit.stage.alu.complex_cycles[static_cast<size_t>(ComplexOp::kRsq)].value, 4);
  EXPECT_DOUBLE_EQ(fit.stage.alu.complex_cycles[static_cast<size_t>(ComplexOp::kExp)].value, 2);
  EXPECT_NEAR(fit.cycles_objective_after, 0, 1e-9);
  EXPECT_GT(fit.cycles_objective_before, 0.1);
  // Kinds no shader uses are left alone, with the reason.
  bool sincos_skipped = false;
  for (const SkippedValue& v : fit.skipped)
    if (v.key == "alu.complex_cycles.sincos")
      sincos_skipped = v.why.find("does not change the compared quantity") != std::string::npos;
  EXPECT_TRUE(sincos_skipped);
  for (const FittedValue& v : fit.changed) EXPECT_NE(v.key, "alu.complex_cycles.sincos");
}

TEST(CalibrationFit, TextureNumbersDoNotMoveAnAluComparison) {
  auto models = LoadModels();
  ASSERT_TRUE(models) << models.error();
  const GpuModel* start = models->Find("adreno-3x0");
  std::vector<AnalyzedInput> inputs;
  for (int n = 1; n <= 4; ++n) {
    std::string body;
    for (int i = 0; i < n; ++i)
      body += "  o += texture(t, fract(uv * " + std::to_string(i + 2) + ".0));\n";
    inputs.push_back(
        AnalyzeOk("#version 310 es\nprecision highp float;\nuniform sampler2D t;\n"
                  "layout(location=0) in vec2 uv;\nlayout(location=0) out vec4 o;\n"
                  "void main() {\n  o = vec4(0.0);\n" +
                  body + "}\n"));
  }
  std::vector<FitSample> samples;
  for (AnalyzedInput& input : inputs) samples.push_back({input.analysis.get(), 10.0, {}});
  FitOptions options;
  options.only = {"texture.dependent_multiplier"};
  const StageFit fit =
      FitStage(*start, Stage::kFragment, models->budget(start->tier), samples, options);
  ASSERT_EQ(fit.skipped.size(), 1u);
  EXPECT_NE(fit.skipped[0].why.find("does not change the compared quantity"), std::string::npos)
      << fit.skipped[0].why;
  EXPECT_TRUE(fit.changed.empty());
}

// ---- a whole run --------------------------------------------------------------

// A shader-db count (per thread) is compared with the model's instructions as
// `analyze` reports them (gpus[].instructions.total), whatever the family's
// translation; malioc's per-core cycles with the estimate in cycles.
TEST(CalibrationStatic, PerThreadCountsAreComparedWithTheInstructions) {
  auto models = LoadModels();
  ASSERT_TRUE(models) << models.error();
  AnalyzedInput input = AnalyzeOk(RolledLoop(4));
  for (const char* id : {"mali-400-mp", "mali-t760", "adreno-3x0"}) {
    const GpuModel& model = *models->Find(id);
    const GpuScore score = ScoreOnModel(*input.analysis, model, models->budget(model.tier));
    EXPECT_DOUBLE_EQ(
        PredictCycles(*input.analysis, model.fragment, CyclesMeasure::kAlu, CycleUnits::kPerThread),
        score.instructions.total)
        << id;
    EXPECT_DOUBLE_EQ(PredictCycles(*input.analysis, model.fragment, CyclesMeasure::kEstimate,
                                   CycleUnits::kPerCore),
                     score.total.estimated())
        << id;
  }
}

TEST(CalibrationRun, ComparesAndFitsTheSmallFixture) {
  CalibrateOptions options;
  options.reference = DataDir() + "/stats_small.csv";
  options.gpu = "adreno-3x0";
  options.holdout = "none";
  options.fit = true;
  options.min_shaders = 2;  // the fixture is tiny
  options.label = "the test fixture";
  auto report = Calibrate(options);
  ASSERT_TRUE(report) << report.error();
  ASSERT_EQ(report->groups.size(), 2u);  // ir3-a330 fragment and vertex
  const GroupReport& frag = report->groups[0];
  EXPECT_EQ(frag.target, "ir3-a330");
  EXPECT_EQ(frag.stage, Stage::kFragment);
  EXPECT_EQ(frag.train, 4u);
  EXPECT_EQ(frag.profile.complex, "cat4");
  // Op counting against the compiler's cat4 / cat5: pow = log2 + exp2.
  EXPECT_EQ(frag.before_train.complex.count, 4u);
  EXPECT_DOUBLE_EQ(frag.before_train.complex.median_rel_error, 0);
  EXPECT_DOUBLE_EQ(frag.before_train.texture.median_rel_error, 0);
  EXPECT_GT(frag.before_train.cycles.spearman, 0.7);
  ASSERT_FALSE(report->model_document.empty());
  EXPECT_NE(report->model_document.find("\"confidence\": \"calibrated\""), std::string::npos);
  EXPECT_NE(report->model_document.find("calibrated against the test fixture"), std::string::npos);
  EXPECT_TRUE(ParseModel(report->model_document, "adreno-3x0.json"));
  const Json json = CalibrationJson(*report);
  EXPECT_EQ(json["schema"]["name"], "tierlint-calibration");
  EXPECT_EQ(json["groups"][0]["proxies"]["cycles"]["column"], "inst");
  EXPECT_EQ(json["groups"][0]["proxies"]["cycles"]["compared_with"], "instructions");
  EXPECT_FALSE(CalibrationText(*report).empty());
}

// The baseline a model has to beat: the plain op count times one factor the
// training shaders fit. It is reported beside the model on every part, and a
// --check-on reference (real shaders) is a part of its own that no fit sees.
TEST(CalibrationRun, BaselineAndCheckOnReferenceAreReportedApart) {
  CalibrateOptions options;
  options.reference = DataDir() + "/stats_small.csv";
  options.gpu = "adreno-3x0";
  options.holdout = "none";
  options.fit = true;
  options.min_shaders = 2;
  auto alone = Calibrate(options);
  ASSERT_TRUE(alone) << alone.error();
  options.check_on = {DataDir() + "/real_small.csv"};
  auto report = Calibrate(options);
  ASSERT_TRUE(report) << report.error();
  EXPECT_EQ(report->apart_label, "real");
  // The fit never sees the apart shaders: the same model comes out.
  EXPECT_EQ(report->model_document, alone->model_document);

  const GroupReport& frag = report->groups[0];
  EXPECT_EQ(frag.train, 4u);
  EXPECT_EQ(frag.apart, 2u);
  // The factor is the training shaders' median of reference / op count.
  std::vector<double> ratios;
  std::map<std::string, double> train_ratio;
  for (const ShaderResult& s : report->shaders)
    if (s.stage == Stage::kFragment && !s.apart && s.error.empty()) {
      ASSERT_GT(s.op_count, 0) << s.shader;
      ratios.push_back(s.ref_cycles / s.op_count);
      train_ratio[s.shader] = s.op_count / s.ref_cycles;
    }
  EXPECT_DOUBLE_EQ(frag.baseline_factor, Median(ratios));
  // One factor changes the size, never the order.
  EXPECT_DOUBLE_EQ(frag.after_train.scaled_cycles.spearman, frag.after_train.cycles.spearman);
  // The apart references are twice the training ones for the same shaders, so
  // the baseline (fitted on training) is half as large against them.
  ASSERT_EQ(frag.after_apart.baseline_cycles.count, 2u);
  const double expected = 0.5 * frag.baseline_factor *
                          (train_ratio["shaders/mad4.frag"] + train_ratio["shaders/mad16.frag"]) /
                          2;
  EXPECT_NEAR(frag.after_apart.baseline_cycles.median_ratio, expected, 1e-9);
  for (const ShaderResult& s : report->shaders)
    if (s.apart) EXPECT_FALSE(s.held_out) << s.shader;
  const std::string text = CalibrationText(*report);
  EXPECT_NE(text.find("op count scaled"), std::string::npos) << text;
  EXPECT_NE(text.find("reported apart (real)"), std::string::npos) << text;
  EXPECT_EQ(CalibrationJson(*report)["groups"][0]["shaders"]["apart"], 2);
}

// A row's variant is the -D list the compiler was given (run.py writes
// NAME=VALUE): each variant compiles with its values, as the reference did.
// And `#include <x.glsl>` finds files next to the shader, as run.py's -I gave
// them to the compiler.
TEST(CalibrationRun, VariantDefinesCarryTheirValuesAndIncludesResolveBesideTheShader) {
  CalibrateOptions options;
  options.reference = DataDir() + "/variants_small.csv";
  options.gpu = "adreno-3x0";
  options.holdout = "none";
  auto report = Calibrate(options);
  ASSERT_TRUE(report) << report.error();
  std::map<std::string, double> ops;
  for (const ShaderResult& s : report->shaders) {
    EXPECT_TRUE(s.error.empty()) << s.shader << " " << s.variant << ": " << s.error;
    ops[s.shader + " " + s.variant] = s.op_count;
  }
  ASSERT_EQ(ops.size(), 3u);
  // Six more vec4 multiply-adds.
  EXPECT_EQ(ops["shaders/mad_n.frag N=8"] - ops["shaders/mad_n.frag N=2"], 6 * 4);
  EXPECT_EQ(ops["shaders/include_folder.frag "], 2 * 4);  // the included Mad() twice
}

TEST(CalibrationRun, CheckOnReferenceWithoutTheTargetNamesItsFile) {
  CalibrateOptions options;
  options.reference = DataDir() + "/stats_small.csv";
  options.gpu = "mali-400-mp";
  options.targets = {"lima-pp"};
  options.check_on = {DataDir() + "/real_small.csv"};
  auto report = Calibrate(options);
  ASSERT_FALSE(report);
  EXPECT_NE(report.error().find("real_small.csv: error: no rows for target 'lima-pp'"),
            std::string::npos)
      << report.error();
}

TEST(CalibrationRun, MaliocReportOfTheModelsCore) {
  CalibrateOptions options;
  options.reference = DataDir() + "/malioc_t760.json";
  options.gpu = "mali-t760";
  options.holdout = "none";
  auto report = Calibrate(options);
  ASSERT_TRUE(report) << report.error();
  ASSERT_EQ(report->groups.size(), 2u);
  EXPECT_EQ(report->groups[0].target, "Mali-T760");
  EXPECT_EQ(report->groups[0].train, 2u);
  // Position + Varying of the vertex shader are one shader: cycles add up.
  EXPECT_EQ(report->groups[1].train, 1u);
  for (const ShaderResult& s : report->shaders)
    if (s.stage == Stage::kVertex) {
      EXPECT_DOUBLE_EQ(s.ref_cycles, 5.0);
      EXPECT_DOUBLE_EQ(s.ref_registers, 4.0);
    }
}

TEST(CalibrationRun, UnknownTargetIsAnError) {
  CalibrateOptions options;
  options.reference = DataDir() + "/stats_small.csv";
  options.gpu = "adreno-3x0";
  options.targets = {"midgard-t760"};
  auto report = Calibrate(options);
  ASSERT_FALSE(report);
  EXPECT_NE(report.error().find("no rows for target 'midgard-t760'"), std::string::npos)
      << report.error();
}

// Which targets calibrate a model is data in its file; every target a bundled
// model names must be one a statistics profile exists for, or `calibrate
// --gpu ID` without --target would fail on it.
TEST(CalibrationTargets, EveryModelsReferenceTargetHasAProfile) {
  auto models = LoadModels();
  ASSERT_TRUE(models) << models.error();
  size_t calibrated = 0;
  for (const GpuModel& model : models->models) {
    calibrated += !model.calibration_targets.empty();
    for (const CalibrationTarget& t : model.calibration_targets) {
      EXPECT_FALSE(t.why.empty()) << model.id << ": " << t.target;
      auto profile = ProfileForTarget(t.target, ReferenceFormat::kShaderDbCsv);
      EXPECT_TRUE(profile) << model.file << ": " << profile.error();
    }
  }
  EXPECT_GT(calibrated, 0u);
}

TEST(CalibrationTargets, ReadInTheFilesOrder) {
  auto models = LoadModels();
  ASSERT_TRUE(models) << models.error();
  const GpuModel* mali = models->Find("mali-400-mp");
  ASSERT_NE(mali, nullptr);
  ASSERT_EQ(mali->calibration_targets.size(), 2u);
  EXPECT_EQ(mali->calibration_targets[0].target, "lima-pp");
  EXPECT_EQ(mali->calibration_targets[0].why, "Mali-400 fragment processor (PP)");
  EXPECT_EQ(mali->calibration_targets[1].target, "lima-gp");
  const GpuModel* tegra = models->Find("tegra-k1");
  ASSERT_NE(tegra, nullptr);
  EXPECT_TRUE(tegra->calibration_targets.empty());
}

}  // namespace
}  // namespace tierlint
