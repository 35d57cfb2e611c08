// per-vertex-candidate: fragment-shader math that depends only on interpolated
// inputs, uniforms and constants (no texture result), which the seed's mid tier
// moves to the vertex shader ("Per-vertex lighting": diffuse, SH ambient and the
// reflection vector per vertex, only specular per pixel).
#include <algorithm>
#include <map>
#include <unordered_map>

#include "rules/rules.h"

namespace tierlint {
namespace {

// What a value is computed from.
enum class Source : uint8_t {
  kUniform,  // constants and uniforms only: the same for the whole draw
  kVarying,  // interpolated inputs (and uniforms, constants): per-vertex candidate
  kPixel,    // anything else: textures, derivatives, gl_FragCoord, phis, memory
};

class SourceClassifier {
 public:
  explicit SourceClassifier(const ir::Module& module) : module_(module) {}

  Source Classify(ir::Id id, int depth = 0) {
    if (module_.constant(id)) return Source::kUniform;
    auto memo = memo_.find(id);
    if (memo != memo_.end()) return memo->second;
    Source result = Source::kPixel;
    if (depth < 256) {
      if (const ir::Instruction* d = module_.def(id)) result = ClassifyDef(*d, depth);
    }
    memo_[id] = result;
    return result;
  }

 private:
  Source ClassifyDef(const ir::Instruction& d, int depth) {
    if (d.opcode == spv::OpLoad && !d.operands.empty()) {
      ir::Id pointer = d.operands[0];
      Source index_source = Source::kUniform;
      if (const ir::Instruction* chain = module_.def(pointer);
          chain &&
          (chain->opcode == spv::OpAccessChain || chain->opcode == spv::OpInBoundsAccessChain) &&
          !chain->operands.empty()) {
        for (size_t i = 1; i < chain->operands.size(); ++i)
          index_source = Worst(index_source, Classify(chain->operands[i], depth + 1));
        pointer = chain->operands[0];
      }
      auto var = module_.variables.find(pointer);
      if (var == module_.variables.end()) return Source::kPixel;
      if (var->second == spv::StorageClassInput && !module_.builtins.count(pointer))
        return Worst(Source::kVarying, index_source);
      if (var->second == spv::StorageClassUniform ||
          var->second == spv::StorageClassUniformConstant ||
          var->second == spv::StorageClassPushConstant)
        return index_source;
      return Source::kPixel;
    }
    const OpCostEntry& entry = EntryFor(module_, d);
    if (entry.category != OpCategory::kArithmetic && entry.category != OpCategory::kFree)
      return Source::kPixel;
    // Derivatives exist only per pixel; a phi merges values by a branch the
    // vertex shader does not take; a call is not followed.
    if (entry.reads_quad_neighbours || d.opcode == spv::OpPhi || d.opcode == spv::OpFunctionCall)
      return Source::kPixel;
    // Operands that are ids (shuffle selectors and extract indices are literals).
    size_t id_operands = d.operands.size();
    if (d.opcode == spv::OpVectorShuffle || d.opcode == spv::OpCompositeInsert)
      id_operands = std::min<size_t>(2, id_operands);
    else if (d.opcode == spv::OpCompositeExtract)
      id_operands = std::min<size_t>(1, id_operands);
    Source result = Source::kUniform;
    for (size_t i = 0; i < id_operands; ++i)
      result = Worst(result, Classify(d.operands[i], depth + 1));
    return result;
  }

  static Source Worst(Source a, Source b) { return a > b ? a : b; }

