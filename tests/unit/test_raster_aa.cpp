// Unit tests of antialiasing (GL 1.5 3.3.2, 3.4.3, 3.5.3), line stipple
// (3.4.2) and points of their own size (3.3, point parameters), against the
// raster interface (raster/raster.h) and, for coverage values, through
// raster/traverse.h with a recording fragment routine.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "fragment/block.h"
#include "fragment/routine.h"
#include "raster/raster.h"
#include "raster/setup.h"
#include "raster/smooth.h"
#include "raster/traverse.h"

using glshim::Framebuffer;
using glshim::fragment::FragBlock;
using glshim::fragment::FragmentRoutine;
using glshim::raster::DrawState;
using glshim::raster::FragTally;
using glshim::raster::PixelRect;
using glshim::raster::Prim;
using glshim::raster::Rasterizer;
using glshim::raster::SetupContext;
using glshim::raster::Target;
using glshim::raster::Vertex;
namespace raster = glshim::raster;

namespace {

constexpr double kPi = 3.14159265358979323846;

Vertex vtx(float x, float y, float r = 1, float g = 1, float b = 1, float a = 1) {
    Vertex v{};
    v.x = x;
    v.y = y;
    v.z = 0.5f;
    v.inv_w = 1.0f;
    v.var[0] = r;
    v.var[1] = g;
    v.var[2] = b;
    v.var[3] = a;
    return v;
}

// A fragment routine that records, per pixel, the coverage traversal handed
// over (summed over the blocks that reach it) and how many fragments it got.
struct Recorder {
    int w = 0, h = 0;
    std::vector<double> cov;
    std::vector<int> hits;
    bool bad_lane = false;  // a live lane with coverage <= 0, or a lane outside the framebuffer
    void reset(int W, int H) {
        w = W;
        h = H;
        cov.assign(size_t(W) * H, 0.0);
        hits.assign(size_t(W) * H, 0);
        bad_lane = false;
    }
    double sum() const {
        double s = 0;
        for (double c : cov) s += c;
        return s;
    }
    double at(int x, int y) const { return cov[size_t(y) * w + x]; }
};
Recorder g_rec;

void record(const Prim& p, const Target&, FragBlock& b, FragTally& tally) {
    EXPECT_TRUE(p.coverage);
    for (int lane = 0; lane < glshim::fragment::kLanes; ++lane) {
        if (!(b.mask >> lane & 1)) continue;
        const int x = b.bx + lane % 8, y = b.by + lane / 8;
        if (x < 0 || y < 0 || x >= g_rec.w || y >= g_rec.h || !(b.coverage[lane] > 0.0f)) {
            g_rec.bad_lane = true;
            continue;
        }
        g_rec.cov[size_t(y) * g_rec.w + x] += b.coverage[lane];
        ++g_rec.hits[size_t(y) * g_rec.w + x];
        ++tally.tested;
    }
}

const FragmentRoutine* recording_routine() {
    static FragmentRoutine r = [] {
        FragmentRoutine x;
        x.entry = &record;
        x.name = "record";
        return x;
    }();
    return &r;
}

struct Direct {
    DrawState state;
    SetupContext sc;
    Target target;
    std::vector<uint32_t> color, depth;
    Direct(int w, int h) {
        sc.state = &state;
        sc.clip = PixelRect{0, 0, w, h};
        sc.routine = recording_routine();
        color.assign(size_t(w) * h, 0);
        depth.assign(size_t(w) * h, 0xFFFFFF);
        target = Target{color.data(), depth.data(), w, h};
        g_rec.reset(w, h);
    }
    // Traverses p over the whole box, or tile by tile in reverse order.
    void run(const Prim& p, bool tiled_reverse = false) {
        FragTally t;
        if (!tiled_reverse) {
            raster::rasterize(p, p.box, target, t);
            return;
        }
        for (int ty = (target.height - 1) / 64; ty >= 0; --ty)
            for (int tx = (target.width - 1) / 64; tx >= 0; --tx)
                raster::rasterize(p, raster::intersect(p.box, PixelRect{tx * 64, ty * 64, tx * 64 + 64, ty * 64 + 64}),
                                  target, t);
    }
};

std::shared_ptr<const DrawState> state(void (*edit)(DrawState&) = nullptr) {
    auto s = std::make_shared<DrawState>();
    if (edit) edit(*s);
    return s;
}

bool lit(const Framebuffer& fb, int x, int y) { return fb.color[size_t(y) * fb.width + x] != 0; }

}  // namespace

