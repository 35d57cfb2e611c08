// One fixture per rule in tests/rules/<rule-id>.frag (or .vert), with inline
// expectations that this one runner reads (clang-tidy's CHECK-MESSAGES, Tint's
// expectation comments):
//
//   // expect: RULE-ID[, RULE-ID...] [@+N | @-N]
//       a finding of each rule on the line N below (default @+1: the next line)
//   // expect-models: id1,id2
//       those models must be among the findings' models of the next expect line
//   // expect-not-models: id1,id2
//       those models must not be among them
//   // expect-none: RULE-ID[, RULE-ID...]
//       the rule reports nothing in this file
//   // expect-severity: error|warning|note
//       the findings of the next expect line have this severity
//   // expect-message: TEXT / expect-not-message: TEXT
//       their message contains / does not contain TEXT
//
// A rule may have several fixtures: tests/rules/<rule-id>.frag and
// tests/rules/<rule-id>.<case>.frag (a whole-shader finding is one per file, so
// a case it must not fire on needs a file of its own).
// The file is linted like `tierlint lint FILE` with every GPU model. For every
// rule an expect mentions, the (rule, line) pairs reported in the file must be
// exactly the expected ones; other rules may report anything.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "driver/run.h"
#include "rules/rule.h"
#include "test_util.h"

