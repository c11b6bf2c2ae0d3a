// The generic sample function: GL 1.5 sections 3.8.6 - 3.8.9 and the depth
// comparison of GL 1.4 section 3.8.14 for every target, filter, wrap mode,
// border and format, one lane at a time. The specialised paths
// (sample_fast2d.cpp) use the same inline formulas in the same order, so they
// give the same bytes (tests/unit/test_sampler.cpp checks it).
#include "texture/sample_generic.h"

#include "texture/sample_cube.h"
#include "texture/sample_depth.h"
#include "texture/sample_lod.h"
#include "texture/sample_wrap.h"

namespace glshim::texture {

namespace {

constexpr float k1_255 = 1.0f / 255.0f;

// What one call needs, resolved from the Sampler.
struct Setup {
    int dims = 2;  // 1, 2 or 3 coordinates address a level (cube maps: 2, on the selected face)
    bool cube = false;
    wrap::Mode ws = wrap::Repeat, wt = wrap::Repeat, wr = wrap::Repeat;
    bool mag_linear = false, min_linear = false, mip = false, mip_linear = false;
    bool use_lod = false;
    lod::LodSetup L;
    bool is_depth = false, compare = false;
    depth::Func func = depth::Lequal;
    const float* border = nullptr;
};

// The texel (i, j, k) of a level (spec indices, border texels at -1 and n);
// outside the image (no border there), the border colour (3.8.7). Colour:
// v[0..3] on the 0..255 scale; depth: v[0], after the comparison if enabled.
inline void fetch(const Setup& S, const LevelView& lv, int i, int j, int k, float rc, float v[4]) {
    const bool inside = i >= -lv.bx && i < lv.w + lv.bx && j >= -lv.by && j < lv.h + lv.by && k >= -lv.bz &&
                        k < lv.d + lv.bz;
    if (S.is_depth) {
        float d = S.border[0];
        if (inside) d = lv.depth[size_t(k + lv.bz) * size_t(lv.stride_z) + size_t(j + lv.by) * size_t(lv.stride_y) +
                                 size_t(i + lv.bx)];
        v[0] = S.compare ? depth::compare(S.func, rc, d) : d;
        return;
    }
    if (!inside) {
        for (int c = 0; c < 4; ++c) v[c] = S.border[c];
        return;
    }
    const uint32_t w =
        lv.texels[size_t(k + lv.bz) * size_t(lv.stride_z) + size_t(j + lv.by) * size_t(lv.stride_y) + size_t(i + lv.bx)];
    v[0] = float(w & 0xFFu);
    v[1] = float((w >> 8) & 0xFFu);
    v[2] = float((w >> 16) & 0xFFu);
    v[3] = float(w >> 24);
}

// One level filtered by NEAREST or LINEAR (3.8.8), at (s, t, r) of [0,1] scale.
void filter_level(const Setup& S, const LevelView& lv, bool linear, float s, float t, float r, float rc,
                  float v[4]) {
    const int nc = S.is_depth ? 1 : 4;
    const float u = s * lv.fw, vv = t * lv.fh, w = r * lv.fd;
    if (!linear) {
        const int i = wrap::nearest_rt(S.ws, u, lv.w, lv.fw, lv.pow2);
        const int j = S.dims >= 2 ? wrap::nearest_rt(S.wt, vv, lv.h, lv.fh, lv.pow2) : 0;
        const int k = S.dims >= 3 ? wrap::nearest_rt(S.wr, w, lv.d, lv.fd, lv.pow2) : 0;
        fetch(S, lv, i, j, k, rc, v);
        return;
    }
    int i0, i1, j0 = 0, j1 = 0, k0 = 0, k1 = 0;
    float a, b = 0, g = 0;
    wrap::linear_rt(S.ws, u, lv.w, lv.fw, lv.pow2, i0, i1, a);
    if (S.dims >= 2) wrap::linear_rt(S.wt, vv, lv.h, lv.fh, lv.pow2, j0, j1, b);
    if (S.dims >= 3) wrap::linear_rt(S.wr, w, lv.d, lv.fd, lv.pow2, k0, k1, g);
    float t00[4], t10[4], t01[4], t11[4];
    // 1D: the two texels of row 0.
    fetch(S, lv, i0, j0, k0, rc, t00);
    fetch(S, lv, i1, j0, k0, rc, t10);
    if (S.dims == 1) {
        for (int c = 0; c < nc; ++c) v[c] = lod::lerp(t00[c], t10[c], a);
        return;
    }
    // 2D: (1-a)(1-b) t_i0j0 + a(1-b) t_i1j0 + (1-a) b t_i0j1 + a b t_i1j1,
    // as lerps along i, then along j.
    fetch(S, lv, i0, j1, k0, rc, t01);
    fetch(S, lv, i1, j1, k0, rc, t11);
    float p[4];
    for (int c = 0; c < nc; ++c) p[c] = lod::lerp(lod::lerp(t00[c], t10[c], a), lod::lerp(t01[c], t11[c], a), b);
    if (S.dims == 2) {
        for (int c = 0; c < nc; ++c) v[c] = p[c];
        return;
    }
    // 3D: the same on slice k1, then along k (eight texels).
    fetch(S, lv, i0, j0, k1, rc, t00);
    fetch(S, lv, i1, j0, k1, rc, t10);
    fetch(S, lv, i0, j1, k1, rc, t01);
    fetch(S, lv, i1, j1, k1, rc, t11);
    for (int c = 0; c < nc; ++c) {
        const float q = lod::lerp(lod::lerp(t00[c], t10[c], a), lod::lerp(t01[c], t11[c], a), b);
        v[c] = lod::lerp(p[c], q, g);
    }
}

}  // namespace

void sample_generic(const Sampler& smp, const SampleInput& in, float out[4][64]) {
    Setup S;
    const Params& P = smp.params;
    S.cube = smp.target == Target::Cube;
    S.dims = smp.target == Target::T1D ? 1 : smp.target == Target::T3D ? 3 : 2;
    S.ws = wrap::mode_of(P.wrap_s);
    S.wt = wrap::mode_of(P.wrap_t);
    S.wr = wrap::mode_of(P.wrap_r);
    S.mag_linear = P.mag_filter == GL_LINEAR;
    S.min_linear = lod::min_is_linear_within(P.min_filter);
    S.mip = lod::is_mipmap(P.min_filter) && smp.max_level > smp.base_level;
    S.mip_linear = lod::min_is_mip_linear(P.min_filter);
    S.use_lod = smp.needs_derivatives && in.dsdx && in.dsdy && (S.dims < 2 || (in.dtdx && in.dtdy)) &&
                ((S.dims < 3 && !S.cube) || (in.drdx && in.drdy));
    S.L = lod::make_setup(smp, in.unit_lod_bias);
    S.is_depth = smp.base == BaseFormat::Depth;
    S.compare = S.is_depth && P.compare_mode == GL_COMPARE_R_TO_TEXTURE;
    S.func = depth::func_of(P.compare_func);
    S.border = smp.border_texel;
    const int b = smp.base_level;
    const float scale = S.is_depth ? 1.0f : k1_255;
    // 3.8.8: the derivatives of (s, t, r) per 2x2 quad (sample_lod.h); those
    // of coordinates the target does not use are 0.
    lod::QuadDerivs D;
    if (S.use_lod) lod::quad_derivatives(in, S.cube ? 3 : S.dims, D);

    for (int l = in.l0; l < in.l1; ++l) {
        float s = in.s[l];
        float t = in.t ? in.t[l] : 0.0f;
        float r = in.r ? in.r[l] : 0.0f;
        int face = 0;
        cube::Face cf;
        if (S.cube) {
            cf = cube::select(s, t, r);
            face = cf.face;
            s = cf.s;
            t = cf.t;
        }
        const LevelView& lb = smp.views[size_t(face)][size_t(b)];
        // 3.8.14: r clamped to [0,1] for the comparison.
        const float rc = lod::clampf(S.cube ? 0.0f : r, 0.0f, 1.0f);

        // 3.8.8: magnification or minification; which levels.
        bool linear = S.mag_linear;
        int k1 = 0, k2 = 0;
        float f = 0.0f;
        bool two = false;
        if (S.use_lod) {
            float dx[3] = {D.d[0][l], D.d[2][l], D.d[4][l]};
            float dy[3] = {D.d[1][l], D.d[3][l], D.d[5][l]};
            if (S.cube) {  // the face coordinates' derivatives by the chain rule
                float a, c;
                cube::derivs(cf, dx, a, c);
                dx[0] = a;
                dx[1] = c;
                cube::derivs(cf, dy, a, c);
                dy[0] = a;
                dy[1] = c;
                dx[2] = dy[2] = 0.0f;
            }
            // eq. 3.19 / 3.20: rho from (u, v, w) = (s w_t, t h_t, r d_t) of the base level.
            const float ux = dx[0] * lb.fw, vx = dx[1] * lb.fh, wx = dx[2] * lb.fd;
            const float uy = dy[0] * lb.fw, vy = dy[1] * lb.fh, wy = dy[2] * lb.fd;
            const float lambda = lod::lambda_of(lod::rho2_of(ux, uy, vx, vy, wx, wy), S.L);
            if (lambda > S.L.c) {  // minification
                linear = S.min_linear;
                if (S.mip) {
                    if (S.mip_linear) {
                        lod::levels_linear(lambda, S.L.nlev, k1, k2, f);
                        two = true;
                    } else {
                        k1 = lod::level_nearest(lambda, S.L.nlev);
                    }
                }
            }
        }
        float v[4] = {0, 0, 0, 0};
        filter_level(S, smp.views[size_t(face)][size_t(b + k1)], linear, s, t, r, rc, v);
        if (two) {  // 3.8.8: (1 - frac(lambda)) tau1 + frac(lambda) tau2
            float v2[4] = {0, 0, 0, 0};
            filter_level(S, smp.views[size_t(face)][size_t(b + k2)], linear, s, t, r, rc, v2);
            for (int c = 0; c < 4; ++c) v[c] = lod::lerp(v[c], v2[c], f);
        }
        if (!S.is_depth) {
            for (int c = 0; c < 4; ++c) out[c][l] = v[c] * scale;
        } else {
            // 3.8.14: the depth (or comparison result) D as GL_DEPTH_TEXTURE_MODE says.
            const float D = v[0];
            switch (smp.env_base) {
                case BaseFormat::Intensity: out[0][l] = out[1][l] = out[2][l] = out[3][l] = D; break;
                case BaseFormat::Alpha:
                    out[0][l] = out[1][l] = out[2][l] = 0.0f;
                    out[3][l] = D;
                    break;
                default:
                    out[0][l] = out[1][l] = out[2][l] = D;
                    out[3][l] = 1.0f;
                    break;
            }
        }
    }
}

void sample_incomplete(const Sampler&, const SampleInput& in, float out[4][64]) {
    for (int l = in.l0; l < in.l1; ++l) {
        out[0][l] = out[1][l] = out[2][l] = 0.0f;
        out[3][l] = 1.0f;
    }
}

}  // namespace glshim::texture
