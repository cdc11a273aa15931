#include "passes/voxel_bounce.h"

#include <vector>

#include "glsl/shared/bindings.h"
#include "passes/voxel_mip.h"
#include "render/frame_graph.h"
#include "voxel/voxel_volume.h"

namespace lucent {
namespace {

gl::ProgramDesc bounceProgram(bool thinWalls, bool bricks) {
  std::vector<gl::Define> defines = {variant::coneSkipBase};
  if (thinWalls) defines.emplace_back(variant::thinWalls);
  if (bricks) defines.emplace_back(variant::directionalBricks);
  return {std::string("voxel bounce") + (thinWalls ? ", thin walls" : "") + (bricks ? ", bricks" : ""),
          {"passes/voxel_bounce.comp"},
          defines};
}

constexpr size_t kStatBytes = 2 * LUCENT_BOUNCE_STAT_SLOTS * sizeof(float);

}  // namespace

std::vector<gl::ProgramDesc> VoxelBouncePass::programs() const {
  std::vector<gl::ProgramDesc> out = {bounceProgram(false, false), bounceProgram(true, false),
                                      bounceProgram(false, true), bounceProgram(true, true)};
  for (gl::ProgramDesc& d : VoxelMipBuilder::programs()) out.push_back(std::move(d));
  return out;
}

VoxelBouncePass::VoxelBouncePass() : bounce_(bounceProgram(false, false)) {
  for (Pending& p : pending_) p.stats = gl::Buffer("voxel bounce statistics", kStatBytes, nullptr, GL_MAP_READ_BIT);
}

VoxelBouncePass::~VoxelBouncePass() {
  for (Pending& p : pending_)
    if (p.fence) glDeleteSync(p.fence);
}

std::vector<MemoryEntry> VoxelBouncePass::memory() const {
  return {{"voxel bounce statistics", pending_.size() * kStatBytes}};
}

void VoxelBouncePass::declare(PassBuilder& b, const Frame& frame) const {
  const VoxelSettings& v = frame.settings.voxel;
  b.read(Res::voxelAlbedo);
  b.read(Res::voxelNormal);
  readVoxelDirectional(b, frame);
  if (v.thinWalls) b.read(Res::voxelWallFlags);
  ResourceDesc light = voxelVolumeDesc(*frame.voxels, "bounce light", GL_R11F_G11F_B10F, "R11F_G11F_B10F");
  light.clear = true;  // no bounce light yet: what injection adds and a gather swaps out
  b.create(Res::voxelBounce, light);
  if (v.feedback) {
    // Each gather swaps a voxel's bounce light in place: the radiance stays direct + emission + bounce.
    b.update(Res::voxelRadiance);
    if (!frame.voxels->feedbackSettled) b.everyFrame();
  } else {
    // The gathers add to the injected radiance: running them again needs a fresh injection.
    b.read(Res::voxelRadiance);
    if (frame.voxels->hasEmission) b.read(Res::voxelEmission);
    b.write(Res::voxelRadiance);
    declareVoxelMipOutputs(b, frame, false);  // rebuilt between gathers
  }
  // What shapes its cones (the uniforms of lib/cone_trace.glsl) and what they see beyond the volume.
  const ConeSettings& c = frame.settings.cone;
  b.setting(c.diffuseCones);
  b.setting(c.apertureScale);
  b.setting(c.stepFactor);
  b.setting(c.startOffset);
  b.setting(c.maxDistance);
  b.setting(c.surfaceLift);
  b.setting(c.sceneBounds);
  b.setting(c.occlusionThreshold);
  b.setting(frame.settings.render.background);
  b.setting(v.thinWalls);
  b.setting(v.feedback);
  b.setting(v.bounces);
  b.setting(v.feedbackStagger);
  b.setting(v.feedbackTolerance);
}

void VoxelBouncePass::gather(Frame& frame, GLuint mask, GLuint phase, bool first, bool stats) {
  const FrameResources& r = frame.resources;
  bindVoxelTextures(frame);
  glBindImageTexture(LUCENT_IMG_VOXEL_ALBEDO, r.texture(Res::voxelAlbedo).get(), 0, GL_TRUE, 0, GL_READ_ONLY, GL_R32UI);
  bindVoxelBricks(frame);
  glBindImageTexture(LUCENT_IMG_VOXEL_NORMAL, r.texture(Res::voxelNormal).get(), 0, GL_TRUE, 0, GL_READ_ONLY, GL_R32UI);
  glBindImageTexture(LUCENT_IMG_VOXEL_RADIANCE, r.texture(Res::voxelRadiance).get(), 0, GL_TRUE, 0, GL_READ_WRITE,
                     GL_RGBA16F);
  glBindImageTexture(LUCENT_IMG_VOXEL_BOUNCE, r.texture(Res::voxelBounce).get(), 0, GL_TRUE, 0, GL_READ_WRITE,
                     GL_R11F_G11F_B10F);
  // With voxel.thinWalls the cones keep to their side of thin walls too (else a lit room's bounce reaches the dark
  // one).
  bool thinWalls = frame.settings.voxel.thinWalls;
  bool bricks = frame.voxels->storage == LUCENT_STORAGE_BRICKS;
  int key = (thinWalls ? 1 : 0) | (bricks ? 2 : 0);
  if (key != 0 && !variants_.contains(key)) variants_.emplace(key, gl::Program(bounceProgram(thinWalls, bricks)));
  const gl::Program& program = key != 0 ? variants_.at(key) : bounce_;
  glProgramUniform4ui(program.get(), LUCENT_LOC_BOUNCE_SUBSET, mask, phase, first ? 1u : 0u, stats ? 1u : 0u);
  program.use();
  dispatchVoxels(*frame.voxels);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
}

void VoxelBouncePass::execute(Frame& frame) {
  VoxelVolume& v = *frame.voxels;
  const VoxelSettings& s = frame.settings.voxel;
  if (!s.feedback) {
    // voxel.bounces = N: N bounces after every source. Shadow-mapped light arrives in the volume as its first
    // bounce (injection), emitted light only as it leaves its emitter: its first gather, through the mips of the
    // emission alone, is its first bounce. Then N - 1 gathers, each through the mips of the one before.
    bool emission = v.hasEmission && s.bounces >= 1;
    if (emission) {
      mips_.buildFromEmission(frame);
      gather(frame, 0, 0, true, false);
    }
    for (int bounce = 2; bounce <= s.bounces; ++bounce) {
      mips_.build(frame);
      gather(frame, 0, 0, bounce == 2 && !emission, false);
    }
    return;
  }
  // Anything but the feedback itself (lights, geometry, settings, new volumes): converge again from here.
  if (!frame.forcedOnly) {
    ++epoch_;
    v.feedbackSettled = false;
    v.feedbackGathers = 0;
    sweepFilled_ = 0;
    sweepChange_ = sweepTotal_ = 0;
  }
  readStatistics(v, s.feedbackStagger, s.feedbackTolerance, false);
  if (v.feedbackSettled) return;
  // The oldest slot: its statistics (four frames old) were read above unless still in flight: wait for them.
  Pending& slot = pending_[static_cast<size_t>(v.feedbackGathers) % pending_.size()];
  if (slot.fence) readStatistics(v, s.feedbackStagger, s.feedbackTolerance, true);
  glClearNamedBufferData(slot.stats.get(), GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, nullptr);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_BOUNCE_STATS, slot.stats.get());
  auto stagger = static_cast<GLuint>(s.feedbackStagger);
  gather(frame, stagger - 1, static_cast<GLuint>(v.feedbackGathers) % stagger, false, true);
  slot.fence = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
  slot.epoch = epoch_;
  slot.gather = v.feedbackGathers;
  ++v.feedbackGathers;
}

