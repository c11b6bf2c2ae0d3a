// What a primitive carries for line stipple (GL 1.5 3.4.2) and for the
// antialiased primitives of 3.3.2 (points), 3.4.3 (lines) and 3.5.3
// (polygons). Plain data, included by raster/prim.h; the code that fills
// and reads it is raster/smooth.{h,cpp}.
#pragma once
#include <cstdint>

namespace glshim::raster {

// 3.4.2 line stipple of one segment. The stipple counter s of the fragments
// of major-axis column (x-major) or row (y-major) m is
//   s(m) = s0 + (forward ? m - first : last - m)
// with [first, last] the columns the segment produces (before any clipping
// to the framebuffer, scissor or tile), so every tile finds the same s; the
// fragments of column m survive when bit (floor(s / factor) mod 16) of the
// pattern is 1. A wide line's whole column shares one s.
struct LineStipple {
    bool enabled = false;
    bool forward = true;       // the segment runs towards increasing major coordinate
    uint16_t pattern = 0xFFFF;
    int factor = 1;            // 1 .. 256
    int64_t first = 0, last = -1;  // produced major-axis columns (empty when first > last)
    int64_t s0 = 0;            // counter of the first produced column (from the rasterizer's running count)

    int64_t columns() const { return last >= first ? last - first + 1 : 0; }
    // Whether the fragments of column m are kept.
    bool keep(int64_t m) const {
        if (!enabled) return true;
        int64_t k = forward ? m - first : last - m;
        const int64_t n = columns();
        k = k < 0 ? 0 : (n > 0 && k >= n ? n - 1 : k);  // antialiased fragments half a pixel past the ends
        const int64_t s = s0 + k;
        return (pattern >> ((s / factor) & 15)) & 1u;
    }
};

// The geometry of an antialiased primitive in window coordinates (pixel
// (i, j) is the square [i, i+1] x [j, j+1], centre (i + 1/2, j + 1/2)).
struct SmoothShape {
    // Point: centre (x0, y0), radius r (3.3.2: the circle of diameter size).
    // Line: from (x0, y0) along the unit vector (ux, uy) for len pixels,
    // half width r (3.4.3: the rectangle of width w centred on the segment).
    double x0 = 0, y0 = 0, r = 0;
    double ux = 0, uy = 0, len = 0;
    // Polygon (3.5.3): the triangle, counter-clockwise.
    double tx[3] = {0, 0, 0}, ty[3] = {0, 0, 0};
    LineStipple stipple;     // lines only
    bool x_major = true;     // lines: the axis the stipple columns follow (3.4.2)
};

}  // namespace glshim::raster
