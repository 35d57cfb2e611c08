// Instructions per thread (cost/instructions.h): each family's translation on
// small shaders whose compiler counts are known (Mesa 22.3.6, the rows of
// ../shared/calibration/stats.csv and raylib_stats.csv named in each test),
// cycles derived from them, and per-line costs that add up to them.
#include "cost/instructions.h"

#include "cost/cost_engine.h"
#include "models/gpu_model.h"
#include "test_util.h"

namespace tierlint {
namespace {

using testing::AnalyzeOk;

class Instructions : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    auto models = LoadModels();
    ASSERT_TRUE(models) << models.error();
    models_ = new ModelSet(std::move(models.value()));
  }
  static void TearDownTestSuite() { delete models_; }
  static GpuScore Score(const std::string& source, const std::string& id, AnalyzedInput* keep,
                        Stage stage = Stage::kFragment) {
    *keep = AnalyzeOk(source, stage);
    const GpuModel* model = models_->Find(id);
    EXPECT_NE(model, nullptr) << id;
    return ScoreOnModel(*keep->analysis, *model, models_->budget(model->tier));
  }
  static ModelSet* models_;
};
ModelSet* Instructions::models_ = nullptr;

// The calibration set's sanity shaders share this preamble.
std::string Sanity(const std::string& body) {
  return "#version 100\nprecision mediump float;\nuniform sampler2D uT0;\nuniform sampler2D uT1;\n"
         "varying vec2 vUV;\nvarying vec3 vN;\nvarying vec3 vV;\nvarying vec4 vC;\n"
         "void main() {\n  vec4 c = vC * 0.5 + vec4(vN, 1.0) * 0.25;\n  float x = c.x + c.y;\n" +
         body + "\n  gl_FragColor = c + vec4(x);\n}\n";
}

// raylib's deferred_shading.vs: Mesa's lima-gp takes 4 words, Midgard 3
// bundles, ir3 2 slots. A shader that only copies its inputs still costs words.
const char* kPassThroughVertex =
    "#version 100\nattribute vec3 vertexPosition;\nattribute vec2 vertexTexCoord;\n"
    "varying vec2 fragTexCoord;\nvoid main() {\n  fragTexCoord = vertexTexCoord;\n"
    "  gl_Position = vec4(vertexPosition, 1.0);\n}\n";

TEST_F(Instructions, PassThroughVertexShaderIsNotFree) {
  AnalyzedInput keep;
  for (const char* id : {"mali-400-mp", "mali-t760"}) {
    const GpuScore s = Score(kPassThroughVertex, id, &keep, Stage::kVertex);
    EXPECT_GT(s.instructions.total, 0) << id;
    EXPECT_EQ(s.instructions.total, s.instructions.longest) << id;  // one block
  }
}

// sanity/single_rsq1.frag: ir3 prints cat4 = 1, cat5 = 0; single_tex2.frag:
// cat5 = 2, cat4 = 0. The complex ops and fetches per thread are those counts.
TEST_F(Instructions, ComplexOpsAndFetchesAreTheCompilersCat4AndCat5) {
  AnalyzedInput keep;
  const GpuScore rsq = Score(Sanity("  x += inversesqrt(vV.x);"), "adreno-3x0", &keep);
  EXPECT_EQ(rsq.instructions.complex, 1);
  EXPECT_EQ(rsq.instructions.fetches, 0);
  const GpuScore tex =
      Score(Sanity("  c += texture2D(uT0, vUV);\n  c += texture2D(uT1, vUV * 2.0);"), "adreno-3x0",
            &keep);
  EXPECT_EQ(tex.instructions.complex, 0);
  EXPECT_EQ(tex.instructions.fetches, 2);
}

// ir3 issues the whole single_base.frag in 24 slots, lima-pp in 6 words,
// Midgard in 6 bundles: the fixed per-shader slots are most of a tiny shader,
// so the model's count is the compiler's size, not an order of magnitude off.
TEST_F(Instructions, TinyShaderIsTheCompilersSize) {
  AnalyzedInput keep;
  const std::string base = Sanity("");
  const struct {
    const char* id;
    double compiler;
  } rows[] = {{"adreno-3x0", 24}, {"mali-400-mp", 6}, {"mali-t760", 6}};
  for (const auto& row : rows) {
    const GpuScore s = Score(base, row.id, &keep);
    EXPECT_GT(s.instructions.total, row.compiler / 2) << row.id;
    EXPECT_LT(s.instructions.total, row.compiler * 2) << row.id;
  }
}

