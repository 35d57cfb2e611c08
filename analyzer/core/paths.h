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

// Whether `path` is `folder` or inside it, after symlinks and `..` are
// resolved in both (a symlink inside a folder that points out of it is
// outside). Paths that do not exist are compared as far as they resolve.
bool IsWithinFolder(const std::filesystem::path& path, const std::filesystem::path& folder);

// `path` (absolute, or relative to the working folder) relative to the folder
// `root` when it is below it, else absolute; both normalized. ReportPath is
// this with the working folder as the root.
std::string PathRelativeTo(const std::filesystem::path& path, const std::filesystem::path& root);

// Whether the path's text ends with `suffix` (".json"); unlike
// path::extension(), a file named just ".json" counts.
bool PathEndsWith(const std::string& path, const std::string& suffix);

// `path` as the path of a URI: every byte but letters, digits and "/-_.~"
// percent-encoded (a URI has no spaces, '#' or '%' of its own).
std::string PercentEncodePath(const std::string& path);

}  // namespace tierlint