  const ir::Module& module_;
  std::unordered_map<ir::Id, Source> memo_;
};

}  // namespace

Rule PerVertexCandidateRule() {
  Rule rule;
  rule.info.id = "per-vertex-candidate";
  rule.info.summary = "fragment math that uses only varyings and uniforms could run per vertex";
  rule.info.default_severity = Severity::kNote;
  rule.info.what_it_flags =
      "A fragment shader, on a mid-tier model, with at least `min_ops` ALU instructions whose "
      "operands trace back only to interpolated inputs (varyings), uniforms and constants, at "
      "least one of them a varying: no texture result, derivative, gl_FragCoord, memory load or "
      "value merged by a branch (phi) is involved. Typical: normalize(vNormal), the diffuse N.L "
      "from the interpolated normal, SH ambient from it, the reflection vector from the "
      "interpolated view direction and normal. Work from uniforms and constants alone is not "
      "counted (it belongs on the CPU). The heuristic is deliberately simple: it does not know "
      "whether the result stays correct when interpolated (normalize() of an interpolated "
      "vector is not linear, a specular power even less so), so it is a note that the work is "
      "per-vertex-shaped, for the author to judge. The finding is at the line with the most such "
      "instructions; the note gives their ALU cycles on the model against the shader's, and the "
      "components of the values that would become new varyings (where such work meets "
      "per-pixel work).";
  rule.info.why =
      "The seed's \"Per-vertex lighting\" slide for medium-end hardware (\"Lower bandwidth, "
      "GFLOPs are meh\"): \"Diffuse and ambient per-vertex\", \"Specular per-pixel\", "
      "\"Environment reflection vector per-vertex\": \"moving as much as possible to vertex "
      "shader leaving only specular BRDF part per-pixel\". A mesh has far fewer vertices than "
      "the pixels it covers (the seed's test scene: 50K vertices covering the screen at more "
      "than 3x overdraw).";
  rule.info.example =
      "varying vec3 vNormalWorld;\n"
      "vec3 N = normalize(vNormalWorld);\n"
      "vec3 ambient = shEvaluate(N);                          // from the normal only\n"
      "float NoL = max(dot(N, uLightDir), 0.0);              // diffuse from the normal only";
  rule.info.instead =
      "Compute it in the vertex shader and pass the result as a varying (vDiffuseLight, "
      "vAmbientLight, vReflectionWorld in shaders/brdf/mid_tier_per_vertex.vert), keeping only "
      "the specular BRDF per pixel, in tangent space to save the per-pixel matrix-vector "
      "transformation (the seed's \"Specular in Tangent space\").";
  rule.info.models_affected =
      "Models of the mid tier in the model data (tier \"mid\": SGX54x, Mali-400 MP, Tegra 3, "
      "Adreno 305 in the shipped data).";
  rule.info.options = {
      {"min_ops", 8, "fewer per-vertex-shaped ALU instructions than this are not reported"}};
  rule.check = [](RuleContext& ctx) {
    if (ctx.analysis().stage() != Stage::kFragment) return;
    const ir::Module& module = ctx.analysis().module();
    SourceClassifier classifier(module);
    // Users of each value, to find where candidate values meet per-pixel work.
    std::unordered_map<ir::Id, std::vector<const ir::Instruction*>> users;
    for (const ir::Block& block : ctx.analysis().entry().blocks)
      for (const ir::Instruction& instruction : block.instructions)
        for (uint32_t operand : instruction.operands) users[operand].push_back(&instruction);

    AluByPrecision work, all_work;
    size_t candidates = 0;
    double frontier_components = 0;
    std::map<std::pair<uint32_t, uint32_t>, std::pair<size_t, const ir::Instruction*>> per_line;
    for (const ir::Block& block : ctx.analysis().entry().blocks)
      for (const ir::Instruction& instruction : block.instructions) {
        if (!instruction.result) continue;
        const OpCostEntry& entry = EntryFor(module, instruction);
        if (entry.category != OpCategory::kArithmetic) continue;
        uint32_t n = module.ComponentCount(instruction.type);
        if (entry.basis == OpCostEntry::Basis::kOperand && !instruction.operands.empty()) {
          const ir::Instruction* operand = module.def(instruction.operands[0]);
          if (operand) n = module.ComponentCount(operand->type);
        }
        const Precision precision =
            module.IsRelaxed(instruction) ? Precision::kFp16 : Precision::kFp32;
        all_work[precision] += ExpandWork(entry, n);
        if (classifier.Classify(instruction.result) != Source::kVarying) continue;
        ++candidates;
        work[precision] += ExpandWork(entry, n);
        auto& line = per_line[{instruction.line.file, instruction.line.line}];
        if (!line.second) line.second = &instruction;
        ++line.first;
      }
    // Where computed per-vertex-shaped values meet per-pixel work (a per-pixel
    // user, a store, a branch), they would become new varyings.
    std::unordered_map<ir::Id, bool> computed;
    for (const ir::Block& block : ctx.analysis().entry().blocks)
      for (const ir::Instruction& instruction : block.instructions) {
        if (!instruction.result || classifier.Classify(instruction.result) != Source::kVarying)
          continue;
        const OpCostEntry& entry = EntryFor(module, instruction);
        bool is_computed = entry.category == OpCategory::kArithmetic;
        if (!is_computed && entry.category == OpCategory::kFree)
          for (uint32_t operand : instruction.operands) {
            auto it = computed.find(operand);
            if (it != computed.end() && it->second) is_computed = true;
          }
        computed[instruction.result] = is_computed;
        if (!is_computed) continue;
        auto it = users.find(instruction.result);
        if (it == users.end()) continue;
        for (const ir::Instruction* user : it->second) {
          if (user->result && classifier.Classify(user->result) != Source::kPixel) continue;
          frontier_components += module.ComponentCount(instruction.type);
          break;
        }
      }
    if (candidates == 0 || candidates < ctx.option("min_ops")) return;
    const ir::Instruction* hottest = nullptr;
    size_t hottest_count = 0;
    for (const auto& [key, line] : per_line)
      if (key.second != 0 && line.first > hottest_count &&
          ctx.Locate(line.second->line).file == ctx.input().file) {
        hottest_count = line.first;
        hottest = line.second;
      }
    const SourceLocation where = hottest ? ctx.Locate(hottest->line) : ctx.EntryLocation();
    const AluWork sum = work.Sum();
    // Both sides are counted the same way (the op table's expansion, without
    // the MAD fusion of the cost engine), and the share is applied to the
    // shader's ALU cycles on the model.
    auto alu_cycles = [](const AluByPrecision& alu, const StageModel& stage) {
      const double simple = SimpleCycles(alu, stage), complex = ComplexCycles(alu, stage);
      return stage.alu.complex_issue == ComplexIssue::kShared ? simple + complex
                                                              : std::max(simple, complex);
    };
    for (const GpuModel* m : ctx.models()) {
      if (m->tier != Tier::kMid) continue;
      const StageModel& stage = m->fragment;
      const double all_estimate = alu_cycles(all_work, stage);
      const double share = all_estimate > 0 ? alu_cycles(work, stage) / all_estimate : 0;
      const GpuScore* score = ScoreFor(ctx, *m);
      const double all = score ? score->total.alu : all_estimate;
      const double cycles = share * all;
      const std::string note =
          std::to_string(candidates) + " ALU instructions (" + FormatNumber(sum.simple) +
          " scalar ops, " + FormatNumber(sum.complex_total()) +
          " complex) use only varyings, uniforms and constants: about " + FormatNumber(cycles) +
          " of " + FormatNumber(all) + " ALU cycles per fragment (" + FormatNumber(100.0 * share) +
          "%); about " + FormatNumber(frontier_components) +
          " varying components would carry the results (" + TierName(m->tier) + " tier)";
      ctx.Report(where,
                 "math from varyings and uniforms only could move to the vertex shader on the "
                 "mid tier",
                 m, note,
                 Json{{"instructions", candidates},
                      {"scalar_ops", Number(sum.simple)},
                      {"complex_ops", Number(sum.complex_total())},
                      {"alu_cycles", Number(cycles)},
                      {"shader_alu_cycles", Number(all)},
                      {"share_percent", Number(100.0 * share)},
                      {"varying_components", Number(frontier_components)}});
    }
  };
  return rule;
}

}  // namespace tierlint
