// Fused textured fragment routines: the commonest textured keys (one unit, a
// 2D colour texture that texture/sample_fast2d.cpp samples, MODULATE, REPLACE
// or DECAL, depth LESS/LEQUAL or none, flat or smooth colour, optionally the
// standard blend and per-fragment linear fog) as one function each, two rows
// at a time (a 2x2 quad's rows, for the level of detail) in registers,
// instead of the composed stages' passes over the block's arrays.
//
// Every formula is the composed path's, operation for operation, so that the
// bytes equal the scalar build's composed routine (tests/simd/simd_paths.py):
//   stage_bary + stage_texture (q division, derivatives)  -> the row loop of fused_tex
//   wrap::nearest / wrap::linear (texture/sample_wrap.h)   -> nearest_index / linear_index
//   weight8 + bilinear4, sample_single (sample_fast2d.cpp) -> weight8v, bilinear8, base_level_row
//   lod::quad_derivatives / rho2_of / lambda_of / levels_* -> the Mip branch of fused_tex
//   stage_env (table 3.22)                                -> env_ops / apply_env
//   stage_fog, stage_blend_src_alpha, stage_write          -> fog_row, blend_row, store_row (stages_impl.h)
// The texture's kind (Sampler::fast_kind, fast_mixed) is known only when the
// draw runs (binding another texture keeps the routine): the entry function
// switches on it per block and runs the composed stages for kinds it has no
// row code for.
//
// Included by stages_impl.h inside the ISA namespace (needs its helpers).

// ------------------------------------------------------------------ texel selection (3.8.7, 3.8.8)

// floorf_ of sample_lod.h on 8 lanes: t = float(int(x)); t - (t > x ? 1 : 0).
inline v8f vfloor(v8f x) {
    const v8f t = __builtin_convertvector(__builtin_convertvector(x, v8i), v8f);
    return t - (v8f)((v8i)(t > x) & (v8i)splat(1.0f));
}

// One axis of a level as 8 lanes, REPEAT and CLAMP_TO_EDGE in one form: the
// scaled coordinate clamped to [lo, hi] (REPEAT: +-2^23, 3.8.7 CLAMP_TO_EDGE:
// [1/2, n - 1/2]), the index masked by and_m (REPEAT: n - 1, power of two;
// edge: all ones) and limited to maxi = n - 1. For REPEAT the limit never
// acts; for CLAMP_TO_EDGE the mask never does: each is wrap::nearest /
// wrap::linear of that mode exactly.
struct AxisV {
    v8f fn, lo, hi;
    v8i and_m, maxi;
};
constexpr float kWrapBig = 8388608.0f;  // wrap::kBig: 2^23
inline AxisV axis_of(bool edge, v8i n, v8f fn) {
    AxisV a;
    a.fn = fn;
    a.lo = edge ? splat(0.5f) : splat(-kWrapBig);
    a.hi = edge ? fn - 0.5f : splat(kWrapBig);
    a.and_m = edge ? v8i{} - 1 : n - 1;
    a.maxi = n - 1;
    return a;
}
inline v8i vmin_i(v8i a, v8i b) { return a < b ? a : b; }

// wrap::nearest: i = floor(clamp(u)), then the mode's index rule.
inline v8i nearest_index(v8f u, const AxisV& a) {
    const v8f c = vmin(vmax(u, a.lo), a.hi);
    const v8i i = __builtin_convertvector(vfloor(c), v8i);
    return vmin_i(i & a.and_m, a.maxi);
}

// wrap::linear: i0 = floor(u - 1/2), i1 = i0 + 1, alpha = frac(u - 1/2),
// with sample_fast2d's limit of i1 to n - 1 under CLAMP_TO_EDGE.
inline void linear_index(v8f u, const AxisV& a, v8i& i0, v8i& i1, v8f& alpha) {
    const v8f x = vmin(vmax(u, a.lo), a.hi) - 0.5f;
    // vfloor with int(f) taken from the truncation: ti - 1 where it rounded up.
    const v8i ti = __builtin_convertvector(x, v8i);
    const v8f t = __builtin_convertvector(ti, v8f);
    const v8i up = (v8i)(t > x);
    const v8f f = t - (v8f)(up & (v8i)splat(1.0f));
    alpha = x - f;
    const v8i i = ti + up;
    i0 = i & a.and_m;
    i1 = vmin_i((i + 1) & a.and_m, a.maxi);
}

