#include "frontend/isolated_compiler.h"

#include <fcntl.h>
#include <poll.h>
#include <pthread.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <new>
#include <sstream>
#include <thread>

#include "core/hash.h"
#include "core/stage_times.h"

#if defined(__SANITIZE_ADDRESS__)
#define TIERLINT_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TIERLINT_ASAN 1
#endif
#endif

namespace tierlint {
namespace {

using Clock = std::chrono::steady_clock;

// ---------------------------------------------------------------------------
// Wire format: every message is a frame, a little-endian u32 length and that
// many bytes. Inside, integers are u32 / i32, strings and word arrays are
// length-prefixed. Readers check every length against what is left.

constexpr uint32_t kMaxFrameBytes = 1u << 30;

enum Operation : uint8_t { kOpCompile = 1, kOpPreprocess = 2 };
enum ReplyTag : uint8_t {
  kTagCompiled = 1,
  kTagPreprocessed = 2,
  kTagPreprocessError = 3,
  kTagOutOfMemory = 4,
  kTagInternalError = 5,
  kTagHello = 6,
};

class Writer {
 public:
  void U8(uint8_t v) { out_.push_back(static_cast<char>(v)); }
  void U32(uint32_t v) {
    for (int i = 0; i < 4; ++i) out_.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
  }
  void I32(int32_t v) { U32(static_cast<uint32_t>(v)); }
  void Str(const std::string& s) {
    U32(static_cast<uint32_t>(s.size()));
    out_ += s;
  }
  void Strs(const std::vector<std::string>& list) {
    U32(static_cast<uint32_t>(list.size()));
    for (const std::string& s : list) Str(s);
  }
  void Words(const std::vector<uint32_t>& words) {
    U32(static_cast<uint32_t>(words.size()));
    out_.append(reinterpret_cast<const char*>(words.data()), words.size() * 4);
  }
  std::string Take() { return std::move(out_); }

 private:
  std::string out_;
};

class Reader {
 public:
  explicit Reader(const std::string& in) : in_(in) {}
  bool ok() const { return ok_; }
  bool done() const { return ok_ && pos_ == in_.size(); }
  uint8_t U8() {
    if (!Need(1)) return 0;
    return static_cast<uint8_t>(in_[pos_++]);
  }
  uint32_t U32() {
    if (!Need(4)) return 0;
    uint32_t v = 0;
    for (int i = 0; i < 4; ++i)
      v |= static_cast<uint32_t>(static_cast<uint8_t>(in_[pos_++])) << (8 * i);
    return v;
  }
  int32_t I32() { return static_cast<int32_t>(U32()); }
  std::string Str() {
    const uint32_t size = U32();
    if (!Need(size)) return {};
    std::string s = in_.substr(pos_, size);
    pos_ += size;
    return s;
  }
  std::vector<std::string> Strs() {
    const uint32_t count = U32();
    std::vector<std::string> out;
    for (uint32_t i = 0; ok_ && i < count; ++i) out.push_back(Str());
    return out;
  }
  std::vector<uint32_t> Words() {
    const uint32_t count = U32();
    if (!Need(static_cast<size_t>(count) * 4)) return {};
    std::vector<uint32_t> words(count);
    if (count) std::memcpy(words.data(), in_.data() + pos_, static_cast<size_t>(count) * 4);
    pos_ += static_cast<size_t>(count) * 4;
    return words;
  }

