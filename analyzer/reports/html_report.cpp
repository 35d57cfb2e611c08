#include "reports/html_report.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "core/file_io.h"
#include "reports/html/assets.h"
#include "reports/source_root.h"

namespace tierlint {
namespace {

namespace fs = std::filesystem;

// Readers that tolerate a missing key or a value of another type (a hand-edited
// or older report): they give the default instead of throwing, and never copy.
const Json& Child(const Json& object, const char* key) {
  static const Json kNull;
  if (!object.is_object()) return kNull;
  auto it = object.find(key);
  return it != object.end() ? *it : kNull;
}

int64_t IntAt(const Json& object, const char* key, int64_t fallback = 0) {
  const Json& v = Child(object, key);
  return v.is_number() ? v.get<int64_t>() : fallback;
}

bool BoolAt(const Json& object, const char* key, bool fallback) {
  const Json& v = Child(object, key);
  return v.is_boolean() ? v.get<bool>() : fallback;
}

Json ArrayAt(const Json& object, const char* key) {
  const Json& v = Child(object, key);
  return v.is_array() ? v : Json::array();
}

double NumberAt(const Json& object, const char* key) {
  if (!object.is_object()) return 0;
  auto it = object.find(key);
  return it != object.end() && it->is_number() ? it->get<double>() : 0;
}

std::string StringAt(const Json& object, const char* key) {
  if (!object.is_object()) return "";
  auto it = object.find(key);
  return it != object.end() && it->is_string() ? it->get<std::string>() : "";
}

// The source files named in the report, each read once, in order of first
// mention (so the page's bytes depend only on the report and the files).
class SourceFiles {
 public:
  explicit SourceFiles(const HtmlOptions& options)
      : options_(options), root_(options.source_root) {}

  size_t Add(const std::string& path) {
    auto [it, inserted] = index_.emplace(path, files_.size());
    if (inserted) files_.push_back(Read(path));
    return it->second;
  }

  Json ToJson() && { return std::move(files_); }
  const SourceRoot& root() const { return root_; }

 private:
  Json Read(const std::string& path) {
    Json file;
    file["path"] = path;
    file["source"] = nullptr;
    std::string why;
    const std::string found = root_.Find(path, &why);
    std::error_code ec;
    const auto size = found.empty() ? 0 : fs::file_size(found, ec);
    if (!found.empty() && !ec) {
      const fs::path candidate(found);
      if (size > options_.max_source_bytes) {
        file["note"] =
            "not embedded: larger than " + std::to_string(options_.max_source_bytes) + " bytes";
        return file;
      }
      const std::string bytes = ReadFile(candidate.string()).value_or("");
      if (bytes.find('\0') != std::string::npos) {
        file["note"] = "not embedded: a binary file";
        return file;
      }
      Json lines = Json::array();
      size_t start = 0;
      while (start <= bytes.size()) {
        size_t end = bytes.find('\n', start);
        if (end == std::string::npos) end = bytes.size();
        std::string line = bytes.substr(start, end - start);
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (end == bytes.size() && line.empty() && start > 0) break;  // the final newline
        lines.push_back(line);
        start = end + 1;
      }
      file["source"] = lines;
      return file;
    }
    file["note"] = (found.empty() ? why : "source not readable") + " at generation time";
    return file;
  }

