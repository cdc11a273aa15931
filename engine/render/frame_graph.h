// The frame graph: the passes in their registration list, the resources they declare (passes/resources.h), and
// which passes run this frame. Each frame it
//   1. asks every pass whether it is enabled and what it declares (passes/pass.h);
//   2. allocates every resource an enabled pass creates, keeps those whose description did not change, and frees
//      what no enabled pass creates any more;
//   3. orders the passes: a pass runs after the passes that write what it reads; where two passes depend on each
//      other (the second bounce rewrites the radiance the mipmaps read) or write the same resource, registration
//      order decides;
//   4. runs a pass when it is new to the frame, runs every frame, its settings changed, what it writes was
//      (re)allocated, an input it reads changed (camera, geometry, lights), or a pass before it wrote what it reads.
//      A pass whose input is rewritten later in the frame (in place, or by another writer) cannot re-run from what
//      is left of it: the pass that wrote its input runs again too.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "core/error.h"
#include "passes/pass.h"

namespace lucent {

// The graph's allocations, as passes see them in execute.
class FrameResources {
 public:
  const gl::Texture& texture(Res r, int index = 0) const;  // an error if no enabled pass created it
  const gl::Buffer& buffer(Res r) const;
  bool has(Res r) const { return slots_[static_cast<size_t>(r)].live; }
  // A framebuffer with these attachments (attachment point, texture), made once and kept while the textures live.
  // Colour attachments draw in the order of their attachment points (absent ones draw nothing).
  GLuint framebuffer(const std::vector<std::pair<GLenum, Res>>& attachments);

 private:
  friend class FrameGraph;
  struct Slot {
    bool live = false;
    ResourceDesc desc;
    std::vector<gl::Texture> textures;
    gl::Buffer buffer;
  };
  struct CachedFramebuffer {
    std::vector<std::pair<GLenum, GLuint>> key;
    gl::Framebuffer framebuffer;
  };
  std::array<Slot, static_cast<size_t>(Res::count)> slots_;
  std::vector<CachedFramebuffer> framebuffers_;
};

class FrameGraph {
 public:
  FrameGraph();
  void add(std::unique_ptr<Pass> pass) { passes_.push_back({std::move(pass), {}}); }
  // Runs this frame's graph. changed: the inputs (Res::camera, geometry, lights) that changed since the last frame.
  void run(Frame& frame, const std::vector<Res>& changed);
  FrameResources& resources() { return resources_; }
  const FrameResources& resources() const { return resources_; }
  std::vector<MemoryEntry> memory() const;  // every live resource, then what passes own
  const std::vector<std::string>& ranLastFrame() const { return ran_; }
  // The last frame's graph as a Markdown table: each enabled pass in order, whether it ran, what it read and wrote
  // (what it created marked *), and the settings it depends on.
  std::string describe() const;
  std::vector<Pass*> passList() const;  // in registration order
  template <class P>
  P& pass() {
    for (Entry& e : passes_)
      if (auto* p = dynamic_cast<P*>(e.pass.get())) return *p;
    fail("internal error: no such pass");
  }

 private:
  struct Entry {
    std::unique_ptr<Pass> pass;
    struct State {
      bool ran = false;  // ran since it was last enabled
      std::vector<char> settingBytes;
      std::vector<size_t> settingOffsets;
    } state;
  };
  void allocate(const Settings& settings, const std::vector<PassBuilder>& builders, const std::vector<bool>& enabled,
                std::vector<bool>& fresh);
  std::vector<size_t> order(const std::vector<PassBuilder>& builders, const std::vector<bool>& enabled) const;

  std::vector<Entry> passes_;
  FrameResources resources_;
  std::vector<std::string> ran_;
  struct Described {
    std::string pass;
    bool ran;
    std::vector<Res> reads, writes, creates;
    size_t settings;
  };
  std::vector<Described> described_;
};

}  // namespace lucent
