// The isolated compiler (frontend/isolated_compiler.h), include cycles, and the
// SPIR-V reader's bounds checks.
#include <signal.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <thread>

#include "frontend/isolated_compiler.h"
#include "ir/spirv_reader.h"
#include "test_util.h"

namespace tierlint {
namespace {

namespace fs = std::filesystem;

const char* kShader = R"(#version 310 es
precision mediump float;
layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 color;
uniform sampler2D tex;
void main() { color = pow(texture(tex, uv), vec4(2.2)); }
)";

std::unique_ptr<CompilerPool> MakePool(double timeout = 20, size_t workers = 2) {
  IsolationOptions options;
  options.max_workers = workers;
  options.timeout_seconds = timeout;
  auto pool = CompilerPool::Create(options);
  EXPECT_TRUE(pool.ok()) << (pool.ok() ? "" : pool.error());
  return pool ? std::move(pool.value()) : nullptr;
}

// Fault injection is read by workers when they start: set it, then make the pool.
struct ScopedFaults {
  explicit ScopedFaults(const char* spec) { setenv("TIERLINT_FAULT_INJECT", spec, 1); }
  ~ScopedFaults() { unsetenv("TIERLINT_FAULT_INJECT"); }
};

std::string Messages(const std::vector<Diagnostic>& diagnostics) {
  std::string out;
  for (const Diagnostic& d : diagnostics) out += FormatDiagnostic(d) + "\n";
  return out;
}

TEST(IsolatedCompiler, GivesWhatTheInProcessCompilerGives) {
  auto pool = MakePool();
  ASSERT_TRUE(pool);
  const std::string brdf = testing::SourceDir() + "/shaders/brdf/proposed.frag";
  std::ifstream in(brdf);
  const std::string brdf_text((std::istreambuf_iterator<char>(in)),
                              std::istreambuf_iterator<char>());
  const std::vector<CompileInput> inputs = {
      {"a.frag", kShader, Stage::kFragment, SourceKind::kGlsl},
      {"broken.frag", "#version 310 es\nvoid main() { x = 1.0; }\n", Stage::kFragment,
       SourceKind::kGlsl},
      {brdf, brdf_text, Stage::kFragment, SourceKind::kGlsl},
  };
  for (const CompileInput& input : inputs) {
    CompileOptions local;
    local.defines.push_back({"UNUSED", "1"});
    CompileOptions isolated = local;
    isolated.isolation = pool.get();
    const CompiledShader a = Compile(input, local);
    const CompiledShader b = Compile(input, isolated);
    EXPECT_EQ(a.ok, b.ok) << input.path;
    EXPECT_EQ(b.fault, CompileFault::kNone);
    EXPECT_EQ(a.spirv, b.spirv) << input.path;
    EXPECT_EQ(Messages(a.diagnostics), Messages(b.diagnostics)) << input.path;
    EXPECT_EQ(a.language.name, b.language.name);
    EXPECT_EQ(a.language.version, b.language.version);
    EXPECT_EQ(a.language.lifted, b.language.lifted);
    EXPECT_EQ(a.language.extensions, b.language.extensions);
    EXPECT_EQ(a.included_files, b.included_files);
    auto pa = Preprocess(input, local);
    auto pb = Preprocess(input, isolated);
    ASSERT_EQ(pa.ok(), pb.ok());
    if (pa) EXPECT_EQ(*pa, *pb);
  }
  // SPIR-V bytes go through the worker too (spirv-val and spirv-opt run there).
  const CompiledShader compiled = Compile(inputs[0], {});
  std::string bytes(reinterpret_cast<const char*>(compiled.spirv.data()),
                    compiled.spirv.size() * 4);
  CompileOptions isolated;
  isolated.isolation = pool.get();
  EXPECT_TRUE(Compile({"a.spv", bytes, Stage::kFragment, SourceKind::kSpirv}, isolated).ok);
  EXPECT_FALSE(
      Compile({"b.spv", bytes.substr(0, 40), Stage::kFragment, SourceKind::kSpirv}, isolated).ok);
}

TEST(IsolatedCompiler, IsSafeToCallFromManyThreads) {
  auto pool = MakePool(20, 2);
  ASSERT_TRUE(pool);
  const CompiledShader expected = Compile({"a.frag", kShader, Stage::kFragment}, {});
  std::atomic<int> good{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&] {
      CompileOptions options;
      options.isolation = pool.get();
      for (int i = 0; i < 6; ++i) {
        CompiledShader c = Compile({"a.frag", kShader, Stage::kFragment}, options);
        if (c.ok && c.spirv == expected.spirv) ++good;
      }
    });
  }
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(good.load(), 24);
  EXPECT_LE(pool->stats().workers_started, 2u);
}

