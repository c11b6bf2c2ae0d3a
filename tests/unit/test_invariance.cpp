// Invariance (GL 1.5 appendix A, rules 1-3; issue 9, point 5). The scissor
// box is state whose change must have no side effect on fragment generation
// (rule 2, "scissor parameters (other than enable)"), and each per-fragment
// operation's arithmetic is invariant except with respect to the parameters
// that directly control it (rule 3). So:
//  (a) a second pass over the same primitive with glDepthFunc(GL_EQUAL) and a
//      scissor box that cuts it recolours every one of its pixels inside the
//      box (the pipeline that anchored the depth plane at the scissored
//      bounding box recoloured about 40% of them);
//  (b) the same primitive drawn with and without a scissor box gives the same
//      depth (read as GL_UNSIGNED_INT, all 24 bits) and colour at every pixel
//      inside the box; outside it nothing is written;
//  (d) a multi-pass decal with GL_EQUAL over a lit, clipped mesh (near plane,
//      a side plane and a user clip plane) recolours every pixel of the mesh.
// (c, thread counts and SIMD paths, is unit.simd_paths: tests/simd/.)
// The framebuffer is 200x150, so the primitives and the boxes cross the 64x64
// raster tiles. Public GL / OSMesa API only.
#include <cmath>
#include <cstdint>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "gl_fixture.h"

using namespace glshim_test;

namespace {

struct Box {
    int x, y, w, h;
    bool contains(int px, int py) const { return px >= x && px < x + w && py >= y && py < y + h; }
};

std::ostream& operator<<(std::ostream& os, const Box& b) {
    return os << "scissor(" << b.x << "," << b.y << "," << b.w << "," << b.h << ")";
}

// Boxes that cut the primitives at odd offsets, cross tile edges (64, 128),
// hold a single pixel, a single row or column, or the whole window.
const Box kBoxes[] = {
    {37, 29, 71, 53}, {90, 60, 100, 80}, {0, 0, 101, 75}, {63, 63, 3, 3},  {64, 0, 64, 150},
    {13, 71, 180, 1}, {121, 5, 1, 140}, {100, 75, 1, 1},   {129, 65, 40, 41}, {0, 0, 200, 150},
};

class Invariance : public ::testing::Test {
protected:
    static constexpr int W = 200;
    static constexpr int H = 150;

