// The fragment stages against hand-computed values (issue 9 point 6): blend
// factor arithmetic with its rounding, the stencil ops and their wrap, fog
// factors at the ends of the range, the alpha reference clamp. Through the
// raster interface (a DrawState and full-framebuffer quads), so they run
// whichever routine (fused or composed) and instruction set the key picks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>

#include "raster/raster.h"

namespace {

using glshim::Framebuffer;
using glshim::raster::DepthFunc;
using glshim::raster::DrawState;
using glshim::raster::Rasterizer;
using glshim::raster::Vertex;
using BF = glshim::fragment::BlendFactor;
using BE = glshim::fragment::BlendEquation;
using SO = glshim::fragment::StencilOp;

constexpr int W = 16, H = 8;

Vertex vtx(float x, float y, const float c[4], float fog = 0.0f) {
    Vertex v{};
    v.x = x;
    v.y = y;
    v.z = 0.5f;
    v.inv_w = 1.0f;
    for (int i = 0; i < 4; ++i) v.var[i] = c[i];
    v.var[4] = fog;
    return v;
}

// Draws one full-framebuffer quad of constant colour c (and fog coordinate)
// over a framebuffer whose every pixel is dst (colour) / dst_depth (word).
struct Scene {
    Framebuffer fb;
    Scene(uint32_t dst, uint32_t dst_depth = 0x00FFFFFFu) {
        fb.resize(W, H);
        std::fill(fb.color.begin(), fb.color.end(), dst);
        std::fill(fb.depth.begin(), fb.depth.end(), dst_depth);
    }
    void draw(const std::function<void(DrawState&)>& edit, const float c[4], float fog = 0.0f) {
        Rasterizer r(1);
        r.bind(&fb);
        auto s = std::make_shared<DrawState>();
        edit(*s);
        r.set_state(s);
        const Vertex a = vtx(0, 0, c, fog), b = vtx(W, 0, c, fog), d = vtx(W, H, c, fog), e = vtx(0, H, c, fog);
        r.triangle(a, b, d, 2);
        r.triangle(a, d, e, 2);
        r.flush();
    }
    uint32_t color() const { return fb.color[3 * W + 5]; }
    uint32_t stencil() const { return fb.depth[3 * W + 5] >> 24; }
};

int ch(uint32_t w, int c) { return int((w >> (8 * c)) & 0xFFu); }

// Expected 8-bit result of a blend computed in double from the same inputs.
void expect_channel(uint32_t got, int c, double expect01) {
    const double e = std::fmin(std::fmax(expect01, 0.0), 1.0) * 255.0;
    EXPECT_LE(std::fabs(double(ch(got, c)) - e), 0.5 + 1e-3) << "channel " << c << " expected " << e;
}

uint32_t rgba(int r, int g, int b, int a) { return uint32_t(r) | uint32_t(g) << 8 | uint32_t(b) << 16 | uint32_t(a) << 24; }

TEST(FragmentStages, BlendFactorsAndEquations) {
    const float src[4] = {0.6f, 0.2f, 0.9f, 0.3f};
    const uint32_t dst = rgba(100, 200, 40, 170);
    const double d[4] = {100 / 255.0, 200 / 255.0, 40 / 255.0, 170 / 255.0};
    const double s[4] = {0.6, 0.2, 0.9, 0.3};
    struct Case {
        BF sf, df;
        BE eq;
    };
    const Case cases[] = {
        {BF::SrcAlpha, BF::OneMinusSrcAlpha, BE::Add}, {BF::One, BF::One, BE::Add},
        {BF::DstColor, BF::Zero, BE::Add},             {BF::SrcAlphaSaturate, BF::One, BE::Add},
        {BF::ConstColor, BF::OneMinusConstAlpha, BE::Add}, {BF::One, BF::One, BE::Subtract},
        {BF::SrcColor, BF::DstAlpha, BE::ReverseSubtract}, {BF::One, BF::One, BE::Min},
        {BF::One, BF::One, BE::Max},                   {BF::OneMinusDstColor, BF::OneMinusSrcColor, BE::Add},
    };
    const double cc[4] = {0.25, 0.5, 0.75, 0.4};
    auto factor = [&](BF f, int c) -> double {
        switch (f) {
        case BF::Zero: return 0;
        case BF::One: return 1;
        case BF::SrcColor: return s[c];
        case BF::OneMinusSrcColor: return 1 - s[c];
        case BF::DstColor: return d[c];
        case BF::OneMinusDstColor: return 1 - d[c];
        case BF::SrcAlpha: return s[3];
        case BF::OneMinusSrcAlpha: return 1 - s[3];
        case BF::DstAlpha: return d[3];
        case BF::OneMinusDstAlpha: return 1 - d[3];
        case BF::SrcAlphaSaturate: return c == 3 ? 1.0 : std::fmin(s[3], 1 - d[3]);
        case BF::ConstColor: return cc[c];
        case BF::OneMinusConstColor: return 1 - cc[c];
        case BF::ConstAlpha: return cc[3];
        case BF::OneMinusConstAlpha: return 1 - cc[3];
        }
        return 0;
    };
    for (const Case& k : cases) {
        Scene sc(dst);
        sc.draw([&](DrawState& st) {
            st.blend = true;
            st.blend_src_rgb = st.blend_src_alpha = k.sf;
            st.blend_dst_rgb = st.blend_dst_alpha = k.df;
            st.blend_equation = k.eq;
            for (int c = 0; c < 4; ++c) st.blend_color[c] = float(cc[c]);
        }, src);
        for (int c = 0; c < 4; ++c) {
            const double a = s[c] * factor(k.sf, c), b = d[c] * factor(k.df, c);
            double e = 0;
            switch (k.eq) {
            case BE::Add: e = a + b; break;
            case BE::Subtract: e = a - b; break;
            case BE::ReverseSubtract: e = b - a; break;
            case BE::Min: e = std::fmin(s[c], d[c]); break;
            case BE::Max: e = std::fmax(s[c], d[c]); break;
            }
            SCOPED_TRACE(int(k.sf) * 100 + int(k.df) * 10 + int(k.eq));
            expect_channel(sc.color(), c, e);
        }
    }
}

TEST(FragmentStages, StencilOpsWrapAndSaturate) {
    const float c[4] = {1, 1, 1, 1};
    struct Case {
        uint32_t before;
        SO op;
        uint32_t write_mask;
        uint32_t after;
    };
    const Case cases[] = {
        {255, SO::Incr, 0xFF, 255},     {255, SO::IncrWrap, 0xFF, 0},  {0, SO::Decr, 0xFF, 0},
        {0, SO::DecrWrap, 0xFF, 255},   {0x0F, SO::Invert, 0xFF, 0xF0}, {0x5A, SO::Zero, 0xFF, 0},
        {0x12, SO::Replace, 0xFF, 0x3C}, {0x12, SO::Replace, 0x0F, 0x1C}, {0xF0, SO::Invert, 0x3C, 0xCC},
        {7, SO::Keep, 0xFF, 7},
    };
    for (const Case& k : cases) {
        Scene sc(0, (k.before << 24) | 0x00FFFFFFu);
        sc.draw([&](DrawState& st) {
            st.stencil_test = true;
            st.stencil_bits = 8;
            st.stencil_func = DepthFunc::Always;
            st.stencil_ref = 0x3C;
            st.stencil_write_mask = k.write_mask;
            st.stencil_zpass = k.op;
        }, c);
        EXPECT_EQ(sc.stencil(), k.after) << "op " << int(k.op) << " from " << k.before;
        EXPECT_EQ(sc.color(), 0xFFFFFFFFu);  // passed: written
    }
    // The test: ref & mask OP stored & mask; the fail op for failing fragments.
    Scene sc(0, (0x21u << 24) | 0x00FFFFFFu);
    sc.draw([&](DrawState& st) {
        st.stencil_test = true;
        st.stencil_bits = 8;
        st.stencil_func = DepthFunc::Less;  // (0x31 & 0x0F) = 1 < (0x21 & 0x0F) = 1: false
        st.stencil_ref = 0x31;
        st.stencil_value_mask = 0x0F;
        st.stencil_fail = SO::IncrWrap;
    }, c);
    EXPECT_EQ(sc.stencil(), 0x22u);
    EXPECT_EQ(sc.color(), 0u);  // failed: not written
}

TEST(FragmentStages, FogFactorAtTheEndsOfTheRange) {
    const float c[4] = {1.0f, 0.0f, 0.0f, 1.0f};  // red fragment, blue fog
    auto fogged = [&](glshim::fragment::FogMode m, float coord, float density = 1.0f) {
        Scene sc(0);
        sc.draw([&](DrawState& st) {
            st.fog = m;
            st.fog_start = 2.0f;
            st.fog_end = 10.0f;
            st.fog_density = density;
            st.fog_color[2] = 1.0f;
            st.layout = glshim::varying_layout(false, true, false);
            st.num_varyings = st.layout.count;
        }, c, coord);
        return sc.color();
    };
    using FM = glshim::fragment::FogMode;
    EXPECT_EQ(fogged(FM::Linear, 2.0f), rgba(255, 0, 0, 255));  // c = start: f = 1
    EXPECT_EQ(fogged(FM::Linear, 10.0f), rgba(0, 0, 255, 255)); // c = end: f = 0
    EXPECT_EQ(fogged(FM::Linear, 0.0f), rgba(255, 0, 0, 255));  // f clamped to 1
    EXPECT_EQ(fogged(FM::Linear, 50.0f), rgba(0, 0, 255, 255)); // f clamped to 0
    {
        const uint32_t w = fogged(FM::Linear, 4.0f);  // f = 6/8 = 0.75
        expect_channel(w, 0, 0.75);
        expect_channel(w, 2, 0.25);
    }
    {
        const uint32_t w = fogged(FM::Exp, 0.5f, 0.8f);  // f = e^-0.4
        expect_channel(w, 0, std::exp(-0.4));
        expect_channel(w, 2, 1 - std::exp(-0.4));
    }
    {
        const uint32_t w = fogged(FM::Exp2, 1.25f, 0.8f);  // f = e^-1
        expect_channel(w, 0, std::exp(-1.0));
        expect_channel(w, 2, 1 - std::exp(-1.0));
    }
    EXPECT_EQ(fogged(FM::Exp, 0.0f, 0.8f), rgba(255, 0, 0, 255));   // c = 0: f = 1
    EXPECT_EQ(fogged(FM::Exp, 3.0f, 0.0f), rgba(255, 0, 0, 255));   // density 0: f = 1
}

TEST(FragmentStages, AlphaReferenceIsClampedAndFixedPoint) {
    auto passes = [&](DepthFunc f, float ref, float alpha) {
        const float c[4] = {1, 1, 1, alpha};
        Scene sc(0);
        sc.draw([&](DrawState& st) {
            st.alpha_test = true;
            st.alpha_func = f;
            st.alpha_ref = ref;
        }, c);
        return sc.color() != 0u;
    };
    EXPECT_FALSE(passes(DepthFunc::Less, 1.5f, 1.0f));     // ref clamped to 1: 1 < 1 false
    EXPECT_TRUE(passes(DepthFunc::Lequal, 1.5f, 1.0f));
    EXPECT_TRUE(passes(DepthFunc::Greater, -0.5f, 0.01f)); // ref clamped to 0
    EXPECT_FALSE(passes(DepthFunc::Greater, -0.5f, 0.0f));
    // 4.1.4: compared in 8-bit fixed point: 0.2991 and 0.3 both become 76.
    EXPECT_TRUE(passes(DepthFunc::Equal, 0.3f, 0.2991f));
    EXPECT_FALSE(passes(DepthFunc::Equal, 0.3f, 0.2941f));  // 75
    EXPECT_TRUE(passes(DepthFunc::Never, 0.0f, 1.0f) == false);
    EXPECT_TRUE(passes(DepthFunc::Notequal, 0.5f, 0.52f));
}

TEST(FragmentStages, LogicOpsOnTheWords) {
    const float c[4] = {240 / 255.0f, 15 / 255.0f, 170 / 255.0f, 1.0f};
    const uint32_t s = rgba(240, 15, 170, 255), d = rgba(204, 51, 85, 0);
    const uint32_t expect[16] = {0u, s & d, s & ~d, s, ~s & d, d, s ^ d, s | d,
                                 ~(s | d), ~(s ^ d), ~d, s | ~d, ~s, ~s | d, ~(s & d), ~0u};
    for (int op = 0; op < 16; ++op) {
        Scene sc(d);
        sc.draw([&](DrawState& st) {
            st.logic_op_enabled = true;
            st.logic_op = uint8_t(op);
            st.blend = true;  // 4.1.9: ignored while the logic op is enabled
            st.blend_dst_rgb = st.blend_dst_alpha = BF::One;
        }, c);
        EXPECT_EQ(sc.color(), expect[op]) << "op " << op;
    }
    // With a partial colour mask the op's result lands in the written channels
    // only (a destination the earlier draws did not leave in any buffer).
    const uint32_t d2 = rgba(1, 2, 3, 4);
    Scene sc(d2);
    sc.draw([&](DrawState& st) {
        st.logic_op_enabled = true;
        st.logic_op = 6;  // XOR
        st.color_mask = 0x5;  // red and blue
    }, c);
    EXPECT_EQ(sc.color(), (((s ^ d2) & 0x00FF00FFu) | (d2 & 0xFF00FF00u)));
}

}  // namespace
