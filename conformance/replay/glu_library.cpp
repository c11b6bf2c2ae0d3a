#include "glu_library.h"

#include <dlfcn.h>

#include <type_traits>

namespace glshim::conformance {

GluLibrary::~GluLibrary() {
    if (quadric_ && delete_quadric_) delete_quadric_(quadric_);
    // The library stays loaded: it may have registered state with the backend.
}

bool GluLibrary::open(const std::string& path, std::string& error) {
    handle_ = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle_) {
        error = std::string("cannot load GLU library: ") + dlerror();
        return false;
    }
    std::string missing;
    auto get = [&](auto& fn, const char* name) {
        fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(dlsym(handle_, name));
        if (!fn) missing += (missing.empty() ? "" : ", ") + std::string(name);
    };
    get(perspective_, "gluPerspective");
    get(look_at_, "gluLookAt");
    get(ortho2d_, "gluOrtho2D");
    get(pick_matrix_, "gluPickMatrix");
    get(new_quadric_, "gluNewQuadric");
    get(delete_quadric_, "gluDeleteQuadric");
    get(draw_style_, "gluQuadricDrawStyle");
    get(normals_, "gluQuadricNormals");
    get(orientation_, "gluQuadricOrientation");
    get(texture_, "gluQuadricTexture");
    get(sphere_, "gluSphere");
    get(cylinder_, "gluCylinder");
    get(disk_, "gluDisk");
    get(partial_disk_, "gluPartialDisk");
    get(build1d_, "gluBuild1DMipmaps");
    get(build2d_, "gluBuild2DMipmaps");
    get(build3d_, "gluBuild3DMipmaps");
    get(build1d_levels_, "gluBuild1DMipmapLevels");
    get(build2d_levels_, "gluBuild2DMipmapLevels");
    get(build3d_levels_, "gluBuild3DMipmapLevels");
    if (!missing.empty()) {
        error = path + " lacks " + missing;
        return false;
    }
    quadric_ = new_quadric_();
    if (!quadric_) {
        error = path + ": gluNewQuadric failed";
        return false;
    }
    return true;
}

void GluLibrary::gluPerspective(GLdouble fovy, GLdouble aspect, GLdouble zNear, GLdouble zFar) {
    perspective_(fovy, aspect, zNear, zFar);
}
void GluLibrary::gluLookAt(GLdouble eyeX, GLdouble eyeY, GLdouble eyeZ, GLdouble centerX, GLdouble centerY,
                           GLdouble centerZ, GLdouble upX, GLdouble upY, GLdouble upZ) {
    look_at_(eyeX, eyeY, eyeZ, centerX, centerY, centerZ, upX, upY, upZ);
}
void GluLibrary::gluOrtho2D(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top) {
    ortho2d_(left, right, bottom, top);
}
void GluLibrary::gluPickMatrix(GLdouble x, GLdouble y, GLdouble delX, GLdouble delY, const GLint* viewport) {
    pick_matrix_(x, y, delX, delY, const_cast<GLint*>(viewport));
}
void GluLibrary::gluQuadricDrawStyle(GLenum draw) { draw_style_(quadric_, draw); }
void GluLibrary::gluQuadricNormals(GLenum normal) { normals_(quadric_, normal); }
void GluLibrary::gluQuadricOrientation(GLenum orientation) { orientation_(quadric_, orientation); }
void GluLibrary::gluQuadricTexture(GLboolean texture) { texture_(quadric_, texture); }
void GluLibrary::gluSphere(GLdouble radius, GLint slices, GLint stacks) { sphere_(quadric_, radius, slices, stacks); }
void GluLibrary::gluCylinder(GLdouble base, GLdouble top, GLdouble height, GLint slices, GLint stacks) {
    cylinder_(quadric_, base, top, height, slices, stacks);
}
void GluLibrary::gluDisk(GLdouble inner, GLdouble outer, GLint slices, GLint loops) {
    disk_(quadric_, inner, outer, slices, loops);
}
void GluLibrary::gluPartialDisk(GLdouble inner, GLdouble outer, GLint slices, GLint loops, GLdouble start,
                                GLdouble sweep) {
    partial_disk_(quadric_, inner, outer, slices, loops, start, sweep);
}

void GluLibrary::gluBuild1DMipmaps(GLenum target, GLint internalFormat, GLsizei width, GLenum format, GLenum type,
                                   const void* data) {
    build1d_(target, internalFormat, width, format, type, data);
}
void GluLibrary::gluBuild2DMipmaps(GLenum target, GLint internalFormat, GLsizei width, GLsizei height, GLenum format,
                                   GLenum type, const void* data) {
    build2d_(target, internalFormat, width, height, format, type, data);
}
void GluLibrary::gluBuild3DMipmaps(GLenum target, GLint internalFormat, GLsizei width, GLsizei height, GLsizei depth,
                                   GLenum format, GLenum type, const void* data) {
    build3d_(target, internalFormat, width, height, depth, format, type, data);
}
void GluLibrary::gluBuild1DMipmapLevels(GLenum target, GLint internalFormat, GLsizei width, GLenum format,
                                        GLenum type, GLint level, GLint base, GLint max, const void* data) {
    build1d_levels_(target, internalFormat, width, format, type, level, base, max, data);
}
void GluLibrary::gluBuild2DMipmapLevels(GLenum target, GLint internalFormat, GLsizei width, GLsizei height,
                                        GLenum format, GLenum type, GLint level, GLint base, GLint max,
                                        const void* data) {
    build2d_levels_(target, internalFormat, width, height, format, type, level, base, max, data);
}
void GluLibrary::gluBuild3DMipmapLevels(GLenum target, GLint internalFormat, GLsizei width, GLsizei height,
                                        GLsizei depth, GLenum format, GLenum type, GLint level, GLint base,
                                        GLint max, const void* data) {
    build3d_levels_(target, internalFormat, width, height, depth, format, type, level, base, max, data);
}

}  // namespace glshim::conformance
