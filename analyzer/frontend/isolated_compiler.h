// Crash and hang isolation for the front end: glslang and SPIRV-Tools run in
// long-lived worker processes, so a segfault, an endless macro expansion or a
// memory bomb in one input costs that input only. The parent sends a request
// (path, source bytes, stage, kind, compile options) over a socket and reads
// back the CompiledShader; a worker that dies or runs past the time limit is
// killed, reaped and replaced, and the input gets CompileFault kCrashed /
// kTimeout / kOutOfMemory with a diagnostic naming the file.
//
// Workers are forked by a spawner process that is itself forked when the pool
// is created, while the caller is still single-threaded: a worker never starts
// as a copy of a multi-threaded parent (whose locks another thread may hold),
// however many threads later call Compile(). The parent is the workers'
// child subreaper, so it reaps them and reads their death signal itself.
//
// Test hook: TIERLINT_FAULT_INJECT="crash:NAME,hang:NAME,oom:NAME" makes a
// worker raise SIGSEGV, sleep forever or allocate without bound when it gets
// an input whose path contains NAME (read by the workers only, so it can never
// take the parent down).
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "core/result.h"
#include "frontend/compiler.h"

namespace tierlint {

struct IsolationOptions {
  size_t max_workers = 0;          // 0 = one per core; workers start on demand
  double timeout_seconds = 20;     // per request, from sending it to the full reply
  size_t memory_limit_mib = 3072;  // RLIMIT_AS of a worker; 0 = none (not applied under ASan)
  size_t compile_stack_mib = 512;  // stack of a worker's compile thread (deep expressions)
};

class CompilerPool {
 public:
  // Starts the spawner (no worker yet). Call before the process starts threads.
  static Result<std::unique_ptr<CompilerPool>> Create(const IsolationOptions& options = {});
  // Kills the workers and the spawner.
  ~CompilerPool();
  CompilerPool(const CompilerPool&) = delete;
  CompilerPool& operator=(const CompilerPool&) = delete;

  // Thread-safe; each call takes an idle worker (waiting for one when all are
  // busy). `options.isolation` is ignored: the worker compiles in-process.
  CompiledShader Compile(const CompileInput& input, const CompileOptions& options);
  // An error names the fault; the same input's later Compile() then reports
  // the fault at once instead of running into it again.
  Result<std::string> Preprocess(const CompileInput& input, const CompileOptions& options);

  // Has the spawner build glslang's built-in tables for `keys` before it
  // forks more workers (frontend/compiler.h BuildBuiltInTables), so that they
  // are built once for the run instead of once in each worker. Workers already
  // running keep their own. Waits for the spawner; false if it did not answer.
  bool WarmUp(const std::vector<BuiltInTablesKey>& keys);

  struct Stats {
    size_t requests = 0, crashes = 0, timeouts = 0, out_of_memory = 0, workers_started = 0;
  };
  Stats stats() const;
  const IsolationOptions& options() const { return options_; }

  // For signal handlers (async-signal-safe): SIGKILLs the spawners and
  // workers of every pool in the process. The pools are unusable afterwards.
  static void KillAllProcessesNow();

 private:
  struct Worker;
  struct Reply;
  explicit CompilerPool(const IsolationOptions& options);

  Reply Call(const std::string& request);
  std::unique_ptr<Worker> Acquire(std::string* error);
  void Release(std::unique_ptr<Worker> worker);
  std::unique_ptr<Worker> Spawn(std::string* error);
  void Retire(std::unique_ptr<Worker> worker, bool kill_first, int* wait_status);

  IsolationOptions options_;
  int spawner_pid_ = -1;
  int spawner_fd_ = -1;
  std::mutex spawner_mutex_;

  mutable std::mutex mutex_;  // guards everything below
  std::condition_variable idle_changed_;
  std::vector<std::unique_ptr<Worker>> idle_;
  size_t live_workers_ = 0;
  struct FaultRecord {
    CompileFault fault = CompileFault::kNone;
    std::string message;
  };
  std::map<uint64_t, FaultRecord> known_faults_;  // by request hash (minus the operation)
  Stats stats_;
};

}  // namespace tierlint
