#pragma once
/// Nearest-rank percentiles for latency reports (the gateway's pose-in to
/// command-out, the actor's policy publish -> applied).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace mact::common {

/// The p-th percentile (0..100) of `values`, nearest rank; 0 for none.
inline double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double rank = std::ceil(p / 100.0 * static_cast<double>(values.size()));
  const auto index = static_cast<std::size_t>(std::clamp(rank, 1.0, static_cast<double>(values.size()))) - 1;
  return values[index];
}

}  // namespace mact::common