TEST(IsolatedCompiler, BuiltInTablesAreChosenAsTheCompileWillNeedThem) {
  const auto keys = [](const std::string& source) {
    return BuiltInTablesFor({"x.frag", source, Stage::kFragment, SourceKind::kGlsl}, {});
  };
  using Key = std::vector<BuiltInTablesKey>;
  const auto key = [](int version, bool es, uint8_t client) {
    return Key{BuiltInTablesKey{version, es, client}};
  };
  // Vulkan GLSL, and OpenGL GLSL that Vulkan accepts too: one client for both.
  EXPECT_EQ(keys("#version 450\nlayout(push_constant) uniform P { vec4 c; } p;\nvoid main() {}\n"),
            key(450, false, 2));
  EXPECT_EQ(keys("#version 450\nlayout(location = 0) out vec4 o;\nvoid main() { o = vec4(1); }\n"),
            key(450, false, 2));
  // What only OpenGL takes: a loose uniform, gl_VertexID.
  EXPECT_EQ(keys("#version 450\nuniform highp vec4 tint;\nvoid main() {}\n"), key(450, false, 1));
  EXPECT_EQ(keys("#version 330\nvoid main() { float f = float(gl_VertexID); }\n"),
            key(330, false, 1));
  // A lifted language: its own check, then the lifted compile for OpenGL.
  const Key es100 = keys("precision mediump float;\nvoid main() { gl_FragColor = vec4(1.0); }\n");
  EXPECT_EQ(es100, (Key{{100, true, 0}, {310, true, 1}}));
  // A version glslang does not know is left to the compile to refuse.
  EXPECT_TRUE(keys("#version 999\nvoid main() {}\n").empty());
  EXPECT_TRUE(BuiltInTablesFor({"x.hlsl", "float4 main() : SV_Target { return 1; }",
                                Stage::kFragment, SourceKind::kHlsl},
                               {})
                  .empty());
}

TEST(IsolatedCompiler, WorkersForkedAfterAWarmUpGiveTheSameCode) {
  auto pool = MakePool(20, 2);
  ASSERT_TRUE(pool);
  const CompileInput vulkan{"v.frag",
                            "#version 450\nlayout(location = 0) out vec4 o;\n"
                            "layout(set = 0, binding = 0) uniform sampler2D t;\n"
                            "void main() { o = sqrt(texture(t, vec2(0.5))); }\n",
                            Stage::kFragment, SourceKind::kGlsl};
  const CompileInput es{"a.frag", kShader, Stage::kFragment, SourceKind::kGlsl};
  // Keys no shader would give (a tampered request) are skipped, not fatal.
  const CompilerPool::Language bogus = {{999, false, 2}, {450, false, 7}};
  EXPECT_EQ(pool->WarmUp({BuiltInTablesFor(vulkan, {}), BuiltInTablesFor(es, {}), bogus}), 3u);
  EXPECT_EQ(pool->stats().language_spawners, 3u);
  CompileOptions isolated;
  isolated.isolation = pool.get();
  for (const CompileInput& input : {vulkan, es}) {
    const CompiledShader local = Compile(input, {});
    const CompiledShader warmed = Compile(input, isolated);
    ASSERT_TRUE(local.ok) << Messages(local.diagnostics);
    EXPECT_TRUE(warmed.ok) << Messages(warmed.diagnostics);
    EXPECT_EQ(local.spirv, warmed.spirv) << input.path;
  }
  // A language already started is not started again.
  EXPECT_EQ(pool->WarmUp({BuiltInTablesFor(es, {}), {}}), 1u);
  EXPECT_EQ(pool->stats().language_spawners, 3u);
}

