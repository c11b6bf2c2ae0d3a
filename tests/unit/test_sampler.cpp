// The texture sampler (libgl_shim/texture) against hand-computed values
// (issue 10 points 2 and 4): exact texels for NEAREST at texel centres and
// beyond the edges for each wrap mode, hand-computed bilinear weights, the
// level of detail (lambda, the switch-over point c, each mipmap filter's
// levels, MIN/MAX_LOD, BASE/MAX_LEVEL, both LOD biases), completeness (3.8.10),
// cube map face selection (3.8.6), 3D trilinear, borders and the border
// colour, depth comparison (GL 1.4 3.8.14); the specialised paths give the
// same bytes as the generic one; garbage input never crashes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "texture/sample_generic.h"
#include "texture/sample_lod.h"
#include "texture/texture.h"

namespace {

using namespace glshim::texture;

uint32_t rgba(int r, int g, int b, int a) { return uint32_t(r) | uint32_t(g) << 8 | uint32_t(b) << 16 | uint32_t(a) << 24; }
float ch(uint32_t w, int c) { return float((w >> (8 * c)) & 0xFF) / 255.0f; }

// An image of inner size w x h x d with texel(x, y, z) in spec indices
// (border texels at -1 and w).
ImagePtr make_image(int w, int h, int d, int border, const std::function<uint32_t(int, int, int)>& texel,
                    Target target = Target::T2D, GLint ifmt = GL_RGBA8, BaseFormat base = BaseFormat::RGBA) {
    auto im = std::make_shared<Image>();
    const int by = target == Target::T1D ? 0 : border, bz = target == Target::T3D ? border : 0;
    im->width = w + 2 * border;
    im->height = h + 2 * by;
    im->depth = d + 2 * bz;
    im->border = border;
    im->internal_format = ifmt;
    im->base = base;
    im->texels.resize(size_t(im->width) * size_t(im->height) * size_t(im->depth));
    for (int z = 0; z < im->depth; ++z)
        for (int y = 0; y < im->height; ++y)
            for (int x = 0; x < im->width; ++x)
                im->texels[size_t((z * im->height + y) * im->width + x)] = texel(x - border, y - by, z - bz);
    return im;
}
ImagePtr solid(int w, int h, uint32_t c, int border = 0, GLint ifmt = GL_RGBA8) {
    return make_image(w, h, 1, border, [c](int, int, int) { return c; }, Target::T2D, ifmt);
}
ImagePtr depth_image(int w, int h, const std::vector<float>& d) {
    auto im = std::make_shared<Image>();
    im->width = w;
    im->height = h;
    im->internal_format = GL_DEPTH_COMPONENT24;
    im->base = BaseFormat::Depth;
    im->depth_bits = 24;
    im->depth_texels = d;
    return im;
}

TextureObject object(Target t, GLenum minf, GLenum magf, GLenum wrap = GL_REPEAT) {
    TextureObject o;
    o.target = t;
    o.target_fixed = true;
    o.params.min_filter = minf;
    o.params.mag_filter = magf;
    o.params.wrap_s = o.params.wrap_t = o.params.wrap_r = wrap;
    return o;
}

// One call over 64 lanes, all live: lane l samples at (s[l], t[l], r[l]) with
// the given derivatives (the same for every lane unless set per lane). The
// lanes are unrelated points (pixel_block false: the level of detail from the
// given derivatives) unless a test lays them out as the pixels of a block.
struct Call {
    alignas(32) float s[64] = {}, t[64] = {}, r[64] = {};
    bool pixel_block = false;
    alignas(32) float dsdx[64] = {}, dsdy[64] = {}, dtdx[64] = {}, dtdy[64] = {}, drdx[64] = {}, drdy[64] = {};
    alignas(32) float out[4][64] = {};
    float unit_bias = 0.0f;
    void derivs(float sx, float sy = 0, float tx = 0, float ty = 0, float rx = 0, float ry = 0) {
        for (int l = 0; l < 64; ++l) {
            dsdx[l] = sx; dsdy[l] = sy; dtdx[l] = tx; dtdy[l] = ty; drdx[l] = rx; drdy[l] = ry;
        }
    }
    SampleInput input(const Sampler& smp) const {
        SampleInput in;
        in.s = s; in.t = t; in.r = r;
        if (smp.needs_derivatives) {
            in.dsdx = dsdx; in.dsdy = dsdy; in.dtdx = dtdx; in.dtdy = dtdy; in.drdx = drdx; in.drdy = drdy;
        }
        in.unit_lod_bias = unit_bias;
        in.pixel_block = pixel_block;
        in.mask = ~uint64_t(0);
        in.l0 = 0;
        in.l1 = 64;
        return in;
    }
    void run(const Sampler& smp) {
        const SampleInput in = input(smp);
        smp.sample(smp, in, out);
    }
    void run_generic(const Sampler& smp) {
        const SampleInput in = input(smp);
        sample_generic(smp, in, out);
    }
};

// Samples one point (lane 0 .. all lanes the same).
std::array<float, 4> sample_at(const Sampler& smp, float s, float t = 0.5f, float r = 0.5f, Call* proto = nullptr) {
    Call c;
    if (proto) c = *proto;
    for (int l = 0; l < 64; ++l) {
        c.s[l] = s; c.t[l] = t; c.r[l] = r;
    }
    c.run(smp);
    for (int l = 1; l < 64; ++l)
        for (int k = 0; k < 4; ++k) EXPECT_EQ(c.out[k][l], c.out[k][0]);
    return {c.out[0][0], c.out[1][0], c.out[2][0], c.out[3][0]};
}

void expect_texel(const std::array<float, 4>& got, uint32_t want, const char* what) {
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(got[c], ch(want, c), 1e-6f) << what << " channel " << c;
}
void expect_rgba(const std::array<float, 4>& got, const float want[4], float tol, const char* what) {
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(got[c], want[c], tol) << what << " channel " << c;
}

// A 4x4 texture of distinct texels.
uint32_t tex44(int x, int y, int) { return rgba(10 + 60 * x, 20 + 50 * y, 5 * (x + 4 * y), 255 - 13 * x - 7 * y); }

std::shared_ptr<const Sampler> sampler_44(GLenum minf, GLenum magf, GLenum wrap, int border = 0) {
    TextureObject o = object(Target::T2D, minf, magf, wrap);
    o.params.border_color[0] = 0.25f;
    o.params.border_color[1] = 0.5f;
    o.params.border_color[2] = 0.75f;
    o.params.border_color[3] = 1.0f;
    o.levels[0][0] = make_image(4, 4, 1, border, [](int x, int y, int z) {
        if (x < 0 || y < 0 || x > 3 || y > 3) return rgba(200, 201, 202, 203);  // border texels
        return tex44(x, y, z);
    });
    return make_sampler(o);
}

// ------------------------------------------------------------------ NEAREST

TEST(SamplerNearest, TexelCentresEveryWrapMode) {
    for (GLenum wrap : {GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT}) {
        auto smp = sampler_44(GL_NEAREST, GL_NEAREST, wrap);
        ASSERT_TRUE(smp->complete);
        EXPECT_FALSE(smp->needs_derivatives);
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 4; ++i)
                expect_texel(sample_at(*smp, (i + 0.5f) / 4, (j + 0.5f) / 4), tex44(i, j, 0), "centre");
        // Just inside the texel edges: 3.8.8 i = floor(u).
        expect_texel(sample_at(*smp, 1.0f / 4, 2.999f / 4), tex44(1, 2, 0), "left/bottom edge");
        expect_texel(sample_at(*smp, 1.999f / 4, 3.0f / 4), tex44(1, 3, 0), "right/top edge");
    }
}