 private:
  bool Need(size_t n) {
    if (ok_ && in_.size() - pos_ >= n) return true;
    ok_ = false;
    return false;
  }
  const std::string& in_;
  size_t pos_ = 0;
  bool ok_ = true;
};

std::string EncodeRequest(Operation op, const CompileInput& input, const CompileOptions& options) {
  Writer w;
  w.U8(op);
  w.Str(input.path);
  w.Str(input.source);
  w.U32(static_cast<uint32_t>(input.stage));
  w.U32(static_cast<uint32_t>(input.kind));
  w.Strs(options.include_dirs);
  w.Strs(options.include_roots);
  w.U32(static_cast<uint32_t>(options.defines.size()));
  for (const auto& [name, value] : options.defines) {
    w.Str(name);
    w.Str(value);
  }
  w.Str(options.entry_point);
  w.I32(options.max_include_depth);
  w.U32(static_cast<uint32_t>(options.max_macro_expansion >> 32));
  w.U32(static_cast<uint32_t>(options.max_macro_expansion));
  w.U8(options.optimize ? 1 : 0);
  w.U32(static_cast<uint32_t>(options.preamble.size()));
  for (const auto& [path, text] : options.preamble) {
    w.Str(path);
    w.Str(text);
  }
  w.I32(options.glsl_version ? options.glsl_version->version : 0);
  w.U8(options.glsl_version && options.glsl_version->es ? 1 : 0);
  return w.Take();
}

bool DecodeRequest(const std::string& bytes, Operation* op, CompileInput* input,
                   CompileOptions* options) {
  Reader r(bytes);
  *op = static_cast<Operation>(r.U8());
  input->path = r.Str();
  input->source = r.Str();
  const uint32_t stage = r.U32(), kind = r.U32();
  if (stage > static_cast<uint32_t>(Stage::kTessEvaluation) ||
      kind > static_cast<uint32_t>(SourceKind::kSpirv))
    return false;
  input->stage = static_cast<Stage>(stage);
  input->kind = static_cast<SourceKind>(kind);
  options->include_dirs = r.Strs();
  options->include_roots = r.Strs();
  const uint32_t defines = r.U32();
  for (uint32_t i = 0; r.ok() && i < defines; ++i) {
    std::string name = r.Str();
    options->defines.emplace_back(std::move(name), r.Str());
  }
  options->entry_point = r.Str();
  options->max_include_depth = r.I32();
  const uint64_t expansion_high = r.U32();
  options->max_macro_expansion = expansion_high << 32 | r.U32();
  options->optimize = r.U8() != 0;
  const uint32_t preambles = r.U32();
  for (uint32_t i = 0; r.ok() && i < preambles; ++i) {
    std::string path = r.Str();
    options->preamble.push_back({std::move(path), r.Str()});
  }
  const int glsl_version = r.I32();
  const bool glsl_es = r.U8() != 0;
  if (glsl_version != 0) options->glsl_version = GlslVersion{glsl_version, glsl_es};
  options->isolation = nullptr;
  return r.done() && (*op == kOpCompile || *op == kOpPreprocess);
}

void EncodeDiagnostics(Writer* w, const std::vector<Diagnostic>& diagnostics) {
  w->U32(static_cast<uint32_t>(diagnostics.size()));
  for (const Diagnostic& d : diagnostics) {
    w->U32(static_cast<uint32_t>(d.severity));
    w->Str(d.location.file);
    w->I32(d.location.line);
    w->I32(d.location.column);
    w->Str(d.message);
    w->Strs(d.notes);
  }
}

std::vector<Diagnostic> DecodeDiagnostics(Reader* r) {
  std::vector<Diagnostic> out;
  const uint32_t count = r->U32();
  for (uint32_t i = 0; r->ok() && i < count; ++i) {
    Diagnostic d;
    d.severity = static_cast<Severity>(std::min<uint32_t>(r->U32(), 3));
    d.location.file = r->Str();
    d.location.line = r->I32();
    d.location.column = r->I32();
    d.message = r->Str();
    d.notes = r->Strs();
    out.push_back(std::move(d));
  }
  return out;
}

std::string EncodeCompiled(const CompiledShader& c) {
  Writer w;
  w.U8(kTagCompiled);
  w.U8(c.ok ? 1 : 0);
  w.U32(static_cast<uint32_t>(c.stage));
  w.U32(static_cast<uint32_t>(c.language.kind));
  w.Str(c.language.name);
  w.I32(c.language.version);
  w.U8(c.language.es);
  w.U8(c.language.vulkan);
  w.U8(c.language.lifted);
  w.I32(c.language.lifted_to);
  w.Strs(c.language.extensions);
  w.Words(c.spirv);
  EncodeDiagnostics(&w, c.diagnostics);
  w.Strs(c.included_files);
  return w.Take();
}

// `r` is positioned after the tag.
bool DecodeCompiled(Reader* r, CompiledShader* c) {
  c->ok = r->U8() != 0;
  const uint32_t stage = r->U32(), kind = r->U32();
  if (stage > static_cast<uint32_t>(Stage::kTessEvaluation) ||
      kind > static_cast<uint32_t>(SourceKind::kSpirv))
    return false;
  c->stage = static_cast<Stage>(stage);
  c->language.kind = static_cast<SourceKind>(kind);
  c->language.name = r->Str();
  c->language.version = r->I32();
  c->language.es = r->U8() != 0;
  c->language.vulkan = r->U8() != 0;
  c->language.lifted = r->U8() != 0;
  c->language.lifted_to = r->I32();
  c->language.extensions = r->Strs();
  c->spirv = r->Words();
  c->diagnostics = DecodeDiagnostics(r);
  c->included_files = r->Strs();
  return r->done();
}

// ---------------------------------------------------------------------------
// Socket I/O. The parent uses non-blocking calls under a deadline; the worker
// blocks. Neither side can get SIGPIPE (MSG_NOSIGNAL), and EINTR is retried.

enum class Io { kOk, kClosed, kTimeout };

int RemainingMs(Clock::time_point deadline) {
  const auto left =
      std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
  return left <= 0 ? 0 : static_cast<int>(std::min<long long>(left, 1 << 30));
}

Io WaitFor(int fd, short events, Clock::time_point deadline) {
  for (;;) {
    pollfd p{fd, events, 0};
    const int n = poll(&p, 1, RemainingMs(deadline));
    if (n > 0) return Io::kOk;  // ready, or hung up: the next call says which
    if (n == 0) return Io::kTimeout;
    if (errno != EINTR) return Io::kClosed;
  }
}

Io SendAll(int fd, const char* data, size_t size, Clock::time_point deadline) {
  while (size > 0) {
    const ssize_t n = send(fd, data, size, MSG_NOSIGNAL | MSG_DONTWAIT);
    if (n > 0) {
      data += n;
      size -= static_cast<size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      if (Io io = WaitFor(fd, POLLOUT, deadline); io != Io::kOk) return io;
      continue;
    }
    return Io::kClosed;
  }
  return Io::kOk;
}

Io RecvAll(int fd, char* data, size_t size, Clock::time_point deadline) {
  while (size > 0) {
    const ssize_t n = recv(fd, data, size, MSG_DONTWAIT);
    if (n > 0) {
      data += n;
      size -= static_cast<size_t>(n);
      continue;
    }
    if (n == 0) return Io::kClosed;
    if (errno == EINTR) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK) {
      if (Io io = WaitFor(fd, POLLIN, deadline); io != Io::kOk) return io;
      continue;
    }
    return Io::kClosed;
  }
  return Io::kOk;
}

Io SendFrame(int fd, const std::string& payload, Clock::time_point deadline) {
  char header[4];
  const auto size = static_cast<uint32_t>(payload.size());
  for (int i = 0; i < 4; ++i) header[i] = static_cast<char>((size >> (8 * i)) & 0xff);
  if (Io io = SendAll(fd, header, 4, deadline); io != Io::kOk) return io;
  return SendAll(fd, payload.data(), payload.size(), deadline);
}

Io RecvFrame(int fd, std::string* payload, Clock::time_point deadline) {
  unsigned char header[4];
  if (Io io = RecvAll(fd, reinterpret_cast<char*>(header), 4, deadline); io != Io::kOk) return io;
  const uint32_t size =
      header[0] | (header[1] << 8) | (header[2] << 16) | (static_cast<uint32_t>(header[3]) << 24);
  if (size > kMaxFrameBytes) return Io::kClosed;
  payload->resize(size);
  return RecvAll(fd, payload->data(), size, deadline);
}

// Blocking versions for the worker: a deadline far away.
Clock::time_point Forever() { return Clock::now() + std::chrono::hours(24 * 365); }

// ---------------------------------------------------------------------------
// Every spawner and worker pid, for KillAllProcessesNow() in a signal handler.

constexpr size_t kPidSlots = 1024;
std::atomic<int> g_pids[kPidSlots];

void RegisterPid(int pid) {
  for (std::atomic<int>& slot : g_pids) {
    int expected = 0;
    if (slot.compare_exchange_strong(expected, pid)) return;
  }
}

void UnregisterPid(int pid) {
  for (std::atomic<int>& slot : g_pids) {
    int expected = pid;
    if (slot.compare_exchange_strong(expected, 0)) return;
  }
}

const char* SignalName(int signal) {
  switch (signal) {
    case SIGSEGV:
      return "SIGSEGV";
    case SIGBUS:
      return "SIGBUS";
    case SIGABRT:
      return "SIGABRT";
    case SIGFPE:
      return "SIGFPE";
    case SIGILL:
      return "SIGILL";
    case SIGKILL:
      return "SIGKILL";
    case SIGTERM:
      return "SIGTERM";
    case SIGXCPU:
      return "SIGXCPU";
    case SIGTRAP:
      return "SIGTRAP";
    case SIGSYS:
      return "SIGSYS";
    default:
      return nullptr;
  }
}

std::string FormatSeconds(double seconds) {
  std::ostringstream out;
  out << seconds;
  return out.str() + " s";
}

// ---------------------------------------------------------------------------
// The worker process.

struct FaultInjection {
  std::vector<std::pair<std::string, std::string>> rules;  // (crash|hang|oom, path part)
  static FaultInjection FromEnvironment() {
    FaultInjection f;
    const char* spec = std::getenv("TIERLINT_FAULT_INJECT");
    if (!spec) return f;
    std::stringstream in(spec);
    std::string item;
    while (std::getline(in, item, ',')) {
      const auto colon = item.find(':');
      if (colon != std::string::npos && colon + 1 < item.size())
        f.rules.emplace_back(item.substr(0, colon), item.substr(colon + 1));
    }
    return f;
  }
};

struct WorkerContext {
  int fd = -1;
  IsolationOptions options;
  FaultInjection faults;
  bool memory_limited = false;
};

int g_worker_fd = -1;

// operator new failed under RLIMIT_AS: say so with a frame built without
// allocating, then leave (glslang's state is not to be trusted any more).
void OnOutOfMemory() {
  static const char kFrame[] = {1, 0, 0, 0, static_cast<char>(kTagOutOfMemory)};
  size_t sent = 0;
  while (sent < sizeof kFrame) {
    const ssize_t n = send(g_worker_fd, kFrame + sent, sizeof kFrame - sent, MSG_NOSIGNAL);
    if (n <= 0 && errno != EINTR) break;
    if (n > 0) sent += static_cast<size_t>(n);
  }
  _exit(3);
}

void InjectFault(const WorkerContext& context, const std::string& path) {
  for (const auto& [kind, name] : context.faults.rules) {
    if (path.find(name) == std::string::npos) continue;
    // The default actions, so that a sanitizer's handlers do not turn the
    // signal into an exit status.
    if (kind == "crash") {
      signal(SIGSEGV, SIG_DFL);
      raise(SIGSEGV);
    }
    if (kind == "abort") {
      signal(SIGABRT, SIG_DFL);
      std::abort();
    }
    if (kind == "hang")
      for (;;) pause();
    if (kind == "oom") {
      if (!context.memory_limited) OnOutOfMemory();  // no limit to run into (ASan)
      // RLIMIT_AS counts address space: untouched blocks reach it without using RAM.
      std::vector<std::unique_ptr<char[]>> hog;
      for (;;) hog.emplace_back(new char[64u << 20]);
    }
  }
}

// A CPU-time backstop: if the parent is gone (so nobody enforces the wall
// clock) a runaway compile still ends.
void LimitCpuForNextRequest(double timeout_seconds) {
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) != 0) return;
  const double used = usage.ru_utime.tv_sec + usage.ru_stime.tv_sec +
                      (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) / 1e6;
  rlimit limit{};
  if (getrlimit(RLIMIT_CPU, &limit) != 0) return;
  const double wanted = std::ceil(used + timeout_seconds * 2 + 5);
  if (limit.rlim_max != RLIM_INFINITY && wanted > static_cast<double>(limit.rlim_max)) return;
  limit.rlim_cur = static_cast<rlim_t>(wanted);
  setrlimit(RLIMIT_CPU, &limit);
}

