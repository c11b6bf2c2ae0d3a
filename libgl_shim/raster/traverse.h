// Coverage: which pixels of a region (a tile, or the whole framebuffer when
// running inline) a primitive produces, handed to the primitive's fragment
// kernel in 8x8 blocks.
#pragma once
#include "fragment/block.h"
#include "fragment/routine.h"
#include "raster/prim.h"

namespace glshim::raster {

// The calling thread's scratch block.
fragment::FragBlock& thread_block();


// Rasterizes p inside region (already intersected with p.box). Fragment
// counts go to tally.
void rasterize(const Prim& p, const PixelRect& region, const Target& t, FragTally& tally);

}  // namespace glshim::raster
