#include "core/log.h"

namespace lucent {

LogLevel& logLevel() {
  static LogLevel level = LogLevel::info;
  return level;
}

}  // namespace lucent
