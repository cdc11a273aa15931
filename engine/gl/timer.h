// GPU timers per pass: GL_TIME_ELAPSED queries in a ring, read back a few frames later so the CPU never waits on
// the GPU. Each pass's history keeps every resolved sample so callers can take medians.
#pragma once

#include <epoxy/gl.h>

#include <array>
#include <chrono>
#include <map>
#include <string>
#include <vector>

namespace lucent::gl {

class GpuTimers {
 public:
  static constexpr int kLatency = 4;  // frames between issuing a query and reading it

  GpuTimers();
  ~GpuTimers();
  GpuTimers(const GpuTimers&) = delete;
  GpuTimers& operator=(const GpuTimers&) = delete;

  void beginFrame();                    // resolves queries issued kLatency frames ago
  void begin(const std::string& pass);  // GL_TIME_ELAPSED queries do not nest: passes are sequential
  void end();
  void finish();  // waits for and resolves every outstanding query (end of a run)

  // Milliseconds for every resolved frame of each pass, in pass order of first appearance.
  const std::vector<std::string>& passOrder() const { return order_; }
  const std::vector<double>& samples(const std::string& pass) const;
  // Frames of `pass` whose query returned more than the wall-clock time from its start to its read-back: no
  // figure (llvmpipe's first queries return the time since boot). They are left out of samples().
  size_t unavailable(const std::string& pass) const;
  void clearSamples();
  // Passes that ran in the most recently begun frame.
  const std::vector<std::string>& passesThisFrame() const { return slots_[frame_ % kLatency].passes; }

 private:
  struct Slot {
    std::vector<GLuint> queries;  // pool, grown on demand
    std::vector<std::string> passes;
    std::vector<std::chrono::steady_clock::time_point> begun;  // when each query began, on the CPU
  };
  void resolve(Slot& slot);

  std::array<Slot, kLatency> slots_;
  uint64_t frame_ = 0;
  bool open_ = false;
  std::vector<std::string> order_;
  std::map<std::string, std::vector<double>> samples_;
  std::map<std::string, size_t> unavailable_;
};

// Scoped: a debug group and a timer around one pass.
class PassScope {
 public:
  PassScope(GpuTimers& timers, const std::string& pass);
  ~PassScope();
  PassScope(const PassScope&) = delete;
  PassScope& operator=(const PassScope&) = delete;

 private:
  GpuTimers& timers_;
};

double median(std::vector<double> values);

}  // namespace lucent::gl