TEST(IsolatedCompiler, EachLanguageCompilesOnAWorkerForkedWithItsTables) {
  auto pool = MakePool(20, 1);
  ASSERT_TRUE(pool);
  const CompileInput vulkan{"v.frag",
                            "#version 450\nlayout(location = 0) out vec4 o;\n"
                            "void main() { o = vec4(0.5); }\n",
                            Stage::kFragment, SourceKind::kGlsl};
  const CompileInput es{"a.frag", kShader, Stage::kFragment, SourceKind::kGlsl};
  const CompileInput desktop{"d.frag",
                             "#version 330\nout vec4 o;\nvoid main() { o = vec4(1.0); }\n",
                             Stage::kFragment, SourceKind::kGlsl};
  ASSERT_EQ(pool->WarmUp({BuiltInTablesFor(vulkan, {}), BuiltInTablesFor(es, {})}), 2u);
  CompileOptions isolated;
  isolated.isolation = pool.get();
  // One worker at most: a run of one language keeps it, a change of language
  // replaces it with one from that language's spawner.
  for (const CompileInput* input : {&vulkan, &vulkan, &es, &es, &vulkan}) {
    const CompiledShader compiled = Compile(*input, isolated);
    EXPECT_TRUE(compiled.ok) << Messages(compiled.diagnostics);
    EXPECT_EQ(compiled.spirv, Compile(*input, {}).spirv) << input->path;
  }
  EXPECT_EQ(pool->stats().workers_started, 3u);
  // A language without a spawner takes whichever worker is idle.
  EXPECT_TRUE(Compile(desktop, isolated).ok);
  EXPECT_EQ(pool->stats().workers_started, 3u);
}

// The processes this thread is the parent of, as Linux lists them (empty
// when the kernel does not).
std::set<int> ChildrenOfThisThread() {
  std::ifstream in("/proc/self/task/" + std::to_string(syscall(SYS_gettid)) + "/children");
  std::set<int> pids;
  for (int pid; in >> pid;) pids.insert(pid);
  return pids;
}

TEST(IsolatedCompiler, InputsOfALanguageWhoseSpawnerDiedStillCompile) {
  auto pool = MakePool(20, 1);
  ASSERT_TRUE(pool);
  // The pool's first spawner is a child already; the language spawners are
  // adopted (they greet only once they are), so they are the new ones.
  const std::set<int> before = ChildrenOfThisThread();
  if (before.empty()) GTEST_SKIP() << "the kernel does not list a thread's children";
  const CompileInput es{"a.frag", kShader, Stage::kFragment, SourceKind::kGlsl};
  ASSERT_EQ(pool->WarmUp({BuiltInTablesFor(es, {})}), 1u);
  std::vector<int> started;
  for (int pid : ChildrenOfThisThread())
    if (!before.count(pid)) started.push_back(pid);
  ASSERT_EQ(started.size(), 1u);
  ASSERT_EQ(kill(started[0], SIGKILL), 0);
  CompileOptions isolated;
  isolated.isolation = pool.get();
  const CompiledShader compiled = Compile(es, isolated);
  EXPECT_TRUE(compiled.ok) << Messages(compiled.diagnostics);
  EXPECT_EQ(compiled.spirv, Compile(es, {}).spirv);
  EXPECT_EQ(pool->stats().workers_started, 1u);
}

