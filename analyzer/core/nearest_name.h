// "Did you mean": the known name nearest to a misspelled one.
#pragma once

#include <string>
#include <vector>

namespace tierlint {

// Levenshtein distance: the fewest single-character insertions, deletions and
// substitutions that turn `a` into `b`.
size_t EditDistance(const std::string& a, const std::string& b);

// The candidate nearest to `name` when it is a plausible typo (at most a third
// of its characters, and at least 2, away); "" otherwise. The first of equally
// near candidates wins.
std::string NearestName(const std::string& name, const std::vector<std::string>& candidates);

}  // namespace tierlint
