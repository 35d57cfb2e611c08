// The cost engine: hand-worked scores on a vector and a scalar machine, the
// properties every model must keep, and the seed's hardware facts as checks.
#include "cost/cost_engine.h"

#include <fstream>
#include <sstream>

#include "core/json.h"
#include "models/embedded.h"
#include "models/gpu_model.h"
#include "test_util.h"

namespace tierlint {
namespace {

using testing::AnalyzeOk;

Sourced S(double v) { return {v, "test", "estimated", "made up for the test"}; }

// A stage model with round numbers, so cycles can be worked out by hand.
StageModel MakeStage(AluOrganisation organisation) {
  StageModel s;
  s.alu.organisation = organisation;
  s.alu.lanes_per_core = S(1);
  s.alu.vector_width = S(organisation == AluOrganisation::kScalar ? 1 : 4);
  s.alu.simple_per_cycle = S(organisation == AluOrganisation::kScalar ? 2 : 1);
  s.alu.fp16_simple_per_cycle = s.alu.simple_per_cycle;
  s.alu.complex_per_cycle = S(1);
  s.alu.complex_issue =
      organisation == AluOrganisation::kScalar ? ComplexIssue::kShared : ComplexIssue::kParallel;
  for (Sourced& c : s.alu.complex_cycles) c = S(1);
  s.alu.fused_mad = true;
  s.precision.mode = PrecisionMode::kFp32;
  s.texture.bilinear_per_cycle = S(1);
  s.texture.trilinear_multiplier = S(2);
  s.texture.cube_multiplier = S(2);
  s.texture.cube_lod_multiplier = S(1);
  s.texture.nonconstant_lod_multiplier = S(1);
  s.texture.dependent_multiplier = S(1);
  s.varyings.components_per_cycle = S(4);
  s.varyings.max_vec4 = S(8);
  s.pipe_overlap = S(1);
  s.registers.vec4_granularity = organisation != AluOrganisation::kScalar;
  s.registers.file_per_thread = S(64);
  s.registers.full_occupancy = S(8);
  s.registers.fp16_per_register = S(1);
  s.registers.occupancy_steps = {{8, 128}, {64, 32}};
  return s;
}

GpuModel MakeModel(AluOrganisation organisation) {
  GpuModel m;
  m.id = organisation == AluOrganisation::kScalar ? "test-scalar" : "test-vec4";
  m.tier = Tier::kMid;
  m.cores = S(2);
  m.clock_mhz = S(400);
  m.fragment = MakeStage(organisation);
  m.vertex = m.fragment;
  return m;
}

TierBudget Budget() {
  TierBudget b;
  b.width = S(800);
  b.height = S(480);
  b.fps = S(30);
  b.overdraw = S(3);
  return b;
}

// normalize(vec3): dot (3) + scale (3) = 6 simple ops in 2 vector instructions,
// plus 1 rsq; the vec4 multiply: 4 simple ops, 1 vector instruction; one
// bilinear fetch from an unmodified varying; 4 varying components.
const char* kShader =
    "#version 310 es\nprecision highp float;\nlayout(location=0) in vec4 v;\n"
    "uniform sampler2D t;\nlayout(location=0) out vec4 o;\n"
    "void main() { o = vec4(normalize(v.xyz), 1.0) * texture(t, v.xy); }\n";

TEST(CostEngine, VectorMachineByHand) {
  auto input = AnalyzeOk(kShader);
  const GpuModel model = MakeModel(AluOrganisation::kVec4);
  const GpuScore s = ScoreOnModel(*input.analysis, model, Budget());
  // ALU: 3 vector instructions at 1 per cycle; the rsq in its parallel slot: max(3, 1).
  EXPECT_DOUBLE_EQ(s.longest.alu_simple, 3);
  EXPECT_DOUBLE_EQ(s.longest.alu_complex, 1);
  EXPECT_DOUBLE_EQ(s.longest.alu, 3);
  EXPECT_DOUBLE_EQ(s.longest.tex, 1);
  EXPECT_DOUBLE_EQ(s.longest.varying, 1);
  EXPECT_DOUBLE_EQ(s.longest.estimated(), 3);  // overlap 1: the slowest pipe
  EXPECT_STREQ(s.longest.bound(), "alu");
  // Budget: 2 cores * 400 MHz / (800 * 480 * 30 * 3) = 23.148 cycles per fragment.
  EXPECT_NEAR(s.budget.available, 800e6 / (800.0 * 480 * 30 * 3), 1e-9);
  EXPECT_TRUE(s.budget.pass);
}

TEST(CostEngine, ScalarMachineByHand) {
  auto input = AnalyzeOk(kShader);
  const GpuModel model = MakeModel(AluOrganisation::kScalar);
  const GpuScore s = ScoreOnModel(*input.analysis, model, Budget());
  // ALU: 10 scalar ops at 2 per cycle = 5, plus the rsq sharing the issue slot = 6.
  EXPECT_DOUBLE_EQ(s.longest.alu_simple, 5);
  EXPECT_DOUBLE_EQ(s.longest.alu_complex, 1);
  EXPECT_DOUBLE_EQ(s.longest.alu, 6);
  EXPECT_DOUBLE_EQ(s.longest.estimated(), 6);
}

TEST(CostEngine, PartialOverlapAddsTheOtherPipes) {
  auto input = AnalyzeOk(kShader);
  GpuModel model = MakeModel(AluOrganisation::kVec4);
  model.fragment.pipe_overlap = S(0.5);
  const GpuScore s = ScoreOnModel(*input.analysis, model, Budget());
  // max 3 + (1 - 0.5) * (tex 1 + varying 1) = 4.
  EXPECT_DOUBLE_EQ(s.longest.estimated(), 4);
}

// Issue slots beside the arithmetic: a shader that only copies its input
// still pays the per-shader slots (ir3's bary.f, output moves and end), once
// on every path; each fetch adds its slots in the ALU stream. Per thread, so
// a core with 4 lanes pays a quarter of them per fragment.
TEST(CostEngine, PerShaderAndPerFetchSlotsAreChargedToTheAluPipe) {
  auto copy = AnalyzeOk(
      "#version 310 es\nprecision highp float;\nlayout(location=0) in vec4 v;\n"
      "layout(location=0) out vec4 o;\nvoid main() { o = v; }\n");
  GpuModel model = MakeModel(AluOrganisation::kScalar);
  EXPECT_DOUBLE_EQ(ScoreOnModel(*copy.analysis, model, Budget()).longest.alu, 0);
  model.fragment.alu.per_shader_slots = S(6);
  model.fragment.alu.lanes_per_core = S(4);
  const GpuScore copied = ScoreOnModel(*copy.analysis, model, Budget());
  EXPECT_DOUBLE_EQ(copied.longest.alu, 6.0 / 4);
  EXPECT_DOUBLE_EQ(copied.shortest.alu, 6.0 / 4);
  EXPECT_DOUBLE_EQ(copied.total.alu, 6.0 / 4);

  auto input = AnalyzeOk(kShader);  // 10 scalar ops at 2 per cycle, 1 rsq, 1 fetch
  const double without = ScoreOnModel(*input.analysis, model, Budget()).longest.alu_simple;
  model.fragment.texture.alu_slots_per_fetch = S(2);
  const GpuScore fetched = ScoreOnModel(*input.analysis, model, Budget());
  EXPECT_DOUBLE_EQ(fetched.longest.alu_simple, without + 2.0 / 4);
  EXPECT_DOUBLE_EQ(fetched.longest.tex, 1.0 / 1);  // the texture unit's own time is unchanged
}

// The bundled models that charge slots do so on a shader with no arithmetic.
TEST(CostEngine, BundledPerShaderSlotsMakeACopyShaderCostSomething) {
  auto models = LoadModels();
  ASSERT_TRUE(models) << models.error();
  auto copy = AnalyzeOk(
      "#version 310 es\nprecision highp float;\nlayout(location=0) in vec4 v;\n"
      "layout(location=0) out vec4 o;\nvoid main() { o = v; }\n");
  size_t charging = 0;
  for (const GpuModel& m : models->models) {
    const double slots = m.fragment.alu.per_shader_slots.value;
    if (slots <= 0) continue;
    ++charging;
    const GpuScore s = ScoreOnModel(*copy.analysis, m, models->budget(m.tier));
    EXPECT_DOUBLE_EQ(s.longest.alu, slots / m.fragment.alu.lanes_per_core.value) << m.id;
    EXPECT_FALSE(m.fragment.alu.per_shader_slots.source.empty()) << m.id;
  }
  EXPECT_GT(charging, 0u);
}

// Spill code: each register of the peak above the file costs the model's
// spill slots once per run (lima: a store and a reload); a shader within the
// file pays none.
TEST(CostEngine, RegistersAboveTheFileCostSpillSlots) {
  auto input = AnalyzeOk(kShader);
  GpuModel model = MakeModel(AluOrganisation::kVec4);
  model.fragment.registers.spill_slots_per_register = S(2);
  model.fragment.alu.lanes_per_core = S(4);
  const GpuScore within = ScoreOnModel(*input.analysis, model, Budget());
  ASSERT_FALSE(within.spills);
  model.fragment.registers.spill_slots_per_register = S(0);
  EXPECT_DOUBLE_EQ(ScoreOnModel(*input.analysis, model, Budget()).longest.alu, within.longest.alu);

  model.fragment.registers.file_per_thread = S(within.registers - 1);
  const double unspilled = ScoreOnModel(*input.analysis, model, Budget()).longest.alu_simple;
  model.fragment.registers.spill_slots_per_register = S(2);
  const GpuScore spilled = ScoreOnModel(*input.analysis, model, Budget());
  EXPECT_TRUE(spilled.spills);
  EXPECT_DOUBLE_EQ(spilled.longest.alu_simple, unspilled + 2.0 * 1 / 4);
  EXPECT_DOUBLE_EQ(spilled.shortest.alu_simple - unspilled, spilled.longest.alu_simple - unspilled);
}

TEST(CostEngine, UnfusedPipePaysForTheAdd) {
  auto input = AnalyzeOk(
      "#version 310 es\nprecision highp float;\nlayout(location=0) in vec4 v;\nuniform vec4 a;\n"
      "layout(location=0) out vec4 o;\nvoid main() { o = v * a + v.wzyx; }\n");
  GpuModel model = MakeModel(AluOrganisation::kScalar);
  EXPECT_DOUBLE_EQ(ScoreOnModel(*input.analysis, model, Budget()).longest.alu, 2);  // 4 MADs / 2
  model.fragment.alu.fused_mad = false;
  EXPECT_DOUBLE_EQ(ScoreOnModel(*input.analysis, model, Budget()).longest.alu, 4);  // 8 ops / 2
}

// Only .xy of a vec4 multiply-add and of a vec4 pow is used: a scalar pipe
// whose compiler drops dead components issues half the simple ops and half the
// complex ops; a vec4 pipe issues the same vector instructions either way.
TEST(CostEngine, DeadComponentsCostOnlyWhereTheCompilerKeepsThem) {
  auto input = AnalyzeOk(
      "#version 310 es\nprecision highp float;\nlayout(location=0) in vec4 v;\nuniform vec4 a;\n"
      "layout(location=0) out vec4 o;\n"
      "void main() { vec4 m = v * a + v.wzyx; o = vec4(m.xy, pow(v, a).xy); }\n");
  GpuModel scalar = MakeModel(AluOrganisation::kScalar);
  const GpuScore keeps = ScoreOnModel(*input.analysis, scalar, Budget());
  scalar.fragment.alu.removes_dead_lanes = true;
  const GpuScore drops = ScoreOnModel(*input.analysis, scalar, Budget());
  EXPECT_DOUBLE_EQ(drops.longest.alu_simple, keeps.longest.alu_simple / 2);
  EXPECT_DOUBLE_EQ(drops.longest.alu_complex, keeps.longest.alu_complex / 2);

  GpuModel vec4 = MakeModel(AluOrganisation::kVec4);
  const GpuScore vec4_keeps = ScoreOnModel(*input.analysis, vec4, Budget());
  vec4.fragment.alu.removes_dead_lanes = true;
  const GpuScore vec4_drops = ScoreOnModel(*input.analysis, vec4, Budget());
  EXPECT_DOUBLE_EQ(vec4_drops.longest.alu_simple, vec4_keeps.longest.alu_simple);
  EXPECT_DOUBLE_EQ(vec4_drops.longest.alu_complex, vec4_keeps.longest.alu_complex / 2);
}

TEST(CostEngine, RegistersAndOccupancySteps) {
  auto input = AnalyzeOk(kShader);
  const GpuModel model = MakeModel(AluOrganisation::kVec4);
  const GpuScore s = ScoreOnModel(*input.analysis, model, Budget());
  EXPECT_GE(s.registers, 1);
  EXPECT_LE(s.registers, 8);
  EXPECT_EQ(s.occupancy_threads, 128);
  EXPECT_FALSE(s.spills);
}

class ModelProperties : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    auto loaded = LoadModels();
    ASSERT_TRUE(loaded.ok()) << loaded.error();
    models_ = new ModelSet(std::move(loaded.value()));
  }
  static ModelSet* models_;
  GpuScore Score(const std::string& source, const GpuModel& model, AnalyzedInput* keep) {
    *keep = AnalyzeOk(source);
    return ScoreOnModel(*keep->analysis, model, models_->budget(model.tier));
  }
};
ModelSet* ModelProperties::models_ = nullptr;

