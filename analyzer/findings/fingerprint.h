// Finding fingerprints, for baselines and SARIF partialFingerprints.
#pragma once

#include <string>
#include <vector>

namespace tierlint {

// Stable identity of a finding for baselines and SARIF partialFingerprints: the
// rule, the file, the message and the text of the line and its neighbours (not
// the line number), so unrelated edits above it do not change it, and two
// findings of one rule at one place (fetch-bound here, math-bound there) differ.
// `lines`: the file's lines (core/file_io.h ReadLines), read once per file by
// the caller however many findings it has.
std::string FindingFingerprint(const std::string& rule, const std::string& file,
                               const std::vector<std::string>& lines, int line,
                               const std::string& message);

}  // namespace tierlint
