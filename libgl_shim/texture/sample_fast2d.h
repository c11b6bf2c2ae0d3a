// The specialised 2D colour sample functions (texture/sample_fast2d.cpp).
#pragma once
#include "texture/texture.h"

namespace glshim::texture {

// The specialised function for a filled-in Sampler (views, levels, params,
// needs_derivatives), or nullptr when the generic path must run; also sets
// smp.fast_kind, fast_edge_s and fast_edge_t to what it chose.
SampleFn choose_fast_2d(Sampler& smp);

}  // namespace glshim::texture