TEST(SamplerNearest, BeyondTheEdges) {
    const float bc[4] = {0.25f, 0.5f, 0.75f, 1.0f};
    struct Case { float s; int rep, clamp, edge, border, mirror; };  // -1: the border colour
    // u = 4 s; REPEAT frac(s); MIRRORED 1 - frac(s) for odd floor(s); CLAMP_TO_BORDER
    // i = floor(u) even at s = 1 (u = n is outside: the border colour, as OSMesa).
    const Case cases[] = {
        {1.375f, 1, 3, 3, -1, 2}, {-0.375f, 2, 0, 0, -1, 1}, {2.125f, 0, 3, 3, -1, 0},
        {-1.125f, 3, 0, 0, -1, 3}, {1.0f, 0, 3, 3, -1, 3}, {0.0f, 0, 0, 0, 0, 0}, {1.124f, 0, 3, 3, -1, 3},
    };
    const GLenum modes[] = {GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT};
    for (int m = 0; m < 5; ++m) {
        auto smp = sampler_44(GL_NEAREST, GL_NEAREST, modes[m]);
        for (const Case& c : cases) {
            const int want[] = {c.rep, c.clamp, c.edge, c.border, c.mirror};
            const int i = want[m];
            const auto got = sample_at(*smp, c.s, 0.625f);  // t: texel row 2
            SCOPED_TRACE(testing::Message() << "mode " << m << " s " << c.s);
            if (i < 0)
                expect_rgba(got, bc, 1e-6f, "border colour");
            else
                expect_texel(got, tex44(i, 2, 0), "texel");
        }
    }
}

TEST(SamplerNearest, GarbageCoordinatesDoNotCrash) {
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    const float bad[] = {nan, inf, -inf, 1e30f, -1e30f, 3e9f, -3e9f, 8388607.5f, -8388608.5f, 1e-45f};
    for (GLenum wrap : {GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT})
        for (GLenum f : {GL_NEAREST, GL_LINEAR})
            for (int border = 0; border < 2; ++border) {
                auto smp = sampler_44(f, f, wrap, border);
                Call c;
                for (int l = 0; l < 64; ++l) {
                    c.s[l] = bad[l % 10];
                    c.t[l] = bad[(l / 10) % 10];
                }
                c.run(*smp);
                for (int k = 0; k < 4; ++k)
                    for (int l = 0; l < 64; ++l) EXPECT_TRUE(c.out[k][l] >= 0.0f && c.out[k][l] <= 1.0f);
            }
}

// ------------------------------------------------------------------- LINEAR

// (1-a)(1-b) t00 + a(1-b) t10 + (1-a) b t01 + a b t11 in double.
double bilinear(uint32_t t00, uint32_t t10, uint32_t t01, uint32_t t11, int c, double a, double b) {
    return (1 - a) * (1 - b) * ch(t00, c) + a * (1 - b) * ch(t10, c) + (1 - a) * b * ch(t01, c) + a * b * ch(t11, c);
}

TEST(SamplerLinear, HandComputedWeights) {
    for (GLenum wrap : {GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT}) {
        auto smp = sampler_44(GL_LINEAR, GL_LINEAR, wrap);
        EXPECT_FALSE(smp->needs_derivatives);
        // u = 1 + 1/2 + 0.25, v = 2 + 1/2 + 0.5: i0 = 1, alpha = 0.25; j0 = 2, beta = 0.5.
        const auto got = sample_at(*smp, 1.75f / 4, 3.0f / 4);
        // u = 2.625 -> i0 = 2, alpha = 0.125; v = 0.875 -> j0 = 0, beta = 0.375.
        const auto got2 = sample_at(*smp, 2.625f / 4, 0.875f / 4);
        for (int c = 0; c < 4; ++c) {
            EXPECT_NEAR(got[c], bilinear(tex44(1, 2, 0), tex44(2, 2, 0), tex44(1, 3, 0), tex44(2, 3, 0), c, 0.25, 0.5),
                        1e-6);
            EXPECT_NEAR(got2[c],
                        bilinear(tex44(2, 0, 0), tex44(3, 0, 0), tex44(2, 1, 0), tex44(3, 1, 0), c, 0.125, 0.375),
                        1e-6);
        }
        // At texel centres LINEAR gives the texel.
        expect_texel(sample_at(*smp, 2.5f / 4, 1.5f / 4), tex44(2, 1, 0), "centre");
    }
}

TEST(SamplerLinear, EdgesPerWrapMode) {
    const float bc[4] = {0.25f, 0.5f, 0.75f, 1.0f};
    const float t = 1.5f / 4;  // row 1 exactly
    // REPEAT at s = 0: i0 = -1 mod 4 = 3, alpha = 1/2.
    {
        auto smp = sampler_44(GL_LINEAR, GL_LINEAR, GL_REPEAT);
        const auto g = sample_at(*smp, 0.0f, t);
        for (int c = 0; c < 4; ++c) EXPECT_NEAR(g[c], 0.5 * ch(tex44(3, 1, 0), c) + 0.5 * ch(tex44(0, 1, 0), c), 1e-6);
    }
    // CLAMP at s = 0 (and beyond, clamped to 0): half the border colour (no border).
    {
        auto smp = sampler_44(GL_LINEAR, GL_LINEAR, GL_CLAMP);
        for (float s : {0.0f, -3.0f}) {
            const auto g = sample_at(*smp, s, t);
            for (int c = 0; c < 4; ++c) EXPECT_NEAR(g[c], 0.5 * bc[c] + 0.5 * ch(tex44(0, 1, 0), c), 1e-6);
        }
        const auto g = sample_at(*smp, 7.0f, t);  // s clamped to 1: texel 3 and the border colour
        for (int c = 0; c < 4; ++c) EXPECT_NEAR(g[c], 0.5 * bc[c] + 0.5 * ch(tex44(3, 1, 0), c), 1e-6);
    }
    // CLAMP_TO_EDGE: the edge texel only.
    {
        auto smp = sampler_44(GL_LINEAR, GL_LINEAR, GL_CLAMP_TO_EDGE);
        expect_texel(sample_at(*smp, 0.0f, t), tex44(0, 1, 0), "edge 0");
        expect_texel(sample_at(*smp, -5.0f, t), tex44(0, 1, 0), "edge -5");
        expect_texel(sample_at(*smp, 1.0f, t), tex44(3, 1, 0), "edge 1");
        expect_texel(sample_at(*smp, 1e20f, t), tex44(3, 1, 0), "edge huge");
    }
    // CLAMP_TO_BORDER: the border colour alone beyond 1 + 1/2n; half at s = 1.
    {
        auto smp = sampler_44(GL_LINEAR, GL_LINEAR, GL_CLAMP_TO_BORDER);
        expect_rgba(sample_at(*smp, -1.0f, t), bc, 1e-6f, "border -1");
        expect_rgba(sample_at(*smp, 2.0f, 2.0f), bc, 1e-6f, "border 2");
        const auto g = sample_at(*smp, 1.0f, t);
        for (int c = 0; c < 4; ++c) EXPECT_NEAR(g[c], 0.5 * bc[c] + 0.5 * ch(tex44(3, 1, 0), c), 1e-6);
    }
    // MIRRORED_REPEAT: s = 1.25 mirrors to 0.75 (u = 3, i0 = 2, alpha = 1/2).
    {
        auto smp = sampler_44(GL_LINEAR, GL_LINEAR, GL_MIRRORED_REPEAT);
        const auto g = sample_at(*smp, 1.25f, t);
        for (int c = 0; c < 4; ++c) EXPECT_NEAR(g[c], 0.5 * ch(tex44(2, 1, 0), c) + 0.5 * ch(tex44(3, 1, 0), c), 1e-6);
        expect_texel(sample_at(*smp, 1.0f, t), tex44(3, 1, 0), "mirror at 1");  // clamped as CLAMP_TO_EDGE
        expect_texel(sample_at(*smp, -1.0f / 8, t), tex44(0, 1, 0), "mirror at -1/8");
    }
}

