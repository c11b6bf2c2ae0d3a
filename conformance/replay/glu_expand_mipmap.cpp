// GluExpand's mipmap builders (GLU 1.3 section 3.2, gluBuild*Mipmaps and
// gluBuild*MipmapLevels): the harness runs glu_subset's core (glu_core.h)
// over the backend's GLDispatch, so OSMesa and our library receive the same
// GL calls (the same gluScaleImage'd levels through glTexImage*D, and the
// core's glGet* queries and proxy checks answered by each backend). The GLU
// error the core returns is dropped, as libGLU's return value is by the
// GluLibrary path; the GL errors of its calls are checked as any call's.
#include "glu_core.h"
#include "glu_expand.h"

namespace glshim::conformance {

void GluExpand::gluBuild1DMipmaps(GLenum target, GLint internalFormat, GLsizei width, GLenum format, GLenum type,
                                  const void* data) {
    (void)glu::build_1d_mipmaps(gl_, target, internalFormat, width, format, type, data);
}
void GluExpand::gluBuild2DMipmaps(GLenum target, GLint internalFormat, GLsizei width, GLsizei height, GLenum format,
                                  GLenum type, const void* data) {
    (void)glu::build_2d_mipmaps(gl_, target, internalFormat, width, height, format, type, data);
}
void GluExpand::gluBuild3DMipmaps(GLenum target, GLint internalFormat, GLsizei width, GLsizei height, GLsizei depth,
                                  GLenum format, GLenum type, const void* data) {
    (void)glu::build_3d_mipmaps(gl_, target, internalFormat, width, height, depth, format, type, data);
}
void GluExpand::gluBuild1DMipmapLevels(GLenum target, GLint internalFormat, GLsizei width, GLenum format, GLenum type,
                                       GLint level, GLint base, GLint max, const void* data) {
    (void)glu::build_1d_mipmap_levels(gl_, target, internalFormat, width, format, type, level, base, max, data);
}
void GluExpand::gluBuild2DMipmapLevels(GLenum target, GLint internalFormat, GLsizei width, GLsizei height,
                                       GLenum format, GLenum type, GLint level, GLint base, GLint max,
                                       const void* data) {
    (void)glu::build_2d_mipmap_levels(gl_, target, internalFormat, width, height, format, type, level, base, max,
                                      data);
}
void GluExpand::gluBuild3DMipmapLevels(GLenum target, GLint internalFormat, GLsizei width, GLsizei height,
                                       GLsizei depth, GLenum format, GLenum type, GLint level, GLint base, GLint max,
                                       const void* data) {
    (void)glu::build_3d_mipmap_levels(gl_, target, internalFormat, width, height, depth, format, type, level, base,
                                      max, data);
}

}  // namespace glshim::conformance
