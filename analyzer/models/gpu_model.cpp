#include "models/gpu_model.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <sstream>

#include <nlohmann/json.hpp>
#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validator.hpp>

#include "core/file_io.h"
#include "core/json.h"
#include "models/embedded.h"

namespace tierlint {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const char* EmbeddedText(const std::string& name) {
  for (size_t i = 0; i < kEmbeddedModelFileCount; ++i)
    if (name == kEmbeddedModelFiles[i].name) return kEmbeddedModelFiles[i].text;
  return nullptr;
}

// A parsed schema, built once per process.
class SchemaValidator {
 public:
  explicit SchemaValidator(const std::string& schema_file) : schema_file_(schema_file) {
    const char* text = EmbeddedText(schema_file);
    if (!text) {
      error_ = "internal error: schema " + schema_file + " is not embedded";
      return;
    }
    try {
      schema_json_ = json::parse(text);
      valijson::SchemaParser parser;
      valijson::adapters::NlohmannJsonAdapter adapter(schema_json_);
      parser.populateSchema(adapter, schema_);
    } catch (const std::exception& e) {
      error_ = "internal error: schema " + schema_file + " does not load: " + e.what();
    }
  }

  // Empty when valid; otherwise "file: error: at /key/path: what is wrong
  // (got VALUE)" lines, one per offending key.
  std::string Validate(const json& document, const std::string& file) const {
    if (!error_.empty()) return error_;
    valijson::Validator validator;
    valijson::ValidationResults results;
    valijson::adapters::NlohmannJsonAdapter target(document);
    if (validator.validate(schema_, target, &results)) return {};
    std::vector<std::string> lines;
    valijson::ValidationResults::Error error;
    while (results.popError(error)) {
      // valijson also reports every enclosing object that failed because of
      // a key inside it; those say nothing new.
      if (error.description.rfind("Failed to validate against schema", 0) == 0) continue;
      std::string pointer;
      for (const std::string& part : error.context) {
        if (part == "<root>") continue;
        // "[key]" parts; array indices come as "[0]" too.
        pointer += "/" + (part.size() >= 2 && part.front() == '[' && part.back() == ']'
                              ? part.substr(1, part.size() - 2)
                              : part);
      }
      std::string description = Tidy(error.description);
      static const std::regex kUnknownKey(R"(additionalProperties' constraints: '([^']*)')");
      std::smatch unknown;
      if (std::regex_search(error.description, unknown, kUnknownKey)) {
        pointer += "/" + unknown[1].str();
        description = "unknown key (see gpu_models/" + schema_file_ + ")";
      }
      std::string line =
          file + ": error: at " + (pointer.empty() ? "/" : pointer) + ": " + description;
      try {
        const json& value = document.at(json::json_pointer(pointer));
        if (value.is_primitive()) {
          std::string shown = value.dump(-1, ' ', false, json::error_handler_t::replace);
          if (shown.size() > 60) shown = shown.substr(0, 57) + "...";
          line += " (got " + shown + ")";
        }
      } catch (const std::exception&) {
        // A key that is missing or misspelt has no value to show.
      }
      if (std::find(lines.begin(), lines.end(), line) == lines.end()) lines.push_back(line);
    }
    if (lines.empty()) return file + ": error: does not match " + schema_file_;
    std::string out;
    for (size_t i = 0; i < lines.size() && i < 6; ++i) out += (i ? "\n" : "") + lines[i];
    return out;
  }

 private:
  // valijson's words, lower-cased and without "0.000000" noise.
  static std::string Tidy(std::string text) {
    static const std::regex kZeros(R"((\d)\.0+\b)");
    text = std::regex_replace(text, kZeros, "$1");
    if (!text.empty() && text.back() == '.') text.pop_back();
    if (!text.empty() && std::isupper(static_cast<unsigned char>(text[0])) &&
        !(text.size() > 1 && std::isupper(static_cast<unsigned char>(text[1]))))
      text[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(text[0])));
    return text;
  }

  std::string schema_file_;
  json schema_json_;
  valijson::Schema schema_;
  std::string error_;
};

