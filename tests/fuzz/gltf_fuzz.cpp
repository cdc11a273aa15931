// A .gltf or .glb file from memory: it loads into a scene or is refused with an Error; anything else (a crash, a
// sanitizer report, another exception) is a finding. External uris resolve inside an empty folder.
#include <cstdint>
#include <string>

#include "core/error.h"
#include "core/log.h"
#include "scene/gltf_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  lucent::logLevel() = lucent::LogLevel::error;  // the repairs' warnings would fill the log, not find anything
  try {
    lucent::loadGltfFromMemory(std::string(reinterpret_cast<const char*>(data), size), "fuzz.gltf", "/nonexistent");
  } catch (const lucent::Error&) {
  }
  return 0;
}
