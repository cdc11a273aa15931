#include "passes/registry.h"

#include "passes/cone_gbuffer.h"
#include "passes/cone_trace.h"
#include "passes/cone_upsample.h"
#include "passes/depth_prepass.h"
#include "passes/forward.h"
#include "passes/gbuffer.h"
#include "passes/gbuffer_resolve.h"
#include "passes/inject.h"
#include "passes/light_grid_assign.h"
#include "passes/light_grid_cells.h"
#include "passes/lighting.h"
#include "passes/material_bins.h"
#include "passes/shadow.h"
#include "passes/tonemap.h"
#include "passes/visibility.h"
#include "passes/visibility_raster.h"
#include "passes/voxel_bounce.h"
#include "passes/voxel_debug.h"
#include "passes/voxel_mip.h"
#include "passes/voxel_walls.h"
#include "passes/voxelize.h"

namespace lucent {

std::vector<std::unique_ptr<Pass>> makePasses() {
  std::vector<std::unique_ptr<Pass>> passes;
  passes.push_back(std::make_unique<ShadowPass>());
  passes.push_back(std::make_unique<VoxelizePass>());
  passes.push_back(std::make_unique<VoxelWallPass>());
  passes.push_back(std::make_unique<InjectPass>());
  passes.push_back(std::make_unique<VoxelBouncePass>());
  passes.push_back(std::make_unique<VoxelMipPass>());
  passes.push_back(std::make_unique<DepthPrepass>());
  passes.push_back(std::make_unique<GBufferPass>());
  passes.push_back(std::make_unique<VisibilityPass>());
  passes.push_back(std::make_unique<VisibilityRasterPass>());
  passes.push_back(std::make_unique<MaterialBinPass>());
  passes.push_back(std::make_unique<GBufferResolvePass>());
  passes.push_back(std::make_unique<LightGridCellsPass>());
  passes.push_back(std::make_unique<LightAssignPass>());
  passes.push_back(std::make_unique<ConeGBufferPass>());
  passes.push_back(std::make_unique<ConeTracePass>());
  passes.push_back(std::make_unique<ConeUpsamplePass>());
  passes.push_back(std::make_unique<LightingPass>());
  passes.push_back(std::make_unique<ForwardPass>());
  passes.push_back(std::make_unique<VoxelDebugPass>());
  passes.push_back(std::make_unique<ToneMapPass>());
  return passes;
}

}  // namespace lucent