const SchemaValidator& ModelSchema() {
  static const auto* validator = new SchemaValidator("schema/gpu-model.schema.json");
  return *validator;
}
const SchemaValidator& TierSchema() {
  static const auto* validator = new SchemaValidator("schema/tiers.schema.json");
  return *validator;
}

Sourced ReadSourced(const json& j) {
  Sourced s;
  if (!j.is_object()) return s;
  if (j.contains("value") && j["value"].is_number()) s.value = j["value"].get<double>();
  s.source = j.value("source", "");
  s.confidence = j.value("confidence", "");
  s.note = j.value("note", "");
  return s;
}

// An issue-slot number the schema makes optional: absent, the model charges
// none, and says so where the number is listed.
Sourced ReadOptionalSlots(const json& parent, const char* key) {
  if (parent.contains(key)) return ReadSourced(parent.at(key));
  Sourced none;
  none.source = "not in the model file: none charged";
  none.confidence = "estimated";
  return none;
}

// The stage's instruction unit; a model file without one (written before the
// field existed) gets the arithmetic pipe's issue slots, marked estimated.
StageModel::Instructions ReadInstructions(const json& j, const StageModel& stage) {
  StageModel::Instructions out;
  if (!j.contains("instructions")) {
    out.unit = stage.alu.is_vector() ? "vec4 ALU instructions per thread (estimated unit)"
                                     : "scalar ALU issue slots per thread (estimated unit)";
    out.registers_unit = stage.registers.vec4_granularity ? "vec4 registers (estimated)"
                                                          : "32-bit scalar registers (estimated)";
    out.source = "not in the model file: the arithmetic pipe's issue slots";
    out.confidence = "estimated";
    return out;
  }
  const json& i = j.at("instructions");
  out.translation = i.at("translation") == "words" ? InstructionTranslation::kWords
                                                   : InstructionTranslation::kIssueSlots;
  out.unit = i.at("unit").get<std::string>();
  out.registers_unit = i.at("registers_unit").get<std::string>();
  out.source = i.value("source", "");
  out.confidence = i.value("confidence", "");
  out.note = i.value("note", "");
  return out;
}

