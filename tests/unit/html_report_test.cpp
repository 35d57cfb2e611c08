// The HTML report (reports/html_report.h) of the bundled shaders, checked
// through the data block it embeds: every shader, model and finding is there,
// the heat map's per-line cycles add up to the JSON's totals, keyword deltas
// are the paired differences, and the page is deterministic and script-safe.
#include "reports/html_report.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "core/paths.h"
#include "driver/run.h"
#include "test_util.h"

namespace tierlint {
namespace {

namespace fs = std::filesystem;

// The report's paths are absolute (the repository is not the working
// directory of the test): the repository is the source root.
HtmlOptions SourceRootOptions() {
  HtmlOptions options;
  options.source_root = testing::SourceDir();
  return options;
}

class HtmlReportTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    auto models = LoadModels();
    ASSERT_TRUE(models) << models.error();
    static ModelSet model_set = std::move(models.value());
    models_ = &model_set;
    auto selected = SelectModels(model_set, {}, std::nullopt);
    ASSERT_TRUE(selected) << selected.error();
    RunOptions options;
    options.paths = {testing::SourceDir() + "/shaders"};
    options.lint = true;
    options.jobs = 2;
    report_ = new Json(tierlint::Run(options, model_set, *selected).report);
    html_ = new std::string(RenderHtml(*report_, SourceRootOptions()));
    data_ = new Json(ExtractHtmlData(*html_));
  }
  static void TearDownTestSuite() {
    delete report_;
    delete html_;
    delete data_;
  }
  static const Json& report() { return *report_; }
  static const ModelSet& Models() { return *models_; }
  static const std::string& html() { return *html_; }
  static const Json& data() { return *data_; }
  static std::string FilePath(const Json& index) {
    return data()["files"][index.get<size_t>()]["path"].get<std::string>();
  }

  static Json* report_;
  static const ModelSet* models_;
  static std::string* html_;
  static Json* data_;
};

Json* HtmlReportTest::report_ = nullptr;
const ModelSet* HtmlReportTest::models_ = nullptr;
std::string* HtmlReportTest::html_ = nullptr;
Json* HtmlReportTest::data_ = nullptr;

TEST_F(HtmlReportTest, IsOneSelfContainedPage) {
  ASSERT_FALSE(data().is_null()) << "no tierlint-data block";
  EXPECT_EQ(html().rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html().find("Content-Security-Policy"), std::string::npos);
  // Nothing is loaded from elsewhere.
  for (const char* external : {"<link", "src=\"http", "href=\"http", "@import", "url(http", "<img"})
    EXPECT_EQ(html().find(external), std::string::npos) << external;
  EXPECT_EQ(data()["schema"]["name"], "tierlint-html-data");
}

