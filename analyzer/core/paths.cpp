#include "core/paths.h"

#include <cctype>

namespace tierlint {
namespace fs = std::filesystem;

std::string ReportPath(const fs::path& path) {
  std::error_code ec;
  const fs::path cwd = fs::current_path(ec);
  if (ec) return path.lexically_normal().string();
  return PathRelativeTo(path, cwd);
}

std::string PathRelativeTo(const fs::path& path, const fs::path& root) {
  std::error_code ec;
  const fs::path absolute = fs::absolute(path, ec).lexically_normal();
  if (ec) return path.lexically_normal().string();
  const fs::path relative = absolute.lexically_relative(fs::absolute(root, ec).lexically_normal());
  if (!ec && !relative.empty() && *relative.begin() != "..") return relative.string();
  return absolute.string();
}

bool IsWithinFolder(const fs::path& path, const fs::path& folder) {
  std::error_code ec;
  const fs::path resolved = fs::weakly_canonical(fs::absolute(path, ec), ec);
  if (ec) return false;
  const fs::path root = fs::weakly_canonical(fs::absolute(folder, ec), ec);
  if (ec) return false;
  // Component by component, so /repo-other is not inside /repo.
  auto r = root.begin();
  for (auto p = resolved.begin(); r != root.end(); ++p, ++r) {
    if (r->empty()) continue;  // the trailing "" of "/repo/"
    if (p == resolved.end() || *p != *r) return false;
  }
  return true;
}

bool PathEndsWith(const std::string& path, const std::string& suffix) {
  return path.size() >= suffix.size() &&
         path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string PercentEncodePath(const std::string& path) {
  static const char kHex[] = "0123456789ABCDEF";
  std::string uri;
  for (unsigned char c : path) {
    if (std::isalnum(c) || c == '/' || c == '-' || c == '_' || c == '.' || c == '~') {
      uri += static_cast<char>(c);
    } else {
      uri += '%';
      uri += kHex[c >> 4];
      uri += kHex[c & 0xf];
    }
  }
  return uri;
}

}  // namespace tierlint
