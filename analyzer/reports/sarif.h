// SARIF 2.1.0, as GitHub code scanning reads it: the rules with their
// descriptions, help and help page (generated from the rules' own metadata),
// results with physical locations and stable partialFingerprints — findings,
// and the compile errors of inputs that could not be analyzed — the tool's
// version and home page. Microsoft's SARIF multitool validates it with no
// warning (tests/cli/test_sarif_multitool.py).
#pragma once

#include <string>

#include "core/json.h"

namespace tierlint {

struct SarifOptions {
  // The absolute folder that %SRCROOT% stands for (the repository root): file
  // URIs are relative to it and run.originalUriBaseIds says where it is. Empty:
  // the report's paths as they are, relative to the working folder, with no
  // originalUriBaseIds (code scanning takes %SRCROOT% as the checkout).
  // Either way a file outside it gets an absolute file URI.
  std::string source_root;
};

// `report`'s relative paths are taken relative to the working folder (where the
// run that made it ran).
Json ToSarif(const Json& report, const SarifOptions& options = {});

// The URL of a rule's page in the repository's docs/rules/ (SARIF helpUri).
std::string RuleHelpUri(const std::string& rule_id);

}  // namespace tierlint
