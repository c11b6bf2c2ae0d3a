// Texture objects: targets, bindings of the active unit, publication of a
// new Sampler after each change, proxy objects, share groups (3.8.12).
#include "texture/object.h"

#include <atomic>

#include "state/context.h"

namespace glshim::texture {

bool image_target(GLenum target, int dims, bool proxies, ImageTarget& out) {
    out = ImageTarget{};
    switch (target) {
        case GL_TEXTURE_1D: out.target = Target::T1D; return dims == 1;
        case GL_PROXY_TEXTURE_1D: out.target = Target::T1D; out.proxy = true; return dims == 1 && proxies;
        case GL_TEXTURE_2D: out.target = Target::T2D; return dims == 2;
        case GL_PROXY_TEXTURE_2D: out.target = Target::T2D; out.proxy = true; return dims == 2 && proxies;
        case GL_TEXTURE_3D: out.target = Target::T3D; return dims == 3;
        case GL_PROXY_TEXTURE_3D: out.target = Target::T3D; out.proxy = true; return dims == 3 && proxies;
        case GL_PROXY_TEXTURE_CUBE_MAP: out.target = Target::Cube; out.proxy = true; return dims == 2 && proxies;
        default: break;
    }
    // 3.8.1 (1.3): the six faces are two-dimensional image targets.
    if (target >= GL_TEXTURE_CUBE_MAP_POSITIVE_X && target <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z) {
        out.target = Target::Cube;
        out.face = int(target - GL_TEXTURE_CUBE_MAP_POSITIVE_X);
        return dims == 2;
    }
    return false;
}

int max_size(Target t) {
    switch (t) {
        case Target::T3D: return kMax3DTextureSize;
        case Target::Cube: return kMaxCubeMapTextureSize;
        default: return kMaxTextureSize;
    }
}

int max_levels(Target t) {
    int n = 1;
    for (int s = max_size(t); s > 1; s >>= 1) ++n;
    return n < kMaxTextureLevels ? n : kMaxTextureLevels;
}

TextureObject& bound_object(Context& ctx, Target t) {
    TexturePtr& p = ctx.tex_units[size_t(ctx.active_texture)].bound[int(t)];
    if (!p) p = ctx.default_textures[int(t)];
    return *p;
}

TextureObject& proxy_object(Context& ctx, Target t) {
    TexturePtr& p = ctx.proxy_textures[int(t)];
    if (!p) p = make_object(0, t);
    return *p;
}

void publish(TextureObject& obj) {
    // The new snapshot first (it allocates: std::bad_alloc leaves obj as it was).
    std::shared_ptr<const Sampler> s = make_sampler(obj);
    ++obj.version;
    std::atomic_store(&obj.sampler, std::move(s));
}

TexturePtr make_object(GLuint name, Target t) {
    auto obj = std::make_shared<TextureObject>();
    obj->name = name;
    obj->target = t;
    obj->target_fixed = true;
    obj->sampler = make_sampler(*obj);
    return obj;
}

void share(Context& dst, Context& src) {
    if (&dst == &src || !src.textures) return;
    dst.textures = src.textures;
}

}  // namespace glshim::texture