StageModel ReadStage(const json& j) {
  StageModel stage;
  const json& alu = j.at("alu");
  const std::string organisation = alu.at("organisation").get<std::string>();
  stage.alu.organisation = organisation == "vec4"          ? AluOrganisation::kVec4
                           : organisation == "vliw_scalar" ? AluOrganisation::kVliwScalar
                           : organisation == "wide_vector" ? AluOrganisation::kWideVector
                                                           : AluOrganisation::kScalar;
  stage.alu.lanes_per_core = ReadSourced(alu.at("lanes_per_core"));
  stage.alu.vector_width = ReadSourced(alu.at("vector_width"));
  stage.alu.simple_per_cycle = ReadSourced(alu.at("simple_per_cycle"));
  stage.alu.fp16_simple_per_cycle = ReadSourced(alu.at("fp16_simple_per_cycle"));
  stage.alu.complex_per_cycle = ReadSourced(alu.at("complex_per_cycle"));
  stage.alu.complex_issue =
      alu.at("complex_issue") == "parallel" ? ComplexIssue::kParallel : ComplexIssue::kShared;
  for (size_t k = 0; k < kComplexOpCount; ++k)
    stage.alu.complex_cycles[k] =
        ReadSourced(alu.at("complex_cycles").at(ComplexOpName(static_cast<ComplexOp>(k))));
  stage.alu.fused_mad = alu.at("fused_mad").get<bool>();
  stage.alu.removes_dead_lanes = alu.at("removes_dead_lanes").get<bool>();
  stage.alu.per_shader_slots = ReadOptionalSlots(alu, "per_shader_slots");
  stage.alu.dependent_alu_slots = ReadOptionalSlots(alu, "dependent_alu_slots");
  stage.alu.dependent_sync_slots = ReadOptionalSlots(alu, "dependent_sync_slots");
  stage.alu.indexed_uniform_slots = ReadOptionalSlots(alu, "indexed_uniform_slots");
  stage.alu.complex_issue_slots = ReadOptionalSlots(alu, "complex_issue_slots");
  stage.alu.single_lane_per_cycle = ReadOptionalSlots(alu, "single_lane_per_cycle");

  const json& precision = j.at("precision");
  const std::string mode = precision.at("mode").get<std::string>();
  stage.precision.mode = mode == "fp16_only"   ? PrecisionMode::kFp16Only
                         : mode == "fp16_star" ? PrecisionMode::kFp16Star
                         : mode == "fp32_fp16" ? PrecisionMode::kFp32Fp16
                         : mode == "fp20"      ? PrecisionMode::kFp20
                                               : PrecisionMode::kFp32;
  stage.precision.lowp = precision.value("lowp", "");
  stage.precision.source = precision.value("source", "");
  stage.precision.confidence = precision.value("confidence", "");

  const json& texture = j.at("texture");
  stage.texture.bilinear_per_cycle = ReadSourced(texture.at("bilinear_per_cycle"));
  stage.texture.trilinear_multiplier = ReadSourced(texture.at("trilinear_multiplier"));
  stage.texture.cube_multiplier = ReadSourced(texture.at("cube_multiplier"));
  stage.texture.cube_lod_multiplier = ReadSourced(texture.at("cube_lod_multiplier"));
  stage.texture.nonconstant_lod_multiplier = ReadSourced(texture.at("nonconstant_lod_multiplier"));
  stage.texture.dependent_multiplier = ReadSourced(texture.at("dependent_multiplier"));
  stage.texture.alu_slots_per_fetch = ReadOptionalSlots(texture, "alu_slots_per_fetch");
  const std::string cube_lod = texture.at("cube_lod").get<std::string>();
  stage.texture.cube_lod = cube_lod == "core"        ? CubeLodSupport::kCore
                           : cube_lod == "extension" ? CubeLodSupport::kExtension
                                                     : CubeLodSupport::kUnavailable;

  const json& varyings = j.at("varyings");
  stage.varyings.components_per_cycle = ReadSourced(varyings.at("components_per_cycle"));
  stage.varyings.max_vec4 = ReadSourced(varyings.at("max_vec4"));

  stage.pipe_overlap = ReadSourced(j.at("pipe_overlap"));
  const json& registers = j.at("registers");
  stage.registers.vec4_granularity = registers.at("granularity") == "vec4";
  stage.registers.file_per_thread = ReadSourced(registers.at("file_per_thread"));
  stage.registers.full_occupancy = ReadSourced(registers.at("full_occupancy"));
  stage.registers.fp16_per_register = ReadSourced(registers.at("fp16_per_register"));
  const json& steps = registers.at("occupancy_steps");
  stage.registers.occupancy_source = ReadSourced(steps);
  for (const json& step : steps.at("value"))
    stage.registers.occupancy_steps.push_back(
        {step.at("max_registers").get<int>(), step.at("threads").get<int>()});
  stage.registers.spill = registers.value("spill", "memory");
  stage.registers.spill_slots_per_register =
      ReadOptionalSlots(registers, "spill_slots_per_register");
  stage.registers.minimum = ReadOptionalSlots(registers, "minimum");
  stage.instructions = ReadInstructions(j, stage);
  return stage;
}

std::string Hash(const std::string& text) {
  // FNV-1a, 64-bit: a fingerprint of the model data for cache keys.
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  std::ostringstream out;
  out << std::hex << h;
  return out.str();
}

Result<json> ParseJson(const std::string& text, const std::string& file) {
  json j;
  JsonSyntaxError syntax;
  if (!ParseJsonText(text, &j, &syntax))
    return Error{file + syntax.Position() + ": error: malformed JSON: " + syntax.message};
  return j;
}

