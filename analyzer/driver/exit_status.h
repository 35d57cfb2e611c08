// tierlint's exit statuses, as CI reads them.
#pragma once

#include <string>

#include "core/json.h"

namespace tierlint {

constexpr int kExitOk = 0;
constexpr int kExitFindings = 1;  // a finding reached --fail-on, a cost grew past --fail-above
constexpr int kExitBadInput = 2;  // an input, option, config or model could not be used
// 130 / 143 for SIGINT / SIGTERM: driver/interrupt.h.

// The severity that fails a lint run: --fail-on when given, else the config's
// "fail_on", else "error".
std::string EffectiveFailOn(const std::string& flag, const std::string& config);

// kExitFindings when a finding of the report reaches `fail_on` ("error",
// "warning", "note"; "never" never fails), else kExitOk.
int FindingsExitStatus(const Json& report, const std::string& fail_on);

}  // namespace tierlint
