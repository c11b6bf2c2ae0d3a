// Antialiased points, lines and polygons (GL 1.5 3.3.2, 3.4.3, 3.5.3), line
// stipple (3.4.2) and the size / width ranges of points and lines.
//
// Setup runs on the calling thread: the ordinary setup (setup.h) gives the
// interpolation planes, anchored at the primitive's own vertices, then the
// box is widened to every pixel the shape touches and the shape is stored in
// Prim::smooth with Prim::coverage set. Traversal computes, per pixel, the
// fraction of the pixel square the shape covers, from the pixel's own
// coordinates only (any tile order and thread count gives the same values),
// writes FragBlock::coverage for the live lanes and sets a lane's mask bit
// only when its coverage is > 0. The fragment routine multiplies alpha by it.
//
// Coverage:
//  - points: the exact area of the pixel square inside the circle of
//    diameter `size` centred at the point (integrated in closed form);
//  - lines: the product of the two exact one-dimensional overlaps of the
//    pixel's unit footprint, projected on the segment's direction and on its
//    normal, with the rectangle's length and width. For segments along an
//    axis this is the area of the pixel inside the rectangle; for others it
//    is the usual distance-based approximation, and what Mesa's llvmpipe and
//    softpipe compute (their pixels agree to the byte on the cases checked);
//  - polygons: the exact area of the pixel square inside the triangle (the
//    square clipped against the three edges).
#pragma once
#include <cstdint>

#include "raster/prim.h"
#include "raster/setup.h"

namespace glshim::raster {

// Supported sizes (what glGet reports; Mesa's llvmpipe reports the same
// ranges). Sizes are used as given inside the range: aliased ones rounded
// (3.3, 3.4.2), antialiased ones unrounded, so any granularity is truthful;
// 0.1 is what Mesa reports.
constexpr float kAliasedPointSizeMin = 1.0f, kAliasedPointSizeMax = 255.0f;
constexpr float kSmoothPointSizeMin = 1.0f, kSmoothPointSizeMax = 255.0f;
constexpr float kSmoothPointSizeGranularity = 0.1f;
constexpr float kAliasedLineWidthMin = 1.0f, kAliasedLineWidthMax = 255.0f;
constexpr float kSmoothLineWidthMin = 1.0f, kSmoothLineWidthMax = 255.0f;
constexpr float kSmoothLineWidthGranularity = 0.1f;

// 3.3: the size of an aliased point: clamped to the range, rounded to the
// nearest integer. Non-finite sizes give 1.
int aliased_point_size(float size);
// 3.3.2: the diameter of an antialiased point, clamped to the range.
float smooth_point_size(float size);
float smooth_line_width(float width);

// 3.4.1 / 3.4.2: the major-axis columns [first, last] an aliased segment
// produces (diamond-exit rule), independent of any clipping rectangle.
void line_columns(const LineCoverage& L, int64_t& first, int64_t& last);

// Fills the stipple of a segment from the draw state: pattern, factor and
// the segment's columns; s0 = 0 (the rasterizer sets it from its running
// counter). Returns the number of columns (what the counter advances by).
// setup_line fills p.line, stipple included, even when it returns false.
int64_t set_line_stipple(const DrawState& s, const LineCoverage& L, LineStipple& out);

// Antialiased setup. Each returns false when nothing of the shape lands in
// sc.clip. The size / width is the antialiased one (smooth_point_size ...).
bool setup_smooth_point(const SetupContext& sc, const Vertex& v, float size, Prim& p);
// columns: what the segment advances the stipple counter by (set even when
// false is returned).
bool setup_smooth_line(const SetupContext& sc, const Vertex& a, const Vertex& b, float width,
                       const float* flat_color, Prim& p, int64_t& columns);
bool setup_smooth_triangle(const SetupContext& sc, const Vertex& a, const Vertex& b, const Vertex& c,
                           const float* flat_color, Prim& p);

// Traversal of a primitive with p.coverage set, inside region (already
// intersected with p.box); calls p.routine->entry per 8x8 block.
void rasterize_smooth(const Prim& p, const PixelRect& region, const Target& t, FragTally& tally);

// The coverage of pixel (i, j) by the shape of p (0 .. 1); what traversal
// writes to FragBlock::coverage. For tests and for traversal itself.
float smooth_coverage(const Prim& p, int i, int j);

// Closed-form pieces, exposed for tests: the area of the rectangle
// [x0, x1] x [y0, y1] inside the circle of radius r centred at the origin,
// and the area of the unit square at (i, j) inside a counter-clockwise triangle.
double disc_rect_area(double x0, double x1, double y0, double y1, double r);
double triangle_pixel_area(const double tx[3], const double ty[3], int i, int j);

}  // namespace glshim::raster
