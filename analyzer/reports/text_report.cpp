#include "reports/text_report.h"

#include <algorithm>
#include <cstdio>

#include "core/format.h"
#include "reports/report_tools.h"

namespace tierlint {
namespace {

std::string Pad(const std::string& s, size_t width, bool right = false) {
  if (s.size() >= width) return s;
  return right ? std::string(width - s.size(), ' ') + s : s + std::string(width - s.size(), ' ');
}

char BoundLetter(const std::string& bound) {
  return bound == "tex" ? 'T' : bound == "varying" ? 'V' : 'A';
}

// The entry whose scores `input` shares: itself, or the variant it is
// identical_to (same preprocessed text, so not compiled again and without gpus).
const Json& ScoredEntry(const Json& report, const Json& input) {
  if (!input.contains("identical_to")) return input;
  const Json& twin = input.at("identical_to");
  for (const Json& other : report.at("inputs"))
    if (other.at("file") == twin.at("file") &&
        other.at("variant").at("name") == twin.at("variant") && !other.contains("identical_to"))
      return other;
  return input;
}

template <typename Cell>
std::string Table(const Json& report, const std::string& title, Cell cell) {
  const Json& models = report.at("models");
  // As wide as the longest label, title included: a wider row would push its
  // cells out from under their headers.
  size_t label_width = std::max<size_t>(8, title.size());
  for (const Json& input : report.at("inputs"))
    label_width = std::max(label_width, InputLabel(input).size());
  std::string out = Pad(title, label_width);
  std::vector<size_t> widths;
  for (const Json& m : models) {
    size_t w = std::max<size_t>(9, m.at("id").get<std::string>().size() + 1);
    widths.push_back(w);
    out += Pad(m.at("id").get<std::string>(), w, true);
  }
  out += "\n";
  for (const Json& entry : report.at("inputs")) {
    out += Pad(InputLabel(entry), label_width);
    const Json& input = ScoredEntry(report, entry);
    if (!input.contains("gpus")) {
      out += "  " + input.at("status").get<std::string>() + "\n";
      continue;
    }
    const Json& gpus = input.at("gpus");
    for (size_t i = 0; i < gpus.size() && i < widths.size(); ++i)
      out += Pad(cell(input, gpus[i]), widths[i], true);
    out += "\n";
  }
  return out;
}

}  // namespace

std::string RenderMatrix(const Json& report) {
  bool any_inexact = false;
  std::string out = Table(report, "cycles/fragment", [&](const Json& input, const Json& g) {
    const Json& longest = g.at("cycles").at("longest");
    std::string cell = FormatFixed(longest.at("total").get<double>(), 1) +
                       BoundLetter(longest.at("bound").get<std::string>());
    // A loop of unknown trip count is counted once: the number is a floor.
    if (input.contains("profile") && !input.at("profile").value("longest_exact", true)) {
      cell += "+";
      any_inexact = true;
    }
    if (g.contains("unsupported") && !g.at("unsupported").is_null()) return cell + "x";
    if (!g.at("budget").is_null() && !g.at("budget").at("pass").get<bool>()) cell += "!";
    return cell;
  });
  out +=
      "\nlongest-path cycles per fragment per core (per vertex for .vert): the instructions one\n"
      "thread issues (below) over the threads a core issues per clock; A = ALU-bound,\n"
      "T = texture-bound, V = varying-bound; ! = over the tier budget; x = the GPU cannot run\n"
      "the shader as written (gpus[].unsupported says why): its cost is the cost of a port\n";
  if (any_inexact)
    out += "+ = at least: a loop with an unknown trip count is counted as one iteration\n";
  out += "\n";
  out += Table(report, "instructions/thread", [](const Json&, const Json& g) {
    if (!g.contains("instructions")) return std::string("-");
    return FormatFixed(g.at("instructions").at("longest").get<double>(), 1);
  });
  out +=
      "\nlongest-path instructions per thread in each GPU's compiler unit\n"
      "(gpus[].instructions.unit: lima words, Midgard bundles, ir3 slots; estimated issue slots\n"
      "on GPUs without a reference compiler)\n";
  return out;
}

std::string RenderBaselineTable(const Json& report) {
  std::string out = Table(report, "% of baseline", [](const Json&, const Json& g) {
    if (!g.contains("percent_of_baseline")) return std::string("-");
    const bool unsupported = g.contains("unsupported") && !g.at("unsupported").is_null();
    return FormatFixed(g.at("percent_of_baseline").get<double>(), 0) + "% " +
           BoundLetter(g.at("bound").get<std::string>()) + (unsupported ? "x" : "");
  });
  out += "\nbaseline: " + report.value("baseline", std::string()) +
         "; cost = estimated longest-path cycles; A/T/V = the bound unit; x = the GPU cannot run\n"
         "the shader as written (GLSL ES 3.00, desktop or Vulkan GLSL on OpenGL ES 2.0, compute\n"
         "below ES 3.1, an explicit-LOD cube read without GL_EXT_shader_texture_lod): the cost\n"
         "of a port\n";
  out += "\nregisters (peak, model units) / threads in flight\n";
  out += Table(report, "registers", [](const Json&, const Json& g) {
    std::string cell = FormatFixed(g.at("registers").at("peak").get<double>(), 0);
    if (g.at("occupancy").at("threads").get<int>() > 0)
      cell += "/" + std::to_string(g.at("occupancy").at("threads").get<int>());
    if (g.at("registers").at("spills").get<bool>()) cell += "s";
    return cell;
  });
  out += "\ns = spills past the register file\n";
  return out;
}

std::string RenderModels(const Json& models) {
  // Columns as wide as their longest value (model names run to 40 characters).
  size_t id_width = 4, name_width = 6;
  for (const Json& m : models) {
    id_width = std::max(id_width, m.at("id").get<std::string>().size() + 2);
    name_width = std::max(name_width, m.at("name").get<std::string>().size() + 2);
  }
  std::string out = Pad("id", id_width) + Pad("name", name_width) + Pad("vendor", 13) +
                    Pad("tier", 6) + Pad("ES", 5) + Pad("ALU", 13) + "fragment precision\n";
  for (const Json& m : models)
    out += Pad(m.at("id").get<std::string>(), id_width) +
           Pad(m.at("name").get<std::string>(), name_width) +
           Pad(m.at("vendor").get<std::string>(), 13) + Pad(m.at("tier").get<std::string>(), 6) +
           Pad(m.at("gles").get<std::string>(), 5) + Pad(m.at("alu").get<std::string>(), 13) +
           m.at("fragment_precision").get<std::string>() + "\n";
  return out;
}

}  // namespace tierlint