TEST_F(HtmlReportTest, HasEveryShaderModelAndFinding) {
  const Json& inputs = report()["inputs"];
  ASSERT_EQ(data()["inputs"].size(), inputs.size());
  std::set<std::string> files;
  for (size_t k = 0; k < inputs.size(); ++k) {
    const Json& in = data()["inputs"][k];
    EXPECT_EQ(FilePath(in["file"]), inputs[k]["file"].get<std::string>());
    EXPECT_EQ(in["variant"], inputs[k]["variant"]["name"]);
    files.insert(inputs[k]["file"].get<std::string>());
  }
  EXPECT_GE(files.size(), 15u);  // shaders/brdf, cube_lod, fp16
  // Every bundled source is on disk, so every input's text is embedded.
  for (const Json& file : data()["files"])
    if (files.count(file["path"].get<std::string>()))
      EXPECT_TRUE(file["source"].is_array()) << file["path"];

  ASSERT_EQ(data()["models"].size(), report()["models"].size());
  EXPECT_EQ(data()["models"].size(), testing::BundledModelIds().size());
  for (size_t m = 0; m < report()["models"].size(); ++m) {
    const std::string id = report()["models"][m]["id"].get<std::string>();
    EXPECT_EQ(data()["models"][m]["id"], id);
    for (const Json& in : data()["inputs"])
      if (in.contains("scores")) EXPECT_TRUE(in["scores"][m].is_object()) << id;
  }

  const Json& findings = report()["findings"];
  ASSERT_GT(findings.size(), 0u);
  ASSERT_EQ(data()["findings"].size(), findings.size());
  // In the report's order.
  for (size_t i = 0; i < findings.size(); ++i) {
    const Json& f = findings[i];
    const Json& shown = data()["findings"][i];
    EXPECT_EQ(shown["fingerprint"], f["fingerprint"]);
    EXPECT_EQ(shown["rule"], f["rule"]);
    EXPECT_EQ(shown["severity"], f["severity"]);
    EXPECT_EQ(shown["message"], f["message"]);
    EXPECT_EQ(FilePath(shown["file"]), f["file"].get<std::string>());
    EXPECT_EQ(shown["line"], f["line"]);
    EXPECT_EQ(shown["models"], f["models"]);
    EXPECT_EQ(shown["variants"], f["variants"]);
    EXPECT_EQ(shown["notes"], f["notes"]);
  }
}

TEST_F(HtmlReportTest, HeatMapLinesAddUpToTheTotals) {
  const Json& inputs = report()["inputs"];
  size_t checked = 0;
  for (size_t k = 0; k < inputs.size(); ++k) {
    if (!inputs[k].contains("gpus")) continue;
    const Json& in = data()["inputs"][k];
    const size_t lines = in["lines"].size();
    ASSERT_EQ(lines, inputs[k]["profile"]["lines"].size());
    // Each embedded number is rounded to 3 decimals.
    const double tolerance = 0.0005 * static_cast<double>(lines) + 1e-6;
    for (size_t m = 0; m < inputs[k]["gpus"].size(); ++m) {
      const Json& total = inputs[k]["gpus"][m]["cycles"]["total"];
      const Json& heat = in["scores"][m]["heat"];
      ASSERT_EQ(heat["alu"].size(), lines);
      ASSERT_EQ(heat["tex"].size(), lines);
      double alu = heat["unattributed"]["alu"].get<double>();
      double tex = heat["unattributed"]["tex"].get<double>();
      for (size_t i = 0; i < lines; ++i) {
        EXPECT_GE(heat["alu"][i].get<double>(), 0);
        alu += heat["alu"][i].get<double>();
        tex += heat["tex"][i].get<double>();
      }
      const std::string where = inputs[k]["file"].get<std::string>() + " [" +
                                inputs[k]["variant"]["name"].get<std::string>() + "] on " +
                                inputs[k]["gpus"][m]["id"].get<std::string>();
      EXPECT_NEAR(alu, total["alu"].get<double>(), tolerance) << where;
      EXPECT_NEAR(tex, total["tex"].get<double>(), tolerance) << where;
      // Every bundled shader has line information: what no line takes is the
      // model's per-shader issue slots and spill code (none on most models),
      // and every fetch is on a line.
      const GpuModel* model = Models().Find(inputs[k]["gpus"][m]["id"].get<std::string>());
      ASSERT_NE(model, nullptr);
      const StageModel& stage = model->stage(*ParseStage(inputs[k]["stage"].get<std::string>()));
      const Json& registers = inputs[k]["gpus"][m]["registers"];
      const double spilled =
          std::max(0.0, registers["peak"].get<double>() - registers["file"].get<double>());
      const double fixed = (stage.alu.per_shader_slots.value +
                            stage.registers.spill_slots_per_register.value * spilled) /
                           stage.alu.lanes_per_core.value;
      EXPECT_LE(heat["unattributed"]["alu"].get<double>(), fixed + 1e-3) << where;
      if (fixed == 0) EXPECT_NEAR(heat["unattributed"]["alu"].get<double>(), 0, 1e-9) << where;
      EXPECT_NEAR(heat["unattributed"]["tex"].get<double>(), 0, 1e-9) << where;
      ++checked;
    }
  }
  EXPECT_GE(checked, 24u * testing::BundledModelIds().size());
}

