#include "ir/spirv_reader.h"

#include <cstring>
#include <string>

namespace tierlint::ir {
namespace {

constexpr uint32_t kHeaderWords = 5;

// SPIR-V's enums are unscoped with enumerators up to 0x7fffffff, so a word
// above that is outside their range and casting it is undefined behaviour; an
// unvalidated module can hold one anywhere. Such words become the enum's Max.
template <typename Enum>
Enum ToEnum(uint32_t word) {
  return static_cast<Enum>(word <= 0x7fffffffu ? word : 0x7fffffffu);
}

// A literal string packed in words; stops at the buffer's end if there is no NUL.
std::string ReadLiteralString(const uint32_t* words, size_t count, size_t* consumed) {
  std::string out;
  size_t i = 0;
  for (; i < count; ++i) {
    uint32_t word = words[i];
    bool terminated = false;
    for (int byte = 0; byte < 4; ++byte) {
      char c = static_cast<char>((word >> (8 * byte)) & 0xffu);
      if (c == '\0') {
        terminated = true;
        break;
      }
      out.push_back(c);
    }
    if (terminated) {
      ++i;
      break;
    }
  }
  if (consumed) *consumed = i;
  return out;
}

double DecodeScalar(const Module& module, Id type_id, const uint32_t* words, size_t count) {
  const Type* type = module.type(type_id);
  if (!type || count == 0) return 0.0;
  if (type->kind == TypeKind::kFloat) {
    if (type->width == 32) {
      float f;
      std::memcpy(&f, &words[0], sizeof f);
      return f;
    }
    if (type->width == 64 && count >= 2) {
      uint64_t bits = static_cast<uint64_t>(words[0]) | (static_cast<uint64_t>(words[1]) << 32);
      double d;
      std::memcpy(&d, &bits, sizeof d);
      return d;
    }
    if (type->width == 16) {
      // IEEE half: decode by hand, no F16C dependency.
      uint32_t h = words[0] & 0xffffu;
      uint32_t sign = h >> 15, exponent = (h >> 10) & 0x1f, mantissa = h & 0x3ff;
      double magnitude;
      if (exponent == 0) {
        magnitude = mantissa * (1.0 / (1 << 24));
      } else if (exponent == 31) {
        magnitude = mantissa ? 0.0 / 0.0 : 1.0 / 0.0;
      } else {
        magnitude = (1.0 + mantissa / 1024.0) * static_cast<double>(1u << exponent) / (1 << 15);
      }
      return sign ? -magnitude : magnitude;
    }
    return 0.0;
  }
  if (type->kind == TypeKind::kInt) {
    if (type->width <= 32) {
      if (type->is_signed) {
        int32_t v;
        std::memcpy(&v, &words[0], sizeof v);
        if (type->width == 16) v = static_cast<int16_t>(v & 0xffff);
        return v;
      }
      return words[0] & (type->width == 16 ? 0xffffu : 0xffffffffu);
    }
    if (count >= 2) {
      uint64_t bits = static_cast<uint64_t>(words[0]) | (static_cast<uint64_t>(words[1]) << 32);
      return type->is_signed ? static_cast<double>(static_cast<int64_t>(bits))
                             : static_cast<double>(bits);
    }
  }
  return 0.0;
}

}  // namespace

const Type* Module::type(Id id) const {
  auto it = types.find(id);
  return it == types.end() ? nullptr : &it->second;
}

const Constant* Module::constant(Id id) const {
  auto it = constants.find(id);
  return it == constants.end() ? nullptr : &it->second;
}

const Instruction* Module::def(Id id) const {
  auto it = defs.find(id);
  if (it == defs.end()) return nullptr;
  const DefSite& site = it->second;
  if (site.function >= functions.size()) return nullptr;
  const Function& function = functions[site.function];
  if (site.block >= function.blocks.size()) return nullptr;
  const Block& block = function.blocks[site.block];
  if (site.index >= block.instructions.size()) return nullptr;
  return &block.instructions[site.index];
}

const Function* Module::function(Id id) const {
  for (const Function& f : functions)
    if (f.id == id) return &f;
  return nullptr;
}

bool Module::IsGlslStd450(const Instruction& instruction) const {
  return instruction.opcode == spv::OpExtInst && glsl_std450_sets.count(instruction.ext_set) > 0;
}

const Instruction* Module::AccessChain(Id pointer) const {
  const Instruction* chain = def(pointer);
  if (!chain ||
      (chain->opcode != spv::OpAccessChain && chain->opcode != spv::OpInBoundsAccessChain) ||
      chain->operands.empty())
    return nullptr;
  return chain;
}

PointerSource Module::SourceOfPointer(Id pointer) const {
  PointerSource source;
  source.chain = AccessChain(pointer);
  if (source.chain) pointer = source.chain->operands[0];
  auto var = variables.find(pointer);
  if (var != variables.end()) {
    source.variable = pointer;
    source.storage = var->second;
  }
  return source;
}

PointerSource Module::SourceOfLoad(const Instruction& load) const {
  if (load.opcode != spv::OpLoad || load.operands.empty()) return {};
  return SourceOfPointer(load.operands[0]);
}

uint32_t Module::ComponentCount(Id type_id) const {
  const Type* t = type(type_id);
  if (!t) return 1;
  switch (t->kind) {
    case TypeKind::kVector:
      return t->count;
    case TypeKind::kMatrix:
      return t->count * ComponentCount(t->element);
    default:
      return 1;
  }
}

const Type* Module::ScalarType(Id type_id) const {
  const Type* t = type(type_id);
  for (int depth = 0; t && depth < 4; ++depth) {
    if (t->kind != TypeKind::kVector && t->kind != TypeKind::kMatrix) return t;
    t = type(t->element);
  }
  return t;
}

bool Module::IsRelaxed(const Instruction& instruction) const {
  if (instruction.result && relaxed_precision.count(instruction.result)) return true;
  const Type* scalar = ScalarType(instruction.type);
  return scalar && (scalar->kind == TypeKind::kFloat || scalar->kind == TypeKind::kInt) &&
         scalar->width == 16;
}

Result<Module> ReadSpirv(const std::vector<uint32_t>& words) {
  return ReadSpirv(words.data(), words.size());
}

Result<Module> ReadSpirv(const uint32_t* words, size_t word_count) {
  if (word_count < kHeaderWords) return Error{"not a SPIR-V module: shorter than its header"};
  if (words[0] != spv::MagicNumber) return Error{"not a SPIR-V module: bad magic number"};
  Module module;
  module.version = words[1];
  module.bound = words[3];

  Function* current_function = nullptr;
  Block* current_block = nullptr;
  SourceLine current_line;

  size_t offset = kHeaderWords;
  while (offset < word_count) {
    const uint32_t first = words[offset];
    const uint32_t length = first >> 16;
    const auto opcode = static_cast<spv::Op>(first & 0xffffu);
    if (length == 0 || length > word_count - offset) {
      return Error{"malformed SPIR-V: instruction at word " + std::to_string(offset) +
                   " has an impossible word count"};
    }
    const uint32_t* operand_words = words + offset + 1;
    const size_t operand_count = length - 1;
    offset += length;

    bool has_result = false, has_type = false;
    spv::HasResultAndType(opcode, &has_result, &has_type);
    const size_t fixed = (has_result ? 1 : 0) + (has_type ? 1 : 0);
    if (operand_count < fixed) return Error{"malformed SPIR-V: truncated instruction"};
    const Id result_type = has_type ? operand_words[0] : 0;
    const Id result = has_result ? operand_words[has_type ? 1 : 0] : 0;
    const uint32_t* rest = operand_words + fixed;
    const size_t rest_count = operand_count - fixed;
    auto need = [&](size_t n) { return rest_count >= n; };

    switch (opcode) {
      case spv::OpString:
        module.strings[result] = ReadLiteralString(rest, rest_count, nullptr);
        continue;
      case spv::OpName:
        if (operand_count >= 1)
          module.names[operand_words[0]] =
              ReadLiteralString(operand_words + 1, operand_count - 1, nullptr);
        continue;
      case spv::OpModuleProcessed: {
        size_t consumed = 0;
        module.processed.push_back(ReadLiteralString(operand_words, operand_count, &consumed));
        continue;
      }
      case spv::OpSource:
        if (operand_count >= 2) {
          module.source_language = ToEnum<spv::SourceLanguage>(operand_words[0]);
          module.source_version = operand_words[1];
        }
        continue;
      case spv::OpExtInstImport:
        if (ReadLiteralString(rest, rest_count, nullptr) == "GLSL.std.450")
          module.glsl_std450_sets.insert(result);
        continue;
      case spv::OpEntryPoint: {
        if (operand_count < 3) return Error{"malformed SPIR-V: truncated OpEntryPoint"};
        EntryPoint entry;
        entry.model = ToEnum<spv::ExecutionModel>(operand_words[0]);
        entry.function = operand_words[1];
        size_t consumed = 0;
        entry.name = ReadLiteralString(operand_words + 2, operand_count - 2, &consumed);
        for (size_t i = 2 + consumed; i < operand_count; ++i)
          entry.interface.push_back(operand_words[i]);
        module.entry_points.push_back(std::move(entry));
        continue;
      }
      case spv::OpDecorate:
        if (operand_count >= 2) {
          const auto decoration = ToEnum<spv::Decoration>(operand_words[1]);
          if (decoration == spv::DecorationRelaxedPrecision)
            module.relaxed_precision.insert(operand_words[0]);
          if (decoration == spv::DecorationBuiltIn && operand_count >= 3)
            module.builtins[operand_words[0]] = ToEnum<spv::BuiltIn>(operand_words[2]);
        }
        continue;
      case spv::OpLine:
        if (operand_count >= 3)
          current_line = {operand_words[0], operand_words[1], operand_words[2]};
        continue;
      case spv::OpNoLine:
        current_line = {};
        continue;
      // Types.
      case spv::OpTypeVoid:
        module.types[result] = {TypeKind::kVoid};
        continue;
      case spv::OpTypeBool:
        module.types[result] = {TypeKind::kBool, 1};
        continue;
      case spv::OpTypeInt: {
        if (!need(2)) return Error{"malformed SPIR-V: truncated OpTypeInt"};
        Type t{TypeKind::kInt, rest[0]};
        t.is_signed = rest[1] != 0;
        module.types[result] = t;
        continue;
      }
      case spv::OpTypeFloat:
        if (!need(1)) return Error{"malformed SPIR-V: truncated OpTypeFloat"};
        module.types[result] = {TypeKind::kFloat, rest[0]};
        continue;
      case spv::OpTypeVector:
      case spv::OpTypeMatrix: {
        if (!need(2)) return Error{"malformed SPIR-V: truncated vector/matrix type"};
        Type t{opcode == spv::OpTypeVector ? TypeKind::kVector : TypeKind::kMatrix};
        t.element = rest[0];
        t.count = rest[1];
        module.types[result] = t;
        continue;
      }
      case spv::OpTypeArray:
      case spv::OpTypeRuntimeArray: {
        if (!need(1)) return Error{"malformed SPIR-V: truncated array type"};
        Type t{opcode == spv::OpTypeArray ? TypeKind::kArray : TypeKind::kRuntimeArray};
        t.element = rest[0];
        if (opcode == spv::OpTypeArray && need(2)) {
          // A length outside uint32 (unvalidated input) would make the cast UB.
          const Constant* length = module.constant(rest[1]);
          if (length && length->value >= 0 && length->value <= 4294967295.0)
            t.count = static_cast<uint32_t>(length->value);
        }
        module.types[result] = t;
        continue;
      }
      case spv::OpTypeStruct:
        module.types[result] = {TypeKind::kStruct};
        continue;
      case spv::OpTypePointer: {
        if (!need(2)) return Error{"malformed SPIR-V: truncated OpTypePointer"};
        Type t{TypeKind::kPointer};
        t.storage = ToEnum<spv::StorageClass>(rest[0]);
        t.element = rest[1];
        module.types[result] = t;
        continue;
      }
      case spv::OpTypeImage: {
        if (!need(7)) return Error{"malformed SPIR-V: truncated OpTypeImage"};
        Type t{TypeKind::kImage};
        t.element = rest[0];
        t.dim = ToEnum<spv::Dim>(rest[1]);
        t.depth = rest[2] == 1;
        t.arrayed = rest[3] != 0;
        t.multisampled = rest[4] != 0;
        t.sampled = rest[5];
        module.types[result] = t;
        continue;
      }
      case spv::OpTypeSampler:
        module.types[result] = {TypeKind::kSampler};
        continue;
      case spv::OpTypeSampledImage: {
        if (!need(1)) return Error{"malformed SPIR-V: truncated OpTypeSampledImage"};
        Type t{TypeKind::kSampledImage};
        t.element = rest[0];
        module.types[result] = t;
        continue;
      }
      case spv::OpTypeFunction:
        module.types[result] = {TypeKind::kFunction};
        continue;
      // Constants.
      case spv::OpConstant:
      case spv::OpSpecConstant: {
        Constant c;
        c.type = result_type;
        c.is_spec = opcode == spv::OpSpecConstant;
        c.value = DecodeScalar(module, result_type, rest, rest_count);
        module.constants[result] = c;
        continue;
      }
      case spv::OpConstantTrue:
      case spv::OpConstantFalse:
      case spv::OpSpecConstantTrue:
      case spv::OpSpecConstantFalse: {
        Constant c;
        c.type = result_type;
        c.is_spec = opcode == spv::OpSpecConstantTrue || opcode == spv::OpSpecConstantFalse;
        c.value = (opcode == spv::OpConstantTrue || opcode == spv::OpSpecConstantTrue) ? 1 : 0;
        module.constants[result] = c;
        continue;
      }
      case spv::OpConstantComposite:
      case spv::OpSpecConstantComposite: {
        Constant c;
        c.type = result_type;
        c.is_spec = opcode == spv::OpSpecConstantComposite;
        c.is_composite = true;
        c.constituents.assign(rest, rest + rest_count);
        module.constants[result] = c;
        continue;
      }
      case spv::OpConstantNull: {
        Constant c;
        c.type = result_type;
        module.constants[result] = c;
        continue;
      }
      default:
        break;
    }

    if (opcode == spv::OpVariable && !current_block) {
      if (!need(1)) return Error{"malformed SPIR-V: truncated OpVariable"};
      module.variables[result] = ToEnum<spv::StorageClass>(rest[0]);
      continue;
    }
    if (opcode == spv::OpFunction) {
      module.functions.emplace_back();
      current_function = &module.functions.back();
      current_function->id = result;
      current_function->type = rest_count >= 2 ? rest[1] : 0;
      current_block = nullptr;
      continue;
    }
    if (opcode == spv::OpFunctionEnd) {
      current_function = nullptr;
      current_block = nullptr;
      continue;
    }
    if (!current_function) continue;  // other module-level instructions are not needed
    if (opcode == spv::OpFunctionParameter) {
      current_function->parameters.push_back(result);
      continue;
    }
    if (opcode == spv::OpLabel) {
      current_function->blocks.emplace_back();
      current_block = &current_function->blocks.back();
      current_block->label = result;
      continue;
    }
    if (!current_block) return Error{"malformed SPIR-V: instruction outside a block"};

    Instruction instruction;
    instruction.opcode = opcode;
    instruction.result = result;
    instruction.type = result_type;
    instruction.operands.assign(rest, rest + rest_count);
    instruction.line = current_line;
    if (opcode == spv::OpExtInst) {
      if (rest_count < 2) return Error{"malformed SPIR-V: truncated OpExtInst"};
      instruction.ext_set = rest[0];
      instruction.ext_opcode = rest[1];
      instruction.operands.assign(rest + 2, rest + rest_count);
    }
    if (opcode == spv::OpVariable && !instruction.operands.empty())
      module.variables[result] = ToEnum<spv::StorageClass>(instruction.operands[0]);

    switch (opcode) {
      case spv::OpSelectionMerge:
        if (!instruction.operands.empty()) current_block->merge_block = instruction.operands[0];
        break;
      case spv::OpLoopMerge:
        if (instruction.operands.size() >= 2) {
          current_block->merge_block = instruction.operands[0];
          current_block->continue_target = instruction.operands[1];
          current_block->is_loop_header = true;
        }
        break;
      case spv::OpBranch:
        if (!instruction.operands.empty())
          current_block->successors.push_back(instruction.operands[0]);
        break;
      case spv::OpBranchConditional:
        if (instruction.operands.size() >= 3) {
          current_block->successors.push_back(instruction.operands[1]);
          if (instruction.operands[2] != instruction.operands[1])
            current_block->successors.push_back(instruction.operands[2]);
        }
        break;
      case spv::OpSwitch:
        // selector, default, then (literal, label) pairs; 32-bit selectors assumed.
        if (instruction.operands.size() >= 2) {
          current_block->successors.push_back(instruction.operands[1]);
          for (size_t i = 3; i < instruction.operands.size(); i += 2)
            current_block->successors.push_back(instruction.operands[i]);
        }
        break;
      default:
        break;
    }
    if (result) {
      module.defs[result] = {static_cast<uint32_t>(module.functions.size() - 1),
                             static_cast<uint32_t>(current_function->blocks.size() - 1),
                             static_cast<uint32_t>(current_block->instructions.size())};
    }
    current_block->instructions.push_back(std::move(instruction));
  }
  for (const Function& f : module.functions)
    for (const Block& b : f.blocks)
      if (b.instructions.empty()) return Error{"malformed SPIR-V: a block has no terminator"};
  return module;
}

bool ContainsOpcode(const std::vector<uint32_t>& words, uint32_t opcode) {
  for (size_t at = kHeaderWords; at < words.size();) {
    const uint32_t length = words[at] >> 16;
    if (length == 0) return false;
    if ((words[at] & 0xffff) == opcode) return true;
    at += length;
  }
  return false;
}

}  // namespace tierlint::ir