// ---------------------------------------------------------------------------
// Closed forms.

TEST(RasterAACoverage, DiscRectAreaClosedForm) {
    for (double r : {0.5, 1.0, 2.5, 7.3}) {
        EXPECT_NEAR(raster::disc_rect_area(-r, r, -r, r, r), kPi * r * r, 1e-9 * r * r);
        EXPECT_NEAR(raster::disc_rect_area(0, r, 0, r, r), kPi * r * r / 4, 1e-9 * r * r);
        EXPECT_NEAR(raster::disc_rect_area(-r, r, 0, 2 * r, r), kPi * r * r / 2, 1e-9 * r * r);
    }
    // Against a midpoint rule on a fine grid for rectangles cutting the circle.
    const double r = 1.7;
    const double rects[][4] = {{0.3, 1.3, 0.9, 1.9}, {-1.2, -0.2, -1.6, -0.6}, {1.0, 2.0, -0.5, 0.5}, {-0.4, 0.6, 1.2, 2.2}};
    for (const auto& q : rects) {
        const int N = 2000;
        double num = 0;
        for (int a = 0; a < N; ++a)
            for (int b = 0; b < N; ++b) {
                const double x = q[0] + (a + 0.5) * (q[1] - q[0]) / N, y = q[2] + (b + 0.5) * (q[3] - q[2]) / N;
                if (x * x + y * y < r * r) num += 1;
            }
        num *= (q[1] - q[0]) * (q[3] - q[2]) / (double(N) * N);
        EXPECT_NEAR(raster::disc_rect_area(q[0], q[1], q[2], q[3], r), num, 2e-3);
    }
}

TEST(RasterAACoverage, TrianglePixelArea) {
    const double tx[3] = {0, 10, 0}, ty[3] = {0, 0, 10};
    EXPECT_DOUBLE_EQ(raster::triangle_pixel_area(tx, ty, 2, 3), 1.0);   // inside
    EXPECT_DOUBLE_EQ(raster::triangle_pixel_area(tx, ty, 20, 3), 0.0);  // outside
    EXPECT_NEAR(raster::triangle_pixel_area(tx, ty, 4, 5), 0.5, 1e-12); // cut by the diagonal x + y = 10
    double sum = 0;
    for (int j = -1; j < 11; ++j)
        for (int i = -1; i < 11; ++i) sum += raster::triangle_pixel_area(tx, ty, i, j);
    EXPECT_NEAR(sum, 50.0, 1e-9);
}

// ---------------------------------------------------------------------------
// 3.3.2 antialiased points: the coverage of a point sums to the area of its
// circle, pixels wholly inside have coverage 1, and every live lane has
// coverage > 0.

TEST(RasterAACoverage, SmoothPointSumsToItsArea) {
    const float sizes[] = {1.0f, 2.5f, 4.0f, 5.0f, 10.3f, 31.0f};
    // On the 1/256 lattice the vertices are snapped to, so the test's circle is the one drawn.
    const float offs[][2] = {{0.5f, 0.5f}, {0.0f, 0.0f}, {76 / 256.0f, 205 / 256.0f}, {197 / 256.0f, 30 / 256.0f}};
    for (float size : sizes) {
        for (const auto& o : offs) {
            Direct d(96, 96);
            Prim p;
            const float cx = 40 + o[0], cy = 47 + o[1];
            ASSERT_TRUE(raster::setup_smooth_point(d.sc, vtx(cx, cy), size, p));
            EXPECT_TRUE(p.coverage);
            d.run(p);
            const double r = size / 2.0;
            // 3.3.2: the area of the circle; 1e-6 relative (each pixel is exact in closed form).
            EXPECT_NEAR(g_rec.sum(), kPi * r * r, 1e-6 * kPi * r * r) << "size " << size;
            EXPECT_FALSE(g_rec.bad_lane);
            for (int y = 0; y < 96; ++y)
                for (int x = 0; x < 96; ++x) {
                    // A pixel whose farthest corner is inside the circle is covered wholly.
                    const double fx = std::max(std::fabs(x - cx), std::fabs(x + 1 - cx));
                    const double fy = std::max(std::fabs(y - cy), std::fabs(y + 1 - cy));
                    if (fx * fx + fy * fy <= r * r) {
                        EXPECT_EQ(g_rec.at(x, y), 1.0);
                    }
                    EXPECT_LE(g_rec.hits[size_t(y) * 96 + x], 1);
                }
        }
    }
}