TEST(SamplerBorder, BorderTexelsAndBorderColour) {
    const uint32_t bt = rgba(200, 201, 202, 203);
    // With a border (width 1) CLAMP blends the border texels, not the colour.
    {
        auto smp = sampler_44(GL_LINEAR, GL_LINEAR, GL_CLAMP, 1);
        ASSERT_TRUE(smp->complete);
        const auto g = sample_at(*smp, 0.0f, 2.5f / 4);
        for (int c = 0; c < 4; ++c) EXPECT_NEAR(g[c], 0.5 * ch(bt, c) + 0.5 * ch(tex44(0, 2, 0), c), 1e-6);
    }
    {
        auto smp = sampler_44(GL_NEAREST, GL_NEAREST, GL_CLAMP_TO_BORDER, 1);
        expect_texel(sample_at(*smp, -0.1f, 0.5f), bt, "border texel left");
        expect_texel(sample_at(*smp, 0.5f, 1.1f), bt, "border texel top");
        expect_texel(sample_at(*smp, 0.6f, 0.4f), tex44(2, 1, 0), "inside");
        auto lin = sampler_44(GL_LINEAR, GL_LINEAR, GL_CLAMP_TO_BORDER, 1);
        expect_texel(sample_at(*lin, -3.0f, 9.0f), bt, "linear border corner");
        auto rep = sampler_44(GL_LINEAR, GL_LINEAR, GL_REPEAT, 1);  // REPEAT never reads the border
        const auto g = sample_at(*rep, 0.0f, 1.5f / 4);
        for (int c = 0; c < 4; ++c) EXPECT_NEAR(g[c], 0.5 * ch(tex44(3, 1, 0), c) + 0.5 * ch(tex44(0, 1, 0), c), 1e-6);
    }
    // The border colour taken per base format (table 3.15), expanded like a texel.
    struct F { BaseFormat base; GLint ifmt; float want[4]; };
    const F fs[] = {
        {BaseFormat::Alpha, GL_ALPHA8, {0, 0, 0, 0.8f}},
        {BaseFormat::Luminance, GL_LUMINANCE8, {0.2f, 0.2f, 0.2f, 1}},
        {BaseFormat::LuminanceAlpha, GL_LUMINANCE8_ALPHA8, {0.2f, 0.2f, 0.2f, 0.8f}},
        {BaseFormat::Intensity, GL_INTENSITY8, {0.2f, 0.2f, 0.2f, 0.2f}},
        {BaseFormat::RGB, GL_RGB8, {0.2f, 0.4f, 0.6f, 1}},
        {BaseFormat::RGBA, GL_RGBA8, {0.2f, 0.4f, 0.6f, 0.8f}},
    };
    for (const F& f : fs) {
        TextureObject o = object(Target::T2D, GL_NEAREST, GL_NEAREST, GL_CLAMP_TO_BORDER);
        const float bc[4] = {0.2f, 0.4f, 0.6f, 0.8f};
        std::memcpy(o.params.border_color, bc, sizeof bc);
        o.levels[0][0] = make_image(2, 2, 1, 0, [](int, int, int) { return rgba(1, 2, 3, 4); }, Target::T2D, f.ifmt, f.base);
        auto smp = make_sampler(o);
        expect_rgba(sample_at(*smp, -1.0f, 0.5f), f.want, 1e-6f, "border colour");
    }
}

// --------------------------------------------------------- level of detail

// Level k of a 16x16 chain: its own colour.
uint32_t level_colour(int k) { return rgba(20 + 50 * k, 230 - 40 * k, 7 * k, 255 - 9 * k); }

TextureObject chain_16(GLenum minf, GLenum magf) {
    TextureObject o = object(Target::T2D, minf, magf);
    for (int k = 0; k <= 4; ++k) o.levels[0][size_t(k)] = solid(16 >> k, 16 >> k, level_colour(k));
    return o;
}

// Samples with rho = 2^lambda along x (ds/dx = rho / w_base).
std::array<float, 4> at_lambda(const Sampler& smp, float lambda, int wbase = 16, float unit_bias = 0) {
    Call c;
    c.derivs(std::exp2(lambda) / float(wbase));
    c.unit_bias = unit_bias;
    return sample_at(smp, 0.37f, 0.61f, 0.5f, &c);
}

void expect_mix(const std::array<float, 4>& got, int k1, int k2, double f, const char* what) {
    for (int c = 0; c < 4; ++c)
        // lambda from our log2 (error < 6e-5 except at powers of two, where it is exact)
        EXPECT_NEAR(got[c], (1 - f) * ch(level_colour(k1), c) + f * ch(level_colour(k2), c), 2e-5) << what;
}

TEST(SamplerLod, MipmapNearestLevels) {
    for (GLenum minf : {GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST}) {
        auto smp = make_sampler(chain_16(minf, GL_LINEAR));
        ASSERT_TRUE(smp->complete);
        EXPECT_TRUE(smp->needs_derivatives);
        EXPECT_EQ(smp->max_level, 4);
        // d = ceil(lambda + 1/2) - 1, b for lambda <= 1/2, q at most.
        expect_mix(at_lambda(*smp, -3.0f), 0, 0, 0, "-3");
        expect_mix(at_lambda(*smp, 0.45f), 0, 0, 0, "0.45");
        expect_mix(at_lambda(*smp, 0.55f), 1, 1, 0, "0.55");
        expect_mix(at_lambda(*smp, 1.4f), 1, 1, 0, "1.4");
        expect_mix(at_lambda(*smp, 1.6f), 2, 2, 0, "1.6");
        expect_mix(at_lambda(*smp, 3.49f), 3, 3, 0, "3.49");
        expect_mix(at_lambda(*smp, 3.6f), 4, 4, 0, "3.6");
        expect_mix(at_lambda(*smp, 12.0f), 4, 4, 0, "12");
    }
}

TEST(SamplerLod, MipmapLinearLevelsAndBlend) {
    for (GLenum minf : {GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR}) {
        auto smp = make_sampler(chain_16(minf, GL_LINEAR));
        ASSERT_TRUE(smp->complete);
        expect_mix(at_lambda(*smp, -1.0f), 0, 0, 0, "-1");
        expect_mix(at_lambda(*smp, 1.0f), 1, 2, 0, "1 exactly");  // rho = 2: exact log2
        expect_mix(at_lambda(*smp, 1.25f), 1, 2, 0.25, "1.25");
        expect_mix(at_lambda(*smp, 2.5f), 2, 3, 0.5, "2.5");
        expect_mix(at_lambda(*smp, 0.75f), 0, 1, 0.75, "0.75");
        expect_mix(at_lambda(*smp, 4.0f), 4, 4, 0, "4 (= q)");
        expect_mix(at_lambda(*smp, 9.0f), 4, 4, 0, "9");
    }
}

