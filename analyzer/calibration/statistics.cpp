#include "calibration/statistics.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>

namespace tierlint {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double Pearson(const std::vector<double>& a, const std::vector<double>& b) {
  const size_t n = a.size();
  if (n < 2 || b.size() != n) return kNaN;
  const double mean_a = std::accumulate(a.begin(), a.end(), 0.0) / n;
  const double mean_b = std::accumulate(b.begin(), b.end(), 0.0) / n;
  double cov = 0, var_a = 0, var_b = 0;
  for (size_t i = 0; i < n; ++i) {
    cov += (a[i] - mean_a) * (b[i] - mean_b);
    var_a += (a[i] - mean_a) * (a[i] - mean_a);
    var_b += (b[i] - mean_b) * (b[i] - mean_b);
  }
  if (var_a <= 0 || var_b <= 0) return kNaN;
  return cov / std::sqrt(var_a * var_b);
}

}  // namespace

std::vector<double> FractionalRanks(const std::vector<double>& values) {
  const size_t n = values.size();
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return values[a] < values[b]; });
  std::vector<double> ranks(n);
  for (size_t i = 0; i < n;) {
    size_t j = i;
    while (j + 1 < n && values[order[j + 1]] == values[order[i]]) ++j;
    const double rank = (static_cast<double>(i + 1) + static_cast<double>(j + 1)) / 2.0;
    for (size_t k = i; k <= j; ++k) ranks[order[k]] = rank;
    i = j + 1;
  }
  return ranks;
}

double SpearmanRho(const std::vector<double>& model, const std::vector<double>& reference) {
  if (model.size() != reference.size()) return kNaN;
  return Pearson(FractionalRanks(model), FractionalRanks(reference));
}

double RelativeError(double model, double reference) {
  return std::fabs(model - reference) / std::max(std::fabs(reference), 1.0);
}

double Median(std::vector<double> values) {
  if (values.empty()) return kNaN;
  const size_t mid = values.size() / 2;
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(mid);
  std::nth_element(values.begin(), middle, values.end());
  const double upper = values[mid];
  if (values.size() % 2) return upper;
  const double lower = *std::max_element(values.begin(), middle);
  return (lower + upper) / 2.0;
}

Agreement Compare(const std::vector<double>& model, const std::vector<double>& reference) {
  Agreement a;
  a.count = std::min(model.size(), reference.size());
  if (a.count == 0) {
    a.spearman = a.median_rel_error = a.median_ratio = a.mean_abs_log_ratio = kNaN;
    return a;
  }
  std::vector<double> errors, ratios;
  double log_sum = 0;
  for (size_t i = 0; i < a.count; ++i) {
    errors.push_back(RelativeError(model[i], reference[i]));
    if (model[i] > 0 && reference[i] > 0) {
      ratios.push_back(model[i] / reference[i]);
      log_sum += std::fabs(std::log(model[i] / reference[i]));
    }
  }
  a.spearman = SpearmanRho(model, reference);
  a.median_rel_error = Median(errors);
  a.median_ratio = Median(ratios);
  a.mean_abs_log_ratio = ratios.empty() ? kNaN : log_sum / ratios.size();
  return a;
}

}  // namespace tierlint
