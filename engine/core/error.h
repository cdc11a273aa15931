// Error policy: assertions (LUCENT_ASSERT) for programming errors; lucent::Error for runtime failures the user can
// cause (bad files, bad settings, missing GL features). An Error's message is one line that names the file or
// setting and the problem, ready to print as is.
#pragma once

#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace lucent {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

template <class... Args>
[[noreturn]] void fail(fmt::format_string<Args...> format, Args&&... args) {
  throw Error(fmt::format(format, std::forward<Args>(args)...));
}

[[noreturn]] inline void assertionFailed(const char* expression, const char* file, int line) {
  std::fprintf(stderr, "lucent: assertion failed: %s (%s:%d)\n", expression, file, line);
  std::abort();
}

}  // namespace lucent

#define LUCENT_ASSERT(expression) \
  ((expression) ? static_cast<void>(0) : ::lucent::assertionFailed(#expression, __FILE__, __LINE__))