TEST(RasterAACoverage, SmoothPointClippedByTheFramebuffer) {
    // A point of diameter 10 centred on the corner (0, 0): a quarter inside.
    Direct d(32, 32);
    Prim p;
    ASSERT_TRUE(raster::setup_smooth_point(d.sc, vtx(0.0f, 0.0f), 10.0f, p));
    d.run(p);
    EXPECT_NEAR(g_rec.sum(), kPi * 25.0 / 4.0, 1e-6);
    EXPECT_FALSE(g_rec.bad_lane);
}

// ---------------------------------------------------------------------------
// 3.4.3 antialiased lines: the coverage sums to length x width, exactly for
// axis-aligned segments (the product of the two overlaps is then the area of
// the pixel inside the rectangle). For slanted ones the per-pixel product is
// the distance-based approximation llvmpipe computes; its sum over the pixel
// lattice depends on where the centres fall: within 1% at shallow slopes,
// up to 13% at 45 degrees (1.586 vs 1.414 per diagonal step when the line
// runs through pixel centres). Pixels wholly inside have coverage 1.

TEST(RasterAACoverage, SmoothLineSumsToLengthTimesWidth) {
    struct Case {
        float x0, y0, x1, y1, w;
        double tol;  // relative
    } cases[] = {
        {10.5f, 20.5f, 50.5f, 20.5f, 1.0f, 1e-9},  // horizontal, centred on a row
        {10.0f, 20.0f, 50.0f, 20.0f, 1.0f, 1e-9},  // on a pixel boundary: two half rows
        {10.0f, 20.25f, 50.0f, 20.25f, 3.0f, 1e-9},
        {20.5f, 5.0f, 20.5f, 60.0f, 2.0f, 1e-9},   // vertical
        {5.0f, 7.0f, 60.0f, 30.0f, 1.0f, 1e-2},    // slanted, x-major
        {8.25f, 3.125f, 30.75f, 61.25f, 4.5f, 1e-2},  // slanted, y-major, wide
        {60.0f, 60.0f, 4.0f, 4.0f, 1.0f, 0.13},    // 45 degrees through pixel corners, right to left
        {60.5f, 60.5f, 4.5f, 4.5f, 1.0f, 0.13},    // 45 degrees through pixel centres
    };
    for (const Case& c : cases) {
        Direct d(72, 72);
        Prim p;
        int64_t cols = 0;
        ASSERT_TRUE(raster::setup_smooth_line(d.sc, vtx(c.x0, c.y0), vtx(c.x1, c.y1), c.w, nullptr, p, cols));
        d.run(p);
        const double len = std::hypot(double(c.x1 - c.x0), double(c.y1 - c.y0));
        EXPECT_NEAR(g_rec.sum(), len * c.w, c.tol * len * c.w) << c.x0 << "," << c.y0 << " w " << c.w;
        EXPECT_FALSE(g_rec.bad_lane);
        for (double v : g_rec.cov) EXPECT_LE(v, 1.0);
    }
    // A pixel wholly inside: coverage exactly 1; half a row: exactly 1/2.
    Direct d(72, 72);
    Prim p;
    int64_t cols = 0;
    ASSERT_TRUE(raster::setup_smooth_line(d.sc, vtx(10.0f, 20.0f), vtx(50.0f, 20.0f), 3.0f, nullptr, p, cols));
    d.run(p);
    EXPECT_EQ(g_rec.at(30, 19), 1.0);
    EXPECT_EQ(g_rec.at(30, 20), 1.0);
    EXPECT_EQ(g_rec.at(30, 18), 0.5);
    EXPECT_EQ(g_rec.at(30, 21), 0.5);
    EXPECT_EQ(g_rec.at(9, 20), 0.0);
    EXPECT_EQ(g_rec.hits[size_t(22) * 72 + 30], 0);  // no fragment where nothing is covered
}

// ---------------------------------------------------------------------------
// 3.5.3 antialiased polygons: the coverage sums to the triangle's area, the
// interior is 1, and two triangles sharing an edge sum to 1 along it.

