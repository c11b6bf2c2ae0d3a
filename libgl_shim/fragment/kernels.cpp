// Fragment kernels: one template, instantiated per KernelKey (see kernels.h).
//
// All per-lane arithmetic is written as plain loops over eight lanes of
// local arrays; the compiler vectorises them, and the vector code computes
// exactly the IEEE operations of the scalar code, so every path gives the
// same bytes whichever instructions it runs on.
#include "fragment/kernels.h"

#include <array>
#include <utility>

#include "fragment/fragment_ops.h"
#include "fragment/lanes.h"

namespace glshim::fragment {

using raster::DepthFunc;
using raster::FragTally;
using raster::Prim;
using raster::Target;

namespace {

// Row bases of the barycentric planes (3.5.1, equation 3.4: p_k = q_k / s).
struct BaryRow {
    float sb, sdx, ab, adx, bb, bdx;
    BaryRow(const Prim& p, float fy)
        : sb(p.s.a + p.s.dy * fy), sdx(p.s.dx), ab(p.q1.a + p.q1.dy * fy), adx(p.q1.dx),
          bb(p.q2.a + p.q2.dy * fy), bdx(p.q2.dx) {}
    void at(float fx, float& p1, float& p2) const {
        const float inv = 1.0f / (sb + sdx * fx);
        p1 = (ab + adx * fx) * inv;
        p2 = (bb + bdx * fx) * inv;
    }
};

// Gouraud colour of one lane (2.14.7 / 3.5.1), var[0..3] interpolated.
inline uint32_t smooth_color(const Prim& p, const BaryRow& b, float fx) {
    float p1, p2;
    b.at(fx, p1, p2);
    const int n = p.nvar;
    int32_t c[4];
    for (int ch = 0; ch < 4; ++ch)
        c[ch] = color_to_unorm8((p.var[ch] + p1 * p.var[n + ch]) + p2 * p.var[2 * n + ch]);
    return pack_rgba(c[0], c[1], c[2], c[3]);
}

// Per-fragment shading (GL_PHONG_WIN): every varying interpolated, the colour
// from DrawState::shade.
inline uint32_t shader_color(const Prim& p, const BaryRow& b, float fx) {
    float p1, p2;
    b.at(fx, p1, p2);
    const int n = p.nvar;
    float var[raster::kMaxVaryings];
    for (int i = 0; i < n; ++i) var[i] = (p.var[i] + p1 * p.var[n + i]) + p2 * p.var[2 * n + i];
    float rgba[4] = {var[0], var[1], var[2], var[3]};
    return pack_rgba(rgba);
}

template <DepthPath DP>
inline bool depth_ok(const Prim& p, uint32_t incoming, uint32_t stored) {
    if constexpr (DP == DepthPath::Less) return depth_passes<DepthFunc::Less>(incoming, stored & kDepthMax);
    else if constexpr (DP == DepthPath::Lequal) return depth_passes<DepthFunc::Lequal>(incoming, stored & kDepthMax);
    else if constexpr (DP == DepthPath::Always) return true;
    else return depth_passes(p.state->depth_func, incoming, stored);
}

// One row of up to eight fragments, lane by lane (the lanes in m only).
// Returns the lanes that passed.
template <DepthPath DP, bool ZW, ColorPath CP, ShadePath SP>
uint32_t row_scalar(const Prim& p, const Target& t, const float* fx, float fy, size_t off, uint32_t m) {
    uint32_t pass = m;
    if constexpr (DP != DepthPath::Off) {
        // 4.1.6: depth buffer test against the interpolated window z.
        uint32_t* zrow = t.depth + off;
        const float zb = p.z.a + p.z.dy * fy, zdx = p.z.dx;
        for (uint32_t l = m; l; l &= l - 1) {
            const int k = __builtin_ctz(l);
            const uint32_t zi = uint32_t(depth_to_unorm24(zb + zdx * fx[k]));
            if (!depth_ok<DP>(p, zi, zrow[k])) {
                pass &= ~(1u << k);
            } else if constexpr (ZW) {
                zrow[k] = zi;
            }
        }
    }
    if constexpr (CP != ColorPath::None) {
        if (!pass) return pass;
        uint32_t* crow = t.color + off;
        [[maybe_unused]] const BaryRow b(p, fy);
        for (uint32_t l = pass; l; l &= l - 1) {
            const int k = __builtin_ctz(l);
            uint32_t c;
            if constexpr (SP == ShadePath::Flat) c = p.flat_rgba;
            else if constexpr (SP == ShadePath::Smooth) c = smooth_color(p, b, fx[k]);
            else c = shader_color(p, b, fx[k]);
            if constexpr (CP == ColorPath::All) crow[k] = c;
            else crow[k] = (crow[k] & ~p.color_write_mask) | (c & p.color_write_mask);
        }
    }
    return pass;
}

#if GLSHIM_FRAGMENT_SSE2
// The same row, eight lanes at once; needs all eight pixels inside the
// framebuffer (the untouched lanes are written back unchanged: they belong to
// the same tile, so to this thread).
template <DepthPath DP, bool ZW, ColorPath CP, ShadePath SP>
uint32_t row_sse2(const Prim& p, const Target& t, const float* fx, float fy, size_t off, uint32_t m) {
    const __m128 x0 = _mm_load_ps(fx), x1 = _mm_load_ps(fx + 4);
    uint32_t pass = m;
    if constexpr (DP != DepthPath::Off) {
        uint32_t* zrow = t.depth + off;
        const __m128 zb = _mm_set1_ps(p.z.a + p.z.dy * fy), zdx = _mm_set1_ps(p.z.dx);
        const __m128i z0 = depth_to_unorm24_4(_mm_add_ps(zb, _mm_mul_ps(zdx, x0)));
        const __m128i z1 = depth_to_unorm24_4(_mm_add_ps(zb, _mm_mul_ps(zdx, x1)));
        const __m128i s0 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(zrow));
        const __m128i s1 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(zrow + 4));
        if constexpr (DP != DepthPath::Always) {
            const __m128i dm = _mm_set1_epi32(int(kDepthMax));
            const __m128i d0 = _mm_and_si128(s0, dm), d1 = _mm_and_si128(s1, dm);
            __m128i c0, c1;
            bool invert = false;
            DepthFunc f = DP == DepthPath::Less ? DepthFunc::Less
                          : DP == DepthPath::Lequal ? DepthFunc::Lequal : p.state->depth_func;
            switch (f) {
            case DepthFunc::Less: c0 = _mm_cmplt_epi32(z0, d0); c1 = _mm_cmplt_epi32(z1, d1); break;
            case DepthFunc::Lequal: c0 = _mm_cmpgt_epi32(z0, d0); c1 = _mm_cmpgt_epi32(z1, d1); invert = true; break;
            case DepthFunc::Equal: c0 = _mm_cmpeq_epi32(z0, d0); c1 = _mm_cmpeq_epi32(z1, d1); break;
            case DepthFunc::Notequal: c0 = _mm_cmpeq_epi32(z0, d0); c1 = _mm_cmpeq_epi32(z1, d1); invert = true; break;
            case DepthFunc::Greater: c0 = _mm_cmpgt_epi32(z0, d0); c1 = _mm_cmpgt_epi32(z1, d1); break;
            case DepthFunc::Gequal: c0 = _mm_cmplt_epi32(z0, d0); c1 = _mm_cmplt_epi32(z1, d1); invert = true; break;
            case DepthFunc::Never: c0 = c1 = _mm_setzero_si128(); break;
            default: c0 = c1 = _mm_set1_epi32(-1); break;
            }
            uint32_t pm = movemask_4(c0) | (movemask_4(c1) << 4);
            if (invert) pm = ~pm & 0xFFu;
            pass &= pm;
        }
        if constexpr (ZW) {
            if (pass) {
                _mm_storeu_si128(reinterpret_cast<__m128i*>(zrow), select_4(lane_mask_4(pass), z0, s0));
                _mm_storeu_si128(reinterpret_cast<__m128i*>(zrow + 4), select_4(lane_mask_4(pass >> 4), z1, s1));
            }
        }
    }
    if constexpr (CP != ColorPath::None) {
        if (!pass) return pass;
        __m128i c0, c1;
        if constexpr (SP == ShadePath::Flat) {
            c0 = c1 = _mm_set1_epi32(int(p.flat_rgba));
        } else {
            const BaryRow b(p, fy);
            const __m128 one = _mm_set1_ps(1.0f);
            __m128 p1[2], p2[2];
            const __m128 xs[2] = {x0, x1};
            for (int h = 0; h < 2; ++h) {
                const __m128 inv = _mm_div_ps(one, _mm_add_ps(_mm_set1_ps(b.sb), _mm_mul_ps(_mm_set1_ps(b.sdx), xs[h])));
                p1[h] = _mm_mul_ps(_mm_add_ps(_mm_set1_ps(b.ab), _mm_mul_ps(_mm_set1_ps(b.adx), xs[h])), inv);
                p2[h] = _mm_mul_ps(_mm_add_ps(_mm_set1_ps(b.bb), _mm_mul_ps(_mm_set1_ps(b.bdx), xs[h])), inv);
            }
            const int n = p.nvar;
            __m128i ch[2][4];
            for (int c = 0; c < 4; ++c) {
                const __m128 v0 = _mm_set1_ps(p.var[c]), d1 = _mm_set1_ps(p.var[n + c]), d2 = _mm_set1_ps(p.var[2 * n + c]);
                for (int h = 0; h < 2; ++h)
                    ch[h][c] = color_to_unorm8_4(_mm_add_ps(_mm_add_ps(v0, _mm_mul_ps(p1[h], d1)), _mm_mul_ps(p2[h], d2)));
            }
            c0 = pack_rgba_4(ch[0][0], ch[0][1], ch[0][2], ch[0][3]);
            c1 = pack_rgba_4(ch[1][0], ch[1][1], ch[1][2], ch[1][3]);
        }
        __m128i* crow = reinterpret_cast<__m128i*>(t.color + off);
        if (CP == ColorPath::All && pass == 0xFFu) {
            _mm_storeu_si128(crow, c0);
            _mm_storeu_si128(crow + 1, c1);
        } else {
            const __m128i o0 = _mm_loadu_si128(crow), o1 = _mm_loadu_si128(crow + 1);
            if constexpr (CP == ColorPath::Partial) {
                const __m128i wm = _mm_set1_epi32(int(p.color_write_mask));
                c0 = select_4(wm, c0, o0);
                c1 = select_4(wm, c1, o1);
            }
            _mm_storeu_si128(crow, select_4(lane_mask_4(pass), c0, o0));
            _mm_storeu_si128(crow + 1, select_4(lane_mask_4(pass >> 4), c1, o1));
        }
    }
    return pass;
}
#endif

