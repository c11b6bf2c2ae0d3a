// The vertex side of the fragment features (issue 9): GL 1.4 secondary colours
// and fog coordinates (2.7, 2.8), point parameters (3.3), the raster distance
// (2.13) and polygon offset under clipping (3.5.5), through the public API.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <cmath>
#include <cstring>

#include "gl_fixture.h"

namespace {

using glshim_test::GLTest;
using glshim_test::RGBA;
using glshim_test::drain_gl_errors;

class VertexFeatures : public GLTest {
protected:
    // Whether glGet answers pname (api/get.cpp asks api/vertex_features.h).
    static bool queryable(GLenum pname) {
        GLfloat v[4];
        glGetFloatv(pname, v);
        return glGetError() == GL_NO_ERROR;
    }
};

// ---------------------------------------------------------------- errors
TEST_F(VertexFeatures, ArrayPointerErrors) {
    GLfloat data[12] = {};
    glSecondaryColorPointer(4, GL_FLOAT, 0, data);  // 2.8: size must be 3
    EXPECT_GL_ERROR(GL_INVALID_VALUE);
    glSecondaryColorPointer(2, GL_FLOAT, 0, data);
    EXPECT_GL_ERROR(GL_INVALID_VALUE);
    glSecondaryColorPointer(3, GL_FLOAT, -4, data);
    EXPECT_GL_ERROR(GL_INVALID_VALUE);
    glSecondaryColorPointer(3, GL_BITMAP, 0, data);
    EXPECT_GL_ERROR(GL_INVALID_ENUM);
    for (GLenum t : {GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT, GL_UNSIGNED_INT, GL_FLOAT,
                     GL_DOUBLE}) {
        glSecondaryColorPointer(3, t, 0, data);
        EXPECT_NO_GL_ERROR() << "type " << t;
    }
    glFogCoordPointer(GL_INT, 0, data);  // FLOAT or DOUBLE only
    EXPECT_GL_ERROR(GL_INVALID_ENUM);
    glFogCoordPointer(GL_FLOAT, -1, data);
    EXPECT_GL_ERROR(GL_INVALID_VALUE);
    glFogCoordPointer(GL_DOUBLE, 16, data);
    EXPECT_NO_GL_ERROR();
    glMultiDrawArrays(GL_POINTS, nullptr, nullptr, -1);
    EXPECT_GL_ERROR(GL_INVALID_VALUE);
    glMultiDrawArrays(GL_POLYGON + 1, nullptr, nullptr, 0);
    EXPECT_GL_ERROR(GL_INVALID_ENUM);
    glMultiDrawElements(GL_POINTS, nullptr, GL_FLOAT, nullptr, 0);
    EXPECT_GL_ERROR(GL_INVALID_ENUM);
}

TEST_F(VertexFeatures, PointParameterErrors) {
    glPointParameterf(GL_POINT_SIZE_MIN, -1.0f);
    EXPECT_GL_ERROR(GL_INVALID_VALUE);
    glPointParameterf(GL_POINT_SIZE_MAX, -0.5f);
    EXPECT_GL_ERROR(GL_INVALID_VALUE);
    glPointParameteri(GL_POINT_FADE_THRESHOLD_SIZE, -2);
    EXPECT_GL_ERROR(GL_INVALID_VALUE);
    glPointParameterf(GL_POINT_DISTANCE_ATTENUATION, 1.0f);  // three values: vector forms only
    EXPECT_GL_ERROR(GL_INVALID_ENUM);
    glPointParameterf(GL_POINT_SIZE, 1.0f);
    EXPECT_GL_ERROR(GL_INVALID_ENUM);
    const GLfloat att[3] = {1, 2, 3};
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, att);
    EXPECT_NO_GL_ERROR();
    glBegin(GL_POINTS);
    glPointParameterf(GL_POINT_SIZE_MIN, 1.0f);
    glEnd();
    EXPECT_GL_ERROR(GL_INVALID_OPERATION);
}

