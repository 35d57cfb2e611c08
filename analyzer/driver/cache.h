// The persistent result cache: one entry per input file, keyed by a hash of
// everything the result depends on (tool version, file bytes, options, model
// data, config, baseline); entries list their included files with content
// hashes and carry a checksum, so a changed include or a corrupt / truncated
// entry is recomputed, never trusted. Entries are written to a unique temporary
// file and renamed into place, so two tierlint processes can share a cache.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/json.h"

namespace tierlint {

class ResultCache {
 public:
  // An empty dir disables the cache.
  explicit ResultCache(std::string dir) : dir_(std::move(dir)) {}
  bool enabled() const { return !dir_.empty(); }

  std::optional<Json> Load(const std::string& key) const;
  void Store(const std::string& key, const Json& payload) const;
  // The same for a payload of bytes (kept as they are: no decoding).
  std::optional<std::string> LoadBytes(const std::string& key) const;
  void StoreBytes(const std::string& key, const std::string& payload) const;

  // $XDG_CACHE_HOME/tierlint, else ~/.cache/tierlint.
  static std::string DefaultDir();

 private:
  std::string PathFor(const std::string& key) const;
  std::string dir_;
};

// True when each included file (path, content hash as HashHex gives it) still
// has that content: a cached result or answer that lists them is still valid.
bool IncludesUnchanged(const std::vector<std::pair<std::string, std::string>>& included);

// The linker's build ID of this executable (a hash of everything linked in), so
// a rebuilt tierlint never serves results an older build cached.
std::string ExecutableBuildId();

}  // namespace tierlint
