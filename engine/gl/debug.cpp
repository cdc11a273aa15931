#include "gl/debug.h"

#include <fmt/format.h>

#include <atomic>
#include <mutex>

#include "core/log.h"

namespace lucent {
namespace {

std::atomic<uint64_t> errorCount{0};
std::mutex lastMessageMutex;
std::string lastMessage;

void recordError(const std::string& message) {
  ++errorCount;
  {
    std::lock_guard lock(lastMessageMutex);
    lastMessage = message;
  }
  log(LogLevel::error, "GL: {}", message);
}

void GLAPIENTRY onDebugMessage(GLenum source, GLenum type, GLuint id, GLenum severity, GLsizei length,
                               const GLchar* message, const void*) {
  (void)source;
  std::string text(message, length >= 0 ? static_cast<size_t>(length) : std::char_traits<char>::length(message));
  if (type == GL_DEBUG_TYPE_ERROR) {
    recordError(fmt::format("error {}: {}", id, text));
  } else if (severity == GL_DEBUG_SEVERITY_HIGH || severity == GL_DEBUG_SEVERITY_MEDIUM) {
    if (type == GL_DEBUG_TYPE_PUSH_GROUP || type == GL_DEBUG_TYPE_POP_GROUP) return;
    log(LogLevel::debug, "GL: {}", text);
  }
}

}  // namespace

void installDebugCallback(bool synchronous) {
  GLint flags = 0;
  glGetIntegerv(GL_CONTEXT_FLAGS, &flags);
  if (!(flags & GL_CONTEXT_FLAG_DEBUG_BIT)) return;
  glEnable(GL_DEBUG_OUTPUT);
  if (synchronous) glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
  glDebugMessageCallback(onDebugMessage, nullptr);
  // Notifications (buffer placement hints and similar) are noise; errors and warnings stay on.
  glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DEBUG_SEVERITY_NOTIFICATION, 0, nullptr, GL_FALSE);
}

uint64_t glErrorCount() { return errorCount.load(); }

const std::string& lastGlErrorMessage() {
  std::lock_guard lock(lastMessageMutex);
  return lastMessage;
}

void checkGlError(const char* where) {
  for (GLenum error = glGetError(); error != GL_NO_ERROR; error = glGetError())
    recordError(fmt::format("glGetError 0x{:04x} at {}", error, where));
}

void labelObject(GLenum identifier, GLuint name, std::string_view label) {
  glObjectLabel(identifier, name, static_cast<GLsizei>(label.size()), label.data());
}

DebugGroup::DebugGroup(std::string_view name) {
  glPushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, 0, static_cast<GLsizei>(name.size()), name.data());
}

DebugGroup::~DebugGroup() { glPopDebugGroup(); }

}  // namespace lucent
