// The per-fragment operations of GL 1.5 chapter 4.1 as state: alpha test
// (4.1.4), stencil test (4.1.5), blending (4.1.7, with the GL 1.4 separate
// factors, equation and constant colour), logic op (4.1.8), glClearStencil
// (4.2.3); fog (3.10) and the polygon stipple (3.5.6), which act on fragments
// too. Each entry point validates its arguments as its reference page says,
// stores the value and marks the dirty bits of its group; the fragment
// pipeline (fragment/, state/validate.cpp) reads the state at validation.
#include <cmath>
#include <cstring>

#include "api/api_util.h"

namespace glshim::gl {
namespace {

// The fine-grained groups (state/validate.cpp: kInvalidates rebuilds the draw
// state, and only it, on each).
constexpr uint32_t kFragmentDirty = kDirtyFragment;
constexpr uint32_t kFogDirty = kDirtyFog;
constexpr uint32_t kPolygonDirty = kDirtyPolygon;

// 4.1.4 / 4.1.5: the eight comparison functions, GL_NEVER .. GL_ALWAYS.
bool valid_compare_func(GLenum f) { return f >= GL_NEVER && f <= GL_ALWAYS; }

// 4.1.5: the stencil operations (GL 1.4 adds INCR_WRAP and DECR_WRAP).
bool valid_stencil_op(GLenum op) {
    switch (op) {
        case GL_KEEP: case GL_ZERO: case GL_REPLACE: case GL_INCR: case GL_DECR: case GL_INVERT:
        case GL_INCR_WRAP: case GL_DECR_WRAP:
            return true;
        default: return false;
    }
}

// 4.1.7, table 4.1 (GL 1.4): the factors both the source and the destination
// accept (GL 1.4 allows SRC_COLOR / ONE_MINUS_SRC_COLOR as source and
// DST_COLOR / ONE_MINUS_DST_COLOR as destination factors, and the constant
// colour factors of the imaging subset).
bool valid_common_factor(GLenum f) {
    switch (f) {
        case GL_ZERO: case GL_ONE: case GL_SRC_COLOR: case GL_ONE_MINUS_SRC_COLOR: case GL_DST_COLOR:
        case GL_ONE_MINUS_DST_COLOR: case GL_SRC_ALPHA: case GL_ONE_MINUS_SRC_ALPHA: case GL_DST_ALPHA:
        case GL_ONE_MINUS_DST_ALPHA: case GL_CONSTANT_COLOR: case GL_ONE_MINUS_CONSTANT_COLOR:
        case GL_CONSTANT_ALPHA: case GL_ONE_MINUS_CONSTANT_ALPHA:
            return true;
        default: return false;
    }
}
// Table 4.1: SRC_ALPHA_SATURATE is a source factor only. (Debian's Mesa also
// accepts it as a destination factor, as GL 3.3 does; GL 1.x does not.)
bool valid_src_factor(GLenum f) { return valid_common_factor(f) || f == GL_SRC_ALPHA_SATURATE; }
bool valid_dst_factor(GLenum f) { return valid_common_factor(f); }

bool valid_blend_equation(GLenum e) {
    switch (e) {
        case GL_FUNC_ADD: case GL_FUNC_SUBTRACT: case GL_FUNC_REVERSE_SUBTRACT: case GL_MIN: case GL_MAX: return true;
        default: return false;
    }
}

// 3.10: one fog parameter given as floats (`v` holds 4 for GL_FOG_COLOR).
// `from_int`: the glFogi / glFogiv forms, whose colour components map like
// integer colours (table 2.9) before clamping. `vector`: a v form (only those
// accept GL_FOG_COLOR).
void set_fog(Context& ctx, GLenum pname, const double* v, bool vector, bool from_int) {
    FogState& fog = ctx.fog;
    switch (pname) {
        case GL_FOG_MODE: {
            const GLenum mode = GLenum(std::lround(v[0]));
            if (mode != GL_LINEAR && mode != GL_EXP && mode != GL_EXP2) {
                ctx.set_error(GL_INVALID_ENUM);
                return;
            }
            fog.mode = mode;
            break;
        }
        case GL_FOG_DENSITY:
            if (v[0] < 0.0) {
                ctx.set_error(GL_INVALID_VALUE);  // 3.10: a negative density
                return;
            }
            fog.density = float(v[0]);
            break;
        case GL_FOG_START: fog.start = float(v[0]); break;
        case GL_FOG_END: fog.end = float(v[0]); break;
        case GL_FOG_INDEX: fog.index = float(v[0]); break;
        case GL_FOG_COLOR: {
            if (!vector) {
                ctx.set_error(GL_INVALID_ENUM);  // glFogf / glFogi: not an accepted pname
                return;
            }
            glm::vec4 c;
            for (int i = 0; i < 4; ++i) {
                // Table 2.9: an integer c maps to (2c + 1) / (2^32 - 1).
                const double f = from_int ? (2.0 * v[i] + 1.0) / 4294967295.0 : v[i];
                c[i] = clampf01(float(f));  // 3.10: clamped to [0, 1] when specified
            }
            fog.color = c;
            break;
        }
        case GL_FOG_COORDINATE_SOURCE: {
            const GLenum src = GLenum(std::lround(v[0]));
            if (src != GL_FOG_COORDINATE && src != GL_FRAGMENT_DEPTH) {
                ctx.set_error(GL_INVALID_ENUM);
                return;
            }
            fog.coord_src = src;
            break;
        }
        default: ctx.set_error(GL_INVALID_ENUM); return;
    }
    ctx.dirty |= kFogDirty;
}

}  // namespace

// ---------------------------------------------------------------- 4.1.4 alpha test

void GLAPIENTRY glAlphaFunc(GLenum func, GLclampf ref) {
    GLSHIM_OUTSIDE_BEGIN_END()
    if (!valid_compare_func(func)) {
        ctx->set_error(GL_INVALID_ENUM);
        return;
    }
    ctx->frag.alpha_func = func;
    ctx->frag.alpha_ref = clampf01(ref);  // 4.1.4: clamped to [0, 1]
    ctx->dirty |= kFragmentDirty;
}

// ---------------------------------------------------------------- 4.1.5 stencil test

void GLAPIENTRY glStencilFunc(GLenum func, GLint ref, GLuint mask) {
    GLSHIM_OUTSIDE_BEGIN_END()
    if (!valid_compare_func(func)) {
        ctx->set_error(GL_INVALID_ENUM);
        return;
    }
    // 4.1.5: ref is clamped to [0, 2^s - 1] where it is used (and when it is
    // queried, api/get.cpp); it is kept as given, so a later change of the
    // drawable's stencil depth does not lose it.
    ctx->frag.stencil_func = func;
    ctx->frag.stencil_ref = ref;
    ctx->frag.stencil_value_mask = mask;
    ctx->dirty |= kFragmentDirty;
}

void GLAPIENTRY glStencilOp(GLenum fail, GLenum zfail, GLenum zpass) {
    GLSHIM_OUTSIDE_BEGIN_END()
    if (!valid_stencil_op(fail) || !valid_stencil_op(zfail) || !valid_stencil_op(zpass)) {
        ctx->set_error(GL_INVALID_ENUM);
        return;
    }
    ctx->frag.stencil_fail = fail;
    ctx->frag.stencil_depth_fail = zfail;
    ctx->frag.stencil_depth_pass = zpass;
    ctx->dirty |= kFragmentDirty;
}

// 4.2.2: the bits of the stencil buffer that are written.
void GLAPIENTRY glStencilMask(GLuint mask) {
    GLSHIM_OUTSIDE_BEGIN_END()
    ctx->frag.stencil_writemask = mask;
    ctx->dirty |= kFragmentDirty;
}

// 4.2.3: the stencil clear value, masked to the stencil buffer's bits at glClear.
void GLAPIENTRY glClearStencil(GLint s) {
    GLSHIM_OUTSIDE_BEGIN_END()
    ctx->frag.clear_stencil = s;
}

// ---------------------------------------------------------------- 4.1.7 blending

void GLAPIENTRY glBlendFunc(GLenum sfactor, GLenum dfactor) {
    GLSHIM_OUTSIDE_BEGIN_END()
    if (!valid_src_factor(sfactor) || !valid_dst_factor(dfactor)) {
        ctx->set_error(GL_INVALID_ENUM);
        return;
    }
    // GL 1.4: glBlendFunc sets the RGB and the alpha factors alike.
    ctx->frag.blend_src_rgb = ctx->frag.blend_src_alpha = sfactor;
    ctx->frag.blend_dst_rgb = ctx->frag.blend_dst_alpha = dfactor;
    ctx->dirty |= kFragmentDirty;
}

void GLAPIENTRY glBlendFuncSeparate(GLenum sfactorRGB, GLenum dfactorRGB, GLenum sfactorAlpha,
                                    GLenum dfactorAlpha) {
    GLSHIM_OUTSIDE_BEGIN_END()
    if (!valid_src_factor(sfactorRGB) || !valid_dst_factor(dfactorRGB) || !valid_src_factor(sfactorAlpha) ||
        !valid_dst_factor(dfactorAlpha)) {
        ctx->set_error(GL_INVALID_ENUM);
        return;
    }
    ctx->frag.blend_src_rgb = sfactorRGB;
    ctx->frag.blend_dst_rgb = dfactorRGB;
    ctx->frag.blend_src_alpha = sfactorAlpha;
    ctx->frag.blend_dst_alpha = dfactorAlpha;
    ctx->dirty |= kFragmentDirty;
}

void GLAPIENTRY glBlendEquation(GLenum mode) {
    GLSHIM_OUTSIDE_BEGIN_END()
    if (!valid_blend_equation(mode)) {
        ctx->set_error(GL_INVALID_ENUM);
        return;
    }
    ctx->frag.blend_equation = mode;
    ctx->dirty |= kFragmentDirty;
}

void GLAPIENTRY glBlendColor(GLclampf red, GLclampf green, GLclampf blue, GLclampf alpha) {
    GLSHIM_OUTSIDE_BEGIN_END()
    // 4.1.7: the constant colour is clamped to [0, 1] when specified.
    ctx->frag.blend_color = glm::vec4(clampf01(red), clampf01(green), clampf01(blue), clampf01(alpha));
    ctx->dirty |= kFragmentDirty;
}

// ---------------------------------------------------------------- 4.1.8 logic op

void GLAPIENTRY glLogicOp(GLenum opcode) {
    GLSHIM_OUTSIDE_BEGIN_END()
    if (opcode < GL_CLEAR || opcode > GL_SET) {  // table 4.2: the 16 operations, GL_CLEAR .. GL_SET
        ctx->set_error(GL_INVALID_ENUM);
        return;
    }
    ctx->frag.logic_op = opcode;
    ctx->dirty |= kFragmentDirty;
}

// ---------------------------------------------------------------- 3.10 fog

void GLAPIENTRY glFogf(GLenum pname, GLfloat param) {
    GLSHIM_OUTSIDE_BEGIN_END()
    const double v[4] = {param, 0, 0, 0};
    set_fog(*ctx, pname, v, false, false);
}

void GLAPIENTRY glFogi(GLenum pname, GLint param) {
    GLSHIM_OUTSIDE_BEGIN_END()
    const double v[4] = {double(param), 0, 0, 0};
    set_fog(*ctx, pname, v, false, true);
}

void GLAPIENTRY glFogfv(GLenum pname, const GLfloat* params) {
    GLSHIM_OUTSIDE_BEGIN_END()
    if (!params) return;
    double v[4] = {params[0], 0, 0, 0};
    if (pname == GL_FOG_COLOR)
        for (int i = 1; i < 4; ++i) v[i] = params[i];
    set_fog(*ctx, pname, v, true, false);
}

void GLAPIENTRY glFogiv(GLenum pname, const GLint* params) {
    GLSHIM_OUTSIDE_BEGIN_END()
    if (!params) return;
    double v[4] = {double(params[0]), 0, 0, 0};
    if (pname == GL_FOG_COLOR)
        for (int i = 1; i < 4; ++i) v[i] = double(params[i]);
    set_fog(*ctx, pname, v, true, true);
}

// ---------------------------------------------------------------- 3.5.6 polygon stipple

namespace {

// The start of a 32 x 32 bitmap in client memory laid out by a pixel-storage
// state (3.6.4 with type GL_BITMAP: rows of ceil(l / 8k) * k bytes, l the row
// length or 32; skip_rows whole rows and skip_pixels bits skipped; within a
// byte the first bit is the most significant one unless lsb_first).
struct StippleLayout {
    size_t row_bytes;
    size_t skip_rows;
    size_t skip_pixels;
    bool lsb_first;
};

StippleLayout stipple_layout(GLint alignment, GLint row_length, GLint skip_pixels, GLint skip_rows, bool lsb_first) {
    const size_t a = size_t(alignment > 0 ? alignment : 1);
    const size_t l = size_t(row_length > 0 ? row_length : 32);
    return {a * ((l + 8 * a - 1) / (8 * a)), size_t(skip_rows > 0 ? skip_rows : 0),
            size_t(skip_pixels > 0 ? skip_pixels : 0), lsb_first};
}

// Byte and bit (as a mask) of bitmap pixel x of row r.
inline void stipple_bit(const StippleLayout& L, int r, int x, size_t& byte, uint8_t& mask) {
    const size_t bit = L.skip_pixels + size_t(x);
    byte = (L.skip_rows + size_t(r)) * L.row_bytes + bit / 8;
    mask = uint8_t(L.lsb_first ? (1u << (bit % 8)) : (0x80u >> (bit % 8)));
}

}  // namespace

// 3.5.6: the pattern is unpacked like a 32 x 32 glBitmap image (3.6.4, the
// unpack pixel-storage state); its first row is the bottom one.
void GLAPIENTRY glPolygonStipple(const GLubyte* mask) {
    GLSHIM_OUTSIDE_BEGIN_END()
    if (!mask) return;
    const PixelStoreState& ps = ctx->pixel;
    const StippleLayout L = stipple_layout(ps.unpack_alignment, ps.unpack_row_length, ps.unpack_skip_pixels,
                                           ps.unpack_skip_rows, ps.unpack_lsb_first);
    for (int r = 0; r < 32; ++r) {
        uint32_t row = 0;
        for (int x = 0; x < 32; ++x) {
            size_t byte;
            uint8_t m;
            stipple_bit(L, r, x, byte, m);
            if (mask[byte] & m) row |= 1u << x;  // bit k: the pixels with x_w mod 32 == k
        }
        ctx->rast.polygon_stipple_pattern[r] = row;
    }
    ctx->dirty |= kPolygonDirty;
}

// 6.1.5: the pattern is packed as glReadPixels packs a 32 x 32 GL_BITMAP
// image (4.3.2, the pack pixel-storage state). Bits outside the 32 x 32
// pattern are left as they are.
void GLAPIENTRY glGetPolygonStipple(GLubyte* mask) {
    GLSHIM_OUTSIDE_BEGIN_END()
    if (!mask) return;
    const PixelStoreState& ps = ctx->pixel;
    const StippleLayout L = stipple_layout(ps.pack_alignment, ps.pack_row_length, ps.pack_skip_pixels,
                                           ps.pack_skip_rows, ps.pack_lsb_first);
    for (int r = 0; r < 32; ++r) {
        const uint32_t row = ctx->rast.polygon_stipple_pattern[r];
        for (int x = 0; x < 32; ++x) {
            size_t byte;
            uint8_t m;
            stipple_bit(L, r, x, byte, m);
            if (row & (1u << x))
                mask[byte] = uint8_t(mask[byte] | m);
            else
                mask[byte] = uint8_t(mask[byte] & ~m);
        }
    }
}

}  // namespace glshim::gl
