// The texture extensions GL_EXTENSIONS names (state/context.h) and their
// ARB / EXT entry points, which resolve through OSMesaGetProcAddress to the
// core functions and behave as them (GL_ARB_multitexture, GL_EXT_texture_object,
// GL_EXT_texture3D).
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <string>

#include "gl_fixture.h"

namespace glshim_test {
namespace {

class TextureExtensions : public GLTest {};

bool advertised(const char* name) {
    const std::string ext = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
    return (" " + ext + " ").find(std::string(" ") + name + " ") != std::string::npos;
}

TEST_F(TextureExtensions, AdvertisedWithTheirEntryPoints) {
    for (const char* name :
         {"GL_ARB_multitexture", "GL_ARB_texture_cube_map", "GL_ARB_texture_env_add", "GL_ARB_texture_env_combine",
          "GL_ARB_texture_env_crossbar", "GL_ARB_texture_env_dot3", "GL_ARB_texture_border_clamp",
          "GL_ARB_texture_mirrored_repeat", "GL_ARB_depth_texture", "GL_ARB_shadow", "GL_EXT_texture_object",
          "GL_EXT_texture3D", "GL_EXT_texture_edge_clamp", "GL_EXT_texture_lod_bias", "GL_SGIS_generate_mipmap",
          "GL_SGIS_texture_lod", "GL_EXT_bgra", "GL_EXT_packed_pixels"})
        EXPECT_TRUE(advertised(name)) << name;
    // Not implemented, so not advertised.
    EXPECT_FALSE(advertised("GL_ARB_texture_compression"));
    EXPECT_FALSE(advertised("GL_EXT_texture_env_dot3"));  // other enum values than the ARB / core ones
    for (const char* alias : {"glActiveTextureARB", "glClientActiveTextureARB", "glMultiTexCoord1dARB",
                              "glMultiTexCoord2fvARB", "glMultiTexCoord3sARB", "glMultiTexCoord4ivARB",
                              "glGenTexturesEXT", "glBindTextureEXT", "glDeleteTexturesEXT", "glIsTextureEXT",
                              "glAreTexturesResidentEXT", "glPrioritizeTexturesEXT", "glTexImage3DEXT",
                              "glTexSubImage3DEXT"})
        EXPECT_NE(OSMesaGetProcAddress(alias), nullptr) << alias;
    EXPECT_EQ(OSMesaGetProcAddress("glActiveTextureARB"), OSMesaGetProcAddress("glActiveTexture"));
    EXPECT_EQ(OSMesaGetProcAddress("glMultiTexCoord4svARB"), OSMesaGetProcAddress("glMultiTexCoord4sv"));
    EXPECT_EQ(OSMesaGetProcAddress("glBindTextureEXT"), OSMesaGetProcAddress("glBindTexture"));
    EXPECT_EQ(OSMesaGetProcAddress("glTexImage3DEXT"), OSMesaGetProcAddress("glTexImage3D"));
}

TEST_F(TextureExtensions, ArbMultitextureCallsSetTheUnitsState) {
    auto active = reinterpret_cast<void (*)(GLenum)>(OSMesaGetProcAddress("glActiveTextureARB"));
    auto mtc2f = reinterpret_cast<void (*)(GLenum, GLfloat, GLfloat)>(OSMesaGetProcAddress("glMultiTexCoord2fARB"));
    ASSERT_NE(active, nullptr);
    ASSERT_NE(mtc2f, nullptr);
    active(GL_TEXTURE2_ARB);
    GLint unit = 0;
    glGetIntegerv(GL_ACTIVE_TEXTURE, &unit);
    EXPECT_EQ(unit, GL_TEXTURE2);
    mtc2f(GL_TEXTURE2_ARB, 0.25f, 0.75f);
    GLfloat tc[4] = {};
    glGetFloatv(GL_CURRENT_TEXTURE_COORDS, tc);  // of the active unit (2)
    EXPECT_FLOAT_EQ(tc[0], 0.25f);
    EXPECT_FLOAT_EQ(tc[1], 0.75f);
    EXPECT_FLOAT_EQ(tc[3], 1.0f);
    active(GL_TEXTURE0 + 4);  // beyond GL_MAX_TEXTURE_UNITS (4)
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glGetIntegerv(GL_ACTIVE_TEXTURE, &unit);
    EXPECT_EQ(unit, GL_TEXTURE2);
    active(GL_TEXTURE0);
}

TEST_F(TextureExtensions, ExtTextureObjectNamesAreTheCoreNames) {
    auto gen = reinterpret_cast<void (*)(GLsizei, GLuint*)>(OSMesaGetProcAddress("glGenTexturesEXT"));
    auto bind = reinterpret_cast<void (*)(GLenum, GLuint)>(OSMesaGetProcAddress("glBindTextureEXT"));
    auto is = reinterpret_cast<GLboolean (*)(GLuint)>(OSMesaGetProcAddress("glIsTextureEXT"));
    ASSERT_TRUE(gen && bind && is);
    GLuint name = 0;
    gen(1, &name);
    ASSERT_NE(name, 0u);
    bind(GL_TEXTURE_2D, name);
    EXPECT_EQ(glIsTexture(name), GL_TRUE);
    EXPECT_EQ(is(name), GL_TRUE);
    GLint bound = 0;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
    EXPECT_EQ(GLuint(bound), name);
    glDeleteTextures(1, &name);
    EXPECT_EQ(is(name), GL_FALSE);
}

}  // namespace
}  // namespace glshim_test
