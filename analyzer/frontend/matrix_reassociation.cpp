#include "frontend/matrix_reassociation.h"

#include <deque>
#include <list>
#include <optional>
#include <unordered_map>
#include <unordered_set>

#ifndef SPV_ENABLE_UTILITY_CODE
#define SPV_ENABLE_UTILITY_CODE
#endif
#include <glslang/SPIRV/spirv.hpp>

#include "ir/spirv_reader.h"

namespace tierlint {
namespace {

constexpr uint32_t kHeaderWords = 5;
constexpr uint32_t kBoundWord = 3;

using Words = std::vector<uint32_t>;
using Instructions = std::list<Words>;

spv::Op OpcodeOf(const Words& instruction) { return static_cast<spv::Op>(instruction[0] & 0xffff); }

Words Make(spv::Op opcode, std::initializer_list<uint32_t> operands) {
  Words out;
  out.push_back(static_cast<uint32_t>((operands.size() + 1) << 16) | opcode);
  out.insert(out.end(), operands);
  return out;
}

// Debug names and decorations name an id without using its value.
bool OnlyNames(spv::Op opcode) {
  switch (opcode) {
    case spv::OpName:
    case spv::OpMemberName:
    case spv::OpDecorate:
    case spv::OpMemberDecorate:
    case spv::OpDecorateId:
    case spv::OpDecorateString:
    case spv::OpLine:
    case spv::OpNoLine:
      return true;
    default:
      return false;
  }
}

class Reassociation {
 public:
  explicit Reassociation(Words* words) : words_(*words) {
    for (size_t at = kHeaderWords; at < words_.size();) {
      const uint32_t length = words_[at] >> 16;
      if (length == 0 || at + length > words_.size()) {
        valid_ = false;
        return;
      }
      instructions_.emplace_back(words_.begin() + static_cast<std::ptrdiff_t>(at),
                                 words_.begin() + static_cast<std::ptrdiff_t>(at + length));
      at += length;
    }
    for (auto it = instructions_.begin(); it != instructions_.end(); ++it) Index(it);
  }

  int Run() {
    if (!valid_) return 0;
    std::deque<Instructions::iterator> work;
    for (auto it = instructions_.begin(); it != instructions_.end(); ++it)
      if (IsVectorProduct(*it)) work.push_back(it);
    int rewritten = 0;
    while (!work.empty()) {
      const Instructions::iterator product = work.front();
      work.pop_front();
      const std::optional<Instructions::iterator> added = Rewrite(product);
      if (!added) continue;
      ++rewritten;
      work.push_back(product);
      work.push_back(*added);
    }
    if (rewritten == 0) return 0;
    Words out(words_.begin(), words_.begin() + kHeaderWords);
    out[kBoundWord] = bound_;
    for (const Words& instruction : instructions_)
      out.insert(out.end(), instruction.begin(), instruction.end());
    words_ = std::move(out);
    return rewritten;
  }

 private:
  static bool IsVectorProduct(const Words& instruction) {
    const spv::Op opcode = OpcodeOf(instruction);
    return instruction.size() == 5 &&
           (opcode == spv::OpMatrixTimesVector || opcode == spv::OpVectorTimesMatrix);
  }

  void Index(Instructions::iterator it) {
    const Words& instruction = *it;
    const spv::Op opcode = OpcodeOf(instruction);
    bool has_result = false, has_type = false;
    spv::HasResultAndType(opcode, &has_result, &has_type);
    if (has_result) {
      const size_t result_at = has_type ? 2 : 1;
      if (result_at < instruction.size()) {
        definitions_[instruction[result_at]] = it;
        if (has_type) type_of_[instruction[result_at]] = instruction[1];
      }
    }
    if (opcode == spv::OpTypeMatrix && instruction.size() >= 3)
      column_type_[instruction[1]] = instruction[2];
    if (opcode == spv::OpDecorate && instruction.size() >= 3 &&
        instruction[2] == spv::DecorationRelaxedPrecision)
      relaxed_.insert(instruction[1]);
    // Every word counts as a use: a literal that happens to equal an id only
    // makes a product look shared, which leaves it as it is.
    if (!OnlyNames(opcode))
      for (size_t i = 1; i < instruction.size(); ++i) ++uses_[instruction[i]];
    if (has_result && has_type && instruction.size() > 2) --uses_[instruction[2]];
  }

