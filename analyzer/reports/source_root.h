// The folder a saved report's source files are read from when it is rendered
// (`html`, `render`, `report --format html`): the report's relative paths are
// relative to the folder its run started in (core/paths.h), so they resolve
// against the source root (default: the working directory, where that run
// usually started too), and only files inside it are read — a report made from
// untrusted shaders names whatever they included, and a page published as a CI
// artifact must not carry a file from outside the tree (/etc/passwd through
// `#include "../../.."` or a symlink).
#pragma once

#include <string>
#include <vector>

namespace tierlint {

class SourceRoot {
 public:
  // `root` as the user gave it; "" = the working directory.
  explicit SourceRoot(const std::string& root);

  // The file to read for a path the report names, or "" when there is none
  // inside the root (missing, or outside it once `..` and symlinks are
  // resolved); then `why` (when given) gets the reason without the root's
  // path (a page's bytes must not depend on where it was made), and
  // Warnings() remembers the path.
  std::string Find(const std::string& report_path, std::string* why = nullptr);

  // At most one line per reason (not found, outside the root) naming the
  // paths Find could not give, in the order first asked; `shown` says how the
  // output shows such a file ("the page shows their per-line figures without
  // text"). Empty when every file was found.
  std::vector<std::string> Warnings(const std::string& shown) const;

 private:
  std::string given_;  // for messages: the root as the user spelled it, else its absolute path
  std::string real_;   // canonical root; "" when it does not exist
  std::vector<std::string> missing_, outside_;
};

}  // namespace tierlint