  const HtmlOptions& options_;
  SourceRoot root_;
  std::map<std::string, size_t> index_;
  Json files_ = Json::array();
};

Json PipeJson(const Json& cycles) {
  Json j;
  for (const char* key : {"alu", "alu_simple", "alu_complex", "tex", "varying", "total"})
    j[key] = Number(NumberAt(cycles, key));
  j["bound"] = StringAt(cycles, "bound");
  return j;
}

// The heat map of one model: each profile line's ALU and texture cycles from
// the model's own per-line costs (gpus[].lines, whose rows name their file only
// when it is not the input's), in the order of `lines`.
Json HeatJson(const Json& gpu, const Json& lines, const std::string& input_file) {
  std::map<std::pair<std::string, int>, size_t> index;
  for (size_t i = 0; i < lines.size(); ++i) {
    const std::string file = StringAt(lines[i], "file");
    index.emplace(std::make_pair(file.empty() ? input_file : file, IntAt(lines[i], "line")), i);
  }
  Json alu = Json::array(), tex = Json::array();
  std::vector<double> alu_cycles(lines.size(), 0), tex_cycles(lines.size(), 0);
  const Json& costs = Child(gpu, "lines");
  double lost_alu = NumberAt(Child(costs, "unattributed"), "alu");
  double lost_tex = NumberAt(Child(costs, "unattributed"), "tex");
  for (const Json& row : Child(costs, "rows")) {
    // [line, instructions, alu, tex(, file)]
    if (!row.is_array() || row.size() < 4 || !row[0].is_number() || !row[2].is_number() ||
        !row[3].is_number())
      continue;
    const std::string file =
        row.size() > 4 && row[4].is_string() ? row[4].get<std::string>() : input_file;
    auto it = index.find({file, row[0].get<int>()});
    if (it == index.end()) {  // a line the profile does not list: not on the page
      lost_alu += row[2].get<double>();
      lost_tex += row[3].get<double>();
      continue;
    }
    alu_cycles[it->second] += row[2].get<double>();
    tex_cycles[it->second] += row[3].get<double>();
  }
  for (size_t i = 0; i < lines.size(); ++i) {
    alu.push_back(Number(alu_cycles[i]));
    tex.push_back(Number(tex_cycles[i]));
  }
  return {{"alu", alu},
          {"tex", tex},
          {"unattributed", {{"alu", Number(lost_alu)}, {"tex", Number(lost_tex)}}}};
}

Json ScoreJson(const Json& gpu, const Json& lines, const std::string& input_file) {
  Json s;
  const Json& cycles = Child(gpu, "cycles");
  s["longest"] = PipeJson(Child(cycles, "longest"));
  s["total"] = PipeJson(Child(cycles, "total"));
  s["longest_exact"] = BoolAt(gpu, "longest_exact", true);
  s["alu_tex_ratio"] = Number(NumberAt(gpu, "alu_tex_ratio"));
  s["balance_point"] = Number(NumberAt(gpu, "balance_point"));
  const Json& registers = Child(gpu, "registers");
  s["registers"] = {{"peak", Number(NumberAt(registers, "peak"))},
                    {"unit", StringAt(registers, "unit")},
                    {"file", Number(NumberAt(registers, "file"))},
                    {"full_occupancy", Number(NumberAt(registers, "full_occupancy"))},
                    {"spills", BoolAt(registers, "spills", false)},
                    {"peak_line", IntAt(registers, "peak_line")}};
  const Json& occupancy = Child(gpu, "occupancy");
  s["occupancy"] = {{"threads", IntAt(occupancy, "threads")},
                    {"max_threads", IntAt(occupancy, "max_threads")}};
  const Json& budget = Child(gpu, "budget");
  if (budget.is_object())
    s["budget"] = {
        {"needed", Number(NumberAt(budget, "needed"))},
        {"available", Number(NumberAt(budget, "available"))},
        {"frame_share", Number(NumberAt(budget, "frame_share"))},
        {"pass", BoolAt(budget, "pass", true)},
        {"target", Child(budget, "target").is_object() ? Child(budget, "target") : Json::object()}};
  else
    s["budget"] = nullptr;
  s["unsupported"] =
      Child(gpu, "unsupported").is_string() ? Child(gpu, "unsupported") : Json(nullptr);
  s["percent_of_baseline"] = Child(gpu, "percent_of_baseline").is_number()
                                 ? Number(NumberAt(gpu, "percent_of_baseline"))
                                 : Json(nullptr);
  s["heat"] = HeatJson(gpu, lines, input_file);
  return s;
}

// Hazards are copied with the fields the page shows; their file becomes an index.
Json HazardJson(const Json& hazard, SourceFiles* files, const std::string& input_file) {
  Json h;
  const std::string file = StringAt(hazard, "file");
  h["file"] = files->Add(file.empty() ? input_file : file);
  h["line"] = IntAt(hazard, "line");
  h["column"] = IntAt(hazard, "column");
  h["kind"] = StringAt(hazard, "kind");
  for (const char* key : {"message", "op", "rule", "severity"})
    if (hazard.contains(key) && hazard[key].is_string()) h[key] = hazard[key];
  for (const char* key : {"relaxed", "feeds_divisor"})
    if (hazard.contains(key) && hazard[key].is_boolean()) h[key] = hazard[key];
  for (const char* key : {"constant", "occurrences"})
    if (hazard.contains(key) && hazard[key].is_number()) h[key] = hazard[key];
  for (const char* key : {"range", "interval", "models"})
    if (hazard.contains(key) && (hazard[key].is_array() || hazard[key].is_string()))
      h[key] = hazard[key];
  return h;
}

// What each variant keyword costs on each model, on the longest path. Where
// the variant with the keyword has a partner without it and otherwise the same
// keywords, the delta is the mean over those pairs (the keyword's effect
// averaged over the other axes); a keyword of an axis without "_" has no such
// partner, and its delta is then the mean cost of the variants with it minus
// the mean of those without (its main effect against the axis's other
// keywords).
Json KeywordDeltas(const Json& inputs, size_t model_count) {
  // Inputs of each file, in order; each resolved to the input holding its scores.
  std::vector<std::pair<size_t, std::vector<size_t>>> by_file;
  std::map<size_t, size_t> file_slot;
  for (size_t k = 0; k < inputs.size(); ++k) {
    const size_t file = inputs[k].at("file").get<size_t>();
    auto [it, inserted] = file_slot.emplace(file, by_file.size());
    if (inserted) by_file.push_back({file, {}});
    by_file[it->second].second.push_back(k);
  }
  auto scores_of = [&](size_t k) -> const Json* {
    const Json& in = inputs[k];
    if (in.contains("scores")) return &in["scores"];
    if (in.contains("same_as") && inputs[in["same_as"].get<size_t>()].contains("scores"))
      return &inputs[in["same_as"].get<size_t>()]["scores"];
    return nullptr;
  };
  auto cost = [&](size_t k, size_t m, double* out) {
    const Json* scores = scores_of(k);
    if (!scores || m >= scores->size() || !(*scores)[m].is_object()) return false;
    *out = NumberAt((*scores)[m].at("longest"), "total");
    return true;
  };
  Json result = Json::array();
  for (const auto& [file, members] : by_file) {
    if (members.size() < 2) continue;
    std::vector<std::string> keywords;
    std::vector<std::set<std::string>> defines(members.size());
    for (size_t v = 0; v < members.size(); ++v)
      for (const Json& d : inputs[members[v]].at("defines")) {
        const std::string keyword = d.get<std::string>();
        defines[v].insert(keyword);
        if (std::find(keywords.begin(), keywords.end(), keyword) == keywords.end())
          keywords.push_back(keyword);
      }
    if (keywords.empty()) continue;
    Json entry;
    entry["file"] = file;
    entry["keywords"] = Json::array();
    for (const std::string& keyword : keywords) {
      std::vector<std::pair<size_t, size_t>> pairs;  // (with, without)
      std::vector<size_t> with, without;
      for (size_t v = 0; v < members.size(); ++v) {
        if (!defines[v].count(keyword)) {
          without.push_back(v);
          continue;
        }
        with.push_back(v);
        std::set<std::string> rest = defines[v];
        rest.erase(keyword);
        for (size_t w = 0; w < members.size(); ++w)
          if (defines[w] == rest) {
            pairs.push_back({v, w});
            break;
          }
      }
      Json delta = Json::array(), percent = Json::array();
      for (size_t m = 0; m < model_count; ++m) {
        double sum = 0, base = 0;
        size_t count = 0;
        if (!pairs.empty()) {
          for (const auto& [v, w] : pairs) {
            double a, b;
            if (!cost(members[v], m, &a) || !cost(members[w], m, &b)) continue;
            sum += a - b;
            base += b;
            ++count;
          }
        } else {
          double with_sum = 0, without_sum = 0;
          size_t with_n = 0, without_n = 0;
          for (size_t v : with) {
            double a;
            if (cost(members[v], m, &a)) with_sum += a, ++with_n;
          }
          for (size_t w : without) {
            double b;
            if (cost(members[w], m, &b)) without_sum += b, ++without_n;
          }
          if (with_n && without_n) {
            sum = with_sum / with_n - without_sum / without_n;
            base = without_sum / without_n;
            count = 1;
          }
        }
        if (!count) {
          delta.push_back(nullptr);
          percent.push_back(nullptr);
          continue;
        }
        const double mean = pairs.empty() ? sum : sum / count;
        const double mean_base = pairs.empty() ? base : base / count;
        delta.push_back(Number(mean));
        percent.push_back(mean_base > 0 ? Number(100.0 * mean / mean_base) : Json(nullptr));
      }
      entry["keywords"].push_back({{"keyword", keyword},
                                   {"method", pairs.empty() ? "means" : "paired"},
                                   {"pairs", pairs.size()},
                                   {"with", with.size()},
                                   {"without", without.size()},
                                   {"delta", delta},
                                   {"percent", percent}});
    }
    result.push_back(entry);
  }
  return result;
}

// JSON inside <script>: "<" is written \u003c, so "</script>" and "<!--" in
// source text cannot end the block; the JSON stays valid.
std::string ScriptSafeJson(const Json& data) {
  const std::string raw = data.dump(-1, ' ', false, Json::error_handler_t::replace);
  std::string out;
  out.reserve(raw.size() + raw.size() / 50);
  for (char c : raw) {
    if (c == '<')
      out += "\\u003c";
    else
      out += c;
  }
  return out;
}

std::string EscapeHtml(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace

Json HtmlData(const Json& report, const HtmlOptions& options, std::vector<std::string>* warnings) {
  SourceFiles files(options);
  Json data;
  data["schema"] = {{"name", "tierlint-html-data"}, {"version", 1}};
  data["tool"] = Child(report, "tool").is_object() ? Child(report, "tool") : Json::object();
  data["baseline"] =
      Child(report, "baseline").is_string() ? Child(report, "baseline") : Json(nullptr);
  const Json& report_models = Child(report, "models");
  Json models = Json::array();
  std::map<std::string, size_t> model_index;
  for (const Json& m : report_models) {
    Json model;
    for (const char* key :
         {"id", "name", "vendor", "architecture", "tier", "gles", "alu", "fragment_precision"})
      model[key] = StringAt(m, key);
    model_index[model["id"].get<std::string>()] = models.size();
    models.push_back(model);
  }
  data["models"] = models;

  static const Json kNoLines = Json::array();
  Json inputs = Json::array();
  std::map<std::pair<std::string, std::string>, size_t> input_index;  // (file, variant)
  for (const Json& input : Child(report, "inputs")) {
    const std::string path = StringAt(input, "file");
    const Json& variant = Child(input, "variant");
    const std::string variant_name = StringAt(variant, "name");
    Json in;
    in["file"] = files.Add(path);
    in["stage"] = StringAt(input, "stage");
    in["status"] = StringAt(input, "status");
    in["variant"] = variant_name;
    in["defines"] = ArrayAt(variant, "defines");
    const Json& language = Child(input, "language");
    in["language"] = StringAt(language, "name") + " " + std::to_string(IntAt(language, "version")) +
                     (BoolAt(language, "es", false) ? " es" : "");
    Json diagnostics = Json::array();
    for (const Json& d : Child(input, "diagnostics"))
      diagnostics.push_back(
          {{"severity", StringAt(d, "severity")},
           {"file", files.Add(StringAt(d, "file").empty() ? path : StringAt(d, "file"))},
           {"line", IntAt(d, "line")},
           {"message", StringAt(d, "message")}});
    in["diagnostics"] = diagnostics;
    if (input.contains("identical_to")) {
      const Json& same = input["identical_to"];
      auto it = input_index.find({StringAt(same, "file"), StringAt(same, "variant")});
      if (it != input_index.end()) in["same_as"] = it->second;
      in["identical_to"] = StringAt(same, "variant");
    }
    const Json& profile = Child(input, "profile");
    const Json& lines = Child(profile, "lines").is_array() ? Child(profile, "lines") : kNoLines;
    Json line_rows = Json::array();
    for (const Json& l : lines) {
      const Json& alu = l.at("alu");
      // [file, line, simple, complex, vector instructions, fp16 simple, fetches]
      line_rows.push_back({files.Add(StringAt(l, "file").empty() ? path : StringAt(l, "file")),
                           IntAt(l, "line"), Number(NumberAt(alu, "simple")),
                           Number(NumberAt(alu, "complex")),
                           Number(NumberAt(alu, "vector_instructions")),
                           Number(NumberAt(alu, "fp16_simple")), Number(NumberAt(l, "tex"))});
    }
    if (input.contains("profile")) {
      in["lines"] = line_rows;
      in["longest_exact"] = BoolAt(profile, "longest_exact", true);
      const Json& loops = Child(profile, "loops");
      in["loops"] = IntAt(loops, "count");
      in["unknown_trip_loops"] = IntAt(loops, "unknown_trip_count");
      Json lanes = Json::object();
      const Json& report_lanes = Child(profile, "lanes");
      if (report_lanes.is_object())
        for (const auto& [key, value] : report_lanes.items())
          if (value.is_number()) lanes[key] = value;
      in["lanes"] = lanes;
    }
    if (input.contains("gpus")) {
      Json scores = Json::array();
      for (size_t m = 0; m < models.size(); ++m) scores.push_back(nullptr);
      for (const Json& gpu : input["gpus"]) {
        auto it = model_index.find(StringAt(gpu, "id"));
        if (it == model_index.end()) continue;
        scores[it->second] = ScoreJson(gpu, lines, path);
      }
      in["scores"] = scores;
    }
    Json hazards = Json::array();
    for (const Json& hazard : Child(input, "hazards"))
      if (hazard.is_object()) hazards.push_back(HazardJson(hazard, &files, path));
    in["hazards"] = hazards;
    input_index.emplace(std::make_pair(path, variant_name), inputs.size());
    inputs.push_back(in);
  }
  data["inputs"] = inputs;

  Json findings = Json::array();
  for (const Json& f : Child(report, "findings")) {
    Json finding;
    finding["rule"] = StringAt(f, "rule");
    finding["severity"] = StringAt(f, "severity");
    finding["file"] = files.Add(StringAt(f, "file"));
    finding["line"] = IntAt(f, "line");
    finding["column"] = IntAt(f, "column");
    finding["message"] = StringAt(f, "message");
    finding["models"] = ArrayAt(f, "models");
    finding["variants"] = ArrayAt(f, "variants");
    finding["notes"] = ArrayAt(f, "notes");
    Json finding_inputs = Json::array();
    for (const Json& path : Child(f, "inputs"))
      if (path.is_string()) finding_inputs.push_back(files.Add(path.get<std::string>()));
    finding["inputs"] = finding_inputs;
    finding["fingerprint"] = StringAt(f, "fingerprint");
    findings.push_back(finding);
  }
  data["findings"] = findings;
  data["linted"] = report.contains("findings");
  data["keyword_deltas"] = KeywordDeltas(inputs, models.size());
  if (warnings)
    *warnings = files.root().Warnings("the page shows their per-line figures without text");
  data["files"] = std::move(files).ToJson();
  return data;
}

std::string RenderHtml(const Json& report) { return RenderHtml(report, HtmlOptions()); }

std::string RenderHtml(const Json& report, const HtmlOptions& options,
                       std::vector<std::string>* warnings) {
  const Json data = HtmlData(report, options, warnings);
  const std::string version = StringAt(Child(report, "tool"), "version");
  std::string html;
  html += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  html += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  // Nothing may be fetched: the page is all there is.
  html +=
      "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; "
      "style-src 'unsafe-inline'; script-src 'unsafe-inline'; img-src data:\">\n";
  html += "<meta name=\"generator\" content=\"tierlint " + EscapeHtml(version) + "\">\n";
  // The blank line that opens the style and the script blocks is part of the
  // page's bytes (both were once C++ literals starting with a line break).
  html += "<title>tierlint report</title>\n<style>\n\n";
  html += kHtmlReportStyle;
  html += "</style>\n</head>\n<body>\n";
  html += "<a class=\"skip\" href=\"#main\">Skip to the report</a>\n";
  html += "<header class=\"top\"><h1>tierlint report</h1><p id=\"subtitle\">tierlint " +
          EscapeHtml(version) + "</p>\n";
  html +=
      "<nav aria-label=\"Sections\"><ul><li><a href=\"#overview\">Overview</a></li>"
      "<li><a href=\"#shader\">Shader</a></li><li><a href=\"#baseline\">% of baseline</a></li>"
      "<li><a href=\"#findings\">Findings</a></li><li><a href=\"#legend\">How to read</a></li>"
      "</ul></nav></header>\n";
  html += "<main id=\"main\" tabindex=\"-1\">\n";
  html +=
      "<noscript><p class=\"warn\">This report is drawn by JavaScript from the data embedded "
      "in the page (the script block with id tierlint-data); enable scripts to see it.</p>"
      "</noscript>\n";
  for (const char* section : {"overview", "shader", "baseline", "findings", "legend"})
    html += std::string("<section id=\"") + section + "\"></section>\n";
  html += "</main>\n<div id=\"tip\" role=\"tooltip\" hidden></div>\n";
  html += "<script type=\"application/json\" id=\"tierlint-data\">";
  html += ScriptSafeJson(data);
  html += "</script>\n<script>\n\n";
  html += kHtmlReportScript;
  html += "</script>\n</body>\n</html>\n";
  return html;
}

Json ExtractHtmlData(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"tierlint-data\">";
  const size_t start = html.find(open);
  if (start == std::string::npos) return nullptr;
  const size_t end = html.find("</script>", start);
  if (end == std::string::npos) return nullptr;
  try {
    return Json::parse(html.substr(start + open.size(), end - start - open.size()));
  } catch (const std::exception&) {
    return nullptr;
  }
}

}  // namespace tierlint
