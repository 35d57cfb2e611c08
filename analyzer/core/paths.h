// How paths appear in reports and diagnostics: one spelling per file.
#pragma once

#include <filesystem>
#include <string>

namespace tierlint {

// `./a.frag`, `a//b.frag` and the absolute path of a file below the working
// folder all become the relative `a.frag` / `a/b.frag`, so report paths,
// finding fingerprints and baselines do not depend on how CI spelled the
// argument. Paths outside the working folder stay absolute.
std::string ReportPath(const std::filesystem::path& path);

}  // namespace tierlint
