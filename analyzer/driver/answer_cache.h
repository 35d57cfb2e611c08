// The whole answer of an `analyze` or `lint` run, cached: the text it wrote,
// what it printed on stderr after the run, and its exit status, under the
// run's answer key (driver/run.h: build, models, options, configs and every
// input's bytes) and how the output was rendered. A re-run of an unchanged
// tree then costs reading and hashing the inputs and writing the output: no
// per-file entry is decoded and no report is assembled or serialized (a 4 MB
// JSON report of 100 files took ~90 ms of CPU to rebuild from the per-file
// entries). The per-file cache (driver/cache.h) still serves a run in which
// some files changed. Entries list the included files with their hashes: a
// changed include is a miss. One answer is kept per run and rendering (the
// slot of driver/run.h's AnswerKey): a run over edited inputs replaces it, so
// a CI cache grows with the files, not with the commits.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "driver/cache.h"
#include "driver/run.h"

namespace tierlint {

struct Answer {
  std::string output;       // written to stdout or the -o file
  std::string diagnostics;  // printed on stderr once the run was done
  int exit_status = 0;
  std::vector<std::pair<std::string, std::string>> included;  // path, content hash
};

class AnswerCache {
 public:
  // An empty dir disables it (as ResultCache).
  explicit AnswerCache(std::string dir) : cache_(std::move(dir)) {}
  bool enabled() const { return cache_.enabled(); }

  // `rendering` names everything the output depends on beyond the run: the
  // command, the format and its options (colour, SARIF root, fail-on...).
  // Nullopt when there is no entry, it is corrupt, it is the answer for other
  // input bytes (key.digest), or an included file changed.
  std::optional<Answer> Load(const AnswerKey& key, const std::string& rendering) const;
  // Replaces the slot's answer, whatever inputs it was for.
  void Store(const AnswerKey& key, const std::string& rendering, const Answer& answer) const;

 private:
  ResultCache cache_;
};

}  // namespace tierlint
