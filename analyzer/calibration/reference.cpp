#include "calibration/reference.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/file_io.h"
#include "core/json.h"

namespace tierlint {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string At(const std::string& file, int line) {
  return line > 0 ? file + ":" + std::to_string(line) : file;
}

Error ErrorAt(const std::string& file, int line, const std::string& message) {
  return Error{At(file, line) + ": error: " + message};
}

Result<std::string> ReadText(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return Error{path + ": error: no such file"};
  const std::optional<std::string> bytes = ReadFile(path);
  if (!bytes) return Error{path + ": error: cannot read the file"};
  return *bytes;
}

std::string BaseDir(const std::string& path) {
  fs::path parent = fs::path(path).parent_path();
  return parent.empty() ? "." : parent.string();
}

std::string Resolve(const std::string& base_dir, const std::string& shader) {
  fs::path p(shader);
  if (p.is_absolute() || base_dir.empty()) return p.lexically_normal().string();
  return (fs::path(base_dir) / p).lexically_normal().string();
}

void AddTarget(ReferenceData* data, const std::string& target) {
  if (std::find(data->targets.begin(), data->targets.end(), target) == data->targets.end())
    data->targets.push_back(target);
}

// ---- CSV -------------------------------------------------------------------

struct CsvRecord {
  int line = 0;  // where the record starts
  std::vector<std::string> fields;
};

// RFC 4180: fields separated by commas, optionally quoted ("" escapes a quote,
// a quoted field may span lines); CRLF or LF line ends; blank lines skipped.
Result<std::vector<CsvRecord>> SplitCsv(const std::string& text, const std::string& file) {
  std::vector<CsvRecord> records;
  CsvRecord record;
  std::string field;
  int line = 1;
  bool in_quotes = false, field_quoted = false, record_started = false;
  int quote_line = 0;
  size_t i = 0;
  if (text.rfind("\xef\xbb\xbf", 0) == 0) i = 3;  // a UTF-8 byte-order mark
  auto end_field = [&] {
    record.fields.push_back(field);
    field.clear();
    field_quoted = false;
  };
  auto end_record = [&] {
    end_field();
    // A line holding nothing at all is skipped, not a one-field record.
    if (!(record.fields.size() == 1 && record.fields[0].empty())) records.push_back(record);
    record = CsvRecord();
    record_started = false;
  };
  for (; i < text.size(); ++i) {
    const char c = text[i];
    if (!record_started) {
      record.line = line;
      record_started = true;
    }
    if (in_quotes) {
      if (c == '"') {
        if (i + 1 < text.size() && text[i + 1] == '"') {
          field += '"';
          ++i;
        } else {
          in_quotes = false;
        }
      } else {
        if (c == '\n') ++line;
        field += c;
      }
      continue;
    }
    if (c == '"') {
      if (!field.empty() || field_quoted)
        return ErrorAt(file, line, "a quote inside an unquoted field; quote the whole field");
      in_quotes = field_quoted = true;
      quote_line = line;
    } else if (c == ',') {
      end_field();
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      end_record();
      ++line;
    } else {
      if (field_quoted)
        return ErrorAt(file, line, "text after a closing quote; quote the whole field");
      field += c;
    }
  }
  if (in_quotes)
    return ErrorAt(file, quote_line, "a quoted field is never closed (opened on this line)");
  if (record_started) end_record();
  return records;
}

// Columns that hold text; every other column is a statistic.
const std::set<std::string>& TextColumns() {
  static const auto* columns = new std::set<std::string>{
      "set", "path", "variant", "stage", "target", "status", "error", "shaderdb_stage"};
  return *columns;
}

bool ParseNumber(const std::string& text, double* value) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (errno == ERANGE || end == text.c_str() || *end != '\0' || !std::isfinite(v)) return false;
  *value = v;
  return true;
}

std::string Trim(std::string s) {
  const auto not_space = [](unsigned char c) { return !std::isspace(c); };
  s.erase(s.begin(), std::find_if(s.begin(), s.end(), not_space));
  s.erase(std::find_if(s.rbegin(), s.rend(), not_space).base(), s.end());
  return s;
}

// ---- malioc JSON ------------------------------------------------------------