// 3.8.8 eq. 3.21: rho is the length of the longer of the derivative vectors
// d(u,v,w)/dx and d(u,v,w)/dy (sample_lod.h, rho2_of gives rho^2).
// Hand-computed: lambda = log2(rho) exactly at powers of two.
TEST(SamplerLod, RhoIsTheLongerDerivativeVector) {
    // (du/dx, du/dy, dv/dx, dv/dy, dw/dx, dw/dy) in texels per pixel.
    EXPECT_EQ(lod::rho2_of(3, -4, 0.5f, 2, 0, 0), 20.0f);  // x: 9 + 0.25, y: 16 + 4
    EXPECT_EQ(lod::rho2_of(2, 2, 2, 2, 0, 0), 8.0f);       // rho = 2 sqrt 2 (the largest partial: 2)
    EXPECT_EQ(lod::rho2_of(0.25f, -0.5f, 0, 0, 0, -8), 64.25f);
    EXPECT_EQ(lod::rho2_of(0, 0, 0, 0, 0, 0), 0.0f);
    lod::LodSetup L;
    L.min_lod = -1000;
    L.max_lod = 1000;
    for (int k = -6; k <= 12; ++k) EXPECT_EQ(lod::lambda_of(std::exp2(float(2 * k)), L), float(k)) << k;
    L.bias = 0.5f;
    EXPECT_EQ(lod::lambda_of(lod::rho2_of(3, -4, 0, 0, 0, 0), L), 2.5f);  // rho = 4
    EXPECT_LT(lod::lambda_of(0.0f, L), -60.0f);  // rho = 0: far on the magnification side
    L.min_lod = -2.0f;
    EXPECT_EQ(lod::lambda_of(0.0f, L), -2.0f);  // ... clamped to MIN_LOD

    // Through the sampler: MIPMAP_LINEAR shows lambda's fraction. d(u,v)/dx = (2, 2)
    // texels: rho = 2 sqrt 2, lambda = 1.5 exactly, levels 1 and 2 half and half
    // (the largest partial derivative, 2, would give level 1 alone).
    auto smp = make_sampler(chain_16(GL_NEAREST_MIPMAP_LINEAR, GL_NEAREST));
    Call c;
    c.derivs(2.0f / 16, 0, 2.0f / 16, 0);
    expect_mix(sample_at(*smp, 0.3f, 0.3f, 0, &c), 1, 2, 0.5, "x: (2, 2)");
    c.derivs(0, 0, 0, -4.0f / 16);  // |dv/dy| = 4: lambda 2
    expect_mix(sample_at(*smp, 0.3f, 0.3f, 0, &c), 2, 3, 0, "y: dv/dy -4");
    c.derivs(3.0f / 16, 0, 3.0f / 16, 0);  // rho^2 = 18: lambda = log2(18) / 2 = 2.085 (our log2 within 6e-5)
    expect_mix(sample_at(*smp, 0.3f, 0.3f, 0, &c), 2, 3, 0.5 * std::log2(18.0) - 2, "x: (3, 3)");
    c.derivs(0, 0, 0, 0);  // rho = 0: magnification
    expect_mix(sample_at(*smp, 0.3f, 0.3f, 0, &c), 0, 0, 0, "zero");
    // NEAREST_MIPMAP_NEAREST: the vector (2.75, 2.75) is 3.89 long (lambda 1.96,
    // level 2); the largest partial derivative, 2.75 (lambda 1.46), would give level 1.
    smp = make_sampler(chain_16(GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST));
    c.derivs(2.75f / 16, 0, 2.75f / 16, 0);
    expect_mix(sample_at(*smp, 0.3f, 0.3f, 0, &c), 2, 2, 0, "nearest: (2.75, 2.75)");
    // 3D: w counts like u and v (dr/dy * depth = 8: lambda 3).
    TextureObject o = object(Target::T3D, GL_NEAREST_MIPMAP_LINEAR, GL_NEAREST);
    for (int k = 0; k <= 4; ++k) {
        const int n = 16 >> k;
        o.levels[0][size_t(k)] = make_image(n, n, n, 0, [k](int, int, int) { return level_colour(k); }, Target::T3D);
    }
    smp = make_sampler(o);
    ASSERT_TRUE(smp->complete);
    c.derivs(1.0f / 16, 0, 0, 0, 0, 8.0f / 16);  // x: (1, 0, 0), y: (0, 0, 8)
    expect_mix(sample_at(*smp, 0.3f, 0.3f, 0.3f, &c), 3, 4, 0, "3d: dw/dy 8");
}

// The derivatives per 2x2 quad (sample_lod.h, quad_derivatives): lane
// 8 r + k is pixel (k, r) of the block; the quad of pixels (2i, 2j) ..
// (2i + 1, 2j + 1) takes d/dx = c(2i + 1, 2j + 1) - c(2i, 2j + 1) and
// d/dy = c(2i, 2j + 1) - c(2i, 2j); quads cut by [l0, l1) and calls whose lanes
// are not a block keep the given derivatives.
TEST(SamplerLod, DerivativesPerQuad) {
    alignas(32) float s[64], t[64], gx[64], gy[64];
    for (int l = 0; l < 64; ++l) {
        const int x = l & 7, y = l >> 3;
        s[l] = float(x * x) / 64.0f;          // d/dx in row pair: (2i+1)^2 - (2i)^2 = 4i + 1
        t[l] = float(y * y + 3 * x) / 64.0f;  // d/dy: 4j + 1; d/dx: 3
        gx[l] = 100.0f + float(l);            // the "exact" derivatives: recognisable
        gy[l] = -100.0f - float(l);
    }
    SampleInput in;
    in.s = s;
    in.t = t;
    in.dsdx = gx;
    in.dsdy = gy;
    in.dtdx = gx;
    in.dtdy = gy;
    in.l0 = 8;  // rows 1 .. 6: the quads of rows 0/1 and 6/7 are cut
    in.l1 = 56;
    lod::QuadDerivs q;
    lod::quad_derivatives(in, 2, q);
    for (int l = 8; l < 56; ++l) {
        const int x = l & 7, y = l >> 3, i = x / 2, j = y / 2;
        const bool whole = j == 1 || j == 2;
        EXPECT_EQ(q.d[0][l], whole ? float((2 * i + 1) * (2 * i + 1) - 4 * i * i) / 64.0f : gx[l]) << l;
        EXPECT_EQ(q.d[1][l], whole ? 0.0f : gy[l]) << l;
        EXPECT_EQ(q.d[2][l], whole ? 3.0f / 64.0f : gx[l]) << l;
        EXPECT_EQ(q.d[3][l], whole ? float(4 * j + 1) / 64.0f : gy[l]) << l;
        EXPECT_EQ(q.d[4][l], 0.0f);  // r: a 2D call has none
        EXPECT_EQ(q.d[5][l], 0.0f);
    }
    in.pixel_block = false;  // unrelated points: the given derivatives
    lod::quad_derivatives(in, 2, q);
    for (int l = 8; l < 56; ++l) EXPECT_EQ(q.d[3][l], gy[l]) << l;

    // Through the sampler: quad row j of a block whose t grows by 2^j / 16 from
    // row 2j to 2j + 1 has rho = 2^j, lambda = j: both of its rows sample
    // level j (NEAREST_MIPMAP_LINEAR: level j alone, weight 0 for j + 1), whatever
    // the given derivatives say.
    for (GLenum minf : {GL_NEAREST_MIPMAP_LINEAR, GL_NEAREST_MIPMAP_NEAREST}) {
        auto smp = make_sampler(chain_16(minf, GL_NEAREST));
        Call c;
        c.pixel_block = true;
        c.derivs(0, 0, 0, 0);
        for (int l = 0; l < 64; ++l) {
            const int x = l & 7, y = l >> 3, j = y / 2;
            c.s[l] = 0.25f + float(x) / 64.0f;  // ds/dx = 1/64: u = 1/4 texel a pixel
            c.t[l] = 0.125f * float(j) + ((y & 1) ? std::exp2(float(j)) / 16.0f : 0.0f);
        }
        c.run(*smp);
        for (int l = 0; l < 64; ++l) {
            const int j = (l >> 3) / 2;
            for (int k = 0; k < 4; ++k) EXPECT_NEAR(c.out[k][l], ch(level_colour(j), k), 1e-6f) << minf << " lane " << l;
        }
    }
}