// weight8 of sample_fast2d.cpp: A = int(256 alpha + 1/2) in both 16-bit halves.
inline v8u weight8v(v8f alpha) {
    const v8u w = (v8u)__builtin_convertvector(alpha * 256.0f + 0.5f, v8i);
    return w | (w << 16);
}

// tex[idx] of 8 lanes (every index is inside the level: the wrap rules above
// keep garbage lanes' indices in range too).
inline v8u gather(const uint32_t* tex, v8i idx) {
#if defined(__AVX2__)
    return (v8u)_mm256_i32gather_epi32(reinterpret_cast<const int*>(tex), (__m256i)idx, 4);
#else
    v8u r;
    for (int k = 0; k < 8; ++k) r[k] = tex[idx[k]];
    return r;
#endif
}

// The four texels of LINEAR for 8 lanes that share the rows j0, j1 and whose
// i1 = i0 + 1 (no wrap between them) lie within 9 consecutive texels of a row
// (magnification, about one texel a pixel, mipmaps at their level): two
// overlapping loads of each row and a lane permutation each, instead of four
// gathers. Returns false (the caller gathers) for any other row of lanes.
// Only a faster way to load the same words: the bytes do not depend on it.
inline bool span_fetch(const uint32_t* tex, int w, int stride, v8i i0, v8i i1, v8i j0, v8i j1, v8u& t00, v8u& t10,
                       v8u& t01, v8u& t11) {
#if defined(__AVX2__)
    const int j0s = j0[0], j1s = j1[0];
    if (bits8((v8i)(j0 == j0s) & (v8i)(j1 == j1s) & (v8i)(i1 == i0 + 1)) != 0xFFu) return false;
    const __m256i v = (__m256i)i0;
    __m256i mn = _mm256_min_epi32(v, _mm256_permute2x128_si256(v, v, 1));
    __m256i mx = _mm256_max_epi32(v, _mm256_permute2x128_si256(v, v, 1));
    mn = _mm256_min_epi32(mn, _mm256_shuffle_epi32(mn, 0x4E));
    mx = _mm256_max_epi32(mx, _mm256_shuffle_epi32(mx, 0x4E));
    mn = _mm256_min_epi32(mn, _mm256_shuffle_epi32(mn, 0xB1));
    mx = _mm256_max_epi32(mx, _mm256_shuffle_epi32(mx, 0xB1));
    int base = _mm256_cvtsi256_si32(mn);
    const int hi = _mm256_cvtsi256_si32(mx);
    base = base < w - 9 ? base : w - 9;  // the loads read texels base .. base + 8 of the row
    if (base < 0 || hi - base > 7) return false;
    const __m256i off = (__m256i)(i0 - base);
    const uint32_t* r0 = tex + size_t(j0s) * size_t(stride) + size_t(base);
    const uint32_t* r1 = tex + size_t(j1s) * size_t(stride) + size_t(base);
    t00 = (v8u)_mm256_permutevar8x32_epi32(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(r0)), off);
    t10 = (v8u)_mm256_permutevar8x32_epi32(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(r0 + 1)), off);
    t01 = (v8u)_mm256_permutevar8x32_epi32(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(r1)), off);
    t11 = (v8u)_mm256_permutevar8x32_epi32(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(r1 + 1)), off);
    return true;
#else
    (void)tex, (void)w, (void)stride, (void)i0, (void)i1, (void)j0, (void)j1;
    (void)t00, (void)t10, (void)t01, (void)t11;
    return false;
#endif
}

typedef uint16_t v16h __attribute__((vector_size(32)));