// Every reply of WorkerLoop ends with the worker's stage totals for that
// request (core/stage_times.h), so `--time-stages` sees inside the workers;
// the worker's time outside its stages (decoding, encoding) is the isolation's.
constexpr size_t kStageTrailerBytes = sizeof(StageTotals::cpu_ns) + sizeof(StageTotals::calls);
void AppendStageTrailer(const StageTotals& before, uint64_t request_ns, std::string* reply) {
  StageTotals spent = StageTotalsSince(before, CurrentStageTotals());
  uint64_t staged = 0;
  for (uint64_t ns : spent.cpu_ns) staged += ns;
  const auto isolation = static_cast<size_t>(RunStage::kIsolation);
  if (request_ns > staged) spent.cpu_ns[isolation] += request_ns - staged;
  const size_t at = reply->size();
  reply->resize(at + kStageTrailerBytes);
  std::memcpy(reply->data() + at, spent.cpu_ns.data(), sizeof spent.cpu_ns);
  std::memcpy(reply->data() + at + sizeof spent.cpu_ns, spent.calls.data(), sizeof spent.calls);
}
// Takes the trailer off a worker's reply and adds it to this process's totals.
bool TakeStageTrailer(std::string* reply) {
  if (reply->size() < kStageTrailerBytes + 1) return false;
  StageTotals spent;
  const size_t at = reply->size() - kStageTrailerBytes;
  std::memcpy(spent.cpu_ns.data(), reply->data() + at, sizeof spent.cpu_ns);
  std::memcpy(spent.calls.data(), reply->data() + at + sizeof spent.cpu_ns, sizeof spent.calls);
  reply->resize(at);
  AddStageTotals(spent);
  return true;
}

