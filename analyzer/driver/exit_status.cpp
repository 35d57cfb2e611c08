#include "driver/exit_status.h"

namespace tierlint {
namespace {

int SeverityRank(const std::string& s) { return s == "error" ? 3 : s == "warning" ? 2 : 1; }

}  // namespace

std::string EffectiveFailOn(const std::string& flag, const std::string& config) {
  return !flag.empty() ? flag : (!config.empty() ? config : "error");
}

int FindingsExitStatus(const Json& report, const std::string& fail_on) {
  if (fail_on == "never") return kExitOk;
  for (const Json& f : ArrayMember(report, "findings"))
    if (SeverityRank(f["severity"].get<std::string>()) >= SeverityRank(fail_on))
      return kExitFindings;
  return kExitOk;
}

}  // namespace tierlint