// bilinear4 of sample_fast2d.cpp on 8 lanes: along i on 16-bit integers
// (t0 (256 - A) + t1 A, R with B and G with A in the halves of each word),
// along j in float with beta; RGBA on the scale 0 .. 255 * 256.
inline void bilinear8(v8u t00, v8u t10, v8u t01, v8u t11, v8u wa, v8f beta, v8f c[4]) {
    const v8u m = v8u{} + 0x00FF00FFu, full = v8u{} + 0x01000100u, lo = v8u{} + 0xFFFFu;
    const v16h a = (v16h)wa, na = (v16h)(full - wa);
    const v8u rb0 = (v8u)((v16h)(t00 & m) * na + (v16h)(t10 & m) * a);
    const v8u ga0 = (v8u)((v16h)((t00 >> 8) & m) * na + (v16h)((t10 >> 8) & m) * a);
    const v8u rb1 = (v8u)((v16h)(t01 & m) * na + (v16h)(t11 & m) * a);
    const v8u ga1 = (v8u)((v16h)((t01 >> 8) & m) * na + (v16h)((t11 >> 8) & m) * a);
    const v8f r0 = __builtin_convertvector((v8i)(rb0 & lo), v8f), b0 = __builtin_convertvector((v8i)(rb0 >> 16), v8f);
    const v8f g0 = __builtin_convertvector((v8i)(ga0 & lo), v8f), a0 = __builtin_convertvector((v8i)(ga0 >> 16), v8f);
    const v8f r1 = __builtin_convertvector((v8i)(rb1 & lo), v8f), b1 = __builtin_convertvector((v8i)(rb1 >> 16), v8f);
    const v8f g1 = __builtin_convertvector((v8i)(ga1 & lo), v8f), a1 = __builtin_convertvector((v8i)(ga1 >> 16), v8f);
    c[0] = r0 + beta * (r1 - r0);
    c[1] = g0 + beta * (g1 - g0);
    c[2] = b0 + beta * (b1 - b0);
    c[3] = a0 + beta * (a1 - a0);
}
constexpr float kTex1_255 = 1.0f / 255.0f;
constexpr float kTex1_65280 = 1.0f / (255.0f * 256.0f);

// Channel c of 8 texel words on the 0..255 scale, as float.
inline v8f chan8(v8u w, int c) { return __builtin_convertvector((v8i)((w >> (8 * c)) & 0xFFu), v8f); }

// ------------------------------------------------------------------ level of detail (3.8.8)

// lod::log2_approx on 8 lanes (the same exponent bits and polynomial).
inline v8f vlog2_approx(v8f x) {
    const v8u b = (v8u)x;
    const v8f e = __builtin_convertvector((v8i)((b >> 23) & 0xFFu) - 127, v8f);
    const v8f m = (v8f)((b & 0x007FFFFFu) | 0x3F800000u);
    const v8f t = m - 1.0f;
    const v8f p =
        t * (1.4418255f + t * (-0.70867891f + t * (0.41541119f + t * (-0.19440832f + t * 0.045850553f))));
    return e + p;
}

// ------------------------------------------------------------------ the texture environment (table 3.22)

// What stage_env does to the RGB and to the alpha for a mode and base format.
enum class EnvRgb : uint8_t { Keep, Mul, Replace, Decal };
enum class EnvAlpha : uint8_t { Keep, Mul, Replace };
struct EnvOps {
    EnvRgb rgb = EnvRgb::Keep;
    EnvAlpha alpha = EnvAlpha::Keep;
    bool ok = false;  // a mode the fused routines do (MODULATE, REPLACE, DECAL)
};
inline EnvOps env_ops(TexEnvMode m, uint8_t base_u8) {
    using texture::BaseFormat;
    const BaseFormat base = BaseFormat(base_u8);
    const bool has_color = base != BaseFormat::Alpha;
    const bool has_alpha = base == BaseFormat::Alpha || base == BaseFormat::LuminanceAlpha ||
                           base == BaseFormat::RGBA || base == BaseFormat::Intensity;
    EnvOps o;
    o.ok = true;
    switch (m) {
        case TexEnvMode::Modulate:
            o.rgb = has_color ? EnvRgb::Mul : EnvRgb::Keep;
            o.alpha = has_alpha ? EnvAlpha::Mul : EnvAlpha::Keep;
            break;
        case TexEnvMode::Replace:
            o.rgb = has_color ? EnvRgb::Replace : EnvRgb::Keep;
            o.alpha = has_alpha ? EnvAlpha::Replace : EnvAlpha::Keep;
            break;
        case TexEnvMode::Decal:
            o.rgb = base == BaseFormat::RGB ? EnvRgb::Replace : base == BaseFormat::RGBA ? EnvRgb::Decal : EnvRgb::Keep;
            break;
        default: o.ok = false;
    }
    return o;
}

