// `tierlint lsp`: a Language Server Protocol server over a pair of file
// descriptors (stdin/stdout), for shader cost and lint findings where the
// user edits (docs/lsp.md).
//
// Threads: the caller's thread reads and dispatches messages; one worker
// thread analyzes documents. A didChange schedules its document's analysis
// after a debounce; an analysis that finishes for an older text than the
// document's current one is dropped, never published. Requests that need an
// analysis (hover, inlay hints, code lenses) wait for the one of the current
// version, and `$/cancelRequest` answers a waiting request with
// RequestCancelled. glslang runs in the isolated CompilerPool, created before
// the worker starts: a compiler crash is that analysis' diagnostic.
#pragma once

#include <string>

#include "lsp/jsonrpc_framing.h"

namespace tierlint {

struct LspServerOptions {
  int input_fd = 0;
  int output_fd = 1;
  FramingLimits limits;
  std::string models_dir;       // --models: extra or overriding model files
  double timeout_seconds = 20;  // one compile in the isolated worker
};

// Serves until `exit` or the end of the input. Returns the process exit
// status as the protocol defines it: 0 when `shutdown` came before the end,
// 1 otherwise; 2 when the models do not load (printed on stderr).
int ServeLanguageServer(const LspServerOptions& options);

}  // namespace tierlint