std::string HandleRequest(const WorkerContext& context, const std::string& request) {
  Operation op;
  CompileInput input;
  CompileOptions options;
  if (!DecodeRequest(request, &op, &input, &options)) {
    Writer w;
    w.U8(kTagInternalError);
    w.Str("malformed request");
    return w.Take();
  }
  InjectFault(context, input.path);
  if (op == kOpPreprocess) {
    Result<std::string> text = Preprocess(input, options);
    Writer w;
    w.U8(text ? kTagPreprocessed : kTagPreprocessError);
    w.Str(text ? *text : text.error());
    return w.Take();
  }
  return EncodeCompiled(Compile(input, options));
}

void* WorkerLoop(void* arg) {
  const WorkerContext& context = *static_cast<const WorkerContext*>(arg);
  std::set_new_handler(OnOutOfMemory);
  for (;;) {
    std::string request;
    if (RecvFrame(context.fd, &request, Forever()) != Io::kOk) break;  // the parent is gone
    LimitCpuForNextRequest(context.options.timeout_seconds);
    std::string reply;
    bool retire = false;
    const StageTotals before = CurrentStageTotals();
    const uint64_t start_ns = ThreadCpuNanoseconds();
    try {
      reply = HandleRequest(context, request);
    } catch (const std::exception& e) {
      Writer w;
      w.U8(kTagInternalError);
      w.Str(e.what());
      reply = w.Take();
      retire = true;
    }
    AppendStageTrailer(before, ThreadCpuNanoseconds() - start_ns, &reply);
    if (SendFrame(context.fd, reply, Forever()) != Io::kOk || retire) break;
  }
  return nullptr;
}

[[noreturn]] void WorkerMain(int fd, int owner, const IsolationOptions& options) {
  // Orphaned by the spawner's short-lived child, the worker is adopted by the
  // owner (its child subreaper); only then can it ask to die with it.
  for (int i = 0; i < 20000 && getppid() != owner; ++i) usleep(100);
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (kill(owner, 0) != 0) _exit(0);
  g_worker_fd = fd;
  if (int null = open("/dev/null", O_RDWR); null >= 0) {
    dup2(null, STDIN_FILENO);
    dup2(null, STDOUT_FILENO);
    if (null > STDERR_FILENO) close(null);
  }
  WorkerContext context;
  context.fd = fd;
  context.options = options;
  context.faults = FaultInjection::FromEnvironment();
#ifndef TIERLINT_ASAN
  if (options.memory_limit_mib > 0) {
    const rlim_t bytes = static_cast<rlim_t>(options.memory_limit_mib) << 20;
    rlimit limit{bytes, bytes};
    context.memory_limited = setrlimit(RLIMIT_AS, &limit) == 0;
  }
#endif
  Writer hello;
  hello.U8(kTagHello);
  hello.U32(static_cast<uint32_t>(getpid()));
  if (SendFrame(fd, hello.Take(), Forever()) != Io::kOk) _exit(0);
  // glslang recurses once per nesting level of an expression; a big stack
  // lets deep but legal shaders (2^18-term macro sums) compile.
  pthread_attr_t attr;
  pthread_attr_init(&attr);
  pthread_attr_setstacksize(&attr, std::max<size_t>(options.compile_stack_mib, 8) << 20);
  pthread_t thread;
  if (pthread_create(&thread, &attr, WorkerLoop, &context) == 0)
    pthread_join(thread, nullptr);
  else
    WorkerLoop(&context);
  _exit(0);
}

// ---------------------------------------------------------------------------
// The spawner: forks workers on request, from a process that has one thread.

bool SendFd(int socket, int fd_to_send, char status) {
  msghdr message{};
  iovec data{&status, 1};
  message.msg_iov = &data;
  message.msg_iovlen = 1;
  alignas(cmsghdr) char control[CMSG_SPACE(sizeof(int))] = {};
  if (fd_to_send >= 0) {
    message.msg_control = control;
    message.msg_controllen = sizeof control;
    cmsghdr* header = CMSG_FIRSTHDR(&message);
    header->cmsg_level = SOL_SOCKET;
    header->cmsg_type = SCM_RIGHTS;
    header->cmsg_len = CMSG_LEN(sizeof(int));
    std::memcpy(CMSG_DATA(header), &fd_to_send, sizeof(int));
  }
  for (;;) {
    if (sendmsg(socket, &message, MSG_NOSIGNAL) == 1) return true;
    if (errno != EINTR) return false;
  }
}

// -1 when no descriptor came (the spawner failed or is gone).
int RecvFd(int socket, Clock::time_point deadline) {
  if (WaitFor(socket, POLLIN, deadline) != Io::kOk) return -1;
  char status = 0;
  msghdr message{};
  iovec data{&status, 1};
  message.msg_iov = &data;
  message.msg_iovlen = 1;
  alignas(cmsghdr) char control[CMSG_SPACE(sizeof(int))] = {};
  message.msg_control = control;
  message.msg_controllen = sizeof control;
  ssize_t n;
  do {
    n = recvmsg(socket, &message, MSG_CMSG_CLOEXEC);
  } while (n < 0 && errno == EINTR);
  if (n != 1) return -1;
  for (cmsghdr* header = CMSG_FIRSTHDR(&message); header; header = CMSG_NXTHDR(&message, header)) {
    if (header->cmsg_level == SOL_SOCKET && header->cmsg_type == SCM_RIGHTS) {
      int fd;
      std::memcpy(&fd, CMSG_DATA(header), sizeof(int));
      return fd;
    }
  }
  return -1;
}