inline void apply_env(const EnvOps& e, const v8f tx[4], v8f col[4]) {
    switch (e.rgb) {
        case EnvRgb::Keep: break;
        case EnvRgb::Mul:
            for (int c = 0; c < 3; ++c) col[c] = col[c] * tx[c];
            break;
        case EnvRgb::Replace:
            for (int c = 0; c < 3; ++c) col[c] = tx[c];
            break;
        case EnvRgb::Decal:
            for (int c = 0; c < 3; ++c) col[c] = col[c] * (splat(1.0f) - tx[3]) + tx[c] * tx[3];
            break;
    }
    if (e.alpha == EnvAlpha::Mul) col[3] = col[3] * tx[3];
    else if (e.alpha == EnvAlpha::Replace) col[3] = tx[3];
}

// ------------------------------------------------------------------ the routine

// sample_single of sample_fast2d.cpp on 8 lanes: the base level, NEAREST or LINEAR.
template <bool Lin>
inline void base_level_row(const v8f tc[2], const texture::LevelView& lb, const AxisV& ax0, const AxisV& ay0,
                           int sh0, v8f tx[4]) {
    const uint32_t* const tex0 = lb.texels;
    if constexpr (!Lin) {
        const v8i i = nearest_index(tc[0] * lb.fw, ax0);
        const v8i j = nearest_index(tc[1] * lb.fh, ay0);
        const v8u w = gather(tex0, (j << sh0) + i);
        for (int c = 0; c < 4; ++c) tx[c] = chan8(w, c) * kTex1_255;
    } else {
        v8i i0, i1, j0, j1;
        v8f al, be;
        linear_index(tc[0] * lb.fw, ax0, i0, i1, al);
        linear_index(tc[1] * lb.fh, ay0, j0, j1, be);
        v8u t00, t10, t01, t11;
        if (!span_fetch(tex0, lb.w, lb.w, i0, i1, j0, j1, t00, t10, t01, t11)) {
            const v8i r0 = j0 << sh0, r1 = j1 << sh0;
            t00 = gather(tex0, r0 + i0);
            t10 = gather(tex0, r0 + i1);
            t01 = gather(tex0, r1 + i0);
            t11 = gather(tex0, r1 + i1);
        }
        v8f v[4];
        bilinear8(t00, t10, t01, t11, weight8v(al), be, v);
        for (int c = 0; c < 4; ++c) tx[c] = v[c] * kTex1_65280;
    }
}