TEST(IsolatedCompiler, CrashesAndHangsCostOneInput) {
  ScopedFaults faults("crash:crash_me,hang:hang_me");
  auto pool = MakePool(1.0, 1);
  ASSERT_TRUE(pool);
  // Workers forked with glslang's tables built: a replacement's first compile
  // then fits the 1 s limit on a loaded machine too (a worker that builds
  // them itself can take longer than that there, which is not the input's
  // fault).
  ASSERT_EQ(pool->WarmUp({BuiltInTablesFor(
                {"fine.frag", kShader, Stage::kFragment, SourceKind::kGlsl}, {})}),
            1u);
  CompileOptions options;
  options.isolation = pool.get();

  CompiledShader crashed = Compile({"crash_me.frag", kShader, Stage::kFragment}, options);
  EXPECT_FALSE(crashed.ok);
  EXPECT_EQ(crashed.fault, CompileFault::kCrashed);
  ASSERT_EQ(crashed.diagnostics.size(), 1u);
  EXPECT_EQ(crashed.diagnostics[0].location.file, "crash_me.frag");
  EXPECT_NE(crashed.diagnostics[0].message.find("SIGSEGV"), std::string::npos);

  // The worker was replaced: the next input compiles.
  EXPECT_TRUE(Compile({"fine.frag", kShader, Stage::kFragment}, options).ok);

  const auto start = std::chrono::steady_clock::now();
  CompiledShader hung = Compile({"hang_me.frag", kShader, Stage::kFragment}, options);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(hung.fault, CompileFault::kTimeout);
  EXPECT_GE(seconds, 0.9);
  EXPECT_LT(seconds, 5.0);
  ASSERT_EQ(hung.diagnostics.size(), 1u);
  EXPECT_NE(hung.diagnostics[0].message.find("--timeout"), std::string::npos);

  // A preprocessing fault is remembered: the compile of the same input does not
  // run into it again.
  auto text = Preprocess({"crash_me_too.frag", kShader, Stage::kFragment}, options);
  EXPECT_FALSE(text.ok());
  const size_t crashes = pool->stats().crashes;
  CompiledShader again = Compile({"crash_me_too.frag", kShader, Stage::kFragment}, options);
  EXPECT_EQ(again.fault, CompileFault::kCrashed);
  EXPECT_EQ(pool->stats().crashes, crashes);

  EXPECT_TRUE(Compile({"fine.frag", kShader, Stage::kFragment}, options).ok);
  EXPECT_EQ(pool->stats().timeouts, 1u);
}

TEST(IsolatedCompiler, AnalyzeSourceReportsTheFaultAsTheInputStatus) {
  ScopedFaults faults("crash:crash_me,hang:hang_me");
  auto pool = MakePool(0.5, 1);
  ASSERT_TRUE(pool);
  // The workers that replace the crashed and the hung one are forked with
  // glslang's tables built: ok.frag's compile then fits the 0.5 s limit on a
  // loaded machine too (building them takes about that long under ASan).
  ASSERT_EQ(pool->WarmUp(
                {BuiltInTablesFor({"ok.frag", kShader, Stage::kFragment, SourceKind::kGlsl}, {})}),
            1u);
  CompileOptions options;
  options.isolation = pool.get();
  EXPECT_EQ(
      AnalyzeSource("crash_me.frag", kShader, Stage::kFragment, SourceKind::kGlsl, options).status,
      InputStatus::kCrashed);
  EXPECT_EQ(
      AnalyzeSource("hang_me.frag", kShader, Stage::kFragment, SourceKind::kGlsl, options).status,
      InputStatus::kTimeout);
  EXPECT_EQ(AnalyzeSource("ok.frag", kShader, Stage::kFragment, SourceKind::kGlsl, options).status,
            InputStatus::kOk);
  EXPECT_STREQ(InputStatusName(InputStatus::kCrashed), "crashed");
  EXPECT_STREQ(InputStatusName(InputStatus::kTimeout), "timeout");
}

class IncludeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("tierlint_include_cycles_" +
            std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  AnalyzedInput AnalyzeFile(const std::string& path) {
    std::ifstream in(path);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return AnalyzeSource(path, text, Stage::kFragment, SourceKind::kGlsl, {});
  }
  fs::path dir_;
};

constexpr const char* kMain =
    "#version 450\n#extension GL_GOOGLE_include_directive : require\n#include \"a.glsl\"\n"
    "layout(location = 0) out vec4 o;\nvoid main() { o = vec4(fa() + fb()); }\n";

