// Replays tests/data/fuzz-regressions/{source,spirv,config}/* through the fuzz
// targets' own entry points (fuzz/*.cpp, built here without libFuzzer), so a
// crash the fuzzers once found stays fixed in every build, ASan's included.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

// The fuzz targets' own sources, renamed so the three entry points coexist:
// the test replays the inputs through exactly the code the fuzzers run.
#define LLVMFuzzerInitialize SourceFuzzerInitialize
#define LLVMFuzzerTestOneInput SourceFuzzerTestOneInput
#include "fuzz/source_fuzzer.cpp"  // NOLINT(bugprone-suspicious-include)
#undef LLVMFuzzerInitialize
#undef LLVMFuzzerTestOneInput
#define LLVMFuzzerInitialize SpirvFuzzerInitialize
#define LLVMFuzzerTestOneInput SpirvFuzzerTestOneInput
#include "fuzz/spirv_fuzzer.cpp"  // NOLINT(bugprone-suspicious-include)
#undef LLVMFuzzerInitialize
#undef LLVMFuzzerTestOneInput
#define LLVMFuzzerTestOneInput ConfigFuzzerTestOneInput
#include "fuzz/config_fuzzer.cpp"  // NOLINT(bugprone-suspicious-include)
#undef LLVMFuzzerTestOneInput

namespace tierlint {
namespace {

namespace fs = std::filesystem;

struct RegressionInput {
  fs::path path;
  std::string bytes;
};

// The inputs in tests/data/fuzz-regressions/<kind>/ (README.md aside).
std::vector<RegressionInput> Inputs(const std::string& kind) {
  const fs::path dir = fs::path(TIERLINT_SOURCE_DIR) / "tests/data/fuzz-regressions" / kind;
  std::vector<RegressionInput> inputs;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (!entry.is_regular_file() || entry.path().filename() == "README.md") continue;
    std::ifstream in(entry.path(), std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    inputs.push_back({entry.path(), bytes.str()});
  }
  return inputs;
}

// Runs every input of `kind` through `target`; each folder must hold inputs,
// so that a folder missing from the checkout (or renamed) fails the test
// instead of letting it pass over nothing.
void Replay(const std::string& kind, int (*target)(const uint8_t*, size_t)) {
  static const bool initialized = (SourceFuzzerInitialize(nullptr, nullptr), true);
  (void)initialized;
  const std::vector<RegressionInput> inputs = Inputs(kind);
  EXPECT_FALSE(inputs.empty()) << "no inputs in tests/data/fuzz-regressions/" << kind;
  for (const RegressionInput& input : inputs) {
    SCOPED_TRACE(input.path.string());
    EXPECT_EQ(target(reinterpret_cast<const uint8_t*>(input.bytes.data()), input.bytes.size()), 0);
  }
}

TEST(FuzzRegressions, SourceInputs) { Replay("source", SourceFuzzerTestOneInput); }
TEST(FuzzRegressions, SpirvInputs) { Replay("spirv", SpirvFuzzerTestOneInput); }
TEST(FuzzRegressions, ConfigInputs) { Replay("config", ConfigFuzzerTestOneInput); }

// The config inputs are all malformed as a .tierlint.json (malformed JSON,
// wrong types, out-of-range numbers, invalid UTF-8, nesting a parser may
// recurse on): besides not crashing, the parser rejects each with an error
// value that names the file.
TEST(FuzzRegressions, ConfigInputsAreRejected) {
  const std::vector<RegressionInput> inputs = Inputs("config");
  EXPECT_FALSE(inputs.empty());
  for (const RegressionInput& input : inputs) {
    const Result<LintConfig> config = ParseConfig(input.bytes, "regression/.tierlint.json");
    if (config.ok()) {
      ADD_FAILURE() << input.path << " is accepted as a .tierlint.json";
      continue;
    }
    EXPECT_NE(config.error().find("regression/.tierlint.json"), std::string::npos)
        << input.path << ": " << config.error();
  }
}

}  // namespace
}  // namespace tierlint
