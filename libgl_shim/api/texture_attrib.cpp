// glPushAttrib / glPopAttrib of the texture state (6.1.14, tables 6.20 -
// 6.23, attribute column "texture"): per unit the target enables, the
// texgen enables, modes and planes, the environment, the bound names and the
// parameters of the bound objects, and the active unit; GL_ENABLE_BIT: the
// per-unit enables only. The texture matrix stacks are not attribute state.
#include <mutex>
#include <new>

#include "api/texture_api.h"
#include "texture/object.h"

namespace glshim {

struct TextureAttrib {
    bool texture_bit = false, enable_bit = false;
    int active_texture = 0;
    struct Unit {
        bool enabled[texture::kNumTargets] = {};
        bool gen_enabled[4] = {};
        TexEnvState env;
        TexGenCoord gen[4];
        GLuint name[texture::kNumTargets] = {};
        texture::TexturePtr obj[texture::kNumTargets];
        texture::Params params[texture::kNumTargets];
    };
    Unit units[texture::kMaxTextureUnits];
};

std::shared_ptr<TextureAttrib> save_texture_attrib(Context& ctx, bool texture_bit, bool enable_bit) {
    if (!texture_bit && !enable_bit) return nullptr;
    auto a = std::make_shared<TextureAttrib>();
    a->texture_bit = texture_bit;
    a->enable_bit = enable_bit;
    a->active_texture = ctx.active_texture;
    for (int u = 0; u < texture::kMaxTextureUnits; ++u) {
        const TextureUnit& src = ctx.tex_units[size_t(u)];
        TextureAttrib::Unit& dst = a->units[u];
        for (int t = 0; t < texture::kNumTargets; ++t) dst.enabled[t] = src.enabled[t];
        for (int i = 0; i < 4; ++i) dst.gen_enabled[i] = src.gen[i].enabled;
        if (!texture_bit) continue;
        dst.env = src.env;
        for (int i = 0; i < 4; ++i) dst.gen[i] = src.gen[i];
        for (int t = 0; t < texture::kNumTargets; ++t) {
            const texture::TexturePtr& b = src.bound[t] ? src.bound[t] : ctx.default_textures[t];
            dst.name[t] = b->name;
            dst.obj[t] = b;
            dst.params[t] = b->params;
        }
    }
    return a;
}

namespace {
bool same_params(const texture::Params& a, const texture::Params& b) {
    return a.min_filter == b.min_filter && a.mag_filter == b.mag_filter && a.wrap_s == b.wrap_s &&
           a.wrap_t == b.wrap_t && a.wrap_r == b.wrap_r && a.border_color[0] == b.border_color[0] &&
           a.border_color[1] == b.border_color[1] && a.border_color[2] == b.border_color[2] &&
           a.border_color[3] == b.border_color[3] && a.min_lod == b.min_lod && a.max_lod == b.max_lod &&
           a.base_level == b.base_level && a.max_level == b.max_level && a.lod_bias == b.lod_bias &&
           a.priority == b.priority && a.compare_mode == b.compare_mode && a.compare_func == b.compare_func &&
           a.depth_texture_mode == b.depth_texture_mode && a.generate_mipmap == b.generate_mipmap;
}
}  // namespace

void restore_texture_attrib(Context& ctx, const TextureAttrib& a) {
    for (int u = 0; u < texture::kMaxTextureUnits; ++u) {
        TextureUnit& dst = ctx.tex_units[size_t(u)];
        const TextureAttrib::Unit& src = a.units[u];
        for (int t = 0; t < texture::kNumTargets; ++t) dst.enabled[t] = src.enabled[t];
        for (int i = 0; i < 4; ++i) dst.gen[i].enabled = src.gen_enabled[i];
        if (!a.texture_bit) continue;
        dst.env = src.env;
        for (int i = 0; i < 4; ++i) dst.gen[i] = src.gen[i];
        for (int t = 0; t < texture::kNumTargets; ++t) {
            // The binding by name: a texture deleted since the push reverts to
            // texture 0 (its name no longer names it).
            texture::TexturePtr obj = ctx.default_textures[t];
            if (src.name[t] != 0) {
                std::lock_guard<std::mutex> lock(ctx.textures->mutex);
                auto it = ctx.textures->objects.find(src.name[t]);
                if (it != ctx.textures->objects.end() && it->second == src.obj[t]) obj = it->second;
            }
            dst.bound[t] = obj;
            // The parameters of the object that was bound, if it still is one.
            if (obj == src.obj[t] && !same_params(obj->params, src.params[t])) {
                const texture::Params now = obj->params;
                obj->params = src.params[t];
                try {
                    texture::publish(*obj);
                } catch (const std::bad_alloc&) {
                    obj->params = now;
                    ctx.set_error(GL_OUT_OF_MEMORY);
                }
            }
        }
    }
    if (a.texture_bit) ctx.active_texture = a.active_texture;
    ctx.dirty |= kDirtyTexture;
}

}  // namespace glshim