// A 4x4 level 0 whose NEAREST and LINEAR results differ at (0.4375, 0.4375):
// alpha = beta = 1/4, a multiple of 1/256, so the LINEAR of the fast paths
// (weights in 1/256, sample_fast2d.cpp) is the exact one too.
TEST(SamplerLod, SwitchOverPointC) {
    const float s = 1.75f / 4, t = 1.75f / 4;
    auto check = [&](GLenum minf, GLenum magf, float lambda, bool want_linear) {
        TextureObject o = object(Target::T2D, minf, magf);
        o.params.max_level = 0;  // one level: the chain is complete
        o.levels[0][0] = make_image(4, 4, 1, 0, tex44);
        auto smp = make_sampler(o);
        ASSERT_TRUE(smp->complete);
        Call c;
        c.derivs(std::exp2(lambda) / 4);
        const auto got = sample_at(*smp, s, t, 0, &c);
        // NEAREST: texel (1, 1); LINEAR: i0 = j0 = 1, alpha = beta = 0.25.
        for (int k = 0; k < 4; ++k) {
            const double want = want_linear
                                    ? bilinear(tex44(1, 1, 0), tex44(2, 1, 0), tex44(1, 2, 0), tex44(2, 2, 0), k, 0.25, 0.25)
                                    : ch(tex44(1, 1, 0), k);
            EXPECT_NEAR(got[k], want, 2e-6) << "min " << minf << " mag " << magf << " lambda " << lambda;
        }
    };
    // c = 0.5: mag LINEAR with NEAREST_MIPMAP_NEAREST (one level).
    check(GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR, 0.3f, true);
    check(GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR, 0.49f, true);
    check(GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR, 0.51f, false);
    // c = 0 otherwise.
    check(GL_NEAREST, GL_LINEAR, -0.01f, true);
    check(GL_NEAREST, GL_LINEAR, 0.3f, false);
    check(GL_NEAREST, GL_LINEAR, 0.0f, true);  // lambda <= c is magnification
    check(GL_LINEAR, GL_NEAREST, 0.3f, true);
    check(GL_LINEAR, GL_NEAREST, -0.3f, false);
    check(GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR, 0.3f, false);
}