TEST(RasterAACoverage, SmoothTriangleSumsToItsArea) {
    const float tris[][6] = {
        // on the 1/256 lattice the vertices are snapped to
        {5.25f, 3.375f, 60.6875f, 9.125f, 20.5f, 55.875f},
        {60.0f, 60.0f, 4.0f, 50.0f, 30.0f, 2.0f},   // clockwise
        {10.0f, 10.0f, 50.0f, 10.0f, 10.0f, 50.0f}, // on pixel boundaries
        {3.125f, 30.25f, 65.75f, 31.125f, 40.0f, 32.375f},  // a long sliver
    };
    for (const auto& t : tris) {
        Direct d(72, 72);
        Prim p;
        ASSERT_TRUE(raster::setup_smooth_triangle(d.sc, vtx(t[0], t[1]), vtx(t[2], t[3]), vtx(t[4], t[5]), nullptr, p));
        d.run(p);
        const double area = 0.5 * std::fabs((double(t[2]) - t[0]) * (double(t[5]) - t[1]) -
                                            (double(t[4]) - t[0]) * (double(t[3]) - t[1]));
        EXPECT_NEAR(g_rec.sum(), area, 1e-6 * area);
        EXPECT_FALSE(g_rec.bad_lane);
    }
    // A quad as two triangles sharing its diagonal: every pixel of the quad
    // sums to 1 (4 pixels wholly inside each triangle are exactly 1).
    Direct d(72, 72);
    Prim p1, p2;
    const Vertex a = vtx(8.3f, 9.6f), b = vtx(55.1f, 12.2f), c = vtx(52.7f, 58.4f), e = vtx(11.0f, 50.5f);
    ASSERT_TRUE(raster::setup_smooth_triangle(d.sc, a, b, c, nullptr, p1));
    ASSERT_TRUE(raster::setup_smooth_triangle(d.sc, a, c, e, nullptr, p2));
    d.run(p1);
    d.run(p2);
    EXPECT_EQ(g_rec.at(30, 20), 1.0);
    EXPECT_EQ(g_rec.at(20, 40), 1.0);
    for (int y = 15; y < 48; ++y) {
        for (int x = 14; x < 50; ++x) EXPECT_NEAR(g_rec.at(x, y), 1.0, 1e-6) << x << "," << y;
    }
}

// Coverage depends on the pixel only: traversing tile by tile in reverse
// order gives the same values as one pass over the box.
TEST(RasterAACoverage, CoverageIndependentOfTileOrder) {
    const int W = 200, H = 150;
    std::vector<double> once, tiled;
    for (int pass = 0; pass < 2; ++pass) {
        Direct d(W, H);
        Prim p;
        ASSERT_TRUE(raster::setup_smooth_point(d.sc, vtx(63.7f, 64.2f), 41.0f, p));
        d.run(p, pass == 1);
        int64_t cols = 0;
        ASSERT_TRUE(raster::setup_smooth_line(d.sc, vtx(3.0f, 140.0f), vtx(197.0f, 9.0f), 3.5f, nullptr, p, cols));
        d.run(p, pass == 1);
        ASSERT_TRUE(raster::setup_smooth_triangle(d.sc, vtx(120.2f, 20.3f), vtx(190.7f, 60.1f), vtx(130.4f, 140.9f),
                                                  nullptr, p));
        d.run(p, pass == 1);
        (pass == 0 ? once : tiled) = g_rec.cov;
    }
    EXPECT_EQ(once, tiled);
}

// ---------------------------------------------------------------------------
// Through the rasterizer: the same bytes for any number of threads.

TEST(RasterAAThreads, SameBytesForOneAndFourThreads) {
    const int W = 300, H = 200;
    std::vector<uint32_t> ref;
    for (int threads : {1, 4}) {
        Framebuffer fb;
        fb.resize(W, H);
        Rasterizer r(threads);
        r.bind(&fb);
        r.set_state(state([](DrawState& s) {
            s.point_smooth = s.line_smooth = s.polygon_smooth = true;
            s.line_width = 2.5f;
            s.point_size = 9.0f;
            s.line_stipple = true;
            s.line_stipple_pattern = 0x3F1D;
            s.line_stipple_factor = 2;
        }));
        for (int k = 0; k < 40; ++k) {
            const float x = float(7 * k % W), y = float(13 * k % H);
            r.point(vtx(x + 0.3f, y + 0.6f, 0.2f, 0.5f, 0.9f, 1.0f), float(1 + k % 17));
            r.line(vtx(x, y), vtx(W - y, H - x * 0.5f), 1, k % 3 == 0);
            r.triangle(vtx(x, y), vtx(x + 70.5f, y + 10.2f), vtx(x + 20.1f, y + 60.7f), 2);
        }
        r.set_state(state([](DrawState& s) {
            s.line_stipple = true;
            s.line_stipple_pattern = 0x0F0F;
            s.line_stipple_factor = 3;
            s.line_width = 3.0f;
        }));
        for (int k = 0; k < 40; ++k) r.line(vtx(float(k * 7), 2.0f), vtx(float(W - k * 3), float(H - 3)), 1, k % 4 == 0);
        r.flush();
        if (threads == 1) ref = fb.color;
        else EXPECT_EQ(fb.color, ref);
    }
}

