#include "core/stderr_capture.h"

#include <unistd.h>

#include <cstdint>

#if defined(__SANITIZE_ADDRESS__)
#define LUCENT_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define LUCENT_ASAN 1
#endif
#endif
#ifdef LUCENT_ASAN
#include <sanitizer/common_interface_defs.h>
#endif

namespace lucent {

std::string oneLine(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '\n' || c == '\r') {
      if (!out.empty() && out.back() != ' ') out += "; ";
    } else {
      out += c;
    }
  }
  while (!out.empty() && (out.back() == ' ' || out.back() == ';')) out.pop_back();
  return out.size() > 300 ? out.substr(0, 300) + "..." : out;
}

namespace {
// The sanitizers write their reports to this descriptor (UndefinedBehaviorSanitizer's too: they share it).
void reportTo([[maybe_unused]] int descriptor) {
#ifdef LUCENT_ASAN
  __sanitizer_set_report_fd(reinterpret_cast<void*>(static_cast<intptr_t>(descriptor)));
#endif
}
}  // namespace

StderrCapture::StderrCapture() {
  std::fflush(stderr);
  file_ = std::tmpfile();
  saved_ = file_ ? dup(STDERR_FILENO) : -1;
  if (saved_ >= 0) {
    reportTo(saved_);
    dup2(fileno(file_), STDERR_FILENO);
  } else if (file_) {
    std::fclose(file_);  // no capture: stderr stays as it is
    file_ = nullptr;
  }
}

StderrCapture::~StderrCapture() { text(); }

std::string StderrCapture::text() {
  if (saved_ < 0) return captured_;
  std::fflush(stderr);
  dup2(saved_, STDERR_FILENO);
  reportTo(STDERR_FILENO);
  close(saved_);
  saved_ = -1;
  std::rewind(file_);
  char buffer[512];
  size_t n = std::fread(buffer, 1, sizeof(buffer), file_);
  std::fclose(file_);
  file_ = nullptr;
  captured_ = oneLine(std::string(buffer, n));
  return captured_;
}

}  // namespace lucent
