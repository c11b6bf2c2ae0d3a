// Unit tests of the raster stage (libgl_shim/raster, libgl_shim/fragment):
// fill rule, interpolation, fragment operations, lines, points, threads and
// robustness, asserting on pixels.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "fragment/block.h"
#include "fragment/routine.h"
#include "raster/raster.h"

using glshim::Framebuffer;
using glshim::raster::DepthFunc;
using glshim::raster::DrawState;
using glshim::raster::Rasterizer;
using glshim::raster::Vertex;

namespace {

Vertex vtx(float x, float y, float z = 0.5f, float r = 1, float g = 1, float b = 1, float a = 1,
           float inv_w = 1.0f) {
    Vertex v{};
    v.x = x;
    v.y = y;
    v.z = z;
    v.inv_w = inv_w;
    v.var[0] = r;
    v.var[1] = g;
    v.var[2] = b;
    v.var[3] = a;
    return v;
}

std::shared_ptr<const DrawState> state(void (*edit)(DrawState&) = nullptr) {
    auto s = std::make_shared<DrawState>();
    if (edit) edit(*s);
    return s;
}

uint32_t px(const Framebuffer& fb, int x, int y) { return fb.color[size_t(y) * fb.width + x]; }
uint32_t dp(const Framebuffer& fb, int x, int y) { return fb.depth[size_t(y) * fb.width + x]; }

constexpr uint32_t kWhite = 0xFFFFFFFFu;

// Renders each triangle alone into a fresh framebuffer and sums coverage.
std::vector<int> coverage_sum(int w, int h, const std::vector<std::array<Vertex, 3>>& tris, int threads = 1) {
    std::vector<int> sum(size_t(w) * h, 0);
    Framebuffer fb;
    Rasterizer r(threads);
    r.bind(&fb);
    r.set_state(state());
    for (const auto& t : tris) {
        fb.resize(w, h);
        r.bind(&fb);
        r.triangle(t[0], t[1], t[2], 2);
        r.flush();
        for (size_t i = 0; i < sum.size(); ++i) sum[i] += fb.color[i] != 0 ? 1 : 0;
    }
    return sum;
}

}  // namespace

// ---------------------------------------------------------------------------
// Fill rule (3.5.1): shared edges cover every pixel exactly once.

TEST(RasterFillRule, GridCoversEachPixelOnce) {
    const int W = 48, H = 40;
    std::mt19937 rng(1234);
    // Offsets: exactly on pixel centres, on pixel edges, and random sub-pixel.
    const float offsets[][2] = {{0.5f, 0.5f}, {0.0f, 0.0f}, {0.25f, 0.75f}, {0.123f, 0.877f}};
    for (const auto& off : offsets) {
        for (int winding = 0; winding < 2; ++winding) {
            for (int jitter = 0; jitter < 2; ++jitter) {
                const int N = 6;
                const float step = 6.0f;
                std::uniform_real_distribution<float> d(-1.7f, 1.7f);
                std::vector<std::array<float, 2>> g((N + 1) * (N + 1));
                for (int j = 0; j <= N; ++j)
                    for (int i = 0; i <= N; ++i) {
                        const bool inner = i > 0 && j > 0 && i < N && j < N;
                        float x = 4.0f + off[0] + i * step, y = 3.0f + off[1] + j * step;
                        if (jitter && inner) {
                            x += d(rng);
                            y += d(rng);
                            // Quantise to the lattice so ties on pixel centres happen.
                            x = std::round(x * 4.0f) / 4.0f + off[0] - std::floor(off[0]);
                            y = std::round(y * 4.0f) / 4.0f;
                        }
                        g[j * (N + 1) + i] = {x, y};
                    }
                std::vector<std::array<Vertex, 3>> tris;
                for (int j = 0; j < N; ++j)
                    for (int i = 0; i < N; ++i) {
                        auto P = [&](int a, int b) {
                            const auto& q = g[(j + b) * (N + 1) + (i + a)];
                            return vtx(q[0], q[1]);
                        };
                        // Alternate the diagonal and the winding per cell.
                        const bool flip = ((i + j) & 1) != 0;
                        Vertex a = P(0, 0), b = P(1, 0), c = P(1, 1), e = P(0, 1);
                        std::array<Vertex, 3> t1 = flip ? std::array<Vertex, 3>{a, b, e} : std::array<Vertex, 3>{a, b, c};
                        std::array<Vertex, 3> t2 = flip ? std::array<Vertex, 3>{b, c, e} : std::array<Vertex, 3>{a, c, e};
                        if (winding ^ (i & 1)) {
                            std::swap(t1[1], t1[2]);
                        }
                        if (winding) std::swap(t2[0], t2[1]);
                        tris.push_back(t1);
                        tris.push_back(t2);
                    }
                const std::vector<int> sum = coverage_sum(W, H, tris);
                // Inside the outer rectangle (strictly): exactly once.
                const float x0 = 4.0f + off[0], y0 = 3.0f + off[1];
                const float x1 = x0 + N * step, y1 = y0 + N * step;
                for (int y = 0; y < H; ++y)
                    for (int x = 0; x < W; ++x) {
                        const float cx = x + 0.5f, cy = y + 0.5f;
                        const int s = sum[size_t(y) * W + x];
                        ASSERT_LE(s, 1) << "pixel " << x << "," << y;
                        if (cx > x0 && cx < x1 && cy > y0 && cy < y1) {
                            ASSERT_EQ(s, 1) << "pixel " << x << "," << y << " offset " << off[0] << ","
                                            << off[1] << " winding " << winding << " jitter " << jitter;
                        }
                        if (cx < x0 || cx > x1 || cy < y0 || cy > y1) {
                            ASSERT_EQ(s, 0);
                        }
                    }
            }
        }
    }
}

