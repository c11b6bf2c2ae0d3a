// Level of detail (GL 1.5 section 3.8.8): the scale factor rho, lambda with
// the biases and GL_TEXTURE_MIN_LOD / MAX_LOD, the switch-over point c, and the
// mipmap level(s) each mipmap filter selects. Scalar inline functions written
// so that GCC vectorises the loops that call them (no libm, no division).
#pragma once
#include <GL/gl.h>

#include <bit>
#include <cstdint>

#include "texture/texture.h"

namespace glshim::texture::lod {

// log2(x) for x > 0: the exponent bits plus a degree-5 polynomial in the
// mantissa m - 1 (least-squares fit, |error| < 6e-5, exact 0 at m = 1 so every
// power of two gives its exact integer: rho = 2^k gives lambda = k exactly).
// Zero and denormals give about -127, infinity 128; NaN gives some value the
// callers' clamps bring into range. Deterministic: plain float operations.
inline float log2_approx(float x) {
    const uint32_t b = std::bit_cast<uint32_t>(x);
    const float e = float(int((b >> 23) & 0xFFu) - 127);
    const float m = std::bit_cast<float>((b & 0x007FFFFFu) | 0x3F800000u);
    const float t = m - 1.0f;
    // Coefficients with c1 + ... + c5 = 1 (continuous at m = 2).
    const float p = t * (1.4418255f + t * (-0.70867891f + t * (0.41541119f + t * (-0.19440832f + t * 0.045850553f))));
    return e + p;
}

// A NaN-safe clamp: NaN gives lo.
inline float clampf(float x, float lo, float hi) {
    x = x > lo ? x : lo;
    return x < hi ? x : hi;
}

// floor for |x| < 2^31 (callers clamp first; the result is exact).
inline float floorf_(float x) {
    const float t = float(int(x));
    return t - (t > x ? 1.0f : 0.0f);  // a select of constants: GCC if-converts it
}

// What lambda needs, resolved once per call from the Sampler.
struct LodSetup {
    float bias = 0;             // clamp(obj bias + unit bias, +-MAX_TEXTURE_LOD_BIAS)
    float min_lod = 0, max_lod = 0;
    float c = 0;                // the switch-over point (3.8.9)
    int nlev = 0;               // q - level_base (0 without mipmaps)
};

inline bool is_mipmap(GLenum f) { return f != GL_NEAREST && f != GL_LINEAR; }
// The filter used inside one level by a minification filter.
inline bool min_is_linear_within(GLenum f) {
    return f == GL_LINEAR || f == GL_LINEAR_MIPMAP_NEAREST || f == GL_LINEAR_MIPMAP_LINEAR;
}
inline bool min_is_mip_linear(GLenum f) { return f == GL_NEAREST_MIPMAP_LINEAR || f == GL_LINEAR_MIPMAP_LINEAR; }

inline LodSetup make_setup(const Sampler& smp, float unit_bias) {
    LodSetup s;
    // 3.8.8: bias_texobj + bias_texunit clamped to [-maxBias, maxBias].
    s.bias = clampf(smp.params.lod_bias + unit_bias, -kMaxTextureLodBias, kMaxTextureLodBias);
    s.min_lod = smp.params.min_lod;
    s.max_lod = smp.params.max_lod;
    // 3.8.9: c = 0.5 when the magnification filter is LINEAR and the
    // minification filter NEAREST_MIPMAP_NEAREST or LINEAR_MIPMAP_NEAREST; else 0.
    const GLenum mn = smp.params.min_filter;
    s.c = (smp.params.mag_filter == GL_LINEAR && (mn == GL_NEAREST_MIPMAP_NEAREST || mn == GL_LINEAR_MIPMAP_NEAREST))
              ? 0.5f : 0.0f;
    s.nlev = smp.max_level - smp.base_level;
    return s;
}

// 3.8.8: the scale factor rho from the partial derivatives of
// (u, v, w) = (s w_t, t h_t, r d_t) of the base level along window x and y,
// eq. 3.21 itself: rho = max(|d(u,v,w)/dx|, |d(u,v,w)/dy|), the longer of the
// two derivative vectors, returned squared (lambda_of halves the log2, no
// square root). The section also allows approximations between
// max(m_u, m_v, m_w) and m_u + m_v + m_w; the conformance reference (Mesa 22.3
// llvmpipe) measures close to the vector lengths where two derivatives are
// both large (a texture seen at a grazing angle: the demo traces of
// glshim-textures), which the lower bound max(m_u, m_v, m_w) misses by up to a
// third of a level. Unused dimensions pass 0 (adding 0 changes nothing). Plain
// float operations in a fixed order: every build gives the same bits.
inline float rho2_of(float ux, float uy, float vx, float vy, float wx, float wy) {
    const float rx2 = (ux * ux + vx * vx) + wx * wx;
    const float ry2 = (uy * uy + vy * vy) + wy * wy;
    return rx2 > ry2 ? rx2 : ry2;
}

// 3.8.8: lambda_base = log2(rho) = log2(rho^2) / 2, plus the bias, then
// clamped to [TEXTURE_MIN_LOD, TEXTURE_MAX_LOD] (NaN gives MIN_LOD).
// rho = 2^k (rho^2 = 4^k) gives lambda_base = k exactly (log2_approx).
inline float lambda_of(float rho2, const LodSetup& s) {
    const float l = 0.5f * log2_approx(rho2) + s.bias;
    return clampf(l, s.min_lod, s.max_lod);
}

// The derivatives the level of detail uses, per 2x2 pixel quad.
// GL 1.5 defines lambda(x, y) from the partial derivatives of u, v, w at the
// pixel (3.8.8); the fragment stage hands us the exact ones (SampleInput).
// The conformance reference (llvmpipe), like graphics hardware, approximates
// them by differences within each aligned 2x2 quad of pixels, one value for
// the quad: d/dx = c(x0 + 1, y1) - c(x0, y1), d/dy = c(x0, y1) - c(x0, y0) for
// the quad's pixels x0 = 2i, x0 + 1 and y0 = 2j, y1 = y0 + 1 (window
// coordinates, y up; y1 is the top row of the quad on screen). On a receding
// plane the difference is the derivative half a pixel away from the pixel
// centre, shared by four pixels, so each level boundary sits up to a row
// from where the exact derivative puts it, on even rows like the
// reference's (the tex_mip_plane_* conformance streams show it). We take the
// same differences when the lanes are the pixels of a block
// (SampleInput::pixel_block) and all four lanes of the quad are computed
// ([l0, l1), which the fragment routines set to whole pairs of rows, so
// every quad is); elsewhere (a quad cut by l0 or l1, callers sampling
// unrelated points) the given exact derivatives. The coordinates of lanes outside the primitive are the
// extrapolated plane equations, as the reference's helper pixels.
// out[0..5] = ds/dx, ds/dy, dt/dx, dt/dy, dr/dx, dr/dy; coordinates 0 .. n - 1
// (1D: s; 2D: s, t; 3D and cube maps: s, t, r), the others' derivatives 0.
struct QuadDerivs {
    alignas(32) float d[6][64];
};
inline void quad_derivatives(const SampleInput& in, int n, QuadDerivs& q) {
    const float* c[3] = {in.s, in.t, in.r};
    const float* dx[3] = {in.dsdx, in.dtdx, in.drdx};
    const float* dy[3] = {in.dsdy, in.dtdy, in.drdy};
    for (int k = 0; k < 3; ++k) {
        float* ox = q.d[2 * k];
        float* oy = q.d[2 * k + 1];
        const bool have = k < n && dx[k] && dy[k];
        for (int l = in.l0; l < in.l1; ++l) {
            ox[l] = have ? dx[k][l] : 0.0f;
            oy[l] = have ? dy[k][l] : 0.0f;
        }
        if (!have || !in.pixel_block || !c[k]) continue;
        const float* v = c[k];
        // Quad (i, j): lanes 16 j + 2 i (+1) (row y0) and 16 j + 8 + 2 i (+1) (row y1).
        for (int j = 0; j < 4; ++j) {
            const int lo = 16 * j, hi = lo + 8;
            if (lo < in.l0 || hi + 8 > in.l1) continue;  // a row of the quad not computed
            for (int i = 0; i < 4; ++i) {
                const int a = hi + 2 * i;  // (x0, y1)
                const float ddx = v[a + 1] - v[a];
                const float ddy = v[a] - v[lo + 2 * i];
                ox[a] = ox[a + 1] = ox[lo + 2 * i] = ox[lo + 2 * i + 1] = ddx;
                oy[a] = oy[a + 1] = oy[lo + 2 * i] = oy[lo + 2 * i + 1] = ddy;
            }
        }
    }
}

// *_MIPMAP_NEAREST (eq. 3.22 of 3.8.8): d = b for lambda <= 1/2, else
// ceil(b + lambda + 1/2) - 1, at most q. Returns d - b in [0, nlev].
inline int level_nearest(float lambda, int nlev) {
    const float l = clampf(lambda, -1.0f, 64.0f) + 0.5f;
    const int k = -int(floorf_(-l)) - 1;  // ceil(l) - 1
    return k < 0 ? 0 : (k > nlev ? nlev : k);
}

// *_MIPMAP_LINEAR (3.8.8): d1 = floor(b + lambda), d2 = d1 + 1, blended by
// frac(lambda); both q when b + lambda >= q. Gives d1 - b, d2 - b and the
// weight of d2 (lambda <= 0, the magnification side, gives level b twice).
inline void levels_linear(float lambda, int nlev, int& k1, int& k2, float& f) {
    const float l = clampf(lambda, 0.0f, 64.0f);
    const bool top = l >= float(nlev);
    const float fl = floorf_(l);
    k1 = top ? nlev : int(fl);
    k2 = top ? nlev : int(fl) + 1;
    f = top ? 0.0f : l - fl;
}

// The blend of 3.8.7 / 3.8.8 written as a + t (b - a): exact a for t = 0 and
// for a = b, so a constant texture filters to itself exactly.
inline float lerp(float a, float b, float t) { return a + t * (b - a); }

}  // namespace glshim::texture::lod