TEST_F(IncludeTest, ACycleIsReportedAsOneNamingTheFiles) {
  Write("a.glsl", "#include \"b.glsl\"\nfloat fa() { return 1.0; }\n");
  Write("b.glsl", "#include \"a.glsl\"\nfloat fb() { return 2.0; }\n");
  AnalyzedInput input = AnalyzeFile(Write("main.frag", kMain));
  EXPECT_EQ(input.status, InputStatus::kError);
  const std::string messages = Messages(input.diagnostics);
  EXPECT_NE(messages.find("#include cycle: "), std::string::npos) << messages;
  EXPECT_NE(messages.find("a.glsl -> "), std::string::npos) << messages;
  EXPECT_NE(messages.find("b.glsl -> "), std::string::npos) << messages;
}

TEST_F(IncludeTest, AFileIncludingItsIncluderWithVersionIsACycleAtOnce) {
  Write("a.glsl",
        "#include \"main.frag\"\nfloat fa() { return 1.0; }\nfloat fb() { return 1.0; }\n");
  AnalyzedInput input = AnalyzeFile(Write("main.frag", kMain));
  ASSERT_FALSE(input.diagnostics.empty());
  EXPECT_EQ(input.diagnostics[0].message.rfind("#include cycle: ", 0), 0u)
      << Messages(input.diagnostics);
}

TEST_F(IncludeTest, GuardedMutualIncludesAndRepeatedIncludesAreNoCycle) {
  Write(
      "a.glsl",
      "#ifndef A_GLSL\n#define A_GLSL\n#include \"b.glsl\"\nfloat fa() { return 1.0; }\n#endif\n");
  Write("b.glsl",
        "#ifndef B_GLSL\n#define B_GLSL\n#include \"a.glsl\"\n#include \"c.glsl\"\n#include "
        "\"c.glsl\"\nfloat fb() { return 2.0; }\n#endif\n");
  Write("c.glsl", "// nothing but a comment, included twice\n");
  AnalyzedInput input = AnalyzeFile(Write("main.frag", kMain));
  EXPECT_EQ(input.status, InputStatus::kOk) << Messages(input.diagnostics);
}

TEST_F(IncludeTest, AMissingFileIsNamed) {
  Write("a.glsl", "#include \"nowhere.glsl\"\n");
  AnalyzedInput input = AnalyzeFile(Write("main.frag", kMain));
  const std::string messages = Messages(input.diagnostics);
  EXPECT_NE(messages.find("cannot find the included file 'nowhere.glsl'"), std::string::npos)
      << messages;
  EXPECT_NE(messages.find("a.glsl:1:"), std::string::npos) << messages;
}

// Every prefix and thousands of random word changes of a real module: ReadSpirv
// either reads it or says why, and never reads outside the buffer (ASan checks).
TEST(SpirvReader, NeverReadsOutOfBounds) {
  CompileOptions options;
  options.optimize = false;
  const CompiledShader compiled = Compile({"a.frag", kShader, Stage::kFragment}, options);
  ASSERT_TRUE(compiled.ok);
  const std::vector<uint32_t>& words = compiled.spirv;
  for (size_t size = 0; size <= words.size(); ++size) {
    std::vector<uint32_t> prefix(words.begin(),  // exact-size buffer
                                 words.begin() + static_cast<std::ptrdiff_t>(size));
    (void)ir::ReadSpirv(prefix);
  }
  std::mt19937 random(1234);
  for (int round = 0; round < 4000; ++round) {
    std::vector<uint32_t> mutated = words;
    const int changes = 1 + round % 4;
    for (int c = 0; c < changes && mutated.size() > 5; ++c) {
      const size_t at = 5 + random() % (mutated.size() - 5);
      switch (random() % 4) {
        case 0:
          mutated[at] = random();
          break;
        case 1:
          mutated[at] = (mutated[at] & 0xffffu) | ((random() % 0x10000u) << 16);  // word count
          break;
        case 2:
          mutated[at] ^= 1u << (random() % 32);
          break;
        default:
          mutated.resize(at);
      }
    }
    auto module = ir::ReadSpirv(mutated);
    if (module) (void)module->entry_points.size();
  }
}

}  // namespace
}  // namespace tierlint
