#include "reports/findings_text.h"

#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "core/file_io.h"
#include "reports/report_tools.h"
#include "reports/source_root.h"

namespace tierlint {
namespace {

std::string LineOf(const std::string& file, int line, SourceRoot* sources,
                   std::map<std::string, std::vector<std::string>>* cache) {
  auto it = cache->find(file);
  if (it == cache->end()) {
    const std::string path = sources ? sources->Find(file) : file;
    it = cache->emplace(file, path.empty() ? std::vector<std::string>() : ReadLines(path)).first;
  }
  if (line < 1 || line > static_cast<int>(it->second.size())) return {};
  return it->second[line - 1];
}

const char* SeverityColor(const std::string& severity) {
  if (severity == "error") return "\033[1;31m";
  if (severity == "warning") return "\033[1;35m";
  return "\033[1;36m";
}

}  // namespace

std::string RenderFindings(const Json& report, bool color, SourceRoot* sources) {
  std::ostringstream out;
  std::map<std::string, std::vector<std::string>> source_lines;
  const char* bold = color ? "\033[1m" : "";
  const char* reset = color ? "\033[0m" : "";
  const char* green = color ? "\033[1;32m" : "";
  std::map<std::string, int> by_severity;
  for (const Json& f : ArrayMember(report, "findings")) {
    const std::string severity = f.at("severity").get<std::string>();
    ++by_severity[severity];
    const std::string file = f.at("file").get<std::string>();
    const int line = f.at("line").get<int>();
    const int column = f.at("column").get<int>();
    out << bold << file;
    if (line > 0) out << ":" << line;
    if (line > 0 && column > 0) out << ":" << column;
    out << ": " << reset << (color ? SeverityColor(severity) : "") << severity << ":" << reset
        << bold << " " << f.at("message").get<std::string>() << " ["
        << f.at("rule").get<std::string>() << "]" << reset << "\n";
    const std::string text = LineOf(file, line, sources, &source_lines);
    if (!text.empty()) {
      out << text << "\n";
      std::string caret;
      for (int i = 1; i < column && i <= static_cast<int>(text.size()); ++i)
        caret += text[i - 1] == '\t' ? '\t' : ' ';
      out << green << caret << "^" << reset << "\n";
    }
    for (const Json& note : f.at("notes")) out << "  note: " << note.get<std::string>() << "\n";
    const Json& variants = f.at("variants");
    if (variants.size() > 1 || (variants.size() == 1 && !variants[0].get<std::string>().empty())) {
      std::string list;
      for (const Json& v : variants)
        list += (list.empty() ? "" : ", ") +
                (v.get<std::string>().empty() ? std::string("(no keyword)") : v.get<std::string>());
      out << "  note: in variant(s) " << list << "\n";
    }
  }
  // Summary.
  std::set<std::string> files;
  size_t variants = 0, failed = 0;
  std::map<std::string, std::pair<double, std::string>> worst_by_tier;
  for (const Json& input : report.at("inputs")) {
    files.insert(input.at("file").get<std::string>());
    ++variants;
    if (input.at("status") != "ok") ++failed;
    if (!input.contains("gpus")) continue;
    for (const Json& g : input.at("gpus")) {
      // A GPU that cannot run the shader has no frame share worth naming.
      if (g.at("budget").is_null() || !g.value("unsupported", Json(nullptr)).is_null()) continue;
      const double share = g.at("budget").at("frame_share").get<double>();
      auto& worst = worst_by_tier[g.at("tier").get<std::string>()];
      if (share > worst.first)
        worst = {share, InputLabel(input) + " on " + g.at("id").get<std::string>()};
    }
  }
  out << files.size() << " file(s), " << variants << " variant(s)";
  if (failed) out << " (" << failed << " failed)";
  out << ": " << by_severity["error"] << " error(s), " << by_severity["warning"] << " warning(s), "
      << by_severity["note"] << " note(s)\n";
  for (const char* tier : {"low", "mid", "high"}) {
    auto it = worst_by_tier.find(tier);
    if (it == worst_by_tier.end()) continue;
    char share[32];
    std::snprintf(share, sizeof share, "%.0f%%", it->second.first * 100);
    out << "worst " << tier << "-tier variant: " << it->second.second << " (" << share
        << " of the fragment budget)\n";
  }
  return out.str();
}

}  // namespace tierlint