std::string Shader(const std::string& precision, const std::string& body) {
  return "#version 310 es\nprecision " + precision +
         " float;\nlayout(location=0) in vec4 v;\nuniform sampler2D t;\nuniform samplerCube c;\n"
         "uniform float lod;\nlayout(location=0) out vec4 o;\nvoid main() {\n" +
         body + "\n}\n";
}

TEST_F(ModelProperties, EveryModelLoadsWithSources) {
  std::vector<std::string> loaded;
  for (const GpuModel& m : models_->models) loaded.push_back(m.id);
  EXPECT_EQ(loaded, testing::BundledModelIds());
  for (const GpuModel& m : models_->models) {
    EXPECT_FALSE(m.cores.source.empty()) << m.id;
    EXPECT_GT(m.fragment.alu.simple_per_cycle.value, 0) << m.id;
    EXPECT_GT(m.fragment.texture.bilinear_per_cycle.value, 0) << m.id;
  }
}

TEST_F(ModelProperties, AddingAFetchNeverLowersTextureCycles) {
  AnalyzedInput a, b;
  for (const GpuModel& m : models_->models) {
    const double one = Score(Shader("mediump", "o = texture(t, v.xy);"), m, &a).longest.tex;
    const double two =
        Score(Shader("mediump", "o = texture(t, v.xy) + texture(t, v.zw);"), m, &b).longest.tex;
    EXPECT_GT(two, one) << m.id;
  }
}

