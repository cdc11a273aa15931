// Image bytes as a glTF image carries them: decoded or refused with an Error.
#include <cstdint>

#include "core/error.h"
#include "scene/image_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    lucent::decodeImage(data, size, "fuzz.png");
  } catch (const lucent::Error&) {
  }
  return 0;
}