TEST(RasterFillRule, FanAroundCentreCoversEachPixelOnce) {
    const int W = 64, H = 64;
    const float centres[][2] = {{32.5f, 32.5f}, {32.0f, 32.0f}, {31.3f, 32.7f}};
    for (const auto& c : centres) {
        for (int winding = 0; winding < 2; ++winding) {
            for (int n : {3, 4, 7, 16, 33}) {
                const double R = 25.0;
                std::vector<std::array<float, 2>> ring;
                for (int k = 0; k < n; ++k) {
                    const double a = 2.0 * M_PI * k / n + 0.1;
                    // Round ring points to 1/8 pixel to create exact ties.
                    ring.push_back({float(std::round((c[0] + R * std::cos(a)) * 8) / 8),
                                    float(std::round((c[1] + R * std::sin(a)) * 8) / 8)});
                }
                std::vector<std::array<Vertex, 3>> tris;
                for (int k = 0; k < n; ++k) {
                    const auto& p = ring[k];
                    const auto& q = ring[(k + 1) % n];
                    Vertex vc = vtx(c[0], c[1]), vp = vtx(p[0], p[1]), vq = vtx(q[0], q[1]);
                    if (winding ^ (k & 1)) tris.push_back({vc, vq, vp});
                    else tris.push_back({vp, vq, vc});
                }
                const std::vector<int> sum = coverage_sum(W, H, tris);
                for (int y = 0; y < H; ++y)
                    for (int x = 0; x < W; ++x) {
                        const int s = sum[size_t(y) * W + x];
                        ASSERT_LE(s, 1) << x << "," << y << " n=" << n;
                        // Strictly inside the convex ring (margin 1e-3): exactly once.
                        bool inside = true;
                        for (int k = 0; k < n && inside; ++k) {
                            const auto& p = ring[k];
                            const auto& q = ring[(k + 1) % n];
                            const double cr = (q[0] - p[0]) * (y + 0.5 - p[1]) - (q[1] - p[1]) * (x + 0.5 - p[0]);
                            const double len = std::hypot(q[0] - p[0], q[1] - p[1]);
                            inside = cr / len > 1e-3;
                        }
                        if (inside) {
                            ASSERT_EQ(s, 1) << x << "," << y << " n=" << n << " winding " << winding;
                        }
                    }
            }
        }
    }
}

TEST(RasterFillRule, LeftAndBottomEdgesAreIncluded) {
    // A square exactly on pixel centres: [2.5, 6.5] x [3.5, 7.5]. Centres on
    // the left and bottom edges belong to it, the right and top ones do not.
    Framebuffer fb;
    fb.resize(16, 16);
    Rasterizer r(1);
    r.bind(&fb);
    r.set_state(state());
    const Vertex a = vtx(2.5f, 3.5f), b = vtx(6.5f, 3.5f), c = vtx(6.5f, 7.5f), d = vtx(2.5f, 7.5f);
    r.triangle(a, b, c, 2);
    r.triangle(a, c, d, 2);
    r.flush();
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) {
            const bool in = x >= 2 && x < 6 && y >= 3 && y < 7;
            EXPECT_EQ(px(fb, x, y) != 0, in) << x << "," << y;
        }
}

TEST(RasterFillRule, DegenerateTrianglesDrawNothing) {
    Framebuffer fb;
    fb.resize(16, 16);
    Rasterizer r(1);
    r.bind(&fb);
    r.set_state(state());
    r.triangle(vtx(1, 1), vtx(10, 10), vtx(5, 5), 0);         // collinear
    r.triangle(vtx(3.5f, 3.5f), vtx(3.5f, 3.5f), vtx(9, 2), 0);  // repeated vertex
    r.triangle(vtx(2, 2), vtx(2.001f, 2.001f), vtx(2.002f, 2.002f), 0);
    r.flush();
    for (uint32_t c : fb.color) ASSERT_EQ(c, 0u);
}

// ---------------------------------------------------------------------------
// Fragment operations (4.1).

namespace {
void fullscreen_quad(Rasterizer& r, int w, int h, float z, float cr, float cg, float cb, float ca) {
    const Vertex a = vtx(0, 0, z, cr, cg, cb, ca), b = vtx(float(w), 0, z, cr, cg, cb, ca);
    const Vertex c = vtx(float(w), float(h), z, cr, cg, cb, ca), d = vtx(0, float(h), z, cr, cg, cb, ca);
    r.triangle(a, b, c, 2);
    r.triangle(a, c, d, 2);
}
}  // namespace