    void SetUp() override {
        os_ = std::make_unique<Offscreen>(W, H);
        ASSERT_TRUE(os_->ok()) << "OSMesa context could not be created / made current";
        drain_gl_errors();
        glViewport(0, 0, W, H);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glFrustum(-1.0, 1.0, -0.75, 0.75, 1.0, 12.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glDisable(GL_SCISSOR_TEST);
    }
    void TearDown() override {
        if (os_ && os_->ok()) {
            EXPECT_NO_GL_ERROR() << "a GL error was left unread at the end of the test";
        }
        os_.reset();
    }

    void clear_all() {
        glDisable(GL_SCISSOR_TEST);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glDepthMask(GL_TRUE);
        glClearColor(0, 0, 0, 0);
        glClearDepth(1.0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    }
    static void scissor(const Box& b) {
        glScissor(b.x, b.y, b.w, b.h);
        glEnable(GL_SCISSOR_TEST);
    }

    std::vector<RGBA> color() { return read_color(W, H); }
    std::vector<uint32_t> depth_uint() {
        std::vector<uint32_t> d(size_t(W) * H, 0xdeadbeefu);
        glPixelStorei(GL_PACK_ALIGNMENT, 4);
        glPixelStorei(GL_PACK_ROW_LENGTH, 0);
        glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, d.data());
        return d;
    }

    std::unique_ptr<Offscreen> os_;
};

// A perspective triangle whose depth changes across it (eye z from -1.5 to -9).
void perspective_triangle(bool smooth_colours) {
    glBegin(GL_TRIANGLES);
    if (smooth_colours) glColor3f(1.0f, 0.2f, 0.1f);
    glVertex3f(-1.3f, -0.95f, -1.5f);
    if (smooth_colours) glColor3f(0.1f, 0.9f, 0.3f);
    glVertex3f(6.5f, -2.0f, -9.0f);
    if (smooth_colours) glColor3f(0.2f, 0.3f, 1.0f);
    glVertex3f(0.4f, 2.4f, -4.0f);
    glEnd();
}

// A tilted strip mesh: many shared edges, every vertex at its own depth.
void perspective_mesh(bool smooth_colours) {
    const int n = 9;
    for (int j = 0; j < n; ++j) {
        glBegin(GL_TRIANGLE_STRIP);
        for (int i = 0; i <= n; ++i) {
            for (int k = 0; k < 2; ++k) {
                const float u = float(i) / n, v = float(j + k) / n;
                if (smooth_colours) glColor3f(u, v, 1.0f - 0.5f * u);
                glVertex3f(-2.2f + 4.1f * u + 0.3f * v, -1.4f + 2.6f * v, -1.7f - 5.0f * v - 1.3f * u * u);
            }
        }
        glEnd();
    }
}

std::string where(int x, int y) { return "(" + std::to_string(x) + "," + std::to_string(y) + ")"; }

}  // namespace

// (a) glDepthFunc(GL_EQUAL) under a scissor box recolours every pixel of the
// first pass inside the box, and none outside it.
TEST_F(Invariance, EqualPassUnderScissorRecoloursEveryPixel) {
    for (int prim = 0; prim < 2; ++prim) {
        for (const Box& box : kBoxes) {
            clear_all();
            glEnable(GL_DEPTH_TEST);
            glDepthFunc(GL_LESS);
            glColor3f(1, 0, 0);
            if (prim == 0) perspective_triangle(false); else perspective_mesh(false);
            const std::vector<RGBA> first = color();

            glDepthFunc(GL_EQUAL);
            scissor(box);
            glColor3f(0, 1, 0);
            if (prim == 0) perspective_triangle(false); else perspective_mesh(false);
            glDisable(GL_SCISSOR_TEST);
            const std::vector<RGBA> second = color();

            int covered = 0, recoloured = 0, wrong_outside = 0;
            std::string missed;
            for (int y = 0; y < H; ++y)
                for (int x = 0; x < W; ++x) {
                    const size_t i = size_t(y) * W + x;
                    const bool drawn = first[i] == RGBA{255, 0, 0, 255};
                    if (!drawn) {
                        if (second[i] != first[i]) ++wrong_outside;
                        continue;
                    }
                    if (!box.contains(x, y)) {
                        if (second[i] != first[i]) ++wrong_outside;
                        continue;
                    }
                    ++covered;
                    if (second[i] == RGBA{0, 255, 0, 255}) {
                        ++recoloured;
                    } else if (missed.size() < 160) {
                        missed += where(x, y) + " ";
                    }
                }
            ASSERT_GT(covered, 0) << box << ": the box must cut the " << (prim ? "mesh" : "triangle");
            EXPECT_EQ(recoloured, covered)
                << (prim ? "mesh" : "triangle") << ", " << box << ": " << recoloured << " of " << covered
                << " pixels recoloured by the GL_EQUAL pass (" << (100.0 * recoloured / covered)
                << "%); not recoloured: " << missed;
            EXPECT_EQ(wrong_outside, 0) << (prim ? "mesh" : "triangle") << ", " << box
                                        << ": pixels outside the box or the primitive changed";
        }
    }
    glDepthFunc(GL_LESS);
    glDisable(GL_DEPTH_TEST);
}

// The same without a scissor: the baseline of (a), and GL_EQUAL over a
// GL_LEQUAL first pass with depth writes off in the second.
TEST_F(Invariance, EqualPassWithoutScissorRecoloursEveryPixel) {
    clear_all();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glColor3f(1, 0, 0);
    perspective_mesh(true);
    const std::vector<RGBA> first = color();
    glDepthFunc(GL_EQUAL);
    glDepthMask(GL_FALSE);
    glColor3f(0, 0, 1);
    perspective_mesh(false);
    glDepthMask(GL_TRUE);
    const std::vector<RGBA> second = color();
    int covered = 0, recoloured = 0;
    for (size_t i = 0; i < first.size(); ++i) {
        if (first[i].a == 0) continue;
        ++covered;
        recoloured += second[i] == RGBA{0, 0, 255, 255};
    }
    ASSERT_GT(covered, 5000);
    EXPECT_EQ(recoloured, covered);
    glDepthFunc(GL_LESS);
    glDisable(GL_DEPTH_TEST);
}

// (b) With and without a scissor box: the same depth (24 bits, as
// GL_UNSIGNED_INT) and the same colour at every pixel inside the box; outside
// it the cleared values. Smooth colours and per-fragment linear fog make the
// attribute planes count as well as the depth plane.
TEST_F(Invariance, SameDepthAndColourWithAndWithoutScissor) {
    for (int fog = 0; fog < 2; ++fog) {
        for (int prim = 0; prim < 2; ++prim) {
            auto draw = [&] {
                glEnable(GL_DEPTH_TEST);
                glDepthFunc(GL_LESS);
                glShadeModel(GL_SMOOTH);
                if (fog) {
                    glEnable(GL_FOG);
                    glFogi(GL_FOG_MODE, GL_LINEAR);
                    glFogf(GL_FOG_START, 1.0f);
                    glFogf(GL_FOG_END, 11.0f);
                    const GLfloat fc[4] = {0.5f, 0.6f, 0.7f, 1.0f};
                    glFogfv(GL_FOG_COLOR, fc);
                    glHint(GL_FOG_HINT, GL_NICEST);
                }
                if (prim == 0) perspective_triangle(true); else perspective_mesh(true);
                glDisable(GL_FOG);
                glDisable(GL_DEPTH_TEST);
            };
            clear_all();
            draw();
            const std::vector<RGBA> ref_c = color();
            const std::vector<uint32_t> ref_d = depth_uint();
            const std::vector<uint32_t> cleared_d = [&] {
                clear_all();
                return depth_uint();
            }();
            int drawn_total = 0;
            for (size_t i = 0; i < ref_c.size(); ++i) drawn_total += ref_c[i].a != 0;
            ASSERT_GT(drawn_total, 3000);

            for (const Box& box : kBoxes) {
                clear_all();
                scissor(box);
                draw();
                glDisable(GL_SCISSOR_TEST);
                const std::vector<RGBA> c = color();
                const std::vector<uint32_t> d = depth_uint();
                int inside = 0, depth_diff = 0, color_diff = 0, outside_written = 0;
                std::string first_diffs;
                for (int y = 0; y < H; ++y)
                    for (int x = 0; x < W; ++x) {
                        const size_t i = size_t(y) * W + x;
                        if (!box.contains(x, y)) {
                            if (c[i] != RGBA{} || d[i] != cleared_d[i]) ++outside_written;
                            continue;
                        }
                        inside += ref_c[i].a != 0;
                        const bool dd = d[i] != ref_d[i], cd = c[i] != ref_c[i];
                        depth_diff += dd;
                        color_diff += cd;
                        if ((dd || cd) && first_diffs.size() < 400) {
                            first_diffs += where(x, y) + " depth " + std::to_string(d[i]) + " vs " +
                                           std::to_string(ref_d[i]) + " colour ";
                            std::ostringstream s;
                            s << c[i] << " vs " << ref_c[i] << "; ";
                            first_diffs += s.str();
                        }
                    }
                const char* what = prim ? "mesh" : "triangle";
                EXPECT_EQ(depth_diff, 0) << what << (fog ? " with fog" : "") << ", " << box << ": " << depth_diff
                                         << " pixels with another depth than without the scissor (" << inside
                                         << " drawn inside): " << first_diffs;
                EXPECT_EQ(color_diff, 0) << what << (fog ? " with fog" : "") << ", " << box << ": " << color_diff
                                         << " pixels with another colour than without the scissor: " << first_diffs;
                EXPECT_EQ(outside_written, 0) << what << ", " << box << ": pixels outside the box written";
            }
        }
    }
}

// (b) for lines and points: interpolation along a line is not anchored at
// the scissor box either.
TEST_F(Invariance, LinesAndPointsSameDepthAndColourWithAndWithoutScissor) {
    auto draw = [] {
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        glLineWidth(1.0f);
        glBegin(GL_LINES);
        for (int k = 0; k < 12; ++k) {
            const float t = float(k) / 12;
            glColor3f(1.0f, t, 0.2f);
            glVertex3f(-1.4f + 0.1f * k, -1.0f + 0.05f * k, -1.2f - 0.3f * k);
            glColor3f(0.1f, 1.0f - t, 1.0f);
            glVertex3f(3.0f - 0.2f * k, 2.0f - 0.3f * k, -8.0f + 0.4f * k);
        }
        glEnd();
        glLineWidth(3.0f);
        glBegin(GL_LINE_STRIP);
        glColor3f(1, 1, 0);
        glVertex3f(-2.0f, 0.1f, -2.5f);
        glColor3f(0, 1, 1);
        glVertex3f(1.5f, -0.4f, -3.5f);
        glColor3f(1, 0, 1);
        glVertex3f(-0.5f, 1.5f, -6.0f);
        glEnd();
        glLineWidth(1.0f);
        glPointSize(3.0f);
        glBegin(GL_POINTS);
        for (int k = 0; k < 40; ++k) {
            glColor3f(float(k % 5) / 4, float(k % 7) / 6, 1.0f);
            glVertex3f(-1.6f + 0.08f * k, 1.0f - 0.05f * k, -2.0f - 0.1f * k);
        }
        glEnd();
        glPointSize(1.0f);
        glDisable(GL_DEPTH_TEST);
    };
    clear_all();
    draw();
    const std::vector<RGBA> ref_c = color();
    const std::vector<uint32_t> ref_d = depth_uint();
    for (const Box& box : kBoxes) {
        clear_all();
        scissor(box);
        draw();
        glDisable(GL_SCISSOR_TEST);
        const std::vector<RGBA> c = color();
        const std::vector<uint32_t> d = depth_uint();
        int diff = 0;
        std::string first_diffs;
        for (int y = box.y; y < box.y + box.h; ++y)
            for (int x = box.x; x < box.x + box.w; ++x) {
                const size_t i = size_t(y) * W + x;
                if (c[i] != ref_c[i] || d[i] != ref_d[i]) {
                    ++diff;
                    if (first_diffs.size() < 300)
                        first_diffs += where(x, y) + " depth " + std::to_string(d[i]) + " vs " +
                                       std::to_string(ref_d[i]) + "; ";
                }
            }
        EXPECT_EQ(diff, 0) << box << ": " << diff << " pixels differ from the unscissored lines/points: "
                           << first_diffs;
    }
}

namespace {

// A lat-long sphere with normals, as triangle strips.
void sphere(float cx, float cy, float cz, float r, int slices, int stacks) {
    const float pi = 3.14159265358979f;
    for (int j = 0; j < stacks; ++j) {
        glBegin(GL_TRIANGLE_STRIP);
        for (int i = 0; i <= slices; ++i) {
            for (int k = 1; k >= 0; --k) {
                const float th = pi * float(j + k) / stacks, ph = 2 * pi * float(i) / slices;
                const float nx = std::sin(th) * std::cos(ph), ny = std::cos(th), nz = std::sin(th) * std::sin(ph);
                glNormal3f(nx, ny, nz);
                glVertex3f(cx + r * nx, cy + r * ny, cz + r * nz);
            }
        }
        glEnd();
    }
}

// A floor grid at y = -0.9 from in front of the near plane to the far plane,
// wider than the frustum: clipped by the near, far and side planes.
void floor_grid() {
    const int n = 12;
    glNormal3f(0, 1, 0);
    for (int j = 0; j < n; ++j) {
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= n; ++i) {
            const float x = -9.0f + 18.0f * float(i) / n;
            glVertex3f(x, -0.9f, -0.2f - 13.0f * float(j) / n);
            glVertex3f(x, -0.9f, -0.2f - 13.0f * float(j + 1) / n);
        }
        glEnd();
    }
}

void lit_clipped_scene() {
    sphere(-1.15f, 0.1f, -1.7f, 0.95f, 24, 16);  // crosses the near plane and the left side
    sphere(0.9f, -0.2f, -4.0f, 1.2f, 20, 14);    // cut by the user clip plane
    floor_grid();
}

}  // namespace

