#include "driver/config.h"

#include <fnmatch.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "core/file_io.h"
#include "core/paths.h"
#include "rules/rule.h"

namespace tierlint {
namespace fs = std::filesystem;

namespace {

Error KeyError(const std::string& path, const std::string& key, const std::string& what) {
  return Error{path + ": error: at " + key + ": " + what};
}

bool IsIdentifier(const std::string& name) {
  if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0]))) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

// The same bounds as gpu_models/schema/tiers.schema.json: beyond them a budget
// is a typo, not a device.
std::optional<std::string> BudgetProblem(const std::string& key, double v) {
  if (key == "width" || key == "height") {
    if (v != std::floor(v) || v < 1 || v > 16384)
      return "expected a whole number of pixels, 1 to 16384";
  } else if (key == "fps") {
    if (!(v > 0) || v > 240) return "expected frames per second above 0, at most 240";
  } else if (key == "overdraw") {
    if (!(v > 0) || v > 64) return "expected an overdraw factor above 0, at most 64";
  }
  return std::nullopt;
}

Result<std::vector<std::string>> StringList(const Json& j, const std::string& path,
                                            const std::string& key) {
  if (!j.is_array()) return KeyError(path, key, "expected an array of strings");
  std::vector<std::string> out;
  for (size_t i = 0; i < j.size(); ++i) {
    if (!j[i].is_string())
      return KeyError(path, key + "/" + std::to_string(i), "expected a string");
    out.push_back(j[i].get<std::string>());
  }
  return out;
}

}  // namespace