template <DepthPath DP, bool ZW, ColorPath CP, ShadePath SP>
void shade_block(const Prim& p, const Target& t, FragBlock& blk, FragTally& tally) {
    const int bx = blk.bx, by = blk.by;
    uint64_t mask = blk.mask;
    alignas(16) float fx[8];
    const int dx0 = bx - p.ox;
    for (int k = 0; k < 8; ++k) fx[k] = float(dx0 + k);
    [[maybe_unused]] const bool full_width = t.width - bx >= 8;
    uint64_t tested = 0, passed = 0;
    for (int r = 0; r < 8; ++r, mask >>= 8) {
        const uint32_t m = uint32_t(mask & 0xFFu);
        if (!m) continue;
        const int y = by + r;
        const float fy = float(y - p.oy);
        const size_t off = size_t(y) * size_t(t.width) + size_t(bx);
        const int nm = bit_count8(m);
        tested += uint64_t(nm);
        uint32_t pass;
#if GLSHIM_FRAGMENT_SSE2
        if (SP != ShadePath::Shader && full_width && nm > 2)
            pass = row_sse2<DP, ZW, CP, SP>(p, t, fx, fy, off, m);
        else
#endif
            pass = row_scalar<DP, ZW, CP, SP>(p, t, fx, fy, off, m);
        passed += uint64_t(bit_count8(pass));
    }
    tally.tested += tested;
    tally.passed += passed;
}

