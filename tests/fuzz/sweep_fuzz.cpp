// A bench sweep file's text: parsed, and every point's settings built, or refused with an Error.
#include <cstdint>
#include <string>

#include "core/error.h"
#include "sweep.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    lucent::app::Sweep sweep =
        lucent::app::parseSweepText(std::string(reinterpret_cast<const char*>(data), size), "fuzz.json");
    for (size_t i = 0; i < sweep.points.size() && i < 64; ++i) lucent::app::pointSettings(sweep, i, {});
  } catch (const lucent::Error&) {
  }
  return 0;
}