TEST(RasterFragment, DepthFuncs) {
    const DepthFunc funcs[] = {DepthFunc::Never,   DepthFunc::Less,     DepthFunc::Equal,
                               DepthFunc::Lequal,  DepthFunc::Greater,  DepthFunc::Notequal,
                               DepthFunc::Gequal,  DepthFunc::Always};
    const uint32_t stored = 0x800000u;  // = round(0.5 * 0xFFFFFF)
    for (DepthFunc f : funcs) {
        for (float z : {0.25f, 0.5f, 0.75f}) {
            for (bool write : {false, true}) {
                Framebuffer fb;
                fb.resize(20, 12);
                Rasterizer r(1);
                r.bind(&fb);
                r.clear(true, 0, 0xF, true, stored, false, 0, 0, 0, 0);
                auto s = std::make_shared<DrawState>();
                s->depth_test = true;
                s->depth_func = f;
                s->depth_write = write;
                r.set_state(s);
                fullscreen_quad(r, 20, 12, z, 1, 1, 1, 1);
                r.flush();
                const uint32_t zi = uint32_t(std::lround(double(z) * 0xFFFFFF));
                bool pass = false;
                switch (f) {
                case DepthFunc::Never: pass = false; break;
                case DepthFunc::Less: pass = zi < stored; break;
                case DepthFunc::Equal: pass = zi == stored; break;
                case DepthFunc::Lequal: pass = zi <= stored; break;
                case DepthFunc::Greater: pass = zi > stored; break;
                case DepthFunc::Notequal: pass = zi != stored; break;
                case DepthFunc::Gequal: pass = zi >= stored; break;
                case DepthFunc::Always: pass = true; break;
                }
                for (int y = 0; y < 12; ++y)
                    for (int x = 0; x < 20; ++x) {
                        ASSERT_EQ(px(fb, x, y), pass ? kWhite : 0u) << int(f) << " z=" << z;
                        ASSERT_EQ(dp(fb, x, y), pass && write ? zi : stored) << int(f) << " z=" << z;
                    }
            }
        }
    }
}

TEST(RasterFragment, DepthTestDisabledDoesNotWriteDepth) {
    Framebuffer fb;
    fb.resize(8, 8);
    Rasterizer r(1);
    r.bind(&fb);
    r.set_state(state([](DrawState& s) { s.depth_test = false; s.depth_write = true; }));
    fullscreen_quad(r, 8, 8, 0.1f, 1, 0, 0, 1);
    r.flush();
    for (uint32_t d : fb.depth) ASSERT_EQ(d, glshim::kDepthMax);
    for (uint32_t c : fb.color) ASSERT_EQ(c, 0xFF0000FFu);
}

TEST(RasterFragment, DepthConversionAndInterpolation) {
    // z varies linearly across a quad in window space; each pixel's depth is
    // round(z(centre) * 0xFFFFFF) within one unit.
    Framebuffer fb;
    fb.resize(64, 8);
    Rasterizer r(1);
    r.bind(&fb);
    r.set_state(state([](DrawState& s) { s.depth_test = true; s.depth_func = DepthFunc::Always; }));
    const Vertex a = vtx(0, 0, 0.0f), b = vtx(64, 0, 1.0f), c = vtx(64, 8, 1.0f), d = vtx(0, 8, 0.0f);
    r.triangle(a, b, c, 2);
    r.triangle(a, c, d, 2);
    r.flush();
    for (int x = 0; x < 64; ++x) {
        const double z = (x + 0.5) / 64.0;
        EXPECT_NEAR(double(dp(fb, x, 3)), z * 0xFFFFFF, 1.0) << x;
    }
}

TEST(RasterFragment, Scissor) {
    Framebuffer fb;
    fb.resize(40, 30);
    Rasterizer r(1);
    r.bind(&fb);
    r.set_state(state([](DrawState& s) {
        s.scissor_test = true;
        s.scissor_x = 5;
        s.scissor_y = 7;
        s.scissor_w = 13;
        s.scissor_h = 9;
    }));
    fullscreen_quad(r, 40, 30, 0.5f, 1, 1, 1, 1);
    r.flush();
    for (int y = 0; y < 30; ++y)
        for (int x = 0; x < 40; ++x) {
            const bool in = x >= 5 && x < 18 && y >= 7 && y < 16;
            ASSERT_EQ(px(fb, x, y), in ? kWhite : 0u) << x << "," << y;
        }
    // Scissored clear, and a scissor box partly outside the framebuffer.
    r.clear(true, 0x11223344u, 0xF, true, 0x123, true, -3, 25, 10, 100);
    r.flush();
    for (int y = 0; y < 30; ++y)
        for (int x = 0; x < 40; ++x) {
            const bool in = x < 7 && y >= 25;
            if (in) {
                ASSERT_EQ(px(fb, x, y), 0x11223344u);
                ASSERT_EQ(dp(fb, x, y), 0x123u);
            } else {
                ASSERT_EQ(dp(fb, x, y), glshim::kDepthMax);
            }
        }
}

TEST(RasterFragment, ColorMask) {
    Framebuffer fb;
    fb.resize(16, 16);
    Rasterizer r(1);
    r.bind(&fb);
    r.clear(true, 0x44332211u, 0xF, false, 0, false, 0, 0, 0, 0);
    r.set_state(state([](DrawState& s) { s.color_mask = 0x5; }));  // red and blue
    fullscreen_quad(r, 16, 16, 0.5f, 1, 1, 1, 1);
    r.flush();
    for (uint32_t c : fb.color) ASSERT_EQ(c, 0x44FF22FFu);
    r.set_state(state([](DrawState& s) { s.color_mask = 0; }));
    fullscreen_quad(r, 16, 16, 0.5f, 0, 0, 0, 0);
    r.flush();
    for (uint32_t c : fb.color) ASSERT_EQ(c, 0x44FF22FFu);
    // glClear honours the colour mask too (4.2.3).
    r.clear(true, 0x00000000u, 0x8, false, 0, false, 0, 0, 0, 0);
    r.flush();
    for (uint32_t c : fb.color) ASSERT_EQ(c, 0x00FF22FFu);
}