constexpr KernelKey key_of_index(int i) {
    KernelKey k;
    k.shade = ShadePath(i % kNumShadePaths);
    i /= kNumShadePaths;
    k.color = ColorPath(i % kNumColorPaths);
    i /= kNumColorPaths;
    k.depth_write = (i % 2) != 0;
    i /= 2;
    k.depth = DepthPath(i);
    return k;
}

template <int I>
constexpr BlockFn make_kernel() {
    constexpr KernelKey k = key_of_index(I);
    // Canonical forms: a key that kernel_key() never produces maps to the
    // instantiation of its canonical twin, so the table holds no duplicate code.
    constexpr bool zw = k.depth_write && k.depth != DepthPath::Off;
    constexpr ShadePath sp = k.color == ColorPath::None ? ShadePath::Flat : k.shade;
    return &shade_block<k.depth, zw, k.color, sp>;
}

template <int... I>
constexpr std::array<BlockFn, sizeof...(I)> make_table(std::integer_sequence<int, I...>) {
    return {make_kernel<I>()...};
}

constexpr std::array<BlockFn, kNumKernels> kKernels =
    make_table(std::make_integer_sequence<int, kNumKernels>{});

}  // namespace

KernelKey kernel_key(const raster::DrawState& s) {
    KernelKey k;
    // 4.1.6: with the depth test disabled the depth buffer is neither tested
    // nor updated.
    if (s.depth_test) {
        switch (s.depth_func) {
        case DepthFunc::Less: k.depth = DepthPath::Less; break;
        case DepthFunc::Lequal: k.depth = DepthPath::Lequal; break;
        case DepthFunc::Always: k.depth = DepthPath::Always; break;
        default: k.depth = DepthPath::Generic; break;
        }
        k.depth_write = s.depth_write;
        if (k.depth == DepthPath::Always && !k.depth_write) k.depth = DepthPath::Off;
    }
    const uint8_t cm = s.color_mask & 0xFu;
    k.color = cm == 0xFu ? ColorPath::All : cm == 0 ? ColorPath::None : ColorPath::Partial;
    if (k.color == ColorPath::None) k.shade = ShadePath::Flat;
    else if (s.shade || s.color_sum) k.shade = ShadePath::Shader;
    else k.shade = s.flat ? ShadePath::Flat : ShadePath::Smooth;
    return k;
}

int kernel_index(const KernelKey& k) {
    int i = int(k.depth);
    i = i * 2 + (k.depth_write ? 1 : 0);
    i = i * kNumColorPaths + int(k.color);
    i = i * kNumShadePaths + int(k.shade);
    return i;
}

BlockFn kernel_function(int index) {
    return index >= 0 && index < kNumKernels ? kKernels[size_t(index)] : kKernels[0];
}

std::string kernel_name(int index) {
    const KernelKey k = key_of_index(index);
    static const char* const depth[] = {"off", "less", "lequal", "always", "generic"};
    static const char* const color[] = {"all", "partial", "none"};
    static const char* const shade[] = {"flat", "smooth", "shader"};
    std::string s = "depth=";
    s += depth[int(k.depth)];
    if (k.depth != DepthPath::Off && k.depth_write) s += "+write";
    s += " color=";
    s += color[int(k.color)];
    if (k.color != ColorPath::None) {
        s += ' ';
        s += shade[int(k.shade)];
    }
    return s;
}

}  // namespace glshim::fragment
