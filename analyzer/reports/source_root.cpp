#include "reports/source_root.h"

#include <algorithm>
#include <filesystem>

#include "core/paths.h"

namespace tierlint {
namespace {

namespace fs = std::filesystem;

void Remember(std::vector<std::string>* list, const std::string& path) {
  if (std::find(list->begin(), list->end(), path) == list->end()) list->push_back(path);
}

std::string Listed(const std::vector<std::string>& paths) {
  constexpr size_t kNamed = 5;
  std::string out;
  for (size_t i = 0; i < paths.size() && i < kNamed; ++i) out += (i ? ", " : "") + paths[i];
  if (paths.size() > kNamed) out += " and " + std::to_string(paths.size() - kNamed) + " more";
  return out;
}

}  // namespace

SourceRoot::SourceRoot(const std::string& root) {
  std::error_code ec;
  const fs::path path = root.empty() ? fs::current_path(ec) : fs::path(root);
  given_ = root.empty() ? path.string() : root;
  const fs::path real = fs::canonical(path, ec);
  if (!ec && fs::is_directory(real, ec)) real_ = real.string();
}

std::string SourceRoot::Find(const std::string& report_path, std::string* why) {
  if (report_path.empty()) return "";
  std::error_code ec;
  const fs::path named(report_path);
  const fs::path candidate = named.is_absolute() ? named : fs::path(given_) / named;
  if (real_.empty() || !fs::is_regular_file(candidate, ec)) {
    Remember(&missing_, report_path);
    if (why) *why = "source not found under the source root";
    return "";
  }
  const fs::path real = fs::canonical(candidate, ec);
  if (ec || !IsWithinFolder(real, real_)) {
    Remember(&outside_, report_path);
    if (why) *why = "not embedded: outside the source root";
    return "";
  }
  return real.string();
}

std::vector<std::string> SourceRoot::Warnings(const std::string& shown) const {
  std::vector<std::string> out;
  if (!missing_.empty())
    out.push_back("tierlint: warning: " + std::to_string(missing_.size()) +
                  " source file(s) the report names are not found under the source root " + given_ +
                  (real_.empty() ? " (no such folder)" : "") + ": " + Listed(missing_) + "; " +
                  shown + " (pass --source-root DIR: the folder the report's run started in)");
  if (!outside_.empty())
    out.push_back("tierlint: warning: " + std::to_string(outside_.size()) +
                  " source file(s) the report names are outside the source root " + given_ +
                  ", not read: " + Listed(outside_) + "; " + shown);
  return out;
}

}  // namespace tierlint
