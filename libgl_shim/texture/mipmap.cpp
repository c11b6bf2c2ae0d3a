// GL 1.4 3.8.8: automatic mipmap generation by box filtering. Each texel of
// level i + 1 is the rounded mean of the 2 x 2 (x 2) texels of level i it
// covers (fewer where a dimension is already 1); border texels (border 1)
// are the mean of the parent's border texels on the same side, so a
// border-less image never reads one.
#include "texture/mipmap.h"

#include <array>
#include <memory>

#include "texture/formats.h"

namespace glshim::texture {

namespace {

// The parent positions (full coordinates, border included) that child
// position c of a dimension covers: 1 or 2 of them.
struct Taps {
    int p[2];
    int n;
};
Taps taps(int c, int child_full, int parent_inner, int border, bool bordered) {
    const int b = bordered ? border : 0;
    Taps t{{0, 0}, 1};
    if (b && c == 0) return t;  // the low border texel
    if (b && c == child_full - 1) {
        t.p[0] = parent_inner + 2 * b - 1;  // the high border texel
        return t;
    }
    const int i = c - b;
    if (parent_inner == 1) {
        t.p[0] = b;
        return t;
    }
    t.p[0] = 2 * i + b;
    t.p[1] = 2 * i + 1 + b;
    t.n = 2;
    return t;
}

// The parent's format and layout without its texels (copying the whole
// Image would allocate the parent's texels only to drop them, and the
// child's vector would keep the parent's capacity: a 4096^2 chain then
// holds 85 MB instead of 21 MB).
std::shared_ptr<Image> empty_like(const Image& parent) {
    auto child = std::make_shared<Image>();
    child->width = parent.width;
    child->height = parent.height;
    child->depth = parent.depth;
    child->border = parent.border;
    child->dims = parent.dims;
    child->internal_format = parent.internal_format;
    child->base = parent.base;
    child->red_bits = parent.red_bits;
    child->green_bits = parent.green_bits;
    child->blue_bits = parent.blue_bits;
    child->alpha_bits = parent.alpha_bits;
    child->luminance_bits = parent.luminance_bits;
    child->intensity_bits = parent.intensity_bits;
    child->depth_bits = parent.depth_bits;
    return child;
}

std::shared_ptr<Image> reduce(const Image& parent, const FormatInfo& f) {
    auto child = empty_like(parent);
    const int b = parent.border, dims = parent.dims;
    const int pw = parent.inner_width(), ph = parent.inner_height(), pd = parent.inner_depth();
    const int cw = pw > 1 ? pw / 2 : 1, ch = ph > 1 ? ph / 2 : 1, cd = pd > 1 ? pd / 2 : 1;
    child->width = cw + 2 * b;
    child->height = dims >= 2 ? ch + 2 * b : 1;
    child->depth = dims >= 3 ? cd + 2 * b : 1;
    const size_t n = size_t(child->width) * size_t(child->height) * size_t(child->depth);
    const bool depth = parent.base == BaseFormat::Depth;
    if (depth)
        child->depth_texels.assign(n, 0.0f);
    else
        child->texels.assign(n, 0u);
    for (int z = 0; z < child->depth; ++z) {
        const Taps tz = dims >= 3 ? taps(z, child->depth, pd, b, true) : Taps{{0, 0}, 1};
        for (int y = 0; y < child->height; ++y) {
            const Taps ty = dims >= 2 ? taps(y, child->height, ph, b, true) : Taps{{0, 0}, 1};
            for (int x = 0; x < child->width; ++x) {
                const Taps tx = taps(x, child->width, pw, b, true);
                const size_t out = (size_t(z) * size_t(child->height) + size_t(y)) * size_t(child->width) + size_t(x);
                uint32_t sum[4] = {0, 0, 0, 0};
                double dsum = 0.0;
                int count = 0;
                for (int k = 0; k < tz.n; ++k)
                    for (int j = 0; j < ty.n; ++j)
                        for (int i = 0; i < tx.n; ++i) {
                            const size_t in = (size_t(tz.p[k]) * size_t(parent.height) + size_t(ty.p[j])) *
                                                  size_t(parent.width) +
                                              size_t(tx.p[i]);
                            if (depth) {
                                dsum += double(parent.depth_texels[in]);
                            } else {
                                const uint32_t w = parent.texels[in];
                                for (int c = 0; c < 4; ++c) sum[c] += (w >> (8 * c)) & 0xFFu;
                            }
                            ++count;
                        }
                if (depth) {
                    const float v = float(dsum / double(count));
                    depth_to_texels(f, &v, 1, &child->depth_texels[out]);
                } else {
                    uint32_t w = 0;
                    for (int c = 0; c < 4; ++c) w |= ((sum[c] + uint32_t(count / 2)) / uint32_t(count)) << (8 * c);
                    child->texels[out] = quantise_texel(f, w);
                }
            }
        }
    }
    return child;
}

}  // namespace

void generate_mipmaps(TextureObject& obj, int face) {
    auto& levels = obj.levels[size_t(face)];
    const int base = obj.params.base_level;
    if (base < 0 || base >= kMaxTextureLevels || !levels[size_t(base)]) return;
    const FormatInfo f = format_of(*levels[size_t(base)]);
    // Build every new level first: an allocation failure leaves obj as it was.
    std::array<ImagePtr, kMaxTextureLevels> made{};
    ImagePtr cur = levels[size_t(base)];
    int last = base;
    for (int l = base + 1; l < kMaxTextureLevels && l <= obj.params.max_level; ++l) {
        const Image& p = *cur;
        if (p.inner_width() <= 1 && p.inner_height() <= 1 && p.inner_depth() <= 1) break;
        if (p.inner_width() <= 0 || p.inner_height() <= 0 || p.inner_depth() <= 0) break;
        cur = reduce(p, f);
        made[size_t(l)] = cur;
        last = l;
    }
    for (int l = base + 1; l <= last; ++l) levels[size_t(l)] = made[size_t(l)];
}

}  // namespace glshim::texture