// (d) Pass 1: the scene lit (two lights, smooth, specular), clipped by the
// near, far, left and a user plane. Pass 2: lighting off, GL_EQUAL, depth
// writes off, a flat decal colour: every pixel of pass 1 takes it. Pass 3: the
// same under a scissor box with blending (a light map modulating the decal):
// every pixel in the box is modulated, every pixel outside keeps the decal.
TEST_F(Invariance, MultiPassEqualDecalOverLitClippedMesh) {
    clear_all();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    const GLdouble plane[4] = {-1.0, -0.35, 0.0, 1.1};  // keeps x + 0.35 y < 1.1 (eye space)
    glClipPlane(GL_CLIP_PLANE0, plane);
    glEnable(GL_CLIP_PLANE0);

    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_NORMALIZE);
    const GLfloat p0[4] = {2.0f, 3.0f, 1.0f, 1.0f}, d0[4] = {0.9f, 0.8f, 0.7f, 1.0f};
    const GLfloat p1[4] = {-1.0f, 0.5f, 1.0f, 0.0f}, d1[4] = {0.2f, 0.3f, 0.6f, 1.0f};
    const GLfloat amb[4] = {0.2f, 0.2f, 0.2f, 1.0f}, spec[4] = {1, 1, 1, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, p0);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, d0);
    glLightfv(GL_LIGHT0, GL_SPECULAR, spec);
    glLightfv(GL_LIGHT1, GL_POSITION, p1);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, d1);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30.0f);
    glShadeModel(GL_SMOOTH);
    lit_clipped_scene();
    const std::vector<RGBA> lit = color();

    int covered = 0;
    for (const RGBA& p : lit) covered += p.a != 0;
    ASSERT_GT(covered, 8000) << "the lit scene must cover a good part of the window";
    // The clipping did happen: nothing right of the user plane, the near sphere cut at the left edge.
    int left_edge = 0;
    for (int y = 0; y < H; ++y) left_edge += lit[size_t(y) * W].a != 0;
    EXPECT_GT(left_edge, 10) << "the near sphere should cross the left side of the frustum";

    glDisable(GL_LIGHTING);
    glDepthFunc(GL_EQUAL);
    glDepthMask(GL_FALSE);
    glColor4f(0.0f, 0.0f, 1.0f, 1.0f);
    lit_clipped_scene();
    const std::vector<RGBA> decal = color();
    int decalled = 0;
    std::string missed;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const size_t i = size_t(y) * W + x;
            if (lit[i].a == 0) {
                EXPECT_EQ(decal[i], RGBA{}) << where(x, y) << " was not drawn by pass 1";
                continue;
            }
            if (decal[i] == RGBA{0, 0, 255, 255}) ++decalled;
            else if (missed.size() < 200) missed += where(x, y) + " ";
        }
    EXPECT_EQ(decalled, covered) << decalled << " of " << covered << " lit pixels took the GL_EQUAL decal ("
                                 << (100.0 * decalled / covered) << "%); missed: " << missed;

    const Box box{45, 33, 97, 71};
    scissor(box);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ZERO, GL_SRC_COLOR);  // destination times the light map
    glColor4f(1.0f, 1.0f, 0.5f, 1.0f);   // 255 * 0.5 -> 128 (127.5 rounds up)
    lit_clipped_scene();
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);
    const std::vector<RGBA> mapped = color();
    int in_box = 0, modulated = 0;
    std::string bad;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const size_t i = size_t(y) * W + x;
            if (lit[i].a == 0) continue;
            if (!box.contains(x, y)) {
                EXPECT_EQ(mapped[i], decal[i]) << where(x, y) << " is outside the box";
                continue;
            }
            ++in_box;
            const RGBA& p = mapped[i];
            if (p.r == 0 && p.g == 0 && (p.b == 127 || p.b == 128) && p.a == 255) ++modulated;
            else if (bad.size() < 200) bad += where(x, y) + " ";
        }
    ASSERT_GT(in_box, 1000);
    EXPECT_EQ(modulated, in_box) << modulated << " of " << in_box
                                 << " pixels in the box were modulated by the GL_EQUAL light-map pass; missed: " << bad;

    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CLIP_PLANE0);
    glDisable(GL_LIGHT0);
    glDisable(GL_LIGHT1);
    glDisable(GL_NORMALIZE);
}