TEST(RasterFragment, ColorConversionRoundsToNearest) {
    Framebuffer fb;
    fb.resize(8, 8);
    Rasterizer r(1);
    r.bind(&fb);
    r.set_state(state());
    // 0.5*255 = 127.5 -> 128; 0.2*255 = 51; 1.5 clamps to 255; -1 to 0.
    fullscreen_quad(r, 8, 8, 0.5f, 0.5f, 0.2f, 1.5f, -1.0f);
    r.flush();
    for (uint32_t c : fb.color) ASSERT_EQ(c, 0x00FF3380u);
}

TEST(RasterShading, FlatUsesProvokingVertex) {
    for (int provoking = 0; provoking < 3; ++provoking) {
        Framebuffer fb;
        fb.resize(32, 32);
        Rasterizer r(1);
        r.bind(&fb);
        r.set_state(state([](DrawState& s) { s.flat = true; }));
        const Vertex a = vtx(1, 1, 0.5f, 1, 0, 0, 1), b = vtx(30, 2, 0.5f, 0, 1, 0, 1),
                     c = vtx(10, 30, 0.5f, 0, 0, 1, 1);
        r.triangle(a, b, c, provoking);
        r.flush();
        const uint32_t expect[3] = {0xFF0000FFu, 0xFF00FF00u, 0xFFFF0000u};
        int n = 0;
        for (uint32_t col : fb.color)
            if (col) {
                ASSERT_EQ(col, expect[provoking]);
                ++n;
            }
        EXPECT_GT(n, 300);
    }
}

TEST(RasterShading, SmoothInterpolatesColour) {
    Framebuffer fb;
    fb.resize(64, 4);
    Rasterizer r(1);
    r.bind(&fb);
    r.set_state(state());
    // Red ramps from 0 at x=0 to 1 at x=64 (screen-linear since all 1/w = 1).
    const Vertex a = vtx(0, 0, 0.5f, 0, 0, 0, 1), b = vtx(64, 0, 0.5f, 1, 0, 0, 1);
    const Vertex c = vtx(64, 4, 0.5f, 1, 0, 0, 1), d = vtx(0, 4, 0.5f, 0, 0, 0, 1);
    r.triangle(a, b, c, 2);
    r.triangle(a, c, d, 2);
    r.flush();
    for (int x = 0; x < 64; ++x) {
        const double expect = (x + 0.5) / 64.0 * 255.0;
        EXPECT_NEAR(double(px(fb, x, 1) & 0xFF), expect, 0.51) << x;
        EXPECT_EQ(px(fb, x, 1) >> 8, 0xFF0000u);
    }
}

TEST(RasterShading, PerspectiveCorrectInterpolation) {
    // A quad whose right side is 4x farther away (1/w = 0.25): the attribute
    // u (red) is 0 on the left and 1 on the right. At screen fraction t the
    // perspective-correct value is t*w1 / ((1-t)*w0 + t*w1) (3.5.1, eq. 3.4).
    for (bool persp : {true, false}) {
        Framebuffer fb;
        fb.resize(100, 4);
        Rasterizer r(1);
        r.bind(&fb);
        auto st = std::make_shared<DrawState>();
        st->perspective = persp;
        r.set_state(st);
        const float w0 = 1.0f, w1 = 0.25f;
        const Vertex a = vtx(0, 0, 0.5f, 0, 0, 0, 1, w0), b = vtx(100, 0, 0.5f, 1, 0, 0, 1, w1);
        const Vertex c = vtx(100, 4, 0.5f, 1, 0, 0, 1, w1), d = vtx(0, 4, 0.5f, 0, 0, 0, 1, w0);
        r.triangle(a, b, c, 2);
        r.triangle(a, c, d, 2);
        r.flush();
        for (int x = 0; x < 100; ++x) {
            const double t = (x + 0.5) / 100.0;
            const double u = persp ? t * w1 / ((1 - t) * w0 + t * w1) : t;
            EXPECT_NEAR(double(px(fb, x, 2) & 0xFF), u * 255.0, 0.51) << x << " persp " << persp;
        }
    }
}

namespace {
struct ShadeUser {
    int calls = 0;
};
void shade_fn(const void* user, glshim::fragment::FragBlock& b) {
    for (uint64_t m = b.mask; m; m &= m - 1) {
        const int l = __builtin_ctzll(m);
        ++const_cast<ShadeUser*>(static_cast<const ShadeUser*>(user))->calls;
        b.color[0][l] = b.var[4][l];  // a varying beyond the colour
        b.color[1][l] = b.var[1][l];
        b.color[2][l] = 0.0f;
        b.color[3][l] = 1.0f;
    }
}
}  // namespace

TEST(RasterShading, ShaderGetsInterpolatedVaryings) {
    Framebuffer fb;
    fb.resize(64, 4);
    Rasterizer r(1);
    r.bind(&fb);
    ShadeUser user;
    auto s = std::make_shared<DrawState>();
    s->shade = shade_fn;
    s->shade_user = &user;
    s->num_varyings = 5;
    r.set_state(s);
    Vertex a = vtx(0, 0, 0.5f, 0, 0.2f, 0, 1), b = vtx(64, 0, 0.5f, 0, 0.2f, 0, 1);
    Vertex c = vtx(64, 4, 0.5f, 0, 0.2f, 0, 1), d = vtx(0, 4, 0.5f, 0, 0.2f, 0, 1);
    a.var[4] = d.var[4] = 0.0f;
    b.var[4] = c.var[4] = 1.0f;
    r.triangle(a, b, c, 2);
    r.triangle(a, c, d, 2);
    r.flush();
    EXPECT_EQ(user.calls, 64 * 4);
    for (int x = 0; x < 64; ++x) {
        EXPECT_NEAR(double(px(fb, x, 1) & 0xFF), (x + 0.5) / 64.0 * 255.0, 0.51);
        EXPECT_EQ((px(fb, x, 1) >> 8) & 0xFF, 51u);
    }
}