TEST_F(ModelProperties, AddingAluNeverLowersAluCycles) {
  AnalyzedInput a, b;
  for (const GpuModel& m : models_->models) {
    const double less = Score(Shader("highp", "o = v * v.yzwx;"), m, &a).longest.alu;
    const double more =
        Score(Shader("highp", "o = v * v.yzwx + sqrt(v) * v.wzyx;"), m, &b).longest.alu;
    EXPECT_GT(more, less) << m.id;
  }
}

TEST_F(ModelProperties, Fp16NeverCostsMoreOnFp32Fp16Models) {
  const std::string body = "o = v * v.yzwx + v.zwxy * v.wzyx + v * 0.5;";
  AnalyzedInput a, b;
  for (const GpuModel& m : models_->models) {
    if (m.fragment.precision.mode != PrecisionMode::kFp32Fp16) continue;
    const double fp16 = Score(Shader("mediump", body), m, &a).longest.alu;
    const double fp32 = Score(Shader("highp", body), m, &b).longest.alu;
    EXPECT_LE(fp16, fp32) << m.id;
  }
}

TEST_F(ModelProperties, Fp16OnlyPipeTreatsHighpLikeMediump) {
  const std::string body = "o = v * v.yzwx + v.zwxy * v.wzyx + v * 0.5;";
  AnalyzedInput a, b;
  int fp16_only = 0;
  for (const GpuModel& m : models_->models) {
    if (m.fragment.precision.mode != PrecisionMode::kFp16Only) continue;
    ++fp16_only;
    EXPECT_DOUBLE_EQ(Score(Shader("mediump", body), m, &a).longest.alu,
                     Score(Shader("highp", body), m, &b).longest.alu)
        << m.id;
  }
  EXPECT_GE(fp16_only, 1);  // Mali-400 MP
}