namespace tierlint {
namespace {

namespace fs = std::filesystem;

fs::path FixtureDir() { return fs::path(testing::SourceDir()) / "tests" / "rules"; }

std::vector<std::string> FixtureFiles() {
  std::vector<std::string> files;
  if (!fs::is_directory(FixtureDir())) return files;
  for (const auto& entry : fs::directory_iterator(FixtureDir())) {
    const std::string ext = entry.path().extension().string();
    if (entry.is_regular_file() && (ext == ".frag" || ext == ".vert"))
      files.push_back(entry.path().filename().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<std::string> SplitList(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    item.erase(0, item.find_first_not_of(" \t"));
    item.erase(item.find_last_not_of(" \t\r") + 1);
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

struct Expectation {
  std::string rule;
  int line = 0;          // where the finding must be
  int comment_line = 0;  // where the expect comment is
  std::vector<std::string> models, not_models;
  std::string severity, message, not_message;
};

struct Fixture {
  std::vector<Expectation> expected;
  std::set<std::string> none;   // expect-none rules
  std::set<std::string> rules;  // every rule an expect mentions
  std::vector<std::string> errors;
};

Fixture ParseFixture(const std::string& source) {
  static const std::regex kExpect(R"(//\s*expect:\s*([a-z0-9,\s-]+?)\s*(@([+-]\d+))?\s*$)");
  static const std::regex kModels(R"(//\s*expect-(not-)?models:\s*(.*)$)");
  static const std::regex kNone(R"(//\s*expect-none:\s*(.*)$)");
  static const std::regex kSeverity(R"(//\s*expect-severity:\s*(error|warning|note)\s*$)");
  static const std::regex kMessage(R"(//\s*expect-(not-)?message:\s*(.*?)\s*$)");
  Fixture fixture;
  std::vector<std::string> models, not_models;
  std::string severity, message, not_message;
  std::istringstream in(source);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    std::smatch m;
    if (std::regex_search(line, m, kModels)) {
      (m[1].matched ? not_models : models) = SplitList(m[2].str());
    } else if (std::regex_search(line, m, kSeverity)) {
      severity = m[1].str();
    } else if (std::regex_search(line, m, kMessage)) {
      (m[1].matched ? not_message : message) = m[2].str();
    } else if (std::regex_search(line, m, kNone)) {
      for (const std::string& rule : SplitList(m[1].str())) {
        fixture.none.insert(rule);
        fixture.rules.insert(rule);
      }
    } else if (std::regex_search(line, m, kExpect)) {
      const int offset = m[3].matched ? std::stoi(m[3].str()) : 1;
      for (const std::string& rule : SplitList(m[1].str())) {
        Expectation e;
        e.rule = rule;
        e.line = number + offset;
        e.comment_line = number;
        e.models = models;
        e.not_models = not_models;
        e.severity = severity;
        e.message = message;
        e.not_message = not_message;
        fixture.expected.push_back(e);
        fixture.rules.insert(rule);
      }
      models.clear();
      not_models.clear();
      severity.clear();
      message.clear();
      not_message.clear();
    } else if (line.find("expect") != std::string::npos &&
               std::regex_search(line, std::regex(R"(//\s*expect)"))) {
      fixture.errors.push_back("line " + std::to_string(number) +
                               ": unreadable expectation: " + line);
    }
  }
  for (const std::string& rule : fixture.rules)
    if (!FindRule(rule)) fixture.errors.push_back("unknown rule '" + rule + "'");
  return fixture;
}

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class RuleFixtureTest : public ::testing::TestWithParam<std::string> {};

TEST_P(RuleFixtureTest, FindingsMatchExpectations) {
  const fs::path path = FixtureDir() / GetParam();
  const Fixture fixture = ParseFixture(ReadFile(path));
  for (const std::string& error : fixture.errors) ADD_FAILURE() << GetParam() << ": " << error;
  ASSERT_FALSE(fixture.rules.empty()) << GetParam() << " has no expectations";

  Result<ModelSet> models = LoadModels();
  ASSERT_TRUE(models.ok()) << models.error();
  Result<std::vector<const GpuModel*>> selected = SelectModels(*models, {}, std::nullopt);
  ASSERT_TRUE(selected.ok()) << selected.error();
  RunOptions options;
  options.paths = {path.string()};
  options.lint = true;
  options.config = LintConfig{};  // built-in defaults, whatever .tierlint.json is above
  const RunResult result = tierlint::Run(options, *models, *selected);
  std::string diagnostics;
  for (const Diagnostic& d : result.diagnostics) diagnostics += FormatDiagnostic(d) + "\n";
  ASSERT_FALSE(result.bad_input) << GetParam() << " does not compile:\n" << diagnostics;
  ASSERT_TRUE(result.report.contains("findings")) << result.report.dump(2);

  // (rule, line) -> models, for findings in the fixture itself.
  std::map<std::pair<std::string, int>, std::set<std::string>> actual;
  std::map<std::pair<std::string, int>, std::string> messages;
  std::map<std::pair<std::string, int>, std::set<std::string>> severities;
  for (const Json& f : result.report.at("findings")) {
    const std::string rule = f.at("rule").get<std::string>();
    if (!fixture.rules.count(rule)) continue;
    if (fs::path(f.at("file").get<std::string>()).filename() != path.filename()) continue;
    const std::pair<std::string, int> key{rule, f.at("line").get<int>()};
    std::set<std::string>& listed = actual[key];  // model-independent findings list none
    for (const Json& m : f.at("models")) listed.insert(m.get<std::string>());
    messages[key] = f.at("message").get<std::string>();
    severities[key].insert(f.at("severity").get<std::string>());
  }

  std::set<std::pair<std::string, int>> expected;
  for (const Expectation& e : fixture.expected) {
    const std::pair<std::string, int> key{e.rule, e.line};
    expected.insert(key);
    auto it = actual.find(key);
    if (it == actual.end()) {
      ADD_FAILURE() << GetParam() << ":" << e.line << ": expected a finding of " << e.rule
                    << " (expect on line " << e.comment_line << "), none reported";
      continue;
    }
    for (const std::string& m : e.models)
      EXPECT_TRUE(it->second.count(m))
          << GetParam() << ":" << e.line << ": " << e.rule << " should list model " << m;
    for (const std::string& m : e.not_models)
      EXPECT_FALSE(it->second.count(m))
          << GetParam() << ":" << e.line << ": " << e.rule << " should not list model " << m;
    if (!e.severity.empty())
      EXPECT_EQ(severities[key], std::set<std::string>{e.severity})
          << GetParam() << ":" << e.line << ": " << e.rule << " should be a " << e.severity;
    if (!e.message.empty())
      EXPECT_NE(messages[key].find(e.message), std::string::npos)
          << GetParam() << ":" << e.line << ": " << e.rule << " message '" << messages[key]
          << "' should contain '" << e.message << "'";
    if (!e.not_message.empty())
      EXPECT_EQ(messages[key].find(e.not_message), std::string::npos)
          << GetParam() << ":" << e.line << ": " << e.rule << " message '" << messages[key]
          << "' should not contain '" << e.not_message << "'";
  }
  for (const auto& [key, models_listed] : actual) {
    if (expected.count(key)) continue;
    std::string listed;
    for (const std::string& m : models_listed) listed += (listed.empty() ? "" : ",") + m;
    ADD_FAILURE() << GetParam() << ":" << key.second << ": unexpected finding of " << key.first
                  << " (" << messages[key] << ") on " << listed;
  }
}

INSTANTIATE_TEST_SUITE_P(RuleFixtures, RuleFixtureTest, ::testing::ValuesIn(FixtureFiles()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name = info.param;
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(RuleFixtureTest);

// Every registered rule has a fixture that expects a finding of it, and every
// fixture is named after a registered rule.
TEST(RuleFixtures, EveryRuleHasAFixture) {
  const std::vector<std::string> files = FixtureFiles();
  std::set<std::string> stems;
  for (const std::string& file : files) {
    std::string stem = fs::path(file).stem().string();
    stem = stem.substr(0, stem.find('.'));  // <rule-id>.<case>.frag
    stems.insert(stem);
    EXPECT_NE(FindRule(stem), nullptr) << "tests/rules/" << file << " names no registered rule";
  }
  for (const Rule& rule : AllRules()) {
    if (!stems.count(rule.info.id)) {
      ADD_FAILURE() << "rule " << rule.info.id << " has no fixture tests/rules/" << rule.info.id
                    << ".frag (or .vert)";
      continue;
    }
    for (const std::string& ext : {".frag", ".vert"}) {
      const fs::path path = FixtureDir() / (rule.info.id + ext);
      if (!fs::exists(path)) continue;
      const Fixture fixture = ParseFixture(ReadFile(path));
      EXPECT_TRUE(std::any_of(fixture.expected.begin(), fixture.expected.end(),
                              [&](const Expectation& e) { return e.rule == rule.info.id; }))
          << path << " expects no finding of its own rule";
    }
  }
}

// The registry is sorted by id, ids are kebab-case, and every rule has its docs.
TEST(RuleRegistry, SortedKebabCaseAndDocumented) {
  static const std::regex kKebab("[a-z0-9]+(-[a-z0-9]+)*");
  const std::vector<Rule>& rules = AllRules();
  for (size_t i = 0; i < rules.size(); ++i) {
    const RuleInfo& info = rules[i].info;
    EXPECT_TRUE(std::regex_match(info.id, kKebab)) << info.id;
    if (i > 0) EXPECT_LT(rules[i - 1].info.id, info.id) << "registry.cpp is not sorted";
    for (const std::string* field : {&info.summary, &info.what_it_flags, &info.why, &info.example,
                                     &info.instead, &info.models_affected})
      EXPECT_FALSE(field->empty()) << info.id << " lacks a docs field";
    for (const RuleOption& option : info.options) EXPECT_FALSE(option.description.empty());
  }
}

// An input error (compile-error) is documented like a rule but is no lint
// rule: a config or suppression naming it must not find a rule to turn off.
TEST(RuleRegistry, InputErrorsAreDocumentedAndNoLintRule) {
  static const std::regex kKebab("[a-z0-9]+(-[a-z0-9]+)*");
  const std::vector<RuleInfo>& infos = InputErrorRules();
  ASSERT_FALSE(infos.empty());
  for (size_t i = 0; i < infos.size(); ++i) {
    const RuleInfo& info = infos[i];
    EXPECT_TRUE(std::regex_match(info.id, kKebab)) << info.id;
    if (i > 0) EXPECT_LT(infos[i - 1].id, info.id) << "InputErrorRules() is not sorted";
    EXPECT_EQ(FindRule(info.id), nullptr) << info.id << " is also a lint rule";
    EXPECT_EQ(FindInputErrorRule(info.id), &info);
    EXPECT_EQ(info.default_severity, Severity::kError) << info.id;
    for (const std::string* field : {&info.summary, &info.what_it_flags, &info.why, &info.example,
                                     &info.instead, &info.models_affected})
      EXPECT_FALSE(field->empty()) << info.id << " lacks a docs field";
  }
}

}  // namespace
}  // namespace tierlint
