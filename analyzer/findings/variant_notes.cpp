#include "findings/variant_notes.h"

#include <algorithm>

namespace tierlint {

std::string VariantsNote(const std::vector<std::string>& names, size_t variant_count) {
  std::string list;
  for (const std::string& name : names) {
    if (!list.empty()) list += ", ";
    list += name.empty() ? "the one without keywords" : name;
  }
  return std::string(names.size() == 1 ? "in variant " : "in variants ") + list + " (" +
         std::to_string(names.size()) + " of " + std::to_string(variant_count) + ")";
}

std::vector<Diagnostic> DiagnosticsOnce(
    const std::vector<std::pair<std::string, std::vector<Diagnostic>>>& per_variant) {
  std::vector<std::pair<Diagnostic, std::vector<std::string>>> once;
  for (const auto& [variant, diagnostics] : per_variant) {
    for (const Diagnostic& diagnostic : diagnostics) {
      auto same = std::find_if(once.begin(), once.end(), [&](const auto& seen) {
        return SameDiagnostic(seen.first, diagnostic);
      });
      if (same == once.end())
        once.push_back({diagnostic, {variant}});
      else if (same->second.back() != variant)
        same->second.push_back(variant);
    }
  }
  std::vector<Diagnostic> out;
  for (auto& [diagnostic, variants] : once) {
    if (variants.size() < per_variant.size())
      diagnostic.notes.push_back(VariantsNote(variants, per_variant.size()));
    out.push_back(std::move(diagnostic));
  }
  return out;
}

}  // namespace tierlint
