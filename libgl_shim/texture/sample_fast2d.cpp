// Specialised sample functions for the common 2D colour textures: no border,
// power-of-two sizes, TEXTURE_WRAP_S/T each REPEAT or CLAMP_TO_EDGE, and
//   - one level, NEAREST or LINEAR for both filters (no level of detail);
//   - mipmapped, any minification filter with either magnification filter
//     (when they differ, "mixed", lanes with lambda <= c are magnified).
// Same formulas as the generic path (sample_generic.cpp), in the same order,
// arranged in passes over the 64 lanes so that GCC vectorises the address and
// weight pass and the blend pass (this file is compiled once with the baseline
// SSE2 flags: one result for every GLSHIM_SIMD setting); the texel loads are a
// scalar gather between them.
//
// Precision (3.8.8 LINEAR, tau = (1-a)(1-b) t00 + a(1-b) t10 + (1-a) b t01 + a b t11):
// the blend along i runs on 16-bit integers, two channels per 32-bit lane:
// t0 (256 - A) + t1 A with A = alpha rounded to 1/256 (alpha quantised to
// 8 bits of sub-texel precision, as llvmpipe's 8-bit weights; the sum is exact,
// at most 255 * 256); the blend along j, between mipmap levels and the scale
// run in float with the exact beta and frac(lambda). So LINEAR differs from the
// exact formula by at most |alpha - A| |t10 - t00| <= 1/512 * 255, half a unit
// of the 8-bit scale (and not at all where alpha is a multiple of 1/256, e.g.
// at texel centres and quarter texels); NEAREST is the generic path's bytes.
// Equalities with the generic path (why clamping the second index here changes
// nothing):
//  * CLAMP_TO_EDGE: the clamped u - 1/2 is at most n - 1, so i1 = n only when
//    alpha = 0 (A = 0): the generic path's border colour and this path's edge
//    texel both get weight exactly 0.
//  * Mipmaps: where the generic path magnifies (lambda <= c), the mipmap
//    formulas here give level b (MIPMAP_NEAREST: lambda <= 1/2 gives b) or
//    level b twice blended by 0 (MIPMAP_LINEAR, c = 0), the same value.
#include "texture/sample_fast2d.h"

#include <bit>

#include "texture/sample_lod.h"
#include "texture/sample_wrap.h"

