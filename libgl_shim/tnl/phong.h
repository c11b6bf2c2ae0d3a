// GL_WIN_phong_shading: per-fragment evaluation of the lighting equation from
// the interpolated eye-space normal (var[4..6]) and position (var[7..9]).
#pragma once
#include "state/context.h"

namespace glshim::tnl {
struct LightingKey;

// Fills the fragment shader of the front- and back-face draw states from the
// current lighting state (a snapshot the queued primitives keep alive). Called
// by validation after choose_lighting; does nothing with lighting off.
void setup_phong(const Context& ctx, raster::DrawState& front, raster::DrawState& back);

// The fragment shader instantiated for a lighting key (for tests).
fragment::BlockShadeFn phong_shader(const LightingKey& key);
}  // namespace glshim::tnl