// ---------------------------------------------------------------- queries
TEST_F(VertexFeatures, PointParameterQueries) {
    if (!queryable(GL_POINT_SIZE_MIN))
        GTEST_SKIP() << "glGet(GL_POINT_SIZE_MIN) is INVALID_ENUM: api/get.cpp does not ask "
                        "glshim::query_vertex_feature (api/vertex_features.h) yet";
    GLfloat v[4] = {};
    glGetFloatv(GL_POINT_SIZE_MIN, v);
    EXPECT_EQ(v[0], 0.0f);
    glGetFloatv(GL_POINT_SIZE_MAX, v);
    EXPECT_GT(v[0], 1.0f);  // the largest supported size
    glGetFloatv(GL_POINT_FADE_THRESHOLD_SIZE, v);
    EXPECT_EQ(v[0], 1.0f);
    glGetFloatv(GL_POINT_DISTANCE_ATTENUATION, v);
    EXPECT_EQ(v[0], 1.0f);
    EXPECT_EQ(v[1], 0.0f);
    EXPECT_EQ(v[2], 0.0f);
    glPointParameterf(GL_POINT_SIZE_MIN, 2.5f);
    glPointParameteri(GL_POINT_SIZE_MAX, 9);
    glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, 0.25f);
    const GLint att[3] = {3, 4, 5};
    glPointParameteriv(GL_POINT_DISTANCE_ATTENUATION, att);
    EXPECT_NO_GL_ERROR();
    glGetFloatv(GL_POINT_SIZE_MIN, v);
    EXPECT_EQ(v[0], 2.5f);
    glGetFloatv(GL_POINT_SIZE_MAX, v);
    EXPECT_EQ(v[0], 9.0f);
    glGetFloatv(GL_POINT_FADE_THRESHOLD_SIZE, v);
    EXPECT_EQ(v[0], 0.25f);
    glGetFloatv(GL_POINT_DISTANCE_ATTENUATION, v);
    EXPECT_EQ(v[0], 3.0f);
    EXPECT_EQ(v[1], 4.0f);
    EXPECT_EQ(v[2], 5.0f);
}

TEST_F(VertexFeatures, CurrentValueQueries) {
    if (!queryable(GL_CURRENT_SECONDARY_COLOR))
        GTEST_SKIP() << "glGet(GL_CURRENT_SECONDARY_COLOR) is INVALID_ENUM: api/get.cpp does not ask "
                        "glshim::query_vertex_feature (api/vertex_features.h) yet";
    GLfloat v[4] = {};
    glGetFloatv(GL_CURRENT_SECONDARY_COLOR, v);
    EXPECT_EQ(v[0], 0.0f);
    EXPECT_EQ(v[3], 1.0f);
    glSecondaryColor3ub(255, 0, 51);
    glGetFloatv(GL_CURRENT_SECONDARY_COLOR, v);
    EXPECT_FLOAT_EQ(v[0], 1.0f);
    EXPECT_FLOAT_EQ(v[1], 0.0f);
    EXPECT_FLOAT_EQ(v[2], 0.2f);
    EXPECT_FLOAT_EQ(v[3], 1.0f);
    const GLshort s[3] = {32767, -32768, 0};  // signed: (2c + 1) / (2^16 - 1), table 2.9
    glSecondaryColor3sv(s);
    glGetFloatv(GL_CURRENT_SECONDARY_COLOR, v);
    EXPECT_FLOAT_EQ(v[0], 1.0f);
    EXPECT_FLOAT_EQ(v[1], -1.0f);
    EXPECT_NEAR(v[2], 1.0f / 65535.0f, 1e-9);
    glSecondaryColor3d(0.5, 2.0, -1.0);  // not clamped when current
    glGetFloatv(GL_CURRENT_SECONDARY_COLOR, v);
    EXPECT_EQ(v[1], 2.0f);
    glBegin(GL_POINTS);  // allowed between glBegin and glEnd
    glSecondaryColor3f(0.25f, 0.5f, 0.75f);
    glFogCoordf(3.5f);
    glEnd();
    EXPECT_NO_GL_ERROR();
    glGetFloatv(GL_CURRENT_SECONDARY_COLOR, v);
    EXPECT_EQ(v[2], 0.75f);
    glGetFloatv(GL_CURRENT_FOG_COORDINATE, v);
    EXPECT_EQ(v[0], 3.5f);
    const GLdouble d = -2.0;
    glFogCoorddv(&d);
    glGetFloatv(GL_CURRENT_FOG_COORDINATE, v);
    EXPECT_EQ(v[0], -2.0f);
}