// Runs `child_main(fd)` in a grandchild, forked through a short-lived middle
// child so that it is orphaned and adopted by the owner (the child
// subreaper), and hands the owner the other end of the grandchild's socket,
// or a failure status.
template <typename ChildMain>
void ForkAdopted(int control, ChildMain child_main) {
  int pair[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, pair) != 0) {
    SendFd(control, -1, 1);
    return;
  }
  const pid_t middle = fork();
  if (middle == 0) {
    const pid_t child = fork();
    if (child == 0) {
      close(control);
      close(pair[0]);
      child_main(pair[1]);  // does not return
    }
    _exit(child > 0 ? 0 : 1);
  }
  close(pair[1]);
  int status = 0;
  if (middle > 0) {
    while (waitpid(middle, &status, 0) < 0 && errno == EINTR) {
    }
  }
  const bool started = middle > 0 && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  SendFd(control, started ? pair[0] : -1, started ? 0 : 1);
  close(pair[0]);
}

// Serves the owner's requests on `control` until it closes: 's' forks a
// worker; 'l' (the base spawner only) starts a language spawner.
[[noreturn]] void SpawnerLoop(int control, int owner, const IsolationOptions& options,
                              bool starts_languages);

// A language spawner: adopted by the owner like a worker, it says hello
// (its pid), builds the built-in tables of its language, says how long that
// took, and then forks workers that inherit the tables.
[[noreturn]] void LanguageSpawnerMain(int control, int owner, const IsolationOptions& options,
                                      const std::vector<BuiltInTablesKey>& tables) {
  for (int i = 0; i < 20000 && getppid() != owner; ++i) usleep(100);
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (kill(owner, 0) != 0) _exit(0);
  Writer hello;
  hello.U8(kTagHello);
  hello.U32(static_cast<uint32_t>(getpid()));
  if (SendFrame(control, hello.Take(), Forever()) != Io::kOk) _exit(0);
  // The owner says when to build: once every language spawner is started, so
  // that the builds do not slow the forks of the ones after.
  char go = 0;
  if (RecvAll(control, &go, 1, Forever()) != Io::kOk || go != 'b') _exit(0);
  const uint64_t start_ns = ThreadCpuNanoseconds();
  BuildBuiltInTables(tables);
  const uint64_t spent_ns = ThreadCpuNanoseconds() - start_ns;
  char ready[1 + sizeof spent_ns] = {0};
  std::memcpy(ready + 1, &spent_ns, sizeof spent_ns);
  if (SendAll(control, ready, sizeof ready, Forever()) != Io::kOk) _exit(0);
  SpawnerLoop(control, owner, options, false);
}

void StartLanguage(int control, int owner, const IsolationOptions& options) {
  std::string keys;
  if (RecvFrame(control, &keys, Forever()) != Io::kOk) _exit(0);
  Reader r(keys);
  std::vector<BuiltInTablesKey> tables(r.U32());
  for (BuiltInTablesKey& key : tables) {
    key.version = r.I32();
    key.es = r.U8() != 0;
    key.client = r.U8();
  }
  if (!r.done()) {
    SendFd(control, -1, 1);
    return;
  }
  ForkAdopted(control, [&](int fd) { LanguageSpawnerMain(fd, owner, options, tables); });
}

void SpawnerLoop(int control, int owner, const IsolationOptions& options, bool starts_languages) {
  for (;;) {
    char command;
    ssize_t n;
    do {
      n = read(control, &command, 1);
    } while (n < 0 && errno == EINTR);
    if (n <= 0) _exit(0);
    if (command == 'l' && starts_languages)
      StartLanguage(control, owner, options);
    else if (command == 's')
      ForkAdopted(control, [&](int fd) { WorkerMain(fd, owner, options); });
    else
      _exit(0);  // not the owner's protocol: stop rather than guess
  }
}

[[noreturn]] void SpawnerMain(int control, int owner, const IsolationOptions& options) {
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != owner) _exit(0);
  // Ctrl-C reaches the whole process group; the owner decides what dies.
  signal(SIGINT, SIG_IGN);
  signal(SIGPIPE, SIG_IGN);
  InitializeFrontEnd();  // once, inherited by every language spawner and worker
  SpawnerLoop(control, owner, options, true);
}

CompiledShader FaultShader(const CompileInput& input, CompileFault fault,
                           const std::string& message) {
  CompiledShader out;
  out.fault = fault;
  out.stage = input.stage;
  out.language.kind = input.kind;
  out.language.name = input.kind == SourceKind::kSpirv  ? "spirv"
                      : input.kind == SourceKind::kHlsl ? "hlsl"
                                                        : "glsl";
  Diagnostic d{Severity::kError, {input.path}, message, {}};
  if (fault == CompileFault::kCrashed)
    d.notes.push_back(
        "glslang and SPIRV-Tools run in an isolated worker process: it was replaced and the "
        "other inputs were analyzed");
  if (fault == CompileFault::kTimeout)
    d.notes.push_back(
        "an endless or exponential macro expansion is the usual cause; raise --timeout if the "
        "shader is only large");
  if (fault == CompileFault::kOutOfMemory)
    d.notes.push_back("an exponential macro expansion is the usual cause");
  out.diagnostics.push_back(std::move(d));
  return out;
}

}  // namespace

// ---------------------------------------------------------------------------
// The parent's side.