std::string EscapePointerToken(const std::string& token) {
  std::string out;
  for (char c : token) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

// Finds the line where the value at a JSON pointer starts, by walking the text
// (nlohmann keeps no positions). Only used on text that already parsed.
class JsonLineFinder {
 public:
  JsonLineFinder(const std::string& text, const std::string& pointer)
      : text_(text), pointer_(pointer) {}
  int Find() {
    Value("");
    return found_;
  }

 private:
  void Skip() {
    while (i_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[i_]))) {
      if (text_[i_] == '\n') ++line_;
      ++i_;
    }
  }
  std::string String() {
    std::string out;
    ++i_;  // opening quote
    while (i_ < text_.size() && text_[i_] != '"') {
      if (text_[i_] == '\\' && i_ + 1 < text_.size()) ++i_;
      out += text_[i_++];
    }
    ++i_;  // closing quote
    return out;
  }
  void Value(const std::string& path) {
    Skip();
    if (found_ || i_ >= text_.size()) return;
    if (path == pointer_) {
      found_ = line_;
      return;
    }
    // Only descend where the pointer leads.
    const bool on_the_way = pointer_.compare(0, path.size() + 1, path + "/") == 0;
    const char c = text_[i_];
    if (c == '{' || c == '[') {
      const bool object = c == '{';
      ++i_;
      for (int index = 0;; ++index) {
        Skip();
        if (i_ >= text_.size()) return;
        if (text_[i_] == (object ? '}' : ']')) {
          ++i_;
          return;
        }
        std::string child = path + "/";
        if (object) {
          child += EscapePointerToken(String());
          Skip();
          ++i_;  // ':'
        } else {
          child += std::to_string(index);
        }
        if (on_the_way) {
          Value(child);
        } else {
          Value(pointer_ + "/#");  // a path that never matches: just skips the value
        }
        if (found_) return;
        Skip();
        if (i_ < text_.size() && text_[i_] == ',') ++i_;
      }
    }
    if (c == '"') {
      String();
      return;
    }
    while (i_ < text_.size() && !std::strchr(",]} \t\r\n", text_[i_])) ++i_;
  }

  const std::string& text_;
  const std::string pointer_;
  size_t i_ = 0;
  int line_ = 1;
  int found_ = 0;
};

Result<json> ParseReferenceJson(const std::string& text, const std::string& file) {
  json document;
  JsonSyntaxError syntax;
  if (!ParseJsonText(text, &document, &syntax))
    return syntax.located ? ErrorAt(file, syntax.line, "malformed JSON: " + syntax.message)
                          : Error{file + ": error: malformed JSON: " + syntax.message};
  return document;
}

std::optional<Stage> MaliocStage(const std::string& type) {
  std::string t;
  for (char c : type) t += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (t == "fragment") return Stage::kFragment;
  if (t == "vertex") return Stage::kVertex;
  if (t == "compute") return Stage::kCompute;
  return std::nullopt;
}

}  // namespace

std::optional<double> ReferenceRow::Stat(const std::string& name) const {
  auto it = stats.find(name);
  if (it == stats.end()) return std::nullopt;
  return it->second;
}

Result<ReferenceData> ParseShaderDbCsv(const std::string& text, const std::string& file,
                                       const std::string& base_dir) {
  auto records = SplitCsv(text, file);
  if (!records) return Error{records.error()};
  if (records->empty()) return ErrorAt(file, 1, "the file is empty; expected a header row");
  const CsvRecord& header = records->front();
  std::map<std::string, size_t> column;
  for (size_t c = 0; c < header.fields.size(); ++c) {
    const std::string name = Trim(header.fields[c]);
    if (name.empty())
      return ErrorAt(file, header.line, "column " + std::to_string(c + 1) + " has no name");
    if (!column.emplace(name, c).second)
      return ErrorAt(file, header.line, "column '" + name + "' appears twice");
  }
  for (const char* required : {"path", "stage", "target"})
    if (!column.count(required))
      return ErrorAt(file, header.line,
                     std::string("the header has no '") + required +
                         "' column; a shader-db CSV needs path, stage and target");
  ReferenceData data;
  data.file = file;
  data.format = ReferenceFormat::kShaderDbCsv;
  auto get = [&](const CsvRecord& r, const char* name) -> std::string {
    auto it = column.find(name);
    return it == column.end() ? std::string() : Trim(r.fields[it->second]);
  };
  for (size_t r = 1; r < records->size(); ++r) {
    const CsvRecord& record = (*records)[r];
    if (record.fields.size() != header.fields.size())
      return ErrorAt(file, record.line,
                     "the row has " + std::to_string(record.fields.size()) +
                         " fields, the header has " + std::to_string(header.fields.size()));
    const std::string status = get(record, "status");
    if (!status.empty() && status != "ok") {
      ++data.skipped;
      continue;
    }
    ReferenceRow row;
    row.file = file;
    row.line = record.line;
    row.set = get(record, "set");
    row.shader = get(record, "path");
    row.variant = get(record, "variant");
    row.target = get(record, "target");
    if (row.shader.empty()) return ErrorAt(file, record.line, "the path is empty");
    if (row.target.empty()) return ErrorAt(file, record.line, "the target is empty");
    const std::string stage = get(record, "stage");
    std::optional<Stage> parsed = stage.empty() ? StageFromPath(row.shader) : ParseStage(stage);
    if (!parsed ||
        (*parsed != Stage::kVertex && *parsed != Stage::kFragment && *parsed != Stage::kCompute))
      return ErrorAt(file, record.line,
                     "stage '" + stage + "' is not one of vert, frag, comp (and the file name " +
                         "does not tell)");
    row.stage = *parsed;
    row.path = Resolve(base_dir, row.shader);
    for (const auto& [name, c] : column) {
      if (TextColumns().count(name)) continue;
      const std::string cell = Trim(record.fields[c]);
      if (cell.empty()) continue;
      double value = 0;
      if (!ParseNumber(cell, &value))
        return ErrorAt(file, record.line,
                       "column '" + name + "' is '" + cell + "', not a number (leave it empty " +
                           "when the compiler does not print it)");
      row.stats[name] = value;
    }
    AddTarget(&data, row.target);
    data.rows.push_back(std::move(row));
  }
  return data;
}

