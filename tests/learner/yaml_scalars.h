#pragma once
/// Test helper: YAML scalars compared as a config reader sees them.
///   same_scalar("2.0e-5", "0.00002") == true

#include <exception>
#include <string>

namespace mact::learner::testing {

/// Scalars are equal as text, or as numbers when both read as one (2.0e-5 == 0.00002).
inline bool same_scalar(const std::string& a, const std::string& b) {
  if (a == b) return true;
  try {
    std::size_t used_a = 0;
    std::size_t used_b = 0;
    const double x = std::stod(a, &used_a);
    const double y = std::stod(b, &used_b);
    return used_a == a.size() && used_b == b.size() && x == y;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace mact::learner::testing