// A process that forks workers: the base one (front end initialized, no
// built-in tables) or one per language WarmUp() started (its tables built).
struct CompilerPool::Spawner {
  int pid = -1;
  int fd = -1;
  Language language;  // empty for the base spawner
  std::mutex mutex;   // one request at a time on `fd`; guards `ready`
  bool ready = true;  // false until the tables-built answer is read
  std::atomic<bool> gone{false};
};

struct CompilerPool::Worker {
  int pid = -1;
  int fd = -1;
  const Spawner* origin = nullptr;  // whose tables it was forked with
};

struct CompilerPool::Reply {
  CompileFault fault = CompileFault::kNone;
  std::string message;  // the fault, or an internal error when `body` is empty
  std::string body;     // the worker's reply frame
};

namespace {

void StopSpawner(int pid, int fd) {
  if (fd >= 0) close(fd);
  if (pid <= 0) return;
  UnregisterPid(pid);
  kill(pid, SIGKILL);
  while (waitpid(pid, nullptr, 0) < 0 && errno == EINTR) {
  }
}

// Reads a greeting frame: the pid of the process that sent it, 0 if none.
uint32_t ReadHello(int fd, Clock::time_point deadline) {
  std::string hello;
  if (RecvFrame(fd, &hello, deadline) != Io::kOk) return 0;
  Reader r(hello);
  const uint8_t tag = r.U8();
  const uint32_t pid = r.U32();
  return tag == kTagHello && r.done() ? pid : 0;
}

}  // namespace

CompilerPool::CompilerPool(const IsolationOptions& options) : options_(options) {
  if (options_.max_workers == 0)
    options_.max_workers = std::max(1u, std::thread::hardware_concurrency());
  if (!(options_.timeout_seconds > 0)) options_.timeout_seconds = 20;
}

Result<std::unique_ptr<CompilerPool>> CompilerPool::Create(const IsolationOptions& options) {
  std::unique_ptr<CompilerPool> pool(new CompilerPool(options));
  // Adopt the workers that the spawner's intermediate children orphan.
  prctl(PR_SET_CHILD_SUBREAPER, 1);
  int pair[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, pair) != 0)
    return Error{std::string("cannot create a socket for the compile workers: ") +
                 std::strerror(errno)};
  const int owner = getpid();
  const pid_t pid = fork();
  if (pid < 0) {
    close(pair[0]);
    close(pair[1]);
    return Error{std::string("cannot fork the compile worker spawner: ") + std::strerror(errno)};
  }
  if (pid == 0) {
    close(pair[0]);
    SpawnerMain(pair[1], owner, pool->options_);
  }
  close(pair[1]);
  pool->base_ = std::make_unique<Spawner>();
  pool->base_->pid = pid;
  pool->base_->fd = pair[0];
  RegisterPid(pid);
  return pool;
}

CompilerPool::~CompilerPool() {
  std::vector<std::unique_ptr<Worker>> idle;
  std::vector<std::unique_ptr<Spawner>> languages;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    idle.swap(idle_);
    languages.swap(languages_);
  }
  for (std::unique_ptr<Worker>& worker : idle) Retire(std::move(worker), true, nullptr);
  for (const int pid : dismissed_) {
    while (waitpid(pid, nullptr, 0) < 0 && errno == EINTR) {
    }
  }
  for (const std::unique_ptr<Spawner>& spawner : languages) StopSpawner(spawner->pid, spawner->fd);
  if (base_) StopSpawner(base_->pid, base_->fd);
}

void CompilerPool::KillAllProcessesNow() {
  for (std::atomic<int>& slot : g_pids) {
    const int pid = slot.load();
    if (pid > 0) kill(pid, SIGKILL);
  }
}

CompilerPool::Stats CompilerPool::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

std::unique_ptr<CompilerPool::Spawner> CompilerPool::StartLanguageSpawner(
    const Language& language) {
  const std::lock_guard<std::mutex> lock(base_->mutex);
  const auto deadline = Clock::now() + std::chrono::seconds(10);
  Writer w;
  w.U32(static_cast<uint32_t>(language.size()));
  for (const BuiltInTablesKey& key : language) {
    w.I32(key.version);
    w.U8(key.es ? 1 : 0);
    w.U8(key.client);
  }
  const char command = 'l';
  if (base_->fd < 0 || SendAll(base_->fd, &command, 1, deadline) != Io::kOk ||
      SendFrame(base_->fd, w.Take(), deadline) != Io::kOk)
    return nullptr;
  const int fd = RecvFd(base_->fd, deadline);
  if (fd < 0) return nullptr;
  // It greets once the owner has adopted it, before it builds the tables.
  const uint32_t pid = ReadHello(fd, deadline);
  if (pid == 0) {
    close(fd);
    return nullptr;
  }
  auto spawner = std::make_unique<Spawner>();
  spawner->pid = static_cast<int>(pid);
  spawner->fd = fd;
  spawner->language = language;
  spawner->ready = false;
  RegisterPid(spawner->pid);
  return spawner;
}

size_t CompilerPool::WarmUp(const std::vector<Language>& languages) {
  const StageTimer timer(RunStage::kIsolation);
  size_t covered = 0;
  std::vector<Spawner*> started;
  for (const Language& language : languages) {
    if (language.empty()) continue;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const bool started = std::any_of(languages_.begin(), languages_.end(), [&](const auto& s) {
        return s->language == language && !s->gone;
      });
      if (started) {
        ++covered;
        continue;
      }
      if (languages_.size() >= kMaxLanguages) continue;
    }
    std::unique_ptr<Spawner> spawner = StartLanguageSpawner(language);
    if (!spawner) continue;
    std::lock_guard<std::mutex> lock(mutex_);
    started.push_back(spawner.get());
    languages_.push_back(std::move(spawner));
    ++stats_.language_spawners;
    ++covered;
  }
  const char go = 'b';
  for (Spawner* spawner : started) {
    const std::lock_guard<std::mutex> lock(spawner->mutex);
    if (SendAll(spawner->fd, &go, 1, Clock::now() + std::chrono::seconds(10)) != Io::kOk)
      spawner->gone = true;
  }
  if (!started.empty()) has_languages_ = true;
  return covered;
}

