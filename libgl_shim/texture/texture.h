// Texture objects, images and the sampler snapshot (GL 1.5 section 3.8).
//
// Ownership (issue 10 point 6): a TextureObject is held by shared_ptr from the
// share group's TextureStore (name -> object) and from every texture unit
// binding it; deleting a name drops the store's reference and unbinds it in
// the calling context only (3.8.12), other contexts keep drawing with it.
// Images are immutable once published: a level is a shared_ptr<const Image>,
// re-specified by replacing the pointer and changed by glTexSubImage / glCopyTexSubImage
// by copy-on-write when anything else (a Sampler of queued work) still holds it.
// Each state change of an object (image, parameter) builds a new Sampler: the
// immutable snapshot the fragment stages read (images, resolved parameters,
// the sample function made for exactly that texture). Draw states hold the
// Sampler by shared_ptr, so queued primitives keep what they were drawn with.
#pragma once
#include <GL/gl.h>
#include <GL/glext.h>

#include <array>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

namespace glshim::texture {

constexpr int kMaxTextureUnits = 4;       // GL_MAX_TEXTURE_UNITS
constexpr int kMaxTextureLevels = 13;     // levels 0..12: 4096 = 2^12
constexpr int kMaxTextureSize = 4096;     // GL_MAX_TEXTURE_SIZE (1D, 2D; without the border)
constexpr int kMax3DTextureSize = 512;    // GL_MAX_3D_TEXTURE_SIZE
constexpr int kMaxCubeMapTextureSize = 4096;  // GL_MAX_CUBE_MAP_TEXTURE_SIZE
constexpr int kMax3DLevels = 10;          // 512 = 2^9
constexpr float kMaxTextureLodBias = 16.0f;   // GL_MAX_TEXTURE_LOD_BIAS

// The texture targets of a unit, in the order of priority 3.8.15 gives
// (cube map over 3D over 2D over 1D when several are enabled).
enum class Target : uint8_t { T1D = 0, T2D = 1, T3D = 2, Cube = 3 };
constexpr int kNumTargets = 4;
constexpr int kNumCubeFaces = 6;  // +X, -X, +Y, -Y, +Z, -Z (GL_TEXTURE_CUBE_MAP_POSITIVE_X + i)

// Table 3.15: the base internal formats (what the environment functions of
// table 3.22 / 3.23 see), plus depth textures (GL 1.4).
enum class BaseFormat : uint8_t { Alpha, Luminance, LuminanceAlpha, Intensity, RGB, RGBA, Depth };

// One image: a mipmap level of one face (3.8.1). Stored as converted at upload.
struct Image {
    int width = 0, height = 1, depth = 1;  // including the border (2 * border added)
    int border = 0;                        // 0 or 1
    // 1, 2 or 3: the dimensions the border applies to (a 1D image with a
    // border is width w + 2 by height 1; a 2D one (w + 2) x (h + 2) x 1).
    int dims = 2;
    GLint internal_format = 1;             // as the application gave it (glGetTexLevelParameter GL_TEXTURE_INTERNAL_FORMAT)
    BaseFormat base = BaseFormat::RGBA;
    // Resolution actually stored per component (GL_TEXTURE_RED_SIZE ...,
    // GL_TEXTURE_DEPTH_SIZE); 0 for absent components.
    uint8_t red_bits = 0, green_bits = 0, blue_bits = 0, alpha_bits = 0, luminance_bits = 0, intensity_bits = 0,
            depth_bits = 0;
    // Colour formats: one RGBA8 word per texel (bytes R,G,B,A in memory
    // order, the framebuffer's layout), expanded per table 3.15 conversion
    // (LUMINANCE L -> (L, L, L, 255), ALPHA A -> (0, 0, 0, A), INTENSITY I ->
    // (I, I, I, I), LUMINANCE_ALPHA -> (L, L, L, A), RGB -> (R, G, B, 255)),
    // after quantising to the component resolution the sized internal format
    // asks for. Index: (z * height + y) * width + x, border texels included
    // (texel (i, j, k) of the spec, i in [-border, w - border), is at x = i + border).
    std::vector<uint32_t> texels;
    // Depth formats: one float in [0,1] per texel, same indexing.
    std::vector<float> depth_texels;
    // Width, height, depth without the border (w_s, h_s, d_s of 3.8.1).
    int inner_width() const { return width - 2 * border; }
    int inner_height() const { return dims >= 2 ? height - 2 * border : height; }
    int inner_depth() const { return dims >= 3 ? depth - 2 * border : depth; }
};
using ImagePtr = std::shared_ptr<const Image>;

// Table 3.19 (GL 1.5 texture parameters), every one.
struct Params {
    GLenum min_filter = GL_NEAREST_MIPMAP_LINEAR;
    GLenum mag_filter = GL_LINEAR;
    GLenum wrap_s = GL_REPEAT, wrap_t = GL_REPEAT, wrap_r = GL_REPEAT;
    float border_color[4] = {0, 0, 0, 0};  // clamped to [0,1]
    float min_lod = -1000.0f, max_lod = 1000.0f;
    GLint base_level = 0, max_level = 1000;
    float lod_bias = 0.0f;                 // GL_TEXTURE_LOD_BIAS (object), added to the unit's bias
    float priority = 1.0f;                 // GL_TEXTURE_PRIORITY
    GLenum compare_mode = GL_NONE;         // GL_TEXTURE_COMPARE_MODE (1.4): GL_NONE or GL_COMPARE_R_TO_TEXTURE
    GLenum compare_func = GL_LEQUAL;       // GL_TEXTURE_COMPARE_FUNC
    GLenum depth_texture_mode = GL_LUMINANCE;  // GL_DEPTH_TEXTURE_MODE: LUMINANCE, INTENSITY or ALPHA
    bool generate_mipmap = false;          // GL_GENERATE_MIPMAP (1.4)
};

struct Sampler;

// A texture object (3.8.12). name 0: a context's default texture of its target.
struct TextureObject {
    GLuint name = 0;
    Target target = Target::T2D;
    bool target_fixed = false;  // false until first bound: then its target is fixed
    Params params;
    // levels[face][level]; 1D/2D/3D use face 0 only.
    std::array<std::array<ImagePtr, kMaxTextureLevels>, kNumCubeFaces> levels{};
    // The snapshot the fragment stages read; rebuilt by rebuild_sampler()
    // after any change of images or parameters (never null after creation).
    std::shared_ptr<const Sampler> sampler;
    uint64_t version = 0;  // incremented by every change (validation compares it)
};
using TexturePtr = std::shared_ptr<TextureObject>;

// The texture names and objects of a share group (contexts created with a
// share context share it, like display lists). Thread safe.
class TextureStore {
public:
    std::mutex mutex;
    std::unordered_map<GLuint, TexturePtr> objects;  // name -> object (nullptr: name generated, not yet bound)
    GLuint next_name = 1;
};

// ---------------------------------------------------------------- sampling
// The input of one sample call: the live lanes [l0, l1) of an 8x8 fragment
// block (mask bit l set: lane l is a live fragment; others may hold garbage
// and their outputs are ignored). Coordinates are after the division by q
// (cube maps: the direction vector (s, t, r) as interpolated, no division).
// Derivatives are of those coordinates per window pixel (for the level of
// detail of 3.8.8); null when the Sampler says needs_derivatives is false.
struct SampleInput {
    const float* s = nullptr;
    const float* t = nullptr;
    const float* r = nullptr;
    const float* dsdx = nullptr;
    const float* dsdy = nullptr;
    const float* dtdx = nullptr;
    const float* dtdy = nullptr;
    const float* drdx = nullptr;
    const float* drdy = nullptr;
    float unit_lod_bias = 0.0f;  // the texture unit's GL_TEXTURE_LOD_BIAS (glTexEnv GL_TEXTURE_FILTER_CONTROL)
    uint64_t mask = 0;
    int l0 = 0, l1 = 64;
    // The lanes are the pixels of an 8x8 block at even window coordinates
    // (lane 8r + k = pixel (bx + k, by + r)) and every lane of [l0, l1) holds
    // the coordinates of its pixel, inside the primitive or not: the level of
    // detail may then be taken per 2x2 quad from coordinate differences
    // (sample_lod.h, quad_derivatives). false for callers that sample
    // unrelated points: the given derivatives are used as they are.
    bool pixel_block = true;
};
// Writes the filtered texture value, RGBA in [0,1] expanded per table 3.15
// (see Image::texels; depth textures: the comparison result or the depth as
// GL_DEPTH_TEXTURE_MODE says) of each lane in [l0, l1), out[c][lane].
using SampleFn = void (*)(const Sampler& smp, const SampleInput& in, float out[4][64]);

// One image as the sample functions read it (resolved by make_sampler from
// Sampler::images; the pointers stay valid while the Sampler holds the image).
struct LevelView {
    const uint32_t* texels = nullptr;  // Image::texels.data() (colour formats)
    const float* depth = nullptr;      // Image::depth_texels.data() (depth formats)
    int w = 0, h = 1, d = 1;           // w_s, h_s, d_s: the size without the border
    int bx = 0, by = 0, bz = 0;        // border width in each dimension the target has (1D: by = bz = 0)
    int stride_y = 0, stride_z = 0;    // words per row, per slice (Image::width, width * height)
    float fw = 0, fh = 1, fd = 1;      // w, h, d as floats
    bool pow2 = true;                  // w, h, d all powers of two (GL 1.5 sizes always are)
};

// The immutable snapshot of one texture object, made for exactly its state.
struct Sampler {
    Target target = Target::T2D;
    bool complete = false;           // 3.8.10: an incomplete texture disables its unit (3.8.15)
    BaseFormat base = BaseFormat::RGBA;  // of the base level (env functions; Depth: see depth_texture_mode)
    BaseFormat env_base = BaseFormat::RGBA;  // what the environment sees: depth textures as their
                                             // GL_DEPTH_TEXTURE_MODE (Luminance, Intensity or Alpha)
    bool needs_derivatives = true;   // false when the level of detail cannot change the result
    SampleFn sample = nullptr;
    std::string name;                // GLSHIM_STATS: "2d rgba8 linear/linear repeat"
    Params params;                   // as set
    int base_level = 0, max_level = 0;  // the levels used: [base_level, q] (3.8.8, 3.8.10)
    // images[face][level] for levels base_level..max_level (others null).
    std::array<std::array<ImagePtr, kMaxTextureLevels>, kNumCubeFaces> images{};
    // For the sample functions (texture/sample_*.cpp): views[face][level] of
    // images (levels base_level..max_level), and the border colour as a
    // texel of this format (3.8.7: TEXTURE_BORDER_COLOR taken as table 3.15
    // says for the base format and expanded like a texel; colour on the 0..255
    // scale of a texel byte; depth textures: the depth in [0] in [0,1]).
    std::array<std::array<LevelView, kMaxTextureLevels>, kNumCubeFaces> views{};
    float border_texel[4] = {0, 0, 0, 0};
    // What choose_fast_2d (texture/sample_fast2d.cpp) picked, for the fused
    // textured fragment routines (fragment/fused_texture_impl.h), which inline
    // the same formulas for these kinds and run the composed stages otherwise.
    // None: the generic path. fast_edge_s/t: CLAMP_TO_EDGE (else REPEAT).
    enum class FastKind : uint8_t { None, Nearest, Linear, NearestMipNearest, LinearMipNearest, NearestMipLinear,
                                    LinearMipLinear };
    FastKind fast_kind = FastKind::None;
    // Mipmapped kinds: the magnification filter is not the filter inside a
    // level (e.g. NEAREST_MIPMAP_LINEAR / LINEAR); lambda <= c magnifies.
    bool fast_mixed = false;
    bool fast_edge_s = false, fast_edge_t = false;
};

// Builds the sampler of an object's current state (texture/sampler.cpp).
std::shared_ptr<const Sampler> make_sampler(const TextureObject& obj);

// Target index of a GL target enum (GL_TEXTURE_1D .. GL_TEXTURE_CUBE_MAP), or -1.
inline int target_index(GLenum target) {
    switch (target) {
        case GL_TEXTURE_1D: return 0;
        case GL_TEXTURE_2D: return 1;
        case GL_TEXTURE_3D: return 2;
        case GL_TEXTURE_CUBE_MAP: return 3;
        default: return -1;
    }
}

}  // namespace glshim::texture