// ---------------------------------------------------------------------------
// Lines (3.4) and points (3.3).

namespace {
std::vector<int> draw_lines(int w, int h, const std::vector<std::array<Vertex, 2>>& lines, float width = 1.0f) {
    std::vector<int> sum(size_t(w) * h, 0);
    Framebuffer fb;
    Rasterizer r(1);
    auto s = std::make_shared<DrawState>();
    s->line_width = width;
    r.set_state(s);
    for (const auto& l : lines) {
        fb.resize(w, h);
        r.bind(&fb);
        r.line(l[0], l[1], 1);
        r.flush();
        for (size_t i = 0; i < sum.size(); ++i) sum[i] += fb.color[i] ? 1 : 0;
    }
    return sum;
}
int count(const std::vector<int>& v) {
    int n = 0;
    for (int x : v) n += x;
    return n;
}
}  // namespace

TEST(RasterLine, HorizontalLineCoversTenPixels) {
    const auto s = draw_lines(16, 4, {{vtx(0.5f, 0.5f), vtx(10.5f, 0.5f)}});
    EXPECT_EQ(count(s), 10);
    for (int x = 0; x < 16; ++x) EXPECT_EQ(s[x], x < 10 ? 1 : 0) << x;
    // Reversed: the start pixel is drawn, the end pixel (x = 0) is not.
    const auto t = draw_lines(16, 4, {{vtx(10.5f, 0.5f), vtx(0.5f, 0.5f)}});
    EXPECT_EQ(count(t), 10);
    for (int x = 0; x < 16; ++x) EXPECT_EQ(t[x], x >= 1 && x <= 10 ? 1 : 0) << x;
}

TEST(RasterLine, ConnectedSegmentsShareNoPixel) {
    // A strip whose joints lie inside a diamond (at or near pixel centres):
    // the diamond-exit rule draws every joint exactly once. (A joint outside
    // every diamond at a sharp turn can be met by both segments, in GL too.)
    const std::vector<std::array<float, 2>> pts = {{0.5f, 0.5f}, {10.5f, 0.5f}, {20.5f, 7.5f}, {20.5f, 19.5f},
                                                   {3.4f, 17.6f}, {5.6f, 3.4f}, {12.7f, 12.4f}};
    std::vector<std::array<Vertex, 2>> lines;
    for (size_t i = 0; i + 1 < pts.size(); ++i)
        lines.push_back({vtx(pts[i][0], pts[i][1]), vtx(pts[i + 1][0], pts[i + 1][1])});
    const auto s = draw_lines(32, 32, lines);
    for (int v : s) ASSERT_LE(v, 1);
    // Joints at pixel centres, turning both ways, in both directions.
    const std::vector<std::array<float, 2>> star = {{16.5f, 16.5f}, {28.5f, 19.5f}, {16.5f, 16.5f}, {4.5f, 27.5f},
                                                    {16.5f, 16.5f}, {9.5f, 2.5f}, {16.5f, 16.5f}, {27.5f, 5.5f}};
    for (size_t i = 0; i + 1 < star.size(); i += 2) {
        const auto fwd = draw_lines(32, 32, {{vtx(star[i][0], star[i][1]), vtx(star[i + 1][0], star[i + 1][1])}});
        EXPECT_EQ(fwd[size_t(16) * 32 + 16], 1);  // the start is drawn
        const auto back = draw_lines(32, 32, {{vtx(star[i + 1][0], star[i + 1][1]), vtx(star[i][0], star[i][1])}});
        EXPECT_EQ(back[size_t(16) * 32 + 16], 0);  // the end is not
    }
}

TEST(RasterLine, DiamondExitRule) {
    // Diagonal through pixel centres: (0,0) .. (4,4), not (5,5).
    auto s = draw_lines(8, 8, {{vtx(0.5f, 0.5f), vtx(5.5f, 5.5f)}});
    EXPECT_EQ(count(s), 5);
    for (int i = 0; i < 5; ++i) EXPECT_EQ(s[size_t(i) * 8 + i], 1);
    // Vertical (y-major) line.
    s = draw_lines(8, 8, {{vtx(2.5f, 1.5f), vtx(2.5f, 6.5f)}});
    EXPECT_EQ(count(s), 5);
    for (int y = 1; y < 6; ++y) EXPECT_EQ(s[size_t(y) * 8 + 2], 1);
    // Starting just right of a pixel centre inside its diamond: drawn; just
    // outside the diamond (past the centre, going right): not drawn.
    s = draw_lines(16, 4, {{vtx(1.8f, 1.6f), vtx(6.5f, 1.5f)}});
    EXPECT_EQ(s[size_t(1) * 16 + 1], 1);
    s = draw_lines(16, 4, {{vtx(1.9f, 1.9f), vtx(6.5f, 1.5f)}});
    EXPECT_EQ(s[size_t(1) * 16 + 1], 0);
    // A segment ending short of a centre, outside its diamond: the column of
    // the end is not drawn.
    s = draw_lines(16, 4, {{vtx(0.5f, 1.5f), vtx(4.2f, 1.5f)}});
    EXPECT_EQ(count(s), 4);
    // Ending at x = 4.8 (pb inside pixel 4's diamond): pixel 4 not drawn.
    s = draw_lines(16, 4, {{vtx(0.5f, 1.5f), vtx(4.8f, 1.5f)}});
    EXPECT_EQ(count(s), 4);
    // Zero-length lines draw nothing.
    s = draw_lines(8, 8, {{vtx(3.5f, 3.5f), vtx(3.5f, 3.5f)}});
    EXPECT_EQ(count(s), 0);
}