// Seed: the same math-heavy shader is ALU-bound on SGX54x and Mali-400 (16 FLOPs
// per TEX) and much less so on G6x50 (64).
TEST_F(ModelProperties, MathHeavyShaderIsAluBoundOnLowRatioGpus) {
  const std::string body =
      "vec4 a = texture(t, v.xy);\nvec4 x = a;\n"
      "for (int i = 0; i < 8; ++i) x = x * a.yzwx + sqrt(x) * 0.5;\no = x;";
  AnalyzedInput a;
  auto ratio = [&](const char* id) {
    const GpuScore s = Score(Shader("mediump", body), *models_->Find(id), &a);
    return s.longest.alu / s.longest.tex;
  };
  const double sgx = ratio("sgx-54x"), mali = ratio("mali-400-mp"), g6x50 = ratio("g6x50");
  EXPECT_GT(sgx, 1);
  EXPECT_GT(mali, 1);
  EXPECT_LT(g6x50 * 3, std::min(sgx, mali));
}

TEST_F(ModelProperties, DependentReadsAreTextureBoundOnSgx) {
  AnalyzedInput a;
  const GpuScore s = Score(Shader("mediump",
                                  "vec4 a = texture(t, v.xy * 2.0);\nvec4 b = texture(t, a.xy);\n"
                                  "vec4 c = texture(t, b.zw);\no = texture(t, c.xy + a.zw);"),
                           *models_->Find("sgx-54x"), &a);
  EXPECT_STREQ(s.longest.bound(), "tex");
}

