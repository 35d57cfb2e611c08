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
  return e;
}

OpCostEntry OnOperand(OpCostEntry e, float simple_fixed = 0) {
  e.basis = Basis::kOperand;
  e.simple_fixed = simple_fixed;
  return e;
}

const std::unordered_map<uint32_t, OpCostEntry>& CoreTable() {
  static const auto* table = new std::unordered_map<uint32_t, OpCostEntry>{
      // Moves and composites: register renaming / swizzles, free on every modelled GPU.
      {spv::OpPhi, Free("phi")},
      {spv::OpCopyObject, Free("copy")},
      {spv::OpCompositeConstruct, Free("construct")},
      {spv::OpCompositeExtract, Free("extract")},
      {spv::OpCompositeInsert, Free("insert")},
      {spv::OpVectorShuffle, Free("shuffle")},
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
      {spv::OpTranspose, Free("transpose")},
      {spv::OpSNegate, PerComponent("ineg")},
      // Negation is a free source modifier on the modelled pipes.
      {spv::OpFNegate, Free("fneg")},
      // Float arithmetic.
      {spv::OpFAdd, PerComponent("fadd")},
      {spv::OpFSub, PerComponent("fsub")},
      {spv::OpFMul, PerComponent("fmul")},
      {spv::OpVectorTimesScalar, PerComponent("fmul")},
      {spv::OpMatrixTimesScalar, PerComponent("fmul")},
      // Division: one reciprocal and one multiply per component; op counting
      // shares the reciprocal of a splat divisor and folds constant divisors.
      {spv::OpFDiv, WithComplex(PerComponent("fdiv"), ComplexOp::kRcp, 1)},
      {spv::OpFRem, WithComplex(PerComponent("frem", 3), ComplexOp::kRcp, 1)},
      {spv::OpFMod, WithComplex(PerComponent("fmod", 3), ComplexOp::kRcp, 1)},
      {spv::OpDot, OnOperand(PerComponent("dot"))},
      // Matrix shapes are expanded by op counting (they need both operand sizes).
      {spv::OpMatrixTimesVector, PerComponent("mat_x_vec")},
      {spv::OpVectorTimesMatrix, PerComponent("vec_x_mat")},
      {spv::OpMatrixTimesMatrix, PerComponent("mat_x_mat")},
      {spv::OpOuterProduct, PerComponent("outer_product")},
      // Integer arithmetic and bit operations.
      {spv::OpIAdd, PerComponent("iadd")},
      {spv::OpISub, PerComponent("isub")},
      {spv::OpIMul, PerComponent("imul")},
      {spv::OpUDiv, WithComplex(PerComponent("udiv", 3), ComplexOp::kRcp, 1)},
      {spv::OpSDiv, WithComplex(PerComponent("sdiv", 3), ComplexOp::kRcp, 1)},
      {spv::OpUMod, WithComplex(PerComponent("umod", 4), ComplexOp::kRcp, 1)},
      {spv::OpSMod, WithComplex(PerComponent("smod", 4), ComplexOp::kRcp, 1)},
      {spv::OpSRem, WithComplex(PerComponent("srem", 4), ComplexOp::kRcp, 1)},
      {spv::OpShiftLeftLogical, PerComponent("shl")},
      {spv::OpShiftRightLogical, PerComponent("shr")},
      {spv::OpShiftRightArithmetic, PerComponent("ashr")},
      {spv::OpBitwiseAnd, PerComponent("and")},
      {spv::OpBitwiseOr, PerComponent("or")},
      {spv::OpBitwiseXor, PerComponent("xor")},
      {spv::OpNot, PerComponent("not")},
      {spv::OpBitFieldInsert, PerComponent("bfi")},
      {spv::OpBitFieldSExtract, PerComponent("bfe")},
      {spv::OpBitFieldUExtract, PerComponent("bfe")},
      {spv::OpBitReverse, PerComponent("bitrev")},
      {spv::OpBitCount, PerComponent("popcount")},
      // Conversions (ir3 cov, Midgard conversion ops).
      {spv::OpConvertFToU, PerComponent("f2u")},
      {spv::OpConvertFToS, PerComponent("f2i")},
      {spv::OpConvertSToF, PerComponent("i2f")},
      {spv::OpConvertUToF, PerComponent("u2f")},
      {spv::OpUConvert, PerComponent("uconv")},
      {spv::OpSConvert, PerComponent("sconv")},
      // Width conversions between FP16 and FP32 are usually free register views.
      {spv::OpFConvert, Free("fconv")},
      {spv::OpQuantizeToF16, PerComponent("quantize_f16")},
      // Comparisons, logic, select.
      {spv::OpIEqual, PerComponent("cmp")},
      {spv::OpINotEqual, PerComponent("cmp")},
      {spv::OpUGreaterThan, PerComponent("cmp")},
      {spv::OpSGreaterThan, PerComponent("cmp")},
      {spv::OpUGreaterThanEqual, PerComponent("cmp")},
      {spv::OpSGreaterThanEqual, PerComponent("cmp")},
      {spv::OpULessThan, PerComponent("cmp")},
      {spv::OpSLessThan, PerComponent("cmp")},
      {spv::OpULessThanEqual, PerComponent("cmp")},
      {spv::OpSLessThanEqual, PerComponent("cmp")},
      {spv::OpFOrdEqual, PerComponent("fcmp")},
      {spv::OpFUnordEqual, PerComponent("fcmp")},
      {spv::OpFOrdNotEqual, PerComponent("fcmp")},
      {spv::OpFUnordNotEqual, PerComponent("fcmp")},
      {spv::OpFOrdLessThan, PerComponent("fcmp")},
      {spv::OpFUnordLessThan, PerComponent("fcmp")},
      {spv::OpFOrdGreaterThan, PerComponent("fcmp")},
      {spv::OpFUnordGreaterThan, PerComponent("fcmp")},
      {spv::OpFOrdLessThanEqual, PerComponent("fcmp")},
      {spv::OpFUnordLessThanEqual, PerComponent("fcmp")},
      {spv::OpFOrdGreaterThanEqual, PerComponent("fcmp")},
      {spv::OpFUnordGreaterThanEqual, PerComponent("fcmp")},
      {spv::OpIsNan, PerComponent("isnan")},
      {spv::OpIsInf, PerComponent("isinf")},
      {spv::OpLogicalEqual, PerComponent("logic")},
      {spv::OpLogicalNotEqual, PerComponent("logic")},
      {spv::OpLogicalOr, PerComponent("logic")},
      {spv::OpLogicalAnd, PerComponent("logic")},
      {spv::OpLogicalNot, PerComponent("logic")},
      {spv::OpSelect, PerComponent("select")},
      {spv::OpAny, OnOperand(PerComponent("any"))},
      {spv::OpAll, OnOperand(PerComponent("all"))},
      // Derivatives run on the ALU (quad swizzles plus a subtract).
      {spv::OpDPdx, PerComponent("ddx")},
      {spv::OpDPdy, PerComponent("ddy")},
      {spv::OpFwidth, PerComponent("fwidth", 3)},
      {spv::OpDPdxFine, PerComponent("ddx")},
      {spv::OpDPdyFine, PerComponent("ddy")},
      {spv::OpFwidthFine, PerComponent("fwidth", 3)},
      {spv::OpDPdxCoarse, PerComponent("ddx")},
      {spv::OpDPdyCoarse, PerComponent("ddy")},
      {spv::OpFwidthCoarse, PerComponent("fwidth", 3)},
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
      {GLSLstd450Round, PerComponent("round")},
      {GLSLstd450RoundEven, PerComponent("roundeven")},
      {GLSLstd450Trunc, PerComponent("trunc")},
      // abs is a free source modifier on the modelled pipes.
      {GLSLstd450FAbs, Free("fabs")},
      {GLSLstd450SAbs, PerComponent("iabs")},
      {GLSLstd450FSign, PerComponent("sign", 2)},
      {GLSLstd450SSign, PerComponent("isign", 2)},
      {GLSLstd450Floor, PerComponent("floor")},
      {GLSLstd450Ceil, PerComponent("ceil")},
      {GLSLstd450Fract, PerComponent("fract")},
      {GLSLstd450Radians, PerComponent("radians")},
      {GLSLstd450Degrees, PerComponent("degrees")},
      // sin/cos: a range-reduction multiply plus the transcendental.
      {GLSLstd450Sin, WithComplex(PerComponent("sin"), R::kSinCos, 1)},
      {GLSLstd450Cos, WithComplex(PerComponent("cos"), R::kSinCos, 1)},
      {GLSLstd450Tan, WithComplex(PerComponent("tan", 2), R::kSinCos, 2, 0, R::kRcp, 1)},
      // Inverse trigonometry: polynomial approximations (about 8 simple ops) plus one
      // reciprocal or square root, as Mesa's nir_lower lowers them.
      {GLSLstd450Asin, WithComplex(PerComponent("asin", 8), R::kSqrt, 1)},
      {GLSLstd450Acos, WithComplex(PerComponent("acos", 8), R::kSqrt, 1)},
      {GLSLstd450Atan, WithComplex(PerComponent("atan", 8), R::kRcp, 1)},
      {GLSLstd450Atan2, WithComplex(PerComponent("atan2", 10), R::kRcp, 1)},
      {GLSLstd450Sinh, WithComplex(PerComponent("sinh", 3), R::kExp, 2)},
      {GLSLstd450Cosh, WithComplex(PerComponent("cosh", 3), R::kExp, 2)},
      {GLSLstd450Tanh, WithComplex(PerComponent("tanh", 4), R::kExp, 2, 0, R::kRcp, 1)},
      {GLSLstd450Asinh, WithComplex(PerComponent("asinh", 3), R::kLog, 1, 0, R::kSqrt, 1)},
      {GLSLstd450Acosh, WithComplex(PerComponent("acosh", 3), R::kLog, 1, 0, R::kSqrt, 1)},
      {GLSLstd450Atanh, WithComplex(PerComponent("atanh", 3), R::kLog, 1, 0, R::kRcp, 1)},
      // pow(x, y) = exp2(y * log2(x)).
      {GLSLstd450Pow, WithComplex(PerComponent("pow"), R::kLog, 1, 0, R::kExp, 1)},
      // exp(x) = exp2(x * log2(e)); log(x) = log2(x) * ln(2).
      {GLSLstd450Exp, WithComplex(PerComponent("exp"), R::kExp, 1)},
      {GLSLstd450Log, WithComplex(PerComponent("log"), R::kLog, 1)},
      {GLSLstd450Exp2, WithComplex(PerComponent("exp2", 0, 0), R::kExp, 1)},
      {GLSLstd450Log2, WithComplex(PerComponent("log2", 0, 0), R::kLog, 1)},
      {GLSLstd450Sqrt, WithComplex(PerComponent("sqrt", 0, 0), R::kSqrt, 1)},
      {GLSLstd450InverseSqrt, WithComplex(PerComponent("inversesqrt", 0, 0), R::kRsq, 1)},
      {GLSLstd450Determinant, WithComplex(OnOperand(PerComponent("determinant", 3)), kNone, 0)},
      {GLSLstd450MatrixInverse, WithComplex(PerComponent("inverse", 6), R::kRcp, 0, 1)},
      {GLSLstd450Modf, PerComponent("modf", 2)},
      {GLSLstd450ModfStruct, PerComponent("modf", 2)},
      {GLSLstd450FMin, PerComponent("min")},
      {GLSLstd450UMin, PerComponent("min")},
      {GLSLstd450SMin, PerComponent("min")},
      {GLSLstd450FMax, PerComponent("max")},
      {GLSLstd450UMax, PerComponent("max")},
      {GLSLstd450SMax, PerComponent("max")},
      {GLSLstd450FClamp, PerComponent("clamp", 2, 2)},
      {GLSLstd450UClamp, PerComponent("clamp", 2, 2)},
      {GLSLstd450SClamp, PerComponent("clamp", 2, 2)},
      {GLSLstd450NMin, PerComponent("min")},
      {GLSLstd450NMax, PerComponent("max")},
      {GLSLstd450NClamp, PerComponent("clamp", 2, 2)},
      // mix(a, b, t) = a + t * (b - a): a subtract and a MAD.
      {GLSLstd450FMix, PerComponent("mix", 2, 2)},
      {GLSLstd450IMix, PerComponent("mix", 2, 2)},
      {GLSLstd450Step, PerComponent("step")},
      // smoothstep: t = saturate((x - e0) * rcp(e1 - e0)); t * t * (3 - 2t).
      {GLSLstd450SmoothStep, WithComplex(PerComponent("smoothstep", 5), R::kRcp, 1)},
      {GLSLstd450Fma, PerComponent("fma")},
      {GLSLstd450Frexp, PerComponent("frexp", 2)},
      {GLSLstd450FrexpStruct, PerComponent("frexp", 2)},
      {GLSLstd450Ldexp, PerComponent("ldexp")},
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
      {GLSLstd450Length, WithComplex(OnOperand(PerComponent("length")), R::kSqrt, 0, 1)},
      {GLSLstd450Distance, WithComplex(OnOperand(PerComponent("distance", 2, 2)), R::kSqrt, 0, 1)},
      // cross: three multiplies and three multiply-subtracts (2 vector instructions).
      {GLSLstd450Cross, PerComponent("cross", 2, 2)},
      // normalize = v * rsq(dot(v, v)): dot + mul per component, one rsq.
      {GLSLstd450Normalize, WithComplex(PerComponent("normalize", 2, 2), R::kRsq, 0, 1)},
      // faceforward = dot(Nref, I) < 0 ? N : -N.
      {GLSLstd450FaceForward, OnOperand(PerComponent("faceforward", 2, 2), 1)},
      // reflect = I - 2 * dot(N, I) * N: dot, a scalar mul, a MAD per component.
      {GLSLstd450Reflect, OnOperand(PerComponent("reflect", 2, 2), 1)},
      // refract: two dots, a handful of scalar ops and one sqrt.
      {GLSLstd450Refract, WithComplex(OnOperand(PerComponent("refract", 3, 3), 6), R::kSqrt, 0, 1)},
      {GLSLstd450FindILsb, PerComponent("findlsb", 2)},
      {GLSLstd450FindSMsb, PerComponent("findmsb", 2)},
      {GLSLstd450FindUMsb, PerComponent("findmsb", 2)},
      // Interpolation functions re-run the varying unit.
      {GLSLstd450InterpolateAtCentroid, Category("interpolate", OpCategory::kLoad)},
      {GLSLstd450InterpolateAtSample, Category("interpolate", OpCategory::kLoad)},
      {GLSLstd450InterpolateAtOffset, Category("interpolate", OpCategory::kLoad)},
  };
  return *table;
}

const OpCostEntry kUnknown{"unknown", OpCategory::kOther};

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