Result<LintConfig> ParseConfig(const std::string& text, const std::string& path) {
  Json j;
  JsonSyntaxError syntax;
  if (!ParseJsonText(text, &j, &syntax))
    return Error{path + syntax.Position() + ": error: malformed JSON" +
                 (syntax.description.empty() ? "" : ": " + syntax.description)};
  if (!j.is_object()) return KeyError(path, "/", "expected an object");
  LintConfig config;
  config.path = path;
  static const std::set<std::string> kKeys = {
      "$schema",  "models",       "tiers",  "budgets",  "rules",    "include_dirs", "defines",
      "preamble", "glsl_version", "ranges", "coverage", "variants", "fail_on"};
  for (auto it = j.begin(); it != j.end(); ++it)
    if (!kKeys.count(it.key()))
      return KeyError(path, "/" + it.key(),
                      "unknown key (known: models, tiers, budgets, rules, include_dirs, defines, "
                      "preamble, glsl_version, ranges, coverage, variants, fail_on)");
  const fs::path base = fs::path(path).parent_path();
  for (const char* key : {"models", "tiers", "include_dirs", "defines", "preamble"}) {
    if (!j.contains(key)) continue;
    auto list = StringList(j[key], path, std::string("/") + key);
    if (!list) return Error{list.error()};
    if (std::string(key) == "models") config.models = *list;
    if (std::string(key) == "tiers") {
      for (const std::string& t : *list)
        if (t != "low" && t != "mid" && t != "high")
          return KeyError(path, "/tiers", "'" + t + "' is not a tier (low, mid, high)");
      config.tiers = *list;
    }
    if (std::string(key) == "include_dirs") {
      for (size_t i = 0; i < list->size(); ++i) {
        const fs::path dir = (base / (*list)[i]).lexically_normal();
        std::error_code ec;
        if (!fs::is_directory(dir, ec))
          return KeyError(path, "/include_dirs/" + std::to_string(i),
                          "no such folder '" + dir.string() + "'");
        config.include_dirs.push_back(dir.string());
      }
    }
    if (std::string(key) == "preamble") {
      for (size_t i = 0; i < list->size(); ++i) {
        const fs::path file = (base / (*list)[i]).lexically_normal();
        std::error_code ec;
        if (!fs::is_regular_file(file, ec))
          return KeyError(path, "/preamble/" + std::to_string(i),
                          "no such file '" + file.string() + "'");
        config.preamble_files.push_back(file.string());
      }
    }
    if (std::string(key) == "defines") {
      for (size_t i = 0; i < list->size(); ++i)
        if (!IsIdentifier((*list)[i].substr(0, (*list)[i].find('='))))
          return KeyError(
              path, "/defines/" + std::to_string(i),
              "expected NAME or NAME=VALUE with NAME an identifier, not '" + (*list)[i] + "'");
      config.defines = *list;
    }
  }
  if (j.contains("glsl_version")) {
    const Json& v = j["glsl_version"];
    config.glsl_version = v.is_string() ? ParseGlslVersion(v.get<std::string>()) : std::nullopt;
    if (!config.glsl_version)
      return KeyError(path, "/glsl_version",
                      "expected a GLSL version such as \"100\", \"300es\", \"310es\" or \"450\"");
  }
  if (j.contains("budgets")) {
    if (!j["budgets"].is_object()) return KeyError(path, "/budgets", "expected an object");
    for (auto it = j["budgets"].begin(); it != j["budgets"].end(); ++it) {
      const std::string key = "/budgets/" + it.key();
      if (it.key() != "low" && it.key() != "mid" && it.key() != "high")
        return KeyError(path, key, "not a tier (low, mid, high)");
      if (!it.value().is_object()) return KeyError(path, key, "expected an object");
      BudgetOverride b;
      for (auto f = it.value().begin(); f != it.value().end(); ++f) {
        if (!f.value().is_number() || f.value().get<double>() <= 0)
          return KeyError(path, key + "/" + f.key(), "expected a positive number");
        const double v = f.value().get<double>();
        if (auto problem = BudgetProblem(f.key(), v))
          return KeyError(path, key + "/" + f.key(), *problem);
        if (f.key() == "width")
          b.width = v;
        else if (f.key() == "height")
          b.height = v;
        else if (f.key() == "fps")
          b.fps = v;
        else if (f.key() == "overdraw")
          b.overdraw = v;
        else
          return KeyError(path, key + "/" + f.key(), "unknown key (width, height, fps, overdraw)");
      }
      config.budgets[it.key()] = b;
    }
  }
  if (j.contains("rules")) {
    if (!j["rules"].is_object()) return KeyError(path, "/rules", "expected an object");
    for (auto it = j["rules"].begin(); it != j["rules"].end(); ++it) {
      const std::string key = "/rules/" + it.key();
      const Rule* rule = FindRule(it.key());
      if (!rule && FindInputErrorRule(it.key()))
        return KeyError(path, key,
                        "not a lint rule: it reports inputs that do not compile, which are "
                        "errors whatever the config says");
      if (!rule) return KeyError(path, key, "unknown rule (see `tierlint rules`)");
      RuleSetting setting;
      const Json& v = it.value();
      auto apply_level = [&](const std::string& level) -> bool {
        if (level == "off") {
          setting.enabled = false;
          return true;
        }
        setting.severity = ParseSeverity(level);
        return setting.severity.has_value();
      };
      if (v.is_string()) {
        if (!apply_level(v.get<std::string>()))
          return KeyError(path, key, "expected off, note, warning or error");
      } else if (v.is_object()) {
        for (auto f = v.begin(); f != v.end(); ++f) {
          if (f.key() == "severity") {
            if (!f.value().is_string() || !apply_level(f.value().get<std::string>()))
              return KeyError(path, key + "/severity", "expected off, note, warning or error");
          } else if (f.key() == "options") {
            if (!f.value().is_object())
              return KeyError(path, key + "/options", "expected an object");
            for (auto o = f.value().begin(); o != f.value().end(); ++o) {
              bool known = false;
              for (const RuleOption& option : rule->info.options) known |= option.name == o.key();
              if (!known)
                return KeyError(path, key + "/options/" + o.key(), "unknown option of " + it.key());
              if (!o.value().is_number())
                return KeyError(path, key + "/options/" + o.key(), "expected a number");
              setting.options[o.key()] = o.value().get<double>();
            }
          } else {
            return KeyError(path, key + "/" + f.key(), "unknown key (severity, options)");
          }
        }
      } else {
        return KeyError(path, key, "expected a severity string or an object");
      }
      config.rules[it.key()] = setting;
    }
  }
  if (j.contains("ranges")) {
    if (!j["ranges"].is_object()) return KeyError(path, "/ranges", "expected an object");
    for (auto it = j["ranges"].begin(); it != j["ranges"].end(); ++it) {
      const Json& v = it.value();
      if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number() ||
          v[0].get<double>() > v[1].get<double>())
        return KeyError(path, "/ranges/" + it.key(), "expected [low, high] with low <= high");
      config.ranges[it.key()] = {v[0].get<double>(), v[1].get<double>()};
    }
  }
  if (j.contains("coverage")) {
    if (!j["coverage"].is_object())
      return KeyError(path, "/coverage", "expected an object of glob: share of the screen");
    for (auto it = j["coverage"].begin(); it != j["coverage"].end(); ++it) {
      const Json& v = it.value();
      if (it.key().empty()) return KeyError(path, "/coverage/", "expected a glob");
      if (!v.is_number() || !(v.get<double>() > 0) || v.get<double>() > 1)
        return KeyError(path, "/coverage/" + it.key(),
                        "expected the share of the screen the shaders cover, above 0 and at most "
                        "1 (0.1 for a tenth)");
      config.coverage.emplace_back(it.key(), v.get<double>());
    }
  }
  if (j.contains("variants")) {
    if (!j["variants"].is_array()) return KeyError(path, "/variants", "expected an array of axes");
    for (size_t i = 0; i < j["variants"].size(); ++i) {
      auto axis = StringList(j["variants"][i], path, "/variants/" + std::to_string(i));
      if (!axis) return Error{axis.error()};
      for (size_t k = 0; k < axis->size(); ++k)
        if ((*axis)[k] != "_" && !IsIdentifier((*axis)[k]))
          return KeyError(path, "/variants/" + std::to_string(i) + "/" + std::to_string(k),
                          "expected a keyword (an identifier, or _ for none)");
      config.variants.push_back(*axis);
    }
  }
  if (j.contains("fail_on")) {
    const Json& v = j["fail_on"];
    if (!v.is_string() || (v != "error" && v != "warning" && v != "note" && v != "never"))
      return KeyError(path, "/fail_on", "expected error, warning, note or never");
    config.fail_on = v.get<std::string>();
  }
  return config;
}

