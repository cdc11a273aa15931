#include "render/frame_graph.h"

#include <fmt/format.h>

#include <algorithm>
#include <functional>

#include "core/error.h"
#include "gl/debug.h"
#include "platform/gl_info.h"

namespace lucent {

const char* resourceName(Res r) {
  static const char* const names[] = {
#define LUCENT_RESOURCE_NAME(name) #name,
      LUCENT_RESOURCES(LUCENT_RESOURCE_NAME)
#undef LUCENT_RESOURCE_NAME
  };
  return r < Res::count ? names[static_cast<size_t>(r)] : "?";
}

bool ResourceDesc::operator==(const ResourceDesc& o) const {
  const gl::TextureDesc& a = texture;
  const gl::TextureDesc& b = o.texture;
  return kind == o.kind && label == o.label && count == o.count && viewOf == o.viewOf && bytes == o.bytes &&
         clear == o.clear && a.target == b.target && a.format == b.format && a.width == b.width &&
         a.height == b.height && a.depth == b.depth && a.levels == b.levels && a.samples == b.samples;
}

ResourceDesc texture2D(std::string label, GLenum format, int width, int height, int samples) {
  ResourceDesc d;
  d.label = std::move(label);
  d.texture = {
      samples > 1 ? GLenum(GL_TEXTURE_2D_MULTISAMPLE) : GLenum(GL_TEXTURE_2D), format, width, height, 1, 1, samples};
  return d;
}

ResourceDesc texture3D(std::string label, GLenum format, int size, int levels, int count) {
  ResourceDesc d;
  d.label = std::move(label);
  d.texture = {GL_TEXTURE_3D, format, size, size, size, levels};
  d.count = count;
  return d;
}

ResourceDesc textureArray(std::string label, GLenum format, int width, int height, int layers) {
  ResourceDesc d;
  d.label = std::move(label);
  d.texture = {GL_TEXTURE_2D_ARRAY, format, width, height, layers, 1};
  return d;
}

ResourceDesc textureView(std::string label, Res of, GLenum format) {
  ResourceDesc d;
  d.kind = ResourceDesc::Kind::view;
  d.label = std::move(label);
  d.viewOf = of;
  d.texture.format = format;
  return d;
}

ResourceDesc buffer(std::string label, size_t bytes) {
  ResourceDesc d;
  d.kind = ResourceDesc::Kind::buffer;
  d.label = std::move(label);
  d.bytes = std::max<size_t>(bytes, 4);
  return d;
}

const gl::Texture& FrameResources::texture(Res r, int index) const {
  const Slot& slot = slots_[static_cast<size_t>(r)];
  if (!slot.live || slot.textures.size() <= static_cast<size_t>(index))
    fail("internal error: texture resource {} is not allocated this frame", resourceName(r));
  return slot.textures[static_cast<size_t>(index)];
}

const gl::Buffer& FrameResources::buffer(Res r) const {
  const Slot& slot = slots_[static_cast<size_t>(r)];
  if (!slot.live || !slot.buffer)
    fail("internal error: buffer resource {} is not allocated this frame", resourceName(r));
  return slot.buffer;
}

GLuint FrameResources::framebuffer(const std::vector<std::pair<GLenum, Res>>& attachments) {
  std::vector<std::pair<GLenum, GLuint>> key;
  for (const auto& [point, r] : attachments) key.emplace_back(point, texture(r).get());
  for (const CachedFramebuffer& cached : framebuffers_)
    if (cached.key == key) return cached.framebuffer.get();
  std::string label = "framebuffer:";
  for (const auto& [point, r] : attachments) label += " " + slots_[static_cast<size_t>(r)].desc.label;
  gl::Framebuffer framebuffer(label);
  int colors = 0;
  for (const auto& [point, r] : attachments) {
    framebuffer.attach(point, texture(r));
    if (point >= GL_COLOR_ATTACHMENT0 && point < GL_COLOR_ATTACHMENT0 + 8)
      colors = std::max(colors, static_cast<int>(point - GL_COLOR_ATTACHMENT0) + 1);
  }
  std::vector<GLenum> draw(static_cast<size_t>(colors), GL_NONE);
  for (const auto& [point, r] : attachments)
    if (point >= GL_COLOR_ATTACHMENT0 && point < GL_COLOR_ATTACHMENT0 + 8) draw[point - GL_COLOR_ATTACHMENT0] = point;
  glNamedFramebufferDrawBuffers(framebuffer.get(), colors, colors ? draw.data() : nullptr);
  if (colors == 0) glNamedFramebufferDrawBuffer(framebuffer.get(), GL_NONE);
  framebuffer.checkComplete(label);
  framebuffers_.push_back({key, std::move(framebuffer)});
  return framebuffers_.back().framebuffer.get();
}

FrameGraph::FrameGraph() = default;

namespace {

GLint glLimit(GLenum name) {
  GLint value = 0;
  glGetIntegerv(name, &value);
  return value;
}

// What in `desc` this GL cannot hold, or "": texture sizes against GL_MAX_*_TEXTURE_SIZE, layers and samples;
// buffers against GL_MAX_SHADER_STORAGE_BLOCK_SIZE (gl::storageBlockLimit).
std::string pastDriverLimit(const ResourceDesc& desc) {
  if (desc.kind == ResourceDesc::Kind::buffer) {
    if (uint64_t limit = gl::storageBlockLimit(); desc.bytes > limit)
      return fmt::format("{} MiB, more than this GPU's GL_MAX_SHADER_STORAGE_BLOCK_SIZE ({} MiB)", desc.bytes >> 20,
                         limit >> 20);
    return "";
  }
  if (desc.kind != ResourceDesc::Kind::texture) return "";
  const gl::TextureDesc& t = desc.texture;
  GLenum sizeLimit = t.target == GL_TEXTURE_3D ? GL_MAX_3D_TEXTURE_SIZE : GL_MAX_TEXTURE_SIZE;
  int largest = std::max({t.width, t.height, t.target == GL_TEXTURE_3D ? t.depth : 1});
  if (largest > glLimit(sizeLimit))
    return fmt::format("{}x{}x{} texels, more than this GPU's {} ({})", t.width, t.height, t.depth,
                       t.target == GL_TEXTURE_3D ? "GL_MAX_3D_TEXTURE_SIZE" : "GL_MAX_TEXTURE_SIZE",
                       glLimit(sizeLimit));
  if (t.target == GL_TEXTURE_2D_ARRAY && t.depth > glLimit(GL_MAX_ARRAY_TEXTURE_LAYERS))
    return fmt::format("{} layers, more than this GPU's {}", t.depth, glLimit(GL_MAX_ARRAY_TEXTURE_LAYERS));
  if (t.samples > 1 && t.samples > glLimit(GL_MAX_SAMPLES))
    return fmt::format("{} samples, more than this GPU's {}", t.samples, glLimit(GL_MAX_SAMPLES));
  return "";
}

// The settings a pass depends on, for the message that says what to lower.
std::string settingNames(const Settings& settings, const PassBuilder& builder) {
  std::string out;
  for (size_t offset : builder.settingOffsets) {
    std::string key = settingKey(settings, reinterpret_cast<const char*>(&settings) + offset);
    if (out.find(key) == std::string::npos) out += (out.empty() ? "" : ", ") + key;
  }
  return out;
}

}  // namespace

std::vector<Pass*> FrameGraph::passList() const {
  std::vector<Pass*> out;
  for (const Entry& e : passes_) out.push_back(e.pass.get());
  return out;
}

void FrameGraph::allocate(const Settings& settings, const std::vector<PassBuilder>& builders,
                          const std::vector<bool>& enabled, std::vector<bool>& fresh) {
  constexpr size_t kCount = static_cast<size_t>(Res::count);
  std::vector<const ResourceDesc*> wanted(kCount, nullptr);
  std::vector<const char*> creator(kCount, nullptr);
  for (size_t i = 0; i < passes_.size(); ++i) {
    if (!enabled[i]) continue;
    for (const auto& [r, desc] : builders[i].creates) {
      auto k = static_cast<size_t>(r);
      if (wanted[k] && !(*wanted[k] == desc))
        fail("internal error: passes '{}' and '{}' create '{}' differently", creator[k], passes_[i].pass->name(),
             desc.label);
      wanted[k] = &desc;
      creator[k] = passes_[i].pass->name();
      // Checked against the driver before anything is allocated: past a limit the GL would fail (or the driver
      // lose the context) with an error that names nothing the user can change.
      if (std::string past = pastDriverLimit(desc); !past.empty()) {
        std::string keys = settingNames(settings, builders[i]);
        fail("GPU limit: '{}' (pass '{}') would be {}{}", desc.label, passes_[i].pass->name(), past,
             keys.empty() ? "" : "; it depends on " + keys);
      }
    }
  }
  // What this frame allocates anew, against what the driver says is free (GL_NVX_gpu_memory_info; other drivers
  // report nothing, and then only the limits above are checked). Conservative on a resize: the new storage is
  // counted while the old still holds its memory.
  size_t needed = 0;
  std::string largest;
  size_t largestBytes = 0;
  for (size_t k = 0; k < kCount; ++k) {
    const ResourceDesc* desc = wanted[k];
    const FrameResources::Slot& slot = resources_.slots_[k];
    if (!desc || desc->kind == ResourceDesc::Kind::view || (slot.live && slot.desc == *desc)) continue;
    size_t bytes = desc->kind == ResourceDesc::Kind::buffer
                       ? desc->bytes
                       : gl::storageBytes(desc->texture) * static_cast<size_t>(desc->count);
    needed += bytes;
    if (bytes > largestBytes) largestBytes = bytes, largest = desc->label;
  }
  if (long long availableMiB = needed > 0 ? driverMemoryAvailableMiB() : -1;
      availableMiB >= 0 && static_cast<long long>(needed >> 20) > availableMiB)
    fail("GPU memory: this frame allocates {} MiB (the largest: '{}', {} MiB), but the GPU has {} MiB free",
         needed >> 20, largest, largestBytes >> 20, availableMiB);
  bool changed = false;
  // Textures and buffers first, then views of them (a view follows its texture's reallocation).
  for (int round = 0; round < 2; ++round)
    for (size_t k = 0; k < kCount; ++k) {
      FrameResources::Slot& slot = resources_.slots_[k];
      const ResourceDesc* desc = wanted[k];
      bool isView = desc ? desc->kind == ResourceDesc::Kind::view : slot.desc.kind == ResourceDesc::Kind::view;
      if (isView != (round == 1)) continue;
      if (!desc) {
        if (slot.live) slot = FrameResources::Slot{}, changed = true;
        continue;
      }
      bool sourceFresh = isView && fresh[static_cast<size_t>(desc->viewOf)];
      if (slot.live && slot.desc == *desc && !sourceFresh) continue;
      slot = FrameResources::Slot{};
      slot.desc = *desc;
      slot.live = true;
      if (desc->kind == ResourceDesc::Kind::buffer) {
        slot.buffer = gl::Buffer(desc->label, desc->bytes);
      } else if (desc->kind == ResourceDesc::Kind::view) {
        slot.textures.push_back(gl::Texture::view(desc->label, resources_.texture(desc->viewOf), desc->texture.format));
      } else {
        for (int t = 0; t < desc->count; ++t) {
          slot.textures.emplace_back(desc->count > 1 ? fmt::format("{} [{}]", desc->label, t) : desc->label,
                                     desc->texture);
          GLenum f = desc->texture.format;
          bool integer = f == GL_R32UI || f == GL_RG32UI || f == GL_RGBA32UI;
          if (desc->clear) {
            const uint32_t zero[4] = {0, 0, 0, 0};  // as floats too: 0.0f is all zero bits
            for (int level = 0; level < desc->texture.levels; ++level)
              glClearTexImage(slot.textures.back().get(), level, integer ? GL_RGBA_INTEGER : GL_RGBA,
                              integer ? GL_UNSIGNED_INT : GL_FLOAT, zero);
          }
          // An integer texture is incomplete (texelFetch returns 0) unless both its filters are GL_NEAREST.
          if (integer) {
            glTextureParameteri(slot.textures.back().get(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
            glTextureParameteri(slot.textures.back().get(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
          }
        }
      }
      fresh[k] = true;
      changed = true;
    }
  if (changed) resources_.framebuffers_.clear();
  for (size_t i = 0; i < passes_.size(); ++i) {
    if (!enabled[i]) continue;
    auto check = [&](Res r, const char* what) {
      if (!isInput(r) && !resources_.has(r))
        fail("internal error: pass '{}' {} resource {}, which no enabled pass creates", passes_[i].pass->name(), what,
             resourceName(r));
    };
    for (Res r : builders[i].reads) check(r, "reads");
    for (Res r : builders[i].writes) check(r, "writes");
  }
}

// A topological order: writers of a resource before its readers, and writers of one resource in registration order.
// Edges from a reader registered before a writer are kept only where they close no cycle, so a pair of passes that
// depend on each other runs in registration order.
std::vector<size_t> FrameGraph::order(const std::vector<PassBuilder>& builders,
                                      const std::vector<bool>& enabled) const {
  size_t n = passes_.size();
  std::vector<std::vector<size_t>> next(n);
  auto reaches = [&](size_t from, size_t to) {
    std::vector<bool> seen(n, false);
    std::function<bool(size_t)> visit = [&](size_t at) {
      if (at == to) return true;
      seen[at] = true;
      for (size_t b : next[at])
        if (!seen[b] && visit(b)) return true;
      return false;
    };
    return visit(from);
  };
  auto link = [&](size_t a, size_t b) {
    if (a != b && std::find(next[a].begin(), next[a].end(), b) == next[a].end()) next[a].push_back(b);
  };
  auto writes = [&](size_t i, Res r) {
    return std::find(builders[i].writes.begin(), builders[i].writes.end(), r) != builders[i].writes.end();
  };
  std::vector<std::pair<size_t, size_t>> backward;
  for (size_t k = 0; k < static_cast<size_t>(Res::count); ++k) {
    auto r = static_cast<Res>(k);
    std::vector<size_t> writers;
    for (size_t i = 0; i < n; ++i)
      if (enabled[i] && writes(i, r)) writers.push_back(i);
    for (size_t w = 1; w < writers.size(); ++w) link(writers[w - 1], writers[w]);
    for (size_t i = 0; i < n; ++i) {
      if (!enabled[i] || std::find(builders[i].reads.begin(), builders[i].reads.end(), r) == builders[i].reads.end())
        continue;
      for (size_t w : writers)
        if (w < i)
          link(w, i);
        else if (w > i)
          backward.emplace_back(w, i);
    }
  }
  for (const auto& [w, i] : backward)
    if (!reaches(i, w)) link(w, i);
  std::vector<int> incoming(n, 0);
  for (size_t a = 0; a < n; ++a)
    for (size_t b : next[a]) ++incoming[b];
  std::vector<size_t> out;
  std::vector<bool> done(n, false);
  while (out.size() < n) {
    size_t pick = n;
    for (size_t i = 0; i < n && pick == n; ++i)
      if (!done[i] && incoming[i] == 0) pick = i;
    done[pick] = true;
    out.push_back(pick);
    for (size_t b : next[pick]) --incoming[b];
  }
  return out;
}

void FrameGraph::run(Frame& frame, const std::vector<Res>& changed) {
  size_t n = passes_.size();
  std::vector<bool> enabled(n, false);
  std::vector<PassBuilder> builders;
  builders.reserve(n);
  for (size_t i = 0; i < n; ++i) {
    enabled[i] = passes_[i].pass->enabled(frame);
    builders.emplace_back(frame.settings);
    if (enabled[i])
      passes_[i].pass->declare(builders[i], frame);
    else
      passes_[i].state = {};
  }
  std::vector<bool> fresh(static_cast<size_t>(Res::count), false);
  allocate(frame.settings, builders, enabled, fresh);
  std::vector<size_t> sequence = order(builders, enabled);
  std::vector<size_t> position(n);
  for (size_t p = 0; p < n; ++p) position[sequence[p]] = p;

  auto contains = [](const std::vector<Res>& list, Res r) {
    return std::find(list.begin(), list.end(), r) != list.end();
  };
  // Why each pass runs: full (new, every frame, settings, fresh outputs) or only because of what it reads.
  std::vector<bool> full(n, false), run(n, false);
  // Full for a reason other than running every frame: new, its settings changed, or its outputs are new.
  auto needsFull = [&](size_t i) {
    const PassBuilder& b = builders[i];
    const Entry::State& s = passes_[i].state;
    bool outputsFresh = false;
    for (Res r : b.writes) outputsFresh = outputsFresh || fresh[static_cast<size_t>(r)];
    return !s.ran || outputsFresh || s.settingBytes != b.settingBytes || s.settingOffsets != b.settingOffsets;
  };
  std::vector<bool> inputsChanged(n, false);
  for (size_t i = 0; i < n; ++i) {
    if (!enabled[i]) continue;
    const PassBuilder& b = builders[i];
    full[i] = needsFull(i) || b.always;
    for (Res r : b.reads) inputsChanged[i] = inputsChanged[i] || (isInput(r) && contains(changed, r));
    run[i] = full[i] || inputsChanged[i];
  }
  // The writer of the version of r that pass i reads (the last writer before it in the order), and whether r is
  // written again at or after i.
  auto versionWriter = [&](size_t i, Res r) -> size_t {
    size_t best = n;
    for (size_t w = 0; w < n; ++w)
      if (enabled[w] && w != i && contains(builders[w].writes, r) && position[w] < position[i] &&
          (best == n || position[w] > position[best]))
        best = w;
    return best;
  };
  auto rewrittenLater = [&](size_t i, Res r) {
    for (size_t w = 0; w < n; ++w)
      if (enabled[w] && contains(builders[w].writes, r) && !contains(builders[w].updates, r) &&
          position[w] >= position[i])
        return true;
    return false;
  };
  auto propagate = [&](std::vector<bool>& runs) {
    for (bool changedAny = true; changedAny;) {
      changedAny = false;
      for (size_t i : sequence) {
        if (!enabled[i]) continue;
        for (Res r : builders[i].reads) {
          if (isInput(r)) continue;
          size_t w = versionWriter(i, r);
          if (w == n) continue;
          if (!runs[i] && runs[w]) runs[i] = changedAny = true;
          if (runs[i] && !runs[w] && rewrittenLater(i, r)) runs[w] = changedAny = true;
        }
      }
    }
  };
  // What would run without the passes that run every frame, then with them: a pass in the second set only runs
  // because of them (forcedOnly).
  std::vector<bool> unforced(n, false);
  for (size_t i = 0; i < n; ++i) unforced[i] = enabled[i] && (needsFull(i) || inputsChanged[i]);
  propagate(unforced);
  propagate(run);

  described_.clear();
  for (size_t i : sequence) {
    if (!enabled[i]) continue;
    Described d{passes_[i].pass->name(), run[i], builders[i].reads, {}, {}, builders[i].settingOffsets.size()};
    for (Res r : builders[i].writes) {
      bool created = std::any_of(builders[i].creates.begin(), builders[i].creates.end(),
                                 [&](const auto& c) { return c.first == r; });
      (created ? d.creates : d.writes).push_back(r);
    }
    described_.push_back(std::move(d));
  }
  ran_.clear();
  frame.timers.beginFrame();
  for (size_t i : sequence) {
    if (!run[i]) continue;
    Entry& e = passes_[i];
    frame.fullRun = full[i];
    frame.forcedOnly = !unforced[i];
    {
      gl::PassScope scope(frame.timers, e.pass->name());
      e.pass->execute(frame);
    }
    e.state.ran = true;
    e.state.settingBytes = builders[i].settingBytes;
    e.state.settingOffsets = builders[i].settingOffsets;
    ran_.push_back(e.pass->name());
  }
  frame.fullRun = true;
  frame.forcedOnly = false;
}

std::string FrameGraph::describe() const {
  auto list = [](const std::vector<Res>& rs, const char* mark) {
    std::string out;
    for (Res r : rs) out += (out.empty() ? "" : ", ") + std::string(resourceName(r)) + mark;
    return out.empty() ? std::string("-") : out;
  };
  std::string out = "| pass | ran | reads | writes (* created) | settings |\n| --- | --- | --- | --- | ---: |\n";
  for (const Described& d : described_) {
    std::string writes = list(d.creates, "*");
    if (!d.writes.empty()) writes = (d.creates.empty() ? "" : writes + ", ") + list(d.writes, "");
    out += fmt::format("| {} | {} | {} | {} | {} |\n", d.pass, d.ran ? "yes" : "no", list(d.reads, ""), writes,
                       d.settings);
  }
  return out;
}

std::vector<MemoryEntry> FrameGraph::memory() const {
  std::vector<MemoryEntry> out;
  for (const FrameResources::Slot& slot : resources_.slots_) {
    if (!slot.live) continue;
    size_t bytes = slot.buffer.bytes();
    for (const gl::Texture& t : slot.textures) bytes += t.bytes();
    if (slot.desc.kind == ResourceDesc::Kind::view) continue;  // shares its texture's storage
    out.push_back(
        {slot.desc.count > 1 ? fmt::format("{} (x{})", slot.desc.label, slot.desc.count) : slot.desc.label, bytes});
  }
  for (const Entry& e : passes_)
    for (MemoryEntry& m : e.pass->memory()) out.push_back(std::move(m));
  return out;
}

}  // namespace lucent