TEST(RasterLine, WideLines) {
    // Width 3, x-major: a column of 3 pixels per x, centred on the line.
    auto s = draw_lines(16, 16, {{vtx(2.5f, 8.5f), vtx(12.5f, 8.5f)}}, 3.0f);
    EXPECT_EQ(count(s), 30);
    for (int x = 2; x < 12; ++x)
        for (int y = 7; y <= 9; ++y) EXPECT_EQ(s[size_t(y) * 16 + x], 1) << x << "," << y;
    // Width 2: rows 8 and 9 for a line at y = 9.0 (centres 8.5 and 9.5).
    s = draw_lines(16, 16, {{vtx(2.5f, 9.0f), vtx(12.5f, 9.0f)}}, 2.0f);
    EXPECT_EQ(count(s), 20);
    for (int x = 2; x < 12; ++x) {
        EXPECT_EQ(s[size_t(8) * 16 + x], 1);
        EXPECT_EQ(s[size_t(9) * 16 + x], 1);
    }
    // Width 4, y-major: a row of 4 pixels per y.
    s = draw_lines(16, 16, {{vtx(8.0f, 2.5f), vtx(8.0f, 12.5f)}}, 4.0f);
    EXPECT_EQ(count(s), 40);
    for (int y = 2; y < 12; ++y)
        for (int x = 6; x < 10; ++x) EXPECT_EQ(s[size_t(y) * 16 + x], 1) << x << "," << y;
}

TEST(RasterLine, FlatAndSmoothColour) {
    Framebuffer fb;
    fb.resize(32, 4);
    Rasterizer r(1);
    r.bind(&fb);
    r.set_state(state([](DrawState& s) { s.flat = true; }));
    r.line(vtx(0.5f, 1.5f, 0.5f, 1, 0, 0, 1), vtx(30.5f, 1.5f, 0.5f, 0, 0, 1, 1), 1);
    r.flush();
    for (int x = 0; x < 30; ++x) EXPECT_EQ(px(fb, x, 1), 0xFFFF0000u);
    r.set_state(state());
    r.line(vtx(0.5f, 2.5f, 0.5f, 0, 0, 0, 1), vtx(30.5f, 2.5f, 0.5f, 1, 0, 0, 1), 1);
    r.flush();
    for (int x = 0; x < 30; ++x) EXPECT_NEAR(double(px(fb, x, 2) & 0xFF), x / 30.0 * 255.0, 0.51) << x;
}

TEST(RasterPoint, Sizes) {
    struct Case {
        float x, y, size;
        int x0, y0, n;
    };
    const Case cases[] = {
        {5.5f, 5.5f, 1, 5, 5, 1}, {5.9f, 5.1f, 1, 5, 5, 1}, {5.5f, 5.5f, 2, 5, 5, 2},
        {5.0f, 5.0f, 2, 4, 4, 2}, {5.2f, 5.2f, 2, 4, 4, 2}, {5.5f, 5.5f, 3, 4, 4, 3},
        {5.9f, 5.9f, 3, 4, 4, 3}, {5.5f, 5.5f, 2.6f, 4, 4, 3}, {5.5f, 5.5f, 0.4f, 5, 5, 1},
    };
    for (const Case& c : cases) {
        Framebuffer fb;
        fb.resize(12, 12);
        Rasterizer r(1);
        r.bind(&fb);
        auto s = std::make_shared<DrawState>();
        s->point_size = c.size;
        r.set_state(s);
        r.point(vtx(c.x, c.y, 0.5f, 0, 1, 0, 1));
        r.flush();
        for (int y = 0; y < 12; ++y)
            for (int x = 0; x < 12; ++x) {
                const bool in = x >= c.x0 && x < c.x0 + c.n && y >= c.y0 && y < c.y0 + c.n;
                ASSERT_EQ(px(fb, x, y), in ? 0xFF00FF00u : 0u)
                    << "point " << c.x << "," << c.y << " size " << c.size << " pixel " << x << "," << y;
            }
    }
}

// ---------------------------------------------------------------------------
// Threads: identical bytes for 1, 2 and 4 threads on a busy scene.

