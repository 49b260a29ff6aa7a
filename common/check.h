#pragma once
/// Always-on checks for programmer errors.
///
///   MACT_CHECK(n > 0) << "n = " << n;
///
/// On failure prints file:line, the condition and the streamed message to
/// stderr and aborts. Not for user errors (config, CLI, files): those throw
/// mact::common::ConfigError (or std::runtime_error) with a message naming the
/// field and value.

#include <cstdlib>
#include <iostream>
#include <sstream>

namespace mact::common::detail {

class CheckFailure {
 public:
  CheckFailure(const char* file, int line, const char* condition) {
    stream_ << file << ":" << line << ": check failed: " << condition << " ";
  }
  CheckFailure(const CheckFailure&) = delete;
  CheckFailure& operator=(const CheckFailure&) = delete;
  [[noreturn]] ~CheckFailure() {
    std::cerr << stream_.str() << std::endl;
    std::abort();
  }
  template <typename T>
  CheckFailure& operator<<(const T& value) {
    stream_ << value;
    return *this;
  }

 private:
  std::ostringstream stream_;
};

// Lets `MACT_CHECK(c) << x` compile as a void expression in the false branch.
struct Voidify {
  void operator&(const CheckFailure&) {}
};

}  // namespace mact::common::detail

#define MACT_CHECK(condition)                        \
  (condition) ? static_cast<void>(0)                 \
              : ::mact::common::detail::Voidify() &  \
                    ::mact::common::detail::CheckFailure(__FILE__, __LINE__, #condition)