// Kind: 1 NEAREST, 2 LINEAR (one level); mipmapped (the filter inside a level
// the magnification filter's): 3 LINEAR_MIPMAP_LINEAR, 4 LINEAR_MIPMAP_NEAREST,
// 5 NEAREST_MIPMAP_NEAREST, 6 NEAREST_MIPMAP_LINEAR.
// Mixed (mipmapped kinds): the magnification filter is the other filter; lanes
// with lambda <= c take the base level with it (sample_mip<..., Mixed>).
template <int Depth /*0 off, 1 less, 2 lequal*/, bool ZW, int Kind, bool Mixed = false>
void fused_tex(const Prim& p, const Target& t, FragBlock& b, raster::FragTally& tally) {
    constexpr bool Mip = Kind >= 3;
    constexpr bool Lin = Kind == 2 || Kind == 3 || Kind == 4;  // LINEAR inside a level
    constexpr bool MipLin = Kind == 3 || Kind == 6;            // two levels blended
    (void)Lin, (void)MipLin;
    const FragmentKey& key = p.routine->key;
    const uint64_t mask = b.mask;
    tally.tested += popcount64(mask);
    uint64_t passed = 0;
    const v8f fx = splat(float(b.bx - p.ox)) + v8f{0, 1, 2, 3, 4, 5, 6, 7};
    const int n = p.nvar;
    const bool smooth = key.shade == ShadeKind::Smooth;
    const bool blend = key.blend;
    const bool fog = key.fog == FogMode::Linear;
    const bool persp = key.perspective && !p.affine;  // stage_bary<perspective>
    const bool tex_proj = p.state->perspective && !p.affine;  // stage_texture's derivatives
    const EnvOps env = env_ops(key.tex[0].env, key.tex[0].base);
    const int fog_at = fog ? p.state->layout.fog : 0;
    const float za = p.z.a, zdx = p.z.dx, zdy = p.z.dy;
    const int32_t z0 = p.z0;
    const float sa = p.s.a, sdx = p.s.dx, sdy = p.s.dy;
    const float q1a = p.q1.a, q1dx = p.q1.dx, q1dy = p.q1.dy, q2a = p.q2.a, q2dx = p.q2.dx, q2dy = p.q2.dy;
    float cv0[4], cd1[4], cd2[4];
    VarPlane cpl[4];
    for (int c = 0; c < 4; ++c) {
        cv0[c] = p.var[c];
        cd1[c] = p.var[n + c];
        cd2[c] = p.var[2 * n + c];
        cpl[c] = affine_plane(p, c);
    }
    // The texture coordinates s, t, q of unit 0.
    const int tb = p.state->layout.tex[0];
    float tv0[4], td1[4], td2[4];
    for (int k = 0; k < 4; ++k) {
        tv0[k] = p.var[tb + k];
        td1[k] = p.var[n + tb + k];
        td2[k] = p.var[2 * n + tb + k];
    }
    const bool q_one = tv0[3] == 1.0f && td1[3] == 0.0f && td2[3] == 0.0f;
    const float fv0 = p.var[fog_at], fd1 = p.var[n + fog_at], fd2 = p.var[2 * n + fog_at];
    const float fog_e = p.params->fog_end, fog_sc = p.params->fog_scale;
    const float fog_c[3] = {p.params->fog_color[0], p.params->fog_color[1], p.params->fog_color[2]};

    // The sampler (sample_single / sample_mip of sample_fast2d.cpp).
    const texture::Sampler& smp = *p.params->tex[0].sampler;
    const texture::LevelView& lb = smp.views[0][size_t(smp.base_level)];
    const int sh0 = __builtin_ctz(unsigned(lb.w));
    const AxisV ax0 = axis_of(smp.fast_edge_s, v8i{} + lb.w, splat(lb.fw));
    const AxisV ay0 = axis_of(smp.fast_edge_t, v8i{} + lb.h, splat(lb.fh));
    // Mipmaps: the levels' texels and the lambda setup (lod::make_setup).
    const uint32_t* lev_ptr[texture::kMaxTextureLevels] = {};
    float lod_bias = 0, min_lod = 0, max_lod = 0, lod_c = 0;
    int nlev = 0;
    if constexpr (Mip) {
        const float bias = smp.params.lod_bias + p.params->tex[0].lod_bias;
        lod_bias = bias > -texture::kMaxTextureLodBias ? bias : -texture::kMaxTextureLodBias;
        lod_bias = lod_bias < texture::kMaxTextureLodBias ? lod_bias : texture::kMaxTextureLodBias;
        min_lod = smp.params.min_lod;
        max_lod = smp.params.max_lod;
        nlev = smp.max_level - smp.base_level;
        const GLenum mn = smp.params.min_filter;  // 3.8.9: the switch-over point c
        lod_c = smp.params.mag_filter == GL_LINEAR && (mn == GL_NEAREST_MIPMAP_NEAREST || mn == GL_LINEAR_MIPMAP_NEAREST)
                    ? 0.5f : 0.0f;
        for (int k = 0; k <= nlev; ++k) lev_ptr[k] = smp.views[0][size_t(smp.base_level + k)].texels;
    }

    uint32_t* const color_base = t.color;
    uint32_t* const depth_base = t.depth;
    const size_t width = size_t(t.width);
    const int ncols = b.ncols, bx = b.bx, by = b.by, oy = p.oy;
    const bool full = ncols == 8;
    // Row pairs (2j, 2j + 1): the 2x2 quads of the level of detail.
    for (int r0 = 0; r0 < 8; r0 += 2) {
        uint32_t rms[2];
        for (int h = 0; h < 2; ++h) {
            const int r = r0 + h;
            uint32_t rm = uint32_t((mask >> (8 * r)) & 0xFFu);
            if constexpr (Depth != 0) {
                if (rm)
                    rm = depth_test_row<Depth, ZW>(depth_base + size_t(by + r) * width + size_t(bx), rm, full, ncols,
                                                   za + zdy * float(by - oy + r), zdx, fx, z0);
            }
            rms[h] = rm;
        }
        if (!(rms[0] | rms[1])) continue;
        // Per row: the barycentric weights, the colour, the coordinates.
        v8f P1[2], P2[2], COL[2][4], TC[2][2], DX[2][2] = {}, DY[2][2] = {};
        for (int h = 0; h < 2; ++h) {
            // Mipmaps need the quad's other row too (when it is computed).
            if (!rms[h] && !(Mip && rms[h ^ 1])) continue;
            const int r = r0 + h;
            const float fy = float(by - oy + r);
            // stage_bary: the barycentric weights (perspective-correct or linear).
            v8f p1, p2, inv = {};
            {
                const float sr = sa + sdy * fy, q1r = q1a + q1dy * fy, q2r = q2a + q2dy * fy;
                if (persp || (Mip && tex_proj)) inv = splat(1.0f) / (splat(sr) + splat(sdx) * fx);
                if (persp) {
                    p1 = (splat(q1r) + splat(q1dx) * fx) * inv;
                    p2 = (splat(q2r) + splat(q2dx) * fx) * inv;
                } else {
                    p1 = splat(q1r) + splat(q1dx) * fx;
                    p2 = splat(q2r) + splat(q2dx) * fx;
                }
            }
            P1[h] = p1;
            P2[h] = p2;
            // stage_color_flat / stage_color_smooth.
            for (int c = 0; c < 4; ++c) {
                if (!smooth) COL[h][c] = splat(cv0[c]);
                else if (p.affine) COL[h][c] = splat(cpl[c].a + cpl[c].dy * fy) + splat(cpl[c].dx) * fx;
                else COL[h][c] = (splat(cv0[c]) + p1 * cd1[c]) + p2 * cd2[c];
            }
            // stage_texture: s, t (and q), divided by q; derivatives for mipmaps.
            v8f* tc = TC[h];
            v8f* dx = DX[h];
            v8f* dy = DY[h];
            v8f dqx = {}, dqy = {};
            v8f dp1x = {}, dp1y = {}, dp2x = {}, dp2y = {};
            if constexpr (Mip) {
                if (tex_proj) {
                    dp1x = (splat(q1dx) - p1 * sdx) * inv;
                    dp1y = (splat(q1dy) - p1 * sdy) * inv;
                    dp2x = (splat(q2dx) - p2 * sdx) * inv;
                    dp2y = (splat(q2dy) - p2 * sdy) * inv;
                } else {
                    dp1x = splat(q1dx);
                    dp1y = splat(q1dy);
                    dp2x = splat(q2dx);
                    dp2y = splat(q2dy);
                }
            }
            for (int k = 0; k < 2; ++k) {
                tc[k] = (splat(tv0[k]) + p1 * td1[k]) + p2 * td2[k];
                if constexpr (Mip) {
                    dx[k] = td1[k] * dp1x + td2[k] * dp2x;
                    dy[k] = td1[k] * dp1y + td2[k] * dp2y;
                }
            }
            if (!q_one) {
                const v8f q = (splat(tv0[3]) + p1 * td1[3]) + p2 * td2[3];
                if constexpr (Mip) {
                    dqx = td1[3] * dp1x + td2[3] * dp2x;
                    dqy = td1[3] * dp1y + td2[3] * dp2y;
                }
                const v8f iq = splat(1.0f) / q;
                for (int k = 0; k < 2; ++k) {
                    const v8f u = tc[k] * iq;
                    if constexpr (Mip) {
                        dx[k] = (dx[k] - u * dqx) * iq;
                        dy[k] = (dy[k] - u * dqy) * iq;
                    }
                    tc[k] = u;
                }
            }
        }
        if constexpr (Mip) {
            // lod::quad_derivatives: d/dx = c(x0 + 1, y1) - c(x0, y1),
            // d/dy = c(x0, y1) - c(x0, y0) for all four pixels of each quad.
            // Both rows are computed (run_stages computes whole row pairs).
            for (int k = 0; k < 2; ++k) {
                const v8f up = TC[1][k], down = TC[0][k];
                const v8f a = __builtin_shufflevector(up, up, 0, 0, 2, 2, 4, 4, 6, 6);
                const v8f a1 = __builtin_shufflevector(up, up, 1, 1, 3, 3, 5, 5, 7, 7);
                const v8f d0 = __builtin_shufflevector(down, down, 0, 0, 2, 2, 4, 4, 6, 6);
                DX[0][k] = DX[1][k] = a1 - a;
                DY[0][k] = DY[1][k] = a - d0;
            }
        }
        for (int h = 0; h < 2; ++h) {
            const uint32_t rm = rms[h];
            if (!rm) continue;
            const v8f p1 = P1[h], p2 = P2[h];
            v8f* col = COL[h];
            const v8f* tc = TC[h];
            const v8f* dx = DX[h];
            const v8f* dy = DY[h];
            (void)dx, (void)dy;
            const size_t off = size_t(by + r0 + h) * width + size_t(bx);
            // The sample function.
            v8f tx[4];
            if constexpr (!Mip) {
                base_level_row<Kind == 2>(tc, lb, ax0, ay0, sh0, tx);
            } else {
                // sample_mip pass 1: rho^2 (lod::rho2_of; the w terms of a 2D
                // texture add 0 to squares, which changes nothing), lambda
                // (lod::lambda_of), the level(s).
                const v8f ux = dx[0] * lb.fw, vx = dx[1] * lb.fh;
                const v8f uy = dy[0] * lb.fw, vy = dy[1] * lb.fh;
                const v8f rho2 = vmax(ux * ux + vx * vx, uy * uy + vy * vy);  // rx2 > ry2 ? rx2 : ry2
                v8f lambda = splat(0.5f) * vlog2_approx(rho2) + lod_bias;
                lambda = vmin(vmax(lambda, splat(min_lod)), splat(max_lod));
                v8i lev[2];
                v8f fr;
                if constexpr (MipLin) {  // lod::levels_linear
                    const v8f l = vmin(vmax(lambda, splat(0.0f)), splat(64.0f));
                    const v8i top = (v8i)(l >= float(nlev));
                    const v8f fl = vfloor(l);
                    const v8i fli = __builtin_convertvector(fl, v8i);
                    lev[0] = top ? v8i{} + nlev : fli;
                    lev[1] = top ? v8i{} + nlev : fli + 1;
                    fr = top ? splat(0.0f) : l - fl;
                } else {  // lod::level_nearest: ceil(lambda + 1/2) - 1 in [0, nlev]
                    const v8f l = vmin(vmax(lambda, splat(-1.0f)), splat(64.0f)) + 0.5f;
                    v8i k = -__builtin_convertvector(vfloor(-l), v8i) - 1;
                    k = k < 0 ? v8i{} : k;
                    lev[0] = lev[1] = k > nlev ? v8i{} + nlev : k;
                    fr = splat(0.0f);
                }
                // Passes 2-4 for each level: addresses, texels, the filter inside the level.
                constexpr int NL = MipLin ? 2 : 1;
                v8f lv[2][4];
                for (int s = 0; s < NL; ++s) {
                    const v8f scale = (v8f)((127 - lev[s]) << 23);  // 2^-k
                    const v8f fw = vmax(splat(lb.fw) * scale, splat(1.0f));
                    const v8f fh = vmax(splat(lb.fh) * scale, splat(1.0f));
                    const v8i w = __builtin_convertvector(fw, v8i), h = __builtin_convertvector(fh, v8i);
                    const AxisV ax = axis_of(smp.fast_edge_s, w, fw), ay = axis_of(smp.fast_edge_t, h, fh);
                    if constexpr (!Lin) {
                        const v8i i = nearest_index(tc[0] * fw, ax);
                        const v8i j = nearest_index(tc[1] * fh, ay);
                        const v8i a = j * w + i;
                        v8u word;
                        for (int k = 0; k < 8; ++k) word[k] = lev_ptr[lev[s][k]][a[k]];
                        for (int c = 0; c < 4; ++c) lv[s][c] = chan8(word, c);
                        continue;
                    }
                    v8i i0, i1, j0, j1;
                    v8f al, be;
                    linear_index(tc[0] * fw, ax, i0, i1, al);
                    linear_index(tc[1] * fh, ay, j0, j1, be);
                    const v8i r0 = j0 * w, r1 = j1 * w;
                    const v8i a00 = r0 + i0, a10 = r0 + i1, a01 = r1 + i0, a11 = r1 + i1;
                    v8u t00, t10, t01, t11;
                    const int k0 = lev[s][0];
                    const bool one_level = bits8((v8i)(lev[s] == k0)) == 0xFFu;
                    if (!one_level || !span_fetch(lev_ptr[k0], w[0], w[0], i0, i1, j0, j1, t00, t10, t01, t11)) {
                        for (int k = 0; k < 8; ++k) {
                            const uint32_t* tp = lev_ptr[lev[s][k]];
                            t00[k] = tp[a00[k]];
                            t10[k] = tp[a10[k]];
                            t01[k] = tp[a01[k]];
                            t11[k] = tp[a11[k]];
                        }
                    }
                    bilinear8(t00, t10, t01, t11, weight8v(al), be, lv[s]);
                }
                // 3.8.8: (1 - frac(lambda)) tau1 + frac(lambda) tau2, then the scale
                // (LINEAR: 0 .. 255 * 256, NEAREST: the texel bytes).
                constexpr float kScale = Lin ? kTex1_65280 : kTex1_255;
                for (int c = 0; c < 4; ++c) {
                    if constexpr (MipLin) tx[c] = (lv[0][c] + fr * (lv[1][c] - lv[0][c])) * kScale;
                    else tx[c] = lv[0][c] * kScale;
                }
                if constexpr (Mixed) {
                    const v8i mag = (v8i)(lambda <= lod_c);
                    if (bits8(mag)) {
                        v8f tm[4];
                        base_level_row<!Lin>(tc, lb, ax0, ay0, sh0, tm);
                        for (int c = 0; c < 4; ++c) tx[c] = mag ? tm[c] : tx[c];
                    }
                }
            }
            apply_env(env, tx, col);
            if (fog) fog_row(col, (splat(fv0) + p1 * fd1) + p2 * fd2, fog_e, fog_sc, fog_c);
            uint32_t* crow = color_base + off;
            if (blend) blend_row(col, crow, full, ncols);
            store_row(crow, pack_row(col[0], col[1], col[2], col[3]), rm, full);
            passed |= uint64_t(rm) << (8 * (r0 + h));
        }
    }
    b.mask = passed;
    tally.passed += popcount64(passed);
}

