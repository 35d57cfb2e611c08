// The one table that says what every SPIR-V instruction costs the hardware in
// architecture-neutral terms: scalar simple ops, vector instructions and complex
// (transcendental) ops by kind. Composite built-ins are expanded as a driver
// compiler expands them (pow = log2 + mul + exp2, unless a constant base or
// exponent folds: ConstantPowFold; normalize = dot + rsq + mul).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "ir/module.h"

namespace tierlint {

enum class ComplexOp : uint8_t { kRcp, kRsq, kSqrt, kExp, kLog, kSinCos, kCount };
constexpr size_t kComplexOpCount = static_cast<size_t>(ComplexOp::kCount);
const char* ComplexOpName(ComplexOp op);  // "rcp", "rsq", "sqrt", "exp", "log", "sincos"

enum class OpCategory : uint8_t {
  kFree,        // register moves, swizzles, composites, phis: no ALU issue
  kArithmetic,  // ALU work
  kTexture,     // image sampling / fetch
  kLoad,        // memory / varying / uniform loads
  kStore,
  kControl,  // branches, merges, returns
  kDiscard,
  kOther,  // anything not modelled; counted nowhere
};

// Architecture-neutral ALU work. `simple` counts scalar component operations
// (a fused multiply-add counts once); `vector` counts instructions of at most
// four components, as a vec4 pipe issues them; `complex` counts scalar
// transcendental operations by kind.
struct AluWork {
  double simple = 0;
  double vector = 0;
  std::array<double, kComplexOpCount> complex{};
  // Adds that issue together with a multiply as one MAD (already not in
  // `simple`/`vector`); a pipe without fused MADs pays for them again.
  double fused_simple = 0;
  double fused_vector = 0;
  // Of the scalar work above, what computes result components nothing reads
  // (a vec4 multiply of which only .xyz is used: one dead component). A
  // compiler that drops dead components (`removes_dead_lanes`) does not issue
  // it on a scalar pipe, nor the dead components' complex ops on any pipe.
  double dead_simple = 0;
  double dead_fused_simple = 0;
  std::array<double, kComplexOpCount> dead_complex{};
  // Of `vector`, the instructions that compute one live component (a scalar
  // op, or a vector op of which one component is read). A VLIW bundle with
  // scalar units beside its vector units (Midgard) issues these more densely
  // than vector-wide ones (alu.single_lane_per_cycle).
  double single_lane_vector = 0;

  double complex_total() const;
  AluWork& operator+=(const AluWork& other);
  AluWork operator*(double factor) const;
  bool empty() const;
};

// One row of the table: how an opcode expands, as a function of n, the
// component count of its result (basis kResult) or of its first operand (kOperand).
struct OpCostEntry {
  enum class Basis : uint8_t { kResult, kOperand };
  const char* name = "";
  OpCategory category = OpCategory::kOther;
  Basis basis = Basis::kResult;
  float simple_per_n = 0, simple_fixed = 0;
  ComplexOp complex_a = ComplexOp::kCount;
  float complex_a_per_n = 0, complex_a_fixed = 0;
  ComplexOp complex_b = ComplexOp::kCount;
  float complex_b_per_n = 0, complex_b_fixed = 0;
  float vector_per_chunk = 0;  // vector instructions per 4 components of the basis
  // How many of the expansion's ALU steps wait one for the other on a scalar
  // pipe (per n of the basis, plus fixed), before its complex op if it has
  // one, and after it: dot(a, b) of vec3 is mul, mad, mad (3 steps);
  // normalize is the dot's steps, the rsq, then one multiply. Independent
  // steps of one expansion (t * t beside 3 - 2t in smoothstep) are not
  // counted. Read by the dependent-chain analysis.
  float chain_steps_per_n = 0, chain_steps_fixed = 1;
  float chain_steps_after_complex = 0;
  // False where the complex op works on operands off the chain's path
  // (smoothstep's rcp(e1 - e0): the edges, usually constants), so the chain
  // is the ALU steps alone.
  bool chain_waits_for_complex = true;

  // Properties of the operation that analyses and rules read instead of
  // keeping their own opcode lists.

  // Result component i depends only on component i of each operand (a scalar
  // operand of a vector op is read by every component): lane demand flows
  // through it component by component.
  bool component_wise = false;
  // A vec4 ALU issues it one lane per component, so independent scalar / vec2
  // instances of the same op can share one vector instruction.
  bool lane_packable = false;
  // A derivative: it reads the other fragments of the 2x2 quad, so only the
  // fragment stage can compute it.
  bool reads_quad_neighbours = false;
  // The result is an operand's value moved, negated, picked (min, max, clamp)
  // or rounded to an integer: the op adds no rounding error of its own.
  bool adds_no_rounding = false;
  // An absolute error in an operand survives into the result (sums, products,
  // moves, guards): an error upstream of a divisor still reaches it.
  bool carries_error = false;
  // How the result depends on its operands, for what interpolates correctly:
  // a value computed per vertex and interpolated equals the per-fragment one
  // only when it is affine in the interpolated inputs.
  enum class Affinity : uint8_t {
    kNone,      // not affine (floor, fract, comparisons, normalize, min, ...)
    kLinear,    // affine in all operands at once (add, sub, negate, moves, swizzles)
    kBilinear,  // affine in each operand while the others are fixed (products, dot)
    kDividend,  // affine in the first operand while the second is fixed (x / k)
  };
  Affinity affinity = Affinity::kNone;
};

// Looks up the row for a core opcode or a GLSL.std.450 instruction.
const OpCostEntry& LookupOp(spv::Op opcode);
const OpCostEntry& LookupGlslStd450(uint32_t ext_opcode);

// The table row that applies to an instruction of `module` (core or extended).
const OpCostEntry& EntryFor(const ir::Module& module, const ir::Instruction& instruction);

// The dependent ALU steps of an instruction's expansion before its complex op
// (or all of them for an op without one), for `n` components of the basis.
double ChainStepsBefore(const OpCostEntry& entry, uint32_t n);

// The work of one instruction from its row, before the context-dependent
// adjustments (shared divisors, fused MADs, matrix shapes) that op counting makes.
AluWork ExpandWork(const OpCostEntry& entry, uint32_t n);

// pow() with a constant base or exponent that the drivers' compilers rewrite
// before the back end sees a pow: Mesa's NIR algebraic rules
// (nir_opt_algebraic.py, as of Mesa 22.3: pow(a, 1) = a, pow(a, 2) = a * a,
// pow(a, 4) = (a * a) * (a * a), pow(2, a) = exp2(a); the GLSL IR's
// opt_algebraic has the same four). Other constant exponents stay
// log2 + mul + exp2: ir3 keeps 2 cat4 per component for pow(x, 5.0),
// pow(x, 16.0) and pow(x, 32.0) in shared/calibration (raylib pbr.fs,
// lighting.fs, deferred_shading.fs), so 3, 5, 8, 16 ... are not folded.
struct ConstantPowFold {
  enum class Operand : uint8_t { kBase, kExponent };
  Operand operand = Operand::kExponent;
  double value = 0;          // the constant the operand must be (every component)
  const char* rewrite = "";  // what the compiler makes of it
  float simple_per_n = 0;    // multiplies per component
  ComplexOp complex = ComplexOp::kCount;
  float complex_per_n = 0;
};

// The fold for pow(base, exponent) given the operands that are splat
// constants (nullopt: not a constant, or components that differ); null when
// the compilers keep the pow.
const ConstantPowFold* FindConstantPowFold(std::optional<double> base,
                                           std::optional<double> exponent);

}  // namespace tierlint