  // Rewrites the vector product at `product` when the matrix it multiplies is
  // a matrix product used only there; returns the new inner product.
  std::optional<Instructions::iterator> Rewrite(Instructions::iterator product) {
    Words& outer = *product;
    const bool matrix_first = OpcodeOf(outer) == spv::OpMatrixTimesVector;
    const uint32_t matrix = matrix_first ? outer[3] : outer[4];
    const uint32_t vector = matrix_first ? outer[4] : outer[3];
    const auto definition = definitions_.find(matrix);
    if (definition == definitions_.end() || uses_[matrix] != 1) return std::nullopt;
    const Words& inner = *definition->second;
    if (OpcodeOf(inner) != spv::OpMatrixTimesMatrix || inner.size() != 5) return std::nullopt;
    const uint32_t left = inner[3], right = inner[4];
    // (A * B) * v: B * v has B's column type. v * (A * B): v * A has as many
    // components as A has columns, which B's columns have as rows.
    const auto right_type = type_of_.find(right);
    if (right_type == type_of_.end()) return std::nullopt;
    const auto column = column_type_.find(right_type->second);
    if (column == column_type_.end()) return std::nullopt;

    const uint32_t partial = bound_++;
    const spv::Op opcode = OpcodeOf(outer);
    const Instructions::iterator added =
        matrix_first
            ? instructions_.insert(product, Make(opcode, {column->second, partial, right, vector}))
            : instructions_.insert(product, Make(opcode, {column->second, partial, vector, left}));
    definitions_[partial] = added;
    type_of_[partial] = column->second;
    if (matrix_first) {
      outer[3] = left;
      outer[4] = partial;
    } else {
      outer[3] = partial;
      outer[4] = right;
    }
    uses_[partial] = 1;
    uses_[matrix] = 0;
    if (relaxed_.count(matrix)) AddRelaxedPrecision(matrix, partial);
    Remove(matrix);
    return added;
  }

  // Decorates `id` RelaxedPrecision beside the decoration of `like`.
  void AddRelaxedPrecision(uint32_t like, uint32_t id) {
    for (auto it = instructions_.begin(); it != instructions_.end(); ++it) {
      if (OpcodeOf(*it) == spv::OpDecorate && it->size() >= 3 && (*it)[1] == like &&
          (*it)[2] == spv::DecorationRelaxedPrecision) {
        instructions_.insert(std::next(it),
                             Make(spv::OpDecorate, {id, spv::DecorationRelaxedPrecision}));
        relaxed_.insert(id);
        return;
      }
    }
  }

  // Removes the definition of `id`, now unused, and the names and decorations
  // that target it.
  void Remove(uint32_t id) {
    const auto definition = definitions_.find(id);
    if (definition != definitions_.end()) {
      instructions_.erase(definition->second);
      definitions_.erase(definition);
    }
    for (auto it = instructions_.begin(); it != instructions_.end();) {
      const spv::Op opcode = OpcodeOf(*it);
      const bool names_id = (opcode == spv::OpName || opcode == spv::OpDecorate ||
                             opcode == spv::OpDecorateId || opcode == spv::OpDecorateString) &&
                            it->size() >= 2 && (*it)[1] == id;
      it = names_id ? instructions_.erase(it) : std::next(it);
    }
  }

  Words& words_;
  bool valid_ = words_.size() > kHeaderWords;
  uint32_t bound_ = words_.size() > kBoundWord ? words_[kBoundWord] : 0;
  Instructions instructions_;
  std::unordered_map<uint32_t, Instructions::iterator> definitions_;
  std::unordered_map<uint32_t, uint32_t> type_of_;
  std::unordered_map<uint32_t, uint32_t> column_type_;
  std::unordered_map<uint32_t, int> uses_;
  std::unordered_set<uint32_t> relaxed_;
};

}  // namespace

int ReassociateMatrixVectorProducts(std::vector<uint32_t>* words) {
  // Most shaders have no matrix product: a scan spares them the rewrite's index.
  if (!ir::ContainsOpcode(*words, spv::OpMatrixTimesMatrix)) return 0;
  return Reassociation(words).Run();
}

}  // namespace tierlint
