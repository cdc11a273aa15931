#include "gl/timer.h"

#include <algorithm>

#include "core/error.h"

namespace lucent::gl {

GpuTimers::GpuTimers() = default;

GpuTimers::~GpuTimers() {
  for (Slot& slot : slots_)
    if (!slot.queries.empty()) glDeleteQueries(static_cast<GLsizei>(slot.queries.size()), slot.queries.data());
}

void GpuTimers::resolve(Slot& slot) {
  if (slot.passes.empty()) return;
  // After a GPU reset the queries hold garbage (seen on an H100: 1.8e12 ms, then zeros): fail instead.
  GLenum reset = glGetGraphicsResetStatus();
  if (reset != GL_NO_ERROR)
    fail(
        "the GPU reset the GL context ({}) while running pass '{}' or one after it: a pass ran past the driver's "
        "limit or the device failed; no timing of this frame is valid",
        reset == GL_GUILTY_CONTEXT_RESET ? "caused by this context" : "status 0x" + fmt::format("{:x}", reset),
        slot.passes.front());
  for (size_t i = 0; i < slot.passes.size(); ++i) {
    GLuint64 nanoseconds = 0;
    glGetQueryObjectui64v(slot.queries[i], GL_QUERY_RESULT, &nanoseconds);
    // Three years: far past any frame (llvmpipe's first queries return the time since boot), far below what a
    // lost query returned (1.8e18 ns).
    if (nanoseconds > 100000000000000000ull)
      fail("GPU timer of pass '{}' returned {} ns: the GPU lost this frame", slot.passes[i], nanoseconds);
    // The GPU ran the pass between the query's start and now: a longer time is not a measurement.
    auto wall = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - slot.begun[i]);
    if (nanoseconds > static_cast<GLuint64>(wall.count())) {
      ++unavailable_[slot.passes[i]];
      continue;
    }
    std::vector<double>& history = samples_[slot.passes[i]];
    history.push_back(static_cast<double>(nanoseconds) * 1e-6);
    // Long interactive sessions keep the most recent samples only.
    if (history.size() > 8192) history.erase(history.begin(), history.begin() + 4096);
  }
  slot.passes.clear();
  slot.begun.clear();
}

void GpuTimers::beginFrame() {
  LUCENT_ASSERT(!open_);
  ++frame_;
  resolve(slots_[frame_ % kLatency]);
}

void GpuTimers::begin(const std::string& pass) {
  LUCENT_ASSERT(!open_);
  Slot& slot = slots_[frame_ % kLatency];
  if (slot.passes.size() == slot.queries.size()) {
    GLuint query = 0;
    glCreateQueries(GL_TIME_ELAPSED, 1, &query);
    slot.queries.push_back(query);
  }
  slot.begun.push_back(std::chrono::steady_clock::now());
  glBeginQuery(GL_TIME_ELAPSED, slot.queries[slot.passes.size()]);
  slot.passes.push_back(pass);
  if (std::find(order_.begin(), order_.end(), pass) == order_.end()) order_.push_back(pass);
  open_ = true;
}

void GpuTimers::end() {
  LUCENT_ASSERT(open_);
  glEndQuery(GL_TIME_ELAPSED);
  open_ = false;
}

void GpuTimers::finish() {
  for (int i = 1; i <= kLatency; ++i) resolve(slots_[(frame_ + static_cast<uint64_t>(i)) % kLatency]);
}

const std::vector<double>& GpuTimers::samples(const std::string& pass) const {
  static const std::vector<double> none;
  auto it = samples_.find(pass);
  return it == samples_.end() ? none : it->second;
}

size_t GpuTimers::unavailable(const std::string& pass) const {
  auto it = unavailable_.find(pass);
  return it == unavailable_.end() ? 0 : it->second;
}

void GpuTimers::clearSamples() {
  samples_.clear();
  unavailable_.clear();
}

PassScope::PassScope(GpuTimers& timers, const std::string& pass) : timers_(timers) {
  glPushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, 0, -1, pass.c_str());
  timers_.begin(pass);
}

PassScope::~PassScope() {
  timers_.end();
  glPopDebugGroup();
}

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  if (values.size() % 2 == 1) return *middle;
  double upper = *middle;
  double lower = *std::max_element(values.begin(), middle);
  return 0.5 * (lower + upper);
}

}  // namespace lucent::gl
