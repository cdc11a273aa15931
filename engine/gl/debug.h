// KHR_debug plumbing: the message callback, a per-process count of GL errors it reported, labels, and debug groups.
// Tests read glErrorCount() before and after each test: any error reported by the driver fails that test.
#pragma once

#include <epoxy/gl.h>

#include <cstdint>
#include <string>
#include <string_view>

namespace lucent {

void installDebugCallback(bool synchronous);
uint64_t glErrorCount();                  // KHR_debug messages of type ERROR plus glGetError() hits seen so far
const std::string& lastGlErrorMessage();  // the most recent such message, for test failure output
void checkGlError(const char* where);     // polls glGetError() and counts/logs what it finds

void labelObject(GLenum identifier, GLuint name, std::string_view label);

class DebugGroup {
 public:
  explicit DebugGroup(std::string_view name);
  ~DebugGroup();
  DebugGroup(const DebugGroup&) = delete;
  DebugGroup& operator=(const DebugGroup&) = delete;
};

}  // namespace lucent
