#include "calibration/calibration_report.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/format.h"
#include "core/json.h"

namespace tierlint {

std::string FormatPercent(double fraction) {
  if (!std::isfinite(fraction)) return "n/a";
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(fraction < 0.1 ? 1 : 0);
  s << fraction * 100 << "%";
  return s.str();
}

std::string FormatFixedOrNa(double v, int digits) {
  return std::isfinite(v) ? FormatFixed(v, digits) : "n/a";
}

std::string FormatShort(double v) {
  if (!std::isfinite(v)) return "n/a";
  std::ostringstream s;
  s << Number(v).dump();
  return s.str();
}

std::vector<std::string> ShaderHints(const ShaderResult& s) {
  std::vector<std::string> hints;
  const ModelNumbers& n = s.after;
  if (std::isfinite(s.ref_spills) && s.ref_spills > 0)
    hints.push_back("the compiler spilled (" + FormatShort(s.ref_spills) +
                    "); spill code is not in the model's cycles");
  if (n.registers_peak > n.registers)
    hints.push_back("model register peak " + FormatShort(n.registers_peak) + " over the file " +
                    FormatShort(n.registers));
  if (s.dependent_fetches > 0)
    hints.push_back(FormatShort(s.dependent_fetches) + " dependent fetches");
  if (s.cube_fetches > 0) hints.push_back(FormatShort(s.cube_fetches) + " cube fetches");
  if (n.complex >= 8) hints.push_back(FormatShort(n.complex) + " complex ops");
  if (s.fp16_share > 0 && s.fp16_share < 1)
    hints.push_back(FormatPercent(s.fp16_share) + " of the ALU work relaxed (fp16)");
  if (n.tex > n.alu && n.tex > 0) hints.push_back("texture-bound in the model");
  return hints;
}

std::vector<const ShaderResult*> WorstShaders(const CalibrationReport& report,
                                              const GroupReport& group, size_t count) {
  std::vector<const ShaderResult*> rows;
  for (const ShaderResult& s : report.shaders)
    if (s.target == group.target && s.stage == group.stage && s.error.empty() &&
        std::isfinite(s.ref_cycles))
      rows.push_back(&s);
  auto error = [&](const ShaderResult* s) {
    return RelativeError(report.fitted ? s->after.cycles : s->before.cycles, s->ref_cycles);
  };
  std::stable_sort(rows.begin(), rows.end(), [&](const ShaderResult* a, const ShaderResult* b) {
    return error(a) > error(b);
  });
  if (rows.size() > count) rows.resize(count);
  return rows;
}

}  // namespace tierlint
