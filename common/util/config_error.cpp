#include "common/util/config_error.h"

#include <cmath>
#include <sstream>

namespace mact::common {

void require(bool ok, const std::string& context, const std::string& field, double value,
             const std::string& what) {
  if (ok) return;
  std::ostringstream out;
  out << context << (context.empty() ? "" : ".") << field << " = " << value << ": must be "
      << what;
  throw ConfigError(out.str());
}

void require_positive(const std::string& context, const std::string& field, double value) {
  require(std::isfinite(value) && value > 0.0, context, field, value, "finite and > 0");
}

void require_non_negative(const std::string& context, const std::string& field, double value) {
  require(std::isfinite(value) && value >= 0.0, context, field, value, "finite and >= 0");
}

void require_cpu_list(const std::string& context, const std::string& field, const std::vector<int>& cpus) {
  for (std::size_t i = 0; i < cpus.size(); ++i) {
    require(cpus[i] >= 0 && cpus[i] <= 1023, context, field, cpus[i], "CPU numbers in [0, 1023]");
    for (std::size_t j = 0; j < i; ++j) require(cpus[i] != cpus[j], context, field, cpus[i], "each CPU once");
  }
}

void require_in_range(const std::string& context, const std::string& field, double value,
                      double lo, double hi) {
  std::ostringstream what;
  what << "finite and in [" << lo << ", " << hi << "]";
  require(std::isfinite(value) && value >= lo && value <= hi, context, field, value, what.str());
}

}  // namespace mact::common
