// The GLU calls a stream may contain: GLS_GLU_CALL(name, (parameters), (arguments)).
// Quadric calls omit GLU's `GLUquadric*` argument: a stream has one implicit
// quadric whose state the gluQuadric* calls set (see conformance/FORMAT.md).
// Each GluBackend implements these as virtual functions; the stream parser
// deduces the parameter kinds from the same declarations (the mipmap
// builders' images are typed by their `type` argument, like glTexImage2D's).
// The GLU error a builder returns is not reported: the stream is judged on
// its image (and the GL errors of the GL calls the builder made).
GLS_GLU_CALL(gluPerspective, (GLdouble fovy, GLdouble aspect, GLdouble zNear, GLdouble zFar), (fovy, aspect, zNear, zFar))
GLS_GLU_CALL(gluLookAt, (GLdouble eyeX, GLdouble eyeY, GLdouble eyeZ, GLdouble centerX, GLdouble centerY, GLdouble centerZ, GLdouble upX, GLdouble upY, GLdouble upZ), (eyeX, eyeY, eyeZ, centerX, centerY, centerZ, upX, upY, upZ))
GLS_GLU_CALL(gluOrtho2D, (GLdouble left, GLdouble right, GLdouble bottom, GLdouble top), (left, right, bottom, top))
GLS_GLU_CALL(gluPickMatrix, (GLdouble x, GLdouble y, GLdouble delX, GLdouble delY, const GLint *viewport), (x, y, delX, delY, viewport))
GLS_GLU_CALL(gluQuadricDrawStyle, (GLenum draw), (draw))
GLS_GLU_CALL(gluQuadricNormals, (GLenum normal), (normal))
GLS_GLU_CALL(gluQuadricOrientation, (GLenum orientation), (orientation))
GLS_GLU_CALL(gluQuadricTexture, (GLboolean texture), (texture))
GLS_GLU_CALL(gluSphere, (GLdouble radius, GLint slices, GLint stacks), (radius, slices, stacks))
GLS_GLU_CALL(gluCylinder, (GLdouble base, GLdouble top, GLdouble height, GLint slices, GLint stacks), (base, top, height, slices, stacks))
GLS_GLU_CALL(gluDisk, (GLdouble inner, GLdouble outer, GLint slices, GLint loops), (inner, outer, slices, loops))
GLS_GLU_CALL(gluPartialDisk, (GLdouble inner, GLdouble outer, GLint slices, GLint loops, GLdouble start, GLdouble sweep), (inner, outer, slices, loops, start, sweep))
GLS_GLU_CALL(gluBuild1DMipmaps, (GLenum target, GLint internalFormat, GLsizei width, GLenum format, GLenum type, const void *data), (target, internalFormat, width, format, type, data))
GLS_GLU_CALL(gluBuild2DMipmaps, (GLenum target, GLint internalFormat, GLsizei width, GLsizei height, GLenum format, GLenum type, const void *data), (target, internalFormat, width, height, format, type, data))
GLS_GLU_CALL(gluBuild3DMipmaps, (GLenum target, GLint internalFormat, GLsizei width, GLsizei height, GLsizei depth, GLenum format, GLenum type, const void *data), (target, internalFormat, width, height, depth, format, type, data))
GLS_GLU_CALL(gluBuild1DMipmapLevels, (GLenum target, GLint internalFormat, GLsizei width, GLenum format, GLenum type, GLint level, GLint base, GLint max, const void *data), (target, internalFormat, width, format, type, level, base, max, data))
GLS_GLU_CALL(gluBuild2DMipmapLevels, (GLenum target, GLint internalFormat, GLsizei width, GLsizei height, GLenum format, GLenum type, GLint level, GLint base, GLint max, const void *data), (target, internalFormat, width, height, format, type, level, base, max, data))
GLS_GLU_CALL(gluBuild3DMipmapLevels, (GLenum target, GLint internalFormat, GLsizei width, GLsizei height, GLsizei depth, GLenum format, GLenum type, GLint level, GLint base, GLint max, const void *data), (target, internalFormat, width, height, depth, format, type, level, base, max, data))