namespace glshim::texture {

namespace {

constexpr float k1_255 = 1.0f / 255.0f;

inline int log2i(int v) {
    int n = 0;
    while (v > 1) {
        v >>= 1;
        ++n;
    }
    return n;
}

// Texel addresses (row stride w) and weights of one level for one lane.
template <bool Linear, int WS, int WT>
inline void addresses(float s, float t, int w, int h, float fw, float fh, int& a00, int& a10, int& a01, int& a11,
                      float& al, float& be) {
    if constexpr (!Linear) {
        const int i = wrap::nearest<WS>(s * fw, w, fw, true);
        const int j = wrap::nearest<WT>(t * fh, h, fh, true);
        a00 = j * w + i;
        a10 = a01 = a11 = a00;
        al = be = 0.0f;
    } else {
        int i0, i1, j0, j1;
        wrap::linear<WS>(s * fw, w, fw, true, i0, i1, al);
        wrap::linear<WT>(t * fh, h, fh, true, j0, j1, be);
        if constexpr (WS == wrap::ClampToEdge) i1 = i1 < w - 1 ? i1 : w - 1;  // weight 0 there (see above)
        if constexpr (WT == wrap::ClampToEdge) j1 = j1 < h - 1 ? j1 : h - 1;
        const int r0 = j0 * w, r1 = j1 * w;
        a00 = r0 + i0;
        a10 = r0 + i1;
        a01 = r1 + i0;
        a11 = r1 + i1;
    }
}

// Channel c of a texel word on the 0..255 scale.
inline float chan(uint32_t w, int c) { return float((w >> (8 * c)) & 0xFFu); }

typedef uint32_t u32x4 __attribute__((vector_size(16)));
typedef uint16_t u16x8 __attribute__((vector_size(16)));
typedef int32_t i32x4 __attribute__((vector_size(16)));
typedef float f32x4 __attribute__((vector_size(16)));

inline u32x4 load_u(const uint32_t* p) {
    u32x4 v;
    __builtin_memcpy(&v, p, sizeof v);
    return v;
}
inline u32x4 load_u(const int32_t* p) {
    u32x4 v;
    __builtin_memcpy(&v, p, sizeof v);
    return v;
}
inline f32x4 load_f(const float* p) {
    f32x4 v;
    __builtin_memcpy(&v, p, sizeof v);
    return v;
}
inline void store_f(float* p, f32x4 v) { __builtin_memcpy(p, &v, sizeof v); }
inline f32x4 to_f(u32x4 v) { return __builtin_convertvector((i32x4)v, f32x4); }

// The 8-bit weight of alpha in both 16-bit halves of a word: A = round(256 alpha).
inline uint32_t weight8(float alpha) {
    const uint32_t a = uint32_t(int(alpha * 256.0f + 0.5f));
    return a | a << 16;
}

// 3.8.8 LINEAR of four lanes: along i on 16-bit integers (t0 (256 - A) + t1 A,
// R with B and G with A in the two halves of each word), along j in float with
// beta. The result RGBA on the scale 0 .. 255 * 256.
struct Quad {
    f32x4 c[4];
};
inline Quad bilinear4(u32x4 t00, u32x4 t10, u32x4 t01, u32x4 t11, u32x4 wa, f32x4 beta) {
    const u32x4 m = {0x00FF00FFu, 0x00FF00FFu, 0x00FF00FFu, 0x00FF00FFu};
    const u32x4 full = {0x01000100u, 0x01000100u, 0x01000100u, 0x01000100u};
    const u16x8 a = (u16x8)wa, na = (u16x8)(full - wa);
    const u32x4 rb0 = (u32x4)((u16x8)(t00 & m) * na + (u16x8)(t10 & m) * a);
    const u32x4 ga0 = (u32x4)((u16x8)((t00 >> 8) & m) * na + (u16x8)((t10 >> 8) & m) * a);
    const u32x4 rb1 = (u32x4)((u16x8)(t01 & m) * na + (u16x8)(t11 & m) * a);
    const u32x4 ga1 = (u32x4)((u16x8)((t01 >> 8) & m) * na + (u16x8)((t11 >> 8) & m) * a);
    const u32x4 lo = {0xFFFFu, 0xFFFFu, 0xFFFFu, 0xFFFFu};
    Quad q;
    const f32x4 r0 = to_f(rb0 & lo), b0 = to_f(rb0 >> 16), g0 = to_f(ga0 & lo), a0 = to_f(ga0 >> 16);
    const f32x4 r1 = to_f(rb1 & lo), b1 = to_f(rb1 >> 16), g1 = to_f(ga1 & lo), a1 = to_f(ga1 >> 16);
    q.c[0] = r0 + beta * (r1 - r0);
    q.c[1] = g0 + beta * (g1 - g0);
    q.c[2] = b0 + beta * (b1 - b0);
    q.c[3] = a0 + beta * (a1 - a0);
    return q;
}
// The same for one lane (the lanes of [l0, l1) outside whole groups of four):
// the same integers and the same float operations in the same order.
inline void bilinear1(uint32_t t00, uint32_t t10, uint32_t t01, uint32_t t11, uint32_t wa, float beta, float v[4]) {
    const uint32_t a = wa & 0xFFFFu, na = 256u - a;
    for (int c = 0; c < 4; ++c) {
        const int sh = 8 * c;
        const float h0 = float(int(((t00 >> sh) & 0xFFu) * na + ((t10 >> sh) & 0xFFu) * a));
        const float h1 = float(int(((t01 >> sh) & 0xFFu) * na + ((t11 >> sh) & 0xFFu) * a));
        v[c] = h0 + beta * (h1 - h0);
    }
}
constexpr float k1_65280 = 1.0f / (255.0f * 256.0f);

// One level, NEAREST or LINEAR for both filters.
template <bool Linear, int WS, int WT>
void sample_single(const Sampler& smp, const SampleInput& in, float out[4][64]) {
    const LevelView& lv = smp.views[0][size_t(smp.base_level)];
    const uint32_t* __restrict tex = lv.texels;
    const int w = lv.w, h = lv.h, sh = log2i(lv.w);
    const float fw = lv.fw, fh = lv.fh;
    const float* __restrict S = in.s;
    const float* __restrict T = in.t;
    const int l0 = in.l0, l1 = in.l1;
    if constexpr (!Linear) {
        alignas(32) int32_t addr[64];
        alignas(32) uint32_t word[64];
        for (int l = l0; l < l1; ++l) {
            const int i = wrap::nearest<WS>(S[l] * fw, w, fw, true);
            const int j = wrap::nearest<WT>(T[l] * fh, h, fh, true);
            addr[l] = (j << sh) + i;
        }
        for (int l = l0; l < l1; ++l) word[l] = tex[addr[l]];
        for (int c = 0; c < 4; ++c)
            for (int l = l0; l < l1; ++l) out[c][l] = chan(word[l], c) * k1_255;
    } else {
        alignas(32) int32_t a00[64], a10[64], a01[64], a11[64];
        alignas(32) uint32_t wa[64];
        alignas(32) float be[64];
        alignas(32) uint32_t t00[64], t10[64], t01[64], t11[64];
        for (int l = l0; l < l1; ++l) {
            int i0, i1, j0, j1;
            float al;
            wrap::linear<WS>(S[l] * fw, w, fw, true, i0, i1, al);
            wrap::linear<WT>(T[l] * fh, h, fh, true, j0, j1, be[l]);
            wa[l] = weight8(al);
            if constexpr (WS == wrap::ClampToEdge) i1 = i1 < w - 1 ? i1 : w - 1;
            if constexpr (WT == wrap::ClampToEdge) j1 = j1 < h - 1 ? j1 : h - 1;
            const int r0 = j0 << sh, r1 = j1 << sh;
            a00[l] = r0 + i0;
            a10[l] = r0 + i1;
            a01[l] = r1 + i0;
            a11[l] = r1 + i1;
        }
        for (int l = l0; l < l1; ++l) {
            t00[l] = tex[a00[l]];
            t10[l] = tex[a10[l]];
            t01[l] = tex[a01[l]];
            t11[l] = tex[a11[l]];
        }
        const f32x4 k = {k1_65280, k1_65280, k1_65280, k1_65280};
        int l = l0;
        for (; l + 4 <= l1; l += 4) {
            const Quad q = bilinear4(load_u(t00 + l), load_u(t10 + l), load_u(t01 + l), load_u(t11 + l),
                                     load_u(wa + l), load_f(be + l));
            for (int c = 0; c < 4; ++c) store_f(out[c] + l, q.c[c] * k);
        }
        for (; l < l1; ++l) {
            float v[4];
            bilinear1(t00[l], t10[l], t01[l], t11[l], wa[l], be[l], v);
            for (int c = 0; c < 4; ++c) out[c][l] = v[c] * k1_65280;
        }
    }
}

// Mipmapped: lambda per lane (3.8.8), then one level (MIPMAP_NEAREST) or two
// blended by frac(lambda) (MIPMAP_LINEAR), each filtered by NEAREST or LINEAR.
// Mixed: the magnification filter is the other one (e.g. the GL defaults,
// NEAREST_MIPMAP_LINEAR / LINEAR): lanes with lambda <= c (3.8.9, no
// derivatives given: all, as the generic path) take sample_single's value
// of the base level with the magnification filter instead.
template <bool Linear, bool MipLinear, int WS, int WT, bool Mixed>
void sample_mip(const Sampler& smp, const SampleInput& in, float out[4][64]) {
    const lod::LodSetup L = lod::make_setup(smp, in.unit_lod_bias);
    const int b = smp.base_level;
    const LevelView& lb = smp.views[0][size_t(b)];
    const float fw0 = lb.fw, fh0 = lb.fh;
    const uint32_t* ptr[kMaxTextureLevels] = {};
    for (int k = 0; k <= L.nlev; ++k) ptr[k] = smp.views[0][size_t(b + k)].texels;
    const float* __restrict S = in.s;
    const float* __restrict T = in.t;
    const int l0 = in.l0, l1 = in.l1;
    constexpr int NL = MipLinear ? 2 : 1;  // levels per lane
    constexpr int NT = Linear ? 4 : 1;     // texels per level
    alignas(32) int32_t lev[NL][64];
    alignas(32) int32_t addr[NL][4][64];
    alignas(32) uint32_t wa[NL][64];
    alignas(32) float be[NL][64], fr[64];
    alignas(32) uint32_t tx[NL][4][64];
    alignas(32) uint8_t mag[64];  // Mixed: lambda <= c
    bool any_mag = false;
    // Pass 1: lambda and the levels (eq. 3.19, 3.20; rho from the base level).
    if (in.dsdx && in.dsdy && in.dtdx && in.dtdy) {
        lod::QuadDerivs D;  // per 2x2 quad (sample_lod.h)
        lod::quad_derivatives(in, 2, D);
        const float* __restrict DSX = D.d[0];
        const float* __restrict DSY = D.d[1];
        const float* __restrict DTX = D.d[2];
        const float* __restrict DTY = D.d[3];
        for (int l = l0; l < l1; ++l) {
            const float ux = DSX[l] * fw0, vx = DTX[l] * fh0;
            const float uy = DSY[l] * fw0, vy = DTY[l] * fh0;
            const float lambda = lod::lambda_of(lod::rho2_of(ux, uy, vx, vy, 0.0f, 0.0f), L);
            if constexpr (Mixed) {
                mag[l] = lambda <= L.c ? 1 : 0;
                any_mag = any_mag || mag[l];
            }
            if constexpr (MipLinear) {
                int k1, k2;
                float f;
                lod::levels_linear(lambda, L.nlev, k1, k2, f);
                lev[0][l] = k1;
                lev[NL - 1][l] = k2;
                fr[l] = f;
            } else {
                lev[0][l] = lod::level_nearest(lambda, L.nlev);
                fr[l] = 0.0f;
            }
        }
    } else {  // no derivatives given: as the generic path, the base level
        for (int l = l0; l < l1; ++l) {
            for (int n = 0; n < NL; ++n) lev[n][l] = 0;
            fr[l] = 0.0f;
            mag[l] = 1;
        }
        any_mag = Mixed;
    }
    // Pass 2: addresses and weights in each lane's level(s). Level b + k has
    // size max(1, size_b / 2^k) (3.8.10 chain), row stride its width.
    for (int n = 0; n < NL; ++n) {
        for (int l = l0; l < l1; ++l) {
            const int k = lev[n][l];
            const float scale = std::bit_cast<float>(uint32_t(127 - k) << 23);  // 2^-k
            float fw = fw0 * scale, fh = fh0 * scale;
            fw = fw > 1.0f ? fw : 1.0f;
            fh = fh > 1.0f ? fh : 1.0f;
            const int w = int(fw), h = int(fh);
            int a00, a10, a01, a11;
            float al;
            addresses<Linear, WS, WT>(S[l], T[l], w, h, fw, fh, a00, a10, a01, a11, al, be[n][l]);
            wa[n][l] = weight8(al);
            addr[n][0][l] = a00;
            if constexpr (Linear) {
                addr[n][1][l] = a10;
                addr[n][2][l] = a01;
                addr[n][3][l] = a11;
            }
        }
    }
    // Pass 3: the texel loads.
    for (int n = 0; n < NL; ++n)
        for (int l = l0; l < l1; ++l) {
            const uint32_t* __restrict tex = ptr[lev[n][l]];
            for (int q = 0; q < NT; ++q) tx[n][q][l] = tex[addr[n][q][l]];
        }
    // Pass 4: filter, blend the levels, scale.
    if constexpr (Linear) {
        const f32x4 k = {k1_65280, k1_65280, k1_65280, k1_65280};
        int l = l0;
        for (; l + 4 <= l1; l += 4) {
            Quad q = bilinear4(load_u(tx[0][0] + l), load_u(tx[0][1] + l), load_u(tx[0][2] + l),
                               load_u(tx[0][3] + l), load_u(wa[0] + l), load_f(be[0] + l));
            if constexpr (MipLinear) {  // 3.8.8: (1 - frac(lambda)) tau1 + frac(lambda) tau2
                const Quad q2 = bilinear4(load_u(tx[1][0] + l), load_u(tx[1][1] + l), load_u(tx[1][2] + l),
                                          load_u(tx[1][3] + l), load_u(wa[1] + l), load_f(be[1] + l));
                const f32x4 f = load_f(fr + l);
                for (int c = 0; c < 4; ++c) q.c[c] = q.c[c] + f * (q2.c[c] - q.c[c]);
            }
            for (int c = 0; c < 4; ++c) store_f(out[c] + l, q.c[c] * k);
        }
        for (; l < l1; ++l) {
            float v[4];
            bilinear1(tx[0][0][l], tx[0][1][l], tx[0][2][l], tx[0][3][l], wa[0][l], be[0][l], v);
            if constexpr (MipLinear) {
                float v2[4];
                bilinear1(tx[1][0][l], tx[1][1][l], tx[1][2][l], tx[1][3][l], wa[1][l], be[1][l], v2);
                for (int c = 0; c < 4; ++c) v[c] = v[c] + fr[l] * (v2[c] - v[c]);
            }
            for (int c = 0; c < 4; ++c) out[c][l] = v[c] * k1_65280;
        }
    } else {
        for (int c = 0; c < 4; ++c) {
            for (int l = l0; l < l1; ++l) {
                float r = chan(tx[0][0][l], c);
                if constexpr (MipLinear) r = lod::lerp(r, chan(tx[NL - 1][0][l], c), fr[l]);
                out[c][l] = r * k1_255;
            }
        }
    }
    if constexpr (Mixed) {
        if (any_mag) {
            alignas(32) float mo[4][64];
            sample_single<!Linear, WS, WT>(smp, in, mo);
            for (int c = 0; c < 4; ++c)
                for (int l = l0; l < l1; ++l) out[c][l] = mag[l] ? mo[c][l] : out[c][l];
        }
    }
}

template <bool Linear, int WS, int WT, bool Mixed>
SampleFn pick_mip(bool mip_linear) {
    return mip_linear ? &sample_mip<Linear, true, WS, WT, Mixed> : &sample_mip<Linear, false, WS, WT, Mixed>;
}

// linear: the filter inside a level (the magnification filter's unless mixed).
template <int WS, int WT>
SampleFn pick(bool mipmapped, bool linear, bool mip_linear, bool mixed) {
    if (!mipmapped) return linear ? &sample_single<true, WS, WT> : &sample_single<false, WS, WT>;
    if (mixed) return linear ? pick_mip<true, WS, WT, true>(mip_linear) : pick_mip<false, WS, WT, true>(mip_linear);
    return linear ? pick_mip<true, WS, WT, false>(mip_linear) : pick_mip<false, WS, WT, false>(mip_linear);
}

template <int WS>
SampleFn pick_t(wrap::Mode wt, bool mipmapped, bool linear, bool mip_linear, bool mixed) {
    return wt == wrap::Repeat ? pick<WS, wrap::Repeat>(mipmapped, linear, mip_linear, mixed)
                              : pick<WS, wrap::ClampToEdge>(mipmapped, linear, mip_linear, mixed);
}

}  // namespace

SampleFn choose_fast_2d(Sampler& smp) {
    smp.fast_kind = Sampler::FastKind::None;
    if (!smp.complete || smp.target != Target::T2D || smp.base == BaseFormat::Depth) return nullptr;
    const Params& P = smp.params;
    const wrap::Mode ws = wrap::mode_of(P.wrap_s), wt = wrap::mode_of(P.wrap_t);
    if ((ws != wrap::Repeat && ws != wrap::ClampToEdge) || (wt != wrap::Repeat && wt != wrap::ClampToEdge))
        return nullptr;
    for (int lv = smp.base_level; lv <= smp.max_level; ++lv) {
        const LevelView& v = smp.views[0][size_t(lv)];
        if (v.bx != 0 || !v.pow2 || !v.texels || v.stride_y != v.w) return nullptr;
    }
    bool linear = P.mag_filter == GL_LINEAR;
    bool mipmapped, mixed = false;
    if (!smp.needs_derivatives) {
        mipmapped = false;  // one level, both filters alike
    } else {
        if (!lod::is_mipmap(P.min_filter)) return nullptr;
        mipmapped = true;
        mixed = lod::min_is_linear_within(P.min_filter) != linear;
        linear = lod::min_is_linear_within(P.min_filter);
    }
    const bool mip_linear = lod::min_is_mip_linear(P.min_filter);
    using K = Sampler::FastKind;
    // The fused textured routines (fragment/fused_texture_impl.h) have row
    // code for every kind, with sample_lod.h's level of detail (quad
    // differences, rho2_of) for the mipmapped ones.
    smp.fast_kind = !mipmapped ? (linear ? K::Linear : K::Nearest)
                    : mip_linear ? (linear ? K::LinearMipLinear : K::NearestMipLinear)
                                 : (linear ? K::LinearMipNearest : K::NearestMipNearest);
    smp.fast_mixed = mixed;
    smp.fast_edge_s = ws == wrap::ClampToEdge;
    smp.fast_edge_t = wt == wrap::ClampToEdge;
    return ws == wrap::Repeat ? pick_t<wrap::Repeat>(wt, mipmapped, linear, mip_linear, mixed)
                              : pick_t<wrap::ClampToEdge>(wt, mipmapped, linear, mip_linear, mixed);
}

}  // namespace glshim::texture