Result<LintConfig> LoadConfig(const std::string& path) {
  const std::optional<std::string> text = ReadFile(path);
  if (!text) return Error{path + ": error: cannot read the config file"};
  return ParseConfig(*text, path);
}

std::optional<std::string> FindConfigFor(const std::string& input_path) {
  std::error_code ec;
  fs::path dir = fs::absolute(fs::path(input_path), ec).parent_path();
  for (int depth = 0; depth < 64 && !dir.empty(); ++depth) {
    fs::path candidate = dir / ".tierlint.json";
    if (fs::is_regular_file(candidate, ec)) return ReportPath(candidate);
    if (dir == dir.parent_path()) break;
    dir = dir.parent_path();
  }
  return std::nullopt;
}

Json ConfigToJson(const LintConfig& c) {
  Json j;
  j["path"] = c.path.empty() ? Json(nullptr) : Json(c.path);
  j["models"] = c.models;
  j["tiers"] = c.tiers;
  Json budgets = Json::object();
  for (const auto& [tier, b] : c.budgets) {
    Json t = Json::object();
    if (b.width) t["width"] = *b.width;
    if (b.height) t["height"] = *b.height;
    if (b.fps) t["fps"] = *b.fps;
    if (b.overdraw) t["overdraw"] = *b.overdraw;
    budgets[tier] = t;
  }
  j["budgets"] = budgets;
  Json rules = Json::object();
  for (const Rule& rule : AllRules()) {
    auto it = c.rules.find(rule.info.id);
    const RuleSetting setting = it == c.rules.end() ? RuleSetting{} : it->second;
    Json r;
    r["enabled"] = setting.enabled;
    r["severity"] = SeverityName(setting.severity.value_or(rule.info.default_severity));
    Json options = Json::object();
    for (const RuleOption& o : rule.info.options) {
      auto v = setting.options.find(o.name);
      options[o.name] = Number(v == setting.options.end() ? o.default_value : v->second);
    }
    r["options"] = options;
    rules[rule.info.id] = r;
  }
  j["rules"] = rules;
  j["include_dirs"] = c.include_dirs;
  j["defines"] = c.defines;
  j["preamble"] = c.preamble_files;
  if (c.glsl_version)
    j["glsl_version"] = std::to_string(c.glsl_version->version) + (c.glsl_version->es ? "es" : "");
  Json ranges = Json::object();
  for (const auto& [name, range] : c.ranges) ranges[name] = {range.first, range.second};
  j["ranges"] = ranges;
  Json coverage = Json::object();
  for (const auto& [glob, share] : c.coverage) coverage[glob] = Number(share);
  j["coverage"] = coverage;
  j["variants"] = c.variants;
  j["fail_on"] = c.fail_on.empty() ? "error" : c.fail_on;
  return j;
}

std::optional<ConfigCoverage> CoverageFor(const LintConfig& config, const std::string& file) {
  if (config.coverage.empty() || config.path.empty()) return std::nullopt;
  std::error_code ec;
  const fs::path folder = fs::absolute(fs::path(config.path), ec).parent_path();
  const std::string relative = fs::absolute(fs::path(file), ec)
                                   .lexically_normal()
                                   .lexically_relative(folder)
                                   .generic_string();
  const std::string name = fs::path(file).filename().string();
  for (const auto& [glob, share] : config.coverage) {
    const bool by_name = glob.find('/') == std::string::npos;
    if (!by_name && relative.compare(0, 2, "..") == 0) continue;  // not below the config
    if (fnmatch(glob.c_str(), (by_name ? name : relative).c_str(), 0) == 0)
      return ConfigCoverage{glob, share};
  }
  return std::nullopt;
}

}  // namespace tierlint
