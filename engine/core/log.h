// Minimal logging to stderr. Messages for the user (errors) go through Error instead.
#pragma once

#include <fmt/format.h>

#include <cstdio>

namespace lucent {

enum class LogLevel { debug, info, warning, error };

LogLevel& logLevel();

template <class... Args>
void log(LogLevel level, fmt::format_string<Args...> format, Args&&... args) {
  if (level < logLevel()) return;
  static constexpr const char* prefixes[] = {"debug: ", "", "warning: ", "error: "};
  std::fprintf(stderr, "lucent: %s%s\n", prefixes[static_cast<int>(level)],
               fmt::format(format, std::forward<Args>(args)...).c_str());
}

}  // namespace lucent