Result<ReferenceData> ReadShaderDbCsv(const std::string& path) {
  auto text = ReadText(path);
  if (!text) return Error{text.error()};
  return ParseShaderDbCsv(*text, path, BaseDir(path));
}

Result<ReferenceData> ParseMaliocJson(const std::string& text, const std::string& file,
                                      const std::string& base_dir) {
  auto parsed = ParseReferenceJson(text, file);
  if (!parsed) return Error{parsed.error()};
  const json& doc = *parsed;
  auto fail = [&](const std::string& pointer, const std::string& message) -> Error {
    const int line = JsonLineFinder(text, pointer).Find();
    return ErrorAt(file, line, "at " + (pointer.empty() ? "/" : pointer) + ": " + message);
  };
  if (!doc.is_object()) return fail("", "a malioc report is a JSON object");
  std::string schema_name;
  if (doc.contains("schema") && doc["schema"].is_object() && doc["schema"].contains("name") &&
      doc["schema"]["name"].is_string())
    schema_name = doc["schema"]["name"].get<std::string>();
  if (schema_name == "error") {
    std::string messages;
    for (const char* key : {"errors", "messages", "error"})
      if (doc.contains(key)) messages += doc[key].dump();
    return fail("/schema", "malioc reported an error, not a performance report" +
                               (messages.empty() ? std::string() : ": " + messages));
  }
  if (schema_name != "performance")
    return fail("/schema",
                "expected schema name \"performance\" (malioc --format json), got " +
                    (schema_name.empty() ? std::string("none") : "\"" + schema_name + "\""));
  if (!doc.contains("shaders") || !doc["shaders"].is_array())
    return fail("", "no \"shaders\" array");
  ReferenceData data;
  data.file = file;
  data.format = ReferenceFormat::kMaliocJson;
  const json& shaders = doc["shaders"];
  for (size_t s = 0; s < shaders.size(); ++s) {
    const std::string sp = "/shaders/" + std::to_string(s);
    const json& shader = shaders[s];
    if (!shader.is_object()) return fail(sp, "a shader entry is an object");
    if (!shader.contains("filename") || !shader["filename"].is_string())
      return fail(sp, "no \"filename\" string");
    const std::string filename = shader["filename"].get<std::string>();
    std::optional<Stage> stage;
    if (shader.contains("shader") && shader["shader"].is_object() &&
        shader["shader"].contains("type") && shader["shader"]["type"].is_string())
      stage = MaliocStage(shader["shader"]["type"].get<std::string>());
    if (!stage) stage = StageFromPath(filename);
    if (!stage)
      return fail(sp,
                  "no shader.type (Vertex, Fragment, Compute) and the file name "
                  "does not tell the stage");
    std::string core;
    if (shader.contains("hardware") && shader["hardware"].is_object() &&
        shader["hardware"].contains("core") && shader["hardware"]["core"].is_string())
      core = shader["hardware"]["core"].get<std::string>();
    auto read_properties = [&](const json& owner, const std::string& pointer,
                               std::map<std::string, double>* stats) -> std::optional<Error> {
      if (!owner.contains("properties")) return std::nullopt;
      const json& properties = owner["properties"];
      if (!properties.is_array()) return fail(pointer + "/properties", "properties is an array");
      for (size_t p = 0; p < properties.size(); ++p) {
        const json& prop = properties[p];
        const std::string pp = pointer + "/properties/" + std::to_string(p);
        if (!prop.is_object() || !prop.contains("name") || !prop["name"].is_string() ||
            !prop.contains("value"))
          return fail(pp, "a property is {\"name\": ..., \"value\": ...}");
        const json& value = prop["value"];
        if (value.is_boolean())
          (*stats)[prop["name"].get<std::string>()] = value.get<bool>() ? 1 : 0;
        else if (value.is_number())
          (*stats)[prop["name"].get<std::string>()] = value.get<double>();
      }
      return std::nullopt;
    };
    std::map<std::string, double> shader_stats;
    if (auto e = read_properties(shader, sp, &shader_stats)) return *e;
    if (!shader.contains("variants") || !shader["variants"].is_array() ||
        shader["variants"].empty())
      return fail(sp, "no \"variants\" array (malioc lists at least one variant per shader)");
    const json& variants = shader["variants"];
    for (size_t v = 0; v < variants.size(); ++v) {
      const std::string vp = sp + "/variants/" + std::to_string(v);
      const json& variant = variants[v];
      if (!variant.is_object()) return fail(vp, "a variant is an object");
      ReferenceRow row;
      row.file = file;
      row.line = JsonLineFinder(text, vp).Find();
      row.shader = filename;
      row.path = Resolve(base_dir, filename);
      row.stage = *stage;
      row.target = core;
      row.variant = variant.value("name", "");
      row.stats = shader_stats;
      if (auto e = read_properties(variant, vp, &row.stats)) return *e;
      if (!variant.contains("performance") || !variant["performance"].is_object())
        return fail(vp, "no \"performance\" object");
      const json& perf = variant["performance"];
      const std::string pp = vp + "/performance";
      if (!perf.contains("pipelines") || !perf["pipelines"].is_array())
        return fail(pp, "no \"pipelines\" array");
      std::vector<std::string> pipelines;
      for (size_t k = 0; k < perf["pipelines"].size(); ++k) {
        if (!perf["pipelines"][k].is_string())
          return fail(pp + "/pipelines/" + std::to_string(k), "a pipeline name is a string");
        pipelines.push_back(perf["pipelines"][k].get<std::string>());
      }
      for (const char* kind : {"total_cycles", "longest_path_cycles", "shortest_path_cycles"}) {
        const std::string kp = pp + "/" + kind;
        if (!perf.contains(kind) || perf[kind].is_null()) {
          if (std::string(kind) == "total_cycles") return fail(pp, "no \"total_cycles\"");
          continue;  // malioc leaves the longest path null when loops make it unknowable
        }
        const json& cycles = perf[kind];
        if (!cycles.is_object() || !cycles.contains("cycle_count") ||
            !cycles["cycle_count"].is_array())
          return fail(kp, "expected {\"cycle_count\": [...], \"bound_pipelines\": [...]}");
        const json& counts = cycles["cycle_count"];
        if (counts.size() != pipelines.size())
          return fail(kp + "/cycle_count", "has " + std::to_string(counts.size()) +
                                               " numbers for " + std::to_string(pipelines.size()) +
                                               " pipelines");
        double bound = -1;
        for (size_t k = 0; k < counts.size(); ++k) {
          if (counts[k].is_null()) continue;
          if (!counts[k].is_number())
            return fail(kp + "/cycle_count/" + std::to_string(k), "a cycle count is a number");
          const double c = counts[k].get<double>();
          row.stats[std::string(kind) + "." + pipelines[k]] = c;
          bound = std::max(bound, c);
        }
        if (bound >= 0) row.stats[kind] = bound;
      }
      AddTarget(&data, row.target);
      data.rows.push_back(std::move(row));
    }
  }
  return data;
}

Result<ReferenceData> ReadMaliocJson(const std::string& path) {
  auto text = ReadText(path);
  if (!text) return Error{text.error()};
  return ParseMaliocJson(*text, path, BaseDir(path));
}

Result<ReferenceData> ReadReference(const std::string& path) {
  const std::string ext = fs::path(path).extension().string();
  if (ext == ".json" || ext == ".JSON") return ReadMaliocJson(path);
  return ReadShaderDbCsv(path);
}

}  // namespace tierlint