// ---------------------------------------------------------------------------
// 3.4.2 line stipple, asserted on pixels of aliased lines.

namespace {

// The pixels of row y, x in [x0, x1), as a string of '#' and '.'.
std::string row(const Framebuffer& fb, int y, int x0, int x1) {
    std::string s;
    for (int x = x0; x < x1; ++x) s += lit(fb, x, y) ? '#' : '.';
    return s;
}

std::string expected(uint16_t pattern, int factor, int s0, int n) {
    std::string s;
    for (int k = 0; k < n; ++k) s += (pattern >> (((s0 + k) / factor) & 15)) & 1 ? '#' : '.';
    return s;
}

struct StippleRig {
    Framebuffer fb;
    Rasterizer r{1};
    StippleRig(uint16_t pattern, int factor, float width = 1.0f, int threads = 1) : r(threads) {
        fb.resize(128, 64);
        r.bind(&fb);
        auto s = std::make_shared<DrawState>();
        s->line_stipple = true;
        s->line_stipple_pattern = pattern;
        s->line_stipple_factor = factor;
        s->line_width = width;
        r.set_state(s);
    }
};

}  // namespace

TEST(RasterStipple, PatternFactorOneTwoThree) {
    for (int factor : {1, 2, 3}) {
        StippleRig g(0x0F0F, factor);
        // Pixel centres x + 0.5 from 0.5 to 99.5: columns 0..99, s = column.
        g.r.line(vtx(0.5f, 10.5f), vtx(100.5f, 10.5f), 1, true);
        g.r.flush();
        EXPECT_EQ(row(g.fb, 10, 0, 100), expected(0x0F0F, factor, 0, 100)) << "factor " << factor;
    }
    StippleRig g(0x8001, 1);
    g.r.line(vtx(0.5f, 10.5f), vtx(64.5f, 10.5f), 1, true);
    g.r.flush();
    EXPECT_EQ(row(g.fb, 10, 0, 64), expected(0x8001, 1, 0, 64));
}

TEST(RasterStipple, StripContinuesTheCounterLinesRestartIt) {
    // GL_LINE_STRIP through x = 0, 7, 20, 45: segment columns [0, 7), [7, 20), [20, 45).
    StippleRig g(0x0F0F, 1);
    g.r.line(vtx(0.5f, 5.5f), vtx(7.5f, 5.5f), 1, true);
    g.r.line(vtx(7.5f, 5.5f), vtx(20.5f, 5.5f), 1, false);
    g.r.line(vtx(20.5f, 5.5f), vtx(45.5f, 5.5f), 1, false);
    // GL_LINES with the same segments: each restarts at 0.
    g.r.line(vtx(0.5f, 9.5f), vtx(7.5f, 9.5f), 1, true);
    g.r.line(vtx(7.5f, 9.5f), vtx(20.5f, 9.5f), 1, true);
    g.r.line(vtx(20.5f, 9.5f), vtx(45.5f, 9.5f), 1, true);
    g.r.flush();
    EXPECT_EQ(row(g.fb, 5, 0, 45), expected(0x0F0F, 1, 0, 45));
    EXPECT_EQ(row(g.fb, 9, 0, 45),
              expected(0x0F0F, 1, 0, 7) + expected(0x0F0F, 1, 0, 13) + expected(0x0F0F, 1, 0, 25));
    // A segment wholly outside the framebuffer still advances the counter.
    StippleRig h(0x00FF, 1);
    h.r.line(vtx(-30.5f, 5.5f), vtx(-20.5f, 5.5f), 1, true);  // 10 columns, none visible
    h.r.line(vtx(0.5f, 5.5f), vtx(40.5f, 5.5f), 1, false);
    h.r.flush();
    EXPECT_EQ(row(h.fb, 5, 0, 40), expected(0x00FF, 1, 10, 40));
}