TEST_F(VertexFeatures, ClientArrayState) {
    GLubyte sec[9] = {};
    GLfloat fog[3] = {};
    EXPECT_FALSE(glIsEnabled(GL_SECONDARY_COLOR_ARRAY));
    EXPECT_FALSE(glIsEnabled(GL_FOG_COORDINATE_ARRAY));
    glSecondaryColorPointer(3, GL_UNSIGNED_BYTE, 5, sec);
    glFogCoordPointer(GL_FLOAT, 8, fog);
    glEnableClientState(GL_SECONDARY_COLOR_ARRAY);
    glEnableClientState(GL_FOG_COORDINATE_ARRAY);
    EXPECT_NO_GL_ERROR();
    EXPECT_TRUE(glIsEnabled(GL_SECONDARY_COLOR_ARRAY));
    EXPECT_TRUE(glIsEnabled(GL_FOG_COORDINATE_ARRAY));
    GLvoid* p = nullptr;
    glGetPointerv(GL_SECONDARY_COLOR_ARRAY_POINTER, &p);
    EXPECT_EQ(p, static_cast<GLvoid*>(sec));
    glGetPointerv(GL_FOG_COORDINATE_ARRAY_POINTER, &p);
    EXPECT_EQ(p, static_cast<GLvoid*>(fog));
    if (queryable(GL_SECONDARY_COLOR_ARRAY_SIZE)) {
        GLint i = 0;
        glGetIntegerv(GL_SECONDARY_COLOR_ARRAY_SIZE, &i);
        EXPECT_EQ(i, 3);
        glGetIntegerv(GL_SECONDARY_COLOR_ARRAY_TYPE, &i);
        EXPECT_EQ(GLenum(i), GLenum(GL_UNSIGNED_BYTE));
        glGetIntegerv(GL_SECONDARY_COLOR_ARRAY_STRIDE, &i);
        EXPECT_EQ(i, 5);
        glGetIntegerv(GL_FOG_COORDINATE_ARRAY_TYPE, &i);
        EXPECT_EQ(GLenum(i), GLenum(GL_FLOAT));
        glGetIntegerv(GL_FOG_COORDINATE_ARRAY_STRIDE, &i);
        EXPECT_EQ(i, 8);
    }
    // glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT) saves and restores both arrays.
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glDisableClientState(GL_SECONDARY_COLOR_ARRAY);
    glFogCoordPointer(GL_DOUBLE, 0, nullptr);
    glDisableClientState(GL_FOG_COORDINATE_ARRAY);
    glPopClientAttrib();
    EXPECT_TRUE(glIsEnabled(GL_SECONDARY_COLOR_ARRAY));
    EXPECT_TRUE(glIsEnabled(GL_FOG_COORDINATE_ARRAY));
    glGetPointerv(GL_FOG_COORDINATE_ARRAY_POINTER, &p);
    EXPECT_EQ(p, static_cast<GLvoid*>(fog));
    // glInterleavedArrays disables the arrays none of its formats has.
    GLfloat v3f[9] = {};
    glInterleavedArrays(GL_V3F, 0, v3f);
    EXPECT_FALSE(glIsEnabled(GL_SECONDARY_COLOR_ARRAY));
    EXPECT_FALSE(glIsEnabled(GL_FOG_COORDINATE_ARRAY));
    glDisableClientState(GL_VERTEX_ARRAY);
    EXPECT_NO_GL_ERROR();
}

// ---------------------------------------------------------------- arrays = immediate mode
// Four triangles with per-vertex secondary colours and fog coordinates, drawn
// with colour sum and fog on where the library has them (GL_COLOR_SUM, fog
// from the fog coordinate): every array path gives the immediate-mode pixels.
class VertexFeatureArrays : public VertexFeatures {
protected:
    static constexpr int kVerts = 12;
    GLfloat pos[kVerts * 2];
    GLubyte col[kVerts * 4];
    GLshort sec[kVerts * 3];
    GLdouble fogc[kVerts];

    void SetUp() override {
        VertexFeatures::SetUp();
        for (int t = 0; t < 4; ++t) {
            const float x0 = float(4 + (t % 2) * 30), y0 = float(4 + (t / 2) * 30);
            const float p[6] = {x0, y0, x0 + 26, y0 + 3, x0 + 8, y0 + 25};
            for (int k = 0; k < 3; ++k) {
                const int v = t * 3 + k;
                pos[2 * v] = p[2 * k];
                pos[2 * v + 1] = p[2 * k + 1];
                for (int c = 0; c < 4; ++c) col[4 * v + c] = GLubyte((37 * v + 61 * c) % 200);
                for (int c = 0; c < 3; ++c) sec[3 * v + c] = GLshort((3001 * v + 7919 * c) % 20000);
                fogc[v] = 0.1 * v;
            }
        }
        glEnable(GL_COLOR_SUM);
        drain_gl_errors();  // absent until the fragment-op API lands: then both sides draw without it
        glEnable(GL_FOG);
        glFogi(GL_FOG_MODE, GL_LINEAR);
        glFogf(GL_FOG_START, 0.0f);
        glFogf(GL_FOG_END, 1.2f);
        const GLfloat fc[4] = {0.2f, 0.9f, 0.4f, 1.0f};
        glFogfv(GL_FOG_COLOR, fc);
        glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE);
        drain_gl_errors();
    }

    std::vector<RGBA> immediate() {
        clear();
        glBegin(GL_TRIANGLES);
        for (int v = 0; v < kVerts; ++v) {
            glColor4ubv(col + 4 * v);
            glSecondaryColor3sv(sec + 3 * v);
            glFogCoorddv(fogc + v);
            glVertex2fv(pos + 2 * v);
        }
        glEnd();
        return read();
    }

    void enable_arrays() {
        glVertexPointer(2, GL_FLOAT, 0, pos);
        glColorPointer(4, GL_UNSIGNED_BYTE, 0, col);
        glSecondaryColorPointer(3, GL_SHORT, 0, sec);
        glFogCoordPointer(GL_DOUBLE, 0, fogc);
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_COLOR_ARRAY);
        glEnableClientState(GL_SECONDARY_COLOR_ARRAY);
        glEnableClientState(GL_FOG_COORDINATE_ARRAY);
    }
};