Result<std::array<TierBudget, 3>> ParseTiers(const std::string& text, const std::string& file) {
  auto document = ParseJson(text, file);
  if (!document) return Error{document.error()};
  std::string problems = TierSchema().Validate(*document, file);
  if (!problems.empty()) return Error{problems};
  std::array<TierBudget, 3> budgets;
  try {
    for (Tier tier : {Tier::kLow, Tier::kMid, Tier::kHigh}) {
      const json& t = document->at("tiers").at(TierName(tier));
      TierBudget& b = budgets[static_cast<size_t>(tier)];
      b.tier = tier;
      b.width = ReadSourced(t.at("width"));
      b.height = ReadSourced(t.at("height"));
      b.fps = ReadSourced(t.at("fps"));
      b.overdraw = ReadSourced(t.at("overdraw"));
    }
  } catch (const std::exception& e) {
    return Error{file + ": error: " + e.what()};
  }
  return budgets;
}

}  // namespace

const char* InstructionTranslationName(InstructionTranslation translation) {
  return translation == InstructionTranslation::kWords ? "words" : "issue_slots";
}

const char* AluOrganisationName(AluOrganisation organisation) {
  switch (organisation) {
    case AluOrganisation::kVec4:
      return "vec4";
    case AluOrganisation::kScalar:
      return "scalar";
    case AluOrganisation::kVliwScalar:
      return "vliw_scalar";
    case AluOrganisation::kWideVector:
      return "wide_vector";
  }
  return "scalar";
}

const char* PrecisionModeName(PrecisionMode mode) {
  switch (mode) {
    case PrecisionMode::kFp32:
      return "fp32";
    case PrecisionMode::kFp16Only:
      return "fp16_only";
    case PrecisionMode::kFp16Star:
      return "fp16_star";
    case PrecisionMode::kFp32Fp16:
      return "fp32_fp16";
    case PrecisionMode::kFp20:
      return "fp20";
  }
  return "fp32";
}

const char* TierName(Tier tier) {
  switch (tier) {
    case Tier::kLow:
      return "low";
    case Tier::kMid:
      return "mid";
    case Tier::kHigh:
      return "high";
  }
  return "high";
}

std::optional<Tier> ParseTier(const std::string& name) {
  if (name == "low") return Tier::kLow;
  if (name == "mid") return Tier::kMid;
  if (name == "high") return Tier::kHigh;
  return std::nullopt;
}

const StageModel& GpuModel::stage(Stage stage) const {
  if (stage == Stage::kVertex) return vertex;
  if (stage == Stage::kCompute && compute) return *compute;
  return fragment;
}

bool GpuModel::HasExtension(const std::string& name) const {
  return std::find(extensions.begin(), extensions.end(), name) != extensions.end();
}

const GpuModel* ModelSet::Find(const std::string& id) const {
  for (const GpuModel& m : models)
    if (m.id == id) return &m;
  return nullptr;
}