TEST(RasterStipple, ReverseDirectionAndYMajor) {
    StippleRig g(0x00F3, 2);
    // Right to left from the centre of pixel 60 (inside its diamond: produced)
    // to that of pixel 0 (not exited: not produced): the counter starts at column 60.
    g.r.line(vtx(60.5f, 20.5f), vtx(0.5f, 20.5f), 0, true);
    // y-major, bottom to top: the counter follows rows.
    g.r.line(vtx(100.5f, 0.5f), vtx(100.5f, 60.5f), 0, true);
    g.r.flush();
    const std::string e = expected(0x00F3, 2, 0, 60);
    std::string got;
    for (int x = 60; x >= 1; --x) got += lit(g.fb, x, 20) ? '#' : '.';
    EXPECT_FALSE(lit(g.fb, 0, 20));
    EXPECT_EQ(got, e);
    got.clear();
    for (int y = 0; y < 60; ++y) got += lit(g.fb, 100, y) ? '#' : '.';
    EXPECT_EQ(got, e);
}

TEST(RasterStipple, WideLineColumnsShareOneCounter) {
    StippleRig g(0x3333, 2, 3.0f);
    g.r.line(vtx(0.5f, 20.5f), vtx(80.5f, 30.5f), 1, true);
    g.r.flush();
    // Every column holds either all 3 fragments of the band or none, by the
    // counter of its column.
    const std::string e = expected(0x3333, 2, 0, 80);
    for (int x = 0; x < 80; ++x) {
        int n = 0;
        for (int y = 0; y < 64; ++y) n += lit(g.fb, x, y);
        EXPECT_EQ(n, e[size_t(x)] == '#' ? 3 : 0) << "column " << x;
    }
}

TEST(RasterStipple, SameFragmentsUnderScissorTilesAndThreads) {
    // A long slanted stippled line across tiles: the pixels inside a scissor
    // box are those of the unscissored line, for 1 and 4 threads.
    std::vector<uint32_t> ref;
    for (int threads : {1, 4}) {
        for (int scissor = 0; scissor < 2; ++scissor) {
            Framebuffer fb;
            fb.resize(256, 200);
            Rasterizer r(threads);
            r.bind(&fb);
            r.set_state(state([](DrawState& s) {
                s.line_stipple = true;
                s.line_stipple_pattern = 0x1C7B;
                s.line_stipple_factor = 3;
                s.line_width = 2.0f;
            }));
            if (scissor)
                r.set_state(state([](DrawState& s) {
                    s.line_stipple = true;
                    s.line_stipple_pattern = 0x1C7B;
                    s.line_stipple_factor = 3;
                    s.line_width = 2.0f;
                    s.scissor_test = true;
                    s.scissor_x = 70, s.scissor_y = 30, s.scissor_w = 120, s.scissor_h = 140;
                }));
            r.line(vtx(2.2f, 3.7f), vtx(251.3f, 190.1f), 1, true);
            r.line(vtx(251.3f, 190.1f), vtx(10.0f, 150.0f), 1, false);
            r.flush();
            if (ref.empty()) {
                ref = fb.color;
                continue;
            }
            for (int y = 0; y < 200; ++y)
                for (int x = 0; x < 256; ++x) {
                    const bool in = !scissor || (x >= 70 && x < 190 && y >= 30 && y < 170);
                    const uint32_t want = in ? ref[size_t(y) * 256 + x] : 0u;
                    ASSERT_EQ(fb.color[size_t(y) * 256 + x], want) << threads << " threads, scissor " << scissor
                                                                   << " at " << x << "," << y;
                }
        }
    }
}

TEST(RasterStipple, SmoothLinesStippleByColumn) {
    Direct d(96, 32);
    d.state.line_stipple = true;
    d.state.line_stipple_pattern = 0x0F0F;
    d.state.line_stipple_factor = 1;
    Prim p;
    int64_t cols = 0;
    ASSERT_TRUE(raster::setup_smooth_line(d.sc, vtx(0.5f, 10.5f), vtx(64.5f, 10.5f), 1.0f, nullptr, p, cols));
    EXPECT_EQ(cols, 64);
    p.smooth.stipple.s0 = 0;
    d.run(p);
    const std::string e = expected(0x0F0F, 1, 0, 64);
    for (int x = 0; x < 64; ++x) EXPECT_EQ(g_rec.at(x, 10) > 0, e[size_t(x)] == '#') << x;
}

