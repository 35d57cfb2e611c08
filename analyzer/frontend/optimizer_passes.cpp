#include "frontend/optimizer_passes.h"

namespace tierlint {

const std::vector<std::string>& SsaPassFlags() {
  static const std::vector<std::string> kFlags = {
      // Specialization constants at their defaults, as ordinary constants: a
      // driver compiles a pipeline with its constants' values known, and a
      // spec constant left symbolic would keep every case of a switch on it
      // (hdr/gbuffer.frag: 3 cube fetches where the compiler sees one).
      "--freeze-spec-const", "--fold-spec-const-op-composite",
      // Calls and returns: one function, one exit (GPUs inline everything).
      "--wrap-opkill", "--merge-return", "--inline-entry-points-exhaustive",
      "--eliminate-dead-functions",
      // Variables to SSA values (registers), arrays and structs split up.
      "--private-to-local", "--scalar-replacement=100", "--convert-local-access-chains",
      "--eliminate-dead-code-aggressive", "--ssa-rewrite",
      // Constants folded and propagated; what is dead goes.
      "--ccp", "--eliminate-dead-branches", "--eliminate-dead-code-aggressive"};
  return kFlags;
}

const std::vector<std::string>& CostPassFlags() {
  static const std::vector<std::string> kFlags = {
      // Loops marked for unrolling (frontend/loop_unrolling.h marks them).
      "--loop-unroll",
      // Common subexpressions, and what unrolling and folding exposed.
      "--redundancy-elimination", "--combine-access-chains", "--simplify-instructions",
      "--convert-local-access-chains", "--eliminate-local-single-block",
      "--eliminate-local-single-store", "--eliminate-dead-code-aggressive", "--ssa-rewrite",
      // Unused vector components and inserts.
      "--vector-dce", "--eliminate-dead-inserts", "--simplify-instructions",
      // Small branches to selects, as GPU compilers flatten them.
      "--if-conversion", "--copy-propagate-arrays", "--reduce-load-size",
      "--eliminate-dead-code-aggressive", "--redundancy-elimination", "--eliminate-dead-branches",
      "--merge-blocks"};
  return kFlags;
}

const std::vector<std::string>& PostUnrollPassFlags() {
  static const std::vector<std::string> kFlags = {
      // The copies' induction values are constants now: fold them.
      "--ccp",
      "--redundancy-elimination",
      "--combine-access-chains",
      "--convert-local-access-chains",
      "--eliminate-dead-code-aggressive",
      "--ssa-rewrite",
      "--vector-dce",
      "--simplify-instructions",
      "--if-conversion",
      "--eliminate-dead-code-aggressive",
      "--redundancy-elimination",
      "--merge-blocks"};
  return kFlags;
}

}  // namespace tierlint