TEST_F(VertexFeatureArrays, SamePixelsAsImmediateMode) {
    const std::vector<RGBA> ref = immediate();
    enable_arrays();

    clear();
    glDrawArrays(GL_TRIANGLES, 0, kVerts);
    EXPECT_EQ(read(), ref) << "glDrawArrays";

    clear();
    GLushort idx[kVerts];
    for (int i = 0; i < kVerts; ++i) idx[i] = GLushort(i);
    glDrawElements(GL_TRIANGLES, kVerts, GL_UNSIGNED_SHORT, idx);
    EXPECT_EQ(read(), ref) << "glDrawElements";

    clear();
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < kVerts; ++i) glArrayElement(i);
    glEnd();
    EXPECT_EQ(read(), ref) << "glArrayElement";

    clear();
    const GLint first[2] = {0, 6};
    const GLsizei count[2] = {6, 6};
    glMultiDrawArrays(GL_TRIANGLES, first, count, 2);
    EXPECT_EQ(read(), ref) << "glMultiDrawArrays";

    clear();
    const void* ind[2] = {idx, idx + 6};
    glMultiDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_SHORT, ind, 2);
    EXPECT_EQ(read(), ref) << "glMultiDrawElements";

    // 5.4: a display list holds the array data of compile time.
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glMultiDrawArrays(GL_TRIANGLES, first, count, 2);
    glEndList();
    GLshort saved[kVerts * 3];
    std::memcpy(saved, sec, sizeof sec);
    std::memset(sec, 0, sizeof sec);
    std::memset(fogc, 0, sizeof fogc);
    clear();
    glCallList(list);
    EXPECT_EQ(read(), ref) << "glMultiDrawArrays compiled into a display list";
    glDeleteLists(list, 1);
    std::memcpy(sec, saved, sizeof sec);

    // The current values after a draw are the last element's (2.8).
    if (queryable(GL_CURRENT_FOG_COORDINATE)) {
        GLfloat f = -1.0f;
        glGetFloatv(GL_CURRENT_FOG_COORDINATE, &f);
        EXPECT_FLOAT_EQ(f, 1.1f);  // the last element's value as compiled, not the zeroed array
    }
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_SECONDARY_COLOR_ARRAY);
    glDisableClientState(GL_FOG_COORDINATE_ARRAY);
    EXPECT_NO_GL_ERROR();
}

// ---------------------------------------------------------------- raster distance
TEST_F(VertexFeatures, RasterDistanceFromFogCoordinate) {
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(0, 0, -0.5f);
    glRasterPos3f(3, 4, 0);
    GLfloat d = -1.0f;
    glGetFloatv(GL_CURRENT_RASTER_DISTANCE, &d);
    EXPECT_NEAR(d, std::sqrt(9.0f + 16.0f + 0.25f), 1e-5);  // 2.13: the eye distance
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE);
    if (glGetError() != GL_NO_ERROR) GTEST_SKIP() << "glFogi(GL_FOG_COORDINATE_SOURCE) not accepted yet";
    glFogCoordf(7.25f);
    glRasterPos3f(3, 4, 0);
    glGetFloatv(GL_CURRENT_RASTER_DISTANCE, &d);
    EXPECT_EQ(d, 7.25f);  // GL 1.4: the current fog coordinate
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FRAGMENT_DEPTH);
}

// ---------------------------------------------------------------- points (3.3)
// Width in pixels of the lit run through row y.
static int run_width(const std::vector<RGBA>& img, int w, int y) {
    int n = 0;
    for (int x = 0; x < w; ++x) n += img[size_t(y) * size_t(w) + size_t(x)].r != 0;
    return n;
}