namespace {
void busy_scene(Rasterizer& r, Framebuffer& fb) {
    fb.resize(301, 203);
    r.bind(&fb);
    std::mt19937 rng(42);
    std::uniform_real_distribution<float> X(-40.0f, 340.0f), Y(-40.0f, 240.0f), U(0.0f, 1.0f);
    r.clear(true, 0x10203040u, 0xF, true, glshim::kDepthMax, false, 0, 0, 0, 0);
    for (int batch = 0; batch < 40; ++batch) {
        auto s = std::make_shared<DrawState>();
        s->depth_test = batch % 3 != 0;
        s->depth_func = DepthFunc(batch % 8 == 0 ? 1 : batch % 8);
        s->depth_write = batch % 5 != 1;
        s->color_mask = batch % 7 == 3 ? 0x6 : 0xF;
        s->flat = batch % 4 == 2;
        s->perspective = batch % 6 != 5;
        s->scissor_test = batch % 9 == 4;
        s->scissor_x = 30;
        s->scissor_y = 20;
        s->scissor_w = 150;
        s->scissor_h = 120;
        s->line_width = float(1 + batch % 3);
        s->point_size = float(1 + batch % 4);
        r.set_state(s);
        for (int i = 0; i < 300; ++i) {
            auto rv = [&] {
                return vtx(X(rng), Y(rng), U(rng), U(rng), U(rng), U(rng), U(rng), 0.2f + U(rng));
            };
            const int kind = i % 10;
            if (kind < 7) r.triangle(rv(), rv(), rv(), i % 3);
            else if (kind < 9) r.line(rv(), rv(), i % 2);
            else r.point(rv());
        }
        if (batch % 13 == 12) r.clear(true, 0x0u, 0x9, batch % 2 == 0, 0x7FFFFF, true, 50, 50, 120, 90);
    }
    r.flush();
}
}  // namespace

TEST(RasterThreads, IdenticalBytesForAnyThreadCount) {
    Framebuffer ref;
    Rasterizer r1(1);
    busy_scene(r1, ref);
    const auto st1 = r1.stats();
    EXPECT_GT(st1.fragments_written, 100000u);
    for (int n : {2, 4}) {
        Framebuffer fb;
        Rasterizer rn(n);
        EXPECT_EQ(rn.threads(), n);
        busy_scene(rn, fb);
        ASSERT_EQ(fb.color, ref.color) << n << " threads";
        ASSERT_EQ(fb.depth, ref.depth) << n << " threads";
        const auto st = rn.stats();
        EXPECT_EQ(st.fragments_tested, st1.fragments_tested);
        EXPECT_EQ(st.fragments_written, st1.fragments_written);
        EXPECT_EQ(rn.path_counts(), r1.path_counts());
    }
}

TEST(RasterThreads, QueueFlushesWhenLargeAndKeepsOrder) {
    // Many more primitives than one scene holds, each overdrawing the last.
    for (int n : {1, 3}) {
        Framebuffer fb;
        fb.resize(70, 70);
        Rasterizer r(n);
        r.bind(&fb);
        r.set_state(state());
        for (int i = 0; i < 30000; ++i) {
            const float c = float(i % 256) / 255.0f;
            r.triangle(vtx(0, 0, 0.5f, c, 0, 0, 1), vtx(70, 0, 0.5f, c, 0, 0, 1), vtx(0, 70, 0.5f, c, 0, 0, 1), 0);
        }
        r.flush();
        EXPECT_EQ(px(fb, 5, 5), 0xFF000000u | uint32_t((30000 - 1) % 256));
    }
}

// ---------------------------------------------------------------------------
// Robustness.

TEST(RasterRobustness, HugeAndNonFiniteCoordinates) {
    const float inf = std::numeric_limits<float>::infinity();
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (int n : {1, 2}) {
        Framebuffer fb;
        fb.resize(37, 29);
        Rasterizer r(n);
        r.bind(&fb);
        r.set_state(state([](DrawState& s) { s.depth_test = true; s.point_size = 64; s.line_width = 64; }));
        const float big[] = {1e30f, -1e30f, 3e9f, -3e9f, 1e7f, -1e7f, 2e6f};
        for (float b : big) {
            r.triangle(vtx(b, 10), vtx(-b, 12), vtx(10, b), 0);
            r.triangle(vtx(b, b), vtx(-b, b), vtx(10, 10), 0);
            r.line(vtx(b, 3), vtx(-b, 20), 0);
            r.line(vtx(b, b), vtx(5, 5), 0);
            r.point(vtx(b, 5));
        }
        r.triangle(vtx(nan, 1), vtx(10, 10), vtx(20, 1), 0);
        r.triangle(vtx(inf, 1), vtx(10, 10), vtx(20, 1), 0);
        r.triangle(vtx(1, 1), vtx(10, -inf), vtx(20, 1), 0);
        r.triangle(vtx(1, 1, nan), vtx(10, 10), vtx(20, 1), 0);
        r.triangle(vtx(1, 1, 0.5f, 1, 1, 1, 1, nan), vtx(10, 10), vtx(20, 1), 0);
        r.line(vtx(nan, nan), vtx(3, 3), 0);
        r.line(vtx(inf, 3), vtx(3, 3), 0);
        r.point(vtx(nan, 3));
        r.point(vtx(3, inf));
        r.flush();
        EXPECT_EQ(fb.color.size(), size_t(37 * 29));
    }
}

TEST(RasterRobustness, HugeTriangleCoversTheFramebuffer) {
    // A triangle far beyond the guard band still covers every pixel it should.
    for (int n : {1, 2}) {
        Framebuffer fb;
        fb.resize(130, 70);
        Rasterizer r(n);
        r.bind(&fb);
        r.set_state(state());
        r.triangle(vtx(-1e9f, -1e9f), vtx(1e9f, -1e9f), vtx(0, 1e9f), 0);
        r.flush();
        for (uint32_t c : fb.color) ASSERT_EQ(c, kWhite);
        // Its right half only: x > 65.
        fb.resize(130, 70);
        r.bind(&fb);
        r.triangle(vtx(65, -3e8f), vtx(4e8f, 35), vtx(65, 3e8f), 0);
        r.flush();
        for (int y = 0; y < 70; ++y)
            for (int x = 0; x < 130; ++x) ASSERT_EQ(px(fb, x, y) != 0, x >= 65) << x << "," << y;
    }
}

