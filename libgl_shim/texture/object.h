// Texture objects of a context (3.8.12): the target enums of the image,
// parameter and binding commands, the object a target of the active unit
// selects, publishing an object's new state, proxies, and share groups.
#pragma once
#include <GL/gl.h>
#include <GL/glext.h>

#include "texture/texture.h"

namespace glshim {
struct Context;
}

namespace glshim::texture {

// An image target of glTexImage* / glTexSubImage* / glGetTexImage /
// glGetTexLevelParameter (3.8.1, 3.8.11 cube-map faces, proxies).
struct ImageTarget {
    Target target = Target::T2D;
    int face = 0;        // cube maps: 0..5 for GL_TEXTURE_CUBE_MAP_POSITIVE_X + face
    bool proxy = false;  // GL_PROXY_TEXTURE_*
};
// `dims`: 1, 2 or 3, the dimensionality of the command; `proxies`: proxy
// targets accepted. False: not a valid target (GL_INVALID_ENUM).
bool image_target(GLenum target, int dims, bool proxies, ImageTarget& out);

// Largest width (without border) of level 0 of a target, and the number of levels.
int max_size(Target t);
int max_levels(Target t);  // log2(max_size) + 1

// The object bound to target t of the active texture unit (never null),
// or the context's proxy object of target t.
TextureObject& bound_object(Context& ctx, Target t);
TextureObject& proxy_object(Context& ctx, Target t);

// After any change of obj: a new version and a new Sampler snapshot, published
// atomically (other contexts of the share group and queued draws hold the
// old one as long as they need it). Throws std::bad_alloc before changing
// anything of obj; the caller undoes its change and reports GL_OUT_OF_MEMORY.
void publish(TextureObject& obj);

// A new texture object of `name` (0: a default texture), target fixed.
TexturePtr make_object(GLuint name, Target t);

// 3.8.12 / GLX and OSMesa share contexts: dst uses src's texture names.
void share(Context& dst, Context& src);

}  // namespace glshim::texture