// Folds the statistics of finished gathers (in the order they ran) into the current sweep; a complete sweep below
// the tolerance settles the feedback. wait: block on the oldest pending gather.
void VoxelBouncePass::readStatistics(VoxelVolume& v, int stagger, double tolerance, bool wait) {
  for (;;) {
    Pending* oldest = nullptr;
    for (Pending& p : pending_)
      if (p.fence && (!oldest || p.gather < oldest->gather)) oldest = &p;
    if (!oldest) return;
    GLenum status = glClientWaitSync(oldest->fence, GL_SYNC_FLUSH_COMMANDS_BIT, wait ? 1'000'000'000ull : 0);
    if (status == GL_TIMEOUT_EXPIRED) return;
    wait = false;
    glDeleteSync(oldest->fence);
    oldest->fence = nullptr;
    if (oldest->epoch != epoch_) continue;  // gathered before the last change
    std::vector<float> values(2 * LUCENT_BOUNCE_STAT_SLOTS);
    glGetNamedBufferSubData(oldest->stats.get(), 0, static_cast<GLsizeiptr>(kStatBytes), values.data());
    for (size_t i = 0; i < values.size(); i += 2) sweepChange_ += values[i], sweepTotal_ += values[i + 1];
    if (++sweepFilled_ < stagger) continue;
    // The first sweep after a change gathered through mips built before it (in the first frame, none): its change
    // says nothing about convergence.
    bool first = oldest->gather < stagger;
    v.lastSweepChange = sweepTotal_ > 0 ? sweepChange_ / sweepTotal_ : (sweepChange_ > 0 ? 1.0 : 0.0);
    if (!first && v.lastSweepChange < tolerance) v.feedbackSettled = true;
    sweepFilled_ = 0;
    sweepChange_ = sweepTotal_ = 0;
  }
}

}  // namespace lucent