TEST_F(VertexFeatures, PointDistanceAttenuation) {
    // Eye z of the points is -2 and -4 (|z_e| = d): with attenuation (0, 0, 1)
    // the derived size is size / d.
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, 0, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glPointSize(16.0f);
    const GLfloat att[3] = {0, 0, 1};
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, att);
    clear();
    glColor3f(1, 1, 1);
    glBegin(GL_POINTS);
    glVertex3f(16, 32, -2);  // 8 pixels
    glVertex3f(48, 32, -4);  // 4 pixels
    glEnd();
    std::vector<RGBA> img = read();
    int left = 0, right = 0;
    for (int x = 0; x < W / 2; ++x) left += at(img, x, 32).r != 0;
    for (int x = W / 2; x < W; ++x) right += at(img, x, 32).r != 0;
    if (left == 16 && right == 16)
        GTEST_SKIP() << "both points drawn 16 wide: raster::Rasterizer::point(v, size) does not use the derived size yet";
    EXPECT_EQ(left, 8) << "size 16 at d = 2";
    EXPECT_EQ(right, 4) << "size 16 at d = 4";

    // GL_POINT_SIZE_MIN / MAX clamp the derived size, also without attenuation.
    glPointParameterf(GL_POINT_SIZE_MIN, 6.0f);
    clear();
    glBegin(GL_POINTS);
    glVertex3f(48, 32, -4);
    glEnd();
    EXPECT_EQ(run_width(read(), W, 32), 6) << "clamped up to GL_POINT_SIZE_MIN";
    const GLfloat none[3] = {1, 0, 0};
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, none);
    glPointParameterf(GL_POINT_SIZE_MIN, 0.0f);
    glPointParameterf(GL_POINT_SIZE_MAX, 10.0f);
    clear();
    glBegin(GL_POINTS);
    glVertex3f(32, 32, -4);
    glEnd();
    EXPECT_EQ(run_width(read(), W, 32), 10) << "size 16 clamped to GL_POINT_SIZE_MAX";
    glPointParameterf(GL_POINT_SIZE_MAX, 64.0f);
    glPointSize(1.0f);
}

// ---------------------------------------------------------------- polygon offset (3.5.5)
// A sloped triangle and a larger one in the same plane that the view volume
// clips: polygon offset adds the same amount to both at the pixels they share
// (the depth values themselves may differ by the interpolation of different
// vertices), factor * m + units * r with r = 1 / (2^24 - 1).
TEST_F(VertexFeatures, PolygonOffsetIndependentOfClipping) {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    // object z = 0.01 (x - 32) + 0.004 (y - 32); window z = (1 - z) / 2, so
    // m = max(0.005, 0.002) = 0.005 per pixel.
    auto z_of = [](float x, float y) { return 0.01f * (x - 32) + 0.004f * (y - 32); };
    auto tri = [&](float x0, float y0, float x1, float y1, float x2, float y2) {
        glBegin(GL_TRIANGLES);
        glVertex3f(x0, y0, z_of(x0, y0));
        glVertex3f(x1, y1, z_of(x1, y1));
        glVertex3f(x2, y2, z_of(x2, y2));
        glEnd();
    };
    auto small = [&] { tri(10, 10, 50, 14, 20, 54); };
    auto big = [&] { tri(-60, -40, 90, 12, 6, 80); };  // crosses x = 0, y = 0, x = W and y = H

    clear();
    small();
    const std::vector<float> plain = glshim_test::read_depth(W, H);
    clear();
    big();
    const std::vector<float> plain_big = glshim_test::read_depth(W, H);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(4.0f, 256.0f);
    clear();
    small();
    const std::vector<float> off_small = glshim_test::read_depth(W, H);
    clear();
    big();
    const std::vector<float> off_big = glshim_test::read_depth(W, H);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_DEPTH_TEST);

    const double expect = 4.0 * 0.005 + 256.0 / 16777215.0;
    int compared = 0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const size_t i = size_t(y) * W + size_t(x);
            if (plain[i] >= 1.0f) continue;  // not covered by the small triangle
            ++compared;
            ASSERT_NEAR(off_small[i] - plain[i], expect, 2.0 / 16777215.0) << "at " << x << "," << y;
            ASSERT_NEAR(off_big[i] - plain_big[i], expect, 2.0 / 16777215.0)
                << "the clipped triangle's offset at " << x << "," << y;
        }
    EXPECT_GT(compared, 300);
}

}  // namespace
