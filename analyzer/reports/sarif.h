// SARIF 2.1.0, as GitHub code scanning reads it: the rules with their
// descriptions and help (generated from the rules' own metadata), results with
// physical locations and stable partialFingerprints, the tool's version.
#pragma once

#include "core/json.h"

namespace tierlint {

Json ToSarif(const Json& report);

}  // namespace tierlint
