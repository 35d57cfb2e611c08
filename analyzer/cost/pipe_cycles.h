// The time of a piece of code on each pipe of one GPU, and the estimate over
// them (docs/cost-model.md, "The estimate"). Per core in a score's cycles, per
// thread where cost/instructions.h translates a path into instructions.
#pragma once

namespace tierlint {

struct PipeCycles {
  double alu = 0;  // arithmetic: simple + complex (shared issue) or max (parallel slot)
  double alu_simple = 0;
  double alu_complex = 0;
  double alu_latency = 0;       // of alu_simple, the nops of dependent chains (cost/instructions.h)
  double tex = 0;               // texture unit
  double varying = 0;           // interpolation / load-store
  double overlap = 1;           // the model's pipe_overlap
  double bound_cycles() const;  // the slowest pipe
  // The estimate: the slowest pipe plus the part of the others that does not
  // overlap with it: max + (1 - overlap) * (alu + tex + varying - max).
  double estimated() const;
  const char* bound() const;  // "alu", "tex" or "varying"
};

}  // namespace tierlint
