#include "frontend/variants.h"

#include <algorithm>
#include <sstream>

namespace tierlint {

std::vector<VariantAxis> FindPragmaAxes(const std::string& source) {
  std::vector<VariantAxis> axes;
  std::istringstream in(source);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    std::istringstream words(line);
    std::string hash, pragma, kind;
    words >> hash;
    if (hash == "#pragma") {
      words >> kind;
    } else if (hash == "#") {
      words >> pragma >> kind;
      if (pragma != "pragma") continue;
    } else {
      continue;
    }
    if (kind != "multi_compile" && kind != "shader_feature" && kind != "multi_compile_local" &&
        kind != "shader_feature_local")
      continue;
    VariantAxis axis;
    axis.origin = "pragma";
    axis.line = number;
    std::string keyword;
    while (words >> keyword) {
      if (keyword.rfind("//", 0) == 0) break;
      axis.keywords.push_back(keyword);
    }
    // shader_feature X alone means "_ X": the feature is optional.
    if (kind.rfind("shader_feature", 0) == 0 && axis.keywords.size() == 1)
      axis.keywords.insert(axis.keywords.begin(), "_");
    if (!axis.keywords.empty()) axes.push_back(std::move(axis));
  }
  return axes;
}

VariantAxis ParseVariantAxis(const std::string& text, const std::string& origin) {
  VariantAxis axis;
  axis.origin = origin;
  std::stringstream in(text);
  std::string keyword;
  while (std::getline(in, keyword, ',')) {
    while (!keyword.empty() && keyword.front() == ' ') keyword.erase(keyword.begin());
    while (!keyword.empty() && keyword.back() == ' ') keyword.pop_back();
    if (!keyword.empty()) axis.keywords.push_back(keyword);
  }
  return axis;
}

void AddUserAxis(VariantAxis axis, std::vector<VariantAxis>* axes) {
  if (axis.keywords.empty()) return;
  auto has = [](const VariantAxis& a, const std::string& keyword) {
    return std::find(a.keywords.begin(), a.keywords.end(), keyword) != a.keywords.end();
  };
  const bool only_none = std::all_of(axis.keywords.begin(), axis.keywords.end(),
                                     [](const std::string& k) { return k == "_"; });
  for (VariantAxis& existing : *axes) {
    if (only_none) break;
    const bool inside = std::all_of(axis.keywords.begin(), axis.keywords.end(),
                                    [&](const std::string& k) { return has(existing, k); });
    if (!inside) continue;
    existing.keywords = axis.keywords;
    existing.origin += " narrowed by the " + axis.origin;
    return;
  }
  axes->push_back(std::move(axis));
}

Result<std::vector<Variant>> ExpandVariants(const std::vector<VariantAxis>& axes,
                                            size_t max_variants) {
  // Count first, saturating, so a huge product is an error, not an allocation.
  double count = 1;
  std::string shape;
  for (const VariantAxis& axis : axes) {
    count *= static_cast<double>(axis.keywords.size());
    shape += (shape.empty() ? "" : " x ") + std::to_string(axis.keywords.size());
  }
  if (count > static_cast<double>(max_variants)) {
    std::ostringstream message;
    message.precision(0);
    message << std::fixed << count << " variants (" << axes.size() << " axes: " << shape
            << ") is over --max-variants " << max_variants
            << "; narrow them with --variant or the config's \"variants\", or raise --max-variants";
    return Error{message.str()};
  }
  std::vector<Variant> variants{Variant{}};
  for (const VariantAxis& axis : axes) {
    std::vector<Variant> next;
    next.reserve(variants.size() * axis.keywords.size());
    for (const Variant& v : variants) {
      for (const std::string& keyword : axis.keywords) {
        Variant w = v;
        if (keyword != "_") {
          w.defines.push_back(keyword);
          w.name += (w.name.empty() ? "" : "+") + keyword;
        }
        next.push_back(std::move(w));
      }
    }
    variants = std::move(next);
  }
  return variants;
}

}  // namespace tierlint