CompilerPool::Language CompilerPool::LanguageOf(const CompileInput& input,
                                                const CompileOptions& options) const {
  // Without language spawners every worker is alike: skip the source scan.
  return has_languages_ ? BuiltInTablesFor(input, options) : Language{};
}

std::unique_ptr<CompilerPool::Worker> CompilerPool::Spawn(Spawner& spawner, std::string* error) {
  std::lock_guard<std::mutex> lock(spawner.mutex);
  if (!spawner.ready) {
    // The tables-built answer comes first: the spawner forks nothing before.
    // Tables take 60-150 ms, seconds under a sanitizer on a loaded machine.
    char ready[1 + sizeof(uint64_t)];
    if (RecvAll(spawner.fd, ready, sizeof ready, Clock::now() + std::chrono::seconds(120)) !=
        Io::kOk) {
      spawner.gone = true;
      *error = "a compile worker spawner did not build its tables";
      return nullptr;
    }
    StageTotals spent;
    std::memcpy(&spent.cpu_ns[static_cast<size_t>(RunStage::kWarmUp)], ready + 1, sizeof(uint64_t));
    spent.calls[static_cast<size_t>(RunStage::kWarmUp)] = 1;
    AddStageTotals(spent);
    spawner.ready = true;
  }
  const auto deadline = Clock::now() + std::chrono::seconds(10);
  char command = 's';
  if (spawner.fd < 0 || SendAll(spawner.fd, &command, 1, deadline) != Io::kOk) {
    spawner.gone = true;
    *error = "the compile worker spawner is gone";
    return nullptr;
  }
  const int fd = RecvFd(spawner.fd, deadline);
  if (fd < 0) {
    // Dead, or out of processes: either way its inputs go to the others.
    if (&spawner != base_.get()) spawner.gone = true;
    *error = "the compile worker spawner could not start a worker";
    return nullptr;
  }
  const uint32_t pid = ReadHello(fd, deadline);
  if (pid == 0) {
    close(fd);
    *error = "a new compile worker did not start or sent a malformed greeting";
    return nullptr;
  }
  auto worker = std::make_unique<Worker>();
  worker->pid = static_cast<int>(pid);
  worker->fd = fd;
  worker->origin = &spawner;
  RegisterPid(worker->pid);
  std::lock_guard<std::mutex> stats_lock(mutex_);
  ++stats_.workers_started;
  return worker;
}

std::unique_ptr<CompilerPool::Worker> CompilerPool::Acquire(const Language& language,
                                                            std::string* error) {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    Spawner* home = base_.get();
    if (!language.empty()) {
      for (const std::unique_ptr<Spawner>& spawner : languages_)
        if (spawner->language == language && !spawner->gone) home = spawner.get();
    }
    // A language without a spawner compiles anywhere; one with a spawner on a
    // worker forked with its tables. The newest idle worker first (warm caches).
    const auto own = std::find_if(idle_.rbegin(), idle_.rend(), [&](const auto& worker) {
      return home == base_.get() || worker->origin == home;
    });
    if (own != idle_.rend()) {
      std::unique_ptr<Worker> worker = std::move(*own);
      idle_.erase(std::next(own).base());
      return worker;
    }
    if (live_workers_ < options_.max_workers) {
      ++live_workers_;
      lock.unlock();
      std::unique_ptr<Worker> worker = Spawn(*home, error);
      // A language spawner that failed: its inputs compile on a plain worker.
      if (!worker && home != base_.get()) worker = Spawn(*base_, error);
      if (!worker) {
        lock.lock();
        --live_workers_;
        idle_changed_.notify_one();
      }
      return worker;
    }
    if (!idle_.empty()) {
      // The idle workers have other languages' tables: one makes room. It is
      // reaped later: its exit (unmapping its heap) need not hold this input.
      std::unique_ptr<Worker> other = std::move(idle_.front());
      idle_.erase(idle_.begin());
      close(other->fd);
      UnregisterPid(other->pid);
      kill(other->pid, SIGKILL);
      dismissed_.push_back(other->pid);
      --live_workers_;
      continue;
    }
    idle_changed_.wait(lock);
  }
}

void CompilerPool::Release(std::unique_ptr<Worker> worker) {
  std::lock_guard<std::mutex> lock(mutex_);
  dismissed_.erase(std::remove_if(dismissed_.begin(), dismissed_.end(),
                                  [](int pid) { return waitpid(pid, nullptr, WNOHANG) == pid; }),
                   dismissed_.end());
  idle_.push_back(std::move(worker));
  idle_changed_.notify_one();
}

void CompilerPool::Retire(std::unique_ptr<Worker> worker, bool kill_first, int* wait_status) {
  if (wait_status) *wait_status = -1;
  close(worker->fd);
  UnregisterPid(worker->pid);
  // A worker that died closed its socket on the way out; give it a moment to
  // become a zombie so that its signal can be read, then make sure.
  bool reaped = false;
  int status = 0;
  if (!kill_first) {
    const auto deadline = Clock::now() + std::chrono::seconds(2);
    while (Clock::now() < deadline) {
      const pid_t r = waitpid(worker->pid, &status, WNOHANG);
      if (r == worker->pid) {
        reaped = true;
        break;
      }
      if (r < 0 && errno != EINTR) break;  // not our child (no subreaper): nothing to read
      usleep(2000);
    }
  }
  if (!reaped) {
    kill(worker->pid, SIGKILL);
    pid_t r;
    do {
      r = waitpid(worker->pid, &status, 0);
    } while (r < 0 && errno == EINTR);
    reaped = r == worker->pid;
  }
  if (wait_status && reaped) *wait_status = status;
  std::lock_guard<std::mutex> lock(mutex_);
  --live_workers_;
  idle_changed_.notify_one();
}

