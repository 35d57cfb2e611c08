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
// WarmUp() has that spawner fork one more spawner per language of the run,
// which builds glslang's built-in tables for it and then forks the workers
// that compile that language.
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

  // The built-in tables one input's compile needs (frontend/compiler.h
  // BuiltInTablesFor): a language, as far as the pool is concerned.
  using Language = std::vector<BuiltInTablesKey>;
  // Starts a spawner for each language not started yet (the first
  // kMaxLanguages of the pool, in the order given: put the most used first).
  // Each builds glslang's built-in tables for its language, all of them at
  // once and without waiting here, so the builds overlap each other and the
  // first compiles, and are done once for the run instead of once in each
  // worker. An input then goes to a worker forked with its language's tables:
  // an idle one, a new one, or one that replaces an idle worker of another
  // language (a fork costs far less than the tables). Inputs of a language
  // without a spawner go to any worker, which builds its own tables. Returns
  // how many of `languages` have a spawner.
  size_t WarmUp(const std::vector<Language>& languages);
  static constexpr size_t kMaxLanguages = 6;

  struct Stats {
    size_t requests = 0, crashes = 0, timeouts = 0, out_of_memory = 0, workers_started = 0;
    size_t language_spawners = 0;  // started by WarmUp()
  };
  Stats stats() const;
  const IsolationOptions& options() const { return options_; }

  // For signal handlers (async-signal-safe): SIGKILLs the spawners and
  // workers of every pool in the process. The pools are unusable afterwards.
  static void KillAllProcessesNow();

 private:
  struct Worker;
  struct Spawner;
  struct Reply;
  explicit CompilerPool(const IsolationOptions& options);

  Language LanguageOf(const CompileInput& input, const CompileOptions& options) const;
  Reply Call(const std::string& request, const Language& language);
  std::unique_ptr<Worker> Acquire(const Language& language, std::string* error);
  void Release(std::unique_ptr<Worker> worker);
  std::unique_ptr<Worker> Spawn(Spawner& spawner, std::string* error);
  std::unique_ptr<Spawner> StartLanguageSpawner(const Language& language);
  void Retire(std::unique_ptr<Worker> worker, bool kill_first, int* wait_status);

  IsolationOptions options_;
  std::unique_ptr<Spawner> base_;  // no built-in tables; forks the language spawners
  std::atomic<bool> has_languages_{false};

  mutable std::mutex mutex_;                         // guards everything below
  std::vector<std::unique_ptr<Spawner>> languages_;  // never shrinks: workers point to them
  std::condition_variable idle_changed_;
  std::vector<std::unique_ptr<Worker>> idle_;
  size_t live_workers_ = 0;
  std::vector<int> dismissed_;  // killed to make room for another language, reaped at the end
  struct FaultRecord {
    CompileFault fault = CompileFault::kNone;
    std::string message;
  };
  std::map<uint64_t, FaultRecord> known_faults_;  // by request hash (minus the operation)
  Stats stats_;
};

}  // namespace tierlint