TEST_F(HtmlReportTest, HotterLinesHaveMoreOps) {
  // On one model, a line with twice the simple ops (and nothing else) gets
  // twice the ALU cycles: the share is proportional.
  const Json& in = data()["inputs"][0];
  const Json& heat = in["scores"][0]["heat"];  // adreno-2xx: vec4, weights = vector instructions
  ASSERT_EQ(data()["models"][0]["alu"], "vec4");
  const Json* unit = nullptr;
  double unit_cycles = 0;
  for (size_t i = 0; i < in["lines"].size(); ++i) {
    const Json& l = in["lines"][i];  // [file, line, simple, complex, vector, fp16, tex]
    if (l[3].get<double>() != 0 || l[4].get<double>() == 0) continue;
    const double per_instruction = heat["alu"][i].get<double>() / l[4].get<double>();
    if (!unit) {
      unit = &l;
      unit_cycles = per_instruction;
    }
    EXPECT_NEAR(per_instruction, unit_cycles, 0.002) << "line " << l[1];
  }
  EXPECT_NE(unit, nullptr);
}

TEST_F(HtmlReportTest, KeywordDeltasArePairedDifferences) {
  const Json& inputs = report()["inputs"];
  std::map<std::string, size_t> by_label;
  for (size_t k = 0; k < inputs.size(); ++k)
    by_label[inputs[k]["file"].get<std::string>() + "|" +
             inputs[k]["variant"]["name"].get<std::string>()] = k;
  // As the report spells them: relative to the working folder when they are
  // below it (ctest runs in build/tests, a developer may run the binary from
  // the source folder), absolute otherwise.
  const std::string baseline =
      ReportPath(testing::SourceDir() + "/shaders/brdf/baseline_normalized_blinn_phong.frag");
  const std::string cube = ReportPath(testing::SourceDir() + "/shaders/cube_lod/cube_lod.frag");
  bool saw_gamma = false, saw_cube = false;
  for (const Json& entry : data()["keyword_deltas"]) {
    const std::string file = FilePath(entry["file"]);
    for (const Json& kw : entry["keywords"]) {
      if (file == baseline && kw["keyword"] == "GAMMA_MODE") {
        saw_gamma = true;
        EXPECT_EQ(kw["method"], "paired");
        EXPECT_EQ(kw["pairs"], 1);
        ASSERT_TRUE(by_label.count(file + "|GAMMA_MODE") && by_label.count(file + "|"));
        const Json& with = inputs[by_label[file + "|GAMMA_MODE"]]["gpus"];
        const Json& without = inputs[by_label[file + "|"]]["gpus"];
        bool costs_more = false;  // the keyword adds a max and a sqrt: a delta to pair
        for (size_t m = 0; m < with.size(); ++m) {
          const double delta = kw["delta"][m].get<double>();
          EXPECT_NEAR(delta,
                      with[m]["cycles"]["longest"]["total"].get<double>() -
                          without[m]["cycles"]["longest"]["total"].get<double>(),
                      0.002);
          EXPECT_GE(delta, 0) << with[m]["id"];
          costs_more = costs_more || delta > 0;
        }
        EXPECT_TRUE(costs_more);
      }
      if (file == cube && kw["keyword"] == "CUBE_LOD_TWO_MIPS") {
        saw_cube = true;  // an axis without "_": no variant lacks all its keywords
        EXPECT_EQ(kw["method"], "means");
        EXPECT_EQ(kw["with"], 1);
        EXPECT_EQ(kw["without"], 3);
      }
    }
  }
  EXPECT_TRUE(saw_gamma);
  EXPECT_TRUE(saw_cube);
}