TEST(SamplerLod, MinMaxLodAndBiases) {
    TextureObject o = chain_16(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
    o.params.max_lod = 1.5f;
    auto smp = make_sampler(o);
    expect_mix(at_lambda(*smp, 3.0f), 1, 2, 0.5, "max_lod 1.5");
    o.params.max_lod = 1000;
    o.params.min_lod = 2.0f;
    smp = make_sampler(o);
    expect_mix(at_lambda(*smp, 0.0f), 2, 2, 0, "min_lod 2");
    o.params.min_lod = -1000;
    o.params.lod_bias = 1.0f;
    smp = make_sampler(o);
    expect_mix(at_lambda(*smp, 0.0f, 16, 0.5f), 1, 2, 0.5, "bias 1 + unit 0.5");
    expect_mix(at_lambda(*smp, 2.0f, 16, -2.5f), 0, 1, 0.5, "bias 1 - 2.5");
    o.params.lod_bias = 20.0f;  // clamped to MAX_TEXTURE_LOD_BIAS (16), then max_lod
    o.params.max_lod = 3.0f;
    smp = make_sampler(o);
    expect_mix(at_lambda(*smp, -14.75f), 1, 2, 0.25, "bias clamped to 16");
    // NEAREST_MIPMAP_NEAREST with bias: lambda 1.5 exactly -> d = 1.
    TextureObject n = chain_16(GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST);
    n.params.lod_bias = 1.5f;
    smp = make_sampler(n);
    expect_mix(at_lambda(*smp, 0.0f), 1, 1, 0, "lambda 1.5");
}

TEST(SamplerLod, BaseAndMaxLevel) {
    TextureObject o = chain_16(GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST);
    o.params.base_level = 1;
    o.params.max_level = 2;
    auto smp = make_sampler(o);
    ASSERT_TRUE(smp->complete);
    EXPECT_EQ(smp->base_level, 1);
    EXPECT_EQ(smp->max_level, 2);
    // rho from the base level (8 wide): ds/dx = 2/8 -> lambda 1 -> level 2.
    expect_mix(at_lambda(*smp, -2.0f, 8), 1, 1, 0, "mag: base");
    expect_mix(at_lambda(*smp, 1.0f, 8), 2, 2, 0, "lambda 1");
    expect_mix(at_lambda(*smp, 6.0f, 8), 2, 2, 0, "clamped to max level");
    // Levels outside [base, q] need not exist.
    o.levels[0][0].reset();
    o.levels[0][4] = solid(3, 3, 0);
    smp = make_sampler(o);
    EXPECT_TRUE(smp->complete);
    EXPECT_FALSE(smp->images[0][0]);
}

// -------------------------------------------------------------- completeness

TEST(SamplerCompleteness, Rules) {
    TextureObject o = chain_16(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
    EXPECT_TRUE(make_sampler(o)->complete);
    TextureObject a = o;  // a missing level
    a.levels[0][3].reset();
    EXPECT_FALSE(make_sampler(a)->complete);
    a.params.min_filter = GL_LINEAR;  // without mipmaps only the base level counts
    EXPECT_TRUE(make_sampler(a)->complete);
    a.params.max_level = 2;  // q = 2: levels 3 and 4 insignificant
    a.params.min_filter = GL_NEAREST_MIPMAP_NEAREST;
    EXPECT_TRUE(make_sampler(a)->complete);
    TextureObject b = o;  // mismatched size
    b.levels[0][2] = solid(4, 2, 0);
    EXPECT_FALSE(make_sampler(b)->complete);
    TextureObject c = o;  // mismatched internal format
    c.levels[0][1] = solid(8, 8, 0, 0, GL_RGB8);
    EXPECT_FALSE(make_sampler(c)->complete);
    TextureObject d = o;  // mismatched border
    d.levels[0][1] = solid(8, 8, 0, 1);
    EXPECT_FALSE(make_sampler(d)->complete);
    TextureObject e = o;  // base_level > max_level: mipmap incomplete only
    e.params.base_level = 2;
    e.params.max_level = 1;
    EXPECT_FALSE(make_sampler(e)->complete);
    e.params.min_filter = GL_NEAREST;
    EXPECT_TRUE(make_sampler(e)->complete);
    TextureObject f = o;  // no base level
    f.levels[0][0].reset();
    f.params.min_filter = GL_LINEAR;
    EXPECT_FALSE(make_sampler(f)->complete);
    TextureObject g = o;  // base level beyond the array
    g.params.base_level = 13;
    g.params.min_filter = GL_LINEAR;
    EXPECT_FALSE(make_sampler(g)->complete);
    // A non-square 2D chain: 8x2, 4x1, 2x1, 1x1.
    TextureObject h = object(Target::T2D, GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST);
    h.levels[0][0] = solid(8, 2, 0);
    h.levels[0][1] = solid(4, 1, 0);
    h.levels[0][2] = solid(2, 1, 0);
    EXPECT_FALSE(make_sampler(h)->complete);
    h.levels[0][3] = solid(1, 1, 0);
    EXPECT_TRUE(make_sampler(h)->complete);
    EXPECT_EQ(make_sampler(h)->max_level, 3);
    // Levels beyond 12 would be needed (1D 4096 at base level 5): incomplete.
    TextureObject t1 = object(Target::T1D, GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST);
    t1.params.base_level = 5;
    t1.levels[0][5] = make_image(4096, 1, 1, 0, [](int, int, int) { return 0u; }, Target::T1D);
    EXPECT_FALSE(make_sampler(t1)->complete);
    t1.params.min_filter = GL_NEAREST;
    EXPECT_TRUE(make_sampler(t1)->complete);
    // An image whose storage is short of its size: never read.
    TextureObject s = object(Target::T2D, GL_NEAREST, GL_NEAREST);
    auto im = std::make_shared<Image>(*solid(4, 4, 0));
    im->texels.resize(15);
    s.levels[0][0] = im;
    EXPECT_FALSE(make_sampler(s)->complete);
}

TEST(SamplerCompleteness, CubeMaps) {
    auto cube = [](int n) {
        TextureObject o = object(Target::Cube, GL_NEAREST, GL_NEAREST, GL_CLAMP_TO_EDGE);
        for (int f = 0; f < 6; ++f) o.levels[size_t(f)][0] = solid(n, n, rgba(f * 40, 0, 0, 255));
        return o;
    };
    EXPECT_TRUE(make_sampler(cube(4))->complete);
    TextureObject a = cube(4);  // a missing face
    a.levels[3][0].reset();
    EXPECT_FALSE(make_sampler(a)->complete);
    TextureObject b = cube(4);  // non-square faces
    for (int f = 0; f < 6; ++f) b.levels[size_t(f)][0] = solid(4, 2, 0);
    EXPECT_FALSE(make_sampler(b)->complete);
    TextureObject c = cube(4);  // faces of different sizes
    c.levels[5][0] = solid(2, 2, 0);
    EXPECT_FALSE(make_sampler(c)->complete);
    TextureObject d = cube(4);  // different internal formats
    d.levels[1][0] = solid(4, 4, 0, 0, GL_RGB8);
    EXPECT_FALSE(make_sampler(d)->complete);
    // Mipmap cube complete: each face's chain.
    TextureObject m = cube(2);
    m.params.min_filter = GL_NEAREST_MIPMAP_NEAREST;
    EXPECT_FALSE(make_sampler(m)->complete);
    for (int f = 0; f < 6; ++f) m.levels[size_t(f)][1] = solid(1, 1, 0);
    EXPECT_TRUE(make_sampler(m)->complete);
    m.levels[4][1].reset();
    EXPECT_FALSE(make_sampler(m)->complete);
}

// --------------------------------------------------------------- cube maps

TEST(SamplerCube, FaceSelectionAndFaceCoordinates) {
    TextureObject o = object(Target::Cube, GL_NEAREST, GL_NEAREST, GL_CLAMP_TO_EDGE);
    auto texel = [](int f, int x, int y) { return rgba(40 * f, 100 + 50 * x, 100 + 50 * y, 255); };
    for (int f = 0; f < 6; ++f)
        o.levels[size_t(f)][0] = make_image(2, 2, 1, 0, [f, texel](int x, int y, int) { return texel(f, x, y); });
    auto smp = make_sampler(o);
    ASSERT_TRUE(smp->complete);
    struct Case { float x, y, z; int face, i, j; };
    // Table 3.20: (sc, tc) per major axis; s = (sc/|ma| + 1)/2 > 1/2 gives texel 1.
    const Case cases[] = {
        {1, -0.5f, -0.5f, 0, 1, 1}, {1, 0.5f, 0.5f, 0, 0, 0},          // +X: sc = -rz, tc = -ry
        {-1, -0.5f, 0.5f, 1, 1, 1}, {-1, 0.5f, -0.5f, 1, 0, 0},        // -X: sc = rz, tc = -ry
        {0.5f, 1, -0.5f, 2, 1, 0}, {-0.5f, 1, 0.5f, 2, 0, 1},          // +Y: sc = rx, tc = rz
        {0.5f, -1, -0.5f, 3, 1, 1}, {-0.5f, -1, 0.5f, 3, 0, 0},        // -Y: sc = rx, tc = -rz
        {-0.5f, 0.5f, 1, 4, 0, 0}, {0.5f, -0.5f, 1, 4, 1, 1},          // +Z: sc = rx, tc = -ry
        {-0.5f, -0.5f, -1, 5, 1, 1}, {0.5f, 0.5f, -1, 5, 0, 0},        // -Z: sc = -rx, tc = -ry
        {3, 0.1f, -2.9f, 0, 1, 0}, {0.1f, -2, 1.9f, 3, 1, 0},          // not unit length
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(testing::Message() << "dir " << c.x << "," << c.y << "," << c.z);
        expect_texel(sample_at(*smp, c.x, c.y, c.z), texel(c.face, c.i, c.j), "cube");
    }
    // A zero or non-finite direction does not crash.
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (float v : {0.0f, nan, std::numeric_limits<float>::infinity()}) {
        const auto g = sample_at(*smp, v, v, v);
        for (int k = 0; k < 4; ++k) EXPECT_TRUE(g[k] >= 0 && g[k] <= 1);
    }
}

TEST(SamplerCube, LevelOfDetailByTheChainRule) {
    TextureObject o = object(Target::Cube, GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST, GL_CLAMP_TO_EDGE);
    for (int f = 0; f < 6; ++f) {
        o.levels[size_t(f)][0] = solid(4, 4, level_colour(0));
        o.levels[size_t(f)][1] = solid(2, 2, level_colour(1));
        o.levels[size_t(f)][2] = solid(1, 1, level_colour(2));
    }
    auto smp = make_sampler(o);
    ASSERT_TRUE(smp->complete);
    // At the centre of +X, a change dz of the direction moves s by dz/2
    // (sc = -rz): du = 4 * dz / 2 = 2 dz.
    for (float dz : {0.25f, 1.0f, 2.0f}) {
        Call c;
        c.derivs(0, 0, 0, 0, -dz, 0);
        const int want = dz < 0.5f ? 0 : dz < 1.5f ? 1 : 2;  // rho = 2 dz: 0.5, 2, 4
        expect_mix(sample_at(*smp, 1, 0, 0, &c), want, want, 0, "cube lod");
    }
    // Scaling the direction scales its derivatives alike: same level.
    Call c;
    c.derivs(0, 0, 0, 0, -5.0f, 0);
    expect_mix(sample_at(*smp, 5, 0, 0, &c), 1, 1, 0, "cube lod scaled");
}

// ------------------------------------------------------------- 1D and 3D

TEST(Sampler1D, NearestAndLinear) {
    auto texel = [](int x, int, int) { return rgba(30 * x, 255 - 30 * x, 9, 255); };
    TextureObject o = object(Target::T1D, GL_NEAREST, GL_NEAREST);
    o.levels[0][0] = make_image(8, 1, 1, 0, texel, Target::T1D);
    auto smp = make_sampler(o);
    ASSERT_TRUE(smp->complete);
    for (int i = 0; i < 8; ++i) expect_texel(sample_at(*smp, (i + 0.5f) / 8, 123.0f), texel(i, 0, 0), "1d nearest");
    o.params.min_filter = o.params.mag_filter = GL_LINEAR;
    smp = make_sampler(o);
    const auto g = sample_at(*smp, 3.75f / 8, -7.0f);  // i0 = 3, alpha = 0.25; t ignored
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(g[c], 0.75 * ch(texel(3, 0, 0), c) + 0.25 * ch(texel(4, 0, 0), c), 1e-6);
}

TEST(Sampler3D, NearestAndTrilinear) {
    auto texel = [](int x, int y, int z) { return rgba(20 + 100 * x, 30 + 90 * y, 40 + 80 * z, 200 - 50 * x * y * z); };
    TextureObject o = object(Target::T3D, GL_NEAREST, GL_NEAREST);
    o.levels[0][0] = make_image(2, 2, 2, 0, texel, Target::T3D);
    auto smp = make_sampler(o);
    ASSERT_TRUE(smp->complete);
    for (int z = 0; z < 2; ++z)
        for (int y = 0; y < 2; ++y)
            for (int x = 0; x < 2; ++x)
                expect_texel(sample_at(*smp, (x + 0.5f) / 2, (y + 0.5f) / 2, (z + 0.5f) / 2), texel(x, y, z), "3d");
    o.params.min_filter = o.params.mag_filter = GL_LINEAR;
    o.params.wrap_s = o.params.wrap_t = o.params.wrap_r = GL_CLAMP_TO_EDGE;
    smp = make_sampler(o);
    // u = 0.5 + 0.25, v = 0.5 + 0.625, w = 0.5 + 0.125 (in texels).
    const double a = 0.25, b = 0.625, g = 0.125;
    const auto got = sample_at(*smp, 0.75f / 2, 1.125f / 2, 0.625f / 2);
    for (int c = 0; c < 4; ++c) {
        double want = 0;
        for (int z = 0; z < 2; ++z)
            for (int y = 0; y < 2; ++y)
                for (int x = 0; x < 2; ++x)
                    want += (x ? a : 1 - a) * (y ? b : 1 - b) * (z ? g : 1 - g) * ch(texel(x, y, z), c);
        EXPECT_NEAR(got[c], want, 2e-6) << c;
    }
}

// --------------------------------------------------------- depth textures

TEST(SamplerDepth, CompareFunctionsAndModes) {
    struct F { GLenum func; bool lo, eq, hi; };  // r < D, r = D, r > D
    const F fs[] = {{GL_LEQUAL, 1, 1, 0}, {GL_GEQUAL, 0, 1, 1}, {GL_LESS, 1, 0, 0}, {GL_GREATER, 0, 0, 1},
                    {GL_EQUAL, 0, 1, 0},  {GL_NOTEQUAL, 1, 0, 1}, {GL_NEVER, 0, 0, 0}, {GL_ALWAYS, 1, 1, 1}};
    for (const F& f : fs) {
        TextureObject o = object(Target::T2D, GL_NEAREST, GL_NEAREST, GL_CLAMP_TO_EDGE);
        o.params.compare_mode = GL_COMPARE_R_TO_TEXTURE;
        o.params.compare_func = f.func;
        o.levels[0][0] = depth_image(2, 1, {0.25f, 0.75f});
        auto smp = make_sampler(o);
        ASSERT_TRUE(smp->complete);
        EXPECT_EQ(smp->env_base, BaseFormat::Luminance);
        auto d = [&](float s, float r) { return sample_at(*smp, s, 0.5f, r)[0]; };
        EXPECT_EQ(d(0.25f, 0.1f), f.lo ? 1.0f : 0.0f) << f.func;
        EXPECT_EQ(d(0.25f, 0.25f), f.eq ? 1.0f : 0.0f) << f.func;
        EXPECT_EQ(d(0.25f, 0.5f), f.hi ? 1.0f : 0.0f) << f.func;
        EXPECT_EQ(d(0.75f, 0.5f), f.lo ? 1.0f : 0.0f) << f.func;
        EXPECT_EQ(d(0.75f, 0.9f), f.hi ? 1.0f : 0.0f) << f.func;
        // r clamped to [0,1]: 3 compares as 1 (> 0.75), -2 as 0 (< 0.25).
        EXPECT_EQ(d(0.75f, 3.0f), f.hi ? 1.0f : 0.0f) << f.func;
        EXPECT_EQ(d(0.25f, -2.0f), f.lo ? 1.0f : 0.0f) << f.func;
    }
}

TEST(SamplerDepth, LinearFiltersTheResultsAndModesExpand) {
    TextureObject o = object(Target::T2D, GL_LINEAR, GL_LINEAR, GL_CLAMP_TO_EDGE);
    o.levels[0][0] = depth_image(2, 1, {0.25f, 0.75f});
    // Without comparison: the depth itself, filtered.
    auto smp = make_sampler(o);
    auto g = sample_at(*smp, 0.5f, 0.5f, 0.9f);  // u = 1: half of each
    const float lum[4] = {0.5f, 0.5f, 0.5f, 1.0f};
    expect_rgba(g, lum, 1e-6f, "depth, luminance");
    o.params.compare_mode = GL_COMPARE_R_TO_TEXTURE;
    o.params.compare_func = GL_LEQUAL;
    smp = make_sampler(o);
    // r = 0.5: texel 0 fails (0.5 > 0.25), texel 1 passes: 0.5 with u = 1.
    g = sample_at(*smp, 0.5f, 0.5f, 0.5f);
    expect_rgba(g, lum, 1e-6f, "compared, linear");
    g = sample_at(*smp, 0.625f, 0.5f, 0.5f);  // u = 1.25: alpha = 0.75 -> 0.75
    EXPECT_NEAR(g[0], 0.75f, 1e-6f);
    o.params.depth_texture_mode = GL_INTENSITY;
    smp = make_sampler(o);
    EXPECT_EQ(smp->env_base, BaseFormat::Intensity);
    EXPECT_EQ(smp->base, BaseFormat::Depth);
    const float in[4] = {0.5f, 0.5f, 0.5f, 0.5f};
    expect_rgba(sample_at(*smp, 0.5f, 0.5f, 0.5f), in, 1e-6f, "intensity");
    o.params.depth_texture_mode = GL_ALPHA;
    smp = make_sampler(o);
    EXPECT_EQ(smp->env_base, BaseFormat::Alpha);
    const float al[4] = {0, 0, 0, 0.5f};
    expect_rgba(sample_at(*smp, 0.5f, 0.5f, 0.5f), al, 1e-6f, "alpha");
}

// --------------------------------------------- choice, names, fast == generic

TEST(SamplerChoice, NamesAndDerivatives) {
    auto smp = sampler_44(GL_LINEAR, GL_LINEAR, GL_REPEAT);
    EXPECT_EQ(smp->name, "2d rgba linear/linear repeat/repeat");
    EXPECT_FALSE(smp->needs_derivatives);
    EXPECT_NE(smp->sample, &sample_generic);
    smp = sampler_44(GL_NEAREST, GL_LINEAR, GL_REPEAT);
    EXPECT_TRUE(smp->needs_derivatives);
    smp = make_sampler(chain_16(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR));
    EXPECT_TRUE(smp->needs_derivatives);
    EXPECT_NE(smp->sample, &sample_generic);
    EXPECT_EQ(smp->name, "2d rgba linear_mipmap_linear/linear repeat/repeat");
    // A mipmap filter on one level filtering as magnification does: no derivatives.
    TextureObject o = object(Target::T2D, GL_LINEAR_MIPMAP_NEAREST, GL_LINEAR);
    o.levels[0][0] = solid(1, 1, 0);
    EXPECT_FALSE(make_sampler(o)->needs_derivatives);
    smp = sampler_44(GL_LINEAR, GL_LINEAR, GL_CLAMP);
    EXPECT_EQ(smp->sample, &sample_generic);
    o.levels[0][0].reset();
    smp = make_sampler(o);
    EXPECT_FALSE(smp->complete);
    EXPECT_EQ(smp->name, "2d incomplete");
}

// Random coordinates (many beyond the edges, some garbage) and derivatives:
// the specialised functions give the generic path's bytes.
TEST(SamplerChoice, FastPathsMatchGenericBytes) {
    std::mt19937 rng(12345);
    std::uniform_real_distribution<float> coord(-2.5f, 3.5f), deriv(-0.3f, 0.3f), pick(0, 1);
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    int fast_seen = 0;
    float worst = 0;
    for (GLenum minf : {GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST,
                        GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR})
        for (GLenum magf : {GL_NEAREST, GL_LINEAR})
            for (GLenum ws : {GL_REPEAT, GL_CLAMP_TO_EDGE})
                for (GLenum wt : {GL_REPEAT, GL_CLAMP_TO_EDGE})
                    for (int sizes = 0; sizes < 2; ++sizes) {
                        TextureObject o = object(Target::T2D, minf, magf);
                        o.params.wrap_s = ws;
                        o.params.wrap_t = wt;
                        o.params.lod_bias = 0.3f;
                        const int w0 = sizes ? 64 : 8, h0 = sizes ? 16 : 32;
                        for (int k = 0; k < kMaxTextureLevels; ++k) {
                            const int w = std::max(1, w0 >> k), h = std::max(1, h0 >> k);
                            o.levels[0][size_t(k)] = make_image(w, h, 1, 0, [k](int x, int y, int) {
                                return rgba((x * 37 + k * 11) & 255, (y * 53 + x * 7) & 255, (x * y + k * 90) & 255,
                                            (200 + x - y) & 255);
                            });
                            if (w == 1 && h == 1) break;
                        }
                        auto smp = make_sampler(o);
                        ASSERT_TRUE(smp->complete);
                        if (smp->sample == &sample_generic) continue;
                        ++fast_seen;
                        for (int rep = 0; rep < 40; ++rep) {
                            Call c;
                            c.unit_bias = rep % 3 == 0 ? -0.7f : 0.0f;
                            c.pixel_block = rep % 2 == 0;  // derivatives per quad from the coordinates
                            for (int l = 0; l < 64; ++l) {
                                c.s[l] = coord(rng);
                                c.t[l] = coord(rng);
                                const float sc = std::exp2(6.0f * pick(rng) - 3.0f);
                                c.dsdx[l] = deriv(rng) * sc;
                                c.dsdy[l] = deriv(rng) * sc;
                                c.dtdx[l] = deriv(rng) * sc;
                                c.dtdy[l] = deriv(rng) * sc;
                                if (pick(rng) < 0.05f) c.s[l] = pick(rng) < 0.5f ? nan : -inf;
                                if (pick(rng) < 0.05f) c.dsdx[l] = pick(rng) < 0.5f ? nan : inf;
                                if (pick(rng) < 0.05f) c.t[l] = float(rng() % 9) / 8.0f;  // texel edges
                            }
                            Call g = c;
                            c.run(*smp);
                            g.run_generic(*smp);
                            const bool linear_somewhere =
                                magf == GL_LINEAR || minf == GL_LINEAR || minf == GL_LINEAR_MIPMAP_NEAREST ||
                                minf == GL_LINEAR_MIPMAP_LINEAR;
                            if (!linear_somewhere) {  // NEAREST only: the same bytes
                                ASSERT_EQ(std::memcmp(c.out, g.out, sizeof c.out), 0) << smp->name << " rep " << rep;
                                continue;
                            }
                            // LINEAR: alpha rounded to 1/256 (sample_fast2d.cpp): at most
                            // 1/512 of a texel difference (255), half a unit of 8 bits.
                            for (int k = 0; k < 4; ++k)
                                for (int l = 0; l < 64; ++l) {
                                    ASSERT_NEAR(c.out[k][l], g.out[k][l], 0.5f / 255.0f + 2e-6f)
                                        << smp->name << " rep " << rep << " lane " << l;
                                    worst = std::max(worst, std::fabs(c.out[k][l] - g.out[k][l]));
                                }
                        }
                    }
    EXPECT_GE(fast_seen, 40);
    EXPECT_GT(worst, 0.0f);  // the LINEAR paths were compared (they differ somewhere)
}

// The GL defaults (NEAREST_MIPMAP_LINEAR / LINEAR) and the other mixed
// filter pairs take the specialised mipmap functions (FastPathsMatchGenericBytes
// compares them with the generic path), and the fused routines are told so.
TEST(SamplerChoice, MixedFiltersAreFast) {
    for (GLenum minf : {GL_NEAREST_MIPMAP_LINEAR, GL_NEAREST_MIPMAP_NEAREST})
        for (GLenum magf : {GL_LINEAR}) {
            auto smp = make_sampler(chain_16(minf, magf));
            ASSERT_TRUE(smp->complete);
            EXPECT_NE(smp->sample, &sample_generic) << smp->name;
            EXPECT_TRUE(smp->fast_mixed) << smp->name;
        }
    for (GLenum minf : {GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_NEAREST}) {
        auto smp = make_sampler(chain_16(minf, GL_NEAREST));
        EXPECT_NE(smp->sample, &sample_generic) << smp->name;
        EXPECT_TRUE(smp->fast_mixed) << smp->name;
        auto same = make_sampler(chain_16(minf, GL_LINEAR));
        EXPECT_FALSE(same->fast_mixed) << same->name;
    }
}

// Where alpha is a multiple of 1/256 the specialised LINEAR paths are exact:
// the same bytes as the generic path.
TEST(SamplerChoice, FastLinearExactOnQuarterTexels) {
    for (GLenum wrap : {GL_REPEAT, GL_CLAMP_TO_EDGE}) {
        auto smp = sampler_44(GL_LINEAR, GL_LINEAR, wrap);
        ASSERT_NE(smp->sample, &sample_generic);
        Call c;
        for (int l = 0; l < 64; ++l) {
            c.s[l] = float(l % 17) / 16.0f + 0.125f * float(l / 17) - 0.25f;
            c.t[l] = float((l * 5) % 13) / 8.0f - 0.5f;
        }
        Call g = c;
        c.run(*smp);
        g.run_generic(*smp);
        for (int k = 0; k < 4; ++k)
            for (int l = 0; l < 64; ++l) EXPECT_NEAR(c.out[k][l], g.out[k][l], 1e-6f) << l;
    }
}

// Only lanes [l0, l1) are written; lanes outside keep their values.
TEST(SamplerChoice, WritesOnlyTheLaneRange) {
    for (auto smp : {sampler_44(GL_LINEAR, GL_LINEAR, GL_REPEAT), sampler_44(GL_NEAREST, GL_NEAREST, GL_CLAMP),
                     make_sampler(chain_16(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR))}) {
        Call c;
        for (int k = 0; k < 4; ++k)
            for (int l = 0; l < 64; ++l) c.out[k][l] = -7.0f;
        SampleInput in = c.input(*smp);
        in.l0 = 16;
        in.l1 = 40;
        smp->sample(*smp, in, c.out);
        for (int k = 0; k < 4; ++k)
            for (int l = 0; l < 64; ++l) {
                if (l >= 16 && l < 40)
                    EXPECT_GE(c.out[k][l], 0.0f);
                else
                    EXPECT_EQ(c.out[k][l], -7.0f);
            }
    }
}

}  // namespace
