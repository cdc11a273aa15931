// A settings file's text, and each of its lines as a --set assignment: applied or refused with an Error.
#include <cstdint>
#include <sstream>
#include <string>

#include "core/error.h"
#include "render/settings.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  lucent::Settings settings;
  try {
    lucent::applySettingsJson(settings, text, "fuzz.json");
  } catch (const lucent::Error&) {
  }
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    try {
      lucent::applySetting(settings, line);
    } catch (const lucent::Error&) {
    }
  }
  return 0;
}