Result<GpuModel> ParseModel(const std::string& text, const std::string& file, SchemaCheck check) {
  auto document = ParseJson(text, file);
  if (!document) return Error{document.error()};
  if (check == SchemaCheck::kValidate) {
    std::string problems = ModelSchema().Validate(*document, file);
    if (!problems.empty()) return Error{problems};
  }
  const json& j = *document;
  GpuModel model;
  try {
    model.file = file;
    model.id = j.at("id").get<std::string>();
    const std::string stem = fs::path(file).stem().string();
    if (stem != model.id)
      return Error{file + ": error: at /id: the id '" + model.id + "' must equal the file name '" +
                   stem + "'"};
    model.name = j.at("name").get<std::string>();
    model.vendor = j.at("vendor").get<std::string>();
    model.architecture = j.at("architecture").get<std::string>();
    model.performance_band = j.value("performance_band", "");
    model.tier = ParseTier(j.at("tier").get<std::string>()).value_or(Tier::kHigh);
    model.market_share_percent = ReadSourced(j.at("market_share_percent"));
    model.gles = j.at("api").at("gles").get<std::string>();
    model.extensions = j.at("api").at("extensions").get<std::vector<std::string>>();
    if (j.at("api").contains("vulkan"))
      model.vulkan = j.at("api").at("vulkan").at("value").get<std::string>();
    model.device_example = j.at("device").value("example", "");
    model.cores = ReadSourced(j.at("device").at("cores"));
    model.clock_mhz = ReadSourced(j.at("device").at("clock_mhz"));
    model.seed_flops_per_tex = ReadSourced(j.at("seed_alu_tex").at("flops_per_tex"));
    model.seed_alu_label = j.at("seed_alu_tex").value("alu_label", "");
    model.seed_precision_label = j.at("seed_alu_tex").value("precision_label", "");
    model.fragment = ReadStage(j.at("stages").at("fragment"));
    model.vertex = ReadStage(j.at("stages").at("vertex"));
    if (j.at("stages").contains("compute")) model.compute = ReadStage(j.at("stages").at("compute"));
    if (j.contains("notes")) model.notes = j.at("notes").get<std::vector<std::string>>();
    if (j.contains("calibration"))
      for (const json& target : j.at("calibration").at("reference_targets"))
        model.calibration_targets.push_back(
            {target.at("target").get<std::string>(), target.at("why").get<std::string>()});
  } catch (const std::exception& e) {
    return Error{file + ": error: " + e.what()};
  }
  // Checks a schema cannot express.
  std::vector<std::pair<const char*, const StageModel*>> stages = {{"fragment", &model.fragment},
                                                                   {"vertex", &model.vertex}};
  if (model.compute) stages.emplace_back("compute", &*model.compute);
  for (const auto& [name, stage] : stages) {
    const auto& steps = stage->registers.occupancy_steps;
    for (size_t i = 1; i < steps.size(); ++i)
      if (steps[i].max_registers <= steps[i - 1].max_registers)
        return Error{file + ": error: at /stages/" + name + "/registers/occupancy_steps/value/" +
                     std::to_string(i) + "/max_registers: max_registers must ascend (got " +
                     std::to_string(steps[i].max_registers) + " after " +
                     std::to_string(steps[i - 1].max_registers) + ")"};
  }
  return model;
}

Result<ModelSet> LoadModels(const std::string& models_dir) {
  ModelSet set;
  std::map<std::string, GpuModel> by_id;
  std::string fingerprint_text;
  std::string tiers_text, tiers_file = "gpu_models/tiers.json";
  for (size_t i = 0; i < kEmbeddedModelFileCount; ++i) {
    const std::string name = kEmbeddedModelFiles[i].name;
    if (name.rfind("schema/", 0) == 0) continue;
    if (name == "tiers.json") {
      tiers_text = kEmbeddedModelFiles[i].text;
      continue;
    }
    // The built-in models passed the schema when this binary was tested
    // (ModelSet.BundledModelsPassTheSchema); validating them again on every
    // run would be a third of a cached run's time.
    auto model =
        ParseModel(kEmbeddedModelFiles[i].text, "gpu_models/" + name, SchemaCheck::kTrusted);
    if (!model) return Error{model.error()};
    fingerprint_text += kEmbeddedModelFiles[i].text;
    by_id[model->id] = std::move(model.value());
  }
  if (!models_dir.empty()) {
    std::error_code ec;
    if (!fs::is_directory(models_dir, ec))
      return Error{models_dir + ": error: --models needs a folder of model .json files"};
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(models_dir, ec))
      if (entry.path().extension() == ".json" && entry.is_regular_file(ec))
        files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    for (const fs::path& path : files) {
      const std::optional<std::string> read = ReadFile(path.string());
      if (!read) return Error{path.string() + ": error: cannot read the file"};
      const std::string& text = *read;
      if (path.filename() == "tiers.json") {
        tiers_text = text;
        tiers_file = path.string();
        continue;
      }
      auto model = ParseModel(text, path.string());
      if (!model) return Error{model.error()};
      fingerprint_text += text;
      by_id[model->id] = std::move(model.value());
    }
  }
  if (tiers_text.empty()) return Error{"internal error: gpu_models/tiers.json is not embedded"};
  auto budgets = ParseTiers(tiers_text, tiers_file);
  if (!budgets) return Error{budgets.error()};
  set.budgets = *budgets;
  fingerprint_text += tiers_text;
  for (auto& [id, model] : by_id) set.models.push_back(std::move(model));
  set.fingerprint = Hash(fingerprint_text);
  return set;
}

}  // namespace tierlint
