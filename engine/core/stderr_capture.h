// What libraries print to stderr themselves, caught for one line of Lucent's.
#pragma once

#include <cstdio>
#include <string>

namespace lucent {

// Lines joined by "; ", at most 300 characters: what a library wrote, for one line of Lucent's.
std::string oneLine(const std::string& text);

// While it lives, stderr goes to an anonymous file; text() gives back what was written, as one line, and restores
// stderr. Some decoders (libpng through OpenImageIO's PNG reader) print their own "libpng error:" lines before
// Lucent's, which names the file. Single-threaded use: nothing else may write to stderr meanwhile.
// In a build with AddressSanitizer the sanitizer's reports still go to the real stderr (a report is the last thing
// the process writes, and it would otherwise be lost in the file).
class StderrCapture {
 public:
  StderrCapture();
  StderrCapture(const StderrCapture&) = delete;
  StderrCapture& operator=(const StderrCapture&) = delete;
  ~StderrCapture();
  // What was written since the capture began, its lines joined by "; " (at most 300 characters); restores stderr.
  std::string text();

 private:
  FILE* file_ = nullptr;
  int saved_ = -1;
  std::string captured_;
};

}  // namespace lucent