TEST_F(ModelProperties, PerPixelLodCostsMoreOnG6x30ThanConstantLod) {
  AnalyzedInput a, b;
  const GpuModel& g6x30 = *models_->Find("g6x30");
  const double per_pixel =
      Score(Shader("mediump", "o = textureLod(t, v.xy, v.z * 8.0);"), g6x30, &a).longest.tex;
  const double constant =
      Score(Shader("mediump", "o = textureLod(t, v.xy, 2.0);"), g6x30, &b).longest.tex;
  EXPECT_GT(per_pixel, constant);
}

// The built-in models load without the schema check at run time (it is a third
// of a cached run): this is where they are held to it.
TEST(ModelLoading, BundledModelsPassTheSchema) {
  size_t checked = 0;
  for (size_t i = 0; i < kEmbeddedModelFileCount; ++i) {
    const std::string name = kEmbeddedModelFiles[i].name;
    if (name.rfind("schema/", 0) == 0 || name == "tiers.json") continue;
    auto model = ParseModel(kEmbeddedModelFiles[i].text, "gpu_models/" + name);
    EXPECT_TRUE(model.ok()) << model.error();
    ++checked;
  }
  EXPECT_EQ(checked, testing::BundledModelIds().size());
}

TEST(ModelLoading, BrokenModelsGiveErrorsNamingFileAndKey) {
  auto loaded = LoadModels();
  ASSERT_TRUE(loaded.ok());
  // A valid file with one field removed, one typo'd key, one negative rate.
  std::string good;
  {
    std::ifstream in(testing::SourceDir() + "/gpu_models/g6x30.json");
    std::ostringstream ss;
    ss << in.rdbuf();
    good = ss.str();
  }
  ASSERT_TRUE(ParseModel(good, "g6x30.json").ok()) << ParseModel(good, "g6x30.json").error();
  auto typo =
      ParseModel(std::string(good).replace(good.find("\"vendor\""), 8, "\"vendro\""), "g6x30.json");
  ASSERT_FALSE(typo.ok());
  EXPECT_NE(typo.error().find("g6x30.json"), std::string::npos) << typo.error();
  EXPECT_NE(typo.error().find("vendro"), std::string::npos) << typo.error();
  auto wrong_id = ParseModel(good, "other-name.json");
  ASSERT_FALSE(wrong_id.ok());
  EXPECT_NE(wrong_id.error().find("/id"), std::string::npos);
  auto malformed = ParseModel(good.substr(0, good.size() / 2), "g6x30.json");
  ASSERT_FALSE(malformed.ok());
  EXPECT_NE(malformed.error().find("g6x30.json:"), std::string::npos) << malformed.error();
  // The instruction unit's translation is one of the kinds the code knows.
  const std::string kind = "\"translation\": \"issue_slots\"";
  ASSERT_NE(good.find(kind), std::string::npos);
  auto translation = ParseModel(
      std::string(good).replace(good.find(kind), kind.size(), "\"translation\": \"bundles\""),
      "g6x30.json");
  ASSERT_FALSE(translation.ok());
  EXPECT_NE(translation.error().find("g6x30.json"), std::string::npos) << translation.error();
  EXPECT_NE(translation.error().find("translation"), std::string::npos) << translation.error();
}

// A model file written before the instruction unit existed still loads: its
// stages count the arithmetic pipe's issue slots, an estimated unit.
TEST(ModelLoading, ModelWithoutInstructionsBlockCountsEstimatedIssueSlots) {
  std::ifstream in(testing::SourceDir() + "/gpu_models/g6x30.json");
  std::ostringstream ss;
  ss << in.rdbuf();
  Json j = Json::parse(ss.str());
  for (const char* stage : {"fragment", "vertex"}) j["stages"][stage].erase("instructions");
  auto model = ParseModel(j.dump(2), "g6x30.json");
  ASSERT_TRUE(model.ok()) << model.error();
  EXPECT_EQ(model->fragment.instructions.translation, InstructionTranslation::kIssueSlots);
  EXPECT_EQ(model->fragment.instructions.confidence, "estimated");
  EXPECT_FALSE(model->fragment.instructions.unit.empty());
}

}  // namespace
}  // namespace tierlint
