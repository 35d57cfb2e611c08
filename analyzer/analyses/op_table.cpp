#include "analyses/op_table.h"

#include <cmath>
#include <unordered_map>

#include <glslang/SPIRV/GLSL.std.450.h>

namespace tierlint {
namespace {

using Basis = OpCostEntry::Basis;
constexpr ComplexOp kNone = ComplexOp::kCount;

OpCostEntry Free(const char* name) { return {name, OpCategory::kFree}; }
OpCostEntry Category(const char* name, OpCategory category) { return {name, category}; }

// `simple` scalar ops per component; a vec4 pipe issues each of them for four
// components at once: one vector instruction per simple op per 4 components
// (a vector instruction never does more than four components' work).
OpCostEntry PerComponent(const char* name, float simple = 1) {
  OpCostEntry e{name, OpCategory::kArithmetic};
  e.simple_per_n = simple;
  e.vector_per_chunk = simple;
  return e;
}

// A row whose vector instructions are given explicitly: at least the simple
// ops per component, more where a step works on fewer than four components.
OpCostEntry PerComponent(const char* name, float simple, float vector) {
  OpCostEntry e = PerComponent(name, simple);
  e.vector_per_chunk = vector;
  return e;
}

OpCostEntry WithComplex(OpCostEntry e, ComplexOp a, float a_per_n, float a_fixed = 0,
                        ComplexOp b = kNone, float b_per_n = 0, float b_fixed = 0) {
  e.complex_a = a;
  e.complex_a_per_n = a_per_n;
  e.complex_a_fixed = a_fixed;
  e.complex_b = b;
  e.complex_b_per_n = b_per_n;
  e.complex_b_fixed = b_fixed;
  // The chain waits for the complex op itself; a row with ALU steps around
  // it says so with Steps().
  e.chain_steps_fixed = 0;
  return e;
}

// The dependent steps of a multi-step expansion (OpCostEntry::chain_steps_*).
OpCostEntry Steps(OpCostEntry e, float per_n, float fixed, float after_complex = 0) {
  e.chain_steps_per_n = per_n;
  e.chain_steps_fixed = fixed;
  e.chain_steps_after_complex = after_complex;
  return e;
}

OpCostEntry OffPathComplex(OpCostEntry e) {
  e.chain_waits_for_complex = false;
  return e;
}

OpCostEntry OnOperand(OpCostEntry e, float simple_fixed = 0) {
  e.basis = Basis::kOperand;
  e.simple_fixed = simple_fixed;
  return e;
}

// The property columns of a row (OpCostEntry's bools), added with `|`:
// PerComponent("fadd") | kComponentWise | kLanePackable.
enum Column : uint8_t {
  kComponentWise,
  kLanePackable,
  kReadsQuadNeighbours,
  kAddsNoRounding,
  kCarriesError,
  kLinear,  // OpCostEntry::Affinity
  kBilinear,
  kDividend,
};

OpCostEntry operator|(OpCostEntry e, Column column) {
  switch (column) {
    case kComponentWise:
      e.component_wise = true;
      break;
    case kLanePackable:
      e.lane_packable = true;
      break;
    case kReadsQuadNeighbours:
      e.reads_quad_neighbours = true;
      break;
    case kAddsNoRounding:
      e.adds_no_rounding = true;
      break;
    case kCarriesError:
      e.carries_error = true;
      break;
    case kLinear:
      e.affinity = OpCostEntry::Affinity::kLinear;
      break;
    case kBilinear:
      e.affinity = OpCostEntry::Affinity::kBilinear;
      break;
    case kDividend:
      e.affinity = OpCostEntry::Affinity::kDividend;
      break;
  }
  return e;
}

const std::unordered_map<uint32_t, OpCostEntry>& CoreTable() {
  static const auto* table = new std::unordered_map<uint32_t, OpCostEntry>{
      // Moves and composites: register renaming / swizzles, free on every modelled GPU.
      {spv::OpPhi, Free("phi") | kCarriesError},
      {spv::OpCopyObject,
       Free("copy") | kComponentWise | kAddsNoRounding | kCarriesError | kLinear},
      {spv::OpCompositeConstruct, Free("construct") | kCarriesError | kLinear},
      {spv::OpCompositeExtract, Free("extract") | kCarriesError | kLinear},
      {spv::OpCompositeInsert, Free("insert") | kLinear},
      {spv::OpVectorShuffle, Free("shuffle") | kCarriesError | kLinear},
      {spv::OpVectorExtractDynamic, PerComponent("extract_dynamic")},
      {spv::OpVectorInsertDynamic, PerComponent("insert_dynamic")},
      {spv::OpBitcast, Free("bitcast")},
      {spv::OpUndef, Free("undef")},
      {spv::OpSampledImage, Free("sampled_image")},
      {spv::OpImage, Free("image")},
      {spv::OpAccessChain, Free("access_chain")},
      {spv::OpInBoundsAccessChain, Free("access_chain")},
      {spv::OpVariable, Free("variable")},
      {spv::OpFunctionCall, Free("call")},
      {spv::OpTranspose, Free("transpose") | kLinear},
      {spv::OpSNegate, PerComponent("ineg") | kComponentWise},
      // Negation is a free source modifier on the modelled pipes.
      {spv::OpFNegate, Free("fneg") | kComponentWise | kAddsNoRounding | kCarriesError | kLinear},
      // Float arithmetic.
      {spv::OpFAdd,
       PerComponent("fadd") | kComponentWise | kLanePackable | kCarriesError | kLinear},
      {spv::OpFSub,
       PerComponent("fsub") | kComponentWise | kLanePackable | kCarriesError | kLinear},
      {spv::OpFMul,
       PerComponent("fmul") | kComponentWise | kLanePackable | kCarriesError | kBilinear},
      {spv::OpVectorTimesScalar, PerComponent("fmul") | kComponentWise | kCarriesError | kBilinear},
      {spv::OpMatrixTimesScalar, PerComponent("fmul") | kComponentWise | kBilinear},
      // Division: one reciprocal and one multiply per component; op counting
      // shares the reciprocal of a splat divisor and folds constant divisors.
      {spv::OpFDiv,
       WithComplex(PerComponent("fdiv"), ComplexOp::kRcp, 1) | kComponentWise | kDividend},
      {spv::OpFRem, WithComplex(PerComponent("frem", 3), ComplexOp::kRcp, 1) | kComponentWise},
      {spv::OpFMod, WithComplex(PerComponent("fmod", 3), ComplexOp::kRcp, 1) | kComponentWise},
      {spv::OpDot, Steps(OnOperand(PerComponent("dot")), 1, 0) | kCarriesError | kBilinear},
      // Matrix shapes are expanded by op counting (they need both operand sizes).
      {spv::OpMatrixTimesVector, PerComponent("mat_x_vec") | kBilinear},
      {spv::OpVectorTimesMatrix, PerComponent("vec_x_mat") | kBilinear},
      {spv::OpMatrixTimesMatrix, PerComponent("mat_x_mat") | kBilinear},
      {spv::OpOuterProduct, PerComponent("outer_product") | kBilinear},
      // Integer arithmetic and bit operations.
      {spv::OpIAdd, PerComponent("iadd") | kComponentWise | kLanePackable},
      {spv::OpISub, PerComponent("isub") | kComponentWise | kLanePackable},
      {spv::OpIMul, PerComponent("imul") | kComponentWise | kLanePackable},
      {spv::OpUDiv, WithComplex(PerComponent("udiv", 3), ComplexOp::kRcp, 1) | kComponentWise},
      {spv::OpSDiv, WithComplex(PerComponent("sdiv", 3), ComplexOp::kRcp, 1) | kComponentWise},
      {spv::OpUMod, WithComplex(PerComponent("umod", 4), ComplexOp::kRcp, 1) | kComponentWise},
      {spv::OpSMod, WithComplex(PerComponent("smod", 4), ComplexOp::kRcp, 1) | kComponentWise},
      {spv::OpSRem, WithComplex(PerComponent("srem", 4), ComplexOp::kRcp, 1) | kComponentWise},
      {spv::OpShiftLeftLogical, PerComponent("shl") | kComponentWise},
      {spv::OpShiftRightLogical, PerComponent("shr") | kComponentWise},
      {spv::OpShiftRightArithmetic, PerComponent("ashr") | kComponentWise},
      {spv::OpBitwiseAnd, PerComponent("and") | kComponentWise},
      {spv::OpBitwiseOr, PerComponent("or") | kComponentWise},
      {spv::OpBitwiseXor, PerComponent("xor") | kComponentWise},
      {spv::OpNot, PerComponent("not") | kComponentWise},
      {spv::OpBitFieldInsert, PerComponent("bfi")},
      {spv::OpBitFieldSExtract, PerComponent("bfe")},
      {spv::OpBitFieldUExtract, PerComponent("bfe")},
      {spv::OpBitReverse, PerComponent("bitrev") | kComponentWise},
      {spv::OpBitCount, PerComponent("popcount") | kComponentWise},
      // Conversions (ir3 cov, Midgard conversion ops).
      {spv::OpConvertFToU, PerComponent("f2u") | kComponentWise},
      {spv::OpConvertFToS, PerComponent("f2i") | kComponentWise},
      {spv::OpConvertSToF, PerComponent("i2f") | kComponentWise},
      {spv::OpConvertUToF, PerComponent("u2f") | kComponentWise},
      {spv::OpUConvert, PerComponent("uconv") | kComponentWise},
      {spv::OpSConvert, PerComponent("sconv") | kComponentWise},
      // Width conversions between FP16 and FP32 are usually free register views.
      {spv::OpFConvert, Free("fconv") | kComponentWise | kAddsNoRounding | kCarriesError | kLinear},
      {spv::OpQuantizeToF16, PerComponent("quantize_f16") | kComponentWise},
      // Comparisons, logic, select.
      {spv::OpIEqual, PerComponent("cmp") | kComponentWise},
      {spv::OpINotEqual, PerComponent("cmp") | kComponentWise},
      {spv::OpUGreaterThan, PerComponent("cmp") | kComponentWise},
      {spv::OpSGreaterThan, PerComponent("cmp") | kComponentWise},
      {spv::OpUGreaterThanEqual, PerComponent("cmp") | kComponentWise},
      {spv::OpSGreaterThanEqual, PerComponent("cmp") | kComponentWise},
      {spv::OpULessThan, PerComponent("cmp") | kComponentWise},
      {spv::OpSLessThan, PerComponent("cmp") | kComponentWise},
      {spv::OpULessThanEqual, PerComponent("cmp") | kComponentWise},
      {spv::OpSLessThanEqual, PerComponent("cmp") | kComponentWise},
      {spv::OpFOrdEqual, PerComponent("fcmp") | kComponentWise},
      {spv::OpFUnordEqual, PerComponent("fcmp") | kComponentWise},
      {spv::OpFOrdNotEqual, PerComponent("fcmp") | kComponentWise},
      {spv::OpFUnordNotEqual, PerComponent("fcmp") | kComponentWise},
      {spv::OpFOrdLessThan, PerComponent("fcmp") | kComponentWise},
      {spv::OpFUnordLessThan, PerComponent("fcmp") | kComponentWise},
      {spv::OpFOrdGreaterThan, PerComponent("fcmp") | kComponentWise},
      {spv::OpFUnordGreaterThan, PerComponent("fcmp") | kComponentWise},
      {spv::OpFOrdLessThanEqual, PerComponent("fcmp") | kComponentWise},
      {spv::OpFUnordLessThanEqual, PerComponent("fcmp") | kComponentWise},
      {spv::OpFOrdGreaterThanEqual, PerComponent("fcmp") | kComponentWise},
      {spv::OpFUnordGreaterThanEqual, PerComponent("fcmp") | kComponentWise},
      {spv::OpIsNan, PerComponent("isnan") | kComponentWise},
      {spv::OpIsInf, PerComponent("isinf") | kComponentWise},
      {spv::OpLogicalEqual, PerComponent("logic") | kComponentWise},
      {spv::OpLogicalNotEqual, PerComponent("logic") | kComponentWise},
      {spv::OpLogicalOr, PerComponent("logic") | kComponentWise},
      {spv::OpLogicalAnd, PerComponent("logic") | kComponentWise},
      {spv::OpLogicalNot, PerComponent("logic") | kComponentWise},
      {spv::OpSelect, PerComponent("select") | kComponentWise | kCarriesError},
      {spv::OpAny, OnOperand(PerComponent("any"))},
      {spv::OpAll, OnOperand(PerComponent("all"))},
      // Derivatives run on the ALU (quad swizzles plus a subtract).
      {spv::OpDPdx, PerComponent("ddx") | kComponentWise | kReadsQuadNeighbours},
      {spv::OpDPdy, PerComponent("ddy") | kComponentWise | kReadsQuadNeighbours},
      {spv::OpFwidth, PerComponent("fwidth", 3) | kComponentWise | kReadsQuadNeighbours},
      {spv::OpDPdxFine, PerComponent("ddx") | kComponentWise | kReadsQuadNeighbours},
      {spv::OpDPdyFine, PerComponent("ddy") | kComponentWise | kReadsQuadNeighbours},
      {spv::OpFwidthFine, PerComponent("fwidth", 3) | kComponentWise | kReadsQuadNeighbours},
      {spv::OpDPdxCoarse, PerComponent("ddx") | kComponentWise | kReadsQuadNeighbours},
      {spv::OpDPdyCoarse, PerComponent("ddy") | kComponentWise | kReadsQuadNeighbours},
      {spv::OpFwidthCoarse, PerComponent("fwidth", 3) | kComponentWise | kReadsQuadNeighbours},
      // Texture.
      {spv::OpImageSampleImplicitLod, Category("sample", OpCategory::kTexture)},
      {spv::OpImageSampleExplicitLod, Category("sample_lod", OpCategory::kTexture)},
      {spv::OpImageSampleDrefImplicitLod, Category("sample_dref", OpCategory::kTexture)},
      {spv::OpImageSampleDrefExplicitLod, Category("sample_dref_lod", OpCategory::kTexture)},
      {spv::OpImageSampleProjImplicitLod, Category("sample_proj", OpCategory::kTexture)},
      {spv::OpImageSampleProjExplicitLod, Category("sample_proj_lod", OpCategory::kTexture)},
      {spv::OpImageSampleProjDrefImplicitLod, Category("sample_proj_dref", OpCategory::kTexture)},
      {spv::OpImageSampleProjDrefExplicitLod,
       Category("sample_proj_dref_lod", OpCategory::kTexture)},
      {spv::OpImageFetch, Category("fetch", OpCategory::kTexture)},
      {spv::OpImageGather, Category("gather", OpCategory::kTexture)},
      {spv::OpImageDrefGather, Category("gather_dref", OpCategory::kTexture)},
      {spv::OpImageRead, Category("image_read", OpCategory::kTexture)},
      {spv::OpImageSparseSampleImplicitLod, Category("sample", OpCategory::kTexture)},
      {spv::OpImageSparseSampleExplicitLod, Category("sample_lod", OpCategory::kTexture)},
      {spv::OpImageSparseFetch, Category("fetch", OpCategory::kTexture)},
      {spv::OpImageQuerySizeLod, Free("image_query")},
      {spv::OpImageQuerySize, Free("image_query")},
      {spv::OpImageQueryLod, Category("image_query_lod", OpCategory::kTexture)},
      {spv::OpImageQueryLevels, Free("image_query")},
      {spv::OpImageQuerySamples, Free("image_query")},
      // Memory.
      {spv::OpLoad, Category("load", OpCategory::kLoad)},
      {spv::OpStore, Category("store", OpCategory::kStore)},
      {spv::OpCopyMemory, Category("copy_memory", OpCategory::kStore)},
      {spv::OpImageWrite, Category("image_write", OpCategory::kStore)},
      {spv::OpAtomicIAdd, Category("atomic", OpCategory::kStore)},
      {spv::OpAtomicExchange, Category("atomic", OpCategory::kStore)},
      {spv::OpAtomicCompareExchange, Category("atomic", OpCategory::kStore)},
      {spv::OpAtomicLoad, Category("atomic", OpCategory::kLoad)},
      {spv::OpAtomicStore, Category("atomic", OpCategory::kStore)},
      {spv::OpAtomicIIncrement, Category("atomic", OpCategory::kStore)},
      {spv::OpAtomicIDecrement, Category("atomic", OpCategory::kStore)},
      {spv::OpAtomicOr, Category("atomic", OpCategory::kStore)},
      {spv::OpAtomicAnd, Category("atomic", OpCategory::kStore)},
      {spv::OpAtomicUMin, Category("atomic", OpCategory::kStore)},
      {spv::OpAtomicUMax, Category("atomic", OpCategory::kStore)},
      {spv::OpAtomicSMin, Category("atomic", OpCategory::kStore)},
      {spv::OpAtomicSMax, Category("atomic", OpCategory::kStore)},
      // Control.
      {spv::OpBranch, Category("branch", OpCategory::kControl)},
      {spv::OpBranchConditional, Category("branch_cond", OpCategory::kControl)},
      {spv::OpSwitch, Category("switch", OpCategory::kControl)},
      {spv::OpReturn, Category("return", OpCategory::kControl)},
      {spv::OpReturnValue, Category("return", OpCategory::kControl)},
      {spv::OpSelectionMerge, Category("merge", OpCategory::kControl)},
      {spv::OpLoopMerge, Category("merge", OpCategory::kControl)},
      {spv::OpUnreachable, Category("unreachable", OpCategory::kControl)},
      {spv::OpKill, Category("discard", OpCategory::kDiscard)},
      {spv::OpTerminateInvocation, Category("discard", OpCategory::kDiscard)},
      {spv::OpDemoteToHelperInvocation, Category("discard", OpCategory::kDiscard)},
  };
  return *table;
}

const std::unordered_map<uint32_t, OpCostEntry>& Std450Table() {
  using R = ComplexOp;
  static const auto* table = new std::unordered_map<uint32_t, OpCostEntry>{
      {GLSLstd450Round, PerComponent("round") | kComponentWise | kLanePackable | kAddsNoRounding},
      {GLSLstd450RoundEven, PerComponent("roundeven") | kComponentWise | kAddsNoRounding},
      {GLSLstd450Trunc, PerComponent("trunc") | kComponentWise | kLanePackable | kAddsNoRounding},
      // abs is a free source modifier on the modelled pipes.
      {GLSLstd450FAbs, Free("fabs") | kComponentWise | kAddsNoRounding | kCarriesError},
      {GLSLstd450SAbs, PerComponent("iabs") | kComponentWise},
      {GLSLstd450FSign, PerComponent("sign", 2) | kComponentWise},
      {GLSLstd450SSign, PerComponent("isign", 2) | kComponentWise},
      {GLSLstd450Floor, PerComponent("floor") | kComponentWise | kLanePackable | kAddsNoRounding},
      {GLSLstd450Ceil, PerComponent("ceil") | kComponentWise | kLanePackable | kAddsNoRounding},
      {GLSLstd450Fract, PerComponent("fract") | kComponentWise | kLanePackable},
      {GLSLstd450Radians, PerComponent("radians") | kComponentWise | kLinear},
      {GLSLstd450Degrees, PerComponent("degrees") | kComponentWise | kLinear},
      // sin/cos: a range-reduction multiply plus the transcendental.
      {GLSLstd450Sin, WithComplex(PerComponent("sin"), R::kSinCos, 1) | kComponentWise},
      {GLSLstd450Cos, WithComplex(PerComponent("cos"), R::kSinCos, 1) | kComponentWise},
      {GLSLstd450Tan,
       WithComplex(PerComponent("tan", 2), R::kSinCos, 2, 0, R::kRcp, 1) | kComponentWise},
      // Inverse trigonometry as Mesa 22.3 lowers it. asin / acos: the GLSL
      // builtins' asin_expr (builtin_functions.cpp), a cubic in |x| times
      // sqrt(1 - |x|) with a sign fix-up: 8 ops and a sqrt. atan: nir_atan
      // (nir_builtin_builder.c), a range reduction min / max / divide, an
      // odd polynomial of degree 11 (5 powers, 6 terms summed as MADs), the
      // range and sign fix-ups: 20 ops and one rcp. atan2: nir_atan2 adds the
      // half-plane flip, the scaling against overflow, its own reciprocal
      // and the quadrant sign: 38 ops and two rcp. ir3 (Mesa 22.3.6, a330)
      // issues exactly these cat2 + cat3 and cat4 counts over a one-MAD
      // shader (bench/reference-compilers: atan 20 + 1, atan2 38 + 2, asin
      // and acos 8 + 1); tierlint had atan at 8 + 1 and atan2 at 10 + 1.
      {GLSLstd450Asin, WithComplex(PerComponent("asin", 8), R::kSqrt, 1) | kComponentWise},
      {GLSLstd450Acos, WithComplex(PerComponent("acos", 8), R::kSqrt, 1) | kComponentWise},
      {GLSLstd450Atan, WithComplex(PerComponent("atan", 20), R::kRcp, 1) | kComponentWise},
      {GLSLstd450Atan2, WithComplex(PerComponent("atan2", 38), R::kRcp, 2) | kComponentWise},
      {GLSLstd450Sinh, WithComplex(PerComponent("sinh", 3), R::kExp, 2) | kComponentWise},
      {GLSLstd450Cosh, WithComplex(PerComponent("cosh", 3), R::kExp, 2) | kComponentWise},
      {GLSLstd450Tanh,
       WithComplex(PerComponent("tanh", 4), R::kExp, 2, 0, R::kRcp, 1) | kComponentWise},
      {GLSLstd450Asinh,
       WithComplex(PerComponent("asinh", 3), R::kLog, 1, 0, R::kSqrt, 1) | kComponentWise},
      {GLSLstd450Acosh,
       WithComplex(PerComponent("acosh", 3), R::kLog, 1, 0, R::kSqrt, 1) | kComponentWise},
      {GLSLstd450Atanh,
       WithComplex(PerComponent("atanh", 3), R::kLog, 1, 0, R::kRcp, 1) | kComponentWise},
      // pow(x, y) = exp2(y * log2(x)).
      {GLSLstd450Pow, WithComplex(PerComponent("pow"), R::kLog, 1, 0, R::kExp, 1) | kComponentWise},
      // exp(x) = exp2(x * log2(e)); log(x) = log2(x) * ln(2).
      {GLSLstd450Exp, WithComplex(PerComponent("exp"), R::kExp, 1) | kComponentWise},
      {GLSLstd450Log, WithComplex(PerComponent("log"), R::kLog, 1) | kComponentWise},
      {GLSLstd450Exp2, WithComplex(PerComponent("exp2", 0, 0), R::kExp, 1) | kComponentWise},
      {GLSLstd450Log2, WithComplex(PerComponent("log2", 0, 0), R::kLog, 1) | kComponentWise},
      {GLSLstd450Sqrt,
       WithComplex(PerComponent("sqrt", 0, 0), R::kSqrt, 1) | kComponentWise | kCarriesError},
      {GLSLstd450InverseSqrt,
       WithComplex(PerComponent("inversesqrt", 0, 0), R::kRsq, 1) | kComponentWise},
      {GLSLstd450Determinant, WithComplex(OnOperand(PerComponent("determinant", 3)), kNone, 0)},
      {GLSLstd450MatrixInverse, WithComplex(PerComponent("inverse", 6), R::kRcp, 0, 1)},
      {GLSLstd450Modf, PerComponent("modf", 2)},
      {GLSLstd450ModfStruct, PerComponent("modf", 2)},
      {GLSLstd450FMin,
       PerComponent("min") | kComponentWise | kLanePackable | kAddsNoRounding | kCarriesError},
      {GLSLstd450UMin, PerComponent("min") | kComponentWise | kLanePackable},
      {GLSLstd450SMin, PerComponent("min") | kComponentWise | kLanePackable},
      {GLSLstd450FMax,
       PerComponent("max") | kComponentWise | kLanePackable | kAddsNoRounding | kCarriesError},
      {GLSLstd450UMax, PerComponent("max") | kComponentWise | kLanePackable},
      {GLSLstd450SMax, PerComponent("max") | kComponentWise | kLanePackable},
      {GLSLstd450FClamp, PerComponent("clamp", 2, 2) | kComponentWise | kLanePackable |
                             kAddsNoRounding | kCarriesError},
      {GLSLstd450UClamp, PerComponent("clamp", 2, 2) | kComponentWise},
      {GLSLstd450SClamp, PerComponent("clamp", 2, 2) | kComponentWise},
      {GLSLstd450NMin,
       PerComponent("min") | kComponentWise | kLanePackable | kAddsNoRounding | kCarriesError},
      {GLSLstd450NMax,
       PerComponent("max") | kComponentWise | kLanePackable | kAddsNoRounding | kCarriesError},
      {GLSLstd450NClamp, PerComponent("clamp", 2, 2) | kComponentWise | kLanePackable |
                             kAddsNoRounding | kCarriesError},
      // mix(a, b, t) = a + t * (b - a): a subtract and a MAD.
      {GLSLstd450FMix, Steps(PerComponent("mix", 2, 2), 0, 2) | kComponentWise | kLanePackable},
      {GLSLstd450IMix, Steps(PerComponent("mix", 2, 2), 0, 2) | kComponentWise},
      {GLSLstd450Step, PerComponent("step") | kComponentWise | kLanePackable},
      // smoothstep: t = saturate((x - e0) * rcp(e1 - e0)); t * t * (3 - 2t).
      {GLSLstd450SmoothStep,
       OffPathComplex(Steps(WithComplex(PerComponent("smoothstep", 5), R::kRcp, 1), 0, 4)) |
           kComponentWise},
      {GLSLstd450Fma,
       PerComponent("fma") | kComponentWise | kLanePackable | kCarriesError | kBilinear},
      {GLSLstd450Frexp, PerComponent("frexp", 2)},
      {GLSLstd450FrexpStruct, PerComponent("frexp", 2)},
      {GLSLstd450Ldexp, PerComponent("ldexp") | kComponentWise},
      {GLSLstd450PackSnorm4x8, OnOperand(PerComponent("pack", 2))},
      {GLSLstd450PackUnorm4x8, OnOperand(PerComponent("pack", 2))},
      {GLSLstd450PackSnorm2x16, OnOperand(PerComponent("pack", 2))},
      {GLSLstd450PackUnorm2x16, OnOperand(PerComponent("pack", 2))},
      {GLSLstd450PackHalf2x16, OnOperand(PerComponent("pack", 1))},
      {GLSLstd450PackDouble2x32, Free("pack_double")},
      {GLSLstd450UnpackSnorm2x16, PerComponent("unpack", 2)},
      {GLSLstd450UnpackUnorm2x16, PerComponent("unpack", 2)},
      {GLSLstd450UnpackHalf2x16, PerComponent("unpack", 1)},
      {GLSLstd450UnpackSnorm4x8, PerComponent("unpack", 2)},
      {GLSLstd450UnpackUnorm4x8, PerComponent("unpack", 2)},
      {GLSLstd450UnpackDouble2x32, Free("unpack_double")},
      // length = sqrt(dot(v, v)); distance = length(a - b).
      {GLSLstd450Length,
       Steps(WithComplex(OnOperand(PerComponent("length")), R::kSqrt, 0, 1), 1, 0)},
      {GLSLstd450Distance,
       Steps(WithComplex(OnOperand(PerComponent("distance", 2, 2)), R::kSqrt, 0, 1), 1, 1)},
      // cross: three multiplies and three multiply-subtracts (2 vector instructions).
      {GLSLstd450Cross, Steps(PerComponent("cross", 2, 2), 0, 2) | kBilinear},
      // normalize = v * rsq(dot(v, v)): dot + mul per component, one rsq.
      {GLSLstd450Normalize,
       Steps(WithComplex(PerComponent("normalize", 2, 2), R::kRsq, 0, 1), 1, 0, 1)},
      // faceforward = dot(Nref, I) < 0 ? N : -N.
      {GLSLstd450FaceForward, Steps(OnOperand(PerComponent("faceforward", 2, 2), 1), 1, 2)},
      // reflect = I - 2 * dot(N, I) * N: dot, a scalar mul, a MAD per component.
      {GLSLstd450Reflect, Steps(OnOperand(PerComponent("reflect", 2, 2), 1), 1, 2)},
      // refract: two dots, a handful of scalar ops and one sqrt.
      {GLSLstd450Refract, WithComplex(OnOperand(PerComponent("refract", 3, 3), 6), R::kSqrt, 0, 1)},
      {GLSLstd450FindILsb, PerComponent("findlsb", 2) | kComponentWise},
      {GLSLstd450FindSMsb, PerComponent("findmsb", 2) | kComponentWise},
      {GLSLstd450FindUMsb, PerComponent("findmsb", 2) | kComponentWise},
      // Interpolation functions re-run the varying unit.
      {GLSLstd450InterpolateAtCentroid, Category("interpolate", OpCategory::kLoad)},
      {GLSLstd450InterpolateAtSample, Category("interpolate", OpCategory::kLoad)},
      {GLSLstd450InterpolateAtOffset, Category("interpolate", OpCategory::kLoad)},
  };
  return *table;
}

const OpCostEntry kUnknown{"unknown", OpCategory::kOther};

// The rewrites of ConstantPowFold (op_table.h says where they come from).
constexpr ConstantPowFold kConstantPowFolds[] = {
    {ConstantPowFold::Operand::kExponent, 1.0, "pow(x, 1) = x", 0, ComplexOp::kCount, 0},
    {ConstantPowFold::Operand::kExponent, 2.0, "pow(x, 2) = x * x", 1, ComplexOp::kCount, 0},
    {ConstantPowFold::Operand::kExponent, 4.0, "pow(x, 4) = (x * x) * (x * x)", 2,
     ComplexOp::kCount, 0},
    {ConstantPowFold::Operand::kBase, 2.0, "pow(2, x) = exp2(x)", 0, ComplexOp::kExp, 1},
};

}  // namespace

const char* ComplexOpName(ComplexOp op) {
  switch (op) {
    case ComplexOp::kRcp:
      return "rcp";
    case ComplexOp::kRsq:
      return "rsq";
    case ComplexOp::kSqrt:
      return "sqrt";
    case ComplexOp::kExp:
      return "exp";
    case ComplexOp::kLog:
      return "log";
    case ComplexOp::kSinCos:
      return "sincos";
    case ComplexOp::kCount:
      break;
  }
  return "none";
}

double AluWork::complex_total() const {
  double sum = 0;
  for (double c : complex) sum += c;
  return sum;
}

AluWork& AluWork::operator+=(const AluWork& other) {
  simple += other.simple;
  vector += other.vector;
  fused_simple += other.fused_simple;
  fused_vector += other.fused_vector;
  dead_simple += other.dead_simple;
  dead_fused_simple += other.dead_fused_simple;
  single_lane_vector += other.single_lane_vector;
  for (size_t i = 0; i < kComplexOpCount; ++i) {
    complex[i] += other.complex[i];
    dead_complex[i] += other.dead_complex[i];
  }
  return *this;
}

AluWork AluWork::operator*(double factor) const {
  AluWork out = *this;
  out.simple *= factor;
  out.vector *= factor;
  out.fused_simple *= factor;
  out.fused_vector *= factor;
  out.dead_simple *= factor;
  out.dead_fused_simple *= factor;
  out.single_lane_vector *= factor;
  for (double& c : out.complex) c *= factor;
  for (double& c : out.dead_complex) c *= factor;
  return out;
}

bool AluWork::empty() const {
  return simple == 0 && vector == 0 && complex_total() == 0 && fused_simple == 0;
}

const OpCostEntry& LookupOp(spv::Op opcode) {
  const auto& table = CoreTable();
  auto it = table.find(static_cast<uint32_t>(opcode));
  return it == table.end() ? kUnknown : it->second;
}

const OpCostEntry& LookupGlslStd450(uint32_t ext_opcode) {
  const auto& table = Std450Table();
  auto it = table.find(ext_opcode);
  return it == table.end() ? kUnknown : it->second;
}

const OpCostEntry& EntryFor(const ir::Module& module, const ir::Instruction& instruction) {
  if (instruction.opcode == spv::OpExtInst) {
    if (module.IsGlslStd450(instruction)) return LookupGlslStd450(instruction.ext_opcode);
    return kUnknown;  // NonSemantic debug info and other sets cost nothing
  }
  return LookupOp(instruction.opcode);
}

const ConstantPowFold* FindConstantPowFold(std::optional<double> base,
                                           std::optional<double> exponent) {
  for (const ConstantPowFold& fold : kConstantPowFolds) {
    const std::optional<double>& operand =
        fold.operand == ConstantPowFold::Operand::kBase ? base : exponent;
    if (operand && *operand == fold.value) return &fold;
  }
  return nullptr;
}

double ChainStepsBefore(const OpCostEntry& entry, uint32_t n) {
  return entry.chain_steps_per_n * n + entry.chain_steps_fixed;
}

AluWork ExpandWork(const OpCostEntry& entry, uint32_t n) {
  AluWork work;
  if (entry.category != OpCategory::kArithmetic) return work;
  const double count = n == 0 ? 1 : n;
  work.simple = entry.simple_per_n * count + entry.simple_fixed;
  work.vector = entry.vector_per_chunk * std::ceil(count / 4.0);
  // The fixed tail (a scalar factor such as refract's k) is scalar work: one
  // instruction per op, also on a vec4 pipe.
  if (entry.vector_per_chunk > 0) work.vector += entry.simple_fixed;
  if (entry.complex_a != ComplexOp::kCount)
    work.complex[static_cast<size_t>(entry.complex_a)] +=
        entry.complex_a_per_n * count + entry.complex_a_fixed;
  if (entry.complex_b != ComplexOp::kCount)
    work.complex[static_cast<size_t>(entry.complex_b)] +=
        entry.complex_b_per_n * count + entry.complex_b_fixed;
  return work;
}

}  // namespace tierlint
