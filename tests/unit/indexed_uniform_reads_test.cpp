// Indexed uniform reads (analyses/indexed_uniform_reads.h) and the slots ir3's
// model charges for them and for its complex ops (cost/instructions.h), on
// vertex shaders shaped like the calibration's skinning shaders
// (shared/calibration/stats.csv, synth/s0146.vert: 76 cat1 for 4 mat4 bones).
#include "analyses/indexed_uniform_reads.h"

#include "cost/cost_engine.h"
#include "models/gpu_model.h"
#include "test_util.h"

namespace tierlint {
namespace {

using testing::AnalyzeOk;
using testing::BuiltInModels;

// A bone read with an attribute index, or with a constant one.
std::string Skinned(const std::string& index) {
  return "#version 100\nuniform mat4 uBones[4];\nattribute vec4 aPosition;\n"
         "attribute vec4 aJoints;\nvoid main() {\n  gl_Position = uBones[" +
         index + "] * aPosition;\n}\n";
}

double EntryIndexedComponents(const std::string& source) {
  auto input = AnalyzeOk(source, Stage::kVertex);
  const ShaderAnalysis& a = *input.analysis;
  return IndexedUniformComponents(a.module(), a.entry().blocks[0]);
}

// A mat4 read through a computed index is 16 components moved through the
// address register; a constant index is read in place.
TEST(IndexedUniformReads, ComputedIndexCountsEveryLoadedComponent) {
  EXPECT_EQ(EntryIndexedComponents(Skinned("int(aJoints.x)")), 16);
  EXPECT_EQ(EntryIndexedComponents(Skinned("2")), 0);
}

// A loop over the bones that the front end unrolls leaves constant indices.
TEST(IndexedUniformReads, UnrolledLoopIndicesAreConstants) {
  const std::string shader =
      "#version 100\nuniform mat4 uBones[4];\nattribute vec4 aPosition;\nvoid main() {\n"
      "  vec4 p = vec4(0.0);\n  for (int i = 0; i < 4; ++i) p += uBones[i] * aPosition;\n"
      "  gl_Position = p;\n}\n";
  EXPECT_EQ(EntryIndexedComponents(shader), 0);
}

double Slots(const std::string& source, const char* id) {
  return testing::InstructionsPerThread(source, id, Stage::kVertex);
}

// The same product costs ir3 the indexed moves on top when its matrix is read
// through a computed index (the index's own conversion is one more op).
TEST(Ir3IssueStream, IndexedBoneCostsItsMovesOnTop) {
  for (const char* id : {"adreno-3x0", "adreno-4x0"}) {
    const GpuModel* model = BuiltInModels().Find(id);
    ASSERT_NE(model, nullptr);
    const StageModel& vertex = model->vertex;
    ASSERT_GT(vertex.alu.indexed_uniform_slots.value, 0) << id;
    const double one_op = 1 / vertex.alu.simple_per_cycle.value;
    EXPECT_NEAR(Slots(Skinned("int(aJoints.x)"), id) - Slots(Skinned("2"), id),
                16 * vertex.alu.indexed_uniform_slots.value + one_op, 1e-6)
        << id;
  }
}

// A complex op takes its own slots in ir3's one issue stream: adding an
// inversesqrt adds its complex_issue_slots (and nothing for a simple op).
TEST(Ir3IssueStream, ComplexOpTakesSlotsInTheStream) {
  const std::string head =
      "#version 100\nattribute vec4 aPosition;\nvoid main() {\n  gl_Position = aPosition";
  for (const char* id : {"adreno-3x0", "adreno-4x0"}) {
    const GpuModel* model = BuiltInModels().Find(id);
    ASSERT_NE(model, nullptr);
    const double slots = model->vertex.alu.complex_issue_slots.value;
    ASSERT_GT(slots, 0) << id;
    EXPECT_NEAR(Slots(head + " * inversesqrt(aPosition.w);\n}\n", id) -
                    Slots(head + " * aPosition.w;\n}\n", id),
                slots, 1e-6)
        << id;
  }
}

}  // namespace
}  // namespace tierlint
