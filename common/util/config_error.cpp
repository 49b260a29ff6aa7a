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

void require_in_range(const std::string& context, const std::string& field, double value,
                      double lo, double hi) {
  std::ostringstream what;
  what << "finite and in [" << lo << ", " << hi << "]";
  require(std::isfinite(value) && value >= lo && value <= hi, context, field, value, what.str());
}

}  // namespace mact::common