TEST(RasterRobustness, NoFramebufferIsANoOp) {
    Rasterizer r(2);
    r.set_state(state());
    r.triangle(vtx(0, 0), vtx(10, 0), vtx(0, 10), 0);
    r.line(vtx(0, 0), vtx(10, 0), 0);
    r.point(vtx(1, 1));
    r.clear(true, 0, 0xF, true, 0, false, 0, 0, 0, 0);
    r.flush();
    r.bind(nullptr);
    EXPECT_EQ(r.bound(), nullptr);
    r.triangle(vtx(0, 0), vtx(10, 0), vtx(0, 10), 0);
    r.flush();
    Framebuffer empty;  // 0 x 0
    r.bind(&empty);
    r.triangle(vtx(0, 0), vtx(10, 0), vtx(0, 10), 0);
    r.flush();
    r.set_state(nullptr);
    EXPECT_EQ(r.stats().fragments_tested, 0u);
}

TEST(RasterStats, CountsAndPaths) {
    Framebuffer fb;
    fb.resize(16, 16);
    Rasterizer r(1);
    r.bind(&fb);
    r.set_state(state([](DrawState& s) { s.depth_test = true; s.depth_func = DepthFunc::Lequal; }));
    fullscreen_quad(r, 16, 16, 0.5f, 1, 1, 1, 1);
    r.line(vtx(0.5f, 0.5f), vtx(10.5f, 0.5f), 1);
    r.point(vtx(3.5f, 3.5f));
    r.flush();
    const auto st = r.stats();
    EXPECT_EQ(st.triangles, 2u);
    EXPECT_EQ(st.lines, 1u);
    EXPECT_EQ(st.points, 1u);
    EXPECT_EQ(st.fragments_tested, 256u + 10u + 1u);
    EXPECT_EQ(st.fragments_written, 256u + 10u + 1u);
    const auto paths = r.path_counts();
    ASSERT_EQ(paths.size(), 3u);
    // The key in words, then the stages of its routine.
    // (The scalar reference build has no fused routines.)
    const bool fused = glshim::fragment::active_isa() != glshim::fragment::Isa::Scalar && glshim::fragment::fused_allowed();
    EXPECT_EQ(paths[0].first, std::string("triangle smooth, depth<=, write [") + (fused ? "fused: " : "") +
                                  "z depth bary smooth write]");
    EXPECT_EQ(paths[0].second, 256u);
    r.reset_stats();
    EXPECT_EQ(r.stats().fragments_tested, 0u);
    EXPECT_TRUE(r.path_counts().empty());
}

// 4.2.1 GL_FRONT_AND_BACK: one primitive blended into two colour buffers,
// each against its own destination; depth written once.
TEST(RasterFragment, TwoColourBuffersBlendAgainstTheirOwnDestination) {
    Framebuffer fb;
    fb.resize(16, 16);
    std::vector<uint32_t> front(16 * 16, 0xFF0000FFu);  // opaque red
    std::fill(fb.color.begin(), fb.color.end(), 0xFFFF0000u);  // back: opaque blue
    fb.color2 = &front;
    for (bool fused_key : {true, false}) {
        Rasterizer r(1);
        r.bind(&fb);
        // The standard blend (a fused key), then separate alpha factors (composed).
        auto standard = [](DrawState& s) {
            s.blend = true;
            s.blend_src_rgb = s.blend_src_alpha = glshim::fragment::BlendFactor::SrcAlpha;
            s.blend_dst_rgb = s.blend_dst_alpha = glshim::fragment::BlendFactor::OneMinusSrcAlpha;
        };
        auto separate = [](DrawState& s) {
            s.blend = true;
            s.blend_src_rgb = s.blend_src_alpha = glshim::fragment::BlendFactor::SrcAlpha;
            s.blend_dst_rgb = glshim::fragment::BlendFactor::OneMinusSrcAlpha;
            s.blend_dst_alpha = glshim::fragment::BlendFactor::One;
        };
        r.set_state(fused_key ? state(standard) : state(separate));
        fullscreen_quad(r, 16, 16, 0.5f, 0, 1, 0, 0.5f);  // green at alpha 1/2
        r.flush();
        // back: 0.5 green + 0.5 blue; front: 0.5 green + 0.5 red (each its own destination).
        const uint32_t b = px(fb, 5, 5), f = front[5 * 16 + 5];
        EXPECT_EQ(b & 0xFFu, 0u);
        EXPECT_NEAR(double((b >> 8) & 0xFF), 127.5, 0.6);
        EXPECT_NEAR(double((b >> 16) & 0xFF), 127.5, 0.6);
        EXPECT_NEAR(double(f & 0xFF), 127.5, 0.6);
        EXPECT_NEAR(double((f >> 8) & 0xFF), 127.5, 0.6);
        EXPECT_EQ((f >> 16) & 0xFFu, 0u);
        // reset for the second key
        std::fill(fb.color.begin(), fb.color.end(), 0xFFFF0000u);
        std::fill(front.begin(), front.end(), 0xFF0000FFu);
    }
}