CompilerPool::Reply CompilerPool::Call(const std::string& request, const Language& language) {
  const StageTimer timer(RunStage::kIsolation);
  Reply reply;
  std::string error;
  std::unique_ptr<Worker> worker;
  Io io = Io::kClosed;
  Clock::time_point deadline;
  // An idle worker that died meanwhile (the OOM killer, say) refuses the
  // request before reading it: that is not this input's fault, so once more
  // with a fresh worker.
  for (int attempt = 0; attempt < 2 && io == Io::kClosed; ++attempt) {
    if (worker) Retire(std::move(worker), true, nullptr);
    worker = Acquire(language, &error);
    if (!worker) {
      reply.message = "cannot run the compiler: " + error;
      return reply;
    }
    deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                  std::chrono::duration<double>(options_.timeout_seconds));
    io = SendFrame(worker->fd, request, deadline);
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++stats_.requests;
  }
  if (io == Io::kOk) io = RecvFrame(worker->fd, &reply.body, deadline);
  if (io == Io::kOk && !reply.body.empty() &&
      static_cast<uint8_t>(reply.body[0]) == kTagOutOfMemory) {
    Retire(std::move(worker), false, nullptr);
    reply.body.clear();
    reply.fault = CompileFault::kOutOfMemory;
    reply.message = "needed more than " + std::to_string(options_.memory_limit_mib) +
                    " MiB of memory; it was stopped";
    std::lock_guard<std::mutex> lock(mutex_);
    ++stats_.out_of_memory;
    return reply;
  }
  if (io == Io::kOk && !TakeStageTrailer(&reply.body)) {
    reply.body.clear();
    reply.message = "the compile worker sent a malformed reply";
  }
  if (io == Io::kOk) {
    if (!reply.body.empty() && static_cast<uint8_t>(reply.body[0]) == kTagInternalError)
      Retire(std::move(worker), true, nullptr);  // it threw: start afresh
    else
      Release(std::move(worker));
    return reply;
  }
  reply.body.clear();
  if (io == Io::kTimeout) {
    Retire(std::move(worker), true, nullptr);
    reply.fault = CompileFault::kTimeout;
    reply.message = "took longer than " + FormatSeconds(options_.timeout_seconds) +
                    " (--timeout); it was stopped";
    std::lock_guard<std::mutex> lock(mutex_);
    ++stats_.timeouts;
    return reply;
  }
  int status = -1;
  Retire(std::move(worker), false, &status);
  reply.fault = CompileFault::kCrashed;
  if (status != -1 && WIFSIGNALED(status)) {
    const int signal = WTERMSIG(status);
    const char* name = SignalName(signal);
    reply.message = std::string("crashed the shader compiler (") +
                    (name ? name : "signal " + std::to_string(signal)) + ")";
    if (signal == SIGXCPU) reply.message += ": it used too much CPU time";
  } else if (status != -1 && WIFEXITED(status)) {
    reply.message =
        "made the shader compiler exit with status " + std::to_string(WEXITSTATUS(status));
  } else {
    reply.message = "crashed the shader compiler (its worker process died)";
  }
  std::lock_guard<std::mutex> lock(mutex_);
  ++stats_.crashes;
  return reply;
}

CompiledShader CompilerPool::Compile(const CompileInput& input, const CompileOptions& options) {
  const std::string request = EncodeRequest(kOpCompile, input, options);
  const uint64_t key = Hash64(request.substr(1));
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = known_faults_.find(key);
    if (it != known_faults_.end()) return FaultShader(input, it->second.fault, it->second.message);
  }
  Reply reply = Call(request, LanguageOf(input, options));
  if (reply.fault != CompileFault::kNone) {
    const std::string message = "compiling this file " + reply.message;
    std::lock_guard<std::mutex> lock(mutex_);
    known_faults_[key] = {reply.fault, message};
    return FaultShader(input, reply.fault, message);
  }
  CompiledShader out;
  out.stage = input.stage;
  if (reply.body.empty()) {
    out.diagnostics.push_back({Severity::kError, {input.path}, reply.message, {}});
    return out;
  }
  Reader r(reply.body);
  const uint8_t tag = r.U8();
  if (tag == kTagCompiled && DecodeCompiled(&r, &out)) return out;
  out = CompiledShader();
  out.stage = input.stage;
  std::string what = "the compile worker sent a malformed reply";
  if (tag == kTagInternalError) {
    Reader e(reply.body);
    e.U8();
    what = "internal error in the compiler: " + e.Str();
  }
  out.diagnostics.push_back({Severity::kError, {input.path}, what, {}});
  return out;
}

Result<std::string> CompilerPool::Preprocess(const CompileInput& input,
                                             const CompileOptions& options) {
  const std::string request = EncodeRequest(kOpPreprocess, input, options);
  const uint64_t key = Hash64(request.substr(1));
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = known_faults_.find(key);
    if (it != known_faults_.end()) return Error{it->second.message};
  }
  Reply reply = Call(request, LanguageOf(input, options));
  if (reply.fault != CompileFault::kNone) {
    // Compiling preprocesses the same text the same way: remember the fault so
    // that the Compile() of this input reports it without running into it.
    const std::string message = "preprocessing this file " + reply.message;
    std::lock_guard<std::mutex> lock(mutex_);
    known_faults_[key] = {reply.fault, message};
    return Error{message};
  }
  if (reply.body.empty()) return Error{reply.message};
  Reader r(reply.body);
  const uint8_t tag = r.U8();
  std::string text = r.Str();
  if (!r.done()) return Error{"the compile worker sent a malformed reply"};
  if (tag == kTagPreprocessed) return text;
  if (tag == kTagPreprocessError) return Error{text};
  return Error{"internal error in the compiler: " + text};
}

}  // namespace tierlint