// Midgard: a vec4 multiply-add is one vector instruction (fused), so it costs
// as many bundles as a vec4 add, one instruction over the model's issue rate.
TEST_F(Instructions, MidgardVec4MadCostsOneVectorInstruction) {
  AnalyzedInput keep;
  const std::string head =
      "#version 310 es\nprecision highp float;\nlayout(location=0) in vec4 a;\n"
      "layout(location=1) in vec4 b;\nlayout(location=2) in vec4 c;\n"
      "layout(location=0) out vec4 o;\nvoid main() { o = ";
  const double copy = Score(head + "a; }\n", "mali-t760", &keep).instructions.total;
  const double add = Score(head + "a + c; }\n", "mali-t760", &keep).instructions.total;
  const double mad = Score(head + "a * b + c; }\n", "mali-t760", &keep).instructions.total;
  const StageModel& stage = models_->Find("mali-t760")->fragment;
  EXPECT_DOUBLE_EQ(mad, add);
  EXPECT_DOUBLE_EQ(mad - copy, 1 / stage.alu.simple_per_cycle.value);
}

// The two translations on one stage: issue-slot families count the arithmetic
// pipe only; a word (lima) holds the texture and varying stages too, so the
// same stage read as words is never fewer instructions, and more when
// texture work does not overlap.
TEST_F(Instructions, WordsHoldTextureAndVaryingStages) {
  AnalyzedInput keep;
  const std::string shader =
      Sanity("  c += texture2D(uT0, vUV);\n  c += texture2D(uT1, vUV * 2.0);");
  GpuModel model = *models_->Find("mali-400-mp");
  ASSERT_EQ(model.fragment.instructions.translation, InstructionTranslation::kWords);
  keep = AnalyzeOk(shader);
  const GpuScore words = ScoreOnModel(*keep.analysis, model, models_->budget(model.tier));
  model.fragment.instructions.translation = InstructionTranslation::kIssueSlots;
  const GpuScore slots = ScoreOnModel(*keep.analysis, model, models_->budget(model.tier));
  const double threads = ThreadsPerClock(model.fragment);
  EXPECT_NEAR(slots.instructions.total, slots.total.alu * threads, 1e-9);
  EXPECT_NEAR(words.instructions.total, words.total.estimated() * threads, 1e-9);
  EXPECT_GT(words.instructions.total, slots.instructions.total);
}

// On every bundled model: the arithmetic pipe's cycles per core are the
// instructions over the threads a core issues per clock (issue-slot
// families), and the per-line costs add up to the totals.
TEST_F(Instructions, CyclesAndLinesFollowFromInstructions) {
  AnalyzedInput keep;
  const std::string shader =
      "#version 310 es\nprecision highp float;\nlayout(location=0) in vec4 v;\n"
      "uniform sampler2D t;\nlayout(location=0) out vec4 o;\n"
      "void main() {\n  vec3 n = normalize(v.xyz);\n  vec4 s = texture(t, v.xy);\n"
      "  o = vec4(n, 1.0) * s + pow(s, vec4(2.2));\n}\n";
  for (const GpuModel& m : models_->models) {
    keep = AnalyzeOk(shader);
    const GpuScore s = ScoreOnModel(*keep.analysis, m, models_->budget(m.tier));
    const double threads = ThreadsPerClock(m.fragment);
    if (m.fragment.instructions.translation == InstructionTranslation::kIssueSlots)
      EXPECT_NEAR(s.longest.alu * threads, s.instructions.longest, 1e-9) << m.id;
    double instructions = s.lines.unattributed_instructions, alu = s.lines.unattributed_alu,
           tex = s.lines.unattributed_tex;
    for (const ModelLineCost& l : s.lines.lines) {
      EXPECT_GT(l.line, 0u) << m.id;
      instructions += l.instructions;
      alu += l.alu;
      tex += l.tex;
    }
    EXPECT_NEAR(instructions, s.instructions.total, 1e-9) << m.id;
    EXPECT_NEAR(alu, s.total.alu, 1e-9) << m.id;
    EXPECT_NEAR(tex, s.total.tex, 1e-9) << m.id;
    EXPECT_FALSE(m.fragment.instructions.unit.empty()) << m.id;
    EXPECT_FALSE(m.fragment.instructions.registers_unit.empty()) << m.id;
    EXPECT_FALSE(m.fragment.instructions.confidence.empty()) << m.id;
  }
}

