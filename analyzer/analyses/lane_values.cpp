#include "analyses/lane_values.h"

#include <algorithm>
#include <cstring>

#include "analyses/op_table.h"

namespace tierlint {
namespace {

// Tags that keep the kinds of key apart.
constexpr uint64_t kConstantTag = 0x636f6e7374ull;
constexpr uint64_t kFreshTag = 0x6672657368ull;
constexpr uint64_t kOpTag = 0x6f70ull;

// splitmix64's finalizer: a deterministic mix, so the same shader always
// gets the same keys (and the same counts).
uint64_t Mix(uint64_t seed, uint64_t value) {
  uint64_t z = seed ^ (value + 0x9e3779b97f4a7c15ull + (seed << 6) + (seed >> 2));
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

uint64_t Bits(double value) {
  uint64_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}

}  // namespace

LaneValues::LaneValues(const ir::Module& module, const ir::Function& function) : module_(module) {
  // SPIR-V orders blocks so that a block comes after its dominators, so every
  // operand but a phi's is visited before its use.
  for (const ir::Block& block : function.blocks)
    for (const ir::Instruction& instruction : block.instructions) Visit(instruction);
}

std::vector<LaneValues::Key> LaneValues::FreshKeys(ir::Id id, uint32_t count) const {
  std::vector<Key> keys(std::max(count, 1u));
  for (uint32_t i = 0; i < keys.size(); ++i) keys[i] = Mix(Mix(kFreshTag, id), i);
  return keys;
}

std::vector<LaneValues::Key> LaneValues::KeysOf(ir::Id id) const {
  if (auto it = keys_.find(id); it != keys_.end()) return it->second;
  if (const ir::Constant* c = module_.constant(id); c && !c->is_spec) {
    if (!c->is_composite) return {Mix(Mix(kConstantTag, c->type), Bits(c->value))};
    std::vector<Key> keys;
    for (ir::Id part : c->constituents) {
      const std::vector<Key> part_keys = KeysOf(part);
      keys.insert(keys.end(), part_keys.begin(), part_keys.end());
    }
    return keys;
  }
  const ir::Instruction* d = module_.def(id);
  return FreshKeys(id, d ? module_.ComponentCount(d->type) : 1);
}

void LaneValues::Visit(const ir::Instruction& instruction) {
  if (!instruction.result) return;
  const ir::Type* type = module_.type(instruction.type);
  const bool vector_or_scalar =
      type && (type->kind == ir::TypeKind::kVector || type->kind == ir::TypeKind::kFloat ||
               type->kind == ir::TypeKind::kInt || type->kind == ir::TypeKind::kBool);
  const uint32_t n = module_.ComponentCount(instruction.type);
  std::vector<Key> keys;
  const auto& ops = instruction.operands;
  switch (instruction.opcode) {
    case spv::OpCompositeConstruct:
      for (ir::Id part : ops) {
        const std::vector<Key> part_keys = KeysOf(part);
        keys.insert(keys.end(), part_keys.begin(), part_keys.end());
      }
      break;
    case spv::OpCompositeExtract:
      if (ops.size() == 2) {
        const std::vector<Key> whole = KeysOf(ops[0]);
        if (ops[1] < whole.size() && whole.size() <= 4) keys = {whole[ops[1]]};
      }
      break;
    case spv::OpVectorShuffle:
      if (ops.size() >= 2) {
        const std::vector<Key> a = KeysOf(ops[0]), b = KeysOf(ops[1]);
        for (size_t i = 2; i < ops.size(); ++i) {
          const uint32_t c = ops[i];
          if (c < a.size())
            keys.push_back(a[c]);
          else if (c - a.size() < b.size())
            keys.push_back(b[c - a.size()]);
          else
            keys.push_back(FreshKeys(instruction.result, n)[std::min<size_t>(i - 2, n - 1)]);
        }
      }
      break;
    case spv::OpCopyObject:
      if (!ops.empty()) keys = KeysOf(ops[0]);
      break;
    default:
      if (EntryFor(module_, instruction).component_wise) {
        std::vector<std::vector<Key>> operand_keys;
        for (ir::Id operand : ops) operand_keys.push_back(KeysOf(operand));
        const Key op =
            Mix(Mix(Mix(kOpTag, instruction.opcode), instruction.ext_opcode), instruction.type);
        for (uint32_t i = 0; i < n; ++i) {
          Key key = op;
          for (const std::vector<Key>& lanes : operand_keys)
            key = Mix(key, lanes.size() == 1 ? lanes[0] : i < lanes.size() ? lanes[i] : 0);
          keys.push_back(key);
        }
      }
      break;
  }
  if (!vector_or_scalar || keys.size() != n) keys = FreshKeys(instruction.result, n);
  keys_[instruction.result] = std::move(keys);
}

uint32_t LaneValues::DistinctLanes(ir::Id id, uint64_t mask) const {
  const uint32_t requested = static_cast<uint32_t>(__builtin_popcountll(mask));
  auto it = keys_.find(id);
  if (it == keys_.end()) return requested;
  std::vector<Key> lanes;
  for (size_t i = 0; i < it->second.size() && i < 64; ++i)
    if (mask & (1ull << i)) lanes.push_back(it->second[i]);
  std::sort(lanes.begin(), lanes.end());
  return static_cast<uint32_t>(std::unique(lanes.begin(), lanes.end()) - lanes.begin());
}

}  // namespace tierlint