// ---------------------------------------------------------------------------
// 3.3: points of their own size (point parameters).

TEST(RasterPointSize, PerVertexSizeRoundedForAliasedPoints) {
    Framebuffer fb;
    fb.resize(64, 64);
    Rasterizer r(1);
    r.bind(&fb);
    r.set_state(state([](DrawState& s) { s.point_size = 5.0f; }));
    auto count = [&](int x0, int y0) {
        int n = 0;
        for (int y = y0 - 6; y < y0 + 6; ++y)
            for (int x = x0 - 6; x < x0 + 6; ++x) n += lit(fb, x, y);
        return n;
    };
    r.point(vtx(10.5f, 10.5f), 3.4f);   // 3
    r.point(vtx(30.0f, 10.0f), 3.6f);   // 4
    r.point(vtx(50.5f, 10.5f), 0.0f);   // the state's 5
    r.point(vtx(10.5f, 40.5f), 0.2f);   // clamped to 1
    r.flush();
    EXPECT_EQ(count(10, 10), 9);
    EXPECT_EQ(count(30, 10), 16);
    EXPECT_EQ(count(50, 10), 25);
    EXPECT_EQ(count(10, 40), 1);
    r.point(vtx(30.5f, 40.5f), 1000.0f);  // clamped to the range (255), covers the framebuffer
    r.flush();
    EXPECT_TRUE(lit(fb, 0, 63) && lit(fb, 63, 0));
    EXPECT_EQ(raster::aliased_point_size(2.5f), 3);
    EXPECT_EQ(raster::aliased_point_size(1000.0f), 255);
    EXPECT_EQ(raster::aliased_point_size(NAN), 1);
}

TEST(RasterPointSize, PerVertexSizeIsTheSmoothDiameter) {
    Framebuffer fb;
    fb.resize(64, 64);
    Rasterizer r(1);
    r.bind(&fb);
    r.set_state(state([](DrawState& s) {
        s.point_smooth = true;
        s.point_size = 2.0f;
    }));
    r.point(vtx(32.5f, 32.5f), 12.0f);
    r.flush();
    // Pixels at distance up to ~5.3 from the centre are produced (the circle of diameter 12).
    EXPECT_TRUE(lit(fb, 32 + 5, 32));
    EXPECT_TRUE(lit(fb, 32, 32 - 5));
    EXPECT_FALSE(lit(fb, 32 + 7, 32));
    EXPECT_FALSE(lit(fb, 32 + 5, 32 + 5));
}

// The line coverage against pixels of Debian's OSMesa (Mesa 22.3.6 llvmpipe;
// softpipe gives the same bytes): white lines, alpha = coverage, read back
// as 8-bit values. Ours to within one unit of 255.
TEST(RasterAACoverage, SmoothLineMatchesLlvmpipeValues) {
    struct Px {
        int x, y, v;
    };
    struct Case {
        float x0, y0, x1, y1, w;
        std::vector<Px> px;
    } cases[] = {
        {2, 6, 20, 10, 1, {{4, 6, 241}, {4, 7, 20}, {2, 5, 90}, {3, 5, 48}, {1, 6, 12}, {2, 6, 158}, {19, 10, 90}}},
        {2, 20, 20, 30, 3, {{1, 20, 78}, {2, 19, 177}, {3, 19, 213}, {4, 19, 89}, {2, 18, 24}, {10, 24, 255}}},
        {2, 15, 20, 15, 3, {{5, 13, 128}, {5, 14, 255}, {5, 15, 255}, {5, 16, 128}, {1, 14, 0}, {19, 14, 255}}},
    };
    for (const Case& c : cases) {
        Direct d(64, 64);
        Prim p;
        int64_t cols = 0;
        ASSERT_TRUE(raster::setup_smooth_line(d.sc, vtx(c.x0, c.y0), vtx(c.x1, c.y1), c.w, nullptr, p, cols));
        for (const Px& q : c.px)
            EXPECT_NEAR(std::lround(255.0 * raster::smooth_coverage(p, q.x, q.y)), q.v, 1) << q.x << "," << q.y;
    }
}