// Instructions per thread are a property of the ISA and its compiler, not of
// the part: models of one architecture counted in one compiler unit (Mali-T604,
// T628 and T760: Midgard bundles; Adreno 305 and 3x0: ir3 slots) must agree on
// every shader, whatever their cores and clocks, or a user comparing a T628
// report with malioc's per-thread figure reads a number the T760 would not
// give for the same code.
// Midgard's bundle carries scalar units (sadd, smul) beside its vector units,
// so four independent scalar multiplies take fewer bundles than four vec4
// multiplies (alu.single_lane_per_cycle against simple_per_cycle); without the
// field both are four vector instructions at one rate.
TEST_F(Instructions, OneLaneOpsIssueAtTheScalarUnitsRate) {
  const std::string preamble =
      "#version 310 es\nprecision highp float;\nlayout(location=0) in vec4 v;\n"
      "layout(location=0) out vec4 o;\nvoid main() {\n";
  AnalyzedInput scalar_keep, vector_keep;
  const GpuScore scalar =
      Score(preamble + "  o = vec4(v.x * v.y, v.y * v.z, v.z * v.w, v.w * v.x);\n}\n", "mali-t760",
            &scalar_keep);
  const GpuScore vector = Score(preamble + "  o = v * v.yzwx * v.zwxy * v.wxyz * v.xzyw;\n}\n",
                                "mali-t760", &vector_keep);
  const StageModel& stage = models_->Find("mali-t760")->stage(Stage::kFragment);
  ASSERT_GT(stage.alu.single_lane_per_cycle.value, stage.alu.simple_per_cycle.value);
  EXPECT_NEAR(vector.instructions.total - scalar.instructions.total,
              4 / stage.alu.simple_per_cycle.value - 4 / stage.alu.single_lane_per_cycle.value,
              1e-3);
  StageModel one_rate = stage;
  one_rate.alu.single_lane_per_cycle.value = 0;
  EXPECT_DOUBLE_EQ(SimpleInstructions(scalar_keep.analysis->profile().longest.alu, one_rate),
                   SimpleInstructions(vector_keep.analysis->profile().longest.alu, one_rate));
}

// raylib's outline_hull.fs writes a constant colour: nothing is live, but
// Midgard reports 2 work registers (as for every fragment shader in
// shared/calibration), so the model's peak is its registers.minimum.
TEST_F(Instructions, RegisterPeakIsAtLeastTheModelsMinimum) {
  AnalyzedInput keep;
  const std::string constant =
      "#version 100\nprecision mediump float;\nvoid main() {\n"
      "  gl_FragColor = vec4(1.0, 0.0, 0.0, 1.0);\n}\n";
  const GpuScore midgard = Score(constant, "mali-t760", &keep);
  const StageModel& stage = models_->Find("mali-t760")->stage(Stage::kFragment);
  ASSERT_GT(stage.registers.minimum.value, 0);
  EXPECT_EQ(midgard.registers, stage.registers.minimum.value);
  StageModel no_floor = stage;
  no_floor.registers.minimum.value = 0;
  EXPECT_LT(RegisterPeak(*keep.analysis, no_floor), stage.registers.minimum.value);
}

TEST_F(Instructions, ModelsOfOneArchitectureAndUnitAgreePerThread) {
  const struct {
    Stage stage;
    const char* source;
  } shaders[] = {
      {Stage::kFragment,
       "#version 310 es\nprecision highp float;\nlayout(location=0) in vec4 v;\n"
       "uniform sampler2D t;\nlayout(location=0) out vec4 o;\n"
       "void main() {\n  vec3 n = normalize(v.xyz);\n  vec4 s = texture(t, v.xy);\n"
       "  o = vec4(n, 1.0) * s + pow(s, vec4(2.2));\n}\n"},
      {Stage::kVertex,
       "#version 310 es\nlayout(location=0) in vec4 p;\nlayout(location=1) in vec3 n;\n"
       "uniform mat4 m;\nout vec3 vn;\n"
       "void main() {\n  vn = normalize(mat3(m) * n);\n  gl_Position = m * p;\n}\n"},
  };
  size_t pairs = 0;
  for (const auto& shader : shaders) {
    AnalyzedInput keep = AnalyzeOk(shader.source, shader.stage);
    for (const GpuModel& a : models_->models) {
      for (const GpuModel& b : models_->models) {
        if (&a >= &b || a.architecture != b.architecture ||
            a.stage(shader.stage).instructions.unit != b.stage(shader.stage).instructions.unit)
          continue;
        ++pairs;
        const GpuScore sa = ScoreOnModel(*keep.analysis, a, models_->budget(a.tier));
        const GpuScore sb = ScoreOnModel(*keep.analysis, b, models_->budget(b.tier));
        EXPECT_DOUBLE_EQ(sa.instructions.total, sb.instructions.total) << a.id << " vs " << b.id;
        EXPECT_DOUBLE_EQ(sa.instructions.complex, sb.instructions.complex)
            << a.id << " vs " << b.id;
      }
    }
  }
  EXPECT_GE(pairs, 6u);  // Midgard's three, Adreno 3xx's two, ... on both stages
}

}  // namespace
}  // namespace tierlint
