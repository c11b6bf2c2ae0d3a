// The colour mask (4.2.2) as the bits of the R,G,B,A pixel word it writes:
// shared by glClear (raster/rasterizer.cpp) and the fragment parameters
// (state/keys.cpp). The per-fragment arithmetic itself is in stages_impl.h.
#pragma once
#include <cstdint>

namespace glshim::fragment {

inline uint32_t color_write_bits(uint8_t color_mask) {
    uint32_t m = 0;
    for (int c = 0; c < 4; ++c)
        if (color_mask & (1u << c)) m |= 0xFFu << (8 * c);
    return m;
}

}  // namespace glshim::fragment
