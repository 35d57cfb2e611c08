#include "cost/pipe_cycles.h"

#include <algorithm>

namespace tierlint {

double PipeCycles::bound_cycles() const { return std::max({alu, tex, varying}); }

double PipeCycles::estimated() const {
  const double slowest = bound_cycles();
  return slowest + (1.0 - overlap) * (alu + tex + varying - slowest);
}

const char* PipeCycles::bound() const {
  if (tex > alu && tex >= varying) return "tex";
  if (varying > alu && varying > tex) return "varying";
  return "alu";
}

}  // namespace tierlint