TEST_F(HtmlReportTest, IsDeterministic) {
  EXPECT_EQ(RenderHtml(report(), SourceRootOptions()), html());
}

// A one-input report whose source is `source` (written to disk when not null).
Json TinyReport(const std::string& path) {
  Json pipe = {{"alu", 3},     {"alu_simple", 3},   {"alu_complex", 1}, {"tex", 2},
               {"varying", 1}, {"bound_cycles", 3}, {"total", 4},       {"bound", "alu"}};
  Json gpu = {
      {"id", "m"},
      {"name", "M"},
      {"tier", "low"},
      {"cycles", {{"longest", pipe}, {"shortest", pipe}, {"total", pipe}}},
      {"longest_exact", true},
      {"bound", "alu"},
      {"alu_tex_ratio", 2},
      {"balance_point", 4},
      {"registers",
       {{"peak", 5},
        {"unit", "scalar"},
        {"file", 64},
        {"full_occupancy", 32},
        {"spills", false},
        {"peak_line", 2}}},
      {"occupancy", {{"threads", 128}, {"max_threads", 128}, {"fraction", 1}}},
      {"budget", nullptr},
      // The model's own per-line costs: line 9 is not in the profile
      // (and so not on the page), line 1 of an include is another line.
      {"lines",
       {{"columns", {"line", "instructions", "alu", "tex"}},
        {"rows", {{1, 1.5, 0.75, 1}, {2, 4.5, 2.25, 1}, {9, 1, 0.5, 0}, {1, 2, 1, 0, "inc.glsl"}}},
        {"unattributed", {{"instructions", 0}, {"alu", 0}, {"tex", 0}}}}}};
  auto line = [&](int n, int simple, int complex, int tex) {
    return Json{{"file", path},
                {"line", n},
                {"alu",
                 {{"simple", simple},
                  {"complex", complex},
                  {"vector_instructions", simple},
                  {"fp16_simple", 0}}},
                {"tex", tex}};
  };
  Json input = {{"file", path},
                {"stage", "vertex"},
                {"language", {{"name", "glsl"}, {"version", 450}, {"es", false}}},
                {"status", "ok"},
                {"variant", {{"name", ""}, {"defines", Json::array()}}},
                {"diagnostics", Json::array()},
                {"profile", {{"lines", Json::array({line(1, 2, 0, 1), line(2, 4, 1, 1)})}}},
                {"gpus", Json::array({gpu})}};
  return Json{
      {"schema", {{"name", "tierlint-report"}, {"version", 1}}},
      {"tool", {{"name", "tierlint"}, {"version", "test"}}},
      {"models", Json::array({{{"id", "m"}, {"name", "M"}, {"tier", "low"}, {"alu", "scalar"}}})},
      {"inputs", Json::array({input})}};
}

TEST(HtmlReport, SourceTextCannotEndTheDataBlock) {
  const fs::path path = fs::temp_directory_path() / "tierlint_html_test_script.vert";
  const std::string hostile = "// </script><script>alert(1)</script> <!-- & \"";
  std::ofstream(path) << hostile << "\nvoid main() {}\n";
  HtmlOptions options;
  options.source_root = fs::temp_directory_path().string();
  const std::string html = RenderHtml(TinyReport(path.string()), options);
  fs::remove(path);
  const Json data = ExtractHtmlData(html);
  ASSERT_FALSE(data.is_null());
  ASSERT_TRUE(data["files"][0]["source"].is_array());
  EXPECT_EQ(data["files"][0]["source"][0], hostile);
  EXPECT_EQ(data["files"][0]["source"].size(), 2u);
  EXPECT_EQ(html.find("alert(1)</script>"), std::string::npos);
}