// The entry of a textured key: the row code of the bound texture's kind, or
// the composed stages (another kind, the generic path).
template <int Depth, bool ZW, bool Deriv>
void fused_tex_entry(const Prim& p, const Target& t, FragBlock& b, raster::FragTally& tally) {
    using K = texture::Sampler::FastKind;
    const K kind = p.params->tex[0].sampler->fast_kind;
    if constexpr (!Deriv) {
        if (kind == K::Linear) return fused_tex<Depth, ZW, 2>(p, t, b, tally);
        if (kind == K::Nearest) return fused_tex<Depth, ZW, 1>(p, t, b, tally);
    } else if (!p.params->tex[0].sampler->fast_mixed) {
        if (kind == K::LinearMipLinear) return fused_tex<Depth, ZW, 3>(p, t, b, tally);
        if (kind == K::LinearMipNearest) return fused_tex<Depth, ZW, 4>(p, t, b, tally);
        if (kind == K::NearestMipNearest) return fused_tex<Depth, ZW, 5>(p, t, b, tally);
        if (kind == K::NearestMipLinear) return fused_tex<Depth, ZW, 6>(p, t, b, tally);
    } else {
        if (kind == K::NearestMipLinear) return fused_tex<Depth, ZW, 6, true>(p, t, b, tally);  // the GL defaults
        if (kind == K::NearestMipNearest) return fused_tex<Depth, ZW, 5, true>(p, t, b, tally);
        if (kind == K::LinearMipLinear) return fused_tex<Depth, ZW, 3, true>(p, t, b, tally);
        if (kind == K::LinearMipNearest) return fused_tex<Depth, ZW, 4, true>(p, t, b, tally);
    }
    const uint64_t before = tally.tested;
    run_stages(p, t, b, tally);
    tally.composed += tally.tested - before;
}

template <int D, bool ZW>
BlockFn fused_tex_deriv(bool deriv) {
    return deriv ? &fused_tex_entry<D, ZW, true> : &fused_tex_entry<D, ZW, false>;
}

// The fused textured function of a key (already checked: no stage outside the
// fused set), or null.
BlockFn fused_tex_for(const FragmentKey& k) {
    for (int u = 1; u < 4; ++u)
        if (k.tex[u].on) return nullptr;
    if (!k.tex[0].on || k.tex[0].target != uint8_t(texture::Target::T2D)) return nullptr;
    if (!env_ops(k.tex[0].env, k.tex[0].base).ok) return nullptr;
    const bool d = k.tex[0].derivatives;
    if (!k.depth) return fused_tex_deriv<0, false>(d);
    if (k.depth_func == CompareFunc::Less)
        return k.depth_write ? fused_tex_deriv<1, true>(d) : fused_tex_deriv<1, false>(d);
    if (k.depth_func == CompareFunc::Lequal)
        return k.depth_write ? fused_tex_deriv<2, true>(d) : fused_tex_deriv<2, false>(d);
    return nullptr;
}
