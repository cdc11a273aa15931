#include "core/stderr_capture.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <vector>

#if defined(__SANITIZE_ADDRESS__)
#define LUCENT_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define LUCENT_TEST_ASAN 1
#endif
#endif

namespace lucent {
namespace {

TEST(StderrCapture, WhatALibraryPrintsBecomesOneLineAndStderrComesBack) {
  testing::internal::CaptureStderr();
  {
    StderrCapture capture;
    std::fprintf(stderr, "libpng warning: iCCP: known incorrect sRGB profile\n");
    (void)!write(STDERR_FILENO, "libpng error: IDAT: CRC error\n", 30);  // unbuffered, as a C library may write
    EXPECT_EQ(capture.text(), "libpng warning: iCCP: known incorrect sRGB profile; libpng error: IDAT: CRC error");
    std::fprintf(stderr, "after\n");
  }
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "after\n");
}

TEST(StderrCapture, LongOutputIsCutTo300Characters) {
  std::string line = oneLine(std::string(1000, 'x'));
  EXPECT_EQ(line, std::string(300, 'x') + "...");
}

#ifdef LUCENT_TEST_ASAN
// A heap overflow inside a decoder while its stderr is captured: the sanitizer's report must reach the real stderr,
// not the capture's file, which nothing reads once the process dies.
void overflowWhileCaptured() {
  StderrCapture capture;
  std::vector<char> buffer(16);
  volatile char* bytes = buffer.data();
  volatile size_t past = buffer.size() + 16;
  std::fprintf(stderr, "a decoder's own line\n");
  bytes[past] = 1;
}

TEST(StderrCaptureDeathTest, ASanitizerReportStillReachesStderr) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_DEATH(overflowWhileCaptured(), "heap-buffer-overflow");
}
#endif

}  // namespace
}  // namespace lucent