TEST(HtmlReport, MissingSourceKeepsThePerLineFigures) {
  const Json data = ExtractHtmlData(RenderHtml(TinyReport("no/such/dir/shader.vert")));
  ASSERT_FALSE(data.is_null());
  EXPECT_TRUE(data["files"][0]["source"].is_null());
  EXPECT_TRUE(data["files"][0].contains("note"));
  const Json& heat = data["inputs"][0]["scores"][0]["heat"];
  // The heat map shows the model's per-line costs as the report gives them
  // (gpus[].lines), line by line; what lands on no shown line is unattributed.
  EXPECT_DOUBLE_EQ(heat["alu"][0].get<double>(), 0.75);
  EXPECT_DOUBLE_EQ(heat["alu"][1].get<double>(), 2.25);
  EXPECT_DOUBLE_EQ(heat["tex"][0].get<double>(), 1);
  EXPECT_DOUBLE_EQ(heat["tex"][1].get<double>(), 1);
  EXPECT_DOUBLE_EQ(heat["unattributed"]["alu"].get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(heat["unattributed"]["tex"].get<double>(), 0);
}

// Only files inside the source root are embedded, whatever the path says: an
// absolute path outside it, `..` out of it, a symlink inside it pointing out.
TEST(HtmlReport, EmbedsOnlySourcesUnderTheSourceRoot) {
  const fs::path base = fs::temp_directory_path() / "tierlint_html_test_confined";
  fs::remove_all(base);
  fs::create_directories(base / "root" / "sub");
  std::ofstream(base / "root" / "sub" / "in.frag") << "void main() {}\n";
  std::ofstream(base / "secret.txt") << "password\n";
  fs::create_symlink(base / "secret.txt", base / "root" / "link.frag");
  HtmlOptions options;
  options.source_root = (base / "root").string();
  for (const std::string& path : {(base / "secret.txt").string(), std::string("../secret.txt"),
                                  std::string("sub/../../secret.txt"), std::string("link.frag")}) {
    std::vector<std::string> warnings;
    const std::string html = RenderHtml(TinyReport(path), options, &warnings);
    const Json data = ExtractHtmlData(html);
    ASSERT_FALSE(data.is_null()) << path;
    EXPECT_TRUE(data["files"][0]["source"].is_null()) << path;
    EXPECT_EQ(data["files"][0]["note"], "not embedded: outside the source root at generation time")
        << path;
    EXPECT_EQ(html.find("password"), std::string::npos) << path;
    ASSERT_EQ(warnings.size(), 1u) << path;
    EXPECT_NE(warnings[0].find("outside the source root " + options.source_root), std::string::npos)
        << warnings[0];
    EXPECT_NE(warnings[0].find(path), std::string::npos) << warnings[0];
  }
  std::vector<std::string> warnings;
  const Json data = ExtractHtmlData(RenderHtml(TinyReport("sub/in.frag"), options, &warnings));
  EXPECT_TRUE(data["files"][0]["source"].is_array());
  EXPECT_TRUE(warnings.empty());
  const Json missing = ExtractHtmlData(RenderHtml(TinyReport("sub/gone.frag"), options, &warnings));
  EXPECT_EQ(missing["files"][0]["note"],
            "source not found under the source root at generation time");
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("not found under the source root"), std::string::npos) << warnings[0];
  fs::remove_all(base);
}

TEST(HtmlReport, SourceRootResolvesRelativePaths) {
  const fs::path root = fs::temp_directory_path() / "tierlint_html_test_root";
  fs::create_directories(root / "sub");
  std::ofstream(root / "sub" / "a.vert") << "void main() {}\n";
  HtmlOptions options;
  options.source_root = root.string();
  const Json data = ExtractHtmlData(RenderHtml(TinyReport("sub/a.vert"), options));
  fs::remove_all(root);
  ASSERT_TRUE(data["files"][0]["source"].is_array());
  EXPECT_EQ(data["files"][0]["source"][0], "void main() {}");
}

}  // namespace
}  // namespace tierlint
